#include "shapefn/kinematics.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "meshes/error.hpp"

namespace shapefn {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

namespace {

// "x", "y", "z" for an axis along a coordinate axis (either sign), "" otherwise.
std::string axis_letter(const Eigen::Vector3d& axis) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::abs(axis[k]) - 1.0) < 1e-12) return std::string(1, "xyz"[k]);
  }
  return "";
}

}  // namespace

std::vector<GeneralizedMode> joint_modes(const meshes::Substructure& s) {
  using Type = meshes::Joint::Type;
  std::vector<GeneralizedMode> modes;
  for (int c = 1; c < static_cast<int>(s.components.size()); ++c) {
    const auto& component = s.components[c];
    if (!component.joint) continue;
    const auto& j = *component.joint;
    auto add = [&](const std::string& dof, ModeKind kind, const Eigen::Vector3d& axis) {
      modes.push_back({component.name + "_" + dof, kind, c, j.point, axis});
    };
    const std::string letter = axis_letter(j.axis);
    switch (j.type) {
      case Type::Hinge:
        add(letter.empty() ? "hinge" : "r" + letter, ModeKind::Rotation, j.axis);
        break;
      case Type::Slider:
        add(letter.empty() ? "slide" : letter, ModeKind::Translation, j.axis);
        break;
      case Type::Ball:
        for (int k = 0; k < 3; ++k) add(std::string("r") + "xyz"[k], ModeKind::Rotation, Eigen::Vector3d::Unit(k));
        break;
      case Type::Free:
        for (const auto& dof : j.dofs) {
          const bool rotation = dof.size() == 2;
          const int k = dof.back() - 'x';
          add(dof, rotation ? ModeKind::Rotation : ModeKind::Translation, Eigen::Vector3d::Unit(k));
        }
        break;
    }
  }
  return modes;
}

Eigen::Vector3d component_reference(const meshes::Substructure& s, int component) {
  return component == 0 ? s.reference_point : s.components.at(component).position;
}

Eigen::Vector3d mode_shape(const GeneralizedMode& mode, int component, const Eigen::Vector3d& x) {
  if (component != mode.component) return Eigen::Vector3d::Zero();
  return mode.kind == ModeKind::Translation ? mode.axis : Eigen::Vector3d(mode.axis.cross(x - mode.point));
}

Eigen::MatrixXd kinematic_map(const meshes::Substructure& s, const std::vector<GeneralizedMode>& modes, int component) {
  const int n = 6 + static_cast<int>(modes.size());
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(6, n);
  // Platform motion (ξ, α) about r_0 moves the reference point r_c by ξ + α × (r_c − r_0).
  const Eigen::Vector3d arm = component_reference(s, component) - s.reference_point;
  t.block<3, 3>(0, 0).setIdentity();
  t.block<3, 3>(0, 3) = -cross_matrix(arm);
  t.block<3, 3>(3, 3).setIdentity();
  for (int j = 0; j < static_cast<int>(modes.size()); ++j) {
    const auto& m = modes[j];
    if (m.component != component) continue;
    if (m.kind == ModeKind::Translation) {
      t.block<3, 1>(0, 6 + j) = m.axis;
    } else {
      // A rotation about the axis through p moves r_c by e × (r_c − p).
      t.block<3, 1>(0, 6 + j) = m.axis.cross(component_reference(s, component) - m.point);
      t.block<3, 1>(3, 6 + j) = m.axis;
    }
  }
  return t;
}

Eigen::Matrix<double, 6, 6> rigid_mass_matrix(const meshes::MassProperties& mass, const Eigen::Vector3d& reference) {
  const Eigen::Vector3d d = mass.cog - reference;
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  m.block<3, 3>(0, 0) = mass.mass * Eigen::Matrix3d::Identity();
  m.block<3, 3>(0, 3) = -mass.mass * cross_matrix(d);
  m.block<3, 3>(3, 0) = mass.mass * cross_matrix(d);
  m.block<3, 3>(3, 3) = mass.inertia + mass.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  return m;
}

void require_body_masses(const meshes::Substructure& s) {
  const auto has_mass = [](const meshes::Component& c) { return c.mass.has_value(); };
  if (std::none_of(s.components.begin(), s.components.end(), has_mass)) {
    throw meshes::InputError(
        fmt::format("{}: no component has mass, cog and inertia; give them to the platform "
                    "(or to a component without a joint) and to every WEC",
                    s.file.string()));
  }
  std::vector<std::string> platform_body;
  bool platform_has_mass = false;
  for (const auto& component : s.components) {
    if (!component.joint) {
      platform_body.push_back(fmt::format("'{}'", component.name));
      platform_has_mass = platform_has_mass || has_mass(component);
    } else if (!has_mass(component)) {
      throw meshes::InputError(
          fmt::format("{}: component '{}' is on its own joint and has no mass, cog and inertia: its "
                      "generalized modes would have zero inertia",
                      component.where, component.name));
    }
  }
  if (!platform_has_mass) {
    throw meshes::InputError(
        fmt::format("{}: the platform's rigid body ({}: the platform and the components "
                    "without a joint) has no mass; give one of them mass, cog and inertia",
                    s.components.front().where, fmt::join(platform_body, ", ")));
  }
}

