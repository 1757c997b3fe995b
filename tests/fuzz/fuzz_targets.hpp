// Fuzz targets for the readers (issue #16, "Fuzzing"): each writes its input to a file of its
// reader's kind in a scratch directory of the process and reads it. A meshes::Error is the readers'
// answer to bad input; anything else — another exception, a crash, a hang, a sanitizer report — is
// a finding. The same targets replay the corpus and every finding in the unit tests
// (test_fuzz_corpus.cpp) and run under libFuzzer (fuzz_main.cpp, scripts/fuzz.sh).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace fuzz {

struct Target {
  std::string name;       ///< as the corpus folder and the fuzzer binary (fuzz_<name>) call it
  std::string extension;  ///< of the file the input is written to
  void (*read)(const std::filesystem::path& file);
};

/// Every target, in a fixed order.
const std::vector<Target>& targets();
/// The target named `name`; std::invalid_argument if there is none.
const Target& target(const std::string& name);
/// Writes `data` to the target's file and reads it: true when the reader accepts it, false when it
/// refuses it with a meshes::Error (its message in `refusal`, when given); throws whatever else the
/// reader throws.
bool run(const Target& target, const std::uint8_t* data, std::size_t size, std::string* refusal = nullptr);

}  // namespace fuzz
