// tdsim batch (tdsim/batch): a study's cases as the cross product of models and vary axes, the
// overrides in their order of precedence, bad studies as one sentence; the runner on the bundled
// two-body WAMIT-format example — `--jobs 2` gives the serial table, a second run gives the same
// numbers and runs nothing that did not change, a failing case is recorded while the others finish
// and the exit code counts the failures; `mpirun -n 2` gives the table of `--jobs 2`.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "helpers.hpp"
#include "meshes/error.hpp"
#include "tdsim/batch/batch.hpp"
#include "tdsim/batch/study.hpp"

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The CSV's rows as fields (quoted fields with commas kept whole).
std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(p));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        fields.emplace_back();
      } else {
        fields.back() += c;
      }
    }
    rows.push_back(fields);
  }
  return rows;
}

/// The table without its wall-clock column: what must not depend on how the cases were scheduled.
std::vector<std::vector<std::string>> numbers_of(const std::filesystem::path& table) {
  auto rows = read_csv(table);
  const auto& header = rows.at(0);
  const auto wall = std::find(header.begin(), header.end(), "wall_seconds") - header.begin();
  for (auto& row : rows) row.erase(row.begin() + wall);
  return rows;
}

std::string column(const std::vector<std::vector<std::string>>& rows, const std::string& name,
                   const std::string& case_name) {
  const auto& header = rows.at(0);
  const auto k = std::size_t(std::find(header.begin(), header.end(), name) - header.begin());
  for (const auto& row : rows)
    if (row.at(0) == case_name) return row.at(k);
  return "<no case " + case_name + ">";
}

class TdsimBatch : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir(
        fmt::format("tdsim-batch-{}-{}", ::getpid(), ::testing::UnitTest::GetInstance()->current_test_info()->name()));
    model_ = (test::source_dir() / "examples/wamit-twobody/model.yaml").string();
  }
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
  /// A small study on the two-body example: 3 wave seeds × 2 PTO dampers of 60 s, a decay, a static
  /// balance and the linear modes.
  std::string small_study() const {
    return fmt::format(
        "name: small\noutput: runs\nset: {{simulation.duration: 60, simulation.discard: 10}}\n"
        "models: {{twobody: {}}}\ngroups:\n"
        "  - name: sea\n    models: [twobody]\n    vary:\n"
        "      seed: {{s1: {{waves.seed: 1}}, s2: {{waves.seed: 2}}, s3: {{waves.seed: 3}}}}\n"
        "      pto: {{soft: {{pto: [{{dof: wec_z, damping: 1.0e5}}]}}, hard: {{pto: [{{dof: wec_z, damping: "
        "1.0e6}}]}}}}\n"
        "  - name: decay\n    analysis: decay\n    models: [twobody]\n    decay: {{duration: 200}}\n"
        "  - name: static\n    analysis: static\n    models: [twobody]\n"
        "  - name: eig\n    analysis: eig\n    models: [twobody]\n",
        model_);
  }
  test::Run batch(const std::string& arguments) const { return test::run_tool("tdsim", "batch " + arguments); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
  std::string model_;
};

}  // namespace

TEST_F(TdsimBatch, CasesAreTheCrossProductWithOverridesInOrder) {
  write("m.yaml", "name: m\n");
  write("study.yaml",
        "output: out\nset: {a: 1}\nmodels:\n  one: m.yaml\n  two: {file: m.yaml, set: {a: 2}}\ngroups:\n"
        "  - name: g\n    models: [one, two]\n    set: {b: 3}\n"
        "    vary: {x: {x1: {c: 4}, x2: {c: 5}}, y: {y1: {d: [1, 2]}, y2: {d: {e: f}}}}\n"
        "  - name: h\n    analysis: decay\n    models: [one]\n    decay: {duration: 100, offset: 2}\n");
  const auto study = tdsim::batch::load_study(dir_ / "study.yaml");
  ASSERT_EQ(study.cases.size(), 9u);
  std::vector<std::string> names;
  for (const auto& c : study.cases) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"g-one-x1-y1", "g-one-x1-y2", "g-one-x2-y1", "g-one-x2-y2", "g-two-x1-y1",
                                             "g-two-x1-y2", "g-two-x2-y1", "g-two-x2-y2", "h-one"}));
  // Study, model, group, then the vary labels: the later ones win when tdsim applies them.
  EXPECT_EQ(study.cases[5].overrides, (std::vector<std::string>{"a=1", "a=2", "b=3", "c=4", "d={e: f}"}));
  EXPECT_EQ(study.cases[0].overrides.back(), "d=[1, 2]");
  EXPECT_EQ(study.cases[8].analysis, tdsim::batch::Analysis::Decay);
  EXPECT_EQ(study.cases[8].arguments, (std::vector<std::string>{"--all", "--duration", "100", "--offset", "2"}));
  EXPECT_EQ(study.output, std::filesystem::absolute(dir_ / "out"));
}

