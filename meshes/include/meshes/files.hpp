// Questions about paths that a reader asks of names from its input: they answer false, never throw,
// for a name the system cannot even look up (too long, a loop of links, no permission), so that the
// reader's own "cannot open …" sentence follows (a fuzzing finding: std::filesystem's throwing forms);
// and a name's extension in one case.
#pragma once

#include <cctype>
#include <filesystem>
#include <string>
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
/// The extension in lower case, with its dot (".gdf"), or empty.
inline std::string extension_of(const std::filesystem::path& path) {
  auto ext = path.extension().string();
  for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

}  // namespace meshes
