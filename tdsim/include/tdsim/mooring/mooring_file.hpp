// The MAP++ and MoorDyn (v1 and v2) input files a model file's `mooring: {file: …}` may name, read
// into a MooringSystem (tdsim/src/mooring/README.md §4; the field mapping in tdsim/README.md,
// *Mooring files*). The format is told from the section names and the table widths; water depth,
// density and gravity are the model's, never the file's. SI units: m, kg, N, s; angles in degrees.
#pragma once

#include <filesystem>

#include "tdsim/mooring/mooring_system.hpp"

namespace tdsim {

/// The system `file` describes, MAP++'s `repeat` applied and validated against `depth` (m, > 0 or
/// ∞; MAP++'s `depth` in a Z column is −depth). InputError naming the file and the line unless it is
/// a MAP++ or MoorDyn file of line types, points and lines that tdsim can model; IoError when it
/// cannot be read.
MooringSystem read_mooring_file(const std::filesystem::path& file, double depth);

}  // namespace tdsim
