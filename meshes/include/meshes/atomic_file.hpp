// Atomic output: every file of a command is written to a temporary sibling and renamed into place
// only when all of them are complete, so an error never leaves a half-written output behind.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace meshes {

/// Collects the outputs of one command; `commit()` moves them all into place.
/// Destroying an uncommitted set removes its temporary files.
class AtomicOutputs {
 public:
  AtomicOutputs() = default;
  AtomicOutputs(const AtomicOutputs&) = delete;
  AtomicOutputs& operator=(const AtomicOutputs&) = delete;
  ~AtomicOutputs();

  /// Throws the IoError write() would throw for `path` — its directory missing or not writable —
  /// so a long run can check before its work, not after (a probe file created and removed).
  static void check_writable(const std::filesystem::path& path);
  /// Writes `path` (through a temporary file) with `writer`; throws IoError when it cannot.
  void write(const std::filesystem::path& path, const std::function<void(std::ostream&)>& writer);
  void commit();

 private:
  struct Pending {
    std::filesystem::path temporary, target;
  };
  std::vector<Pending> pending_;
};

}  // namespace meshes
