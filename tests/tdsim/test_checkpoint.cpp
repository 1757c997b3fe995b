// Checkpoints and resume (issue #16; tdsim/README.md, *Checkpoints*): a run interrupted at a random
// step and resumed from its last checkpoint ends bit-identical to the uninterrupted run — every row
// of every channel and the final state — with every component that carries a state between steps:
// the radiation's convolution history, the catenary's held solve, the lumped-mass lines, the turbine
// (induction, warm starts, dynamic inflow and stall, the baseline controller) and each integrator's own history
// (abm4's rates, trapezoidal's kept Jacobian). The reference is the same run without interruption:
// no number here was written by hand. The models are the committed OC3 examples on the real WAMIT
// files of ../shared/data (the tests skip without them).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <random>
#include <thread>

#include "helpers.hpp"
#include "meshes/error.hpp"
#include "tdsim/model_config.hpp"
#include "tdsim/simulation.hpp"
#include "tdsim/system.hpp"

namespace {

struct Interrupted {};

/// examples/nrel5mw/turbine.yaml with dynamic inflow and stall, in `dir`.
std::filesystem::path unsteady_turbine(const std::filesystem::path& dir) {
  std::ifstream in(test::source_dir() / "examples/nrel5mw/turbine.yaml");
  const std::string text(std::istreambuf_iterator<char>(in), {});
  const auto path = dir / "turbine.yaml";
  std::ofstream(path) << test::replaced(text, "aerodynamics: {tower_potential: true, tolerance: 1e-6}",
                                        "aerodynamics: {tower_potential: true, tolerance: 1e-6, "
                                        "dynamic_inflow: true, dynamic_stall: true}");
  return path;
}

/// examples/oc3/fowt.yaml (22 DOFs, catenary, Kaimal wind, JONSWAP waves) for `duration` s with the
/// convolution's history, dynamic inflow and stall, and `integrator`.
std::vector<std::string> fowt_overrides(const std::filesystem::path& dir, const std::string& integrator,
                                        double duration) {
  const double dt = integrator == "abm4" ? 0.005 : 0.0125;
  return {"hydro.database=" + (test::shared_data() / "oc3/Spar").string(),
          "hydro.radiation=convolution",
          "turbine.file=" + unsteady_turbine(dir).string(),
          "wind={type: kaimal, speed: 11.0, class: B, grid: [11, 11], width: 160, height: 160, time_step: 0.05, "
          "seed: 3}",
          fmt::format("simulation={{duration: {}, dt: {}, integrator: {}, ramp: 1, discard: 0.5}}", duration, dt,
                      integrator),
          "output={file: " + (dir / "fowt.out").string() + ", dt: 0.025}"};
}

/// Byte-equal: the same bits, so −0 ≠ 0 and a NaN equals only itself.
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}
bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), std::size_t(a.size()) * sizeof(double)) == 0);
}

/// The run of `system` with a checkpoint every `checkpoint_steps` steps, thrown out of at the
/// progress report of `crash_percent`, then resumed from its last checkpoint by `resumer` (another
/// System of the same model, as a new process would build it, or `system` itself).
tdsim::RunResult interrupted_and_resumed(const tdsim::System& system, tdsim::RunOptions options,
                                         const std::filesystem::path& checkpoint, long checkpoint_steps,
                                         int crash_percent, const tdsim::System* resumer = nullptr) {
  std::filesystem::remove(checkpoint);
  options.checkpoint_every = double(checkpoint_steps) * options.dt;
  options.checkpoint = checkpoint;
  options.fingerprint = "the test's inputs";
  options.progress = [crash_percent](int percent, double, double) {
    if (percent == crash_percent) throw Interrupted{};
  };
  EXPECT_THROW(tdsim::simulate(system, system.initial_state(), options), Interrupted);
  EXPECT_TRUE(std::filesystem::is_regular_file(checkpoint));
  options.progress = nullptr;
  options.resume = true;
  return tdsim::simulate(resumer != nullptr ? *resumer : system, tdsim::State{}, options);
}

