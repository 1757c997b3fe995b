// The tdsim executable end to end on the OC3 spar with the real WAMIT database (skips without
// ../shared), and its answers to bad input: one sentence, exit code 1, no output file.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <fstream>
#include <regex>

#include "../meshes/helpers.hpp"
#include "meshes/error.hpp"
#include "tdsim/model_config.hpp"
#include "tdsim/simulation.hpp"
#include "tdsim/system.hpp"

namespace {

/// The OC3 example with the shared WAMIT database and outputs in `dir`.
std::string oc3_arguments(const std::filesystem::path& dir, const std::string& extra = "") {
  return (test::source_dir() / "examples/oc3/regular.yaml").string() +
         " --set hydro.database=" + (test::shared_data() / "oc3/Spar").string() +
         " --set output.file=" + (dir / "oc3.out").string() + " " + extra;
}

double json_number(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": *([-0-9.eE+]+)"))) return NAN;
  return std::stod(m[1]);
}

}  // namespace

TEST(TdsimCli, RunWritesTheOutFileAndStatistics) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto dir = test::scratch_dir("tdsim-cli-run");
  const auto r = test::run_tool(
      "tdsim", "run " + oc3_arguments(dir, "--set simulation.duration=60 --set simulation.discard=0 --json --quiet"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream out(dir / "oc3.out");
  std::string line, names, units;
  for (int i = 0; i < 3; ++i) std::getline(out, line);
  std::getline(out, names);
  std::getline(out, units);
  EXPECT_EQ(names, "Time\tWave1Elev\tPtfmSurge\tPtfmSway\tPtfmHeave\tPtfmRoll\tPtfmPitch\tPtfmYaw");
  EXPECT_EQ(units, "(s)\t(m)\t(m)\t(m)\t(m)\t(deg)\t(deg)\t(deg)");
  int rows = 0;
  while (std::getline(out, line)) ++rows;
  EXPECT_EQ(rows, 60 / 0.05 + 1);
  EXPECT_TRUE(std::filesystem::exists(dir / "oc3.summary.yaml"));
  EXPECT_GT(json_number(r.out, "steps_per_second"), 0.0);
  EXPECT_GT(json_number(r.out, "wave_memory_mb"), 0.0);  // the regular wave's sampled responses
}

TEST(TdsimCli, OutputsBeyondTheFreeDiskOrMemoryAreRefusedWithTheNumbers) {
  // 10^9 s written every 0.05 s: 2e10 rows of 8 channels, 2.2 TB of text. The CLI refuses it before
  // the first step with what it would write and what the disk has free, and writes nothing; simulate
  // (every analysis's) refuses the rows it would keep in memory.
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto dir = test::scratch_dir("tdsim-cli-resources");
  const auto r = test::run_tool(
      "tdsim", "run " + oc3_arguments(dir, "--set 'waves={type: still}' --set simulation.duration=1e9 --quiet"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("oc3.out: the run would write 2.24e+03 GB (20000000001 rows of 8 channels), more than the"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("GB free on its disk"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "oc3.out"));
  const tdsim::System system(tdsim::load_model_config(
      test::source_dir() / "examples/oc3/regular.yaml",
      {"hydro.database=" + (test::shared_data() / "oc3/Spar").string(), "waves={type: still}"}));
  auto options = tdsim::run_options(system);
  options.duration = 1e9;
  try {
    tdsim::simulate(system, system.initial_state(), options);
    ADD_FAILURE() << "no error";
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("GB of outputs in memory (20000000001 rows of 8 channels), more than 80 %"),
              std::string::npos)
        << e.what();
  }
}

TEST(TdsimCli, ARunThatStopsKeepsTheRowsSoFarMarkedIncomplete) {
  // OC3 with a pitch spring of −1e10 N m/rad (more than its hydrostatic and mooring restoring)
  // started at 0.01 rad capsizes: the run stops when pitch passes 90° with the time and the DOF,
  // exits 1, and writes the rows it has with the .out's first line marked INCOMPLETE (no summary).
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto dir = test::scratch_dir("tdsim-cli-stopped");
  const auto r = test::run_tool("tdsim", "run " + oc3_arguments(dir,
                                                                "--set 'hydro.additional_stiffness={pitch: -1e10}' "
                                                                "--set 'initial={pitch: 0.01}' --quiet"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("the simulation ran away at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pitch reached"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(the outputs until then, marked INCOMPLETE: "), std::string::npos) << r.err;
  std::ifstream out(dir / "oc3.out");
  std::string first, line;
  std::getline(out, first);
  EXPECT_EQ(first.rfind("INCOMPLETE: the run stopped (the simulation ran away at t = ", 0), 0u) << first;
  int rows = 0;
  for (int i = 0; i < 4; ++i) std::getline(out, line);
  while (std::getline(out, line)) ++rows;
  EXPECT_GT(rows, 10);
  EXPECT_FALSE(std::filesystem::exists(dir / "oc3.summary.yaml"));
}

// Two independent routes to the heave natural period: the eigen-analysis with A(ω_n), and the
// spectrum of a time-domain free decay with the full radiation memory.
TEST(TdsimCli, EigenPeriodsAgreeWithFreeDecay) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto dir = test::scratch_dir("tdsim-cli-eig");
  const auto eig = test::run_tool("tdsim", "eig " + oc3_arguments(dir, "--json --quiet"));
  ASSERT_EQ(eig.status, 0) << eig.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      eig.out, m, std::regex("\"period\": *([0-9.eE+]+), *\"omega\": *[0-9.eE+-]+, *\"dominant\": *\"heave\"")))
      << eig.out;
  const double eigen_period = std::stod(m[1]);
  // Jonkman (2010), NREL/TP-500-47535, natural frequencies of the OC3-Hywind system: heave 0.0324 Hz (30.9 s).
  EXPECT_NEAR(eigen_period, 30.9, 0.02 * 30.9);
  const auto decay =
      test::run_tool("tdsim", "decay " + oc3_arguments(dir, "--dof heave --offset 1 --duration 400 --json --quiet"));
  ASSERT_EQ(decay.status, 0) << decay.err;
  EXPECT_NEAR(json_number(decay.out, "period"), eigen_period, 0.01 * eigen_period);
  const double zeta = json_number(decay.out, "damping_ratio");
  EXPECT_GT(zeta, 0.0);
  EXPECT_LT(zeta, 0.2);
}

// The land NREL 5 MW of examples/nrel5mw/land.yaml: a fixed base (no substructure, no sea), parked,
// the generator locked, 15 DOFs. `eig`'s first tower and drivetrain modes against FAST's full-system
// frequencies, Jonkman, Butterfield, Musial, Scott (2009), NREL/TP-500-38060, table 9-1: fore-aft
// 0.3240 Hz, side-side 0.3120 Hz, drivetrain 0.6205 Hz — within 3 % (the example's ElastoDyn tower
// shapes with the blades' beam modes, as TurbineStructure.LandTurbineFrequenciesMatchFast; 0.2 %,
// 0.8 %, 0.3 % measured); the tower's fore-aft free
// decay in the time domain at `eig`'s period within 1 %; `run` writes neither a sea's nor a
// platform's channels; what a fixed base cannot have is one sentence.
TEST(TdsimCli, LandTurbineStandsOnAFixedBase) {
  const auto dir = test::scratch_dir("tdsim-cli-land");
  const std::string land = (test::source_dir() / "examples/nrel5mw/land.yaml").string() +
                           " --set output.file=" + (dir / "land.out").string() + " --quiet";
  const auto eig = test::run_tool("tdsim", "eig " + land + " --json");
  ASSERT_EQ(eig.status, 0) << eig.err;
  const auto frequency = [&](const std::string& dof) {
    std::smatch m;
    if (!std::regex_search(
            eig.out, m,
            std::regex("\"period\": *([0-9.eE+]+), *\"omega\": *[0-9.eE+-]+, *\"dominant\": *\"" + dof + "\"")))
      return std::nan("");
    return 1.0 / std::stod(m[1]);
  };
  EXPECT_NEAR(frequency("TwFADOF1"), 0.3240, 0.03 * 0.3240);
  EXPECT_NEAR(frequency("TwSSDOF1"), 0.3120, 0.03 * 0.3120);
  EXPECT_NEAR(frequency("DrTrDOF"), 0.6205, 0.03 * 0.6205);
  EXPECT_EQ(eig.out.find("\"surge\""), std::string::npos) << "the held DOFs are not modes";

  const auto decay = test::run_tool("tdsim", "decay " + land + " --dof TwFADOF1 --offset 0.3 --duration 60 --json");
  ASSERT_EQ(decay.status, 0) << decay.err;
  EXPECT_NEAR(1.0 / json_number(decay.out, "period"), frequency("TwFADOF1"), 0.01 * frequency("TwFADOF1"));

  const auto run = test::run_tool("tdsim", "run " + land + " --set simulation.duration=5");
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream out(dir / "land.out");
  std::string line, names;
  std::getline(out, line);
  std::getline(out, line);
  EXPECT_NE(line.find("15 DOFs (TwFADOF1, "), std::string::npos) << line;
  std::getline(out, names);
  std::getline(out, names);
  EXPECT_TRUE(names.starts_with("Time\tYawBrTAxp\t")) << names;
  EXPECT_EQ(names.find("Ptfm"), std::string::npos) << names;

  const auto expect = [&](const std::string& arguments, const std::string& words) {
    const auto r = test::run_tool("tdsim", arguments);
    EXPECT_EQ(r.status, 1) << arguments << "\n" << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  };
  expect("run " + land + " --set initial.surge=1", "surge … yaw are held at 0");
  expect("decay " + land + " --dof pitch", "its DOFs are held");
  expect("rao " + land + " --periods 10", "has no sea");
  expect("run " + land + " --set base=anchored", "unknown base 'anchored' (expected floating or fixed)");
  expect("run " + land + " --set hydro.database=x", "without a substructure or a sea: remove 'hydro'");
  expect("run " + oc3_arguments(dir, "--set base=fixed"), "remove 'substructure'");
  expect("static " + land + " --wind 0", "--wind: expected a wind speed > 0 m/s, got 0");
  std::ofstream(dir / "bare.yaml") << "name: bare\nbase: fixed\nsimulation: {duration: 10, dt: 0.0125}\n"
                                      "output: {file: bare.out}\n";
  expect("run " + (dir / "bare.yaml").string(), "bare.yaml:2: base: a fixed base carries a turbine");
  expect("eig " + oc3_arguments(dir, "--wind 8"), "--wind: the model has no turbine");
}

TEST(TdsimCli, StaticOffsetsBalanceTheMooringForce) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto dir = test::scratch_dir("tdsim-cli-static");
  const auto r = test::run_tool("tdsim", "static " + oc3_arguments(dir, "--json --quiet"));
  ASSERT_EQ(r.status, 0) << r.err;
  // Heave is decoupled: (ρgV − m g + F_moor) / (C33 + K33) with V = 8029.21 m³ (geometry), m the
  // platform, tower and RNA (examples/oc3), C33 = ρ g A_wp (A_wp = π 3.25²), K33 = 11,940 N/m.
  const double rho = 1025.0, g = 9.80665, pi = 3.14159265358979;
  const double expected =
      (rho * g * 8029.21 - (7466330.0 + 249718.0 + 350000.0) * g - 1.607e6) / (rho * g * pi * 3.25 * 3.25 + 11940.0);
  EXPECT_NEAR(json_number(r.out, "heave"), expected, 0.01 * std::abs(expected) + 1e-3);
}

// `rao --periods` before or after the model, with spaces or commas: the same four responses.
TEST(TdsimCli, RaoTakesThePeriodsBeforeOrAfterTheModel) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto dir = test::scratch_dir("tdsim-cli-rao");
  const std::string model = (test::source_dir() / "examples/oc3/regular.yaml").string();
  const std::string options = "--set hydro.database=" + (test::shared_data() / "oc3/Spar").string() + " --json --quiet";
  std::vector<std::string> outputs;
  for (const auto& arguments :
       {"rao " + model + " " + options + " --periods 6 10 15 20", "rao --periods 6 10 15 20 " + model + " " + options,
        "rao " + options + " --periods 6 10 15 20 " + model, "rao --periods 6,10,15,20 " + model + " " + options}) {
    const auto r = test::run_tool("tdsim", arguments);
    ASSERT_EQ(r.status, 0) << arguments << "\n" << r.err;
    outputs.push_back(r.out);
  }
  EXPECT_NE(outputs[0].find("\"period\": 20"), std::string::npos) << outputs[0];
  for (const auto& out : outputs) EXPECT_EQ(out, outputs[0]);
  const auto r = test::run_tool("tdsim", "rao --periods 6 ten " + model + " " + options);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ten"), std::string::npos) << r.err;
}

// --set waves.type=… on the JONSWAP model: the JONSWAP keys go, those given by --set stay.
TEST(TdsimCli, SetTypeReplacesTheWaveModel) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto dir = test::scratch_dir("tdsim-cli-waves");
  std::ofstream(dir / "rec.txt") << "0 0\n1 0.1\n";
  const std::string jonswap = (test::source_dir() / "examples/oc3/jonswap.yaml").string() +
                              " --set hydro.database=" + (test::shared_data() / "oc3/Spar").string() + " --quiet ";
  for (const std::string& waves : {std::string("--set waves.type=still"),
                                   "--set waves.type=elevation --set waves.file=" + (dir / "rec.txt").string()}) {
    const auto r = test::run_tool("tdsim", "static " + jonswap + waves);
    EXPECT_EQ(r.status, 0) << waves << "\n" << r.err;
  }
}

