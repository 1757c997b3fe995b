// The NREL 5 MW baseline controller against its sources: Jonkman, Butterfield, Musial & Scott (2009),
// "Definition of a 5-MW Reference Wind Turbine for Offshore System Development", NREL/TP-500-38060
// ("Jonkman 2009"), §7 and its DISCON.f90 (the constants' values and comments), and Jonkman (2010),
// "Definition of the Floating System for Phase IV of OC3", NREL/TP-500-47535 ("Jonkman 2010"), §7.
// The torque law region by region against its closed forms and continuity, the speed filter's step
// response, the sampling, the rate limits, the PI pitch law with its gain schedule and integrator
// limits, and a closed loop on a one-DOF rotor with the linear aerodynamics of Jonkman 2009 §7.2.
// Units: rad, rad/s, N m, W, s; speeds and torques on the generator side unless named rotor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "meshes/config.hpp"
#include "meshes/error.hpp"
#include "tdsim/control/baseline_controller.hpp"

namespace {

using tdsim::BaselineController;
using tdsim::BaselineParameters;

constexpr double deg = std::numbers::pi / 180.0;

// Jonkman 2009 Table 1-1 and §5: 97:1 gearbox, rated rotor speed 12.1 rpm; rotor inertia about the
// shaft 38,759,228 kg m², generator inertia about the high-speed shaft 534.116 kg m²; §7.2 sums them
// into I_Drivetrain = I_Rotor + N² I_Gen.
constexpr double gearbox_ratio = 97.0;
constexpr double drivetrain_inertia = 38759228.0 + gearbox_ratio * gearbox_ratio * 534.116;  // kg m², rotor side
// Jonkman 2009 §7.2: ∂P/∂θ = −25.52e6 W/rad at rated (11.4 m/s, θ = 0), doubling at θ_K = 6.302336°.
constexpr double power_sensitivity = -25.52e6;
constexpr double doubling_pitch = 6.302336 * deg;

/// The demands of one call on a state updated in place.
BaselineController::Demand call(const BaselineController& c, BaselineController::State& s, double t, double speed,
                                double pitch) {
  return c.step(s, s, t, speed, pitch);
}

/// `call` throws an InputError of one sentence that holds every one of `phrases`.
template <class F>
void expect_input_error(F&& call_it, const std::vector<std::string>& phrases) {
  try {
    call_it();
    ADD_FAILURE() << "no error for " << phrases.front();
  } catch (const meshes::InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    for (const auto& phrase : phrases) EXPECT_NE(message.find(phrase), std::string::npos) << phrase << ": " << message;
  }
}

TEST(BaselineController, PresetsHoldThePublishedValues) {
  const auto on = BaselineParameters::onshore();
  // DISCON.f90 constants (Jonkman 2009 §7.1: cut-in 670 rpm, region 2 from 871 rpm, rated
  // 1,161.963 rpm, K = 0.0255764 N m/rpm², 5.29661 MW mechanical, 10 % slip, 15 kN m/s).
  EXPECT_DOUBLE_EQ(on.sample_time, 0.00125);
  EXPECT_DOUBLE_EQ(on.corner_frequency, 1.570796);  // 0.25 Hz, Jonkman 2009 §7.1
  EXPECT_DOUBLE_EQ(on.cut_in_speed, 70.16224);
  EXPECT_DOUBLE_EQ(on.region2_start_speed, 91.21091);
  EXPECT_DOUBLE_EQ(on.region2_gain, 2.332287);
  EXPECT_DOUBLE_EQ(on.rated_generator_speed, 121.6805);
  EXPECT_DOUBLE_EQ(on.rated_slip_percent, 10.0);
  EXPECT_DOUBLE_EQ(on.rated_power, 5296610.0);
  EXPECT_DOUBLE_EQ(on.max_torque, 47402.91);
  EXPECT_DOUBLE_EQ(on.max_torque_rate, 15000.0);
  EXPECT_DOUBLE_EQ(on.region3_min_pitch, 0.01745329);
  EXPECT_FALSE(on.constant_torque_region3);
  // Jonkman 2009 §7.2, the pitch controller: PC_RefSpd 1,173.7 rpm, PC_KK 6.302336°, KP 0.01882681 s,
  // KI 0.008068634, KD 0, pitch 0°…90° at 8°/s.
  EXPECT_DOUBLE_EQ(on.reference_speed, 122.9096);
  EXPECT_DOUBLE_EQ(on.gain_schedule_pitch, 0.1099965);
  EXPECT_NEAR(on.gain_schedule_pitch, doubling_pitch, 1e-7);
  EXPECT_DOUBLE_EQ(on.proportional_gain, 0.01882681);
  EXPECT_DOUBLE_EQ(on.integral_gain, 0.008068634);
  EXPECT_DOUBLE_EQ(on.derivative_gain, 0.0);
  EXPECT_DOUBLE_EQ(on.min_pitch, 0.0);
  EXPECT_DOUBLE_EQ(on.max_pitch, 1.570796);
  EXPECT_NEAR(on.max_pitch_rate, 8.0 * deg, 1e-7);

  // Jonkman 2010 §7: the detuned gains and constant torque in region 3; the rest unchanged.
  const auto oc3 = BaselineParameters::oc3_hywind();
  EXPECT_DOUBLE_EQ(oc3.proportional_gain, 0.006275604);
  EXPECT_DOUBLE_EQ(oc3.integral_gain, 0.0008965149);
  EXPECT_TRUE(oc3.constant_torque_region3);
  EXPECT_DOUBLE_EQ(oc3.reference_speed, on.reference_speed);
  EXPECT_DOUBLE_EQ(oc3.gain_schedule_pitch, on.gain_schedule_pitch);
}

TEST(BaselineController, GainsGiveThePublishedPitchLoopFrequencyAndDamping) {
  // Jonkman 2009 §7.2, the PI loop on the rigid drivetrain: ω_n² = N KI (−∂P/∂θ) / (I Ω0),
  // ζ = N KP (−∂P/∂θ) / (2 I Ω0 ω_n), Ω0 the rated rotor speed (12.1 rpm = PC_RefSpd/N).
  const auto loop = [](const BaselineParameters& p, double& frequency, double& damping) {
    const double rotor_speed = p.reference_speed / gearbox_ratio;
    const double per_gain = gearbox_ratio * -power_sensitivity / (drivetrain_inertia * rotor_speed);
    frequency = std::sqrt(per_gain * p.integral_gain);
    damping = per_gain * p.proportional_gain / (2.0 * frequency);
  };
  double frequency = 0.0, damping = 0.0;
  loop(BaselineParameters::onshore(), frequency, damping);
  EXPECT_NEAR(frequency, 0.6, 1e-3);  // Jonkman 2009 §7.2
  EXPECT_NEAR(damping, 0.7, 1e-3);
  loop(BaselineParameters::oc3_hywind(), frequency, damping);
  EXPECT_NEAR(frequency, 0.2, 1e-3);  // Jonkman 2010 §7, below the spar's pitch mode (0.21 rad/s)
  EXPECT_NEAR(damping, 0.7, 1e-3);
}

TEST(BaselineController, TorqueCurveThroughAllRegions) {
  const auto p = BaselineParameters::onshore();
  const double sync = p.synchronous_speed();
  EXPECT_NEAR(sync, 121.6805 / 1.1, 1e-12);  // VS_SySp = VS_RtGnSp / (1 + 0.01 VS_SlPc)

  // Region 1: no torque up to cut-in.
  EXPECT_EQ(p.steady_torque(50.0, 0.0), 0.0);
  EXPECT_EQ(p.steady_torque(p.cut_in_speed, 0.0), 0.0);
  // Region 1½: a straight line from zero at cut-in to K ω² at the region 2 start.
  const double mid15 = 0.5 * (p.cut_in_speed + p.region2_start_speed);
  EXPECT_NEAR(p.steady_torque(mid15, 0.0), 0.5 * p.region2_gain * p.region2_start_speed * p.region2_start_speed, 1e-8);
  EXPECT_NEAR(p.steady_torque(p.cut_in_speed + 1e-9, 0.0), 0.0, 1e-3);
  EXPECT_NEAR(p.steady_torque(p.region2_start_speed - 1e-9, 0.0),
              p.region2_gain * p.region2_start_speed * p.region2_start_speed, 1e-3);
  // Region 2: K ω².
  for (double w : {p.region2_start_speed, 100.0, 110.0, 118.0})
    EXPECT_NEAR(p.steady_torque(w, 0.0), p.region2_gain * w * w, 1e-9 * w * w) << w;
  // Region 2 → 2½ where the parabola meets the line (the root VS_TrGnSp), continuous there.
  const double end2 = p.region2_end_speed();
  EXPECT_GT(end2, 118.0);
  EXPECT_LT(end2, p.rated_generator_speed);
  EXPECT_NEAR(p.region2_gain * end2 * end2, p.region25_slope() * (end2 - sync), 1e-6);
  EXPECT_NEAR(p.steady_torque(end2 - 1e-9, 0.0), p.steady_torque(end2 + 1e-9, 0.0), 1e-3);
  // Region 2½: the induction-machine line through two of its points reaches zero at the
  // synchronous speed and rated torque VS_RtPwr/VS_RtGnSp at rated speed.
  const double w1 = 120.0, w2 = 121.0;
  const double t1 = p.steady_torque(w1, 0.0), t2 = p.steady_torque(w2, 0.0);
  const double slope = (t2 - t1) / (w2 - w1);
  EXPECT_NEAR(w1 - t1 / slope, sync, 1e-8);
  const double rated_line_torque = p.rated_power / p.rated_generator_speed;  // 43,528.6 N m
  EXPECT_NEAR(t1 + slope * (p.rated_generator_speed - w1), rated_line_torque, 1e-6);
  EXPECT_NEAR(p.steady_torque(p.rated_generator_speed - 1e-9, 0.0), rated_line_torque, 1e-3);
  // Region 3 from rated speed: constant power, continuous with the 2½ line at rated speed.
  EXPECT_NEAR(p.steady_torque(p.rated_generator_speed, 0.0), rated_line_torque, 1e-9);
  EXPECT_NEAR(p.steady_torque(125.0, 0.0) * 125.0, p.rated_power, 1e-6);
  // At the pitch loop's reference speed: the rated torque 43,093.55 N m of DISCON's comment, which
  // VS_MaxTq is 10 % above.
  EXPECT_NEAR(p.steady_torque(p.reference_speed, 0.0), 43093.55, 0.01);
  EXPECT_NEAR(p.max_torque / 1.1, 43093.55, 0.01);
  // Region 3 from the pitch demand (≥ VS_Rgn3MP = 1°) at any speed, capped at VS_MaxTq.
  EXPECT_NEAR(p.steady_torque(115.0, 1.0 * deg), p.rated_power / 115.0, 1e-6);
  EXPECT_EQ(p.steady_torque(100.0, 1.0 * deg), p.max_torque);
  EXPECT_NEAR(p.steady_torque(115.0, 0.99 * deg), p.region2_gain * 115.0 * 115.0, 1e-8);

  // OC3-Hywind: region 3 holds VS_RtPwr/PC_RefSpd whatever the speed (Jonkman 2010 §7).
  const auto oc3 = BaselineParameters::oc3_hywind();
  for (double w : {121.6805, 122.9096, 130.0}) EXPECT_NEAR(oc3.steady_torque(w, 0.0), 43093.55, 0.01) << w;
  EXPECT_NEAR(oc3.steady_torque(100.0, 5.0 * deg), 43093.55, 0.01);
}

TEST(BaselineController, SpeedFilterFollowsTheFirstOrderStepResponse) {
  const BaselineController c(BaselineParameters::onshore());
  BaselineController::State s;
  const double dt = c.parameters().sample_time;
  call(c, s, 0.0, 100.0, 0.0);
  EXPECT_EQ(s.filtered_speed, 100.0);  // the first call starts the filter at the measurement
  // A 10 rad/s step at t = 0: the recursive filter is exact for a held input, 1 − e^{−ω_c t}.
  for (int k = 1; k <= 1600; ++k) {
    const double t = k * dt;
    call(c, s, t, 110.0, 0.0);
    if (k % 400 == 0) {
      EXPECT_NEAR(s.filtered_speed, 100.0 + 10.0 * (1.0 - std::exp(-1.570796 * t)), 1e-9) << t;
    }
  }
}

TEST(BaselineController, SamplesAtItsOwnPeriodAndHoldsBetween) {
  const BaselineController c(BaselineParameters::onshore());
  BaselineController::State s;
  call(c, s, 0.0, 130.0, 0.05);
  // Steps of 0.0005 s: a sample at every third call or so (t ≥ last + 0.00125 s), held between.
  int samples = 0;
  double last = s.last_sample_time;
  for (int k = 1; k <= 1000; ++k) {
    const BaselineController::State before = s;
    const auto d = call(c, s, k * 0.0005, 130.0, s.pitch_command);
    if (s.last_sample_time != last) {
      ++samples;
      EXPECT_GE(s.last_sample_time - last, 0.00125 - 1e-12);
      EXPECT_LT(s.last_sample_time - last, 0.00125 + 0.0005);
      last = s.last_sample_time;
    } else {
      EXPECT_EQ(d.pitch, before.pitch_command);
      EXPECT_EQ(d.generator_torque, before.generator_torque);
      EXPECT_EQ(s.filtered_speed, before.filtered_speed);
    }
  }
  EXPECT_EQ(samples, 333);  // 0.5 s at 1.5 ms per sample (every third 0.5 ms step)
  // A step equal to the sample period never skips a sample to rounding in t.
  BaselineController::State e;
  call(c, e, 0.0, 130.0, 0.05);
  for (int k = 1; k <= 100000; ++k) {
    call(c, e, k * 0.00125, 130.0, e.pitch_command);
    ASSERT_EQ(e.last_sample_time, k * 0.00125) << k;
  }
}

TEST(BaselineController, TorqueRateLimitIsHitAndHeld) {
  auto p = BaselineParameters::onshore();
  p.corner_frequency = 1e6;  // the filter out of the way: the torque law sees the measurement
  const BaselineController c(p);
  BaselineController::State s;
  const double dt = p.sample_time;
  // From region 2 at 100 rad/s to region 3 at 125 rad/s: the demand climbs at 15,000 N m/s.
  auto d = call(c, s, 0.0, 100.0, 0.0);
  EXPECT_NEAR(d.generator_torque, p.region2_gain * 100.0 * 100.0, 1e-9);  // no limit on the first call
  const double start = d.generator_torque, target = p.rated_power / 125.0;
  const int ramp = static_cast<int>((target - start) / (15000.0 * dt));
  for (int k = 1; k <= ramp; ++k) {
    const double previous = d.generator_torque;
    d = call(c, s, k * dt, 125.0, 0.0);
    ASSERT_NEAR(d.generator_torque - previous, 15000.0 * dt, 1e-6) << k;
  }
  EXPECT_NEAR(d.generator_torque, start + 15000.0 * ramp * dt, 1e-4);
  for (int k = ramp + 1; k <= ramp + 400; ++k) d = call(c, s, k * dt, 125.0, 0.0);
  EXPECT_NEAR(d.generator_torque, target, 1e-6);  // reached and held
  // And down: back to 100 rad/s; once the pitch demand the law sees is below 1° (region 2), the
  // demand falls at 15,000 N m/s until it reaches K ω².
  int falling = 0;
  for (int k = ramp + 401; k <= ramp + 2400; ++k) {
    const double previous = d.generator_torque, pitch_seen = s.pitch_command;
    d = call(c, s, k * dt, 100.0, s.pitch_command);
    if (pitch_seen < p.region3_min_pitch && previous - 15000.0 * dt > p.region2_gain * 100.0 * 100.0) {
      ASSERT_NEAR(d.generator_torque - previous, -15000.0 * dt, 1e-6) << k;
      ++falling;
    }
  }
  EXPECT_GT(falling, 500);
  EXPECT_NEAR(d.generator_torque, p.region2_gain * 100.0 * 100.0, 1e-6);
}

TEST(BaselineController, PitchRateLimitIsHitAndHeld) {
  auto p = BaselineParameters::onshore();
  p.corner_frequency = 1e6;
  const BaselineController c(p);
  BaselineController::State s;
  const double dt = p.sample_time;
  // A 17 rad/s overspeed asks for KP e = 0.32 rad at once: the demand ramps at 8°/s from the
  // measured pitch (an ideal actuator: the measurement is the last demand).
  call(c, s, 0.0, p.reference_speed, 0.0);
  for (int k = 1; k <= 400; ++k) {
    const double measured = s.pitch_command;
    const auto d = call(c, s, k * dt, p.reference_speed + 17.0, measured);
    ASSERT_NEAR(d.pitch - measured, 0.1396263 * dt, 1e-12) << k;
  }
  EXPECT_NEAR(s.pitch_command, 0.1396263 * 400 * dt, 1e-9);
  // The limit is on the measured pitch: a lagging actuator gets a demand one step ahead of it.
  const auto d = call(c, s, 401 * dt, p.reference_speed + 17.0, 0.05);
  EXPECT_NEAR(d.pitch, 0.05 + 0.1396263 * dt, 1e-12);
  // Underspeed: down at −8°/s.
  for (int k = 402; k <= 500; ++k) {
    const double measured = s.pitch_command;
    const auto down = call(c, s, k * dt, p.reference_speed - 30.0, measured);
    ASSERT_NEAR(down.pitch - measured, -0.1396263 * dt, 1e-12) << k;
  }
}

TEST(BaselineController, FirstCallHoldsTheMeasuredPitch) {
  for (const auto& p : {BaselineParameters::onshore(), BaselineParameters::oc3_hywind()}) {
    const BaselineController c(p);
    BaselineController::State s;
    // DISCON: PitCom = BlPitch and IntSpdErr = PitCom/(GK KI), so zero speed error holds the pitch.
    for (int k = 0; k <= 8000; ++k) call(c, s, k * p.sample_time, p.reference_speed, 0.2);
    EXPECT_NEAR(s.pitch_command, 0.2, 1e-12);
    EXPECT_NEAR(s.integral_error, 0.2 / (p.gain_correction(0.2) * p.integral_gain), 1e-9);
  }
}

TEST(BaselineController, StepLeavesItsInputStateAlone) {
  // The state is the caller's: a step from the same state gives the same demands (a rewind).
  const BaselineController c(BaselineParameters::onshore());
  BaselineController::State start, after, again;
  c.step(start, start, 0.0, 120.0, 0.0);
  const BaselineController::State copy = start;
  const auto first = c.step(start, after, 0.00125, 126.0, 0.0);
  EXPECT_EQ(start.filtered_speed, copy.filtered_speed);
  EXPECT_EQ(start.integral_error, copy.integral_error);
  EXPECT_EQ(start.last_sample_time, copy.last_sample_time);
  const auto second = c.step(start, again, 0.00125, 126.0, 0.0);
  EXPECT_EQ(first.pitch, second.pitch);
  EXPECT_EQ(first.generator_torque, second.generator_torque);
  EXPECT_EQ(after.filtered_speed, again.filtered_speed);
  EXPECT_GT(after.filtered_speed, start.filtered_speed);
}

TEST(BaselineController, PiLawWithGainSchedule) {
  auto p = BaselineParameters::onshore();
  EXPECT_DOUBLE_EQ(p.gain_correction(0.0), 1.0);
  EXPECT_DOUBLE_EQ(p.gain_correction(p.gain_schedule_pitch), 0.5);
  const BaselineController c(p);
  const double dt = p.sample_time;
  // A constant speed error e (the filter starts at the measurement and stays there), small enough
  // that neither the rate nor the pitch limit binds: θ_k = GK(θ_{k−1}) (KP e + KI ∫e), ∫e = e t
  // counted from one sample before the first call.
  const double e = 0.005;
  BaselineController::State s;
  double pitch = 0.0;
  for (int k = 0; k <= 8000; ++k) {
    const double gain = p.gain_correction(pitch);
    pitch = call(c, s, k * dt, p.reference_speed + e, pitch).pitch;
    const double integral = e * (k + 1) * dt;
    ASSERT_NEAR(pitch, gain * (p.proportional_gain * e + p.integral_gain * integral), 1e-14) << k;
  }
  // Over 10 s the pitch stays small against PC_KK: close to the unscheduled ramp KP e + KI e t.
  const double t = 8001 * dt;
  EXPECT_NEAR(pitch, p.proportional_gain * e + p.integral_gain * e * t, 0.01 * pitch);

  // At θ = PC_KK the same error moves the pitch half as much: GK = ½ (the filter out of the way,
  // the error below what the rate limit lets through in one sample).
  auto unfiltered = p;
  unfiltered.corner_frequency = 1e6;
  const BaselineController fast(unfiltered);
  const double step_error = 0.005;
  const auto response = [&](double start) {
    BaselineController::State at;
    call(fast, at, 0.0, p.reference_speed, start);
    return call(fast, at, dt, p.reference_speed + step_error, start).pitch - start;
  };
  EXPECT_NEAR(response(p.gain_schedule_pitch), 0.5 * response(0.0), 1e-12);
  EXPECT_NEAR(response(0.0), p.proportional_gain * step_error + p.integral_gain * step_error * dt, 1e-14);
}

TEST(BaselineController, IntegratorSaturatesAtThePitchLimits) {
  auto p = BaselineParameters::onshore();
  p.corner_frequency = 1e6;
  const BaselineController c(p);
  const double dt = p.sample_time;
  BaselineController::State s;
  // Underspeed for 20 s at zero pitch: the integral stays at PC_MinPit/(GK KI) = 0, no windup …
  int k = 0;
  for (; k <= 16000; ++k) call(c, s, k * dt, 100.0, s.pitch_command);
  EXPECT_EQ(s.integral_error, 0.0);
  EXPECT_EQ(s.pitch_command, 0.0);
  // … so an overspeed pitches at once.
  const double e = 0.005;
  call(c, s, k * dt, p.reference_speed + e, s.pitch_command);
  EXPECT_NEAR(s.pitch_command, p.proportional_gain * e + p.integral_gain * e * dt, 1e-14);

  // A large overspeed for 60 s: the pitch rides to PC_MaxPit and the integral stops at
  // PC_MaxPit/(GK KI) …
  for (const int end = k + 48000; k <= end; ++k) call(c, s, k * dt, p.reference_speed + 100.0, s.pitch_command);
  EXPECT_DOUBLE_EQ(s.pitch_command, p.max_pitch);
  const double gain = p.gain_correction(p.max_pitch);
  EXPECT_NEAR(s.integral_error, p.max_pitch / (gain * p.integral_gain), 1e-9);
  // … so a small underspeed pitches back at once.
  const double before = s.pitch_command;
  call(c, s, k * dt, p.reference_speed - e, s.pitch_command);
  EXPECT_LT(s.pitch_command, before);
  EXPECT_NEAR(s.pitch_command, gain * (-p.proportional_gain * e + p.integral_gain * (s.integral_error)), 1e-12);
}

/// The generator-speed history of a one-DOF rotor, J dΩ/dt = T_aero(θ, V) − N T_gen, under the
/// controller, with an ideal pitch actuator (the measured pitch is the last demand) and the
/// aerodynamics of Jonkman 2009 §7.2 linearised in pitch about the wind's rated-power pitch θ_V,
/// ∂P/∂θ = S0 (1 + θ/θ_K), T_aero = P/Ω0 (aerodynamic damping neglected, as that derivation does).
/// The wind steps from 12 to 13 m/s at t = 5 s: θ_V from 3.83° to 6.60° (Jonkman 2009 Table 7-1,
/// the rated-power pitch of each wind speed).
struct Response {
  double peak_error = 0.0;   ///< rad/s, largest generator overspeed
  double peak_time = 0.0;    ///< s after the step
  double final_error = 0.0;  ///< rad/s at the end
  double final_pitch = 0.0;  ///< rad at the end
  double settle_time = 0.0;  ///< s after the step, last time the error left ±0.5 % of PC_RefSpd
};
Response wind_step(const BaselineParameters& p, double duration) {
  const BaselineController c(p);
  const double rotor_reference = p.reference_speed / gearbox_ratio;  // Ω0, 12.1 rpm
  const auto aero_torque = [&](double pitch, double rated_pitch) {
    const double power =
        p.rated_power + power_sensitivity * ((pitch - rated_pitch) +
                                             (pitch * pitch - rated_pitch * rated_pitch) / (2.0 * doubling_pitch));
    return power / rotor_reference;
  };
  const double dt = p.sample_time, step_time = 5.0;
  double rotor_speed = rotor_reference, pitch = 3.83 * deg;
  BaselineController::State s;
  Response r;
  for (int k = 0; k * dt <= step_time + duration; ++k) {
    const double t = k * dt;
    const double generator_speed = gearbox_ratio * rotor_speed;
    const auto d = c.step(s, s, t, generator_speed, pitch);
    const double rated_pitch = t < step_time ? 3.83 * deg : 6.60 * deg;
    rotor_speed += dt * (aero_torque(pitch, rated_pitch) - gearbox_ratio * d.generator_torque) / drivetrain_inertia;
    pitch = d.pitch;
    const double error = generator_speed - p.reference_speed;
    if (error > r.peak_error) {
      r.peak_error = error;
      r.peak_time = t - step_time;
    }
    if (std::abs(error) > 0.005 * p.reference_speed) r.settle_time = t - step_time;
    r.final_error = error;
    r.final_pitch = pitch;
  }
  return r;
}

TEST(BaselineController, ClosedLoopSettlesAfterAWindStepAndOc3IsSlower) {
  const Response onshore = wind_step(BaselineParameters::onshore(), 120.0);
  const Response oc3 = wind_step(BaselineParameters::oc3_hywind(), 120.0);
  for (const Response& r : {onshore, oc3}) {
    EXPECT_LT(std::abs(r.final_error), 1e-3 * 122.9096);  // back to PC_RefSpd
    EXPECT_NEAR(r.final_pitch, 6.60 * deg, 1e-4);         // at the new wind's pitch
  }
  // The detuned loop (0.2 against 0.6 rad/s, the same damping ratio) is three times slower in
  // the linear model; the speed filter, the onshore constant-power torque and the scheduled gains move it.
  EXPECT_NEAR(oc3.peak_time / onshore.peak_time, 3.0, 0.5);      // 2.75 measured
  EXPECT_NEAR(oc3.settle_time / onshore.settle_time, 3.0, 0.5);  // 3.39 measured
  EXPECT_GT(oc3.peak_error, 2.0 * onshore.peak_error);           // 13.1 against 5.6 rad/s
  EXPECT_LT(onshore.settle_time, 15.0);                          // within ±0.5 % of PC_RefSpd
  EXPECT_LT(oc3.settle_time, 50.0);
  std::printf("onshore: peak %.3f rad/s at %.2f s, settled %.2f s; oc3: peak %.3f rad/s at %.2f s, settled %.2f s\n",
              onshore.peak_error, onshore.peak_time, onshore.settle_time, oc3.peak_error, oc3.peak_time,
              oc3.settle_time);
}

TEST(BaselineController, ParsesYaml) {
  const auto p = tdsim::parse_baseline_parameters(meshes::ConfigNode::load_string(
      "preset: oc3_hywind\nsample_time: 0.01\nmax_pitch_rate: 0.1\nregion3_torque: constant_power\n", "test.yaml"));
  EXPECT_DOUBLE_EQ(p.sample_time, 0.01);
  EXPECT_DOUBLE_EQ(p.max_pitch_rate, 0.1);
  EXPECT_DOUBLE_EQ(p.integral_gain, 0.0008965149);  // the preset's
  EXPECT_FALSE(p.constant_torque_region3);
  const auto defaults = tdsim::parse_baseline_parameters(meshes::ConfigNode::load_string("{}", "test.yaml"));
  EXPECT_DOUBLE_EQ(defaults.proportional_gain, 0.01882681);
  EXPECT_FALSE(defaults.constant_torque_region3);
}

TEST(BaselineController, RefusesBadParameters) {
  const auto parse = [](const std::string& text) {
    return [text] { tdsim::parse_baseline_parameters(meshes::ConfigNode::load_string(text, "test.yaml")); };
  };
  expect_input_error(parse("proportional_gian: 0.01\n"), {"test.yaml", "unknown key 'proportional_gian'"});
  expect_input_error(parse("preset: hywind\n"), {"preset", "onshore or oc3_hywind", "hywind"});
  expect_input_error(parse("region3_torque: maximal\n"), {"region3_torque", "constant_power or constant_torque"});
  expect_input_error(parse("corner_frequency: -1\n"), {"test.yaml:1: corner_frequency: must be positive, got -1"});
  expect_input_error(parse("sample_time: 0\n"), {"sample_time: must be positive"});
  expect_input_error(parse("integral_gain: 0\n"), {"integral_gain: must be positive"});
  expect_input_error(parse("max_pitch_rate: -0.1\n"), {"max_pitch_rate: must be positive"});
  expect_input_error(parse("min_pitch: 0.5\nmax_pitch: 0.2\n"), {"test.yaml:2: max_pitch: must be above min_pitch"});
  expect_input_error(parse("region2_start_speed: 60\n"), {"region2_start_speed: must be above cut_in_speed"});
  expect_input_error(parse("max_torque: 40000\n"),
                     {"max_torque: must be at least rated_power / rated_generator_speed"});
  expect_input_error(parse("region2_gain: 3.5\n"), {"region2_gain: must be at most"});
  expect_input_error(parse("sample_time: fast\n"), {"sample_time", "expected a number"});
  // A preset value that a given key makes inconsistent is named as the preset's.
  expect_input_error(parse("rated_power: 6.0e6\n"), {"'max_torque' (the preset's value) must be at least"});
  // The constructor applies the same checks to parameters built in code.
  auto p = BaselineParameters::onshore();
  p.max_torque_rate = 0.0;
  expect_input_error([&] { BaselineController{p}; }, {"'max_torque_rate' must be positive"});
}

}  // namespace
