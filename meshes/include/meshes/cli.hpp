// The CLI boundary shared by every tool: typed errors become one sentence on stderr and an exit code
// (1 for the user's input, 2 for anything else).
#pragma once

#include <fmt/format.h>

#include <functional>
#include <string>

#include "meshes/error.hpp"

namespace meshes {

inline int run_guarded(const std::string& tool, const std::function<int()>& body) {
  try {
    return body();
  } catch (const Error& e) {
    fmt::print(stderr, "{}: error: {}\n", tool, e.what());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: internal error: {}\n", tool, e.what());
    return 2;
  }
}

}  // namespace meshes
