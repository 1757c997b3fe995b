#include "meshes/hydrostatics.hpp"

#include <Eigen/Geometry>

namespace meshes {

namespace {

// Mean of a quadratic function over a triangle: the edge-midpoint rule is exact for degree 2.
template <typename F>
double triangle_mean(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, F f) {
  return (f(0.5 * (a + b)) + f(0.5 * (b + c)) + f(0.5 * (c + a))) / 3.0;
}

}  // namespace

Hydrostatics compute_hydrostatics(const PanelMesh& stored, const Eigen::Vector3d& reference_point, int component) {
  const PanelMesh mesh = stored.symmetry.any() ? stored.expanded() : stored;
  Hydrostatics h;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // ∮ x²/2 n_x, ∮ y²/2 n_y, ∮ z²/2 n_z
  double wp_x = 0.0, wp_y = 0.0;
  for (std::size_t i = 0; i < mesh.panel_count(); ++i) {
    if (component >= 0 && mesh.panels[i].component != component) continue;
    ++h.panels;
    mesh.for_each_triangle(i, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
      const Eigen::Vector3d s = 0.5 * (b - a).cross(c - a);  // n dS, outward from the body
      const Eigen::Vector3d mid = (a + b + c) / 3.0;
      h.wetted_area += s.norm();
      for (int k = 0; k < 3; ++k) {
        h.volume_xyz[k] += s[k] * mid[k];
        first_moment[k] += 0.5 * s[k] * triangle_mean(a, b, c, [k](const Eigen::Vector3d& p) { return p[k] * p[k]; });
      }
      // Waterplane integrals: ∬_wp f dA = -∮_hull f n_z dS for f independent of z.
      const Eigen::Vector3d r = reference_point;
      h.waterplane_area -= s.z();
      wp_x -= s.z() * mid.x();
      wp_y -= s.z() * mid.y();
      h.waterplane_ixx -=
          s.z() * triangle_mean(a, b, c, [&](const Eigen::Vector3d& p) { return (p.y() - r.y()) * (p.y() - r.y()); });
      h.waterplane_iyy -=
          s.z() * triangle_mean(a, b, c, [&](const Eigen::Vector3d& p) { return (p.x() - r.x()) * (p.x() - r.x()); });
      h.waterplane_ixy -=
          s.z() * triangle_mean(a, b, c, [&](const Eigen::Vector3d& p) { return (p.x() - r.x()) * (p.y() - r.y()); });
    });
  }
  h.volume = h.volume_xyz.z();
  if (h.volume != 0.0) {
    for (int k = 0; k < 3; ++k) h.cob[k] = first_moment[k] / h.volume_xyz[k];
  }
  if (h.waterplane_area > 1e-12 * h.wetted_area) {
    h.waterplane_centroid = {wp_x / h.waterplane_area, wp_y / h.waterplane_area};
  }
  return h;
}

}  // namespace meshes
