// The rigid-body tree against shapefn (an independent route to the same kinematics) and against
// finite differences of the exact positions.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "../meshes/helpers.hpp"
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
