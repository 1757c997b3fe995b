// The rigid-body tree against shapefn (an independent route to the same kinematics) and against
// finite differences of the exact positions.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <numbers>

#include "../meshes/helpers.hpp"
#include "meshes/error.hpp"
#include "shapefn/kinematics.hpp"
#include "tdsim/structure.hpp"

namespace {

meshes::Substructure windwec(const std::string& which) {
  return meshes::load_substructure(test::source_dir() / ("examples/windwec/substructure-" + which + ".yaml"));
}

tdsim::Attachment rna() {
  tdsim::Attachment a;
  a.name = "rna";
  a.mass.mass = 350000.0;
  a.mass.cog = {-0.3, 0.0, 89.5};
  a.mass.inertia = Eigen::Vector3d(4.4e7, 2.3e7, 2.6e7).asDiagonal();
  return a;
}

// A WindWEC pitching state (6 + 1 DOFs) far from rest: metres, radians and their rates.
std::pair<Eigen::VectorXd, Eigen::VectorXd> large_offset_state() {
  Eigen::VectorXd q(7), v(7);
  q << 1.0, -2.0, 0.5, 0.3, -0.4, 0.7, 0.6;
  v << 0.3, 0.1, -0.2, 0.05, 0.08, -0.03, 0.2;
  return {q, v};
}

}  // namespace

TEST(Structure, MassMatrixAtRestIsShapefnsPlusTheAttachments) {
  for (const std::string which : {"pitching", "heaving"}) {
    const auto s = windwec(which);
    const tdsim::Structure structure(s, {rna()});
    const auto modes = shapefn::joint_modes(s);
    Eigen::MatrixXd expected = shapefn::substructure_mass_matrix(s, modes);
    expected.topLeftCorner<6, 6>() += shapefn::rigid_mass_matrix(rna().mass, s.reference_point);
    const Eigen::MatrixXd m = structure.mass_matrix(Eigen::VectorXd::Zero(structure.dof_count()));
    EXPECT_LT((m - expected).norm(), 1e-10 * expected.norm()) << which;
  }
}

TEST(Structure, GravityStiffnessAtRestIsShapefns) {
  const auto s = windwec("pitching");
  const tdsim::Structure structure(s, {});
  const Eigen::MatrixXd expected = shapefn::gravity_stiffness(s, shapefn::joint_modes(s));
  const Eigen::MatrixXd k = structure.gravity_stiffness(Eigen::VectorXd::Zero(structure.dof_count()));
  EXPECT_LT((k - expected).norm(), 1e-6 * expected.norm());
}

// Velocities from J equal the finite-difference rate of the exact positions at a large offset, and the
// angular rows are the rigid rotation rate of the body (v(x₂) − v(x₁) = ω × (X₂ − X₁)).
TEST(Structure, JacobianIsTheRateOfTheExactPositions) {
  const auto s = windwec("pitching");
  const tdsim::Structure structure(s, {});
  const auto [q, v] = large_offset_state();
  const double h = 1e-6;
  for (int component : {0, 1}) {
    const Eigen::Vector3d x1(20.0, 1.0, -1.5), x2(18.0, -1.0, 0.5);
    const auto velocity = [&](const Eigen::Vector3d& x) {
      return Eigen::Vector3d(
          (structure.position(component, q + h * v, x) - structure.position(component, q - h * v, x)) / (2 * h));
    };
    const auto j1 = structure.jacobian(component, q, x1), j2 = structure.jacobian(component, q, x2);
    EXPECT_LT((j1.topRows<3>() * v - velocity(x1)).norm(), 1e-7);
    const Eigen::Vector3d omega = j1.bottomRows<3>() * v;
    EXPECT_LT((j2.bottomRows<3>() * v - omega).norm(), 1e-12);
    const Eigen::Vector3d arm = structure.position(component, q, x2) - structure.position(component, q, x1);
    EXPECT_LT((j2.topRows<3>() * v - j1.topRows<3>() * v - omega.cross(arm)).norm(), 1e-9);
  }
}

// A torque-free body: dynamics() gives M q̈ = −(gyroscopic terms) − gravity, and with q̈ from it the
// rate of the kinetic energy is the power of gravity alone (the velocity terms do no work).
TEST(Structure, VelocityTermsDoNoWork) {
  const auto s = windwec("pitching");
  const tdsim::Structure structure(s, {rna()});
  Eigen::VectorXd q(7), v(7);
  q << 0.5, 0.2, -0.1, 0.2, -0.3, 0.4, 0.3;
  v << 0.2, -0.1, 0.1, 0.1, 0.2, -0.15, 0.3;
  Eigen::MatrixXd m;
  Eigen::VectorXd f;
  structure.dynamics(q, v, m, f);
  const Eigen::VectorXd a = m.llt().solve(f);
  const double h = 1e-5;
  const double dkinetic =
      (structure.kinetic_energy(q + h * v, v + h * a) - structure.kinetic_energy(q - h * v, v - h * a)) / (2 * h);
  const double gravity_power = structure.gravity_force(q).dot(v);
  EXPECT_NEAR(dkinetic, gravity_power, 1e-6 * std::abs(gravity_power));
}