TEST_F(TdsimBatch, ABadStudyIsOneSentence) {
  write("m.yaml", "name: m\n");
  const auto message = [&](const std::string& text) {
    write("bad.yaml", text);
    try {
      tdsim::batch::load_study(dir_ / "bad.yaml");
    } catch (const meshes::InputError& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  const std::string head = "output: out\nmodels: {one: m.yaml}\n";
  EXPECT_NE(message(head + "groups: [{name: g, models: [one]}]\ncases: 1\n").find("cases"), std::string::npos);
  EXPECT_NE(
      message(head + "groups: [{name: g, models: [two]}]\n").find("unknown model 'two' (the study's models: one)"),
      std::string::npos);
  EXPECT_NE(message(head + "groups: [{name: g, models: [one]}, {name: g, models: [one]}]\n")
                .find("a second case named 'g-one'"),
            std::string::npos);
  EXPECT_NE(message(head + "groups: [{name: g, analysis: rao, models: [one]}]\n").find("unknown analysis 'rao'"),
            std::string::npos);
  EXPECT_NE(message(head + "groups: [{name: 'a b', models: [one]}]\n").find("names case files"), std::string::npos);
  EXPECT_NE(message(head + "groups: [{name: g, models: [one], decay: {duration: 9}}]\n")
                .find("the group's analysis is 'run'"),
            std::string::npos);
  EXPECT_NE(message(head + "groups: [{name: g, models: [one], vary: {x: [1, 2]}}]\n").find("labels"),
            std::string::npos);
  EXPECT_NE(message("models: {one: m.yaml}\ngroups: [{name: g, models: [one]}]\n").find("output"), std::string::npos);
  // The CLI: one sentence, exit 1, no table.
  const auto r = batch(at("missing.yaml"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("missing.yaml"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  write("good.yaml", head + "groups: [{name: g, models: [one]}]\n");
  const auto jobs = batch(at("good.yaml") + " --jobs 0");
  EXPECT_EQ(jobs.status, 1);
  EXPECT_NE(jobs.err.find("--jobs 0: expected at least 1 case at a time"), std::string::npos) << jobs.err;
  const auto scoped = batch(at("good.yaml") + " --set nobody:a=1");
  EXPECT_EQ(scoped.status, 1);
  EXPECT_NE(scoped.err.find("--set nobody:a=1: the study has no model 'nobody'"), std::string::npos) << scoped.err;
}

TEST_F(TdsimBatch, TwoJobsGiveTheSerialTableAndARerunRunsNothingUnchanged) {
  write("study.yaml", small_study());
  const auto serial = batch(at("study.yaml") + " --output " + at("serial"));
  ASSERT_EQ(serial.status, 0) << serial.err;
  const auto parallel = batch(at("study.yaml") + " --jobs 2 --output " + at("parallel") + " --quiet");
  ASSERT_EQ(parallel.status, 0) << parallel.err;
  const auto table = numbers_of(dir_ / "serial/small.csv");
  ASSERT_EQ(table.size(), 1u + 9u);
  EXPECT_EQ(numbers_of(dir_ / "parallel/small.csv"), table);
  // Every case ran and has its numbers: the seeds change the sea, the PTO the WEC's power.
  EXPECT_EQ(column(table, "status", "sea-twobody-s1-soft"), "ok");
  EXPECT_EQ(column(table, "wave_seed", "sea-twobody-s2-hard"), "2");
  EXPECT_NE(column(table, "WEC1Pwr.mean[W]", "sea-twobody-s1-soft"),
            column(table, "WEC1Pwr.mean[W]", "sea-twobody-s1-hard"));
  EXPECT_NE(column(table, "Wave1Elev.std[m]", "sea-twobody-s1-soft"),
            column(table, "Wave1Elev.std[m]", "sea-twobody-s2-soft"));
  EXPECT_FALSE(column(table, "heave.period[s]", "decay-twobody").empty());
  EXPECT_FALSE(column(table, "heave.offset[m]", "static-twobody").empty());
  EXPECT_FALSE(column(table, "wec_z.eig_period[s]", "eig-twobody").empty());
  EXPECT_TRUE(std::filesystem::is_regular_file(dir_ / "serial/sea-twobody-s3-hard.out"));
  // The same study again: nothing changed, nothing runs, the same table to the last digit.
  const auto before = slurp(dir_ / "serial/small.csv");
  const auto again = batch(at("study.yaml") + " --output " + at("serial"));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("9 cases (0 failed, 9 unchanged and not run again)"), std::string::npos) << again.out;
  EXPECT_EQ(slurp(dir_ / "serial/small.csv"), before);
  // An output removed, and a changed override: those cases run again, the others not.
  std::filesystem::remove(dir_ / "serial/sea-twobody-s1-soft.out");
  write("study.yaml", small_study() + "  - name: more\n    models: [twobody]\n    set: {waves.seed: 9}\n");
  const auto changed = batch(at("study.yaml") + " --output " + at("serial"));
  ASSERT_EQ(changed.status, 0) << changed.err;
  EXPECT_NE(changed.out.find("10 cases (0 failed, 8 unchanged and not run again)"), std::string::npos) << changed.out;
  // Run twice from scratch: the same numbers (the seeds fix the sea).
  const auto twice = batch(at("study.yaml") + " --jobs 2 --quiet --output " + at("twice"));
  ASSERT_EQ(twice.status, 0) << twice.err;
  EXPECT_EQ(numbers_of(dir_ / "twice/small.csv"), numbers_of(dir_ / "serial/small.csv"));
}

TEST_F(TdsimBatch, AFailingCaseIsRecordedAndTheOthersFinish) {
  write("study.yaml",
        fmt::format("name: failing\noutput: runs\nset: {{simulation.duration: 30, simulation.discard: 0}}\n"
                    "models: {{twobody: {}, ghost: no-such-model.yaml}}\ngroups:\n"
                    "  - name: ok\n    models: [twobody]\n"
                    "  - name: unknown-key\n    models: [twobody]\n    set: {{hydro.nonsense: 1}}\n"
                    "  - name: missing\n    models: [ghost]\n"
                    "  - name: heading\n    models: [twobody]\n    set: {{waves.heading_deg: 90}}\n"
                    "  - name: ok2\n    models: [twobody]\n    set: {{waves.seed: 2}}\n",
                    model_));
  const auto r = batch(at("study.yaml") + " --jobs 2");
  EXPECT_EQ(r.status, 3) << r.err;  // the number of failed cases
  EXPECT_NE(r.out.find("5 cases (3 failed"), std::string::npos) << r.out;
  const auto table = read_csv(dir_ / "runs/failing.csv");
  EXPECT_EQ(column(table, "status", "ok-twobody"), "ok");
  EXPECT_EQ(column(table, "status", "ok2-twobody"), "ok");
  EXPECT_NE(column(table, "message", "unknown-key-twobody").find("nonsense"), std::string::npos);
  EXPECT_NE(column(table, "message", "missing-ghost").find("does not exist"), std::string::npos);
  // Found by the case's own run (the database's headings), from its log's last sentence.
  EXPECT_NE(column(table, "message", "heading-twobody").find("heading"), std::string::npos)
      << column(table, "message", "heading-twobody");
  EXPECT_EQ(column(table, "status", "heading-twobody"), "failed");
  // Each failure is one line of the progress, naming its case.
  EXPECT_NE(r.err.find("heading-twobody FAILED: "), std::string::npos) << r.err;
  // A failed case runs again next time; the good ones do not.
  const auto again = batch(at("study.yaml") + " --quiet");
  EXPECT_EQ(again.status, 3);
  EXPECT_NE(again.out.find("(3 failed, 2 unchanged"), std::string::npos) << again.out;
}

TEST_F(TdsimBatch, MpiRanksGiveTheTableOfTwoJobs) {
  if (!std::filesystem::exists(MPIEXEC)) GTEST_SKIP() << "no mpirun (" << MPIEXEC << ")";
  write("study.yaml", small_study());
  const auto jobs = batch(at("study.yaml") + " --jobs 2 --quiet --output " + at("jobs"));
  ASSERT_EQ(jobs.status, 0) << jobs.err;
  // Root is allowed because CI machines run as root.
  const std::string command = fmt::format(
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 {} --oversubscribe -n 2 {}/tdsim batch {} "
      "--output {} >{} 2>{}",
      MPIEXEC, BIN_DIR, at("study.yaml"), at("mpi"), at("mpi.out"), at("mpi.err"));
  const int status = std::system(command.c_str());
  ASSERT_EQ(WEXITSTATUS(status), 0) << slurp(dir_ / "mpi.err");
  EXPECT_NE(slurp(dir_ / "mpi.err").find("on each of 2 MPI ranks"), std::string::npos) << slurp(dir_ / "mpi.err");
  EXPECT_EQ(numbers_of(dir_ / "mpi/small.csv"), numbers_of(dir_ / "jobs/small.csv"));
}
