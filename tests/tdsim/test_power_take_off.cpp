// The PTO component on its own: the linear, quadratic, friction and limited laws by hand, the force on
// its DOF only, its linearisation, and its power channel −F q̇ on the WindWEC pitching hinge.
#include <gtest/gtest.h>

#include <cmath>

#include "../meshes/helpers.hpp"
#include "component_harness.hpp"
#include "tdsim/pto/power_take_off.hpp"

namespace {

struct Hinge {
  tdsim::Structure structure{
      meshes::load_substructure(test::source_dir() / "examples/windwec/substructure-pitching.yaml"), {}};
  int dof = structure.dof_index("wec_ry", "test");
};

}  // namespace

TEST(PowerTakeOff, LawsAreTheHandComputedOnes) {
  tdsim::Pto law;
  law.damping = 1.0e6;
  law.stiffness = 2.0e5;
  law.quadratic_damping = 2.0e5;
  EXPECT_DOUBLE_EQ(tdsim::PowerTakeOffs::force(law, 0.1, 0.3), -1.0e6 * 0.3 - 2.0e5 * 0.1 - 2.0e5 * 0.09);
  EXPECT_DOUBLE_EQ(tdsim::PowerTakeOffs::force(law, 0.0, -0.3), 1.0e6 * 0.3 + 2.0e5 * 0.09);  // |q̇| q̇: odd
  law.force_limit = 5.0e5;
  EXPECT_DOUBLE_EQ(tdsim::PowerTakeOffs::force(law, 0.0, 1.0), -5.0e5);  // −1.2e6 limited
  EXPECT_DOUBLE_EQ(tdsim::PowerTakeOffs::force(law, 0.0, -1.0), 5.0e5);
  tdsim::Pto friction;
  friction.coulomb = 1.0e4;
  friction.coulomb_velocity = 0.01;
  EXPECT_DOUBLE_EQ(tdsim::PowerTakeOffs::force(friction, 0.0, 0.02), -1.0e4 * std::tanh(2.0));
}

TEST(PowerTakeOff, ActsOnItsDofAndReportsItsPower) {
  const Hinge hinge;
  tdsim::Pto law;
  law.damping = 1.146e9;
  law.quadratic_damping = 1.0e8;
  const tdsim::PowerTakeOffs pto(hinge.structure, {{hinge.dof, law}});
  ASSERT_EQ(pto.channels().size(), 1u);
  EXPECT_EQ(pto.channels()[0].name, "WEC1Pwr");
  const int n = hinge.structure.dof_count();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n);
  v[hinge.dof] = 0.02;
  v[4] = 0.01;  // the platform's pitch rate: not the PTO's
  const auto [f, power] = test::evaluate(pto, hinge.structure, q, v);
  const double expected = -1.146e9 * 0.02 - 1.0e8 * 0.02 * 0.02;
  EXPECT_DOUBLE_EQ(f[hinge.dof], expected);
  EXPECT_EQ((f - Eigen::VectorXd::Unit(n, hinge.dof) * expected).norm(), 0.0);
  EXPECT_DOUBLE_EQ(power[0], -expected * 0.02);
  tdsim::LinearModel m{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n), {}, {}};
  pto.add_linear(1.0, m);
  EXPECT_EQ(m.damping(hinge.dof, hinge.dof), 1.146e9);
  EXPECT_EQ(m.damping.sum(), 1.146e9);
}
