// The shapefn executable end to end on the WindWEC example: outputs, JSON, errors.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "helpers.hpp"

namespace {

using test::Run;

Run run(const std::string& tool, const std::string& arguments) { return test::run_tool(tool, arguments); }

class ShapefnCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir(fmt::format("shapefn-cli-case-{}", ::getpid()));
    example_ = (test::source_dir() / "examples/windwec/substructure-pitching.yaml").string();
    const auto r = run("meshes", fmt::format("build {} -o {}", example_, (dir_ / "ww.gdf").string()));
    ASSERT_EQ(r.status, 0) << r.err;
  }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
  std::string example_;
};

TEST_F(ShapefnCli, WritesModesVtkAndJson) {
  const auto r =
      run("shapefn", fmt::format("{} --mesh {} -o {} --vtk {} --displace wec_ry=0.2 --check wec_ry=0.2 --json",
                                 example_, at("ww.gdf"), at("ww.modes"), at("ww.vtk")));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* file : {"ww.modes", "ww.vtk", "ww_wec_ry.vtk"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / file)) << file;
  for (const char* key :
       {"\"modes\": [\"wec_ry\"]", "\"mass_matrix\"", "\"T\"", "\"platform\"", "\"wec\"", "\"total_mass\": 7646330",
        "\"cog\"", "\"gravity_stiffness\"", "\"symmetry_xz\": \"symmetric\""}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
  std::ifstream vtk(dir_ / "ww.vtk");
  const std::string text((std::istreambuf_iterator<char>(vtk)), {});
  EXPECT_NE(text.find("VECTORS wec_ry double"), std::string::npos);
}

TEST_F(ShapefnCli, BadInputIsOneSentence) {
  std::ofstream(dir_ / "lonely.gdf") << "t\n1 9.81\n0 0\n1\n0 0 -1  1 0 -1  1 1 -1  0 1 -1\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {fmt::format("{} --mesh {} -o {}", example_, at("lonely.gdf"), at("x.modes")), "has no .tags sidecar"},
      {fmt::format("{} --mesh {} -o {} --displace wec_ry=0.1", example_, at("ww.gdf"), at("x.modes")), "give --vtk"},
      {fmt::format("{} --mesh {} -o {} --check wec_rx=0.1", example_, at("ww.gdf"), at("x.modes")),
       "unknown mode 'wec_rx'"},
      {fmt::format("{} --mesh {} -o {} --check wec_ry=big", example_, at("ww.gdf"), at("x.modes")),
       "expects <mode>=<amplitude>"},
      {fmt::format("{} --mesh {} -o {} --check wec_ry=1.2", example_, at("ww.gdf"), at("x.modes")), "into contact"},
  };
  for (const auto& [arguments, expected] : cases) {
    const auto r = run("shapefn", arguments);
    EXPECT_EQ(r.status, 1) << arguments;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "x.modes"));
  }
}

}  // namespace