// The closed-form J̇ q̇ against two independent routes at a large offset: the central difference of
// J along q̇, and (for the point) the second difference of the exact positions along a path with q̈ = 0.
TEST(Structure, BiasAccelerationIsTheRateOfTheJacobian) {
  const auto s = windwec("pitching");
  const tdsim::Structure structure(s, {});
  auto [q, v] = large_offset_state();
  const Eigen::Vector3d x(20.0, 1.0, -1.5);
  // The central difference of J along q̇, times q̇.
  const auto jacobian_rate = [&](int component) -> Eigen::Matrix<double, 6, 1> {
    const double h = 1e-5 / v.norm();
    return (structure.jacobian(component, q + h * v, x) - structure.jacobian(component, q - h * v, x)) * v / (2 * h);
  };
  for (int component : {0, 1}) {
    const Eigen::Matrix<double, 6, 1> bias = structure.bias_acceleration(component, q, v, x);
    const Eigen::Matrix<double, 6, 1> difference = jacobian_rate(component);
    EXPECT_LT((bias - difference).norm(), 1e-7 * difference.norm()) << component;
    const double k = 1e-3;
    const Eigen::Vector3d second =
        (structure.position(component, q + k * v, x) - 2.0 * structure.position(component, q, x) +
         structure.position(component, q - k * v, x)) /
        (k * k);
    EXPECT_LT((bias.head<3>() - second).norm(), 1e-5 * second.norm()) << component;
  }
  // At small rotations (the series branch of D J_l).
  q.segment<3>(3) << 1e-3, -2e-3, 5e-4;
  q(6) = 1e-3;
  for (int component : {0, 1}) {
    const Eigen::Matrix<double, 6, 1> difference = jacobian_rate(component);
    EXPECT_LT((structure.bias_acceleration(component, q, v, x) - difference).norm(), 1e-7 * difference.norm())
        << component;
  }
}

