// The DISCON interface (tdsim/control/discon_controller.hpp) against the built-in baseline: the test
// library tests/tdsim/discon_baseline/discon_baseline.c is the NREL 5 MW baseline controller of
// Jonkman, Butterfield, Musial & Scott (2009), "Definition of a 5-MW Reference Wind Turbine for
// Offshore System Development", NREL/TP-500-38060, §7 ("Jonkman 2009"), written again in C from the
// logic of its DISCON.f90, with the OC3-Hywind gains of Jonkman (2010), NREL/TP-500-47535, §7, by its
// INFILE. The avrSWAP record numbers are those of OpenFAST's ServoDyn (BladedInterface.f90,
// Fill_avrSWAP and Retrieve_avrSWAP; the Bladed User Manual, Appendix A). Units: s, rad, rad/s, N m.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <any>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "meshes/error.hpp"
#include "tdsim/checkpoint.hpp"
#include "tdsim/control/baseline_controller.hpp"
#include "tdsim/control/discon_controller.hpp"

namespace {

using tdsim::BaselineParameters;
using tdsim::BaselineTurbineController;
using tdsim::ControllerDemand;
using tdsim::ControllerInputs;
using tdsim::DisconController;
using tdsim::DisconSettings;

const std::string baseline_library = DISCON_BASELINE_LIBRARY;
const std::string nosymbol_library = DISCON_NOSYMBOL_LIBRARY;
constexpr double gearbox_ratio = 97.0;   // Jonkman 2009 Table 1-1
constexpr double sample_time = 0.00125;  // the controller's period (BaselineParameters, the library's default)

/// The files the tests wrote, removed after the last test.
std::vector<std::string>& written_files() {
  static std::vector<std::string> files;
  return files;
}
class RemoveWrittenFiles : public testing::Environment {
 public:
  void TearDown() override {
    for (const auto& file : written_files()) std::filesystem::remove(file);
  }
};
[[maybe_unused]] testing::Environment* const remove_written_files =
    testing::AddGlobalTestEnvironment(new RemoveWrittenFiles);

/// A file in the test's temporary directory holding `text`; its path (the process id in the name:
/// ctest runs the tests of this file in parallel processes).
std::string write_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(testing::TempDir()) / (std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  written_files().push_back(path.string());
  return path.string();
}

/// The settings of the test library with the INFILE `input_file`.
DisconSettings baseline_settings(const std::string& input_file) {
  DisconSettings s;
  s.library = baseline_library;
  s.input_file = input_file;
  s.name = "discon_baseline";
  s.output_name = "test_discon";
  return s;
}

/// The INFILE choosing the OC3-Hywind gains.
std::string oc3_input_file() { return write_file("discon_oc3.in", "# Jonkman 2010 §7\npreset oc3_hywind\n"); }

/// A deterministic generator-speed history (rad/s) through regions 1, 1½, 2, 2½ and 3 and back:
/// 60 rad/s (below cut-in, 70.16), a ramp to 135 (above PC_RefSpd, 122.91: the pitch loop acts),
/// a step down to 110 (region 2: the pitch returns to zero, the torque rate limit acts), a step up
/// to 128, then 124; on it two sines (1.3 Hz, 7.1 Hz) and a uniform pseudo-random noise of ± 0.6
/// rad/s drawn per step (`noise`).
double speed_history(double t, double noise) {
  double base = 0.0;
  if (t < 3.0) {
    base = 60.0;
  } else if (t < 28.0) {
    base = 60.0 + (135.0 - 60.0) * (t - 3.0) / 25.0;
  } else if (t < 36.0) {
    base = 135.0;
  } else if (t < 44.0) {
    base = 110.0;
  } else if (t < 50.0) {
    base = 128.0;
  } else {
    base = 124.0;
  }
  return base + 0.8 * std::sin(2.0 * std::numbers::pi * 1.3 * t) +
         0.5 * std::sin(2.0 * std::numbers::pi * 7.1 * t + 0.3) + noise;
}

/// A linear congruential generator: the same noise for both controllers and every run.
struct Noise {
  std::uint64_t state = 12345;
  double next() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return 1.2 * (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5);
  }
};

