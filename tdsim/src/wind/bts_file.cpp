#include "tdsim/wind/bts_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>

#include "meshes/atomic_file.hpp"
#include "meshes/error.hpp"

namespace tdsim {

namespace {

static_assert(std::endian::native == std::endian::little, ".bts files are little-endian");

constexpr std::size_t header_bytes = 70;  // ID, 4 sizes, 6 lengths, 6 scalings, description length
constexpr std::int16_t id_not_periodic = 7, id_periodic = 8;
constexpr double int_min = -32768.0, int_max = 32767.0;

template <class T>
T take(const char*& cursor) {
  T value;
  std::memcpy(&value, cursor, sizeof(T));
  cursor += sizeof(T);
  return value;
}

template <class T>
void put(std::ostream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

}  // namespace

WindGrid read_bts(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw meshes::IoError(fmt::format("{}: cannot open the TurbSim wind file", name));
  in.seekg(0, std::ios::end);
  const auto length = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  if (length < header_bytes) {
    throw meshes::InputError(
        fmt::format("{}: a TurbSim .bts file starts with a {}-byte header but the file holds only {} bytes", name,
                    header_bytes, length));
  }
  char header[header_bytes];
  in.read(header, header_bytes);
  const char* cursor = header;
  const auto id = take<std::int16_t>(cursor);
  const auto nz = take<std::int32_t>(cursor), ny = take<std::int32_t>(cursor);
  const auto n_tower = take<std::int32_t>(cursor), nt = take<std::int32_t>(cursor);
  float real[12];
  for (float& r : real) r = take<float>(cursor);
  const auto n_chars = take<std::int32_t>(cursor);
  if (id != id_not_periodic && id != id_periodic) {
    throw meshes::InputError(fmt::format(
        "{}: expected a TurbSim .bts file (format ID 7, not periodic, or 8, periodic) but its ID is {}", name, id));
  }
  if (nz < 2 || ny < 2 || nt < 2 || n_tower < 0 || n_chars < 0) {
    throw meshes::InputError(fmt::format(
        "{}: expected at least 2 × 2 grid points and 2 time steps and no negative count, but the header gives nz = "
        "{}, ny = {}, {} tower points, {} time steps and a description of {} bytes",
        name, nz, ny, n_tower, nt, n_chars));
  }
  // Against the file's length before anything is allocated: sizes from a corrupt header fail here.
  const std::uint64_t step_values = 3 * (static_cast<std::uint64_t>(ny) * nz + n_tower);
  const std::uint64_t expected = header_bytes + static_cast<std::uint64_t>(n_chars) + 2 * step_values * nt;
  if (expected != length) {
    throw meshes::InputError(fmt::format(
        "{}: the header describes {} × {} grid points, {} tower points and {} time steps ({} bytes) but the file "
        "holds {} bytes{}",
        name, ny, nz, n_tower, nt, expected, length, expected > length ? " (truncated)" : ""));
  }
  const auto [dz, dy, dt, hub_speed, hub_height, bottom] =
      std::array{real[0], real[1], real[2], real[3], real[4], real[5]};
  const float* scaling = real + 6;  // slope, offset of u, v, w
  const bool finite = std::all_of(real, real + 12, [](float r) { return std::isfinite(r); });
  if (!finite || !(dz > 0.0f) || !(dy > 0.0f) || !(dt > 0.0f) || !(hub_speed > 0.0f) || scaling[0] == 0.0f ||
      scaling[2] == 0.0f || scaling[4] == 0.0f) {
    throw meshes::InputError(fmt::format(
        "{}: expected positive grid spacings, time step and hub speed and non-zero scaling slopes, but the header "
        "gives dz = {} m, dy = {} m, dt = {} s, U_hub = {} m/s, slopes {}, {}, {}",
        name, dz, dy, dt, hub_speed, scaling[0], scaling[2], scaling[4]));
  }

  WindGrid grid;
  grid.ny = ny;
  grid.nz = nz;
  grid.nt = nt;
  grid.dy = dy;
  grid.dz = dz;
  grid.dt = dt;
  grid.hub_speed = hub_speed;
  grid.hub_height = hub_height;
  grid.bottom = bottom;
  grid.periodic = id == id_periodic;
  grid.description.resize(static_cast<std::size_t>(n_chars));
  in.read(grid.description.data(), n_chars);

  const std::size_t grid_values = 3 * static_cast<std::size_t>(ny) * nz;
  grid.velocity.resize(grid_values * nt);
  std::vector<std::int16_t> step(step_values);
  for (int it = 0; it < nt; ++it) {
    if (!in.read(reinterpret_cast<char*>(step.data()), static_cast<std::streamsize>(2 * step_values))) {
      throw meshes::IoError(fmt::format("{}: cannot read time step {} of the TurbSim wind file", name, it + 1));
    }
    // The file's plane into each point's series (WindGrid's layout).
    for (std::size_t i = 0; i < grid_values; ++i) {
      const int c = static_cast<int>(i % 3), point = static_cast<int>(i / 3);
      grid.at(it, point / ny, point % ny, c) =
          static_cast<float>((step[i] - static_cast<double>(scaling[2 * c + 1])) / scaling[2 * c]);
    }
  }
  return grid;
}

void write_bts(const std::filesystem::path& path, const WindGrid& grid) {
  // TurbSim's scaling: each component's range onto the whole int16 range, slope and offset as float32
  // (so that the reader undoes exactly the numbers the values were encoded with).
  float slope[3], offset[3];
  for (int c = 0; c < 3; ++c) {
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (std::size_t i = c; i < grid.velocity.size(); i += 3) {
      lo = std::min(lo, grid.velocity[i]);
      hi = std::max(hi, grid.velocity[i]);
    }
    slope[c] = hi > lo ? static_cast<float>((int_max - int_min) / (static_cast<double>(hi) - lo)) : 1.0f;
    offset[c] = static_cast<float>(int_min - static_cast<double>(slope[c]) * lo);
  }
  meshes::AtomicOutputs outputs;
  outputs.write(path, [&](std::ostream& out) {
    put<std::int16_t>(out, grid.periodic ? id_periodic : id_not_periodic);
    for (const int n : {grid.nz, grid.ny, 0, grid.nt}) put<std::int32_t>(out, n);
    for (const double r : {grid.dz, grid.dy, grid.dt, grid.hub_speed, grid.hub_height, grid.bottom}) {
      put<float>(out, static_cast<float>(r));
    }
    for (int c = 0; c < 3; ++c) {
      put<float>(out, slope[c]);
      put<float>(out, offset[c]);
    }
    put<std::int32_t>(out, static_cast<std::int32_t>(grid.description.size()));
    out.write(grid.description.data(), static_cast<std::streamsize>(grid.description.size()));
    // Plane by plane, as the file is (the grid holds each point's series).
    std::vector<std::int16_t> encoded(grid.velocity.size());
    const std::size_t points = static_cast<std::size_t>(grid.ny) * grid.nz;
    for (std::size_t i = 0; i < encoded.size(); ++i) {
      const int c = static_cast<int>(i % 3), it = static_cast<int>(i / 3 / points),
                point = static_cast<int>(i / 3 % points);
      const double v = static_cast<double>(slope[c]) * grid.at(it, point / grid.ny, point % grid.ny, c) + offset[c];
      encoded[i] = static_cast<std::int16_t>(std::lround(std::clamp(v, int_min, int_max)));
    }
    out.write(reinterpret_cast<const char*>(encoded.data()), static_cast<std::streamsize>(2 * encoded.size()));
  });
  outputs.commit();
}

}  // namespace tdsim
