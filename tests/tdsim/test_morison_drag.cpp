// Morison drag on its own, against strip forces computed by hand: ½ ρ C_d D L |u_n| u_n of one strip
// with the platform's motion, its moment about the reference point, dry strips and axial flow.
#include <gtest/gtest.h>

#include "component_harness.hpp"
#include "meshes/config.hpp"
#include "tdsim/hydro/morison_drag.hpp"

namespace {

constexpr double rho = 1025.0;

meshes::Substructure platform() {
  return meshes::parse_substructure(meshes::ConfigNode::load_string(
      "name: spar\nwater: {depth: inf}\ncomponents:\n  - name: platform\n    geometry: {type: cylinder, radius: 1.0, "
      "z_top: 5.0, z_bottom: -20.0}\n    panel_size: 1.0\n    mass: 1.0e6\n    cog: [0, 0, -10]\n    inertia: [1.0e8, "
      "1.0e8, 1.0e6, 0, 0, 0]\n",
      "test"));
}

Eigen::VectorXd generalized_force(const tdsim::MorisonDrag& drag, const tdsim::Structure& structure,
                                  const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  return test::evaluate(drag, structure, q, v).force;
}

}  // namespace

// A vertical member at x = 5 m from z = −5 to −15 m, one strip (centre z = −10, L = 10 m), D = 2 m,
// C_d = 1: ½ ρ C_d D L = 10,250 kg/m. Surging at 0.5 m/s: F = −10,250 · 0.5 · 0.5 = −2,562.5 N in x and
// a pitch moment (−10 ẑ) × F = 25,625 N m. Yawing at 0.1 rad/s: the strip moves at ω × (5, 0, −10) =
// (0, 0.5, 0): F = −2,562.5 N in y, moment (5, 0, −10) × F = (−25,625, 0, −12,812.5) N m.
TEST(MorisonDrag, StripForceAndMomentAreTheHandComputedOnes) {
  const tdsim::Structure structure(platform(), {});
  const tdsim::WaveField still(tdsim::Waves{}, 10.0, 0.0, INFINITY, 9.80665);
  const tdsim::DragMember member{{5.0, 0.0, -5.0}, {5.0, 0.0, -15.0}, 2.0, 1.0, 1};
  const tdsim::MorisonDrag drag(structure, still, {member}, rho);
  ASSERT_EQ(drag.strips().size(), 1u);
  EXPECT_DOUBLE_EQ(drag.strips()[0].coefficient, 10250.0);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
  v[0] = 0.5;
  Eigen::VectorXd expected(6);
  expected << -2562.5, 0, 0, 0, 25625.0, 0;
  EXPECT_LT((generalized_force(drag, structure, q, v) - expected).norm(), 1e-9 * expected.norm());
  v.setZero();
  v[5] = 0.1;
  expected << 0, -2562.5, 0, -25625.0, 0, -12812.5;
  EXPECT_LT((generalized_force(drag, structure, q, v) - expected).norm(), 1e-9 * expected.norm());
}

// A strip whose centre is above the MWL is dry; flow along a member's axis makes no drag.
TEST(MorisonDrag, DryStripsAndAxialFlowMakeNoForce) {
  const tdsim::Structure structure(platform(), {});
  const tdsim::WaveField still(tdsim::Waves{}, 10.0, 0.0, INFINITY, 9.80665);
  const tdsim::DragMember half_dry{{0.0, 0.0, 5.0}, {0.0, 0.0, -5.0}, 2.0, 1.0, 2};     // centres at +2.5, −2.5
  const tdsim::DragMember pontoon{{-5.0, 0.0, -10.0}, {5.0, 0.0, -10.0}, 2.0, 1.0, 4};  // along x
  EXPECT_EQ(tdsim::MorisonDrag(structure, still, {half_dry}, rho).strips().size(), 1u);
  EXPECT_EQ(tdsim::MorisonDrag::wave_sampling_count({half_dry, pontoon}), 3 * 5);
  const tdsim::MorisonDrag drag(structure, still, {pontoon}, rho);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
  v[0] = 1.0;
  EXPECT_LT(generalized_force(drag, structure, Eigen::VectorXd::Zero(6), v).norm(), 1e-9);
  v[0] = 0.0;
  v[1] = 1.0;  // across it: 4 strips of L = 2.5 m, ½ρ C_d D L = 2,562.5 kg/m each
  EXPECT_NEAR(generalized_force(drag, structure, Eigen::VectorXd::Zero(6), v)[1], -4 * 2562.5, 1e-6);
}
