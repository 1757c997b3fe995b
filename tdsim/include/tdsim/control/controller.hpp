// The one interface of a turbine controller (tdsim/src/control/README.md): what the turbine measures
// goes in, the generator-torque and blade-pitch demands come out. The turbine component calls it
// after every accepted step; the controller decides itself whether a sample is due (its own period,
// independent of the simulation's step) and holds its demands in between. Units: s, rad, rad/s, N m,
// W, m/s; speeds and torques of the generator on the high-speed shaft.
#pragma once

#include <any>
#include <array>
#include <string>

#include "meshes/error.hpp"
#include "tdsim/checkpoint.hpp"

namespace tdsim {

/// What the turbine measures at an accepted step.
struct ControllerInputs {
  double time = 0.0;                       ///< s
  double step = 0.0;                       ///< s, the simulation's step (DISCON's communication interval)
  double generator_speed = 0.0;            ///< rad/s, high-speed shaft
  double rotor_speed = 0.0;                ///< rad/s, low-speed shaft
  std::array<double, 3> blade_pitch = {};  ///< rad, positive to feather, the actuators' current angles
  double generator_torque = 0.0;           ///< N m, the demand now acting (the last one returned)
  double electrical_power = 0.0;           ///< W
  double hub_wind_speed = 0.0;             ///< m/s, horizontal, at the hub
  double azimuth = 0.0;                    ///< rad, blade 1 from up, in [0, 2π)
  double nacelle_yaw = 0.0;                ///< rad
};

/// What the controller demands; held until its next sample.
struct ControllerDemand {
  double generator_torque = 0.0;           ///< N m, high-speed shaft
  std::array<double, 3> blade_pitch = {};  ///< rad
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  /// Seconds between its samples (for messages and the step's choice).
  virtual double sample_time() const = 0;
  /// What it carries between calls, before the first call (none for a controller that keeps its own).
  virtual std::any initial_state() const { return {}; }
  /// Its demands at `in`: a sample when one is due, else the held ones; `state` is the caller's (the
  /// discrete state of the turbine), advanced by the call. The first call initialises.
  virtual ControllerDemand step(const ControllerInputs& in, std::any& state) const = 0;
  /// Its state into a checkpoint, and back into `state` (its initial one). A controller that keeps
  /// state of its own where tdsim cannot see it refuses (the default).
  virtual void save_state(const std::any& state, CheckpointWriter& out) const {
    (void)state;
    (void)out;
    throw meshes::InputError("the controller '" + name() + "' cannot be checkpointed");
  }
  virtual void load_state(CheckpointReader& in, std::any& state) const {
    (void)in;
    (void)state;
  }
};

}  // namespace tdsim
