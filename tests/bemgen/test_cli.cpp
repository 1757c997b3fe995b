// The bemgen executable end to end on the hemisphere: the four outputs, and one clear sentence with
// exit code != 0 and no output for every bad input the case can hold.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "helpers.hpp"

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

TEST_F(BemgenCli, FiniteDepthWritesInfinityButNoZeroFrequency) {
  std::filesystem::create_directories(dir_ / "out");
  std::ofstream(dir_ / "s-finite.yaml") << "name: ball\nwater: {depth: 5}\ncomponents:\n  - name: ball\n"
                                           "    geometry: {type: sphere, radius: 1.0}\n    panel_size: 0.35\n";
  std::ofstream(dir_ / "finite.yaml") << "substructure: s-finite.yaml\nmesh: ball.gdf\nfrequencies: {omega: [1.0]}\n"
                                         "output: out/ball\n";
  const auto r = run("bemgen", at("finite.yaml"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("[2/2] omega = 1 rad/s"), std::string::npos) << r.err;  // ω = ∞ and ω = 1
  std::ifstream one(dir_ / "out/ball.1");
  const std::string text((std::istreambuf_iterator<char>(one)), {});
  EXPECT_EQ(text.find("-0.100000E+01"), std::string::npos);  // no PER = −1 (ω = 0)
  EXPECT_NE(text.find(" 0.000000E+00"), std::string::npos);  // PER = 0 (ω = ∞)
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
      {"irregular_frequencies: lid\n", "lid is not available yet"},
      {"colour: blue\n", "unknown key 'colour'"},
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
}

}  // namespace
