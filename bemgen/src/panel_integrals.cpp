#include "bemgen/panel_integrals.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace bemgen {

SourceIntegral rankine_source(const FlatPanel& panel, const Eigen::Vector3d& x, bool on_panel) {
  const int n = panel.vertex_count;
  const auto& v = panel.vertex;
  Eigen::Vector3d area_vector = Eigen::Vector3d::Zero();
  for (int k = 1; k + 1 < n; ++k) area_vector += (v[k] - v[0]).cross(v[k + 1] - v[0]);
  const Eigen::Vector3d normal = area_vector.normalized();
  SourceIntegral result;
  double solid_angle = 0.0;
  if (on_panel) {
    solid_angle = 2.0 * std::numbers::pi;
  } else {
    // Van Oosterom & Strackee: each fan triangle's solid angle from x, signed like h.
    for (int k = 1; k + 1 < n; ++k) {
      const Eigen::Vector3d a = v[0] - x, b = v[k] - x, c = v[k + 1] - x;
      const double la = a.norm(), lb = b.norm(), lc = c.norm();
      const double numerator = a.dot(b.cross(c));
      const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
      solid_angle -= 2.0 * std::atan2(numerator, denominator);
    }
  }
  const double h = (x - v[0]).dot(normal);
  double potential = -h * solid_angle;
  Eigen::Vector3d gradient = -normal * solid_angle;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d& a = v[k];
    const Eigen::Vector3d& b = v[(k + 1) % n];
    const double s = (b - a).norm();
    if (s == 0.0) continue;
    const Eigen::Vector3d m = ((b - a) / s).cross(normal);
    const double ra = (x - a).norm(), rb = (x - b).norm();
    const double q = std::log((ra + rb + s) / std::max(ra + rb - s, 1e-300));
    potential += (a - x).dot(m) * q;
    gradient -= m * q;
  }
  result.potential = potential;
  result.gradient = gradient;
  return result;
}

FlatPanel mirrored(const FlatPanel& panel) {
  FlatPanel image = panel;
  for (auto& p : image.vertex) p.z() = -p.z();
  return image;
}

}  // namespace bemgen
