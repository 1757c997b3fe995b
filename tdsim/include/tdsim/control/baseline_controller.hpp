// The NREL 5 MW baseline controller (Jonkman et al. 2009, NREL/TP-500-38060, §7; the algorithm of
// its DISCON.f90): a single-pole low-pass filter on the generator speed, a variable-speed torque law
// in regions 1, 1½, 2, 2½ and 3 with a torque-rate limit, and a gain-scheduled PI collective pitch
// loop with integrator and rate limits, all sampled at one fixed period independent of the
// simulation step (tdsim/src/control/README.md). Units: rad, rad/s, N m, N m/s, W, s; speeds and
// torques on the generator (high-speed) side.
#pragma once

#include <string>
#include <utility>

#include "meshes/config.hpp"
#include "tdsim/control/controller.hpp"

namespace tdsim {

/// Every parameter of the baseline controller, named after its DISCON.f90 variable in the comment.
struct BaselineParameters {
  double sample_time = 0.00125;             ///< s, DT: the period of the filter, torque and pitch updates
  double corner_frequency = 1.570796;       ///< rad/s, CornerFreq of the speed filter
  double cut_in_speed = 70.16224;           ///< rad/s, VS_CtInSp: regions 1 → 1½
  double region2_start_speed = 91.21091;    ///< rad/s, VS_Rgn2Sp: regions 1½ → 2
  double region2_gain = 2.332287;           ///< N m/(rad/s)², VS_Rgn2K: T = K ω² in region 2
  double rated_generator_speed = 121.6805;  ///< rad/s, VS_RtGnSp: regions 2½ → 3
  double rated_slip_percent = 10.0;         ///< %, VS_SlPc of the region 2½ induction-machine line
  double rated_power = 5296610.0;           ///< W, VS_RtPwr (mechanical: 5 MW / 94.4 % efficiency)
  double max_torque = 47402.91;             ///< N m, VS_MaxTq
  double max_torque_rate = 15000.0;         ///< N m/s, VS_MaxRat
  double region3_min_pitch = 0.01745329;    ///< rad, VS_Rgn3MP: at or above it the torque is region 3's
  /// Region 3 holds VS_RtPwr/ω (false) or the constant VS_RtPwr/PC_RefSpd (true, OC3-Hywind).
  bool constant_torque_region3 = false;
  double reference_speed = 122.9096;       ///< rad/s, PC_RefSpd of the pitch loop
  double gain_schedule_pitch = 0.1099965;  ///< rad, PC_KK: the pitch where the gains halve
  double proportional_gain = 0.01882681;   ///< s, PC_KP at zero pitch
  double integral_gain = 0.008068634;      ///< (−), PC_KI at zero pitch
  double derivative_gain = 0.0;            ///< s², PC_KD at zero pitch
  double min_pitch = 0.0;                  ///< rad, PC_MinPit
  double max_pitch = 1.570796;             ///< rad, PC_MaxPit
  double max_pitch_rate = 0.1396263;       ///< rad/s, PC_MaxRat (8°/s)

  /// Jonkman 2009's land-based tuning: pitch-loop natural frequency 0.6 rad/s, damping ratio 0.7.
  static BaselineParameters onshore();
  /// Jonkman 2010 (NREL/TP-500-47535, §7): the detuned gains (0.2 rad/s, below the spar's pitch
  /// frequency) and constant torque in region 3.
  static BaselineParameters oc3_hywind();

