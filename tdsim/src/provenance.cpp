#include "tdsim/provenance.hpp"

#include <fmt/format.h>

#include "meshes/sha256.hpp"

namespace tdsim {

const char* const tdsim_version = TDSIM_VERSION;

std::filesystem::path executable_path() { return std::filesystem::read_symlink("/proc/self/exe"); }

const std::string& executable_sha256() {
  static const std::string sha = meshes::sha256_file(executable_path());
  return sha;
}

std::string inputs_sha256(const ModelConfig& config, const std::vector<std::string>& overrides,
                          const std::string& command) {
  meshes::Sha256 hash;
  hash.update(fmt::format("tdsim {} {}\n{}\n", tdsim_version, executable_sha256(), command));
  for (const auto& o : overrides) hash.update(o + "\n");
  for (const auto& file : config.inputs) hash.update(fmt::format("{} {}\n", file.string(), meshes::sha256_file(file)));
  return hash.hex();
}

}  // namespace tdsim
