#include "meshes/symmetry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace meshes {

namespace {

using Key = std::tuple<long long, long long, long long>;

// Mirrored centroids agree only to round-off, so look in the neighbouring cells of the grid too.
// Empty when the panels map onto panels of their own component under the reflection of `axis`,
// else why not, for the first panel that does not.
std::string mirror_failure(const PanelMesh& mesh, int axis, double tolerance) {
  std::map<Key, int> component_at;
  const auto key = [tolerance](const Eigen::Vector3d& p) {
    return Key{std::llround(p.x() / tolerance), std::llround(p.y() / tolerance), std::llround(p.z() / tolerance)};
  };
  const auto panel_name = [&mesh](std::size_t i) {
    const auto c = mesh.geometry(i).centroid;
    return fmt::format("panel {} of '{}' at ({:.4g}, {:.4g}, {:.4g})", i + 1,
                       mesh.component_names.at(std::size_t(mesh.panels[i].component)), c.x(), c.y(), c.z());
  };
  for (std::size_t i = 0; i < mesh.panel_count(); ++i) {
    bool negative = false, positive = false;
    for (int c = 0; c < mesh.panels[i].vertex_count(); ++c) {
      const double s = mesh.vertex(i, c)[axis];
      negative |= s < -tolerance;
      positive |= s > tolerance;
    }
    if (negative && positive) return panel_name(i) + " crosses the plane";
    component_at[key(mesh.geometry(i).centroid)] = mesh.panels[i].component;
  }
  for (std::size_t i = 0; i < mesh.panel_count(); ++i) {
    Eigen::Vector3d image = mesh.geometry(i).centroid;
    image[axis] = -image[axis];
    const auto [x, y, z] = key(image);
    bool own = false;  // a panel of its own component at the image
    int other = -1;    // else the component of one at the image
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = component_at.find({x + dx, y + dy, z + dz});
          if (it == component_at.end()) continue;
          own = own || it->second == mesh.panels[i].component;
          other = it->second;
        }
      }
    }
    if (own) continue;
    if (other >= 0) {
      return fmt::format("{} has its mirror image in '{}' (symmetry is sought within each component)", panel_name(i),
                         mesh.component_names.at(std::size_t(other)));
    }
    double nearest = INFINITY;
    for (std::size_t j = 0; j < mesh.panel_count(); ++j)
      nearest = std::min(nearest, (mesh.geometry(j).centroid - image).norm());
    return fmt::format("{} has no mirror image: the nearest centroid to its image is {:.3g} m from it", panel_name(i),
                       nearest);
  }
  return "";
}

}  // namespace

std::string symmetry_failure(const PanelMesh& whole, const Eigen::Vector3d& reference_point, int axis) {
  const auto [lo, hi] = whole.bounds();
  const double tolerance = 1e-7 * std::max(1.0, (hi - lo).norm());
  if (std::abs(reference_point[axis]) > tolerance)
    return fmt::format("the reference point is {:.4g} m off the plane", reference_point[axis]);
  return mirror_failure(whole, axis, tolerance);
}

SymmetryPlanes detect_symmetry(const PanelMesh& whole, const Eigen::Vector3d& reference_point) {
  return {symmetry_failure(whole, reference_point, 1).empty(), symmetry_failure(whole, reference_point, 0).empty()};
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
