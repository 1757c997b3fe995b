// Planes of symmetry of a whole panel mesh, and the half or quarter mesh WAMIT stores with ISX/ISY.
#pragma once

#include <Eigen/Core>
#include <string>

#include "meshes/mesh.hpp"

namespace meshes {

/// Whether the panels of `whole` map onto panels of the same component under y -> -y (xz) and
/// x -> -x (yz), no panel straddles the plane, and the reference point lies on it (to 1e-7 of the
/// body's size).
SymmetryPlanes detect_symmetry(const PanelMesh& whole, const Eigen::Vector3d& reference_point);

/// Why `whole` is not symmetric about the plane normal to `axis` (1: xz, 0: yz) in the sense of
/// detect_symmetry — the reference point's offset, or the first panel that crosses the plane or has
/// no mirror image in its component (with the nearest centroid's distance, or the component its
/// image is in) — or empty when it is.
std::string symmetry_failure(const PanelMesh& whole, const Eigen::Vector3d& reference_point, int axis);

/// The panels of `whole` on the positive side of every plane in `planes` (all of them for none).
PanelMesh reduce_by_symmetry(const PanelMesh& whole, SymmetryPlanes planes);

}  // namespace meshes
