#include "bemgen/hydrostatics.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "meshes/error.hpp"
#include "shapefn/kinematics.hpp"

namespace bemgen {

namespace {

// Vertical displacement of every mode at every panel centroid (panels × modes).
Eigen::MatrixXd vertical_displacements(const BemBody& body, const std::vector<int>& components) {
  Eigen::MatrixXd w(static_cast<Eigen::Index>(body.panels.size()), static_cast<Eigen::Index>(body.modes.size()));
  for (Eigen::Index p = 0; p < w.rows(); ++p) {
    for (Eigen::Index j = 0; j < w.cols(); ++j) {
      w(p, j) = body.modes[j].displacement(components[p], body.centroids[p]).z();
    }
  }
  return w;
}

// The waterplane part of the classic matrix about r: ρg ∬ w_i w_j dA for heave, roll and pitch.
Eigen::Matrix<double, 6, 6> waterplane_stiffness(const meshes::Hydrostatics& h, const Eigen::Vector3d& r,
                                                 double rho_g) {
  const double xf = h.waterplane_centroid.x() - r.x(), yf = h.waterplane_centroid.y() - r.y();
  Eigen::Matrix<double, 6, 6> c = Eigen::Matrix<double, 6, 6>::Zero();
  c(2, 2) = rho_g * h.waterplane_area;
  c(2, 3) = c(3, 2) = rho_g * h.waterplane_area * yf;
  c(2, 4) = c(4, 2) = -rho_g * h.waterplane_area * xf;
  c(3, 3) = rho_g * h.waterplane_ixx;
  c(4, 4) = rho_g * h.waterplane_iyy;
  c(3, 4) = c(4, 3) = -rho_g * h.waterplane_ixy;
  return c;
}

// Each component's hydrostatics about its own reference point (shapefn::component_reference).
std::vector<meshes::Hydrostatics> component_hydrostatics(const meshes::PanelMesh& whole,
                                                         const meshes::Substructure& s) {
  std::vector<meshes::Hydrostatics> h;
  for (int c = 0; c < static_cast<int>(s.components.size()); ++c) {
    h.push_back(meshes::compute_hydrostatics(whole, shapefn::component_reference(s, c), c));
  }
  return h;
}

// 6 × modes: the first-order rigid motion (translation of r_c, rotation) of component c in every
// mode; for rigid + joint modes this is shapefn's kinematic map T_c.
Eigen::MatrixXd component_motion(const BemBody& body, int c, const Eigen::Vector3d& r_c) {
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(6, static_cast<Eigen::Index>(body.modes.size()));
  for (Eigen::Index j = 0; j < t.cols(); ++j) {
    const auto& m = body.modes[j];
    if (m.component >= 0 && m.component != c) continue;
    t.block<3, 1>(0, j) = m.displacement(c, r_c);
    if (!m.translation) t.block<3, 1>(3, j) = m.axis;
  }
  return t;
}

// Static buoyancy moment about `point` of the components a mode moves (all when component < 0).
Eigen::Vector3d buoyancy_moment(const std::vector<meshes::Hydrostatics>& h, int component, const Eigen::Vector3d& point,
                                double rho_g) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (int c = 0; c < static_cast<int>(h.size()); ++c) {
    if (component < 0 || component == c) m += rho_g * h[c].volume * (h[c].cob - point).cross(Eigen::Vector3d::UnitZ());
  }
  return m;
}

}  // namespace

Eigen::MatrixXd newman_hydrostatics(const BemBody& body, double density, double gravity) {
  // With n out of the body: C_ij = −ρg ∬ (U_j·n) w_i dS (centroid rule; exact for w linear on flat panels).
  const Eigen::MatrixXd w = vertical_displacements(body, body.components);
  return -density * gravity * (w.transpose() * (body.mode_normals.array().colwise() * body.areas.array()).matrix());
}