TEST(TdsimCli, BadInputIsOneSentenceAndNoOutput) {
  const auto dir = test::scratch_dir("tdsim-cli-bad");
  const auto expect = [&](const std::string& arguments, const std::string& words) {
    const auto r = test::run_tool("tdsim", arguments);
    EXPECT_EQ(r.status, 1) << arguments << "\n" << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "oc3.out")) << arguments;
  };
  expect("run " + oc3_arguments(dir, "--set simulation.dt=0"),
         "regular.yaml, --set simulation.dt=0: simulation.dt: expected a positive number");
  expect("run " + oc3_arguments(dir, "--set hydro.colour=red"), "unknown key 'colour'");
  // Refused before the database is read (so also when ../shared is absent): 67 responses of 600 s.
  expect("run " + oc3_arguments(dir, "--set waves.memory_limit_mb=1"), "above waves.memory_limit_mb = 1;");
  // A new wave type drops the old type's keys (height, period): what the new one lacks is named.
  expect("run " + oc3_arguments(dir, "--set waves.type=elevation"), "waves: missing key 'file'");
  expect("run " + oc3_arguments(dir, "--set substructure.water.depth=320"),
         "regular.yaml:7: substructure is 'substructure.yaml', not a map, so it has no key 'water'");
  if (test::shared_data().empty()) return;  // the rest needs the database
  expect("run " + oc3_arguments(dir, "--set pto=[{dof:\\ wec_ry,\\ damping:\\ 1.0}]"), "unknown DOF 'wec_ry'");
  expect("run " + oc3_arguments(dir, "--set \"hydro.additional_damping={surge: 1.0, surge-surge: 2.0}\""),
         "given twice");
  // The 7-DOF WindWEC substructure on the 6-DOF spar database.
  expect("run " + oc3_arguments(dir, "--set substructure=../windwec/substructure-pitching.yaml"), "has 6 modes");
  // A time step rk4 cannot hold (yaw at 0.74 rad/s): the message suggests one.
  expect("run " + oc3_arguments(dir, "--set simulation.dt=5 --set output.dt=5"), "too large for rk4");
  expect("run " + oc3_arguments(dir, "--set output.dt=0.03"),
         "output.dt: expected a multiple of simulation.dt (0.0125 s), got 0.03 s");
  // An output directory that does not exist: said before the run, not after it.
  expect("run " + oc3_arguments(dir, "--set output.file=" + (dir / "missing/oc3.out").string()),
         "missing' does not exist");
  // NaN in a WAMIT file.
  for (const char* ext : {".1", ".3", ".hst"}) {
    std::filesystem::copy_file(test::shared_data() / ("oc3/Spar" + std::string(ext)),
                               dir / ("Spar" + std::string(ext)));
  }
  { std::ofstream(dir / "Spar.hst", std::ios::app) << "    3    3  NaN\n"; }
  expect("run " + (test::source_dir() / "examples/oc3/regular.yaml").string() +
             " --set hydro.database=" + (dir / "Spar").string() + " --set output.file=" + (dir / "oc3.out").string(),
         "Spar.hst");
}

