// MpiSession, MpiCoordinator, MpiWorker (mpi_exchange.hpp): three message tags — a worker's request,
// rank 0's answer ("<index> <inputs hash>", empty: stop), a worker's record ("<index>\n<record>").
#include "mpi_exchange.hpp"

#include <mpi.h>

#include <cstdlib>
#include <string>

namespace tdsim::batch {

namespace {

enum Tag : int { kRequest = 1, kCase = 2, kRecord = 3 };

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

std::string receive(int source, int tag, int* from = nullptr) {
  MPI_Status status;
  MPI_Probe(source, tag, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(std::size_t(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (from) *from = status.MPI_SOURCE;
  return text;
}

void send(const std::string& text, int destination, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, destination, tag, MPI_COMM_WORLD);
}

}  // namespace

MpiSession::MpiSession(int* argc, char*** argv) {
  if (!launched_by_mpi()) return;
  MPI_Init(argc, argv);
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (active_) MPI_Finalize();
}

void MpiSession::abort(int code) const {
  if (active_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

std::vector<std::pair<std::size_t, std::string>> MpiCoordinator::poll(
    const std::function<std::optional<std::pair<std::size_t, std::string>>()>& next) {
  std::vector<std::pair<std::size_t, std::string>> records;
  while (true) {
    int waiting = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status);
    if (!waiting) break;
    int from = 0;
    const std::string text = receive(status.MPI_SOURCE, status.MPI_TAG, &from);
    if (status.MPI_TAG == kRequest) {
      const auto c = next();
      if (c) {
        ++outstanding_;
        send(std::to_string(c->first) + " " + c->second, from, kCase);
      } else {
        ++stopped_;
        send("", from, kCase);
      }
    } else if (status.MPI_TAG == kRecord) {
      const auto newline = text.find('\n');
      records.emplace_back(std::stoul(text.substr(0, newline)), text.substr(newline + 1));
      --outstanding_;
    }
  }
  return records;
}

std::optional<std::pair<std::size_t, std::string>> MpiWorker::request() {
  send("", 0, kRequest);
  const std::string answer = receive(0, kCase);
  if (answer.empty()) return std::nullopt;
  const auto space = answer.find(' ');
  return std::pair<std::size_t, std::string>(std::stoul(answer.substr(0, space)), answer.substr(space + 1));
}

void MpiWorker::report(std::size_t index, const std::string& record) {
  send(std::to_string(index) + "\n" + record, 0, kRecord);
}

}  // namespace tdsim::batch