namespace {

const std::string hull_mass =
    "    mass: 4.0e6\n    cog: [6, 0, -15]\n    inertia: [2.0e9, 2.5e9, 1.0e9, 0, 1.0e8, 0]\n";
const std::string column_mass = "    mass: 1.0e6\n    cog: [30, 0, -10]\n    inertia: [3.0e8, 3.0e8, 5.0e7, 0, 0, 0]\n";
const std::string float_mass =
    "    mass: 180000\n    cog: [50, 0, -1.5]\n    inertia: [4.87e7, 4.87e7, 3.0e6, 0, 0, 0]\n";

// A one-body semi-submersible: a hull, a column fixed to it (no joint; left out when `column` is
// false) and the WindWEC float hinged on the column, with the mass properties given as YAML lines.
meshes::Substructure semisub(const std::string& hull, const std::string& column, const std::string& wec,
                             bool with_column = true) {
  return test::substructure_from(
      "name: semisub\nwater: {depth: 200}\ncomponents:\n"
      "  - name: hull\n    geometry: {type: cylinder, radius: 6, z_top: 10, z_bottom: -20}\n    panel_size: 2\n" +
      hull +
      (with_column ? "  - name: column\n    geometry: {type: cylinder, radius: 4, z_top: 10, z_bottom: -15}\n"
                     "    position: [30, 0, 0]\n    panel_size: 2\n" +
                         column
                   : "") +
      "  - name: wec\n    geometry: {type: frustum, r_top: 5.04, r_bottom: 4.904, z_top: 1.0, z_bottom: -2.375}\n"
      "    position: [50, 0, 0]\n    panel_size: 0.6\n" +
      wec + "    joint: {type: hinge, point: [34, 0, 2.0], axis: [0, 1, 0]}\n");
}

std::string refusal(const meshes::Substructure& s) {
  try {
    const tdsim::Structure structure(s, {rna()});
  } catch (const meshes::InputError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

// A massless component of the platform's body is geometry only: the mass matrix (at rest and far
// from it) is the one with its body's mass on any one component, or without the component at all,
// and at rest shapefn's, which sums the components one by one where tdsim merges the platform's body.
TEST(Structure, MasslessComponentOfThePlatformsBodyIsGeometryOnly) {
  const auto q0 = Eigen::VectorXd::Zero(7);
  const auto [q, v] = large_offset_state();
  const auto matrices = [&](const meshes::Substructure& s) {
    const tdsim::Structure structure(s, {rna()});
    return std::pair{structure.mass_matrix(q0), structure.mass_matrix(q)};
  };
  const auto [rest, moved] = matrices(semisub(hull_mass, "", float_mass, false));
  for (const auto& s : {semisub(hull_mass, "", float_mass), semisub("", hull_mass, float_mass)}) {
    const auto [m0, m] = matrices(s);
    EXPECT_LT((m0 - rest).norm(), 1e-12 * rest.norm());
    EXPECT_LT((m - moved).norm(), 1e-12 * moved.norm());
    Eigen::MatrixXd expected = shapefn::substructure_mass_matrix(s, shapefn::joint_modes(s));
    expected.topLeftCorner<6, 6>() += shapefn::rigid_mass_matrix(rna().mass, s.reference_point);
    EXPECT_LT((m0 - expected).norm(), 1e-12 * expected.norm());
  }
  const auto both = semisub(hull_mass, column_mass, float_mass);
  Eigen::MatrixXd expected = shapefn::substructure_mass_matrix(both, shapefn::joint_modes(both));
  expected.topLeftCorner<6, 6>() += shapefn::rigid_mass_matrix(rna().mass, both.reference_point);
  EXPECT_LT((matrices(both).first - expected).norm(), 1e-12 * expected.norm());
}

// Without mass a WEC's mode has no inertia, and a platform's body without mass none in its six DOFs
// that the WECs do not give: one sentence each.
TEST(Structure, RefusesABodyWithoutMass) {
  const auto wec = refusal(semisub(hull_mass, "", ""));
  EXPECT_NE(wec.find("test.yaml:"), std::string::npos) << wec;
  EXPECT_NE(wec.find("component 'wec' is on its own joint and has no mass, cog and inertia: its generalized modes "
                     "would have zero inertia"),
            std::string::npos)
      << wec;
  const auto platform = refusal(semisub("", "", float_mass));
  EXPECT_NE(platform.find("the platform's rigid body ('hull', 'column': the platform and the components without a "
                          "joint) has no mass"),
            std::string::npos)
      << platform;
  const auto none = refusal(semisub("", "", ""));
  EXPECT_NE(none.find("test.yaml: no component has mass, cog and inertia"), std::string::npos) << none;
  for (const auto& message : {wec, platform, none}) EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

// Flexible modes follow the joints as DOFs of their own: the mass matrix is the rigid tree's with the
// modal mass as a separate block (no rigid-body kinematics, so no coupling), at rest and far from it;
// their force is −K q − D q̇ and the potential energy holds ½ qᵀ K q.
TEST(Structure, FlexibleModesAreABlockBesideTheTree) {
  const auto s = windwec("pitching");
  tdsim::FlexibleModes flexible;
  flexible.names = {"bend1", "bend2"};
  flexible.mass = Eigen::Matrix2d{{5.0e4, 1.0e4}, {1.0e4, 3.0e4}};
  flexible.stiffness = Eigen::Matrix2d{{2.0e6, -3.0e5}, {-3.0e5, 6.0e6}};
  flexible.damping = Eigen::Matrix2d{{1.0e3, 0.0}, {0.0, 2.0e3}};
  const tdsim::Structure rigid(s, {rna()}), structure(s, {rna()}, flexible);
  ASSERT_EQ(structure.dof_count(), 9);
  EXPECT_EQ(structure.first_flexible_dof(), 7);
  EXPECT_EQ(structure.dof_names().back(), "bend2");
  EXPECT_FALSE(structure.dof_is_rotation(7));
  const auto [q7, v7] = large_offset_state();
  Eigen::VectorXd q(9), v(9);
  q << q7, 0.2, -0.1;
  v << v7, 0.5, 0.3;
  Eigen::MatrixXd m, m_rigid;
  Eigen::VectorXd f, f_rigid;
  structure.dynamics(q, v, m, f);
  rigid.dynamics(q7, v7, m_rigid, f_rigid);
  EXPECT_LT((m.topLeftCorner(7, 7) - m_rigid).norm(), 1e-12 * m_rigid.norm());
  EXPECT_EQ(m.topRightCorner(7, 2).norm(), 0.0);
  EXPECT_EQ(m.bottomRightCorner(2, 2), flexible.mass);
  EXPECT_LT((f.head(7) - f_rigid).norm(), 1e-12 * f_rigid.norm());
  const Eigen::Vector2d expected = -flexible.stiffness * q.tail<2>() - flexible.damping * v.tail<2>();
  EXPECT_LT((f.tail<2>() - expected).norm(), 1e-12 * expected.norm());
  const double elastic = 0.5 * q.tail<2>().dot(flexible.stiffness * q.tail<2>());
  EXPECT_NEAR(structure.potential_energy(q) - rigid.potential_energy(q7), elastic, 1e-9 * elastic);
  EXPECT_EQ(structure.modal_stiffness().bottomRightCorner(2, 2), flexible.stiffness);
  EXPECT_EQ(structure.modal_damping().topLeftCorner(7, 7).norm(), 0.0);
}

// A rotor spinning at Ω on its shaft (x) while the platform pitches at q̇ (about y): Euler's equations
// give the gyroscopic moment (I_rotor + N J_gen) Ω q̇ about z that the platform must take (the
// generator, geared N:1, spins at N Ω); the hinge's DOF has the inertia I_rotor + N² J_gen; and the
// velocity terms do no work (they conserve the kinetic energy).
TEST(Structure, SpinningRotorOnAHingeGivesTheGyroscopicMoment) {
  const auto s = windwec("pitching");
  const double polar = 3.9e7, transverse = 2.0e7, gear = 97.0, generator = 534.116;
  // The rotor and the generator as carried frames on the shaft's hinge (x), the generator geared.
  const Eigen::Vector3d hinge(-5.0, 0.0, 90.0), shaft = Eigen::Vector3d::UnitX();
  tdsim::Superstructure carried;
  carried.dofs = {"GenDOF"};
  carried.rotation = {true};
  for (const double ratio : {1.0, gear}) {
    tdsim::CarriedFrame f;
    f.name = ratio == 1.0 ? "rotor" : "generator";
    f.offset = hinge;
    f.translation = Eigen::Vector3d::Zero();
    f.rotation = ratio * shaft;
    carried.frames.push_back(f);
  }
  meshes::MassProperties rotor;
  rotor.mass = 110000.0;
  rotor.cog = hinge;
  rotor.inertia = Eigen::Vector3d(polar, transverse, transverse).asDiagonal();
  meshes::MassProperties gen;
  gen.mass = 0.0;
  gen.cog = hinge;
  gen.inertia = Eigen::Vector3d(generator, 0.0, 0.0).asDiagonal();
  carried.bodies = {{"rotor", 0, rotor}, {"generator", 1, gen}};
  const tdsim::Structure structure(s, {rna()}, {}, {}, carried);
  ASSERT_EQ(structure.dof_count(), 8);
  EXPECT_EQ(structure.dof_names().back(), "GenDOF");
  EXPECT_EQ(structure.hydro_dof_count(), 7);
  const int dof = 7;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(8), v = Eigen::VectorXd::Zero(8);
  const double spin = 1.267, pitch_rate = 0.02;
  v[dof] = spin;
  v[4] = pitch_rate;
  Eigen::MatrixXd m;
  Eigen::VectorXd f;
  tdsim::Structure no_gravity(s, {rna()}, {}, 0.0, carried);
  no_gravity.dynamics(q, v, m, f);
  EXPECT_NEAR(m(dof, dof), polar + gear * gear * generator, 1e-6 * polar);
  EXPECT_NEAR(f[5], (polar + gear * generator) * spin * pitch_rate, 1e-9 * polar);
  // At an arbitrary state, free of gravity, the kinetic energy does not change along the motion.
  q << 1.0, -2.0, 0.5, 0.3, -0.4, 0.7, 0.6, 123.4;
  v << 0.3, 0.1, -0.2, 0.05, 0.08, -0.03, 0.2, 1.2;
  no_gravity.dynamics(q, v, m, f);
  const Eigen::VectorXd a = m.llt().solve(f);
  const double h = 1e-5;
  const double dkinetic =
      (no_gravity.kinetic_energy(q + h * v, v + h * a) - no_gravity.kinetic_energy(q - h * v, v - h * a)) / (2 * h);
  EXPECT_NEAR(dkinetic, 0.0, 1e-7 * no_gravity.kinetic_energy(q, v));
  // The rotor's points turn about the shaft through the hinge point.
  const Eigen::Vector3d tip = hinge + Eigen::Vector3d(0.0, 0.0, 60.0);
  Eigen::VectorXd turned = Eigen::VectorXd::Zero(8);
  turned[dof] = 0.5 * std::numbers::pi;
  EXPECT_TRUE(structure.carried_position(0, turned, tip).isApprox(hinge + Eigen::Vector3d(0, -60, 0), 1e-12));
}