TEST(TdsimCli, MooredOc3ReportsItsLinesAndDrawsThem) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto dir = test::scratch_dir("tdsim-cli-moored");
  const std::string model = (test::source_dir() / "examples/oc3/moored.yaml").string() +
                            " --set hydro.database=" + (test::shared_data() / "oc3/Spar").string() +
                            " --set output.file=" + (dir / "oc3.out").string();
  // static --no-solve: the lines at rest, against the OC3 numbers of examples/oc3/moored.yaml's
  // sources (three lines holding the 1.607e6 N pretension, Jonkman (2010), NREL/TP-500-47535).
  const auto at_rest = test::run_tool("tdsim", "static " + model + " --no-solve --json --quiet");
  ASSERT_EQ(at_rest.status, 0) << at_rest.err;
  EXPECT_NEAR(3.0 * json_number(at_rest.out, "vertical"), 1.607e6, 0.002 * 1.607e6);
  EXPECT_NE(at_rest.out.find("\"stiffness\": [["), std::string::npos);
  const auto solved = test::run_tool("tdsim", "static " + model + " --json --quiet");
  ASSERT_EQ(solved.status, 0) << solved.err;
  EXPECT_NE(solved.out.find("\"solved\": true"), std::string::npos);
  // A short run drawing its lines at 0, 0.5 and 1 s: each line from its anchor to its fairlead.
  const auto run = test::run_tool("tdsim", "run " + model +
                                               " --set simulation.duration=1 --set simulation.discard=0 "
                                               "--set output.dt=0.5 --set output.line_shapes=true --quiet");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "oc3.lines.pvd"));
  EXPECT_TRUE(std::filesystem::exists(dir / "oc3.lines/lines_000002.vtk"));
  std::ifstream vtk(dir / "oc3.lines/lines_000000.vtk");
  std::string word;
  int points = 0;
  while (vtk >> word && word != "POINTS") {
  }
  vtk >> points >> word;
  EXPECT_EQ(points, 63);  // 3 lines of 20 segments
  std::vector<Eigen::Vector3d> xyz(static_cast<std::size_t>(points));
  for (auto& p : xyz) vtk >> p.x() >> p.y() >> p.z();
  EXPECT_LT((xyz[0] - Eigen::Vector3d(853.87, 0.0, -320.0)).norm(), 1e-6);
  EXPECT_LT((xyz[20] - Eigen::Vector3d(5.2, 0.0, -70.0)).norm(), 1e-6);
}