/// The measurements at step n: the speed of the history, blade pitch and torque the built-in's last
/// demands (a perfect actuator; both controllers see the same inputs).
ControllerInputs inputs(double t, double step, double speed, const ControllerDemand& last) {
  ControllerInputs in;
  in.time = t;
  in.step = step;
  in.generator_speed = speed;
  in.rotor_speed = speed / gearbox_ratio;
  in.blade_pitch = last.blade_pitch;
  in.generator_torque = last.generator_torque;
  in.electrical_power = 0.944 * last.generator_torque * speed;
  in.hub_wind_speed = 11.4;
  in.azimuth = std::fmod(t * speed / gearbox_ratio, 2.0 * std::numbers::pi);
  in.nacelle_yaw = 0.0;
  return in;
}

/// One float32 round-off at x: the spacing of float32 numbers there (the least normal one at 0).
double float32_ulp(double x) {
  const float f = std::abs(static_cast<float>(x));
  return static_cast<double>(std::nextafter(f, std::numeric_limits<float>::infinity()) - f);
}

/// A dyadic sample time, 2⁻¹⁰ s (0.98 ms, near DISCON's 1.25 ms): its multiples up to 2¹⁴ s are
/// float32 numbers, so the time in avrSWAP(2) is exact and both controllers see the same Δt.
constexpr double dyadic_sample_time = 1.0 / 1024.0;

/// The INFILE of the test library: `preset` and the dyadic sample time.
std::string dyadic_input_file(const std::string& preset) {
  return write_file("discon_" + preset + "_dyadic.in",
                    "# Jonkman 2009 §7.2 or Jonkman 2010 §7\npreset " + preset + "\nsample_time 0.0009765625\n");
}

/// The built-in's parameters of `preset` at the dyadic sample time.
BaselineParameters dyadic_parameters(const std::string& preset) {
  auto p = preset == "oc3_hywind" ? BaselineParameters::oc3_hywind() : BaselineParameters::onshore();
  p.sample_time = dyadic_sample_time;
  return p;
}

/// The largest differences between the DISCON library and the built-in over a run, and what the
/// run went through (so that a pass means something).
struct Comparison {
  double torque = 0.0;       ///< N m, the largest |ΔT|
  double pitch = 0.0;        ///< rad, the largest |Δθ| of any blade
  double torque_ulps = 0.0;  ///< the largest |ΔT| in float32 round-offs of T
  double pitch_ulps = 0.0;   ///< the largest |Δθ| in float32 round-offs of θ (1e-12 rad at least)
  long torque_beyond = 0;    ///< samples with |ΔT| > 0.1 N m
  long steps = 0;
  double first_beyond_time = -1.0, first_beyond_pitch = 0.0;  ///< s, rad: the first such sample, the pitch before it
  double max_pitch = 0.0, max_torque = 0.0, min_torque = 1e30;
  long samples = 0;  ///< steps where the built-in's demands changed
};

