// Geometric queries on panel meshes with Embree (ray casts and closest-point queries, single
// precision inside Embree): segment crossings, inside/outside, distances. Units: m.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "meshes/mesh.hpp"

namespace meshes {

/// An Embree scene over the triangles of one wetted surface.
class SurfaceQueries {
 public:
  explicit SurfaceQueries(const PanelMesh& mesh);
  ~SurfaceQueries();
  SurfaceQueries(const SurfaceQueries&) = delete;
  SurfaceQueries& operator=(const SurfaceQueries&) = delete;

  /// Whether the segment a-b crosses the surface.
  bool segment_hits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  /// Whether a point under water lies inside the body the surface and the waterplane enclose.
  bool contains(const Eigen::Vector3d& point) const;
  /// Distance from `point` to the surface (at most `limit`; `limit` when nothing is closer).
  double distance(const Eigen::Vector3d& point, double limit) const;

 private:
  struct Scene;
  std::unique_ptr<Scene> scene_;
};

struct Clearance {
  int first = 0, second = 0;  ///< component indices
  double gap = 0.0;           ///< smallest vertex-to-surface distance, m
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
};

/// Smallest gaps between every pair of components of a whole mesh; GeometryError naming both when
/// two components intersect or one contains the other. `limit` caps the distance search.
std::vector<Clearance> component_clearances(const PanelMesh& whole, double limit);

}  // namespace meshes
