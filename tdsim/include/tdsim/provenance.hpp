// What a result came from: the tdsim executable and the inputs of a run, as SHA-256 digests (hex). A
// batch case and a checkpoint are tied to them (tdsim/README.md, *Batch runs*, *Checkpoints*).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tdsim/model_config.hpp"

namespace tdsim {

extern const char* const tdsim_version;
/// The running executable (/proc/self/exe) and its SHA-256, computed once.
std::filesystem::path executable_path();
const std::string& executable_sha256();
/// The SHA-256 of tdsim's version and executable, `command` (what is asked of the model), the
/// `overrides` and every file the model reads (ModelConfig::inputs) with its content's SHA-256.
std::string inputs_sha256(const ModelConfig& config, const std::vector<std::string>& overrides,
                          const std::string& command);

}  // namespace tdsim
