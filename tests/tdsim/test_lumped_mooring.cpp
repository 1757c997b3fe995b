// The lumped-mass mooring component on the OC3-Hywind lines (geometry, mass and EA of Jonkman (2010),
// NREL/TP-500-47535; drag, added mass, internal damping and segments of the OC3 MoorDyn deck of
// OpenFAST's r-test, NRELOffshrBsline5MW_OC3Hywind_MoorDyn.dat: cdn 1.6, can 1.0, CdAx 0.1, CaAx 0,
// BA −0.8, 20 segments), against the quasi-static catenary of the same lines: driven slowly the lines
// give its tensions, driven fast they dissipate through drag, released they come to rest on it, and
// in the model file they give its surge period.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <numbers>

#include "../meshes/helpers.hpp"
#include "meshes/error.hpp"
#include "oc3_mooring.hpp"
#include "tdsim/analysis.hpp"
#include "tdsim/mooring/lumped_mooring.hpp"
#include "tdsim/simulation.hpp"
#include "tdsim/system.hpp"

namespace {

constexpr double pi = std::numbers::pi;

// The OC3 lines of oc3_mooring.hpp (the MoorDyn deck's hydrodynamics, no seabed friction); the
// deck's solver options but a 4 ms step (its 1 ms would take 4 times as long; the stability bound
// is 7.2 ms).
tdsim::MooringSystem oc3_lines() {
  auto m = test::oc3_mooring_lines("test", 0.0);
  m.lumped.dt = 0.004;
  m.lumped.settle_duration = 60.0;
  m.lumped.settle_check = 1.0;
  m.lumped.settle_drag_scale = 4.0;
  m.lumped.settle_threshold = 0.001;
  return m;
}

std::string oc3_mooring(const std::string& type) {
  return "mooring={type: " + type +
         ", line_types: {chain: {diameter: 0.09, mass_per_length: 77.7066, ea: 384.243e6, cdn: 1.6, cdt: 0.1, "
         "can: 1.0, cat: 0.0, internal_damping: -0.8}}, points: [{name: anchor, type: fixed, position: [853.87, 0, "
         "-320]}, {name: fair, type: vessel, position: [5.2, 0, -70]}], lines: [{type: chain, from: anchor, to: fair, "
         "length: 902.2, segments: 20}], repeat: {count: 3, angle_deg: 120}, solver: {dt: 0.004, settle_duration: 60, "
         "settle_check: 1, settle_drag_scale: 4, settle_threshold: 0.001}}";
}

const meshes::Water sea{320.0, 1025.0, 9.80665};

struct Fixture {
  tdsim::Structure structure{meshes::load_substructure(test::source_dir() / "examples/oc3/substructure.yaml"), {}};
  tdsim::Waves still;
  tdsim::WaveField waves{still, 0.0, 0.0, sea.depth, sea.gravity};
  std::vector<std::string> notes;
};

Eigen::VectorXd surge(double x) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[0] = x;
  return q;
}

/// One sample of a prescribed motion: time, the DOF, the lines' force on it, FAIRTEN.
struct Sample {
  double t, x, force;
  std::vector<double> tension;
};

/// The lines driven through x(t) = −a cos(ω t) in `dof` (from rest at −a) for `cycles` periods,
/// updated every `dt` as tdsim's loop does, sampled every step.
std::vector<Sample> drive(const tdsim::LumpedMooring& mooring, const tdsim::Structure& structure, double amplitude,
                          double frequency, double cycles, double dt, int dof = 0) {
  const double omega = 2.0 * pi * frequency;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6), v = Eigen::VectorXd::Zero(6);
  q[dof] = -amplitude;
  std::any lines = mooring.initial_discrete_state(tdsim::Context(0.0, q, v, structure));
  std::vector<Sample> out;
  const long steps = std::lround(cycles / frequency / dt);
  Eigen::VectorXd force(6), values(static_cast<Eigen::Index>(mooring.channels().size()));
  std::vector<double> scratch;
  for (long i = 0; i <= steps; ++i) {
    const double t = double(i) * dt;
    q[dof] = -amplitude * std::cos(omega * t);
    v[dof] = amplitude * omega * std::sin(omega * t);
    const tdsim::Context c(t, q, v, structure);
    if (i > 0) mooring.update(c, lines);
    force.setZero();
    tdsim::Loads loads(force, c);
    Eigen::VectorXd none;
    mooring.add_loads(c, none, lines, loads, none, scratch);
    mooring.outputs(c, none, lines, values);
    out.push_back({t, q[dof], force[dof], {values[0], values[2], values[4]}});
  }
  return out;
}

/// The energy the platform puts into the lines over the samples (J): −∮ F dx.
double dissipated(const std::vector<Sample>& samples, std::size_t first) {
  double work = 0.0;
  for (std::size_t i = first + 1; i < samples.size(); ++i)
    work -= 0.5 * (samples[i].force + samples[i - 1].force) * (samples[i].x - samples[i - 1].x);
  return work;
}

