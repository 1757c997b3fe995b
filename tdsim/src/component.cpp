#include "tdsim/component.hpp"

#include <fmt/format.h>

#include "meshes/error.hpp"

namespace tdsim {

void Component::save_discrete(const std::any& discrete, CheckpointWriter& out) const {
  (void)out;
  if (discrete.has_value())
    throw meshes::InputError(fmt::format("the {} cannot be checkpointed: its discrete state has no writer", name()));
}

void Component::load_discrete(CheckpointReader& in, std::any& discrete) const {
  (void)in;
  (void)discrete;
}

PlatformMotion PlatformMotion::at(const Structure& structure, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  PlatformMotion m;
  m.reference = structure.substructure().reference_point;
  m.translation = q.head<3>();
  m.rotation = rotation_matrix(q.segment<3>(3));
  m.left_jacobian = tdsim::left_jacobian(q.segment<3>(3));
  m.velocity = v.head<3>();
  m.omega = m.left_jacobian * v.segment<3>(3);
  return m;
}

void Loads::add_platform_wrench(const Eigen::Vector3d& force, const Eigen::Vector3d& moment) {
  // The platform's Jacobian at its reference point: [I 0; 0 J_l] on (translation, rotation vector).
  generalized_.head<3>() += force;
  generalized_.segment<3>(3) += context_.platform().left_jacobian.transpose() * moment;
}

void Loads::add_point_force(int component, const Eigen::Vector3d& rest, const Eigen::Vector3d& force) {
  generalized_.noalias() += context_.structure.jacobian(component, context_.q, rest).topRows<3>().transpose() * force;
}

}  // namespace tdsim
