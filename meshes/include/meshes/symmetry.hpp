// Planes of symmetry of a whole panel mesh, and the half or quarter mesh WAMIT stores with ISX/ISY.
#pragma once

#include <Eigen/Core>
#include <string>

#include "meshes/mesh.hpp"

namespace meshes {

/// Whether the panels of `whole` map onto panels of the same component under y -> -y (xz) and
/// x -> -x (yz), no panel straddles the plane, and the reference point lies on it.
SymmetryPlanes detect_symmetry(const PanelMesh& whole, const Eigen::Vector3d& reference_point);

/// The panels of `whole` on the positive side of every plane in `planes` (all of them for none).
PanelMesh reduce_by_symmetry(const PanelMesh& whole, SymmetryPlanes planes);

}  // namespace meshes