/// One line in its vertical plane: u along the seabed from the anchor towards the fairlead, z up (m).
struct PlaneLine {
  double length, weight, ea;  ///< unstretched m, N/m in water, N
  Eigen::Vector2d fairlead;   ///< (u, z) of the fairlead, the anchor at (0, z_seabed)
  double seabed;              ///< z of the seabed
};

/// The fairlead tension (N) of an elastic line under its weight and a distributed load f(s) (N per
/// unstretched metre, (u, z), s from the anchor) over a frictionless seabed, by shooting: from the
/// anchor the tension stays horizontal on the seabed (the seabed takes f_z; f_u changes it) up to the
/// touchdown s_b, then dT/ds = w ẑ − f, dr/ds = (1 + |T|/EA) T/|T| (RK4, 0.5 m steps) to s = L.
/// Unknowns (H_anchor, p) by Newton on the fairlead's position, from the guess given: p ≥ 0 is s_b;
/// p < 0 lifts the whole line, the anchor pulled up by −p w (the catenary continued below it).
/// Independent of tdsim's catenary (closed form) and of its lumped lines.
double loaded_fairlead_tension(const PlaneLine& line, const std::function<Eigen::Vector2d(double)>& load,
                               Eigen::Vector2d guess) {
  const auto shoot = [&](const Eigen::Vector2d& unknowns, double& tension) {
    const double touchdown = std::max(unknowns[1], 0.0);
    Eigen::Vector4d y(0.0, line.seabed, unknowns[0], std::max(-unknowns[1], 0.0) * line.weight);  // u, z, T_u, T_z
    const int flat = int(std::ceil(touchdown / 0.5));
    for (int i = 0; i < flat; ++i) {  // on the seabed: midpoint rule
      const double h = touchdown / flat, mid = (i + 0.5) * h;
      const double t_mid = y[2] - 0.5 * h * load(mid)[0];
      y[0] += h * (1.0 + t_mid / line.ea);
      y[2] -= h * load(mid)[0];
    }
    const auto rate = [&](double s, const Eigen::Vector4d& state) {
      const Eigen::Vector2d t = state.tail<2>();
      const double magnitude = t.norm();
      const Eigen::Vector2d f = load(s);
      Eigen::Vector4d d;
      d << (1.0 + magnitude / line.ea) * t / magnitude, -f[0], line.weight - f[1];
      return d;
    };
    const int steps = int(std::ceil((line.length - touchdown) / 0.5));
    const double h = (line.length - touchdown) / steps;
    for (int i = 0; i < steps; ++i) {
      const double s = touchdown + i * h;
      const Eigen::Vector4d k1 = rate(s, y), k2 = rate(s + 0.5 * h, y + 0.5 * h * k1),
                            k3 = rate(s + 0.5 * h, y + 0.5 * h * k2), k4 = rate(s + h, y + h * k3);
      y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    tension = y.tail<2>().norm();
    return Eigen::Vector2d(y.head<2>() - line.fairlead);
  };
  Eigen::Vector2d unknowns = guess;
  double tension = 0.0;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Eigen::Vector2d miss = shoot(unknowns, tension);
    if (miss.norm() < 1e-7) return tension;
    Eigen::Matrix2d jacobian;
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d nudged = unknowns;
      const double step = j == 0 ? 1.0 : 1e-3;  // N, m
      nudged[j] += step;
      double unused;
      jacobian.col(j) = (shoot(nudged, unused) - miss) / step;
    }
    unknowns -= jacobian.lu().solve(miss);
  }
  ADD_FAILURE() << "the shooting did not converge";
  return tension;
}

}  // namespace

TEST(LumpedMooring, SettledLinesAtRestHaveTheCatenarysTensions) {
  Fixture f;
  const tdsim::LumpedMooring lumped(f.structure, oc3_lines(), sea, f.waves, surge(0.0), f.notes);
  const tdsim::CatenaryMooring catenary(f.structure, oc3_lines(), sea);
  const Eigen::VectorXd q = surge(0.0);
  const auto reference = catenary.report(q);
  // README §5.2 (C_B = 0): T_F = 911.1 kN, H_A = 736.9 kN.
  EXPECT_NEAR(reference[0].fairlead_tension, 911.1e3, 0.5e3);
  EXPECT_NEAR(reference[0].anchor_tension, 736.9e3, 0.5e3);
  const std::any settled = lumped.initial_discrete_state(tdsim::Context(0.0, q, q, f.structure));
  Eigen::VectorXd values(6);
  lumped.outputs(tdsim::Context(0.0, q, q, f.structure), Eigen::VectorXd(), settled, values);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(values[Eigen::Index(2 * k)], reference[k].fairlead_tension, 0.01 * reference[k].fairlead_tension) << k;
    EXPECT_NEAR(values[Eigen::Index(2 * k + 1)], reference[k].anchor_tension, 0.01 * reference[k].anchor_tension) << k;
  }
  ASSERT_FALSE(f.notes.empty());
  EXPECT_NE(f.notes.back().find("settled in"), std::string::npos) << f.notes.back();
}

