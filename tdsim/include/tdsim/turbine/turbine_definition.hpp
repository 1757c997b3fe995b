// A wind turbine as tdsim carries it (tdsim/src/turbine/README.md): the rotor's aerodynamics
// (tdsim/aero/rotor.hpp), the masses of the nacelle, hub and blades, the rigid drivetrain and the
// baseline controller's parameters, read from the project's turbine file (examples/nrel5mw/
// turbine.yaml); the tower's and blades' distributed structural properties (ElastoDyn's, converted)
// as the cantilevers of tdsim/structure/beam.hpp; and the fixed-base steady state the controller
// holds at a wind speed (the power curve). Nacelle axes:
// x downwind along the nacelle at zero yaw, z up the yaw axis, origin at the yaw bearing (tower top).
// SI units: m, kg, kg m², rad, rad/s, N, N m, W; the file gives angles in deg.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <vector>

#include "meshes/substructure.hpp"
#include "tdsim/aero/bem.hpp"
#include "tdsim/aero/dynamic_inflow.hpp"
#include "tdsim/aero/dynamic_stall.hpp"
#include "tdsim/aero/rotor.hpp"
#include "tdsim/aero/tower_influence.hpp"
#include "tdsim/control/baseline_controller.hpp"
#include "tdsim/structure/beam.hpp"

namespace tdsim {

/// One bending plane of a flexible member (tower: fore-aft, side-side; blade: flap, edge): its
/// stations' mass and stiffness in that plane, ElastoDyn's mode-shape polynomials and their
/// structural damping ratios.
struct BendingPlane {
  std::vector<BeamStation> stations;
  std::vector<ModeShape> mode_shapes;  ///< ElastoDyn's polynomials, each Σ c_k = 1
  std::vector<double> damping_ratios;            ///< of critical, one per mode shape
};

/// The flexible tower (ElastoDyn's tower file): from `base_height` to the tower top.
struct TowerStructure {
  double base_height = 0.0;  ///< m above the still water line (the ground on land)
  BendingPlane fore_aft, side_side;
};

/// A blade's structure (ElastoDyn's blade file), stations along the span from the root.
struct BladeStructure {
  std::vector<double> pitch_axis;        ///< per station, fraction of the chord from the leading edge
  std::vector<double> structural_twist;  ///< per station, rad
  BendingPlane flap, edge;
};

struct TurbineDefinition {
  std::filesystem::path file;
  aero::Rotor rotor;
  aero::BemOptions aerodynamics;
  /// The tower's potential-flow influence on the blades' wind (AeroDyn's TwrPotent 1), on `tower`.
  bool tower_potential = false;
  aero::DynamicStallOptions dynamic_stall;    ///< Øye's, off by default
  aero::DynamicInflowOptions dynamic_inflow;  ///< Øye's, off by default
  std::vector<aero::TowerStation> tower;      ///< elevations increasing, on the platform's z axis at rest
  /// Yaw bearing to the shaft's crossing of the yaw axis, vertical (ElastoDyn's Twr2Shft), m.
  double shaft_height = 0.0;
  meshes::MassProperties nacelle;                 ///< cog in nacelle axes from the yaw bearing; inertia about it
  double hub_mass = 0.0;                          ///< kg
  double hub_inertia = 0.0;                       ///< kg m², about the shaft
  double hub_cm = 0.0;                            ///< m, apex to the hub's cog along the shaft, downwind
  double blade_mass = 0.0;                        ///< kg, each blade
  double blade_first_moment = 0.0;                ///< kg m, about the blade root
  double blade_second_moment = 0.0;               ///< kg m², about the blade root
  double gearbox_ratio = 1.0;                     ///< generator speed / rotor speed
  double generator_inertia = 0.0;                 ///< kg m², about the high-speed shaft
  double generator_efficiency = 1.0;              ///< electrical / mechanical power
  double drivetrain_stiffness = 0.0;              ///< torsion of the low-speed shaft, N m/rad (0: not given)
  double drivetrain_damping = 0.0;                ///< N m s/rad
  double yaw_stiffness = 0.0;                     ///< the yaw bearing's spring, N m/rad (0: not given)
  double yaw_damping = 0.0;                       ///< N m s/rad
  std::optional<TowerStructure> tower_structure;  ///< `tower.structure`
  std::optional<BladeStructure> blade_structure;  ///< `blades.structure`
  BaselineParameters controller;                  ///< the built-in controller's parameters (`controller:`)

