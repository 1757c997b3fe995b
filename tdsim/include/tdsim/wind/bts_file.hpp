// TurbSim's binary full-field file (.bts; the layout in tdsim/src/wind/README.md, *The .bts file*):
// a 70-byte little-endian header, a description, then every time step's grid as int16 velocities
// (int16 − offset) / slope per component, and the optional tower points after each step's grid (read
// past, never written). Units: m, s, m/s.
#pragma once

#include <filesystem>

#include "tdsim/wind/wind_field.hpp"

namespace tdsim {

/// The grid of a .bts file (its tower points skipped). InputError naming the file for a file that is
/// not one (an unknown format ID, sizes or spacings out of range, a length other than the header
/// describes); IoError when it cannot be read.
WindGrid read_bts(const std::filesystem::path& path);

/// Writes `grid` as a .bts file (ID 8 when periodic, else 7; no tower points), scaled per component
/// as TurbSim does (its minimum to −32768, its maximum to 32767): every velocity comes back within
/// half a quantisation step, (max − min) / 131070, of its float value. Atomic; IoError when it
/// cannot be written.
void write_bts(const std::filesystem::path& path, const WindGrid& grid);

}  // namespace tdsim