  /// VS_SySp = VS_RtGnSp / (1 + 0.01 VS_SlPc), rad/s: where the region 2½ line crosses zero torque.
  double synchronous_speed() const;
  /// N m/(rad/s): the region 1½ ramp from zero at cut-in to K ω² at the region 2 start.
  double region15_slope() const;
  /// N m/(rad/s): the region 2½ line from zero at the synchronous speed to VS_RtPwr/VS_RtGnSp at
  /// rated speed.
  double region25_slope() const;
  /// VS_TrGnSp, rad/s: where K ω² meets the region 2½ line (the lower root).
  double region2_end_speed() const;
  /// GK = 1 / (1 + θ/PC_KK): the pitch-loop gains' schedule at the pitch θ (rad).
  double gain_correction(double pitch) const;
  /// The torque law at a steady filtered speed ω (rad/s) and last pitch command θ (rad), before the
  /// rate limit: region 3 when θ ≥ VS_Rgn3MP or ω ≥ VS_RtGnSp, capped at VS_MaxTq.
  double steady_torque(double filtered_speed, double pitch_command) const;
};

/// An InputError naming the parameter and what it must be, or nothing when `p` is consistent:
/// positive periods, frequencies, gains and rates, cut-in < region 2 start ≤ region 2 end, the
/// region 2 torque at rated speed no more than rated torque, rated torque no more than VS_MaxTq,
/// min_pitch < max_pitch.
void validate(const BaselineParameters& p);

/// The parameters from a YAML map: `preset` (`onshore`, the default, or `oc3_hywind`) and any of
/// the fields of BaselineParameters under their own names overriding the preset's values
/// (`region3_torque: constant_power | constant_torque` for constant_torque_region3). Unknown keys,
/// non-positive values where they must be positive and inconsistent limits are InputErrors naming
/// the key.
BaselineParameters parse_baseline_parameters(const meshes::ConfigNode& node);

/// The controller: its parameters, immutable; the state it carries from one call to the next is
/// the caller's (State), so one controller can run several turbines or be rewound.
class BaselineController {
 public:
  /// What the controller carries between samples.
  struct State {
    double filtered_speed = 0.0;    ///< rad/s, the low-pass filtered generator speed
    double integral_error = 0.0;    ///< rad, ∫(ω_f − PC_RefSpd) dt (IntSpdErr), saturated
    double speed_error = 0.0;       ///< rad/s, the last sample's ω_f − PC_RefSpd (for PC_KD)
    double pitch_command = 0.0;     ///< rad, the last collective pitch demand
    double generator_torque = 0.0;  ///< N m, the last generator torque demand
    double last_sample_time = 0.0;  ///< s
    bool initialised = false;
  };
  /// The demands, held between samples.
  struct Demand {
    double generator_torque = 0.0;  ///< N m, high-speed side
    double pitch = 0.0;             ///< rad, collective
  };

  /// Validates `parameters` (InputError naming the parameter).
  explicit BaselineController(const BaselineParameters& parameters);
  const BaselineParameters& parameters() const { return parameters_; }

  /// The demands at time t (s) for the measured generator speed (rad/s) and blade pitch (rad).
  /// A sample runs when t ≥ the last sample + sample_time, else the last demands are held. The
  /// first call initialises as DISCON does: the filter starts at the measured speed, the pitch
  /// demand at the measured pitch and the integrator so that zero speed error holds that pitch,
  /// and the torque starts on its law without the rate limit. `in` and `out` may be the same.
  Demand step(const State& in, State& out, double time, double generator_speed, double measured_pitch) const;

 private:
  BaselineParameters parameters_;
};

/// The baseline behind the turbine's Controller interface: its State is the turbine's discrete
/// state; blade 1's pitch is the measured collective pitch.
class BaselineTurbineController final : public Controller {
 public:
  BaselineTurbineController(const BaselineParameters& parameters, std::string name)
      : controller_(parameters), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  double sample_time() const override { return controller_.parameters().sample_time; }
  std::any initial_state() const override { return BaselineController::State{}; }
  ControllerDemand step(const ControllerInputs& in, std::any& state) const override;
  void save_state(const std::any& state, CheckpointWriter& out) const override {
    out(std::any_cast<const BaselineController::State&>(state));
  }
  void load_state(CheckpointReader& in, std::any& state) const override {
    in(std::any_cast<BaselineController::State&>(state));
  }

 private:
  BaselineController controller_;
  std::string name_;
};

}  // namespace tdsim
