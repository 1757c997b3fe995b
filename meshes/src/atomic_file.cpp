#include "meshes/atomic_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>

#include "meshes/error.hpp"
#include "meshes/files.hpp"

namespace meshes {

AtomicOutputs::~AtomicOutputs() {
  for (const auto& p : pending_) {
    std::error_code ignored;
    std::filesystem::remove(p.temporary, ignored);
  }
}

void AtomicOutputs::write(const std::filesystem::path& path, const std::function<void(std::ostream&)>& writer) {
  const auto directory = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  if (!meshes::is_directory(directory)) {
    throw IoError(fmt::format("cannot write '{}': directory '{}' does not exist", path.string(), directory.string()));
  }
  auto temporary = path;
  temporary += fmt::format(".tmp{}", ::getpid());
  pending_.push_back({temporary, path});
  std::ofstream out(temporary);
  if (!out) throw IoError(fmt::format("cannot write '{}'", path.string()));
  writer(out);
  out.close();
  if (!out) throw IoError(fmt::format("writing '{}' failed (disk full?)", path.string()));
}

void AtomicOutputs::commit() {
  for (const auto& p : pending_) {
    std::error_code error;
    std::filesystem::rename(p.temporary, p.target, error);
    if (error) {
      throw IoError(fmt::format("cannot move '{}' into place: {}", p.target.string(), error.message()));
    }
  }
  pending_.clear();
}

}  // namespace meshes
