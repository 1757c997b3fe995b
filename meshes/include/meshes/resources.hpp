// What this machine can give a job now: memory and disk space, in bytes, for the checks that refuse
// a job before it starts rather than fail (or swap) in its middle.
#pragma once

#include <filesystem>

namespace meshes {

/// Memory a new allocation can have without swapping: /proc/meminfo's MemAvailable, no more than
/// the address-space limit (ulimit -v) or the cgroup's memory.max left; the physical memory when
/// /proc says nothing.
double available_memory_bytes();
/// Bytes free for an unprivileged writer on the file system that holds `path` (or its nearest
/// existing parent).
double free_disk_bytes(const std::filesystem::path& path);

}  // namespace meshes