/// Both controllers driven by the same history for `duration` s at the simulation step `step`.
/// With `float32_inputs`, the speed and the fed-back pitch and torque are rounded to float32 before
/// both see them, so that the built-in gets exactly what avrSWAP carries to the library.
Comparison compare(const BaselineParameters& parameters, DisconSettings settings, double step, double duration,
                   bool float32_inputs) {
  const BaselineTurbineController builtin(parameters, "builtin");
  const DisconController discon(std::move(settings));
  std::any builtin_state = builtin.initial_state();
  std::any discon_state = discon.initial_state();
  ControllerDemand last;  // the initial pitch 0 and torque 0
  Noise noise;
  Comparison c;
  const auto round = [float32_inputs](double x) {
    return float32_inputs ? static_cast<double>(static_cast<float>(x)) : x;
  };
  const auto steps = static_cast<long>(std::llround(duration / step));
  for (long n = 0; n <= steps; ++n) {
    const double t = static_cast<double>(n) * step;
    ControllerDemand fed = last;
    fed.generator_torque = round(fed.generator_torque);
    for (auto& pitch : fed.blade_pitch) pitch = round(pitch);
    const ControllerInputs in = inputs(t, step, round(speed_history(t, noise.next())), fed);
    const ControllerDemand b = builtin.step(in, builtin_state);
    const ControllerDemand d = discon.step(in, discon_state);
    const double dt = std::abs(d.generator_torque - b.generator_torque);
    c.torque = std::max(c.torque, dt);
    c.torque_ulps = std::max(c.torque_ulps, dt / std::max(float32_ulp(b.generator_torque), 1e-9));
    if (dt > 0.1 && c.torque_beyond++ == 0) {
      c.first_beyond_time = t;
      c.first_beyond_pitch = last.blade_pitch[0];
    }
    for (int k = 0; k < 3; ++k) {
      const double dp = std::abs(d.blade_pitch[k] - b.blade_pitch[k]);
      c.pitch = std::max(c.pitch, dp);
      c.pitch_ulps = std::max(c.pitch_ulps, dp / std::max(float32_ulp(b.blade_pitch[k]), 1e-12));
    }
    if (b.generator_torque != last.generator_torque || b.blade_pitch[0] != last.blade_pitch[0]) ++c.samples;
    c.max_pitch = std::max(c.max_pitch, b.blade_pitch[0]);
    c.max_torque = std::max(c.max_torque, b.generator_torque);
    c.min_torque = std::min(c.min_torque, b.generator_torque);
    ++c.steps;
    last = b;
  }
  std::printf(
      "step %g s: max |dT| = %.3g N m (%.3g float32 ulps), max |dtheta| = %.3g rad (%.3g ulps), %ld of %ld "
      "steps beyond 0.1 N m (the first at t = %g s, the pitch before it %.9g rad)\n",
      step, c.torque, c.torque_ulps, c.pitch, c.pitch_ulps, c.torque_beyond, c.steps, c.first_beyond_time,
      c.first_beyond_pitch);
  return c;
}

/// That a run went through every region and both loops.
void expect_coverage(const Comparison& c) {
  EXPECT_GT(c.max_pitch, 5.0 * std::numbers::pi / 180.0);  // the pitch loop acted
  EXPECT_EQ(c.min_torque, 0.0);                            // region 1
  EXPECT_GT(c.max_torque, 43000.0);                        // region 3 (VS_RtPwr/PC_RefSpd = 43,093.55 N m)
  EXPECT_GT(c.samples, 10000);
}

// When the library gets exactly what the built-in gets (float32 times, speeds and pitches: avrSWAP
// is REAL(C_FLOAT)), the two compute the same algorithm in double and differ only by the float32
// rounding of the demands the library writes back into avrSWAP(45) and (47): at most one float32
// round-off (0.5 would be the rounding alone; 1 allows the double sums of the two codes, written
// differently, to fall on either side of a float32 rounding boundary).
constexpr double ulps_tolerance = 1.0;

TEST(DisconController, EqualsTheBuiltInAtTheControllerStep) {
  for (const std::string preset : {"onshore", "oc3_hywind"}) {
    const auto c = compare(dyadic_parameters(preset), baseline_settings(dyadic_input_file(preset)), dyadic_sample_time,
                           60.0, true);
    EXPECT_LE(c.torque_ulps, ulps_tolerance) << preset;
    EXPECT_LE(c.pitch_ulps, ulps_tolerance) << preset;
    expect_coverage(c);
  }
}

