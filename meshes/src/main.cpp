// meshes: the substructure's panel mesh for the BEM solver (build), and mesh file utilities.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>

#include "meshes/atomic_file.hpp"
#include "meshes/build.hpp"
#include "meshes/cli.hpp"
#include "meshes/error.hpp"
#include "meshes/mesh_io.hpp"

namespace {

using namespace meshes;

int build(const std::string& input, const std::string& output, const std::string& vtk, bool json) {
  const auto start = std::chrono::steady_clock::now();
  const Substructure substructure = load_substructure(input);
  const BuiltMesh built = build_mesh(substructure);
  for (const auto& warning : built.warnings) fmt::print(stderr, "meshes: warning: {}\n", warning);
  AtomicOutputs outputs;
  const GdfHeader header{1.0, substructure.water.gravity};
  const auto title = fmt::format("{} -- meshes {} (global frame, m)", substructure.name, "0.1.0");
  write_mesh(outputs, output, built.stored, title, header);
  if (!vtk.empty()) write_mesh(outputs, vtk, built.whole, title);
  outputs.commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (json) {
    fmt::print("{}\n", summary_json(built.summary));
  } else {
    fmt::print("{}", summary_text(built.summary, substructure.name));
    for (const auto& note : built.summary_notes) fmt::print("{}\n", note);
    fmt::print("wrote {} and {} in {:.2f} s\n", output, tags_path(output).string(), seconds);
  }
  return 0;
}

int info(const std::string& input, bool json) {
  const PanelMesh mesh = read_mesh(input);
  const MeshSummary summary = summarize(mesh, Eigen::Vector3d::Zero());
  fmt::print("{}", json ? summary_json(summary) + "\n" : summary_text(summary, input));
  return 0;
}

int convert(const std::string& input, const std::string& output) {
  const PanelMesh mesh = read_mesh(input);
  AtomicOutputs outputs;
  write_mesh(outputs, output, mesh, fmt::format("converted from {} by meshes", input));
  outputs.commit();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"meshes: panel meshes of floating substructures (platform + WECs) for the BEM solver"};
  app.require_subcommand(1);
  std::string input, output, vtk;
  bool json = false;

  auto* build_cmd = app.add_subcommand("build", "mesh the wetted surface of a substructure file");
  build_cmd->add_option("substructure", input, "substructure YAML file")->required();
  build_cmd->add_option("-o,--output", output, "output mesh (.gdf; a .tags sidecar is written beside it)")->required();
  build_cmd->add_option("--vtk", vtk, "also write the whole mesh as VTK for ParaView");
  build_cmd->add_flag("--json", json, "print the summary as JSON");

  auto* info_cmd = app.add_subcommand("info", "print the hydrostatic summary of a mesh file");
  info_cmd->add_option("mesh", input, "mesh file (.gdf or any format assimp reads)")->required();
  info_cmd->add_flag("--json", json, "print the summary as JSON");

  auto* convert_cmd = app.add_subcommand("convert", "convert a mesh file (to .gdf, .vtk, .stl or .obj)");
  convert_cmd->add_option("input", input, "input mesh")->required();
  convert_cmd->add_option("output", output, "output mesh")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return meshes::run_guarded("meshes", [&] {
    if (*build_cmd) return build(input, output, vtk, json);
    if (*info_cmd) return info(input, json);
    return convert(input, output);
  });
}
