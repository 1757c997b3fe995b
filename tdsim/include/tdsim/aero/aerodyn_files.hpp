// Readers of AeroDyn v15 input files: the blade definition (ADBlFile) and the airfoil polars
// (AirfoilInfo v1). Lengths in m, angles in rad (the files give deg), coefficients dimensionless,
// Reynolds numbers as numbers (the files give millions). Every bad input is a meshes::InputError
// naming the file and the line; a file that cannot be opened is a meshes::IoError.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "tdsim/aero/polar.hpp"

namespace tdsim::aero {

/// One row of an AeroDyn v15 blade file.
struct AeroDynBladeNode {
  double span = 0.0;          ///< BlSpn: along the pitch axis from the blade root (m)
  double curve_offset = 0.0;  ///< BlCrvAC: out-of-plane offset of the aerodynamic centre (m)
  double sweep_offset = 0.0;  ///< BlSwpAC: in-plane offset of the aerodynamic centre (m)
  double curve_angle = 0.0;   ///< BlCrvAng (rad)
  double twist = 0.0;         ///< BlTwist, positive towards feather (rad)
  double chord = 0.0;         ///< BlChord (m)
  int airfoil_id = 0;         ///< BlAFID: 1-based index into AeroDyn's AFNames
};

/// NumBlNds rows, spans strictly increasing from the root. With `blade_length` (TipRad − HubRad,
/// m) a span beyond it is refused.
std::vector<AeroDynBladeNode> read_aerodyn_blade(const std::filesystem::path& path,
                                                 std::optional<double> blade_length = std::nullopt);

/// All NumTabs tables of an AirfoilInfo file, in file order; `name` is the file's stem.
Airfoil read_aerodyn_airfoil(const std::filesystem::path& path);

}  // namespace tdsim::aero