Eigen::Matrix<double, 6, 6> rigid_hydrostatics(const meshes::Hydrostatics& h, const Eigen::Vector3d& r, double density,
                                               double gravity) {
  const double rg = density * gravity;
  Eigen::Matrix<double, 6, 6> c = waterplane_stiffness(h, r, rg);
  c(3, 3) += rg * h.volume * (h.cob.z() - r.z());
  c(4, 4) += rg * h.volume * (h.cob.z() - r.z());
  c(3, 5) = -rg * h.volume * (h.cob.x() - r.x());
  c(4, 5) = -rg * h.volume * (h.cob.y() - r.y());
  return c;
}

Eigen::MatrixXd exact_hydrostatics(const BemBody& body, const meshes::PanelMesh& whole, const meshes::Substructure& s) {
  const auto n = static_cast<int>(body.modes.size());
  std::vector<shapefn::GeneralizedMode> joint_modes;
  for (int j = 0; j < n; ++j) {
    const auto& m = body.modes[j];
    const bool platform_rigid = j < 6 && m.rigid && m.component < 0 && m.point == s.reference_point;
    if ((j < 6) != platform_rigid || (j >= 6 && (m.rigid || m.component < 0))) {
      throw meshes::InputError("exact hydrostatics need the 6 rigid modes about the reference point, then joint modes");
    }
    if (j >= 6) {
      joint_modes.push_back({m.name, m.translation ? shapefn::ModeKind::Translation : shapefn::ModeKind::Rotation,
                             m.component, m.point, m.axis});
    }
  }
  const double rho_g = s.water.density * s.water.gravity;
  const auto h = component_hydrostatics(whole, s);
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
  // The buoyancy's lever-arm terms are those of a weight ρV_c at each centre of buoyancy, reversed.
  meshes::Substructure buoyancy = s;
  for (int k = 0; k < static_cast<int>(s.components.size()); ++k) {
    const Eigen::MatrixXd t = shapefn::kinematic_map(s, joint_modes, k);
    c += t.transpose() * waterplane_stiffness(h[k], shapefn::component_reference(s, k), rho_g) * t;
    buoyancy.components[k].mass =
        meshes::MassProperties{s.water.density * h[k].volume, h[k].cob, Eigen::Matrix3d::Zero()};
  }
  c -= shapefn::gravity_stiffness(buoyancy, joint_modes);
  // WAMIT's convention: moments conjugate to angular velocities (two rotations about one point of one body).
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const auto &a = body.modes[i], &b = body.modes[j];
      if (a.translation || b.translation || a.component != b.component || a.point != b.point) continue;
      c(i, j) += 0.5 * a.axis.dot(buoyancy_moment(h, a.component, a.point, rho_g).cross(b.axis));
    }
  }
  return c;
}

Eigen::MatrixXd database_hydrostatics(const BemBody& body, const meshes::PanelMesh& whole,
                                      const meshes::Substructure& s) {
  const auto n = static_cast<int>(body.modes.size());
  const bool joint_modes = std::any_of(body.modes.begin(), body.modes.end(), [](const Mode& m) { return !m.rigid; });
  if (joint_modes) return exact_hydrostatics(body, whole, s);
  // Blocks of 6 rigid modes of one body (the whole substructure or one component), as rigid_modes makes them.
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
  for (int start = 0; start + 6 <= n; start += 6) {
    const auto& m = body.modes[start];
    const meshes::Hydrostatics h = m.component < 0 ? meshes::compute_hydrostatics(whole, m.point)
                                                   : meshes::compute_hydrostatics(whole, m.point, m.component);
    c.block(start, start, 6, 6) = rigid_hydrostatics(h, m.point, s.water.density, s.water.gravity);
  }
  return c;
}

Eigen::VectorXd static_buoyancy(const BemBody& body, const meshes::PanelMesh& whole, const meshes::Substructure& s) {
  const double rho_g = s.water.density * s.water.gravity;
  const auto h = component_hydrostatics(whole, s);
  Eigen::VectorXd f0 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(body.modes.size()));
  for (int c = 0; c < static_cast<int>(h.size()); ++c) {
    const Eigen::Vector3d r = shapefn::component_reference(s, c);
    Eigen::Matrix<double, 6, 1> f;
    f << 0.0, 0.0, rho_g * h[c].volume, buoyancy_moment(h, c, r, rho_g);
    f0 += component_motion(body, c, r).transpose() * f;
  }
  return f0;
}

}  // namespace bemgen
