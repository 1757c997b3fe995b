// Splitting a case's problems (frequencies and limits) across the ranks of an MPI job, and the byte
// form in which one rank's results travel to rank 0. No MPI here: the CLI moves the bytes.
// Results keep their SI units (kg, N·s/m, N per m of wave amplitude, s).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "bemgen/solver.hpp"

namespace bemgen {

/// The problems rank `rank` of `ranks` solves: round-robin, k ≡ rank (mod ranks). Finite
/// frequencies cost about the same, and the two limits (listed first) land on different ranks.
std::vector<std::size_t> problems_of_rank(std::size_t problems, int rank, int ranks);

/// One problem as solved on some rank: its result, or why it failed.
struct Outcome {
  std::size_t index = 0;   ///< into the case's problem list
  FrequencyResult result;  ///< timings always; the rest when `error` is empty
  std::string error;       ///< empty when the problem succeeded
};

/// Outcomes as bytes, doubles bit for bit (the ranks share one machine architecture), so that rank
/// 0 writes exactly the files a single process writes.
std::vector<char> pack(const std::vector<Outcome>& outcomes);
/// The inverse of pack; malformed bytes (a bug, not the user's input) throw std::runtime_error.
std::vector<Outcome> unpack(const std::vector<char>& bytes);

}  // namespace bemgen