TEST(DisconController, EqualsTheBuiltInAtASmallerStep) {
  // Called at every step of DT/4, the library samples every 4th call (its own period), as the built-in.
  for (const std::string preset : {"onshore", "oc3_hywind"}) {
    const auto c = compare(dyadic_parameters(preset), baseline_settings(dyadic_input_file(preset)),
                           dyadic_sample_time / 4.0, 60.0, true);
    EXPECT_LE(c.torque_ulps, ulps_tolerance) << preset;
    EXPECT_LE(c.pitch_ulps, ulps_tolerance) << preset;
    expect_coverage(c);
  }
}

TEST(DisconController, CalledEverySampleTimeEqualsTheBuiltInAtASmallerStep) {
  // ServoDyn's DLL_DT: the interface calls the library every DT and holds the demands in between.
  auto settings = baseline_settings(dyadic_input_file("onshore"));
  settings.sample_time = dyadic_sample_time;
  const auto c = compare(dyadic_parameters("onshore"), settings, dyadic_sample_time / 8.0, 30.0, true);
  EXPECT_LE(c.torque_ulps, ulps_tolerance);
  EXPECT_LE(c.pitch_ulps, ulps_tolerance);
}

TEST(DisconController, Oc3HywindGainsDifferFromTheOnshoreOnes) {
  // The INFILE matters: the OC3-Hywind library against the onshore built-in is far outside round-off.
  const auto c = compare(dyadic_parameters("onshore"), baseline_settings(dyadic_input_file("oc3_hywind")),
                         dyadic_sample_time, 40.0, true);
  EXPECT_GT(c.pitch, 1e-4);
  EXPECT_GT(c.torque, 1.0);
}

// At DISCON's own 1.25 ms with the built-in given the double time and measurements, the library's
// float32 time (3.8e-6 s resolution at 60 s) makes each sample's Δt off by up to 0.3 %. Those
// errors telescope in the integral and the rate limits (Σ Δt = t_last − t_first), so the pitch stays
// within 2e-6 rad (1e-4°). The torque law is discontinuous where the last pitch command crosses
// VS_Rgn3MP (1°: region 3 by pitch, Jonkman 2009 §7.1), so a pitch 1e-7 rad apart on either side of
// 1° switches one sample's region, which the rate limit turns into at most VS_MaxRat DT = 18.75 N m
// a sample, kept until both reach the same target. Measured onshore: at t = 44.2 s, after the step
// to 128 rad/s, the last pitch command 0.0174532875 rad lay 2.5e-9 rad below 1°, and 0.8 % of the
// steps differ by one or two such steps (37.5 N m); none with the OC3-Hywind gains. Tested: 3
// VS_MaxRat DT (56 N m), fewer than 1 % of the steps beyond 0.1 N m.
TEST(DisconController, EqualsTheBuiltInWithDoubleInputsWithinTheFloat32Time) {
  for (const std::string preset : {"onshore", "oc3_hywind"}) {
    const auto parameters = preset == "oc3_hywind" ? BaselineParameters::oc3_hywind() : BaselineParameters::onshore();
    const std::string infile = write_file("discon_" + preset + ".in", "preset " + preset + "\n");
    for (const double step : {sample_time, sample_time / 4.0}) {
      const auto c = compare(parameters, baseline_settings(infile), step, 60.0, false);
      EXPECT_LE(c.pitch, 2e-6) << preset << " " << step;
      EXPECT_LE(c.torque, 3.0 * parameters.max_torque_rate * parameters.sample_time) << preset << " " << step;
      EXPECT_LE(c.torque_beyond, c.steps / 100) << preset << " " << step;
      expect_coverage(c);
    }
  }
}