  /// The yaw bearing's height above the rotor apex's reference: hub_height − shaft_height −
  /// overhang sin(tilt), m above the still water line with the platform at rest.
  double tower_top_height() const;
  /// Unit shaft direction (downwind) and the rotor frame's z (up in the shaft's vertical plane), nacelle axes.
  Eigen::Vector3d shaft_axis() const;
  Eigen::Vector3d rotor_up() const;
  /// The rotor apex in nacelle axes.
  Eigen::Vector3d apex() const;
  /// The hub and blades as one body about its cog, in the rotor frame (x the shaft): the blades'
  /// second moments about the apex coned, the hub's inertia about the shaft (its transverse inertia
  /// taken as half of that, which ElastoDyn does not need), kg and kg m².
  meshes::MassProperties rotor_mass_in_rotor_frame() const;
  /// Rotor inertia about the shaft (hub and blades), kg m² (ElastoDyn's "rotor inertia").
  double rotor_inertia() const;
  /// The nacelle, hub and blades as one body in nacelle axes: cog from the tower top, inertia about
  /// it (the rotor's axisymmetric, any azimuth).
  meshes::MassProperties rotor_nacelle_mass() const;
  /// The tower bending fore-aft (or side-side) as a cantilever clamped at its base: its flexible
  /// length up to tower_top_height(), the rotor and nacelle its tip body (their cog above the top,
  /// their inertia about the nacelle's y (x) axis), compressed by `gravity` (m/s²). InputError
  /// without `tower.structure`.
  Beam tower_beam(bool fore_aft, double gravity) const;
  /// A blade bending flapwise (or edgewise, in the plane of rotation) as a cantilever clamped at
  /// the hub radius, spinning at `rotor_speed` (rad/s); precone and twist are not in it. InputError
  /// without `blades.structure`.
  Beam blade_beam(bool flap, double rotor_speed) const;
};

/// Reads `path`: `rotor:` (aero::read_rotor), `aerodynamics:` (BEM options, tower_potential),
/// `tower:` (stations [elevation, diameter, cd]; structure), `nacelle:`, `hub:`,
/// `blades:` (masses; structure), `drivetrain:` and `controller:` (parse_baseline_parameters). Every
/// error names the file, line and key. A `tower_file` (a file with only `tower:`, e.g.
/// examples/nrel5mw/tower-land.yaml) replaces the turbine file's tower.
TurbineDefinition read_turbine_file(const std::filesystem::path& path,
                                    const std::optional<std::filesystem::path>& tower_file = {});

/// The steady state of the rigid rotor on a fixed base in a uniform horizontal wind along the shaft's
/// azimuth, under the baseline controller's laws: the rotor speed where the aerodynamic torque equals
/// the generator's (regions 1 to 2½), or at the pitch loop's reference speed the pitch where they are
/// equal (region 3).
struct SteadyState {
  double wind_speed = 0.0;        ///< m/s
  double rotor_speed = 0.0;       ///< rad/s
  double pitch = 0.0;             ///< rad
  double generator_torque = 0.0;  ///< N m, high-speed shaft
  double electrical_power = 0.0;  ///< W
  double thrust = 0.0;            ///< N
  double power_coefficient = 0.0, thrust_coefficient = 0.0;
  double tip_speed_ratio = 0.0;
};
SteadyState steady_state(const TurbineDefinition& turbine, const BaselineParameters& controller, double wind_speed);

}  // namespace tdsim