TEST(TdsimCli, MooringBadInputIsOneSentenceAndNoOutput) {
  const auto dir = test::scratch_dir("tdsim-cli-bad-mooring");
  const std::string model = (test::source_dir() / "examples/oc3/moored.yaml").string() +
                            " --set hydro.database=" + (test::shared_data() / "oc3/Spar").string() +
                            " --set output.file=" + (dir / "oc3.out").string();
  const auto expect = [&](const std::string& set, const std::string& words) {
    const auto r = test::run_tool("tdsim", "run " + model + " --set \"" + set + "\"");
    EXPECT_EQ(r.status, 1) << set << "\n" << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "oc3.out")) << set;
  };
  const std::string line = "mooring.lines=[{name: line, type: chain, from: anchor, to: fairlead, ";
  // Refused while the model file is read (before the database).
  expect(line + "length: 902.2, segments: 0}]", "mooring.lines[0].segments: expected a whole number");
  expect(line + "length: -5}]", "mooring.lines[0].length");
  expect("mooring.lines=[{type: chain, from: anchr, to: fairlead, length: 902.2}]", "unknown point 'anchr'");
  expect("mooring.line_types.chain.ea=-1", "mooring.line_types.chain.ea");
  expect(
      "mooring.points=[{name: anchor, type: fixed, position: [853.87, 0, -330]}, {name: fairlead, type: vessel, "
      "position: [5.2, 0, -70]}]",
      "point 'anchor' is below the seabed (z = -330 m, the depth is 320 m)");
  if (test::shared_data().empty()) return;  // the rest needs the database
  expect(
      "mooring.points=[{name: anchor, type: fixed, position: [853.87, 0, -300]}, {name: fairlead, type: vessel, "
      "position: [5.2, 0, -70]}]",
      "fixed point 'anchor' must lie on the seabed (z = -320 m), not at z = -300 m");
  // 700 m of chain for 885 m between anchor and fairlead: 26 % of stretch.
  expect(line + "length: 700}]", "line (700 m) cannot reach between its points 884.7 m apart: it would stretch 26 %");
}

