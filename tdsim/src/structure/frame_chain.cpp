// Frames along a chain of joints (tdsim/structure/frame_chain.hpp). SI units.
#include "tdsim/structure/frame_chain.hpp"

#include <Eigen/Geometry>

#include "shapefn/kinematics.hpp"

namespace tdsim {

FrameMotion FrameMotion::world(int dofs) {
  FrameMotion f;
  f.jacobian = Jacobian::Zero(6, dofs);
  return f;
}

FrameMotion compose(const FrameMotion& parent, const LocalMotion& local, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& v) {
  const Eigen::Matrix3d& rp = parent.rotation;
  const Eigen::Vector3d theta = local.rotation * q, theta_rate = local.rotation * v;
  const Eigen::Matrix3d jl = left_jacobian(theta);
  // The local translation t = offset + B q + ½ (qᵀ S q) e and its rate (B + e (S q)ᵀ) v.
  Eigen::Matrix<double, 3, Eigen::Dynamic> rate_map = local.translation;
  Eigen::Vector3d t = local.offset + local.translation * q;
  double second = 0.0;  // vᵀ S v: the shortening's acceleration at q̈ = 0
  if (local.shortening.size() > 0) {
    const Eigen::VectorXd sq = local.shortening * q;
    t += 0.5 * q.dot(sq) * local.shortening_axis;
    rate_map += local.shortening_axis * sq.transpose();
    second = v.dot(local.shortening * v);
  }
  const Eigen::Vector3d r = rp * t, t_rate = rp * (rate_map * v);
  const Eigen::Vector3d omega_p = parent.jacobian.bottomRows<3>() * v;
  const Eigen::Vector3d alpha_p = parent.bias.tail<3>();
  FrameMotion c;
  c.rotation = rp * shapefn::rotation_matrix(theta);
  c.origin = parent.origin + r;
  c.jacobian = parent.jacobian;
  c.jacobian.topRows<3>() += -shapefn::cross_matrix(r) * parent.jacobian.bottomRows<3>() + rp * rate_map;
  c.jacobian.bottomRows<3>() += rp * jl * local.rotation;
  c.bias.head<3>() = parent.bias.head<3>() + alpha_p.cross(r) + omega_p.cross(omega_p.cross(r)) +
                     2.0 * omega_p.cross(t_rate) + second * (rp * local.shortening_axis);
  c.bias.tail<3>() =
      alpha_p + omega_p.cross(rp * (jl * theta_rate)) + rp * (left_jacobian_derivative(theta, theta_rate) * theta_rate);
  return c;
}

FrameMotion point_of(const FrameMotion& frame, const Eigen::Vector3d& local, const Eigen::VectorXd& v) {
  // The point's velocity v_o + ω × s and acceleration a_o + α × s + ω × (ω × s), s = R x.
  FrameMotion p = frame;
  const Eigen::Vector3d s = frame.rotation * local;
  const Eigen::Vector3d omega = frame.jacobian.bottomRows<3>() * v;
  p.origin = frame.origin + s;
  p.jacobian.topRows<3>() -= shapefn::cross_matrix(s) * frame.jacobian.bottomRows<3>();
  p.bias.head<3>() += frame.bias.tail<3>().cross(s) + omega.cross(omega.cross(s));
  return p;
}

}  // namespace tdsim