TEST(DisconController, FillsTheRecordsAsServoDyn) {
  const std::string infile = oc3_input_file();
  DisconController discon(baseline_settings(infile));
  std::any state = discon.initial_state();
  ControllerDemand last;
  last.blade_pitch = {0.1, 0.1, 0.1};
  last.generator_torque = 40000.0;
  ControllerInputs in = inputs(2.5, 0.01, 120.0, last);
  in.nacelle_yaw = 0.2;
  discon.step(in, state);
  const auto& w = discon.swap();
  const auto r = [&w](int record) { return static_cast<double>(w[static_cast<std::size_t>(record - 1)]); };
  // BladedInterface.f90, Fill_avrSWAP.
  EXPECT_EQ(r(1), 0.0);                             // first call
  EXPECT_EQ(r(2), static_cast<double>(2.5f));       // time
  EXPECT_EQ(r(3), static_cast<double>(0.01f));      // communication interval: the step
  EXPECT_EQ(r(4), static_cast<double>(0.1f));       // blade 1 pitch
  EXPECT_NEAR(r(7), std::numbers::pi / 2.0, 1e-7);  // Ptch_Max
  EXPECT_NEAR(r(9), 0.1396263, 1e-7);               // PtchRate_Max
  EXPECT_EQ(r(10), 0.0);                            // pitch position actuator
  EXPECT_EQ(r(11), static_cast<double>(0.1f));      // the last pitch demand (the initial pitch)
  EXPECT_EQ(r(20), 120.0);                          // generator speed
  EXPECT_NEAR(r(21), 120.0 / 97.0, 1e-6);           // rotor speed
  EXPECT_EQ(r(23), 40000.0);                        // generator torque
  EXPECT_EQ(r(27), static_cast<double>(11.4f));     // hub wind speed
  EXPECT_EQ(r(28), 0.0);                            // collective pitch
  EXPECT_EQ(r(33), static_cast<double>(0.1f));      // blade 2 pitch
  EXPECT_EQ(r(34), static_cast<double>(0.1f));      // blade 3 pitch
  EXPECT_EQ(r(37), static_cast<double>(0.2f));      // nacelle yaw
  EXPECT_EQ(r(49), DisconController::message_length);
  EXPECT_EQ(r(50), static_cast<double>(infile.size() + 1));  // INFILE with its NUL
  EXPECT_EQ(r(51), static_cast<double>(std::string("test_discon").size() + 1));
  EXPECT_EQ(r(61), 3.0);
  EXPECT_EQ(r(62), 300.0);
  EXPECT_EQ(r(63), 85.0);
  EXPECT_EQ(r(129), DisconController::swap_size);
  // What DISCON.f90 writes back: contactor 1, the overrides 0, the pitch in 42–45, the torque in 47.
  EXPECT_EQ(r(35), 1.0);
  EXPECT_EQ(r(55), 0.0);
  EXPECT_EQ(r(56), 0.0);
  EXPECT_EQ(r(45), r(42));
  // DISCON.f90's first call informs with aviFAIL = 1: a message, kept, not an error.
  ASSERT_EQ(discon.messages().size(), 1u);
  EXPECT_NE(discon.messages()[0].find("NREL 5 MW baseline"), std::string::npos) << discon.messages()[0];
  // The final call: record 1 = −1, once.
  discon.finish();
  EXPECT_EQ(r(1), -1.0);
  EXPECT_THROW(discon.step(inputs(2.51, 0.01, 120.0, last), state), meshes::Error);
}

TEST(DisconController, IndividualPitchReadsRecords42To44) {
  // The blades measured at different pitches: DISCON.f90 rate-limits each from its own, so the
  // individual demands (42–44) differ and the collective one (45) is blade 1's.
  ControllerDemand last;
  last.blade_pitch = {0.10, 0.12, 0.14};
  last.generator_torque = 43000.0;
  for (const bool individual : {false, true}) {
    auto settings = baseline_settings("");
    settings.individual_pitch = individual;
    const DisconController discon(settings);
    std::any state = discon.initial_state();
    discon.step(inputs(0.0, sample_time, 122.9096, last), state);
    const auto d = discon.step(inputs(sample_time, sample_time, 122.9096, last), state);
    EXPECT_EQ(discon.swap()[27], individual ? 1.0f : 0.0f);  // record 28
    if (individual) {
      EXPECT_NEAR(d.blade_pitch[0], 0.10, 1e-3);
      EXPECT_NEAR(d.blade_pitch[1], 0.12, 1e-3);
      EXPECT_NEAR(d.blade_pitch[2], 0.14, 1e-3);
    } else {
      EXPECT_EQ(d.blade_pitch[1], d.blade_pitch[0]);
      EXPECT_EQ(d.blade_pitch[2], d.blade_pitch[0]);
      EXPECT_NEAR(d.blade_pitch[0], 0.10, 1e-3);
    }
  }
}

