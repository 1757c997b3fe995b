// Geometric hydrostatic properties of a wetted-surface panel mesh, by the divergence theorem.
// Units: m, m², m³, m⁴. The waterplane closes the wetted surface; every integral below is chosen
// so that the (unmeshed) waterplane contributes nothing or is recovered from the hull itself.
#pragma once

#include <Eigen/Core>

#include "meshes/mesh.hpp"

namespace meshes {

struct Hydrostatics {
  int panels = 0;
  double wetted_area = 0.0;
  double volume = 0.0;                                   ///< from ∮ z n_z dS (WAMIT's VOLZ)
  Eigen::Vector3d volume_xyz = Eigen::Vector3d::Zero();  ///< ∮ x n_x, ∮ y n_y, ∮ z n_z: a mesh check
  Eigen::Vector3d cob = Eigen::Vector3d::Zero();         ///< centre of buoyancy, global frame
  double waterplane_area = 0.0;
  Eigen::Vector2d waterplane_centroid = Eigen::Vector2d::Zero();  ///< centre of flotation (x, y)
  /// Second moments of the waterplane about the reference point:
  /// ∬ (y-y_r)² dA, ∬ (x-x_r)² dA, ∬ (x-x_r)(y-y_r) dA.
  double waterplane_ixx = 0.0, waterplane_iyy = 0.0, waterplane_ixy = 0.0;
};

/// Properties of the whole body described by `mesh` (mirrored panels included) or, with
/// `component >= 0`, of that component only.
Hydrostatics compute_hydrostatics(const PanelMesh& mesh, const Eigen::Vector3d& reference_point, int component = -1);

}  // namespace meshes
