// bemgen under mpirun: the hemisphere's problems split over 2 ranks give byte for byte the files of
// one process (the outputs hold no timings), every rank reports its own progress, and a frequency
// that fails on another rank still makes rank 0 exit non-zero. Skips when mpirun is absent.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "helpers.hpp"

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class BemgenMpi : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(MPIEXEC)) GTEST_SKIP() << "no mpirun (" << MPIEXEC << ")";
    dir_ = test::scratch_dir(fmt::format("bemgen-mpi-{}", ::getpid()));
    std::filesystem::create_directories(dir_ / "out");
    // The floating hemisphere (Hulme 1982), coarse: a quarter mesh of ~100 panels.
    std::ofstream(dir_ / "s.yaml") << "name: hemisphere\nwater: {depth: inf}\ncomponents:\n  - name: hemisphere\n"
                                      "    geometry: {type: sphere, radius: 1.0}\n    panel_size: 0.35\n";
    ASSERT_EQ(test::run_tool("meshes", fmt::format("build {} -o {}", at("s.yaml"), at("h.gdf"))).status, 0);
  }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  // bemgen on `ranks` MPI ranks (0: no mpirun), one OpenMP thread each so that both runs do the
  // same arithmetic; root is allowed because CI machines run as root.
  test::Run bemgen(int ranks, const std::string& arguments) const {
    const std::string launcher =
        ranks == 0 ? ""
                   : fmt::format("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 {} --oversubscribe -n {} ",
                                 MPIEXEC, ranks);
    const std::string command = fmt::format("OMP_NUM_THREADS=1 {}{}/bemgen {} >{} 2>{}", launcher, BIN_DIR, arguments,
                                            at("stdout"), at("stderr"));
    const int status = std::system(command.c_str());
    return {WEXITSTATUS(status), slurp(dir_ / "stdout"), slurp(dir_ / "stderr")};
  }
  std::filesystem::path dir_;
};

TEST_F(BemgenMpi, TwoRanksWriteTheFilesOfOneProcess) {
  std::ofstream(dir_ / "case.yaml") << "substructure: s.yaml\nmesh: h.gdf\nfrequencies: {omega: [0.5, 1.0, 2.0]}\n"
                                       "headings_deg: [0, 45]\ninclude_limits: true\noutput: out/one\n";
  const auto one = bemgen(0, at("case.yaml"));
  ASSERT_EQ(one.status, 0) << one.err;
  const auto two = bemgen(2, at("case.yaml") + " --set output=out/two");
  ASSERT_EQ(two.status, 0) << two.err;
  for (const char* ext : {".1", ".3", ".hst"}) {
    const std::string expected = slurp(dir_ / (std::string("out/one") + ext));
    EXPECT_FALSE(expected.empty()) << ext;
    EXPECT_EQ(slurp(dir_ / (std::string("out/two") + ext)), expected) << ext;
  }
  // The sidecar names its own output nowhere, so it too is identical.
  EXPECT_EQ(slurp(dir_ / "out/two.yaml"), slurp(dir_ / "out/one.yaml"));
  // 5 problems round-robin: ω = 0, 0.5, 2 on rank 0 and ω = ∞, 1 on rank 1.
  EXPECT_NE(two.err.find("rank 0/2 [3/3] omega = 2 rad/s"), std::string::npos) << two.err;
  EXPECT_NE(two.err.find("rank 1/2 [2/2] omega = 1 rad/s"), std::string::npos) << two.err;
  EXPECT_NE(two.err.find("over 2 MPI ranks"), std::string::npos) << two.err;
  EXPECT_EQ(std::count(two.out.begin(), two.out.end(), '\n'), 1) << two.out;  // "wrote …" from rank 0 only
}

TEST_F(BemgenMpi, AFrequencyFailingOnAnotherRankMakesRankZeroExitNonZero) {
  // ω = 1e200 rad/s: K = ω²/g overflows and the influence matrix is singular. Round-robin puts it
  // (problem 3 after ω = 0, ∞ and 1) on rank 1; the others are still written.
  std::ofstream(dir_ / "case.yaml") << "substructure: s.yaml\nmesh: h.gdf\nfrequencies: {omega: [1.0, 1e200]}\n"
                                       "include_limits: true\noutput: out/failing\n";
  const auto r = bemgen(2, at("case.yaml"));
  EXPECT_NE(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("rank 1/2 [2/2] omega = 1e+200 rad/s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bemgen: error: the problem at omega = 1e+200 rad/s ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("singular"), std::string::npos) << r.err;
  const std::string one = slurp(dir_ / "out/failing.1");
  EXPECT_NE(one.find("-0.100000E+01"), std::string::npos) << one;  // ω = 0 (PER = −1), from rank 0
  EXPECT_NE(one.find(" 0.000000E+00"), std::string::npos) << one;  // ω = ∞ (PER = 0), from rank 1
}

TEST_F(BemgenMpi, AnInputErrorIsSaidOnceByRankZero) {
  std::ofstream(dir_ / "case.yaml") << "substructure: s.yaml\nmesh: h.gdf\nfrequencies: {omega: []}\noutput: out/x\n";
  const auto r = bemgen(2, at("case.yaml"));
  EXPECT_EQ(r.status, 1);
  const std::string sentence = "the frequency list is empty";
  const auto first = r.err.find(sentence);
  ASSERT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(sentence, first + 1), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out/x.1"));
}

}  // namespace