// The bundled two-body WAMIT-format example (no sidecar, a NUMHDR header, approach: multibody with
// hydro.bodies): the float's slider period by the eigen-analysis with A(ω_n) and by a free decay with
// the full radiation memory, two independent routes (without the PTO, whose damping would let the
// platform's heave dominate the decay record).
TEST(TdsimCli, TwoBodyWamitExampleDecaysAtItsEigenPeriod) {
  const std::string model = (test::source_dir() / "examples/wamit-twobody/model.yaml").string();
  const auto eig = test::run_tool("tdsim", "eig " + model + " --json --quiet");
  ASSERT_EQ(eig.status, 0) << eig.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(eig.out, m, std::regex("\"period\": *([-0-9.eE+]+)[^}]*\"dominant\": *\"wec_z\"")))
      << eig.out;
  const double eigen_period = std::stod(m[1]);
  const auto decay = test::run_tool(
      "tdsim", "decay " + model + " --dof wec_z --offset 0.5 --duration 120 --json --quiet --set pto=[]");
  ASSERT_EQ(decay.status, 0) << decay.err;
  EXPECT_NEAR(json_number(decay.out, "period"), eigen_period, 0.02 * eigen_period) << decay.out;
}

// `simulation.start: equilibrium` (the WindWEC study's decays): a run in still water started at the
// static balance stays there — two independent routes, Newton on the forces and the time domain —
// and a decay from it still gives the eig period; an unknown start is one sentence.
TEST(TdsimCli, StartAtEquilibriumStaysThere) {
  // A line pull 0.6 MN short of the buoyancy's excess: the balance lies well above the rest position.
  const std::string model =
      (test::source_dir() / "examples/wamit-twobody/model.yaml").string() + " --set \"mooring.force={heave: -1.0e6}\"";
  const auto balance = test::run_tool("tdsim", "static " + model + " --json --quiet");
  ASSERT_EQ(balance.status, 0) << balance.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(balance.out, m, std::regex("\"heave\": *([-0-9.eE+]+)"))) << balance.out;
  const double heave = std::stod(m[1]);
  ASSERT_GT(std::abs(heave), 0.5);
  const auto run =
      test::run_tool("tdsim", "run " + model +
                                  " --json --quiet --set \"waves={type: still}\" --set simulation.start=equilibrium "
                                  "--set simulation.duration=100 --set simulation.discard=0 --set output.file=" +
                                  (test::scratch_dir("tdsim-start") / "run.out").string());
  ASSERT_EQ(run.status, 0) << run.err;
  ASSERT_TRUE(std::regex_search(
      run.out, m, std::regex("\"PtfmHeave\": *\\{[^}]*\"mean\": *([-0-9.eE+]+), *\"std\": *([-0-9.eE+]+)")))
      << run.out;
  EXPECT_NEAR(std::stod(m[1]), heave, 1e-6);
  EXPECT_LT(std::stod(m[2]), 1e-6);
  // The slider's decay: from the balance at its eig period; from rest the platform's heave towards
  // its balance swamps it (the record's peak is the heave mode's ~30 s).
  const auto eig = test::run_tool("tdsim", "eig " + model + " --json --quiet");
  ASSERT_TRUE(std::regex_search(eig.out, m, std::regex("\"period\": *([-0-9.eE+]+)[^}]*\"dominant\": *\"wec_z\"")))
      << eig.out;
  const double slider = std::stod(m[1]);
  const std::string decay = "decay " + model + " --dof wec_z --offset 0.5 --duration 120 --json --quiet --set pto=[]";
  const auto from_balance = test::run_tool("tdsim", decay + " --set simulation.start=equilibrium");
  ASSERT_EQ(from_balance.status, 0) << from_balance.err;
  EXPECT_NEAR(json_number(from_balance.out, "period"), slider, 0.02 * slider) << from_balance.out;
  EXPECT_GT(json_number(test::run_tool("tdsim", decay).out, "period"), 3.0 * slider);
  const auto bad = test::run_tool("tdsim", "run " + model + " --set simulation.start=moving");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("unknown start 'moving' (expected rest or equilibrium)"), std::string::npos) << bad.err;
}

