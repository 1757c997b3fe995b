// The bemgen case file (YAML): what to solve and where to write it. Paths are relative to the file.
//
//   substructure: substructure.yaml     # water, components, reference point
//   water: {depth: 320}                 # m or inf: replaces the substructure's water.depth
//   mesh: windwec.gdf                   # .tags beside it
//   modes: rigid                        # rigid | per-component-rigid | <file>.modes
//   frequencies: {omega: {start: 0.05, stop: 3.0, step: 0.05}}   # or {omega: [..]} or {period: [..]}
//   include_limits: true                # also ω = 0 and ω = ∞ (in finite depth ω = 0 as WAMIT: finite_depth_green.hpp)
//   headings_deg: [0, 30]
//   irregular_frequencies: lid          # lid (interior lid on the waterplane, lid.hpp) | none
//   reference_length: 1.0               # WAMIT ULEN, m
//   output: out/windwec                 # writes .1 .3 .hst .yaml
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bemgen/solver.hpp"
#include "meshes/mesh.hpp"
#include "meshes/substructure.hpp"

namespace bemgen {

struct Case {
  std::filesystem::path file;
  meshes::Substructure substructure;
  std::filesystem::path mesh_path;
  meshes::PanelMesh mesh;    ///< as stored (possibly reduced), components matched to the substructure
  std::string modes_source;  ///< rigid | per-component-rigid | the .modes path
  std::vector<Mode> modes;
  std::vector<double> omegas;  ///< rad/s, finite, in the order given
  bool include_limits = true;
  std::vector<double> headings_deg;
  bool interior_lid = false;  ///< irregular_frequencies: lid
  double reference_length = 1.0;
  std::filesystem::path output;  ///< prefix
};

/// Reads and validates a case file (with `key=value` overrides); InputError with file, line, key.
Case load_case(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});

}  // namespace bemgen
