// The batch runner (tdsim/README.md, *Batch runs*): a study's cases run as child processes of this tdsim
// (`tdsim <analysis> <model> --set … --json`), `jobs` at a time, and on MPI ranks through a
// CaseExchange; one CSV table of every case's statistics with its overrides and provenance. A case
// whose inputs (every file its model reads, its overrides, this executable) and outputs are
// unchanged since its last success is not run again.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tdsim/batch/study.hpp"

namespace tdsim::batch {

/// The outcome of one case, as its executor reports it (and stores it beside its outputs).
struct CaseRecord {
  bool ok = false;
  std::string message;  ///< failed: the sentence that says why
  double wall_seconds = 0.0;
  std::string inputs_sha256;
  std::vector<std::pair<std::string, std::string>> outputs;  ///< file → sha256
  /// "<quantity>[unit]" → value: a run's channels' mean/std/min/max, static's offsets and tensions,
  /// decay's periods and damping ratios.
  std::vector<std::pair<std::string, double>> values;
};
std::string to_text(const CaseRecord& r);
CaseRecord record_from_text(const std::string& text);

/// The files of case `c` in the study's output directory.
std::filesystem::path case_file(const Study& study, const Case& c, const std::string& extension);

/// Runs cases as child processes, up to `jobs` at once, without blocking the caller.
class LocalPool {
 public:
  LocalPool(const Study& study, int jobs);
  ~LocalPool();
  LocalPool(const LocalPool&) = delete;
  LocalPool& operator=(const LocalPool&) = delete;
  bool has_free_slot() const { return static_cast<int>(running_.size()) < jobs_; }
  int running() const { return static_cast<int>(running_.size()); }
  /// Starts case `index`; a process that cannot start is a failed case (poll reports it).
  void start(std::size_t index, const std::string& inputs_sha256);
  /// The cases finished since the last call, their records written beside their outputs.
  std::vector<std::pair<std::size_t, CaseRecord>> poll();

 private:
  struct Running {
    std::size_t index;
    int pid;
    double started;
    std::string inputs_sha256;
  };
  CaseRecord finish(const Running& r, int status) const;
  const Study& study_;
  int jobs_;
  std::vector<Running> running_;
  std::vector<std::pair<std::size_t, CaseRecord>> failed_to_start_;
};

/// Cases handed to and records returned from other processes (MPI ranks: the CLI's), polled by the
/// coordinating process without blocking.
class CaseExchange {
 public:
  virtual ~CaseExchange() = default;
  /// Answers the workers' requests with `next()` (no value: stop) and collects finished records.
  virtual std::vector<std::pair<std::size_t, std::string>> poll(
      const std::function<std::optional<std::pair<std::size_t, std::string>>()>& next) = 0;
  /// No case is out and every worker has been told to stop.
  virtual bool done() const = 0;
};

/// What a worker asks of its coordinator: a case (index and inputs hash; none: stop), and where it
/// reports the record.
class CaseSource {
 public:
  virtual ~CaseSource() = default;
  virtual std::optional<std::pair<std::size_t, std::string>> request() = 0;
  virtual void report(std::size_t index, const std::string& record) = 0;
};

struct BatchOptions {
  int jobs = 1;                      ///< cases at once in this process
  bool quiet = false;                ///< no progress lines
  CaseExchange* exchange = nullptr;  ///< other ranks, or none
  std::string workers = "";          ///< for the progress line: "× 2 MPI ranks"
};

struct BatchSummary {
  int cases = 0, failed = 0, reused = 0;
  double wall_seconds = 0.0;
  std::filesystem::path table;
};

/// Runs every case of `study` that changed, writes `<output>/<study name>.csv`; the coordinator's side.
BatchSummary run_batch(const Study& study, const BatchOptions& options);
/// Runs the cases `source` hands out, `jobs` at a time, until it says stop; a worker's side.
void serve_cases(const Study& study, int jobs, CaseSource& source);

}  // namespace tdsim::batch
