// Planes of symmetry of a whole panel mesh, and the half or quarter mesh WAMIT stores with ISX/ISY.
#pragma once

#include <Eigen/Core>
#include <string>

#include "meshes/mesh.hpp"

namespace meshes {

/// Whether the panels of `whole` map onto panels under y -> -y (xz) and x -> -x (yz), every
/// component onto one component (itself, or its mirror twin), no panel straddles the plane, and the
/// reference point lies on it (to 1e-7 of the body's size).
SymmetryPlanes detect_symmetry(const PanelMesh& whole, const Eigen::Vector3d& reference_point);

/// Why `whole` is not symmetric about the plane normal to `axis` (1: xz, 0: yz) in the sense of
/// detect_symmetry — the reference point's offset, or the first panel that crosses the plane, has
/// no mirror image (with the nearest centroid's distance) or has it in another component than the
/// rest of its component's — or empty when it is.
std::string symmetry_failure(const PanelMesh& whole, const Eigen::Vector3d& reference_point, int axis);

/// The panels of `whole` on the positive side of every plane in `planes` (all of them for none),
/// with each component's mirror image under each of them (mirror_components). `whole` must be
/// symmetric about them.
PanelMesh reduce_by_symmetry(const PanelMesh& whole, SymmetryPlanes planes);

}  // namespace meshes
