// The MPI side of the bemgen CLI: one process per rank under mpirun, or no MPI at all when started
// plainly (MPI_Init is then skipped: a singleton OpenMPI start forks a daemon and costs ~1 s).
#pragma once

#include <vector>

namespace bemgen {

class MpiJob {
 public:
  /// MPI_Init when an MPI launcher started this process (its rank is in the environment).
  MpiJob(int* argc, char*** argv);
  ~MpiJob();  ///< MPI_Finalize
  MpiJob(const MpiJob&) = delete;
  MpiJob& operator=(const MpiJob&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Ends every rank at once: for a failure on some ranks only, where the others would wait forever.
  [[noreturn]] void abort(int code) const;
  /// On rank 0, every rank's bytes in rank order (its own first); elsewhere empty. Collective.
  std::vector<std::vector<char>> gather(const std::vector<char>& mine) const;

 private:
  bool initialized_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace bemgen
