#include "meshes/atomic_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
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

namespace {

std::filesystem::path directory_of(const std::filesystem::path& path) {
  return path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
}

std::filesystem::path temporary_of(const std::filesystem::path& path) {
  auto temporary = path;
  temporary += fmt::format(".tmp{}", ::getpid());
  return temporary;
}

void require_directory(const std::filesystem::path& path) {
  if (!meshes::is_directory(directory_of(path))) {
    throw IoError(
        fmt::format("cannot write '{}': directory '{}' does not exist", path.string(), directory_of(path).string()));
  }
}

}  // namespace

void AtomicOutputs::check_writable(const std::filesystem::path& path) {
  require_directory(path);
  const auto probe = temporary_of(path);
  const bool created = std::ofstream(probe).good();
  const int error = errno;
  std::error_code ignored;
  std::filesystem::remove(probe, ignored);
  if (!created) {
    throw IoError(fmt::format("cannot write '{}': directory '{}' is not writable ({})", path.string(),
                              directory_of(path).string(), std::strerror(error)));
  }
}

void AtomicOutputs::write(const std::filesystem::path& path, const std::function<void(std::ostream&)>& writer) {
  require_directory(path);
  const auto temporary = temporary_of(path);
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
