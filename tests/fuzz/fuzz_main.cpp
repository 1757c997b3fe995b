// libFuzzer's entry for one target, FUZZ_TARGET (scripts/fuzz.sh builds one binary per target).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fuzz::Target& target = fuzz::target(FUZZ_TARGET);
  fuzz::run(target, data, size);
  return 0;
}
