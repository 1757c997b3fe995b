// `mpirun -n K tdsim batch`: rank 0 coordinates (batch::run_batch with an MpiCoordinator), the other
// ranks ask it for cases one at a time and send back their records (MpiWorker). The CLI's alone:
// the tdsim library knows no MPI.
#pragma once

#include "tdsim/batch/batch.hpp"

namespace tdsim::batch {

/// MPI_Init when launched by mpirun (or another MPI launcher), MPI_Finalize on destruction.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Ends every rank (a rank that cannot go on must not leave the others waiting).
  [[noreturn]] void abort(int code) const;

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
};

class MpiCoordinator : public CaseExchange {
 public:
  explicit MpiCoordinator(const MpiSession& session) : workers_(session.size() - 1) {}
  std::vector<std::pair<std::size_t, std::string>> poll(
      const std::function<std::optional<std::pair<std::size_t, std::string>>()>& next) override;
  bool done() const override { return outstanding_ == 0 && stopped_ == workers_; }

 private:
  int workers_, outstanding_ = 0, stopped_ = 0;
};

class MpiWorker : public CaseSource {
 public:
  std::optional<std::pair<std::size_t, std::string>> request() override;
  void report(std::size_t index, const std::string& record) override;
};

}  // namespace tdsim::batch