/// `resumed` is `whole`, bit for bit.
void expect_identical(const tdsim::RunResult& whole, const tdsim::RunResult& resumed) {
  ASSERT_EQ(resumed.rows.size(), whole.rows.size());
  for (std::size_t r = 0; r < whole.rows.size(); ++r)
    ASSERT_TRUE(same_bits(resumed.rows[r], whole.rows[r])) << "row " << r << " (t = " << whole.rows[r][0] << " s)";
  EXPECT_TRUE(same_bits(resumed.final_state.q, whole.final_state.q));
  EXPECT_TRUE(same_bits(resumed.final_state.v, whole.final_state.v));
  EXPECT_TRUE(same_bits(resumed.final_state.x, whole.final_state.x));
  EXPECT_EQ(resumed.final_state.updates, whole.final_state.updates);
  for (std::size_t c = 0; c < whole.statistics.size(); ++c) {
    EXPECT_EQ(resumed.statistics[c].mean, whole.statistics[c].mean) << whole.channels[c].name;
    EXPECT_EQ(resumed.statistics[c].std, whole.statistics[c].std) << whole.channels[c].name;
  }
}

/// A random checkpoint interval and a later crash: (steps between checkpoints, percent of the crash).
std::pair<long, int> random_interruption(long steps, std::mt19937& random) {
  const long checkpoint_steps = std::uniform_int_distribution<long>(1, steps / 3)(random);
  const int first_percent = int(100 * checkpoint_steps / steps) + 1;
  return {checkpoint_steps, std::uniform_int_distribution<int>(first_percent, 99)(random)};
}

}  // namespace

TEST(Checkpoint, ResumedFowtRunIsBitIdenticalForEveryIntegrator) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const unsigned seed = std::random_device{}();
  SCOPED_TRACE(fmt::format("random seed {}", seed));
  std::mt19937 random(seed);
  for (const std::string integrator : {"rk4", "abm4", "trapezoidal"}) {
    SCOPED_TRACE(integrator);
    const auto dir = test::scratch_dir("checkpoint-fowt-" + integrator);
    const tdsim::System system(
        tdsim::load_model_config(test::source_dir() / "examples/oc3/fowt.yaml", fowt_overrides(dir, integrator, 2.5)));
    const auto options = tdsim::run_options(system);
    const auto whole = tdsim::simulate(system, system.initial_state(), options);
    const auto [every, crash] = random_interruption(whole.steps, random);
    SCOPED_TRACE(fmt::format("a checkpoint every {} steps, interrupted at {} %", every, crash));
    expect_identical(whole, interrupted_and_resumed(system, options, dir / "fowt.checkpoint", every, crash));
  }
}

TEST(Checkpoint, ResumedLumpedMooringRunIsBitIdentical) {
  // examples/oc3/moored.yaml with its lines as lumped masses (their nodes' own sub-stepped states)
  // in irregular waves, over the state-space radiation (continuous states).
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const unsigned seed = std::random_device{}();
  SCOPED_TRACE(fmt::format("random seed {}", seed));
  std::mt19937 random(seed);
  const auto dir = test::scratch_dir("checkpoint-lumped");
  const tdsim::System system(tdsim::load_model_config(
      test::source_dir() / "examples/oc3/moored.yaml",
      {"hydro.database=" + (test::shared_data() / "oc3/Spar").string(),
       "mooring={type: lumped, line_types: {chain: {diameter: 0.09, mass_per_length: 77.7066, ea: 384.243e6, "
       "seabed_friction: 0.001, cdn: 1.6, cdt: 0.1, can: 1.0, cat: 0.0, internal_damping: -0.8}}, points: [{name: "
       "anchor, type: fixed, position: [853.87, 0, -320]}, {name: fairlead, type: vessel, position: [5.2, 0, -70]}], "
       "lines: [{name: line, type: chain, from: anchor, to: fairlead, length: 902.2, segments: 20}], repeat: {count: "
       "3, angle_deg: 120}}",
       "waves={type: jonswap, hs: 3.6, tp: 10.2, gamma: 3.3, heading_deg: 30, seed: 5}",
       "simulation={duration: 6, dt: 0.0125, integrator: rk4, ramp: 1, discard: 0}",
       "output={file: " + (dir / "moored.out").string() + ", dt: 0.05}"}));
  const auto options = tdsim::run_options(system);
  const auto whole = tdsim::simulate(system, system.initial_state(), options);
  const auto [every, crash] = random_interruption(whole.steps, random);
  SCOPED_TRACE(fmt::format("a checkpoint every {} steps, interrupted at {} %", every, crash));
  expect_identical(whole, interrupted_and_resumed(system, options, dir / "moored.checkpoint", every, crash));
}

