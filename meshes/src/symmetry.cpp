#include "meshes/symmetry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

namespace meshes {

namespace {

using Key = std::tuple<long long, long long, long long>;

// Mirrored centroids agree only to round-off, so look in the neighbouring cells of the grid too.
// The component each component's mirror image lies in (`image`), or why the panels do not map onto
// panels under the reflection of `axis` consistently, for the first panel that does not.
struct MirrorMatch {
  std::string failure;
  std::vector<int> image;
};

MirrorMatch match_mirror(const PanelMesh& mesh, int axis, double tolerance) {
  std::map<Key, int> component_at;
  const auto key = [tolerance](const Eigen::Vector3d& p) {
    return Key{std::llround(p.x() / tolerance), std::llround(p.y() / tolerance), std::llround(p.z() / tolerance)};
  };
  const auto panel_name = [&mesh](std::size_t i) {
    const auto c = mesh.geometry(i).centroid;
    return fmt::format("panel {} of '{}' at ({:.4g}, {:.4g}, {:.4g})", i + 1,
                       mesh.component_names.at(std::size_t(mesh.panels[i].component)), c.x(), c.y(), c.z());
  };
  MirrorMatch match;
  for (std::size_t i = 0; i < mesh.panel_count(); ++i) {
    bool negative = false, positive = false;
    for (int c = 0; c < mesh.panels[i].vertex_count(); ++c) {
      const double s = mesh.vertex(i, c)[axis];
      negative |= s < -tolerance;
      positive |= s > tolerance;
    }
    if (negative && positive) {
      match.failure = panel_name(i) + " crosses the plane";
      return match;
    }
    component_at[key(mesh.geometry(i).centroid)] = mesh.panels[i].component;
  }
  match.image.assign(std::size_t(mesh.component_count()), -1);
  std::vector<std::size_t> first_panel(std::size_t(mesh.component_count()));
  for (std::size_t i = 0; i < mesh.panel_count(); ++i) {
    const int component = mesh.panels[i].component;
    Eigen::Vector3d image = mesh.geometry(i).centroid;
    image[axis] = -image[axis];
    const auto [x, y, z] = key(image);
    int found = -1;  // the component of a panel at the image, its own preferred
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = component_at.find({x + dx, y + dy, z + dz});
          if (it != component_at.end() && found != component) found = it->second;
        }
      }
    }
    if (found < 0) {
      double nearest = INFINITY;
      for (std::size_t j = 0; j < mesh.panel_count(); ++j)
        nearest = std::min(nearest, (mesh.geometry(j).centroid - image).norm());
      match.failure = fmt::format("{} has no mirror image: the nearest centroid to its image is {:.3g} m from it",
                                  panel_name(i), nearest);
      return match;
    }
    int& known = match.image[std::size_t(component)];
    if (known < 0) {
      known = found;
      first_panel[std::size_t(component)] = i;
    } else if (known != found) {
      match.failure =
          fmt::format("{} has its mirror image in '{}', but {} in '{}' (a component must mirror onto one component)",
                      panel_name(i), mesh.component_names.at(std::size_t(found)),
                      panel_name(first_panel[std::size_t(component)]), mesh.component_names.at(std::size_t(known)));
      return match;
    }
  }
  for (int& c : match.image) c = std::max(c, 0);  // a component without panels: any image will do
  return match;
}

// Mirror images agree to 1e-7 of the body's size.
double symmetry_tolerance(const PanelMesh& mesh) {
  const auto [lo, hi] = mesh.bounds();
  return 1e-7 * std::max(1.0, (hi - lo).norm());
}

}  // namespace

std::string symmetry_failure(const PanelMesh& whole, const Eigen::Vector3d& reference_point, int axis) {
  const double tolerance = symmetry_tolerance(whole);
  if (std::abs(reference_point[axis]) > tolerance)
    return fmt::format("the reference point is {:.4g} m off the plane", reference_point[axis]);
  return match_mirror(whole, axis, tolerance).failure;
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
  const double tolerance = symmetry_tolerance(whole);
  for (auto [used, axis] : {std::pair{planes.yz, 0}, std::pair{planes.xz, 1}}) {
    auto& map = reduced.mirror_components[std::size_t(axis)];
    map.clear();
    if (!used) continue;
    MirrorMatch match = match_mirror(whole, axis, tolerance);
    if (!match.failure.empty()) {
      throw std::logic_error("reduce_by_symmetry: the mesh is not symmetric: " + match.failure);
    }
    bool identity = true;
    for (std::size_t c = 0; c < match.image.size(); ++c) identity &= match.image[c] == int(c);
    if (!identity) map = std::move(match.image);
  }
  return reduced;
}

}  // namespace meshes
