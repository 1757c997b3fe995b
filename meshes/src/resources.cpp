#include "meshes/resources.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "meshes/files.hpp"

namespace meshes {

namespace {

/// The first number in `path` (a cgroup's memory.max: "max" means none, so +∞).
double number_in(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word) || word == "max") return INFINITY;
  try {
    return std::stod(word);
  } catch (const std::exception&) {
    return INFINITY;
  }
}

}  // namespace

double available_memory_bytes() {
  double available = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  std::ifstream meminfo("/proc/meminfo");
  for (std::string line; std::getline(meminfo, line);) {
    std::istringstream fields(line);
    std::string key;
    double kib = 0.0;
    if (fields >> key >> kib && key == "MemAvailable:") available = std::min(available, kib * 1024.0);
  }
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    available = std::min(available, double(limit.rlim_cur));
  const std::filesystem::path cgroup = "/sys/fs/cgroup";
  const double headroom = number_in(cgroup / "memory.max") - number_in(cgroup / "memory.current");
  if (std::isfinite(headroom)) available = std::min(available, std::max(headroom, 0.0));
  return available;
}

double free_disk_bytes(const std::filesystem::path& path) {
  auto existing = std::filesystem::absolute(path);
  while (!meshes::path_exists(existing) && existing.has_parent_path() && existing != existing.parent_path())
    existing = existing.parent_path();
  std::error_code error;
  const auto space = std::filesystem::space(existing, error);
  return error ? INFINITY : double(space.available);
}

}  // namespace meshes
