#include "bemgen/hydrostatics.hpp"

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

}  // namespace

Eigen::MatrixXd newman_hydrostatics(const BemBody& body, double density, double gravity) {
  // With n out of the body: C_ij = −ρg ∬ (U_j·n) w_i dS (centroid rule; exact for w linear on flat panels).
  const Eigen::MatrixXd w = vertical_displacements(body, body.components);
  return -density * gravity * (w.transpose() * (body.mode_normals.array().colwise() * body.areas.array()).matrix());
}

Eigen::Matrix<double, 6, 6> rigid_hydrostatics(const meshes::Hydrostatics& h, const Eigen::Vector3d& r, double density,
                                               double gravity) {
  const double rg = density * gravity;
  const double xf = h.waterplane_centroid.x() - r.x(), yf = h.waterplane_centroid.y() - r.y();
  Eigen::Matrix<double, 6, 6> c = Eigen::Matrix<double, 6, 6>::Zero();
  c(2, 2) = rg * h.waterplane_area;
  c(2, 3) = c(3, 2) = rg * h.waterplane_area * yf;
  c(2, 4) = c(4, 2) = -rg * h.waterplane_area * xf;
  c(3, 3) = rg * (h.waterplane_ixx + h.volume * (h.cob.z() - r.z()));
  c(4, 4) = rg * (h.waterplane_iyy + h.volume * (h.cob.z() - r.z()));
  c(3, 4) = c(4, 3) = -rg * h.waterplane_ixy;
  c(3, 5) = -rg * h.volume * (h.cob.x() - r.x());
  c(4, 5) = -rg * h.volume * (h.cob.y() - r.y());
  return c;
}

Eigen::MatrixXd database_hydrostatics(const BemBody& body, const meshes::PanelMesh& whole,
                                      const meshes::Substructure& s, const Eigen::MatrixXd& newman) {
  Eigen::MatrixXd c = newman;
  // Blocks of 6 rigid modes of one body (the whole substructure or one component), as rigid_modes makes them.
  const auto n = static_cast<int>(body.modes.size());
  std::vector<int> body_of(n, -2);
  for (int start = 0; start + 6 <= n && body.modes[start].rigid; start += 6) {
    const auto& m = body.modes[start];
    const int component = m.component;
    const meshes::Hydrostatics h = component < 0 ? meshes::compute_hydrostatics(whole, m.point)
                                                 : meshes::compute_hydrostatics(whole, m.point, component);
    c.block(start, start, 6, 6) = rigid_hydrostatics(h, m.point, s.water.density, s.water.gravity);
    for (int k = 0; k < 6; ++k) body_of[start + k] = component;
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (body_of[i] != -2 && body_of[j] != -2 && body_of[i] != body_of[j]) c(i, j) = 0.0;
    }
  }
  return c;
}

Eigen::VectorXd static_buoyancy(const BemBody& body, double density, double gravity) {
  Eigen::VectorXd z(static_cast<Eigen::Index>(body.panels.size()));
  for (Eigen::Index p = 0; p < z.size(); ++p) z[p] = body.centroids[p].z();
  return density * gravity * (body.mode_normals.transpose() * (z.array() * body.areas.array()).matrix());
}

}  // namespace bemgen
