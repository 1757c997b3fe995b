// scripts/windwec.sh --quick (issue #15): the whole pipeline — meshes, shapefn, bemgen, tdsim batch
// of examples/windwec/study.yaml, the figures and the report — on coarse meshes and 300 s cases, in
// a scratch copy of examples/. The report's tables are filled (no NaN, no empty cell) and every
// figure it names exists as a PNG; the isolated FOWT's surge and heave periods are OC3-Hywind's
// (Jonkman 2010, NREL/TP-500-47535: 0.0080 and 0.0324 Hz) within 5 % even on the coarse mesh.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "helpers.hpp"

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST(WindwecPipeline, QuickStudyFillsTheReport) {
  if (!std::filesystem::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const auto root = test::scratch_dir(fmt::format("windwec-pipeline-{}", ::getpid()));
  const std::string command = fmt::format("bash {}/scripts/windwec.sh --quick --jobs 2 --bin {} --root {} >{} 2>{}",
                                          test::source_dir().string(), BIN_DIR, root.string(),
                                          (root / "stdout").string(), (root / "stderr").string());
  const int status = std::system(command.c_str());
  ASSERT_EQ(WEXITSTATUS(status), 0) << slurp(root / "stdout") << slurp(root / "stderr");
  const auto results = root / "results/windwec-quick";
  const std::string report = slurp(results / "report.md");
  ASSERT_FALSE(report.empty());
  EXPECT_EQ(report.find("NaN"), std::string::npos) << report;
  EXPECT_EQ(report.find("Failed cases"), std::string::npos) << report;
  // Table rows: no empty cell.
  std::istringstream lines(report);
  std::string line;
  int rows = 0;
  while (std::getline(lines, line)) {
    if (!line.starts_with("|")) continue;
    ++rows;
    EXPECT_EQ(line.find("||"), std::string::npos) << line;
    EXPECT_FALSE(std::regex_search(line, std::regex(R"(\|\s+\|)"))) << line;
  }
  EXPECT_GE(rows, 40);
  // Every figure the report shows exists and is a PNG.
  const std::regex image(R"(\]\((figures/[^)]+\.png)\))");
  int figures = 0;
  for (auto it = std::sregex_iterator(report.begin(), report.end(), image); it != std::sregex_iterator(); ++it) {
    const std::string png = slurp(results / (*it)[1].str());
    EXPECT_GT(png.size(), 1000u) << (*it)[1];
    EXPECT_EQ(png.substr(1, 3), "PNG") << (*it)[1];
    ++figures;
  }
  EXPECT_GE(figures, 7);
  // The mesh and the modes for ParaView.
  for (const char* vtk : {"pitching-mesh.vtk", "heaving-mesh.vtk", "pitching-modes.vtk"})
    EXPECT_TRUE(std::filesystem::is_regular_file(results / "vtk" / vtk)) << vtk;
  // Surge and heave of the isolated FOWT against OC3-Hywind.
  EXPECT_NE(report.find("- surge: "), std::string::npos);
  for (const char* dof : {"surge", "heave"}) {
    const std::regex check(std::string("- ") + dof + R"(: [0-9.]+ s against [0-9.]+ s \([^)]*\) — met)");
    EXPECT_TRUE(std::regex_search(report, check)) << dof << "\n" << report;
  }
}
