#include "meshes/symmetry.hpp"

#include <cmath>
#include <map>
#include <tuple>

namespace meshes {

namespace {

using Key = std::tuple<long long, long long, long long>;

// Mirrored centroids agree only to round-off, so look in the neighbouring cells of the grid too.
bool mirror_plane_holds(const PanelMesh& mesh, int axis, double tolerance) {
  std::map<Key, int> component_at;
  const auto key = [tolerance](const Eigen::Vector3d& p) {
    return Key{std::llround(p.x() / tolerance), std::llround(p.y() / tolerance), std::llround(p.z() / tolerance)};
  };
  for (std::size_t i = 0; i < mesh.panel_count(); ++i) {
    bool negative = false, positive = false;
    for (int c = 0; c < mesh.panels[i].vertex_count(); ++c) {
      const double s = mesh.vertex(i, c)[axis];
      negative |= s < -tolerance;
      positive |= s > tolerance;
    }
    if (negative && positive) return false;  // a panel across the plane
    component_at[key(mesh.geometry(i).centroid)] = mesh.panels[i].component;
  }
  for (std::size_t i = 0; i < mesh.panel_count(); ++i) {
    Eigen::Vector3d image = mesh.geometry(i).centroid;
    image[axis] = -image[axis];
    const auto [x, y, z] = key(image);
    bool found = false;
    for (long long dx = -1; dx <= 1 && !found; ++dx) {
      for (long long dy = -1; dy <= 1 && !found; ++dy) {
        for (long long dz = -1; dz <= 1 && !found; ++dz) {
          const auto it = component_at.find({x + dx, y + dy, z + dz});
          found = it != component_at.end() && it->second == mesh.panels[i].component;
        }
      }
    }
    if (!found) return false;
  }
  return true;
}

}  // namespace

SymmetryPlanes detect_symmetry(const PanelMesh& whole, const Eigen::Vector3d& reference_point) {
  const auto [lo, hi] = whole.bounds();
  const double tolerance = 1e-7 * std::max(1.0, (hi - lo).norm());
  SymmetryPlanes planes;
  planes.xz = std::abs(reference_point.y()) <= tolerance && mirror_plane_holds(whole, 1, tolerance);
  planes.yz = std::abs(reference_point.x()) <= tolerance && mirror_plane_holds(whole, 0, tolerance);
  return planes;
}

PanelMesh reduce_by_symmetry(const PanelMesh& whole, SymmetryPlanes planes) {
  PanelMesh reduced = whole.select([&](std::size_t i) {
    const auto centroid = whole.geometry(i).centroid;
    return !((planes.xz && centroid.y() < 0.0) || (planes.yz && centroid.x() < 0.0));
  });
  reduced.symmetry = planes;
  return reduced;
}

}  // namespace meshes
