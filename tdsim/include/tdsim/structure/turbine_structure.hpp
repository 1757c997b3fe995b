// The wind turbine as the superstructure the platform carries (tdsim/src/structure/README.md, "The
// turbine's tree"): platform → tower base → tower stations and tower top (the flexible tower's
// fore-aft and side-side modes, with their slopes and foreshortening) → nacelle (yaw) → rotor (the
// generator's azimuth plus the drivetrain's torsion) and generator (geared to the generator's
// azimuth). DOFs by ElastoDyn's names (kTurbineDofs); the ones not enabled are held at 0. The tower's
// modal stiffness is its bending stiffness alone: the axial load's softening comes from the
// foreshortening under the tree's own gravity. Platform axes at rest; SI units (m, kg, rad, N m/rad).
#pragma once

#include "tdsim/model_config.hpp"
#include "tdsim/structure.hpp"

namespace tdsim {

/// The frames the turbine component reads: the tower top (the yaw bearing), the nacelle (yawed),
/// the rotor (the hub and blades, origin at the apex) and the generator.
inline constexpr const char* kTowerTopFrame = "tower top";
inline constexpr const char* kNacelleFrame = "nacelle";
inline constexpr const char* kRotorFrame = "rotor";

/// The rotor frame at rest (columns: the shaft downwind, y, up in the shaft's vertical plane) and
/// the apex, platform axes: the nacelle yawed by the model's fixed yaw on the tower top.
struct RotorAtRest {
  Eigen::Matrix3d frame;
  Eigen::Vector3d apex;
};
RotorAtRest rotor_at_rest(const TurbineConfig& turbine);

/// The superstructure of `turbine` under `gravity` (m/s², for the tower's beam modes). InputError
/// when a tower DOF is enabled without the file's tower.structure (or its ElastoDyn shapes), or the
/// drivetrain's or yaw's DOF without its spring.
Superstructure turbine_superstructure(const TurbineConfig& turbine, double gravity);

}  // namespace tdsim