TEST(DisconController, SampleTimeHoldsTheDemandsBetweenCalls) {
  auto settings = baseline_settings("");
  settings.sample_time = 0.01;
  const DisconController discon(settings);
  std::any state = discon.initial_state();
  Noise noise;
  ControllerDemand last;
  std::uint64_t calls = 0;
  for (int n = 0; n <= 80; ++n) {
    const double t = n * 0.00125;
    const auto d = discon.step(inputs(t, 0.00125, speed_history(20.0 + t, noise.next()), last), state);
    const auto& s = std::any_cast<const DisconController::State&>(state);
    if (n % 8 == 0) {
      EXPECT_EQ(s.calls, ++calls) << t;    // a call every 0.01 s
      EXPECT_EQ(discon.swap()[2], 0.01f);  // record 3: the interface's interval
    } else {
      EXPECT_EQ(s.calls, calls) << t;
      EXPECT_EQ(d.generator_torque, last.generator_torque);
    }
    last = d;
  }
}

/// `call` throws an E of one sentence that holds every one of `phrases`.
template <class E = meshes::InputError, class F>
void expect_error(F&& call, const std::vector<std::string>& phrases) {
  try {
    call();
    ADD_FAILURE() << "no error for " << phrases.front();
  } catch (const E& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    for (const auto& phrase : phrases) EXPECT_NE(message.find(phrase), std::string::npos) << phrase << ": " << message;
  }
}

TEST(DisconController, MissingLibraryIsAnInputError) {
  auto settings = baseline_settings("");
  settings.library = "/nonexistent/libdiscon.so";
  expect_error([&] { DisconController c(settings); }, {"/nonexistent/libdiscon.so", "no such file"});
}

TEST(DisconController, FileThatIsNoLibraryIsAnInputError) {
  auto settings = baseline_settings("");
  settings.library = write_file("not_a_library.so", "this is text\n");
  expect_error([&] { DisconController c(settings); }, {settings.library, "cannot be loaded"});
}

TEST(DisconController, LibraryWithoutDisconIsAnInputError) {
  auto settings = baseline_settings("");
  settings.library = nosymbol_library;
  // dlerror's "undefined symbol: DISCON" names the symbol too.
  expect_error([&] { DisconController c(settings); }, {nosymbol_library, "no symbol DISCON", "undefined symbol"});
}

TEST(DisconController, NegativeAviFailIsAnInputErrorWithTheMessage) {
  const std::string infile = write_file("discon_fail.in", "preset onshore\nfail the input file says fail\n");
  const DisconController discon(baseline_settings(infile));
  std::any state = discon.initial_state();
  expect_error([&] { discon.step(inputs(0.5, sample_time, 100.0, ControllerDemand{}), state); },
               {baseline_library, "t = 0.5 s", "aviFAIL = -1", "the input file says fail"});
  // An INFILE the library cannot open: its own message.
  const DisconController missing(baseline_settings("/nonexistent/DISCON.IN"));
  std::any other = missing.initial_state();
  expect_error([&] { missing.step(inputs(0.0, sample_time, 100.0, ControllerDemand{}), other); },
               {baseline_library, "cannot open the input file '/nonexistent/DISCON.IN'"});
}