TEST(Checkpoint, ResumedRunOnADisconLibraryIsBitIdentical) {
  // The FOWT on the test's DISCON library (the NREL 5 MW baseline in C, with OpenFAST's pack and
  // unpack calls: avrSWAP(1) = −8 and −9 with the file in accINFILE) instead of the built-in
  // controller: interrupted, then resumed by a new System (a fresh copy of the library, as a new
  // process would load it), every row bit-identical to the uninterrupted run's.
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const unsigned seed = std::random_device{}();
  SCOPED_TRACE(fmt::format("random seed {}", seed));
  std::mt19937 random(seed);
  const auto dir = test::scratch_dir("checkpoint-discon");
  auto overrides = fowt_overrides(dir, "rk4", 2.5);
  overrides.push_back(fmt::format("turbine.controller={{discon: {}}}", DISCON_BASELINE_LIBRARY));
  const auto config = tdsim::load_model_config(test::source_dir() / "examples/oc3/fowt.yaml", overrides);
  const tdsim::System uninterrupted(config);
  const auto options = tdsim::run_options(uninterrupted);
  const auto whole = tdsim::simulate(uninterrupted, uninterrupted.initial_state(), options);
  const auto [every, crash] = random_interruption(whole.steps, random);
  SCOPED_TRACE(fmt::format("a checkpoint every {} steps, interrupted at {} %", every, crash));
  const tdsim::System crashed(config), resumed(config);
  expect_identical(whole, interrupted_and_resumed(crashed, options, dir / "discon.checkpoint", every, crash, &resumed));
}

TEST(Checkpoint, RefusalsAreOneSentence) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto dir = test::scratch_dir("checkpoint-refusals");
  auto overrides = fowt_overrides(dir, "rk4", 2.5);
  const auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const meshes::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  {
    // A DISCON library without OpenFAST's pack call writes nothing when asked: refused before the
    // first step (after the library's first call, in the initial state), leaving no checkpoint.
    auto with_discon = overrides;
    with_discon.push_back(fmt::format("turbine.controller={{discon: {}}}", DISCON_NOCHECKPOINT_LIBRARY));
    const tdsim::System system(tdsim::load_model_config(test::source_dir() / "examples/oc3/fowt.yaml", with_discon));
    auto options = tdsim::run_options(system);
    options.checkpoint_every = 0.5;
    options.checkpoint = dir / "discon.checkpoint";
    std::string m = "no error";
    try {
      tdsim::simulate(system, system.initial_state(), options);
    } catch (const meshes::Error& e) {
      m = e.what();
    }
    EXPECT_NE(m.find("wrote nothing when asked for its state at t = 0 s"), std::string::npos) << m;
    EXPECT_NE(m.find("it does not support checkpoints; run without --checkpoint-every"), std::string::npos) << m;
    EXPECT_NE(m.find(DISCON_NOCHECKPOINT_LIBRARY), std::string::npos) << m;
    EXPECT_FALSE(std::filesystem::exists(options.checkpoint));
  }
  const tdsim::System system(tdsim::load_model_config(test::source_dir() / "examples/oc3/fowt.yaml", overrides));
  auto options = tdsim::run_options(system);
  options.checkpoint = dir / "fowt.checkpoint";
  options.resume = true;
  // No checkpoint to resume from.
  auto m = message([&] { tdsim::simulate(system, tdsim::State{}, options); });
  EXPECT_NE(m.find("there is no checkpoint"), std::string::npos) << m;
  // One written for other inputs.
  options.resume = false;
  options.checkpoint_every = 0.25;
  options.fingerprint = "other inputs";
  options.progress = [](int percent, double, double) {
    if (percent == 50) throw Interrupted{};
  };
  EXPECT_THROW(tdsim::simulate(system, system.initial_state(), options), Interrupted);
  options.resume = true;
  options.fingerprint = "these inputs";
  m = message([&] { tdsim::simulate(system, tdsim::State{}, options); });
  EXPECT_NE(m.find("was written for other inputs"), std::string::npos) << m;
  // A truncated one.
  const auto size = std::filesystem::file_size(options.checkpoint);
  std::filesystem::resize_file(options.checkpoint, size / 2);
  options.fingerprint = "other inputs";
  m = message([&] { tdsim::simulate(system, tdsim::State{}, options); });
  EXPECT_NE(m.find("is truncated or was not written by this build"), std::string::npos) << m;
}

