// SHA-256 (FIPS 180-4) of bytes and of files, as hex: the provenance and change detection of
// tdsim's batch runs (a case reruns when the hash of its inputs changes).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace meshes {

class Sha256 {
 public:
  Sha256();
  Sha256& update(std::string_view bytes);
  /// Reads `path` whole; IoError when it cannot be read.
  Sha256& update_file(const std::filesystem::path& path);
  /// The digest as 64 lowercase hex digits; the object is spent afterwards.
  std::string hex();

 private:
  void compress(const unsigned char* block);
  std::array<std::uint32_t, 8> state_;
  std::array<unsigned char, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t length_ = 0;  ///< bytes hashed so far
};

std::string sha256_hex(std::string_view bytes);
std::string sha256_file(const std::filesystem::path& path);

}  // namespace meshes