// With `scheme: rk4` the seabed's fast eigenvalue, −310 1/s (README §5.2), bounds RK4's step at
// 0.8 × 2.8 / 310 s; a larger `dt` is cut to it, and the lines settle stably there. With `imex`
// (the default) the contact's damping is the exponential part and the bound is the segments'
// highest axial mode, ω_ax = (2/l₀)√(EA/μ) = 98.6 rad/s (ζ = 0.8; the finite-difference Jacobian of
// the settled lines has it at |λ| = 98.27 1/s, −78.4 ± 59.3i, and nothing faster once the nine
// contact roots at −310 1/s are taken out): 0.8 × 2.8 / 98.6 s = 22.7 ms, one sub-step per tdsim
// step of 12.5 ms.
TEST(LumpedMooring, TheOwnStepKeepsToTheStabilityBound) {
  Fixture f;
  for (const auto scheme : {tdsim::LumpedOptions::Scheme::Rk4, tdsim::LumpedOptions::Scheme::Imex}) {
    auto lines = oc3_lines();
    lines.lumped.dt = 1.0;
    lines.lumped.scheme = scheme;
    const tdsim::LumpedMooring lumped(f.structure, lines, sea, f.waves, surge(0.0), f.notes);
    const bool rk4 = scheme == tdsim::LumpedOptions::Scheme::Rk4;
    const double omega = 2.0 / (902.2 / 20) * std::sqrt(384.243e6 / 77.7066);
    EXPECT_NEAR(lumped.line_step(), rk4 ? 0.8 * 2.8 / 310.2 : 0.8 * 2.8 / omega, 1e-5) << rk4;
    const Eigen::VectorXd q = surge(0.0);
    std::any state = lumped.initial_discrete_state(tdsim::Context(0.0, q, q, f.structure));
    for (int i = 1; i <= 200; ++i) lumped.update(tdsim::Context(0.05 * i, q, q, f.structure), state);
    const auto& settled = std::any_cast<const tdsim::LumpedMooring::Lines&>(state);
    EXPECT_NEAR(settled.to_tension[0], 911.1e3, 0.01 * 911.1e3) << rk4;
  }
}

namespace {

/// FAIRTEN of the three lines at every tdsim step of dt from `start` through a prescribed motion
/// that starts at rest, a slow drift and wave-frequency motion: surge 5 (1 − cos 2π t/120 s) m +
/// 2 (1 − cos 2π 0.1 t) m, heave 1 (1 − cos 2π 0.08 t) m, pitch 0.02 (1 − cos 2π 0.1 t) rad — the
/// touchdowns move along the seabed (nodes land and lift), the lines' drag works at 0.1 Hz.
std::vector<std::array<double, 3>> fairlead_tensions(const tdsim::LumpedMooring& mooring,
                                                     const tdsim::Structure& structure, std::any state, double dt,
                                                     double duration) {
  std::vector<std::array<double, 3>> out;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6), v = Eigen::VectorXd::Zero(6);
  const auto steps = std::lround(duration / dt);
  for (long i = 1; i <= steps; ++i) {
    const double t = double(i) * dt, a = 2.0 * pi * 0.1, b = 2.0 * pi * 0.08, c = 2.0 * pi / 120.0;
    q[0] = 5.0 * (1.0 - std::cos(c * t)) + 2.0 * (1.0 - std::cos(a * t));
    v[0] = 5.0 * c * std::sin(c * t) + 2.0 * a * std::sin(a * t);
    q[2] = 1.0 * (1.0 - std::cos(b * t));
    v[2] = 1.0 * b * std::sin(b * t);
    q[4] = 0.02 * (1.0 - std::cos(a * t));
    v[4] = 0.02 * a * std::sin(a * t);
    mooring.update(tdsim::Context(t, q, v, structure), state);
    const auto& lines = std::any_cast<const tdsim::LumpedMooring::Lines&>(state);
    out.push_back({lines.to_tension[0], lines.to_tension[1], lines.to_tension[2]});
  }
  return out;
}

/// The largest difference of two FAIRTEN series (N).
double largest_difference(const std::vector<std::array<double, 3>>& a, const std::vector<std::array<double, 3>>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    for (std::size_t k = 0; k < 3; ++k) worst = std::max(worst, std::abs(a[i][k] - b[i][k]));
  return worst;
}

}  // namespace

