// Frames along a chain of joints (tdsim/structure/frame_chain.hpp): the platform and a WEC's hinge
// as a chain give the rigid-body tree's Jacobian and J̇ q̇ (closed forms, an independent route), and an
// elastic station with foreshortening under a yawing, spinning pair of hinges gives the rates of its
// exact poses by finite differences.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "../meshes/helpers.hpp"
#include "shapefn/kinematics.hpp"
#include "tdsim/structure.hpp"
#include "tdsim/structure/frame_chain.hpp"

namespace {

/// The platform's motion from the world: origin at the reference point r moved by q₀…₂, turned by
/// the rotation vector q₃…₅.
tdsim::LocalMotion platform(int dofs, const Eigen::Vector3d& reference) {
  tdsim::LocalMotion m;
  m.offset = reference;
  m.translation = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, dofs);
  m.rotation = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, dofs);
  m.translation.leftCols<3>().setIdentity();
  m.rotation.middleCols<3>(3).setIdentity();
  return m;
}

/// A hinge about `axis` through `point` (the parent's axes) on DOF `dof`.
tdsim::LocalMotion hinge(int dofs, const Eigen::Vector3d& point, const Eigen::Vector3d& axis, int dof) {
  tdsim::LocalMotion m;
  m.offset = point;
  m.translation = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, dofs);
  m.rotation = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, dofs);
  m.rotation.col(dof) = axis;
  return m;
}

}  // namespace

TEST(FrameChain, PlatformAndHingeAreTheRigidBodyTree) {
  const auto s = meshes::load_substructure(test::source_dir() / "examples/windwec/substructure-pitching.yaml");
  const tdsim::Structure structure(s, {});
  Eigen::VectorXd q(7), v(7);
  q << 1.0, -2.0, 0.5, 0.3, -0.4, 0.7, 0.6;
  v << 0.3, 0.1, -0.2, 0.05, 0.08, -0.03, 0.2;
  const Eigen::Vector3d r = s.reference_point, x(20.0, 1.0, -1.5);
  const auto body = compose(tdsim::FrameMotion::world(7), platform(7, r), q, v);
  const auto& joint = *s.components[1].joint;
  const auto wec = compose(body, hinge(7, joint.point - r, joint.axis, 6), q, v);
  for (const auto& [component, point] :
       {std::pair{0, point_of(body, x - r)}, std::pair{1, point_of(wec, x - joint.point)}}) {
    EXPECT_LT((point.origin - structure.position(component, q, x)).norm(), 1e-10) << component;
    EXPECT_LT((point.jacobian - structure.jacobian(component, q, x)).norm(), 1e-10) << component;
    EXPECT_LT((point.bias - structure.bias_acceleration(component, q, v, x)).norm(), 1e-10) << component;
  }
}

// Platform → a tower station (two fore-aft and two side-side modes: deflections B, slopes A, and the
// foreshortening S along the tower) → the nacelle yawing about the tower's axis → the rotor turning
// about a tilted shaft, at a large offset: J v against the central differences of the exact poses
// (velocity and angular velocity), J̇ v against the central difference of J along v.
TEST(FrameChain, ElasticStationUnderHingesGivesTheRatesOfItsPoses) {
  constexpr int n = 12;  // 6 platform, 4 tower, yaw, azimuth
  tdsim::LocalMotion station;
  station.offset = {0.0, 0.0, 87.6};
  station.translation = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n);
  station.rotation = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n);
  station.translation.block<1, 2>(0, 6) << 1.0, 1.0;   // fore-aft modes: x at the top
  station.translation.block<1, 2>(1, 8) << 1.0, 1.0;   // side-side: y
  station.rotation.block<1, 2>(1, 6) << 0.025, -0.08;  // fore-aft slopes turn about +y
  station.rotation.block<1, 2>(0, 8) << -0.024, 0.07;  // side-side slopes about −x
  station.shortening_axis = Eigen::Vector3d::UnitZ();
  station.shortening = Eigen::MatrixXd::Zero(n, n);
  station.shortening.block<2, 2>(6, 6) << -0.013, 0.004, 0.004, -0.09;
  station.shortening.block<2, 2>(8, 8) << -0.012, 0.003, 0.003, -0.08;
  const auto yaw = hinge(n, {0.0, 0.0, 0.0}, Eigen::Vector3d::UnitZ(), 10);
  const double tilt = -5.0 * std::numbers::pi / 180.0;
  const auto spin = hinge(n, {-5.0, 0.0, 2.4}, {std::cos(tilt), 0.0, std::sin(tilt)}, 11);
  Eigen::VectorXd q(n), v(n);
  q << 0.8, -0.5, 0.3, 0.05, -0.1, 0.2, 1.5, -0.4, 0.7, 0.2, 0.3, 2.0;
  v << 0.3, 0.1, -0.2, 0.02, 0.04, -0.03, 0.5, -0.2, 0.3, 0.1, 0.05, 1.27;
  const Eigen::Vector3d blade_point(0.0, 0.0, 40.0);
  const auto motion = [&](const Eigen::VectorXd& at, const Eigen::VectorXd& rates) {
    auto f = compose(tdsim::FrameMotion::world(n), platform(n, {0.0, 0.0, 0.0}), at, rates);
    f = compose(f, station, at, rates);
    f = compose(f, yaw, at, rates);
    f = compose(f, spin, at, rates);
    return point_of(f, blade_point);
  };
  const auto p = motion(q, v);
  const double h = 1e-6;
  const auto ahead = motion(q + h * v, v), behind = motion(q - h * v, v);
  const Eigen::Vector3d velocity = (ahead.origin - behind.origin) / (2.0 * h);
  EXPECT_LT((p.jacobian.topRows<3>() * v - velocity).norm(), 1e-6 * velocity.norm());
  const Eigen::Matrix3d spin_matrix = (ahead.rotation - behind.rotation) / (2.0 * h) * p.rotation.transpose();
  const Eigen::Vector3d omega(spin_matrix(2, 1), spin_matrix(0, 2), spin_matrix(1, 0));
  EXPECT_LT((p.jacobian.bottomRows<3>() * v - omega).norm(), 1e-6 * omega.norm());
  const double k = 1e-5 / v.norm();
  const Eigen::Matrix<double, 6, 1> rate =
      (motion(q + k * v, v).jacobian - motion(q - k * v, v).jacobian) * v / (2.0 * k);
  EXPECT_LT((p.bias - rate).norm(), 1e-6 * rate.norm());
}
