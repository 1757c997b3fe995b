// The .modes file: the generalized modes' shapes at the panel centroids of a mesh, read by bemgen
// and tdsim. Text, SI units (m; shapes are m per unit of the mode's coordinate, m or rad).
//
//   # shapefn modes v1
//   panels <NP> modes <NM>
//   mode <name> <rotation|translation> <component> <px> <py> <pz> <ex> <ey> <ez>        (NM lines)
//   symmetry <name> <xz> <yz>                                                          (NM lines)
//   <panel> <cx> <cy> <cz> <u_1> <v_1> <w_1> ... <u_NM> <v_NM> <w_NM>                  (NP lines)
//
// Panels are 1-based, in the mesh's order (the stored half or quarter for a mesh with ISX/ISY).
// <xz>, <yz>: how each mode continues on the mirror images about that plane: `symmetric`
// (U(Sx) = S U(x), S the reflection), `antisymmetric` (U(Sx) = −S U(x)), `breaks` (neither: the
// mesh's symmetry cannot be used with this mode), or `none` (the mesh is not reduced by that plane).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "meshes/mesh.hpp"
#include "shapefn/kinematics.hpp"

namespace shapefn {

enum class ModeSymmetry { None, Symmetric, Antisymmetric, Breaks };
std::string to_string(ModeSymmetry symmetry);

struct ModeRecord {
  GeneralizedMode mode;
  std::string component_name;
  ModeSymmetry xz = ModeSymmetry::None, yz = ModeSymmetry::None;
};

struct ModesFile {
  std::vector<ModeRecord> modes;
  std::vector<Eigen::Vector3d> centroids;            ///< one per panel
  std::vector<std::vector<Eigen::Vector3d>> shapes;  ///< shapes[panel][mode]
};

void write_modes(std::ostream& out, const ModesFile& modes);
/// Reads a .modes file; with `expected_panels` >= 0 a different panel count is an InputError.
ModesFile read_modes(const std::filesystem::path& path, long expected_panels = -1);

}  // namespace shapefn