// The IMEX scheme (ETDRK4: the seabed contact's damping and friction exponential, the rest RK4)
// at its own step (22.7 ms bound, so one sub-step per 12.5 ms tdsim step) gives the explicit RK4's
// FAIRTEN at MoorDyn's 1 ms (the reference: the contact resolved, 7 times inside RK4's bound)
// through 120 s of drift and wave-frequency motion that moves the touchdowns, from the same start,
// without friction and with μ = 1 (whose unsaturated damping is as stiff as the contact). Measured:
// 1.2 kN (μ = 0) and 2.4 kN (μ = 1) at 12.5 ms, 27 and 44 N at 6.25 ms, 15 and 19 N at 3.125 ms:
// what is left at 12.5 ms is RK4 on the segments' axial mode at h ω_ax = 1.23, excited where nodes
// land and lift (in the 1-hour OC3 JONSWAP run of scripts/bench_tdsim_mooring.sh FAIRTEN1 differs
// from the 1 ms run's by 0.3 N at most). Tolerance: 0.5 % of the 911 kN pretension, a quarter of
// the 2 % the slow-surge test holds the lines to and about the lumped model's own discretisation
// (settled FAIRTEN 2.2 kN below the catenary's); halving the step must cut the error tenfold (the
// axial mode resolved), and again.
TEST(LumpedMooring, ImexConvergesToTheExplicitScheme) {
  Fixture f;
  for (const double friction : {0.0, 1.0}) {
    auto reference_lines = oc3_lines();
    reference_lines.types[0].seabed_friction = friction;
    reference_lines.lumped.scheme = tdsim::LumpedOptions::Scheme::Rk4;
    reference_lines.lumped.dt = 0.001;
    const tdsim::LumpedMooring reference(f.structure, reference_lines, sea, f.waves, surge(0.0), f.notes);
    const Eigen::VectorXd q = surge(0.0);
    const std::any start = reference.initial_discrete_state(tdsim::Context(0.0, q, q, f.structure));
    const auto expected = fairlead_tensions(reference, f.structure, start, 0.0125, 120.0);
    std::vector<double> errors;
    for (const double dt : {0.0, 0.00625, 0.003125}) {  // 0: the stability bound
      auto lines = reference_lines;
      lines.lumped.scheme = tdsim::LumpedOptions::Scheme::Imex;
      lines.lumped.dt = dt;
      lines.lumped.settle_duration = 0.0;  // it starts from the reference's settled lines
      const tdsim::LumpedMooring imex(f.structure, lines, sea, f.waves, surge(0.0), f.notes);
      if (dt == 0.0) {
        EXPECT_GT(imex.line_step(), 0.0125);
      }
      errors.push_back(largest_difference(fairlead_tensions(imex, f.structure, start, 0.0125, 120.0), expected));
    }
    fmt::print("friction {}: FAIRTEN differs from RK4 at 1 ms by {:.1f}, {:.1f}, {:.1f} N at 12.5, 6.25, 3.125 ms\n",
               friction, errors[0], errors[1], errors[2]);
    EXPECT_LT(errors[0], 0.005 * 911.1e3) << friction;
    EXPECT_LT(errors[1], 0.1 * errors[0]) << friction;
    EXPECT_LT(errors[2], errors[1]) << friction;
  }
}

// At the step it picks (22.7 ms, updated exactly at that step) the IMEX scheme stays stable: line 1
// released from its 20 m-offset shape (its touchdown slides back, nodes land on the seabed) ends
// where the explicit RK4 at 1 ms ends after 200 s — nodes within 1 cm, FAIRTEN within 10 N, the
// slowest transverse motion that is left no faster (both ≈ 16 mm/s: the quadratic drag damps small
// motions slowly) — without friction on the catenary (within 0.1 m; 0.09 m measured, the
// discretisation) and with μ = 1 wherever friction holds it.
TEST(LumpedMooring, ImexStaysStableAtItsOwnStep) {
  Fixture f;
  const Eigen::VectorXd q = surge(0.0);
  const tdsim::CatenaryMooring catenary(f.structure, oc3_lines(), sea);
  const auto rest = catenary.report(q, 20)[0];
  for (const double friction : {0.0, 1.0}) {
    const auto released = [&](tdsim::LumpedOptions::Scheme scheme, double dt) {
      auto lines = oc3_lines();
      lines.lumped.dt = dt;
      lines.lumped.scheme = scheme;
      lines.types[0].seabed_friction = friction;
      const tdsim::LumpedMooring lumped(f.structure, lines, sea, f.waves, q, f.notes);
      std::any state = lumped.initial_discrete_state(tdsim::Context(0.0, q, q, f.structure));
      auto shape = catenary.report(surge(20.0), 20)[0].shape;
      const Eigen::Vector3d shift = rest.shape.back() - shape.back();
      for (std::size_t i = 0; i < shape.size(); ++i) shape[i] += double(i) / 20.0 * shift;
      lumped.place(std::any_cast<tdsim::LumpedMooring::Lines&>(state), 0, shape);
      const double h = dt > 0.0 ? 0.0125 : lumped.line_step();
      if (dt == 0.0) {
        EXPECT_NEAR(h, 0.0227, 1e-4);
      }
      const auto steps = std::lround(200.0 / h);
      for (long i = 1; i <= steps; ++i) lumped.update(tdsim::Context(double(i) * h, q, q, f.structure), state);
      auto lines_at_end = std::any_cast<tdsim::LumpedMooring::Lines>(state);
      return std::pair{lines_at_end, lumped.nodes(lines_at_end, 0)};
    };
    const auto [imex, imex_nodes] = released(tdsim::LumpedOptions::Scheme::Imex, 0.0);
    const auto [rk4, rk4_nodes] = released(tdsim::LumpedOptions::Scheme::Rk4, 0.001);
    double apart = 0.0, off = 0.0;
    for (std::size_t i = 0; i < imex_nodes.size(); ++i) {
      apart = std::max(apart, (imex_nodes[i] - rk4_nodes[i]).norm());
      off = std::max(off, (imex_nodes[i] - rest.shape[i]).norm());
    }
    EXPECT_LT(apart, 0.01) << friction;
    EXPECT_NEAR(imex.to_tension[0], rk4.to_tension[0], 10.0) << friction;
    const Eigen::Index slots = imex.state.size() / 2;
    EXPECT_LT(imex.state.tail(slots).cwiseAbs().maxCoeff(), 1.1 * rk4.state.tail(slots).cwiseAbs().maxCoeff())
        << friction;
    if (friction == 0.0) {
      EXPECT_LT(off, 0.1);
    }
  }
}

