// SHA-256 against the test vectors of FIPS 180-2's appendix B (and NIST's "one million a") and
// against coreutils' sha256sum on a file read in chunks.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "helpers.hpp"
#include "meshes/error.hpp"
#include "meshes/sha256.hpp"

TEST(Sha256, FipsTestVectors) {
  EXPECT_EQ(meshes::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(meshes::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(meshes::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(meshes::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, FileInChunksEqualsSha256sum) {
  const auto dir = test::scratch_dir("sha256");
  const auto file = dir / "bytes.bin";
  {
    std::ofstream out(file, std::ios::binary);
    for (int i = 0; i < 200000; ++i) out.put(static_cast<char>((i * 7919) % 251));  // > 3 chunks of 64 kB
  }
  const std::string command = "sha256sum " + file.string();
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char text[65] = {};
  ASSERT_EQ(std::fread(text, 1, 64, pipe), 64u);
  ::pclose(pipe);
  EXPECT_EQ(meshes::sha256_file(file), std::string(text));
  EXPECT_THROW(meshes::sha256_file(dir / "missing"), meshes::IoError);
}
