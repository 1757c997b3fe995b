// The cantilever beam modes of tdsim/structure/beam.hpp (finite elements and ElastoDyn's assumed
// modes) against closed forms: the uniform cantilever's frequencies (β_n L = 1.8751, 4.6941, 7.8548)
// and tip deflection P L³ / 3EI; the frequency equation of a cantilever with a tip mass; a rigid
// tip body on a massless cantilever (its 2 × 2 flexibility); Euler's load of a cantilever loaded
// through a rigid arm (tan kL = 1/(k d)) and Greenhill's self-weight column (q L³/EI = 7.837,
// Timoshenko & Gere 1961, Theory of Elastic Stability, §2.13); a spinning beam against a Ritz
// solution written here from closed-form monomial integrals, and the in-plane softening ω² − Ω².
// SI units.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <numbers>
#include <tuple>

#include "../meshes/helpers.hpp"
#include "meshes/error.hpp"
#include "tdsim/structure/beam.hpp"
#include "tdsim/turbine/turbine_definition.hpp"

namespace {

constexpr double mu = 350.0, ei = 4.0e10, length = 60.0;  // kg/m, N m², m: a blade-like uniform beam

tdsim::Beam uniform(double mass_per_length = mu) {
  tdsim::Beam b;
  b.name = "uniform";
  b.length = length;
  b.stations = {{0.0, mass_per_length, ei}, {1.0, mass_per_length, ei}};
  return b;
}

double scale(double mass_per_length = mu) { return std::sqrt(ei / (mass_per_length * std::pow(length, 4))); }

/// The smallest root of f in (low, high) by bisection, f(low) and f(high) of opposite signs.
double bisect(const std::function<double(double)>& f, double low, double high) {
  const double f_low = f(low);
  for (int i = 0; i < 200 && high - low > 1e-12 * high; ++i) {
    const double mid = 0.5 * (low + high);
    ((f(mid) > 0.0) == (f_low > 0.0) ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

/// The axial field (m/s²) at which `beam` first buckles, by bisection between `low` (stable) and `high`.
double critical_gravity(tdsim::Beam beam, double low, double high) {
  return bisect(
      [&](double g) {
        beam.axial_gravity = g;
        try {
          tdsim::beam_modes(beam, 1, 60);
          return 1.0;
        } catch (const meshes::InputError&) {
          return -1.0;
        }
      },
      low, high);
}

/// ξ^k, k = 2 … 9: a Ritz basis in ElastoDyn's polynomial form.
std::vector<tdsim::ModeShape> monomials() {
  std::vector<tdsim::ModeShape> out;
  for (int k = 2; k <= 9; ++k) {
    std::vector<double> c(std::size_t(k - 1), 0.0);
    c.back() = 1.0;
    out.push_back(tdsim::ModeShape::polynomial(c));
  }
  return out;
}

}  // namespace

TEST(Beam, UniformCantileverHasTheClosedFormModes) {
  const auto modes = tdsim::beam_modes(uniform(), 3);
  const double beta_l[] = {1.875104068711961, 4.694091132974175, 7.854757438237613};
  for (int m = 0; m < 3; ++m)
    EXPECT_NEAR(modes.frequencies[m], beta_l[m] * beta_l[m] * scale(), 1e-5 * modes.frequencies[m]);
  // The first mode's shape: (cosh − cos) − σ (sinh − sin), σ = (cosh + cos)/(sinh + sin) at β L.
  const double b = beta_l[0], sigma = (std::cosh(b) + std::cos(b)) / (std::sinh(b) + std::sin(b));
  const auto exact = [&](double xi) {
    return std::cosh(b * xi) - std::cos(b * xi) - sigma * (std::sinh(b * xi) - std::sin(b * xi));
  };
  for (Eigen::Index i = 0; i < modes.x.size(); ++i) {
    EXPECT_NEAR(modes.deflection(i, 0), exact(modes.x[i] / length) / exact(1.0), 1e-6);
  }
  const double force = 1.0e5, closed = force * std::pow(length, 3) / (3.0 * ei);
  EXPECT_NEAR(tdsim::beam_tip_deflection(uniform(), force), closed, 1e-7 * closed);
  const auto ritz = tdsim::assumed_modes(uniform(), monomials());
  EXPECT_NEAR(ritz.tip_deflection(force), closed, 1e-7 * closed);
  for (int m = 0; m < 2; ++m) EXPECT_NEAR(ritz.frequencies[m], modes.frequencies[m], 1e-5 * modes.frequencies[m]);
}

// The frequency equation of a uniform cantilever with a tip mass M (no rotary inertia; e.g.
// Blevins 1979, Formulas for Natural Frequency and Mode Shape, ch. 8):
// 1 + cos λ cosh λ + (M / μL) λ (cos λ sinh λ − sin λ cosh λ) = 0, ω = λ² √(EI / μL⁴).
TEST(Beam, TipMassGivesTheFrequencyEquationsRoot) {
  for (const double ratio : {0.2, 1.0, 5.0}) {
    auto beam = uniform();
    beam.tip.mass = ratio * mu * length;
    const double lambda = bisect(
        [&](double l) {
          return 1.0 + std::cos(l) * std::cosh(l) +
                 ratio * l * (std::cos(l) * std::sinh(l) - std::sin(l) * std::cosh(l));
        },
        0.1, 1.8751);
    const double omega = tdsim::beam_modes(beam, 1).frequencies[0];
    EXPECT_NEAR(omega, lambda * lambda * scale(), 1e-5 * omega) << ratio;
    EXPECT_NEAR(tdsim::assumed_modes(beam, monomials()).frequencies[0], omega, 1e-5 * omega) << ratio;
  }
}

// A rigid body (mass m, inertia J about its cog d beyond the tip) on a nearly massless cantilever:
// the 2 × 2 system of its flexibility [L³/3EI, L²/2EI; L²/2EI, L/EI] and mass [m, m d; m d, m d² + J].
TEST(Beam, TipBodyOnAMasslessBeamIsTwoDegreesOfFreedom) {
  const double light = 1e-6 * mu;
  auto beam = uniform(light);
  beam.tip = {2.0e5, 2.0, 3.0e7};
  Eigen::Matrix2d flexibility, mass;
  flexibility << std::pow(length, 3) / (3.0 * ei), length * length / (2.0 * ei), length * length / (2.0 * ei),
      length / ei;
  mass << beam.tip.mass, beam.tip.mass * beam.tip.offset, beam.tip.mass * beam.tip.offset,
      beam.tip.mass * beam.tip.offset * beam.tip.offset + beam.tip.inertia;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> exact(flexibility.inverse(), mass);
  const auto modes = tdsim::beam_modes(beam, 2);
  auto cubic = monomials();  // the massless beam's exact deflections under a tip force and moment
  cubic.resize(2);
  const auto ritz = tdsim::assumed_modes(beam, cubic);
  for (int m = 0; m < 2; ++m) {
    const double omega = std::sqrt(exact.eigenvalues()[m]);
    EXPECT_NEAR(modes.frequencies[m], omega, 1e-4 * omega) << m;
    EXPECT_NEAR(ritz.frequencies[m], omega, 1e-4 * omega) << m;
  }
}

// Axial load: a massless cantilever compressed by its tip body's weight through a rigid arm of
// length d buckles at P = k² EI, tan(k L) = 1/(k d) (d = 0: Euler's π² EI / 4L²); a uniform column
// under its own weight at μ g L³ / EI = 7.837 (Greenhill).
TEST(Beam, AxialLoadBucklesAtTheClosedFormLoads) {
  for (const double offset : {0.0, 5.0}) {
    auto beam = uniform(1e-6 * mu);
    beam.tip = {1.0e5, offset, 0.0};
    const double k = offset == 0.0
                         ? std::numbers::pi / (2.0 * length)
                         : bisect([&](double k) { return std::cos(k * length) - k * offset * std::sin(k * length); },
                                  1e-6, std::numbers::pi / (2.0 * length));
    const double g = critical_gravity(beam, 1.0, 10.0 * k * k * ei / beam.tip.mass);
    EXPECT_NEAR(beam.tip.mass * g, k * k * ei, 2e-4 * k * k * ei) << offset;
  }
  const double g = critical_gravity(uniform(), 1.0, 1e3 * ei / (mu * std::pow(length, 3)));
  EXPECT_NEAR(mu * g * std::pow(length, 3) / ei, 7.837, 1e-3);
  // Below it the frequency falls with the load; the polynomial modes see the same softening.
  auto loaded = uniform();
  loaded.axial_gravity = 0.5 * g;
  const double omega = tdsim::beam_modes(loaded, 1).frequencies[0];
  EXPECT_LT(omega, 0.8 * tdsim::beam_modes(uniform(), 1).frequencies[0]);
  EXPECT_NEAR(tdsim::assumed_modes(loaded, monomials()).frequencies[0], omega, 1e-4 * omega);
}

// Spinning at ν = Ω √(μL⁴/EI) = 12 on a hub of radius 0.1 L: the finite elements against a Ritz
// solution on ξ² … ξ⁹ with the integrals in closed form here — m_ij = μL/(i+j+1),
// k_ij = EI i(i−1) j(j−1) / (L³ (i+j−3)), and the centrifugal tension
// N = μΩ² (R (L − x) + (L² − x²)/2) giving μΩ² i j [R (1/(i+j−1) − 1/(i+j)) + L/2 (1/(i+j−1) − 1/(i+j+1))].
// In the plane of rotation the lateral field −Ω² μ w lowers every ω² by exactly Ω² (to round-off, 1e-7).
TEST(Beam, SpinningBeamStiffensAndSoftensInPlane) {
  auto beam = uniform();
  beam.rotor_speed = 12.0 * scale();
  beam.root_radius = 0.1 * length;
  const double spin = beam.rotor_speed * beam.rotor_speed, radius = beam.root_radius;
  constexpr int terms = 8;
  Eigen::MatrixXd mass(terms, terms), stiffness(terms, terms);
  for (int a = 0; a < terms; ++a) {
    for (int b = 0; b < terms; ++b) {
      const double i = a + 2, j = b + 2;
      mass(a, b) = mu * length / (i + j + 1.0);
      stiffness(a, b) = ei * i * (i - 1.0) * j * (j - 1.0) / (std::pow(length, 3) * (i + j - 3.0)) +
                        mu * spin * i * j *
                            (radius * (1.0 / (i + j - 1.0) - 1.0 / (i + j)) +
                             0.5 * length * (1.0 / (i + j - 1.0) - 1.0 / (i + j + 1.0)));
    }
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ritz(stiffness, mass, Eigen::EigenvaluesOnly);
  const auto flap = tdsim::beam_modes(beam, 2);
  for (int m = 0; m < 2; ++m) {
    const double omega = std::sqrt(ritz.eigenvalues()[m]);
    EXPECT_NEAR(flap.frequencies[m], omega, 1e-4 * omega) << m;
    EXPECT_NEAR(tdsim::assumed_modes(beam, monomials()).frequencies[m], omega, 1e-4 * omega) << m;
  }
  EXPECT_GT(flap.frequencies[0], 3.0 * tdsim::beam_modes(uniform(), 1).frequencies[0]);
  beam.in_plane_of_rotation = true;
  const auto edge = tdsim::beam_modes(beam, 2);
  for (int m = 0; m < 2; ++m) {
    EXPECT_NEAR(edge.frequencies[m] * edge.frequencies[m], flap.frequencies[m] * flap.frequencies[m] - spin,
                1e-7 * flap.frequencies[m] * flap.frequencies[m])
        << m;
  }
}

// The finite-element modes as assumed modes give back their own frequencies (the Rayleigh quotient
// of an eigenvector), and interpolate the shape between the nodes as the elements do.
TEST(Beam, FiniteElementModesAsAssumedModes) {
  auto beam = uniform();
  beam.tip = {0.5 * mu * length, 1.0, 1.0e5};
  beam.axial_gravity = 9.81;
  const auto modes = tdsim::beam_modes(beam, 2);
  const std::vector shapes{tdsim::ModeShape::finite_element(modes, 0, length),
                           tdsim::ModeShape::finite_element(modes, 1, length)};
  const auto assumed = tdsim::assumed_modes(beam, shapes);
  for (int m = 0; m < 2; ++m) EXPECT_NEAR(assumed.frequencies[m], modes.frequencies[m], 1e-6 * modes.frequencies[m]);
  EXPECT_NEAR(shapes[0].value(1.0), 1.0, 1e-12);
  EXPECT_NEAR(shapes[0].value(0.0), 0.0, 1e-12);
  EXPECT_NEAR(shapes[0].slope(modes.x[7] / length), modes.slope(7, 0) * length, 1e-9);
}

TEST(Beam, BadPropertiesAreRefused) {
  const auto message = [](const tdsim::Beam& beam) {
    try {
      tdsim::beam_modes(beam, 1);
    } catch (const meshes::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto beam = uniform();
  beam.stations[1].stiffness = -1.0;
  EXPECT_NE(message(beam).find("station 2 (fraction 1) needs a positive mass per length and stiffness"),
            std::string::npos)
      << message(beam);
  beam = uniform();
  beam.stations.insert(beam.stations.begin() + 1, {0.7, mu, ei});
  beam.stations.insert(beam.stations.begin() + 2, {0.4, mu, ei});
  EXPECT_NE(message(beam).find("uniform: station 3 (fraction 0.4) does not follow station 2 (fraction 0.7)"),
            std::string::npos)
      << message(beam);
  beam = uniform();
  beam.stations.back().fraction = 0.9;
  EXPECT_NE(message(beam).find("must run from fraction 0 (the root) to 1 (the tip)"), std::string::npos);
  beam = uniform();
  beam.axial_gravity = 1.0e4;
  EXPECT_NE(message(beam).find("uniform: the axial load buckles the beam"), std::string::npos) << message(beam);
}

// The NREL 5 MW members of examples/nrel5mw, converted from the OpenFAST r-test ElastoDyn decks: the
// land-based tower (tower-land.yaml) carrying the rotor and nacelle as one rigid body, under gravity,
// and a blade (turbine.yaml), parked and at 12.1 rpm.
namespace {

constexpr double hz = 0.5 / std::numbers::pi;

tdsim::TurbineDefinition land_turbine() {
  const auto dir = test::source_dir() / "examples" / "nrel5mw";
  return tdsim::read_turbine_file(dir / "turbine.yaml", dir / "tower-land.yaml");
}

std::vector<tdsim::ModeShape> finite_element_shapes(const tdsim::BeamModes& modes, int count, double length) {
  std::vector<tdsim::ModeShape> out;
  for (int m = 0; m < count; ++m) out.push_back(tdsim::ModeShape::finite_element(modes, m, length));
  return out;
}

}  // namespace

// The tower's first fore-aft and side-side frequencies within 3 % of FAST's full-system values of
// Jonkman et al. 2009 (NREL/TP-500-38060), table 9-1: 0.3240 and 0.3120 Hz (here the rotor is rigid;
// the whole system's modes come with the elastic tree). ElastoDyn's polynomial shapes, as assumed
// modes on the same properties, give first frequencies at or above the beam's (Rayleigh's principle)
// within 5 %.
TEST(Beam, Nrel5mwFrequencies) {
  const auto turbine = land_turbine();
  const double reference[] = {0.3240, 0.3120};
  for (const bool fore_aft : {true, false}) {
    const auto beam = turbine.tower_beam(fore_aft, 9.80665);
    const double omega = tdsim::beam_modes(beam, 1).frequencies[0];
    const auto& plane = fore_aft ? turbine.tower_structure->fore_aft : turbine.tower_structure->side_side;
    const double elastodyn = tdsim::assumed_modes(beam, plane.mode_shapes).frequencies[0];
    fmt::print("tower {}: {:.4f} Hz (FAST {:.4f}), ElastoDyn's shapes {:.4f} Hz\n", fore_aft ? "fore-aft" : "side-side",
               omega * hz, reference[fore_aft ? 0 : 1], elastodyn * hz);
    EXPECT_NEAR(omega * hz, reference[fore_aft ? 0 : 1], 0.03 * reference[fore_aft ? 0 : 1]);
    EXPECT_GE(elastodyn, omega * (1.0 - 1e-9));
    EXPECT_LT(elastodyn, 1.05 * omega);
  }
  for (const double rpm : {0.0, 12.1}) {
    for (const bool flap : {true, false}) {
      const auto beam = turbine.blade_beam(flap, rpm * std::numbers::pi / 30.0);
      const double omega = tdsim::beam_modes(beam, 1).frequencies[0];
      const auto& plane = flap ? turbine.blade_structure->flap : turbine.blade_structure->edge;
      const double elastodyn = tdsim::assumed_modes(beam, plane.mode_shapes).frequencies[0];
      fmt::print("blade {} at {} rpm: {:.4f} Hz, ElastoDyn's shapes {:.4f} Hz\n", flap ? "flap" : "edge", rpm,
                 omega * hz, elastodyn * hz);
      EXPECT_GE(elastodyn, omega * (1.0 - 1e-9));
      EXPECT_LT(elastodyn, 1.05 * omega);
    }
  }
}

// Static loads on the tower (no gravity) and on a blade: the beam's tip deflection against the
// unit-load integrals, ∫ P (L − x)² / EI dx for a tip force and ∫ q (L − x)³ / 2EI dx for a uniform
// load (Simpson on 20,000 intervals here), within 2 % (5e-5 measured). The two lowest beam modes as
// assumed modes (as tdsim carries them): the tower top's deflection within 2 %, a blade's under a
// uniform load within 2 %; a blade's under a tip force they miss by 6.4 % (the soft tip's curvature
// needs the higher modes: 3.0 % with three, 0.8 % with six), as ElastoDyn's two polynomials do, by 8.3 %.
TEST(Beam, Nrel5mwStaticLoads) {
  const auto turbine = land_turbine();
  struct Case {
    std::string label;
    tdsim::Beam beam;
    double force, load;
    const tdsim::BendingPlane& plane;
    double modal_tolerance;
  };
  const std::vector<Case> cases{
      {"tower top, fore-aft", turbine.tower_beam(true, 0.0), 1.0e5, 0.0, turbine.tower_structure->fore_aft, 0.02},
      {"blade, uniform flapwise", turbine.blade_beam(true, 0.0), 0.0, 1.0e3, turbine.blade_structure->flap, 0.02},
      {"blade tip, flapwise", turbine.blade_beam(true, 0.0), 1.0e4, 0.0, turbine.blade_structure->flap, 0.07}};
  for (const auto& c : cases) {
    const double length = c.beam.length;
    const int intervals = 20000;
    double integral = 0.0;
    for (int i = 0; i <= intervals; ++i) {
      const double x = length * i / intervals, arm = length - x;
      const double simpson = (i == 0 || i == intervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      integral += simpson * (c.force * arm * arm + 0.5 * c.load * arm * arm * arm) / c.beam.stiffness(x);
    }
    integral *= length / intervals / 3.0;
    const double beam = tdsim::beam_tip_deflection(c.beam, c.force, c.load);
    const auto modes = tdsim::beam_modes(c.beam, 2);
    const double modal =
        tdsim::assumed_modes(c.beam, finite_element_shapes(modes, 2, length)).tip_deflection(c.force, c.load);
    const double elastodyn = tdsim::assumed_modes(c.beam, c.plane.mode_shapes).tip_deflection(c.force, c.load);
    fmt::print("{}: {:.5f} m (unit load), {:.5f} m (beam), {:.5f} m (two modes), {:.5f} m (ElastoDyn's shapes)\n",
               c.label, integral, beam, modal, elastodyn);
    EXPECT_NEAR(beam, integral, 0.02 * integral) << c.label;
    EXPECT_NEAR(modal, beam, c.modal_tolerance * beam) << c.label;
  }
}