// At 0.005 Hz the lines follow the catenary: without drag within 2 % at every sample. With the
// deck's drag the upwind line's tension runs ±2.4 % around it — lower while the fairlead moves
// towards the anchor, so the mean of the two passes through the same surge is within 1 % — and
// that is the drag of the line's own motion: its touchdown sweeps the seabed several times faster
// than the fairlead moves. The quasi-static line loaded with that drag (every point's velocity from
// the catenary's shapes at x ± 1 cm, Morison drag with the deck's cdn normal and cdt along the line,
// solved by shooting) gives the lumped line's tension within 1 % at every sample (0.55 % measured),
// and after the first 10 s (the start from rest rings the line) within a quarter of the drag's
// effect (3.9 of 23.3 kN measured; the rest is the line's inertia at the turning points and its 20
// segments).
TEST(LumpedMooring, SlowSurgeGivesTheQuasiStaticTensions) {
  Fixture f;
  const tdsim::CatenaryMooring catenary(f.structure, oc3_lines(), sea);
  constexpr double amplitude = 10.0, frequency = 0.005;
  const auto run = [&](const tdsim::MooringSystem& lines) {
    const tdsim::LumpedMooring lumped(f.structure, lines, sea, f.waves, surge(-amplitude), f.notes);
    return drive(lumped, f.structure, amplitude, frequency, 1.0, 0.05);
  };
  const auto errors = [&](const std::vector<Sample>& samples) {
    double worst = 0.0, worst_mean = 0.0;
    const std::size_t last = samples.size() - 1;
    for (std::size_t i = 0; i <= last / 2; i += 40) {
      const auto reference = catenary.report(surge(samples[i].x));
      for (std::size_t k = 0; k < 3; ++k) {
        const double t = reference[k].fairlead_tension;
        const double there = samples[i].tension[k], back = samples[last - i].tension[k];  // the same surge
        worst = std::max({worst, std::abs(there / t - 1.0), std::abs(back / t - 1.0)});
        worst_mean = std::max(worst_mean, std::abs(0.5 * (there + back) / t - 1.0));
      }
    }
    return std::pair{worst, worst_mean};
  };
  auto no_drag = oc3_lines();
  no_drag.types[0].cdn = no_drag.types[0].cdt = 0.0;
  EXPECT_LT(errors(run(no_drag)).first, 0.02);
  const auto samples = run(oc3_lines());
  const auto [worst, worst_mean] = errors(samples);
  EXPECT_LT(worst, 0.03);
  EXPECT_LT(worst_mean, 0.01);

  // Line 1 (anchor at +x: the fairlead surges along its plane).
  const auto deck = oc3_lines();
  const auto& chain = deck.types[0];
  const double area = pi * chain.diameter * chain.diameter / 4.0;
  const PlaneLine plane{902.2, sea.gravity * (chain.mass_per_length - sea.density * area), chain.ea, {}, -320.0};
  const Eigen::Vector3d along = -Eigen::Vector3d::UnitX();  // from the anchor towards the fairlead
  constexpr int nodes = 180;
  const double omega = 2.0 * pi * frequency;
  double worst_loaded = 0.0, worst_drag = 0.0, worst_explained = 0.0;
  for (std::size_t i = 0; i < samples.size(); i += 40) {
    const double x = samples[i].x, velocity = amplitude * omega * std::sin(omega * samples[i].t);
    const auto here = catenary.report(surge(x), nodes)[0];
    const auto ahead = catenary.report(surge(x + 0.01), nodes)[0], behind = catenary.report(surge(x - 0.01), nodes)[0];
    std::vector<Eigen::Vector2d> drag(nodes + 1);
    for (int n = 0; n <= nodes; ++n) {
      const Eigen::Vector3d v = (ahead.shape[n] - behind.shape[n]) / 0.02 * velocity;
      const Eigen::Vector3d tangent =
          (here.shape[std::min(n + 1, nodes)] - here.shape[std::max(n - 1, 0)]).normalized();
      const double v_t = v.dot(tangent);
      const Eigen::Vector3d v_n = v - v_t * tangent;
      const Eigen::Vector3d force = -0.5 * sea.density * chain.cdn * chain.diameter * v_n.norm() * v_n -
                                    0.5 * sea.density * chain.cdt * pi * chain.diameter * std::abs(v_t) * v_t * tangent;
      drag[n] = {force.dot(along), force.z()};
    }
    const auto load = [&](double s) {
      const double at = std::clamp(s / plane.length * nodes, 0.0, double(nodes) - 1e-9);
      const int n = int(at);
      return Eigen::Vector2d((n + 1 - at) * drag[n] + (at - n) * drag[n + 1]);
    };
    PlaneLine line = plane;
    line.fairlead = {853.87 - (5.2 + x), -70.0};
    const Eigen::Vector2d guess(here.horizontal, here.seabed_length);
    // Without a load the shooting is the closed-form catenary, touching down or (near x = −10 m,
    // V > w L) lifted whole.
    const auto no_load = [](double) { return Eigen::Vector2d::Zero(); };
    EXPECT_NEAR(loaded_fairlead_tension(line, no_load, guess), here.fairlead_tension, 1e-6 * here.fairlead_tension);
    const double loaded = loaded_fairlead_tension(line, load, guess), lumped = samples[i].tension[0];
    worst_loaded = std::max(worst_loaded, std::abs(lumped / loaded - 1.0));
    worst_drag = std::max(worst_drag, std::abs(lumped - here.fairlead_tension));
    if (samples[i].t >= 10.0) worst_explained = std::max(worst_explained, std::abs(lumped - loaded));
  }
  fmt::print(
      "line 1 under drag: the lumped tension within {:.2f} % of the loaded quasi-static line's; "
      "{:.1f} kN from the catenary's, {:.1f} kN from the loaded line's\n",
      100.0 * worst_loaded, 1e-3 * worst_drag, 1e-3 * worst_explained);
  EXPECT_LT(worst_loaded, 0.01);
  EXPECT_LT(worst_explained, 0.25 * worst_drag);
}