TEST(TdsimCli, PowerCurvePrintsTheSteadyStatesAndRefusesBadInput) {
  // `tdsim powercurve`: the JSON list of the keys, the region 3 rotor speed 12.1 rpm and 5 MW
  // (Jonkman 2009, NREL/TP-500-38060); bad input one sentence, exit 1.
  const std::string turbine = (test::source_dir() / "examples/nrel5mw/turbine.yaml").string();
  const auto r = test::run_tool("tdsim", "powercurve " + turbine + " --speeds 8,16 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key : {"\"wind_speed\"", "\"rotor_speed_rpm\"", "\"pitch_deg\"", "\"power_kw\"", "\"thrust_kn\"",
                          "\"cp\"", "\"ct\""}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  }
  EXPECT_NE(r.out.find("\"rotor_speed_rpm\": 12.1"), std::string::npos) << r.out;
  const auto table = test::run_tool("tdsim", "powercurve " + turbine + " --speeds 4:6:1");
  ASSERT_EQ(table.status, 0) << table.err;
  EXPECT_NE(table.out.find("    6.00"), std::string::npos) << table.out;
  const auto bad_speeds = test::run_tool("tdsim", "powercurve " + turbine + " --speeds 4:3:1");
  EXPECT_EQ(bad_speeds.status, 1);
  EXPECT_NE(bad_speeds.err.find("expected start:stop:step"), std::string::npos) << bad_speeds.err;
  const auto missing = test::run_tool("tdsim", "powercurve no-such-turbine.yaml");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("no-such-turbine.yaml"), std::string::npos) << missing.err;
}
