// The bemgen executable end to end on the hemisphere: the four outputs, and one clear sentence with
// exit code != 0 and no output for every bad input the case can hold. On WindWEC pitching, the
// WAMIT files of the generalized-mode run equal Tᵀ (multi-body files) T to their printed precision.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <complex>
#include <fstream>
#include <map>
#include <numbers>

#include "helpers.hpp"
#include "meshes/substructure.hpp"
#include "shapefn/kinematics.hpp"
#include "wamit_files.hpp"

namespace {

using test::Run;

Run run(const std::string& tool, const std::string& arguments) { return test::run_tool(tool, arguments); }

class BemgenCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir(fmt::format("bemgen-case-{}", ::getpid()));
    std::ofstream(dir_ / "s.yaml") << "name: ball\nwater: {depth: inf}\ncomponents:\n  - name: ball\n"
                                      "    geometry: {type: sphere, radius: 1.0}\n    panel_size: 0.35\n";
    ASSERT_EQ(run("meshes", fmt::format("build {} -o {}", at("s.yaml"), at("ball.gdf"))).status, 0);
  }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  std::string write_case(const std::string& extra, const std::string& name = "case.yaml") const {
    std::ofstream(dir_ / name) << "substructure: s.yaml\nmesh: ball.gdf\nfrequencies: {omega: [1.0, 2.0]}\n"
                                  "headings_deg: [0, 45]\noutput: out/ball\n"
                               << extra;
    return at(name);
  }
  std::filesystem::path dir_;
};

TEST_F(BemgenCli, WritesTheDatabase) {
  std::filesystem::create_directories(dir_ / "out");
  const auto r = run("bemgen", write_case("") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* ext : {".1", ".3", ".hst", ".yaml"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / ("out/ball" + std::string(ext)))) << ext;
  EXPECT_NE(r.out.find("\"modes\": [\"surge\""), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("[4/4]"), std::string::npos) << r.err;  // progress, limits included
  std::ifstream three(dir_ / "out/ball.3");
  EXPECT_EQ(std::count(std::istreambuf_iterator<char>(three), {}, '\n'), 2 * 2 * 6);
}