TEST(LumpedMooring, FastSurgeDissipatesThroughDrag) {
  Fixture f;
  const tdsim::LumpedMooring slow_lines(f.structure, oc3_lines(), sea, f.waves, surge(-10.0), f.notes);
  const auto slow = drive(slow_lines, f.structure, 10.0, 0.005, 1.0, 0.05);
  const auto fast = drive(slow_lines, f.structure, 10.0, 0.1, 3.0, 0.0125);
  const double slow_energy = dissipated(slow, 0);
  const double fast_energy = dissipated(fast, 2 * (fast.size() - 1) / 3);  // the last cycle
  EXPECT_GT(fast_energy, 0.0);
  EXPECT_GT(fast_energy, 20.0 * std::abs(slow_energy)) << slow_energy;
}

// In a slow sway (10 m at 0.005 Hz) the chain lying on the seabed is pulled sideways; friction
// (chain's μ = 1) holds it where the frictionless seabed lets it slide.
TEST(LumpedMooring, SeabedFrictionHoldsTheChainOnTheSeabed) {
  Fixture f;
  const auto slide = [&](double friction) {
    auto lines = oc3_lines();
    lines.types[0].seabed_friction = friction;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(6), v = Eigen::VectorXd::Zero(6);
    const tdsim::LumpedMooring lumped(f.structure, lines, sea, f.waves, q, f.notes);
    std::any state = lumped.initial_discrete_state(tdsim::Context(0.0, q, v, f.structure));
    const double omega = 2.0 * pi * 0.005;
    std::vector<double> most(4, 0.0);  // nodes 1 to 3 of line 1, sideways, m
    for (int i = 1; i <= 2000; ++i) {
      const double t = 0.05 * i;
      q[1] = 10.0 * std::sin(omega * t);
      v[1] = 10.0 * omega * std::cos(omega * t);
      lumped.update(tdsim::Context(t, q, v, f.structure), state);
      const auto nodes = lumped.nodes(std::any_cast<const tdsim::LumpedMooring::Lines&>(state), 0);
      for (std::size_t n = 1; n < 4; ++n) most[n] = std::max(most[n], std::abs(nodes[n].y()));
    }
    return most[2];
  };
  const double free = slide(0.0), held = slide(1.0);
  EXPECT_GT(free, 0.5);  // m: 1.08 m at node 2
  EXPECT_LT(held, 0.5 * free);
}

