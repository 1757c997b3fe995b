// The meshes executable end to end: outputs, the JSON summary, one-sentence errors with exit
// code != 0 and no output files left behind.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>

#include "helpers.hpp"

namespace {

using test::Run;

Run run(const std::string& arguments) { return test::run_tool("meshes", arguments); }

TEST(Cli, BuildsWindWecWithJsonSummary) {
  const auto dir = test::scratch_dir("cli-build");
  const auto example = test::source_dir() / "examples/windwec/substructure-pitching.yaml";
  const auto r = run("build " + example.string() + " -o " + (dir / "ww.gdf").string() + " --vtk " +
                     (dir / "ww.vtk").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* file : {"ww.gdf", "ww.tags", "ww.vtk"}) EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  for (const char* key : {"\"panels\"", "\"components\"", "\"name\": \"wec\"", "\"volume\"", "\"cob\"",
                          "\"waterplane_area\"", "\"wetted_area\"", "\"total\""}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
  const auto info = run("info " + (dir / "ww.gdf").string());
  EXPECT_EQ(info.status, 0) << info.err;
  EXPECT_NE(info.out.find("wec"), std::string::npos) << info.out;
  const auto convert = run("convert " + (dir / "ww.gdf").string() + " " + (dir / "ww.stl").string());
  EXPECT_EQ(convert.status, 0) << convert.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "ww.stl"));
}

TEST(Cli, BadInputIsOneSentenceAndLeavesNoFile) {
  const auto dir = test::scratch_dir("cli-bad");
  std::ofstream(dir / "s.yaml") << "name: bad\nwater: {depth: 100}\ncomponents:\n"
                                   "  - name: a\n    geometry: {type: cylinder, radius: 2, z_top: 1, z_bottom: -5}\n"
                                   "    panel_size: 0.5\n"
                                   "  - name: b\n    geometry: {type: cylinder, radius: 2, z_top: 1, z_bottom: -5}\n"
                                   "    position: [1, 0, 0]\n    panel_size: 0.5\n";
  std::ofstream(dir / "above.yaml") << "name: above\nwater: {depth: 100}\ncomponents:\n"
                                       "  - name: a\n    geometry: {type: cylinder, radius: 2, z_top: 5, z_bottom: 1}\n"
                                       "    panel_size: 0.5\n";
  for (const auto& [input, expected] : std::vector<std::pair<std::string, std::string>>{
           {"s.yaml", "intersect"}, {"above.yaml", "no part below the waterline"}, {"missing.yaml", "cannot open"}}) {
    const auto r = run("build " + (dir / input).string() + " -o " + (dir / "out.gdf").string());
    EXPECT_EQ(r.status, 1) << input;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.gdf"));
    EXPECT_FALSE(std::filesystem::exists(dir / "out.tags"));
  }
  const auto missing_mesh = run("info " + (dir / "nothing.gdf").string());
  EXPECT_EQ(missing_mesh.status, 1);
  const auto usage = run("build");
  EXPECT_NE(usage.status, 0);
}

}  // namespace