TEST_F(BemgenCli, MatricesBeyondTheAvailableMemoryAreRefusedWithTheNumbers) {
  // 15,000 panels of a 1 m sphere (a quarter of them solved) need ~2.6 GB a frequency; under a 1 GB
  // address-space limit (ulimit -v, which bemgen counts as the memory it may have) the case is refused
  // before any solve, saying how much it needs and how much there is, and writes nothing.
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's shadow memory (terabytes of address space) cannot start under ulimit -v";
#endif
  std::ofstream(dir_ / "fine.yaml") << "name: ball\nwater: {depth: inf}\ncomponents:\n  - name: ball\n"
                                       "    geometry: {type: sphere, radius: 1.0}\n    panel_size: 0.02\n";
  ASSERT_EQ(run("meshes", fmt::format("build {} -o {}", at("fine.yaml"), at("fine.gdf"))).status, 0);
  std::filesystem::create_directories(dir_ / "out");
  const std::string command =
      fmt::format("ulimit -v 1000000; {}/bemgen {} --set mesh=fine.gdf --set substructure=fine.yaml >{} 2>{}", BIN_DIR,
                  write_case(""), at("stdout"), at("stderr"));
  const int status = std::system(("bash -c '" + command + "'").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1);
  std::ifstream in(dir_ / "stderr");
  const std::string err((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(err.find("GB per frequency, more than 80 % of the"), std::string::npos) << err;
  EXPECT_NE(err.find("GB available on this machine"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out/ball.1"));
}

TEST_F(BemgenCli, AcceptsTheInteriorLid) {
  std::filesystem::create_directories(dir_ / "out");
  const auto r = run("bemgen", write_case("irregular_frequencies: lid\n"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find(" lid, symmetry"), std::string::npos) << r.err;
  std::ifstream sidecar(dir_ / "out/ball.yaml");
  const std::string text((std::istreambuf_iterator<char>(sidecar)), {});
  EXPECT_NE(text.find("irregular_frequencies: lid"), std::string::npos) << text;
}

TEST_F(BemgenCli, AnIllConditionedFrequencyIsReportedAndTheOthersAreWritten) {
  // examples/cylinder without its lid through the first irregular frequency (4.90 rad/s): one
  // warning naming that frequency and the remedy, every frequency written, exit 0; the sidecar
  // records every problem's condition number and the flag.
  std::filesystem::create_directories(dir_ / "out");
  const auto substructure = test::source_dir() / "examples/cylinder/substructure.yaml";
  ASSERT_EQ(run("meshes", fmt::format("build {} -o {}", substructure.string(), at("cylinder.gdf"))).status, 0);
  std::ofstream(dir_ / "cylinder.yaml") << "substructure: " << substructure.string()
                                        << "\nmesh: cylinder.gdf\nfrequencies: {omega: {start: 4.6, stop: 5.2, "
                                           "step: 0.1}}\nheadings_deg: [0]\nirregular_frequencies: none\n"
                                           "output: out/cylinder\n";
  const auto r = run("bemgen", at("cylinder.yaml") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: omega = 4.9 rad/s: the system is ill-conditioned (condition number"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("irregular_frequencies: lid removes them"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("warning", r.err.find("warning") + 1), std::string::npos) << r.err;  // one only
  EXPECT_NE(r.out.find("\"ill_conditioned\": [{\"omega\": 4.9"), std::string::npos) << r.out;
  std::ifstream sidecar(dir_ / "out/cylinder.yaml");
  const std::string yaml((std::istreambuf_iterator<char>(sidecar)), {});
  EXPECT_NE(yaml.find("{omega: 4.9, condition: "), std::string::npos) << yaml;
  std::size_t records = 0, flagged = 0;
  for (std::size_t at = yaml.find("condition: "); at != std::string::npos; at = yaml.find("condition: ", at + 1)) {
    ++records;
    flagged += yaml.compare(yaml.find("ill_conditioned: ", at) + 17, 4, "true") == 0;
  }
  EXPECT_EQ(records, 9u);  // ω = 0, ∞ and 7 frequencies
  EXPECT_EQ(flagged, 1u);
}

TEST_F(BemgenCli, AnOutputDirectoryThatDoesNotExistIsRefusedBeforeTheSolve) {
  // The outputs are written after the last frequency: a directory missing is said at once, before
  // the first progress line, not after the solve.
  const auto r = run("bemgen", write_case("") + " --set output=missing/ball");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("missing/ball.1': directory '"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("missing' does not exist"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("[1/"), std::string::npos) << r.err;
}

// OpenFAST's HydroDyn wants both limits in the .1 (PER = −1 and 0, Ā only).
TEST_F(BemgenCli, FiniteDepthWritesBothLimits) {
  std::filesystem::create_directories(dir_ / "out");
  std::ofstream(dir_ / "s-finite.yaml") << "name: ball\nwater: {depth: 5}\ncomponents:\n  - name: ball\n"
                                           "    geometry: {type: sphere, radius: 1.0}\n    panel_size: 0.35\n";
  std::ofstream(dir_ / "finite.yaml") << "substructure: s-finite.yaml\nmesh: ball.gdf\nfrequencies: {omega: [1.0]}\n"
                                         "output: out/ball\n";
  const auto r = run("bemgen", at("finite.yaml"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("[3/3] omega = 1 rad/s"), std::string::npos) << r.err;  // ω = 0, ∞ and 1
  const auto database = test::read_wamit_files(dir_ / "out/ball", 6);
  ASSERT_EQ(database.added_mass.size(), 3U);
  for (double period : {-1.0, 0.0}) {
    ASSERT_TRUE(database.added_mass.count(period)) << "PER " << period;
    EXPECT_GT(database.added_mass.at(period)(2, 2), 0.0) << "PER " << period;
  }
  EXPECT_NEAR(database.added_mass.rbegin()->first, 2.0 * std::numbers::pi, 1e-5);  // ω = 1 rad/s
  EXPECT_EQ(database.damping.at(-1.0).norm(), 0.0);
  std::ifstream sidecar(dir_ / "out/ball.yaml");
  const std::string yaml((std::istreambuf_iterator<char>(sidecar)), {});
  EXPECT_NE(yaml.find("depth: 5"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("finite depth, h = 5 m"), std::string::npos) << yaml;
}

// One substructure file (deep water here) for several depths: the case's water.depth reaches the
// solver and the sidecar.
TEST_F(BemgenCli, TheCaseSetsTheWaterDepth) {
  std::filesystem::create_directories(dir_ / "out");
  const auto r = run("bemgen", write_case("water: {depth: 5}\n") + " --set frequencies.omega=[1.0]");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("[3/3] omega = 1 rad/s"), std::string::npos) << r.err;
  std::ifstream sidecar(dir_ / "out/ball.yaml");
  const std::string yaml((std::istreambuf_iterator<char>(sidecar)), {});
  EXPECT_NE(yaml.find("depth: 5"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("finite depth, h = 5 m"), std::string::npos) << yaml;
}

TEST_F(BemgenCli, BadInputIsOneSentence) {
  std::filesystem::create_directories(dir_ / "out");
  // A mesh with its normals into the body, and one reaching above the waterline.
  std::ofstream(dir_ / "inward.gdf")
      << "t\n1 9.80665\n0 0\n1\n0 0 -1  1 0 -1  1 1 -1  0 1 -1\n";  // normal +z on a bottom
  std::ofstream(dir_ / "inward.tags") << "# meshes tags v1\ncomponents 1\nball\npanels 1\n1\n";
  std::ofstream(dir_ / "above.gdf") << "t\n1 9.80665\n0 0\n1\n0 0 -1  1 0 -1  1 0 1  0 0 1\n";
  std::ofstream(dir_ / "above.tags") << "# meshes tags v1\ncomponents 1\nball\npanels 1\n1\n";
  std::ofstream(dir_ / "other.modes") << "# shapefn modes v1\npanels 3 modes 0\n1 0 0 -1\n2 0 0 -1\n3 0 0 -1\n";
  std::ofstream(dir_ / "s-shallow.yaml") << "name: ball\nwater: {depth: 0.5}\ncomponents:\n  - name: ball\n"
                                            "    geometry: {type: sphere, radius: 1.0}\n    panel_size: 0.35\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"frequencies: {omega: []}\n", "the frequency list is empty"},
      {"headings_deg: [400]\n", "outside ±360"},
      {"modes: other.modes\n", "has 3 panels but the mesh has"},
      {"irregular_frequencies: skirt\n", "expected lid or none, got 'skirt'"},
      {"colour: blue\n", "unknown key 'colour'"},
      {"water: {depth: 0}\n", "bad.yaml:6: water.depth: expected a positive depth or inf, got 0"},
      {"water: {density: 1000}\n", "unknown key 'density' (expected one of: depth)"},
  };
  for (const auto& [extra, expected] : cases) {
    // A key given twice is a YAML error; replace the defaults instead of repeating them.
    std::string text = "substructure: s.yaml\nmesh: ball.gdf\noutput: out/ball\n";
    if (extra.rfind("frequencies", 0) != 0) text += "frequencies: {omega: [1.0]}\n";
    if (extra.rfind("headings_deg", 0) != 0) text += "headings_deg: [0]\n";
    std::ofstream(dir_ / "bad.yaml") << text << extra;
    const auto r = run("bemgen", at("bad.yaml"));
    EXPECT_EQ(r.status, 1) << extra;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out/ball.1"));
  }
  for (const auto& [mesh, expected] : std::vector<std::pair<std::string, std::string>>{
           {"inward.gdf", "normals point into the body"}, {"above.gdf", "above the waterline"}}) {
    std::ofstream(dir_ / "bad.yaml") << "substructure: s.yaml\nmesh: " << mesh
                                     << "\nfrequencies: {omega: [1.0]}\noutput: out/ball\n";
    const auto r = run("bemgen", at("bad.yaml"));
    EXPECT_EQ(r.status, 1) << mesh;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  }
  std::ofstream(dir_ / "bad.yaml")
      << "substructure: s-shallow.yaml\nmesh: ball.gdf\nfrequencies: {omega: [1.0]}\noutput: out/ball\n";
  const auto shallow = run("bemgen", at("bad.yaml"));  // the unit ball in 0.5 m of water
  EXPECT_EQ(shallow.status, 1);
  EXPECT_NE(shallow.err.find("reaches below the seabed"), std::string::npos) << shallow.err;
  EXPECT_NE(shallow.err.find("bad.yaml:2: mesh"), std::string::npos) << shallow.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out/ball.1"));
  // --set cannot reach into the substructure file the case names.
  const auto into_path = run("bemgen", write_case("") + " --set substructure.water.depth=320");
  EXPECT_EQ(into_path.status, 1) << into_path.err;
  EXPECT_NE(into_path.err.find("bemgen: error: --set substructure.water.depth=320: "), std::string::npos)
      << into_path.err;
  EXPECT_NE(into_path.err.find("case.yaml:1: substructure is 's.yaml', not a map, so it has no key 'water'"),
            std::string::npos)
      << into_path.err;
  EXPECT_EQ(std::count(into_path.err.begin(), into_path.err.end(), '\n'), 1) << into_path.err;
}

template <typename Matrix>
double largest(const Matrix& m) {
  return m.cwiseAbs().maxCoeff();
}

TEST(BemgenCliWindWec, GeneralizedFilesAreTheTransformedMultiBodyFiles) {
  const auto dir = test::scratch_dir(fmt::format("bemgen-windwec-{}", ::getpid()));
  // The example, coarse and in deep water (the identity holds at any resolution and depth).
  std::ifstream example(test::source_dir() / "examples/windwec/substructure-pitching.yaml");
  std::string yaml((std::istreambuf_iterator<char>(example)), {});
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"depth: 320.0", "depth: inf"},
           {"panel_size: 1.5", "panel_size: 8.0\n    waterline_panel_size: 3.0"},
           {"panel_size: 0.6", "panel_size: 2.0\n    waterline_panel_size: 1.5"}}) {
    const auto at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml.replace(at, from.size(), to);
  }
  std::ofstream(dir / "s.yaml") << yaml;
  const auto path = [&](const char* name) { return (dir / name).string(); };
  ASSERT_EQ(run("meshes", fmt::format("build {} -o {}", path("s.yaml"), path("w.gdf"))).status, 0);
  ASSERT_EQ(run("shapefn", fmt::format("{} --mesh {} -o {}", path("s.yaml"), path("w.gdf"), path("w.modes"))).status,
            0);
  for (const auto& [modes, output] : {std::pair{"w.modes", "gen"}, std::pair{"per-component-rigid", "mb"}}) {
    std::ofstream(dir / "case.yaml") << "substructure: s.yaml\nmesh: w.gdf\nmodes: " << modes
                                     << "\nfrequencies: {omega: [0.5, 1.1]}\nheadings_deg: [0, 30]\noutput: " << output
                                     << "\n";
    const auto r = run("bemgen", path("case.yaml") + " --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const auto gen = test::read_wamit_files(dir / "gen", 7), mb = test::read_wamit_files(dir / "mb", 12);
  const auto s = meshes::load_substructure(dir / "s.yaml");
  const auto joint = shapefn::joint_modes(s);
  Eigen::MatrixXd t(12, 7);
  t << shapefn::kinematic_map(s, joint, 0), shapefn::kinematic_map(s, joint, 1);
  // ULEN = 1: Ā = A/ρ, B̄ = B/(ρω), X̄ = X/(ρg) scale both runs alike. 7 significant digits: 1e-5.
  ASSERT_EQ(gen.added_mass.size(), 4u);  // ω = 0, ∞ and the two frequencies
  for (const auto& [period, a] : gen.added_mass) {
    const Eigen::MatrixXd expected_a = t.transpose() * mb.added_mass.at(period) * t;
    EXPECT_LT(largest(a - expected_a), 1e-5 * largest(expected_a)) << "PER " << period;
    const Eigen::MatrixXd expected_b = t.transpose() * mb.damping.at(period) * t;
    EXPECT_LT(largest(gen.damping.at(period) - expected_b), 1e-5 * largest(expected_b) + 1e-300) << "PER " << period;
  }
  ASSERT_EQ(gen.excitation.size(), 4u);
  for (const auto& [key, x] : gen.excitation) {
    const Eigen::VectorXcd expected = t.transpose().cast<std::complex<double>>() * mb.excitation.at(key);
    EXPECT_LT(largest(x - expected), 1e-5 * largest(expected)) << "PER " << key.first << " heading " << key.second;
  }
  // The .hst holds the exact linearisation: symmetric hinge couplings, WAMIT's C46 = −ρgV x_B, C64 = 0.
  const Eigen::MatrixXd& c = gen.stiffness;
  EXPECT_NEAR(c(6, 4), c(4, 6), 1e-6 * c(6, 6));
  EXPECT_LT(c(3, 5), -1e-3 * c(6, 6));
  EXPECT_NEAR(c(5, 3), 0.0, 1e-12 * c(6, 6));  // round-off of the second-order kinematics
  std::ifstream sidecar(dir / "gen.yaml");
  const std::string text((std::istreambuf_iterator<char>(sidecar)), {});
  for (const char* key : {"hydrostatics:", "hydrostatics_newman:", "hydrostatics_vs_newman:", "static_buoyancy:"})
    EXPECT_NE(text.find(key), std::string::npos) << key;
  // The couplings are in the files: the hinge's added mass with platform pitch.
  EXPECT_GT(std::abs(gen.added_mass.begin()->second(4, 6)), 1e-3 * std::abs(gen.added_mass.begin()->second(6, 6)));
}

}  // namespace
