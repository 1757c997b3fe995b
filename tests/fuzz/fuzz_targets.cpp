// The readers' fuzz targets (fuzz_targets.hpp).
#include "fuzz_targets.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "bemgen/case.hpp"
#include "bemgen/format/sidecar.hpp"
#include "meshes/cad.hpp"
#include "meshes/error.hpp"
#include "meshes/mesh_io.hpp"
#include "meshes/substructure.hpp"
#include "shapefn/modes_file.hpp"
#include "tdsim/aero/aerodyn_files.hpp"
#include "tdsim/batch/study.hpp"
#include "tdsim/hydro_database.hpp"
#include "tdsim/model_config.hpp"
#include "tdsim/mooring/mooring_file.hpp"
#include "tdsim/turbine/turbine_definition.hpp"
#include "tdsim/waves.hpp"
#include "tdsim/wind/bts_file.hpp"

namespace fuzz {

namespace {

std::filesystem::path scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("howiwaes-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

const std::filesystem::path source = SOURCE_DIR;

/// The files a reader needs beside the fuzzed one, copied from the project once (source, name): no
/// readers write them, and a copy per input would meet libFuzzer's end-of-run signal in the middle
/// of a system call (EINTR), a finding of the harness, not of a reader.
void beside(const std::filesystem::path& file, const std::vector<std::pair<std::string, std::string>>& files) {
  for (const auto& [from, name] : files) {
    if (!std::filesystem::exists(file.parent_path() / name))
      std::filesystem::copy_file(source / from, file.parent_path() / name);
  }
}

/// A WAMIT database of the fuzzed file (<target>.1, .3 or .hst) and the other two of
/// tests/fuzz/database/small (two bodies, two periods and the infinite frequency, cut from the
/// two-body example's) under the same name.
void wamit_with(const std::filesystem::path& file, const char* fuzzed) {
  auto prefix = file;
  prefix.replace_extension();
  for (const std::string extension : {".1", ".3", ".hst"}) {
    if (extension != fuzzed)
      beside(file, {{"tests/fuzz/database/small" + extension, prefix.filename().string() + extension}});
  }
  (void)tdsim::read_wamit(prefix, meshes::Water{.depth = 320.0});
}

/// The model file beside the cylinder's substructure file, which it may name.
void model_file(const std::filesystem::path& file) {
  beside(file, {{"examples/cylinder/substructure.yaml", "substructure.yaml"}});
  (void)tdsim::load_model_config(file);
}

/// The .tags of the corpus's .gdf (the mesh it tags, the same name beside it).
void tags_file(const std::filesystem::path& file) {
  auto mesh = file;
  mesh.replace_extension(".gdf");
  beside(file, {{"tests/fuzz/corpus/gdf/seed.gdf", mesh.filename().string()}});
  (void)meshes::read_gdf(mesh);
}

/// A bemgen case beside the cylinder's substructure and a coarse mesh of it (tests/fuzz/database).
void bemgen_case(const std::filesystem::path& file) {
  beside(file, {{"examples/cylinder/substructure.yaml", "substructure.yaml"},
                {"tests/fuzz/database/cylinder.gdf", "mesh.gdf"},
                {"tests/fuzz/database/cylinder.tags", "mesh.tags"}});
  (void)bemgen::load_case(file);
}

}  // namespace

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"gdf", ".gdf", [](const std::filesystem::path& f) { (void)meshes::read_gdf(f); }},
      {"modes", ".modes", [](const std::filesystem::path& f) { (void)shapefn::read_modes(f); }},
      {"wamit_1", ".1", [](const std::filesystem::path& f) { wamit_with(f, ".1"); }},
      {"wamit_3", ".3", [](const std::filesystem::path& f) { wamit_with(f, ".3"); }},
      {"wamit_hst", ".hst", [](const std::filesystem::path& f) { wamit_with(f, ".hst"); }},
      {"bts", ".bts", [](const std::filesystem::path& f) { (void)tdsim::read_bts(f); }},
      {"mooring_file", ".dat", [](const std::filesystem::path& f) { (void)tdsim::read_mooring_file(f, 320.0); }},
      {"aerodyn_blade", ".dat", [](const std::filesystem::path& f) { (void)tdsim::aero::read_aerodyn_blade(f, 61.5); }},
      {"aerodyn_airfoil", ".dat", [](const std::filesystem::path& f) { (void)tdsim::aero::read_aerodyn_airfoil(f); }},
      {"turbine_file", ".yaml", [](const std::filesystem::path& f) { (void)tdsim::read_turbine_file(f); }},
      {"model_file", ".yaml", model_file},
      {"study_file", ".yaml", [](const std::filesystem::path& f) { (void)tdsim::batch::load_study(f); }},
      {"tags", ".tags", tags_file},
      {"sidecar", ".yaml", [](const std::filesystem::path& f) { (void)bemgen::format::read_sidecar(f); }},
      {"elevation", ".txt", [](const std::filesystem::path& f) { (void)tdsim::read_elevation(f); }},
      {"substructure", ".yaml", [](const std::filesystem::path& f) { (void)meshes::load_substructure(f); }},
      {"bemgen_case", ".yaml", bemgen_case},
      {"stl", ".stl", [](const std::filesystem::path& f) { (void)meshes::import_triangles(f); }},
      {"obj", ".obj", [](const std::filesystem::path& f) { (void)meshes::import_triangles(f); }},
  };
  return all;
}

const Target& target(const std::string& name) {
  for (const auto& t : targets()) {
    if (t.name == name) return t;
  }
  throw std::invalid_argument("no fuzz target '" + name + "'");
}

bool run(const Target& target, const std::uint8_t* data, std::size_t size, std::string* refusal) {
  // Not the name of a file another target's reader needs beside it (substructure.yaml, mesh.tags).
  const auto file = scratch() / ("fuzzed-" + target.name + target.extension);
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    target.read(file);
    return true;
  } catch (const meshes::Error& e) {  // the answer to bad input
    if (refusal) *refusal = e.what();
    return false;
  }
}

}  // namespace fuzz
