// MpiJob (mpi_job.hpp): launcher detection, init/finalize, the gather of result bytes to rank 0.
#include "mpi_job.hpp"

#include <mpi.h>

#include <climits>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

namespace bemgen {

namespace {

// OpenMPI's mpirun sets OMPI_COMM_WORLD_SIZE; PMIx and Hydra (MPICH) launchers set these.
bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

}  // namespace

MpiJob::MpiJob(int* argc, char*** argv) {
  if (!launched_by_mpi()) return;
  MPI_Init(argc, argv);
  initialized_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiJob::~MpiJob() {
  if (initialized_) MPI_Finalize();
}

void MpiJob::abort(int code) const {
  if (initialized_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

std::vector<std::vector<char>> MpiJob::gather(const std::vector<char>& mine) const {
  if (!initialized_) return {mine};
  if (mine.size() > std::size_t(INT_MAX)) throw std::runtime_error("MPI gather: a rank's results exceed 2 GB");
  const int count = static_cast<int>(mine.size());
  std::vector<int> counts(rank_ == 0 ? size_ : 0), offsets(counts.size());
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<char> all;
  if (rank_ == 0) {
    const long long total = std::accumulate(counts.begin(), counts.end(), 0LL);
    if (total > INT_MAX) throw std::runtime_error("MPI gather: the results exceed 2 GB");
    std::exclusive_scan(counts.begin(), counts.end(), offsets.begin(), 0);
    all.resize(std::size_t(total));
  }
  MPI_Gatherv(mine.data(), count, MPI_CHAR, all.data(), counts.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::vector<char>> per_rank;
  for (std::size_t r = 0; r < counts.size(); ++r)
    per_rank.emplace_back(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
  return per_rank;
}

}  // namespace bemgen
