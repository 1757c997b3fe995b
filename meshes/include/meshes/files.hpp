// Questions about paths that a reader asks of names from its input: they answer false, never throw,
// for a name the system cannot even look up (too long, a loop of links, no permission), so that the
// reader's own "cannot open …" sentence follows (a fuzzing finding: std::filesystem's throwing forms).
#pragma once

#include <filesystem>
#include <system_error>

namespace meshes {

inline bool path_exists(const std::filesystem::path& path) noexcept {
  std::error_code error;
  return std::filesystem::exists(path, error);
}
inline bool is_file(const std::filesystem::path& path) noexcept {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error);
}
inline bool is_directory(const std::filesystem::path& path) noexcept {
  std::error_code error;
  return std::filesystem::is_directory(path, error);
}

}  // namespace meshes