TEST(DisconController, CannotBeRewound) {
  const DisconController discon(baseline_settings(""));
  std::any state = discon.initial_state();
  ControllerDemand last;
  for (int n = 0; n < 10; ++n) last = discon.step(inputs(n * sample_time, sample_time, 100.0, last), state);
  std::any copy = state;
  discon.step(inputs(10 * sample_time, sample_time, 100.0, last), state);
  expect_error<meshes::Error>([&] { discon.step(inputs(10 * sample_time, sample_time, 100.0, last), copy); },
                              {"cannot be rewound", "10 calls", "11"});
  std::any fresh = discon.initial_state();
  EXPECT_THROW(discon.step(inputs(0.0, sample_time, 100.0, last), fresh), meshes::Error);
}

TEST(DisconController, CheckpointCarriesTheLibrarysStateToANewInstance) {
  // OpenFAST's pack and unpack calls (avrSWAP(1) = −8, −9): controller a runs 20 s of the speed
  // history (regions 1 to 3) with the OC3-Hywind gains, is saved, and b — a fresh copy of the library
  // that has made its own first call at t = 0 — is loaded from it; through the next 30 s both give
  // the same demands bit for bit, and the avrSWAP after every call is the same. Without the load, b
  // differs. A library without the calls is refused, and so is a state that is not the current one.
  const std::string infile = oc3_input_file();
  const DisconController a(baseline_settings(infile)), b(baseline_settings(infile)),
      unloaded(baseline_settings(infile));
  std::any sa = a.initial_state(), sb = b.initial_state(), su = unloaded.initial_state();
  ControllerDemand last;
  Noise noise;
  const int split = 16000;  // 20 s
  for (int n = 0; n < split; ++n) {
    const double t = n * sample_time;
    last = a.step(inputs(t, sample_time, speed_history(t, noise.next()), last), sa);
  }
  tdsim::CheckpointWriter out;
  a.save_state(sa, out);
  const ControllerInputs first = inputs(0.0, sample_time, 60.0, ControllerDemand{});
  b.step(first, sb);  // as the System's initial state calls it
  unloaded.step(first, su);
  tdsim::CheckpointReader in(out.bytes(), "the test's checkpoint");
  sb = b.initial_state();
  b.load_state(in, sb);
  EXPECT_TRUE(in.at_end());
  bool unloaded_differs = false;
  for (int n = split; n < split + 24000; ++n) {
    const double t = n * sample_time;
    const ControllerInputs in_n = inputs(t, sample_time, speed_history(t, noise.next()), last);
    const auto da = a.step(in_n, sa);
    const auto db = b.step(in_n, sb);
    const auto du = unloaded.step(in_n, su);
    ASSERT_EQ(db.generator_torque, da.generator_torque) << "t = " << t;
    ASSERT_EQ(db.blade_pitch, da.blade_pitch) << "t = " << t;
    ASSERT_TRUE(b.swap() == a.swap()) << "t = " << t;
    unloaded_differs = unloaded_differs || du.generator_torque != da.generator_torque;
    last = da;
  }
  EXPECT_TRUE(unloaded_differs);
  // A copy of an old state cannot be saved; a library without the calls writes nothing.
  std::any old = sa;
  a.step(inputs((split + 24000) * sample_time, sample_time, 120.0, last), sa);
  tdsim::CheckpointWriter ignored;
  expect_error<meshes::Error>([&] { a.save_state(old, ignored); }, {"only its current state can be checkpointed"});
  auto settings = baseline_settings(infile);
  settings.library = DISCON_NOCHECKPOINT_LIBRARY;
  const DisconController without(settings);
  std::any sw = without.initial_state();
  without.step(first, sw);
  expect_error<meshes::InputError>([&] { without.save_state(sw, ignored); },
                                   {DISCON_NOCHECKPOINT_LIBRARY, "wrote nothing when asked for its state at t = 0 s",
                                    "it does not support checkpoints"});
}