TEST(LumpedMooring, ReleasedLineComesToRestOnTheCatenary) {
  Fixture f;
  const tdsim::LumpedMooring lumped(f.structure, oc3_lines(), sea, f.waves, surge(0.0), f.notes);
  const tdsim::CatenaryMooring catenary(f.structure, oc3_lines(), sea);
  const Eigen::VectorXd q = surge(0.0);
  std::any state = lumped.initial_discrete_state(tdsim::Context(0.0, q, q, f.structure));
  // Line 1 on its catenary at 20 m surge, sheared so that its fairlead end meets the fairlead at rest.
  auto shape = catenary.report(surge(20.0), 20)[0].shape;
  const auto rest = catenary.report(q, 20)[0];
  const Eigen::Vector3d shift = rest.shape.back() - shape.back();
  for (std::size_t i = 0; i < shape.size(); ++i) shape[i] += double(i) / 20.0 * shift;
  auto& lines = std::any_cast<tdsim::LumpedMooring::Lines&>(state);
  lumped.place(lines, 0, shape);
  for (int i = 1; i <= 4000; ++i) lumped.update(tdsim::Context(0.05 * i, q, q, f.structure), state);
  const auto nodes = lumped.nodes(lines, 0);
  double worst = 0.0;
  for (std::size_t i = 0; i < nodes.size(); ++i) worst = std::max(worst, (nodes[i] - rest.shape[i]).norm());
  EXPECT_LT(worst, 0.01 * 902.2);
  EXPECT_NEAR(lines.to_tension[0], rest.fairlead_tension, 0.01 * rest.fairlead_tension);
}

TEST(LumpedMooring, ModelFileGivesTheCatenarysEquilibriumAndSurgePeriod) {
  const auto data = test::shared_data();
  if (data.empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto model = test::source_dir() / "examples/oc3/regular.yaml";
  const std::vector<std::string> still = {"hydro.database=" + (data / "oc3/Spar").string(), "waves={type: still}",
                                          "simulation.duration=250", "simulation.ramp=0", "simulation.discard=0"};
  auto lumped_overrides = still, catenary_overrides = still;
  lumped_overrides.push_back(oc3_mooring("lumped"));
  catenary_overrides.push_back(oc3_mooring("catenary"));
  const tdsim::System lumped(tdsim::load_model_config(model, lumped_overrides));
  const tdsim::System catenary(tdsim::load_model_config(model, catenary_overrides));
  const auto a = tdsim::static_equilibrium(catenary), b = tdsim::static_equilibrium(lumped);
  EXPECT_NEAR(b.offsets[2], a.offsets[2], 2e-3);  // heave, m
  EXPECT_NEAR(b.offsets[0], a.offsets[0], 2e-3);  // surge, m
  const auto decay = [](const tdsim::System& system) {
    auto options = tdsim::run_options(system);
    options.output_dt = 0.0;
    options.keep_dofs = true;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(system.dof_count());
    q[0] = 5.0;
    const auto r = tdsim::simulate(system, system.initial_state(q), options);
    std::vector<double> time, signal;
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
      time.push_back(r.rows[i][0]);
      signal.push_back(r.dofs[i][0]);
    }
    return tdsim::analyse_decay(time, signal).period;
  };
  const double period = decay(catenary);
  EXPECT_GT(period, 100.0);  // OC3's surge period is near 125 s (README §5.1)
  EXPECT_NEAR(decay(lumped), period, 0.03 * period);
}

// With the platform held, a swell (10 m, 14 s: at the fairleads' 70 m depth e^{−kz} = 0.24, 0.5 m/s)
// drags the upper lines with it: their tension departs from a run without the wave kinematics, back
// and forth at the wave period.
TEST(LumpedMooring, WavesMoveTheLinesThroughTheirKinematics) {
  tdsim::Structure structure{meshes::load_substructure(test::source_dir() / "examples/oc3/substructure.yaml"), {}};
  tdsim::Waves swell;
  swell.type = tdsim::Waves::Type::Regular;
  swell.height = 10.0;
  swell.period = 14.0;
  const tdsim::WaveField waves(swell, 30.0, 0.0, sea.depth, sea.gravity);
  const Eigen::VectorXd q = surge(0.0);
  const auto tension = [&](bool kinematics) {
    auto lines = oc3_lines();
    lines.lumped.wave_kinematics = kinematics;
    std::vector<std::string> notes;
    const tdsim::LumpedMooring lumped(structure, lines, sea, waves, q, notes);
    std::any state = lumped.initial_discrete_state(tdsim::Context(0.0, q, q, structure));
    std::vector<double> out;
    for (int i = 1; i <= 600; ++i) {
      lumped.update(tdsim::Context(0.05 * i, q, q, structure), state);
      out.push_back(std::any_cast<const tdsim::LumpedMooring::Lines&>(state).to_tension[0]);
    }
    return out;
  };
  const auto with = tension(true), without = tension(false);
  double above = 0.0, below = 0.0;  // N
  for (std::size_t i = 0; i < with.size(); ++i) {
    above = std::max(above, with[i] - without[i]);
    below = std::min(below, with[i] - without[i]);
  }
  EXPECT_GT(above, 200.0);
  EXPECT_LT(below, -200.0);
  EXPECT_EQ(tdsim::LumpedMooring::wave_sampling_count(oc3_lines()), 6 * 3 * 21);
}