TEST(Checkpoint, KilledCliRunResumesToTheSameFiles) {
  // Run twice, the files are the same bytes. `tdsim run --checkpoint-every` killed (SIGKILL) at a
  // random moment after its first checkpoint,
  // then `--resume`: the .out's rows and the statistics are the uninterrupted run's, byte for byte,
  // and the checkpoint is gone once the run has ended.
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const unsigned seed = std::random_device{}();
  SCOPED_TRACE(fmt::format("random seed {}", seed));
  std::mt19937 random(seed);
  const auto dir = test::scratch_dir("checkpoint-cli");
  std::vector<std::string> arguments{"run", (test::source_dir() / "examples/oc3/fowt.yaml").string(), "--quiet"};
  for (const auto& o : fowt_overrides(dir, "abm4", 20.0)) {
    arguments.push_back("--set");
    arguments.push_back(o);
  }
  const auto shell = [&](const std::vector<std::string>& extra) {
    std::string s;
    for (const auto& a : arguments) s += " '" + a + "'";
    for (const auto& a : extra) s += " " + a;
    return s;
  };
  const auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  // The .out without its first line (the time it was written).
  const auto rows = [&](const std::filesystem::path& p) {
    const auto text = read(p);
    return text.substr(text.find('\n'));
  };
  const auto out = dir / "fowt.out", summary = dir / "fowt.summary.yaml", checkpoint = dir / "fowt.out.checkpoint";
  const auto whole = test::run_tool("tdsim", shell({}));
  ASSERT_EQ(whole.status, 0) << whole.err;
  const auto whole_rows = rows(out), whole_summary = read(summary);
  // Determinism: the same inputs and seeds, run again in another process, give the same bytes.
  ASSERT_EQ(test::run_tool("tdsim", shell({})).status, 0);
  EXPECT_EQ(rows(out), whole_rows);
  EXPECT_EQ(read(summary), whole_summary);
  std::filesystem::remove(out);
  std::filesystem::remove(summary);

  std::vector<char*> argv;
  const std::string tdsim = std::string(BIN_DIR) + "/tdsim";
  argv.push_back(const_cast<char*>(tdsim.c_str()));
  for (auto& a : arguments) argv.push_back(a.data());
  std::string every_flag = "--checkpoint-every", every = "2";
  argv.push_back(every_flag.data());
  argv.push_back(every.data());
  argv.push_back(nullptr);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  while (!std::filesystem::exists(checkpoint)) {
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, WNOHANG), 0) << "the run ended before its first checkpoint";
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 400)(random)));
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, WNOHANG), 0) << "the run ended before it could be killed";
  ::kill(child, SIGKILL);
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_FALSE(std::filesystem::exists(out));

  const auto resumed = test::run_tool("tdsim", shell({"--resume", "--checkpoint-every", "2"}));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(rows(out), whole_rows);
  EXPECT_EQ(read(summary), whole_summary);
  EXPECT_FALSE(std::filesystem::exists(checkpoint));

  const auto again = test::run_tool("tdsim", shell({"--resume"}));
  EXPECT_EQ(again.status, 1);
  EXPECT_NE(again.err.find("there is no checkpoint"), std::string::npos) << again.err;
  const auto negative = test::run_tool("tdsim", shell({"--checkpoint-every", "-1"}));
  EXPECT_EQ(negative.status, 1);
  EXPECT_NE(negative.err.find("--checkpoint-every: -1 s"), std::string::npos) << negative.err;
}