TEST(DisconController, TwoInstancesDoNotShareState) {
  // Two turbines on the same library, called in turn with different histories: each equals its own
  // built-in, as if alone (to one float32 round-off, as above). The private copies are two files,
  // removed with their controllers.
  const auto parameters = dyadic_parameters("onshore");
  const BaselineTurbineController builtin(parameters, "builtin");
  const std::string infile = dyadic_input_file("onshore");
  const auto f32 = [](double x) { return static_cast<double>(static_cast<float>(x)); };
  const auto fed = [&f32](ControllerDemand d) {
    d.generator_torque = f32(d.generator_torque);
    for (auto& pitch : d.blade_pitch) pitch = f32(pitch);
    return d;
  };
  std::string copy_a, copy_b;
  {
    const DisconController a(baseline_settings(infile)), b(baseline_settings(infile));
    copy_a = a.loaded_path();
    copy_b = b.loaded_path();
    EXPECT_NE(copy_a, copy_b);
    EXPECT_NE(copy_a, baseline_library);
    EXPECT_TRUE(std::filesystem::exists(copy_a));
    std::any sa = a.initial_state(), sb = b.initial_state();
    std::any ba = builtin.initial_state(), bb = builtin.initial_state();
    ControllerDemand la, lb;
    Noise noise;
    double ulps = 0.0;
    const auto compare_one = [&ulps](const ControllerDemand& d, const ControllerDemand& r) {
      ulps = std::max(
          ulps, std::abs(d.generator_torque - r.generator_torque) / std::max(float32_ulp(r.generator_torque), 1e-9));
      ulps = std::max(ulps,
                      std::abs(d.blade_pitch[0] - r.blade_pitch[0]) / std::max(float32_ulp(r.blade_pitch[0]), 1e-12));
    };
    for (int n = 0; n <= 40000; ++n) {
      const double t = n * dyadic_sample_time;
      // Turbine b 15 s ahead in the same history: other regions at the same time.
      const ControllerInputs ina = inputs(t, dyadic_sample_time, f32(speed_history(t, noise.next())), fed(la));
      const ControllerInputs inb = inputs(t, dyadic_sample_time, f32(speed_history(t + 15.0, 0.0)), fed(lb));
      const auto da = a.step(ina, sa);
      const auto db = b.step(inb, sb);
      const auto ra = builtin.step(ina, ba);
      const auto rb = builtin.step(inb, bb);
      compare_one(da, ra);
      compare_one(db, rb);
      la = ra;
      lb = rb;
    }
    EXPECT_LE(ulps, ulps_tolerance);
  }
  EXPECT_FALSE(std::filesystem::exists(copy_a));
  EXPECT_FALSE(std::filesystem::exists(copy_b));
}

TEST(DisconController, WithoutPrivateCopiesTwoInstancesShareTheLibrarysGlobals) {
  // Why the copy: dlopen of one path twice gives one library, one set of statics. b's first call
  // re-initialises what a was carrying, and a's demands jump.
  auto settings = baseline_settings("");
  settings.private_copy = false;
  const DisconController a(settings);
  EXPECT_EQ(a.loaded_path(), baseline_library);
  std::any sa = a.initial_state();
  ControllerDemand la;
  double t = 0.0;
  for (int n = 0; n < 8000; ++n, t += sample_time) la = a.step(inputs(t, sample_time, 130.0, la), sa);
  EXPECT_GT(la.blade_pitch[0], 0.05);  // the pitch loop has the pitch up
  const DisconController b(settings);
  std::any sb = b.initial_state();
  ControllerDemand lb;
  b.step(inputs(t, sample_time, 60.0, lb), sb);  // b starts at zero pitch, below cut-in
  const auto next = a.step(inputs(t + sample_time, sample_time, 130.0, la), sa);
  EXPECT_LT(next.generator_torque, 0.5 * la.generator_torque);  // a's filter now holds b's 60 rad/s
}

}  // namespace