// Line 1 cut in two halves of 10 segments at a massless connect point is the same line: the point
// carries the two end nodes' halves of a segment, as an interior node does, and settles where the
// network catenary puts it, with the single line's tensions.
TEST(LumpedMooring, AConnectPointJoinsTwoLinesIntoOne) {
  Fixture f;
  const auto whole = oc3_lines();
  auto joined = whole;
  tdsim::MooringPoint joint;
  joint.kind = tdsim::MooringPoint::Kind::Connect;
  joint.name = "joint";
  joint.position = {430.0, 0.0, -300.0};  // a first guess
  joined.points.push_back(joint);
  tdsim::MooringLine upper = joined.lines[0];
  upper.name = "line 1 upper";
  upper.from = static_cast<int>(joined.points.size()) - 1;
  upper.length = 0.5 * 902.2;
  upper.segments = 10;
  joined.lines[0].to = upper.from;
  joined.lines[0].length = 0.5 * 902.2;
  joined.lines[0].segments = 10;
  joined.lines.push_back(upper);
  const Eigen::VectorXd q = surge(0.0);
  const tdsim::LumpedMooring one(f.structure, whole, sea, f.waves, q, f.notes);
  const tdsim::LumpedMooring two(f.structure, joined, sea, f.waves, q, f.notes);
  const auto a = std::any_cast<tdsim::LumpedMooring::Lines>(one.initial_discrete_state({0.0, q, q, f.structure}));
  const auto b = std::any_cast<tdsim::LumpedMooring::Lines>(two.initial_discrete_state({0.0, q, q, f.structure}));
  EXPECT_NEAR(b.to_tension[3], a.to_tension[0], 0.002 * a.to_tension[0]);        // at the fairlead
  EXPECT_NEAR(b.from_tension[0], a.from_tension[0], 0.002 * a.from_tension[0]);  // at the anchor
  EXPECT_LT((two.nodes(b, 3).front() - one.nodes(a, 0)[10]).norm(), 0.5);        // m
}

TEST(LumpedMooring, ZeroSegmentsAreRefused) {
  auto lines = oc3_lines();
  lines.lines[1].segments = 0;
  try {
    lines.validate(320.0);
    ADD_FAILURE();
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2: expected at least 1 segment"), std::string::npos) << e.what();
  }
  const auto model = test::source_dir() / "examples/oc3/regular.yaml";
  auto text = oc3_mooring("lumped");
  text.replace(text.find("segments: 20"), 12, "segments: 0");
  EXPECT_THROW(tdsim::load_model_config(model, {text}), meshes::InputError);
}

TEST(LumpedMooring, TheSchemeIsReadAndAnUnknownOneRefused) {
  const auto model = test::source_dir() / "examples/oc3/regular.yaml";
  auto text = oc3_mooring("lumped");
  text.replace(text.find("solver: {"), 9, "solver: {scheme: rk4, ");
  EXPECT_EQ(tdsim::load_model_config(model, {text}).mooring.system.lumped.scheme, tdsim::LumpedOptions::Scheme::Rk4);
  EXPECT_EQ(tdsim::load_model_config(model, {oc3_mooring("lumped")}).mooring.system.lumped.scheme,
            tdsim::LumpedOptions::Scheme::Imex);
  text.replace(text.find("scheme: rk4"), 11, "scheme: euler");
  try {
    tdsim::load_model_config(model, {text});
    ADD_FAILURE();
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown scheme 'euler' (expected imex or rk4)"), std::string::npos)
        << e.what();
  }
}

TEST(LumpedMooring, ALineTypeWithoutDragIsNoted) {
  Fixture f;
  auto lines = oc3_lines();
  lines.types[0].cdn = lines.types[0].cdt = 0.0;
  lines.lumped.settle_duration = 0.0;
  const tdsim::LumpedMooring lumped(f.structure, lines, sea, f.waves, surge(0.0), f.notes);
  ASSERT_FALSE(f.notes.empty());
  EXPECT_NE(f.notes.front().find("line type 'chain' has no drag coefficients"), std::string::npos) << f.notes.front();
}
