// The generalized modes of a substructure evaluated on its panel mesh: shapes at the centroids,
// their symmetry about the mesh's planes, displaced meshes, and the clearance between a moving WEC
// and the platform (Embree). Units: m, rad.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "meshes/mesh.hpp"
#include "meshes/substructure.hpp"
#include "shapefn/kinematics.hpp"
#include "shapefn/modes_file.hpp"

namespace shapefn {

/// The mesh's components by substructure index: panels[i].component becomes the index of the
/// substructure component of the same name. InputError when the mesh and the substructure disagree
/// (a mesh component the substructure lacks, a component without panels).
meshes::PanelMesh match_components(const meshes::PanelMesh& mesh, const meshes::Substructure& substructure,
                                   const std::string& mesh_name);

/// Shapes of every mode at every stored panel centroid, with each mode's symmetry statement.
ModesFile evaluate_modes(const meshes::Substructure& substructure, const std::vector<GeneralizedMode>& modes,
                         const meshes::PanelMesh& mesh);

/// A displacement field on the panels of a mesh: (component, point) → displacement.
using DisplacementField = std::function<Eigen::Vector3d(int component, const Eigen::Vector3d& x)>;

/// How a displacement field continues across the plane with normal axis `axis` (1: xz, 0: yz), on
/// the whole mesh: U(Sx) = ±S U(x) at every panel centroid, with the image's own component.
ModeSymmetry classify_field(const DisplacementField& field, const meshes::PanelMesh& whole, int axis);
ModeSymmetry classify_symmetry(const GeneralizedMode& mode, const meshes::PanelMesh& whole, int axis);

/// The whole mesh with the component of `mode` moved by `amplitude` (m or rad) exactly.
meshes::PanelMesh displaced_mesh(const meshes::Substructure& substructure, const std::vector<GeneralizedMode>& modes,
                                 const meshes::PanelMesh& whole, int mode, double amplitude);

struct ClearanceResult {
  double distance = 0.0;  ///< smallest WEC-to-platform distance over the range, m
  double at = 0.0;        ///< the mode coordinate where it occurs
  bool touches = false;   ///< surfaces intersect or come closer than 1 mm
};

/// Moves `mode` over [−amplitude, amplitude] in `steps` steps and measures the smallest distance
/// between the moving WEC's panels and the platform's.
ClearanceResult check_clearance(const meshes::Substructure& substructure, const std::vector<GeneralizedMode>& modes,
                                const meshes::PanelMesh& whole, int mode, double amplitude, int steps = 40);

/// Index of the mode called `name`, or an InputError listing the names.
int find_mode(const std::vector<GeneralizedMode>& modes, const std::string& name);

}  // namespace shapefn
