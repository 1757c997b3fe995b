// Checkpoint files (tdsim/include/tdsim/checkpoint.hpp): written through a temporary sibling so an
// interruption while writing leaves the previous checkpoint in place.
#include "tdsim/checkpoint.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iterator>

#include "meshes/atomic_file.hpp"
#include "meshes/error.hpp"

namespace tdsim {

void CheckpointReader::corrupt() const {
  throw meshes::InputError(fmt::format(
      "checkpoint '{}' is truncated or was not written by this build of tdsim; run without --resume to start again",
      source_));
}

void write_checkpoint_file(const std::filesystem::path& path, const std::string& bytes) {
  meshes::AtomicOutputs outputs;
  outputs.write(path, [&](std::ostream& o) { o.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
  outputs.commit();
}

CheckpointReader read_checkpoint_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw meshes::IoError(fmt::format("cannot read checkpoint '{}'", path.string()));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw meshes::IoError(fmt::format("reading checkpoint '{}' failed", path.string()));
  return CheckpointReader(std::move(bytes), path.string());
}

}  // namespace tdsim
