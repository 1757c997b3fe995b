// The lumped-mass mooring component on the OC3-Hywind lines (geometry, mass and EA of Jonkman (2010),
// NREL/TP-500-47535; drag, added mass, internal damping and segments of the OC3 MoorDyn deck of
// OpenFAST's r-test, NRELOffshrBsline5MW_OC3Hywind_MoorDyn.dat: cdn 1.6, can 1.0, CdAx 0.1, CaAx 0,
// BA −0.8, 20 segments), against the quasi-static catenary of the same lines: driven slowly the lines
// give its tensions, driven fast they dissipate through drag, released they come to rest on it, and
// in the model file they give its surge period.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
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

// The seabed's fast eigenvalue, −310 1/s (README §5.2), bounds RK4's step at 0.8 × 2.8 / 310 s; a
// larger `dt` is cut to it, and the lines settle stably there.
TEST(LumpedMooring, TheOwnStepKeepsToTheStabilityBound) {
  Fixture f;
  auto lines = oc3_lines();
  lines.lumped.dt = 1.0;
  const tdsim::LumpedMooring lumped(f.structure, lines, sea, f.waves, surge(0.0), f.notes);
  EXPECT_NEAR(lumped.line_step(), 0.8 * 2.8 / 310.2, 1e-5);
  const Eigen::VectorXd q = surge(0.0);
  std::any state = lumped.initial_discrete_state(tdsim::Context(0.0, q, q, f.structure));
  for (int i = 1; i <= 200; ++i) lumped.update(tdsim::Context(0.05 * i, q, q, f.structure), state);
  const auto& settled = std::any_cast<const tdsim::LumpedMooring::Lines&>(state);
  EXPECT_NEAR(settled.to_tension[0], 911.1e3, 0.01 * 911.1e3);
}

// At 0.005 Hz the lines follow the catenary: without drag within 2 % at every sample; with the
// deck's drag the upwind line's tension runs ±2.4 % around it (drag hysteresis: lower while the
// fairlead moves towards the anchor), and the mean of the two passes through the same surge is
// within 1 %.
TEST(LumpedMooring, SlowSurgeGivesTheQuasiStaticTensions) {
  Fixture f;
  const tdsim::CatenaryMooring catenary(f.structure, oc3_lines(), sea);
  const auto errors = [&](const tdsim::MooringSystem& lines) {
    const tdsim::LumpedMooring lumped(f.structure, lines, sea, f.waves, surge(-10.0), f.notes);
    const auto samples = drive(lumped, f.structure, 10.0, 0.005, 1.0, 0.05);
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
  EXPECT_LT(errors(no_drag).first, 0.02);
  const auto [worst, worst_mean] = errors(oc3_lines());
  EXPECT_LT(worst, 0.03);
  EXPECT_LT(worst_mean, 0.01);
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

TEST(LumpedMooring, ALineTypeWithoutDragIsNoted) {
  Fixture f;
  auto lines = oc3_lines();
  lines.types[0].cdn = lines.types[0].cdt = 0.0;
  lines.lumped.settle_duration = 0.0;
  const tdsim::LumpedMooring lumped(f.structure, lines, sea, f.waves, surge(0.0), f.notes);
  ASSERT_FALSE(f.notes.empty());
  EXPECT_NE(f.notes.front().find("line type 'chain' has no drag coefficients"), std::string::npos) << f.notes.front();
}
