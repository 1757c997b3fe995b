// Shared test helpers: substructures from inline YAML, relative errors, the shared-data path.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "meshes/config.hpp"
#include "meshes/substructure.hpp"

namespace test {

inline meshes::Substructure substructure_from(const std::string& yaml) {
  return meshes::parse_substructure(meshes::ConfigNode::load_string(yaml, "test.yaml"));
}

/// A one-component deep-water substructure around a geometry given as YAML flow text.
inline meshes::Substructure single(const std::string& geometry, double panel_size, const std::string& extra = "") {
  return substructure_from("name: t\nwater: {depth: inf}\ncomponents:\n  - name: body\n    geometry: " + geometry +
                           "\n    panel_size: " + std::to_string(panel_size) + "\n" + extra);
}

/// Issue #19's layout in 200 m of water: three columns (radius 3 m, draft 10 m) at 15 m from the
/// axis at 60°, 180° and 300°, one component each (the first and last mirror images about xz).
inline std::string three_columns_yaml() {
  std::string yaml = "name: three-columns\nwater: {depth: 200}\nsymmetry: auto\ncomponents:\n";
  const char* names[] = {"column_60", "column_180", "column_300"};
  const double angles[] = {60.0, 180.0, 300.0};
  for (int k = 0; k < 3; ++k) {
    const double a = angles[k] * std::numbers::pi / 180.0;
    char position[96];
    std::snprintf(position, sizeof position, "[%.17g, %.17g, 0]", 15.0 * std::cos(a), 15.0 * std::sin(a));
    yaml += std::string("  - name: ") + names[k] +
            "\n    geometry: {type: cylinder, radius: 3, z_top: 4, z_bottom: -10}\n    position: " + position +
            "\n    panel_size: 2.0\n    waterline_panel_size: 1.2\n";
  }
  return yaml;
}

/// `text` with the first `from` replaced by `to` (a test failure when there is none).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

inline double relative_error(double value, double exact) { return std::abs(value - exact) / std::abs(exact); }

inline std::filesystem::path source_dir() { return SOURCE_DIR; }

/// ../shared/data beside the checkout, or empty when it is absent (tests then skip).
inline std::filesystem::path shared_data() {
  const std::filesystem::path p = SHARED_DATA_DIR;
  return std::filesystem::is_directory(p) ? p : std::filesystem::path{};
}

/// A fresh empty directory for a test's files.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("howiwaes-test-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

struct Run {
  int status;
  std::string out, err;
};

/// Runs one of the built executables with `arguments` (shell words), capturing its output.
inline Run run_tool(const std::string& tool, const std::string& arguments) {
  static int calls = 0;
  const auto dir = scratch_dir(tool + "-run-" + std::to_string(::getpid()) + "-" + std::to_string(++calls));
  const std::string command = std::string(BIN_DIR) + "/" + tool + " " + arguments + " >" + (dir / "out").string() +
                              " 2>" + (dir / "err").string();
  const int status = std::system(command.c_str());
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  return {WEXITSTATUS(status), slurp(dir / "out"), slurp(dir / "err")};
}

}  // namespace test
