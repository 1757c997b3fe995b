#include "tdsim/multibody.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <array>
#include <complex>

#include "meshes/error.hpp"

namespace tdsim {

namespace {

constexpr std::array<const char*, 6> rigid_names = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

void check_layout(const HydroDatabase& db, const meshes::Substructure& s) {
  const int components = static_cast<int>(s.components.size());
  if (!db.has_sidecar) {
    throw meshes::InputError(fmt::format(
        "the database '{}' has no sidecar ({}.yaml), so nothing names its bodies; approach: multibody needs "
        "bemgen's per-component-rigid database",
        db.prefix.string(), db.prefix.string()));
  }
  if (db.mode_count() != 6 * components) {
    throw meshes::InputError(
        fmt::format("the database '{}' has {} modes but approach: multibody needs 6 per component (6 × {} = {}); "
                    "write it with bemgen's modes: per-component-rigid",
                    db.prefix.string(), db.mode_count(), components, 6 * components));
  }
  for (int c = 0; c < components; ++c) {
    const auto& name = s.components[static_cast<std::size_t>(c)].name;
    for (int k = 0; k < 6; ++k) {
      const std::string expected = name + "_" + rigid_names[static_cast<std::size_t>(k)];
      const auto& found = db.modes[static_cast<std::size_t>(6 * c + k)].name;
      if (found != expected) {
        throw meshes::InputError(fmt::format(
            "the database '{}' has mode {} '{}' where approach: multibody expects '{}' (per-component-rigid, "
            "components in the substructure's order)",
            db.prefix.string(), 6 * c + k + 1, found, expected));
      }
    }
  }
  if (db.components.size() != s.components.size() || db.static_buoyancy.size() != db.mode_count()) {
    throw meshes::InputError(
        fmt::format("the sidecar of '{}' lacks the volume, centre of buoyancy or static buoyancy of every component",
                    db.prefix.string()));
  }
}

/// Component c's classic matrix about r (block c of a per-component-rigid .hst) without its
/// volume terms ρgV(z_B − z_r) on roll/pitch and −ρgV(x_B − x_r), −ρgV(y_B − y_r) in C46, C56.
Eigen::Matrix<double, 6, 6> waterplane_part(const Eigen::Matrix<double, 6, 6>& classic, double weight,
                                            const Eigen::Vector3d& arm) {
  Eigen::Matrix<double, 6, 6> w = classic;
  w(3, 3) -= weight * arm.z();
  w(4, 4) -= weight * arm.z();
  w(3, 5) += weight * arm.x();
  w(4, 5) += weight * arm.y();
  return w;
}

/// A rotation DOF about a fixed point of one body: the platform's roll/pitch/yaw (body −1, about
/// the reference point) or a joint's rotation mode.
struct RotationDof {
  int dof, component;
  Eigen::Vector3d point, axis;
};

std::vector<RotationDof> rotation_dofs(const meshes::Substructure& s, const std::vector<shapefn::GeneralizedMode>& m) {
  std::vector<RotationDof> out;
  for (int k = 0; k < 3; ++k) out.push_back({3 + k, -1, s.reference_point, Eigen::Vector3d::Unit(k)});
  for (std::size_t j = 0; j < m.size(); ++j) {
    if (m[j].kind == shapefn::ModeKind::Rotation) {
      out.push_back({6 + static_cast<int>(j), m[j].component, m[j].point, m[j].axis});
    }
  }
  return out;
}

}  // namespace

Eigen::MatrixXd stacked_kinematic_map(const meshes::Substructure& s, const std::vector<shapefn::GeneralizedMode>& m) {
  const int components = static_cast<int>(s.components.size());
  Eigen::MatrixXd t(6 * components, 6 + static_cast<Eigen::Index>(m.size()));
  for (int c = 0; c < components; ++c) t.middleRows(6 * c, 6) = shapefn::kinematic_map(s, m, c);
  return t;
}

Eigen::MatrixXd multibody_hydrostatics(const HydroDatabase& db, const meshes::Substructure& s,
                                       const std::vector<shapefn::GeneralizedMode>& modes) {
  check_layout(db, s);
  const double rho_g = db.density * db.gravity;
  const int n = 6 + static_cast<int>(modes.size());
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
  // The volume terms are those of a weight ρV_c at each centre of buoyancy, with the sign reversed.
  meshes::Substructure buoyancy = s;
  for (int k = 0; k < static_cast<int>(s.components.size()); ++k) {
    const auto& body = db.components[static_cast<std::size_t>(k)];
    const Eigen::Vector3d arm = body.cob - shapefn::component_reference(s, k);
    const Eigen::MatrixXd t = shapefn::kinematic_map(s, modes, k);
    const Eigen::Matrix<double, 6, 6> classic = db.hydrostatic_stiffness.block<6, 6>(6 * k, 6 * k);
    c += t.transpose() * waterplane_part(classic, rho_g * body.volume, arm) * t;
    buoyancy.components[static_cast<std::size_t>(k)].mass =
        meshes::MassProperties{db.density * body.volume, body.cob, Eigen::Matrix3d::Zero()};
  }
  buoyancy.water.gravity = db.gravity;
  c -= shapefn::gravity_stiffness(buoyancy, modes);
  // WAMIT's rotation convention: the moment conjugate to the angular velocity, not to the rate of the
  // rotation vector, for two rotations about one point of one body.
  const auto rotations = rotation_dofs(s, modes);
  for (const auto& a : rotations) {
    for (const auto& b : rotations) {
      if (a.component != b.component || a.point != b.point) continue;
      Eigen::Vector3d moment = Eigen::Vector3d::Zero();
      for (int k = 0; k < static_cast<int>(s.components.size()); ++k) {
        if (a.component >= 0 && a.component != k) continue;
        const auto& body = db.components[static_cast<std::size_t>(k)];
        moment += rho_g * body.volume * (body.cob - a.point).cross(Eigen::Vector3d::UnitZ());
      }
      c(a.dof, b.dof) += 0.5 * a.axis.dot(moment.cross(b.axis));
    }
  }
  return c;
}

HydroDatabase reduce_multibody(const HydroDatabase& mb, const meshes::Substructure& s,
                               const std::vector<shapefn::GeneralizedMode>& modes) {
  check_layout(mb, s);
  const Eigen::MatrixXd t = stacked_kinematic_map(s, modes);
  const Eigen::MatrixXcd t_complex = t.cast<std::complex<double>>();
  const auto congruence = [&](const Eigen::MatrixXd& m) -> Eigen::MatrixXd { return t.transpose() * m * t; };

  HydroDatabase g;
  g.prefix = mb.prefix;
  g.density = mb.density;
  g.gravity = mb.gravity;
  g.ulen = mb.ulen;
  g.depth = mb.depth;
  g.has_sidecar = true;
  for (int k = 0; k < 6; ++k) g.modes.push_back({rigid_names[static_cast<std::size_t>(k)], k >= 3});
  for (const auto& m : modes) g.modes.push_back({m.name, m.kind == shapefn::ModeKind::Rotation});
  g.omega = mb.omega;
  for (const auto& a : mb.added_mass) g.added_mass.push_back(congruence(a));
  for (const auto& b : mb.damping) g.damping.push_back(congruence(b));
  if (mb.added_mass_zero) g.added_mass_zero = congruence(*mb.added_mass_zero);
  g.added_mass_infinite = congruence(mb.added_mass_infinite);
  g.added_mass_infinite_extrapolated = mb.added_mass_infinite_extrapolated;
  g.headings_deg = mb.headings_deg;
  for (const auto& x : mb.excitation) g.excitation.push_back(t_complex.transpose() * x);
  g.hydrostatic_stiffness = multibody_hydrostatics(mb, s, modes);
  g.static_buoyancy = t.transpose() * mb.static_buoyancy;  // first order: F0 = −∂V/∂q = Tᵀ (−∂V/∂p)
  g.components = mb.components;
  return g;
}

}  // namespace tdsim
