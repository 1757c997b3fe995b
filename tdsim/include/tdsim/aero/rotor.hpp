// A rotor's aerodynamic definition, as the project's own YAML (examples/nrel5mw/turbine.yaml):
// geometry of the rotor and of one blade (all blades alike), the airfoil polars, the air.
// SI units inside (m, rad, kg/m³, m²/s); the YAML gives angles in deg (keys ending in _deg).
#pragma once

#include <filesystem>
#include <vector>

#include "tdsim/aero/polar.hpp"

namespace meshes {
class ConfigNode;
}

namespace tdsim::aero {

/// One blade node (the BEM's element), at `span` along the pitch axis from the blade root.
struct BladeNode {
  double span = 0.0;        ///< m, from the root (the rotor apex is hub_radius further in)
  double chord = 0.0;       ///< m
  double twist = 0.0;       ///< rad, positive towards feather
  std::size_t airfoil = 0;  ///< index into Rotor::airfoils
};

struct Rotor {
  int blade_count = 3;
  double hub_radius = 0.0;                ///< m, rotor apex to blade root
  double tip_radius = 0.0;                ///< m, rotor apex to blade tip, along the (coned) blade
  double precone = 0.0;                   ///< rad, negative tilts the blades upwind (ElastoDyn's PreCone)
  double shaft_tilt = 0.0;                ///< rad (ElastoDyn's ShftTilt)
  double overhang = 0.0;                  ///< m, yaw axis to rotor apex, negative upwind (ElastoDyn's OverHang)
  double hub_height = 0.0;                ///< m, rotor apex above the still water level (platform at rest)
  double air_density = 1.225;             ///< kg/m³
  double kinematic_viscosity = 1.464e-5;  ///< m²/s
  std::vector<BladeNode> nodes;           ///< span strictly increasing, within tip − hub radius
  std::vector<Airfoil> airfoils;
};

/// Reads the rotor from its YAML map (`rotor:` of a turbine file); every error names file and line.
Rotor read_rotor(const meshes::ConfigNode& node);
/// Reads `path`'s top-level `rotor:` map.
Rotor read_rotor_file(const std::filesystem::path& path);

}  // namespace tdsim::aero
