// The hydrodynamic components on their own (no files), on a 6-mode database built in memory with
// A, B and X linear in ω between two frequencies: hydrostatics F0 − C q; the constant radiation
// −A(ω_c) q̈ (in the mass) − B(ω_c) q̇, its linearisation A(ω_c), B(ω_c); the wave excitation, which
// in still water loads nothing and linearises to X(ω, β) interpolated as the database says.
#include <gtest/gtest.h>

#include "component_harness.hpp"
#include "meshes/config.hpp"
#include "tdsim/hydro/hydrostatics.hpp"
#include "tdsim/hydro/radiation/memory.hpp"
#include "tdsim/hydro/wave_excitation.hpp"

namespace {

tdsim::Structure spar() {
  return tdsim::Structure(meshes::parse_substructure(meshes::ConfigNode::load_string(
                              "name: spar\nwater: {depth: inf}\ncomponents:\n  - name: platform\n    geometry: {type: "
                              "cylinder, radius: 1.0, z_top: 5.0, z_bottom: -20.0}\n    panel_size: 1.0\n    mass: "
                              "1.0e6\n    cog: [0, 0, -10]\n    inertia: [1.0e8, 1.0e8, 1.0e6, 0, 0, 0]\n",
                              "test")),
                          {});
}

/// A(ω) = (1 + ω) A₀, B(ω) = ω B₀, X(ω) = (1 + i) ω X₀ at ω = 0.5 and 1.5 rad/s, heading 0 only.
tdsim::HydroDatabase database() {
  tdsim::HydroDatabase db;
  for (int k = 0; k < 6; ++k) db.modes.push_back({tdsim::rigid_dof_names[std::size_t(k)], k >= 3});
  db.omega = Eigen::Vector2d(0.5, 1.5);
  const Eigen::MatrixXd a0 = Eigen::VectorXd::LinSpaced(6, 1.0e5, 6.0e5).asDiagonal();
  const Eigen::MatrixXd b0 = Eigen::VectorXd::LinSpaced(6, 1.0e4, 6.0e4).asDiagonal();
  const Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(6, 1.0e3, 6.0e3);
  for (double w : {0.5, 1.5}) {
    db.added_mass.push_back((1.0 + w) * a0);
    db.damping.push_back(w * b0);
    db.excitation.push_back((std::complex<double>(1.0, 1.0) * w * x0).cast<std::complex<double>>());
  }
  db.added_mass_infinite = a0;
  db.headings_deg = Eigen::VectorXd::Zero(1);
  db.hydrostatic_stiffness = Eigen::MatrixXd::Identity(6, 6) * 2.0e5;
  return db;
}

tdsim::LinearModel zero_model() {
  return {Eigen::MatrixXd::Zero(6, 6), Eigen::MatrixXd::Zero(6, 6), Eigen::MatrixXd::Zero(6, 6),
          Eigen::VectorXcd::Zero(6), Eigen::VectorXd::Zero(6)};
}

}  // namespace

TEST(HydroComponents, HydrostaticsIsBuoyancyLessStiffness) {
  const auto structure = spar();
  Eigen::VectorXd f0 = Eigen::VectorXd::Zero(6), q = Eigen::VectorXd::LinSpaced(6, 0.1, 0.6);
  f0[2] = 1.0e7;
  const Eigen::MatrixXd c = Eigen::MatrixXd::Identity(6, 6) * 2.0e5;
  const tdsim::Hydrostatics hydrostatics(f0, c);
  const Eigen::VectorXd expected = f0 - 2.0e5 * q;
  EXPECT_LT((test::evaluate(hydrostatics, structure, q, Eigen::VectorXd::Zero(6)).force - expected).norm(),
            1e-12 * expected.norm());
  auto m = zero_model();
  hydrostatics.add_linear(1.0, m);
  EXPECT_EQ(m.stiffness, c);
}

TEST(HydroComponents, ConstantRadiationIsTheDatabaseAtItsFrequency) {
  const auto structure = spar();
  const auto db = database();
  const tdsim::ConstantRadiation radiation(db, 1.0);  // halfway: A = 2 A₀, B = B₀
  const Eigen::VectorXd v = Eigen::VectorXd::Constant(6, 0.5);
  const Eigen::VectorXd expected = -0.5 * Eigen::VectorXd::LinSpaced(6, 1.0e4, 6.0e4);
  EXPECT_LT((test::evaluate(radiation, structure, Eigen::VectorXd::Zero(6), v).force - expected).norm(),
            1e-9 * expected.norm());
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(6, 6);
  radiation.add_mass(mass);
  EXPECT_NEAR(mass(5, 5), 2.0 * 6.0e5, 1e-6);
  auto m = zero_model();
  radiation.add_linear(0.7, m);  // constant: the same A and B at any ω
  EXPECT_EQ(m.mass, mass);
  EXPECT_NEAR(m.damping(0, 0), 1.0e4, 1e-9);
}

TEST(HydroComponents, WaveExcitationInStillWaterLoadsNothingAndLinearisesToX) {
  const auto structure = spar();
  const auto db = database();
  const tdsim::WaveField still(tdsim::Waves{}, 10.0, 0.0, INFINITY, 9.80665);
  const tdsim::WaveExcitation excitation(still, db);
  EXPECT_EQ(test::evaluate(excitation, structure, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), 3.0).force.norm(),
            0.0);
  auto m = zero_model();
  excitation.add_linear(1.0, m);
  EXPECT_NEAR(std::abs(m.excitation[5] - std::complex<double>(6.0e3, 6.0e3)), 0.0, 1e-6);
}
