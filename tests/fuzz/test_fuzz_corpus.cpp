// Every input of the fuzz corpus and every finding the fuzzers made (tests/fuzz/corpus/<target>/,
// tests/fuzz/findings/<target>/) read again through its target: the reader accepts it or refuses it
// with a meshes::Error (fuzz_targets.hpp); under the sanitizer build, without a report. The seeds
// (seed*) are valid files and must be accepted.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "fuzz_targets.hpp"

TEST(FuzzCorpus, EveryInputIsReadOrRefusedWithOneError) {
  int inputs = 0;
  for (const auto& target : fuzz::targets()) {
    int seeds = 0;
    for (const char* kind : {"corpus", "findings"}) {
      const auto dir = std::filesystem::path(SOURCE_DIR) / "tests/fuzz" / kind / target.name;
      if (!std::filesystem::exists(dir)) continue;
      for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        std::ifstream in(entry.path(), std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::string refusal;
        bool accepted = false;
        EXPECT_NO_THROW(
            accepted = fuzz::run(target, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), &refusal))
            << entry.path();
        // The seeds the corpus started from are valid files: the fuzzers begin on the readers' whole path.
        if (entry.path().filename().string().starts_with("seed")) {
          EXPECT_TRUE(accepted) << entry.path() << ": " << refusal;
        }
        ++inputs;
        seeds += std::string(kind) == "corpus";
      }
    }
    EXPECT_GT(seeds, 0) << "no corpus for " << target.name;
  }
  EXPECT_GT(inputs, 0);
}