Eigen::MatrixXd substructure_mass_matrix(const meshes::Substructure& s, const std::vector<GeneralizedMode>& modes) {
  require_body_masses(s);
  const int n = 6 + static_cast<int>(modes.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  for (int c = 0; c < static_cast<int>(s.components.size()); ++c) {
    const auto& component = s.components[c];
    if (!component.mass) continue;
    const Eigen::MatrixXd t = kinematic_map(s, modes, c);
    m += t.transpose() * rigid_mass_matrix(*component.mass, component_reference(s, c)) * t;
  }
  return m;
}

void joint_motion(const std::vector<GeneralizedMode>& modes, int component, const Eigen::VectorXd& q,
                  Eigen::Vector3d& translation, Eigen::Vector3d& rotation) {
  translation.setZero();
  rotation.setZero();
  for (std::size_t j = 0; j < modes.size(); ++j) {
    if (modes[j].component != component) continue;
    (modes[j].kind == ModeKind::Translation ? translation : rotation) += q[6 + j] * modes[j].axis;
  }
}

Eigen::Matrix3d rotation_matrix(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix();
}

Eigen::Vector3d joint_point(const std::vector<GeneralizedMode>& modes, int component) {
  for (const auto& m : modes) {
    if (m.component == component) return m.point;
  }
  return Eigen::Vector3d::Zero();
}

namespace {

// The second-order part of the z coordinate of a moved point, from R(v) = I + [v]× + ½[v]×² + O(3).
double second_order_height(const meshes::Substructure& s, const std::vector<GeneralizedMode>& modes, int component,
                           const Eigen::VectorXd& q, const Eigen::Vector3d& x) {
  Eigen::Vector3d t, theta;
  joint_motion(modes, component, q, t, theta);
  const Eigen::Matrix3d a = cross_matrix(q.segment<3>(3)), th = cross_matrix(theta);
  const Eigen::Vector3d d = x - joint_point(modes, component);
  const Eigen::Vector3d quadratic = 0.5 * th * th * d + a * t + a * th * d + 0.5 * a * a * (x - s.reference_point);
  return quadratic.z();
}

}  // namespace

Eigen::Vector3d moved_point(const meshes::Substructure& s, const std::vector<GeneralizedMode>& modes, int component,
                            const Eigen::VectorXd& q, const Eigen::Vector3d& x) {
  Eigen::Vector3d t, theta;
  joint_motion(modes, component, q, t, theta);
  const Eigen::Vector3d p = joint_point(modes, component);
  const Eigen::Vector3d in_platform = p + t + rotation_matrix(theta) * (x - p);
  return s.reference_point + q.head<3>() + rotation_matrix(q.segment<3>(3)) * (in_platform - s.reference_point);
}

Eigen::MatrixXd gravity_stiffness(const meshes::Substructure& s, const std::vector<GeneralizedMode>& modes) {
  const int n = 6 + static_cast<int>(modes.size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  for (int c = 0; c < static_cast<int>(s.components.size()); ++c) {
    const auto& mass = s.components[c].mass;
    if (!mass) continue;
    // The height is exactly quadratic in q at second order: polarization gives its Hessian,
    // H_ij = Q(e_i + e_j) − Q(e_i) − Q(e_j).
    const auto q_of = [&](const Eigen::VectorXd& q) { return second_order_height(s, modes, c, q, mass->cog); };
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const Eigen::VectorXd ei = Eigen::VectorXd::Unit(n, i), ej = Eigen::VectorXd::Unit(n, j);
        k(i, j) += s.water.gravity * mass->mass * (q_of(ei + ej) - q_of(ei) - q_of(ej));
      }
    }
  }
  return k;
}

std::pair<double, Eigen::Vector3d> mass_centre(const meshes::Substructure& s) {
  double total = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& c : s.components) {
    if (!c.mass) continue;
    total += c.mass->mass;
    moment += c.mass->mass * c.mass->cog;
  }
  return {total, total > 0.0 ? Eigen::Vector3d(moment / total) : Eigen::Vector3d::Zero()};
}

}  // namespace shapefn
