// shapefn: the generalized modes of the WEC joints as 3D vector shape functions at panel centroids,
// the kinematic map T, the substructure mass matrix and the joints' gravity stiffness.
#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "meshes/atomic_file.hpp"
#include "meshes/cli.hpp"
#include "meshes/error.hpp"
#include "meshes/files.hpp"
#include "meshes/json.hpp"
#include "meshes/mesh_io.hpp"
#include "shapefn/kinematics.hpp"
#include "shapefn/modes_file.hpp"
#include "shapefn/shape_functions.hpp"

namespace {

using namespace shapefn;

struct ModeAmplitude {
  int mode;
  double amplitude;
};

ModeAmplitude parse_mode_amplitude(const std::string& option, const std::string& text,
                                   const std::vector<GeneralizedMode>& modes) {
  const auto equals = text.find('=');
  double amplitude = 0.0;
  try {
    std::size_t used = 0;
    if (equals == std::string::npos) throw std::invalid_argument(text);
    amplitude = std::stod(text.substr(equals + 1), &used);
    if (used != text.size() - equals - 1) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    throw meshes::InputError(fmt::format("{} expects <mode>=<amplitude> (m or rad), got '{}'", option, text));
  }
  return {find_mode(modes, text.substr(0, equals)), amplitude};
}

void matrix_json(meshes::JsonWriter& json, const Eigen::MatrixXd& m) {
  json.begin_array();
  for (int i = 0; i < m.rows(); ++i) {
    std::vector<double> row(m.cols());
    for (int j = 0; j < m.cols(); ++j) row[j] = m(i, j);
    json.value(row);
  }
  json.end_array();
}

std::string matrix_text(const Eigen::MatrixXd& m) {
  std::string text;
  for (int i = 0; i < m.rows(); ++i) {
    text += "   ";
    for (int j = 0; j < m.cols(); ++j) text += fmt::format(" {:12.5g}", std::abs(m(i, j)) < 1e-6 ? 0.0 : m(i, j));
    text += "\n";
  }
  return text;
}

int run(const std::string& input, const std::string& mesh_path, const std::string& output, const std::string& vtk,
        bool json_output, const std::vector<std::string>& displace, const std::vector<std::string>& check) {
  const auto substructure = meshes::load_substructure(input);
  if (!meshes::path_exists(meshes::tags_path(mesh_path))) {
    throw meshes::InputError(fmt::format("mesh '{}' has no .tags sidecar ('{}'); 'meshes build' writes one", mesh_path,
                                         meshes::tags_path(mesh_path).string()));
  }
  const auto mesh = match_components(meshes::read_gdf(mesh_path), substructure, mesh_path);
  const auto modes = joint_modes(substructure);
  const auto whole = mesh.symmetry.any() ? mesh.expanded() : mesh;
  if (!displace.empty() && vtk.empty()) throw meshes::InputError("--displace writes VTK files: give --vtk <out.vtk>");

  std::vector<std::pair<ModeAmplitude, ClearanceResult>> clearances;
  for (const auto& text : check) {
    const auto request = parse_mode_amplitude("--check", text, modes);
    const auto result = check_clearance(substructure, modes, whole, request.mode, request.amplitude);
    if (result.touches) {
      throw meshes::GeometryError(fmt::format("mode '{}' at {:.4g} brings '{}' into contact with '{}' (within ±{:.4g})",
                                              modes[request.mode].name, result.at,
                                              substructure.components[modes[request.mode].component].name,
                                              substructure.components[0].name, request.amplitude));
    }
    clearances.push_back({request, result});
  }

  const ModesFile file = evaluate_modes(substructure, modes, mesh);
  const Eigen::MatrixXd mass = substructure_mass_matrix(substructure, modes);
  const Eigen::MatrixXd gravity = gravity_stiffness(substructure, modes);
  const auto [total_mass, cog] = mass_centre(substructure);

  meshes::AtomicOutputs outputs;
  outputs.write(output, [&](std::ostream& out) { write_modes(out, file); });
  auto vertex_shapes = [&](const meshes::PanelMesh& m) {
    std::vector<int> component(m.vertices.size(), 0);
    for (const auto& p : m.panels) {
      for (int c = 0; c < p.vertex_count(); ++c) component[p.vertex[c]] = p.component;
    }
    std::vector<meshes::PointVectors> fields;
    for (const auto& mode : modes) {
      meshes::PointVectors f{mode.name, {}};
      for (std::size_t v = 0; v < m.vertices.size(); ++v)
        f.values.push_back(mode_shape(mode, component[v], m.vertices[v]));
      fields.push_back(f);
    }
    return fields;
  };
  if (!vtk.empty()) {
    outputs.write(
        vtk, [&](std::ostream& out) { meshes::write_vtk(out, whole, substructure.name, {}, vertex_shapes(whole)); });
    for (const auto& text : displace) {
      const auto request = parse_mode_amplitude("--displace", text, modes);
      const auto moved = displaced_mesh(substructure, modes, whole, request.mode, request.amplitude);
      auto path = std::filesystem::path(vtk);
      path.replace_filename(path.stem().string() + "_" + modes[request.mode].name + path.extension().string());
      outputs.write(path, [&](std::ostream& out) {
        meshes::write_vtk(out, moved,
                          fmt::format("{} {} = {}", substructure.name, modes[request.mode].name, request.amplitude));
      });
    }
  }
  outputs.commit();

  if (json_output) {
    meshes::JsonWriter json;
    json.begin_object().key("modes").begin_array();
    for (const auto& m : modes) json.value(m.name);
    json.end_array().key("mode_details").begin_array();
    for (const auto& r : file.modes) {
      json.begin_object()
          .field("name", r.mode.name)
          .field("kind", r.mode.kind == ModeKind::Rotation ? "rotation" : "translation")
          .field("component", r.component_name)
          .field("point", r.mode.point)
          .field("axis", r.mode.axis)
          .field("symmetry_xz", to_string(r.xz))
          .field("symmetry_yz", to_string(r.yz))
          .end_object();
    }
    json.end_array().key("mass_matrix");
    matrix_json(json, mass);
    json.key("gravity_stiffness");
    matrix_json(json, gravity);
    json.key("T").begin_object();
    for (int c = 0; c < static_cast<int>(substructure.components.size()); ++c) {
      json.key(substructure.components[c].name);
      matrix_json(json, kinematic_map(substructure, modes, c));
    }
    json.end_object().field("total_mass", total_mass).field("cog", cog).key("clearance").begin_array();
    for (const auto& [request, result] : clearances) {
      json.begin_object()
          .field("mode", modes[request.mode].name)
          .field("amplitude", request.amplitude)
          .field("distance", result.distance)
          .field("at", result.at)
          .end_object();
    }
    json.end_array().end_object();
    fmt::print("{}\n", json.str());
    return 0;
  }
  fmt::print("{}: {} panels, 6 rigid + {} generalized modes\n", substructure.name, mesh.panel_count(), modes.size());
  for (const auto& r : file.modes) {
    fmt::print(
        "  {:<14} {:<11} of {:<10} point ({:.3f}, {:.3f}, {:.3f}) axis ({:.3f}, {:.3f}, {:.3f})  symmetry xz {} yz "
        "{}\n",
        r.mode.name, r.mode.kind == ModeKind::Rotation ? "rotation" : "translation", r.component_name, r.mode.point.x(),
        r.mode.point.y(), r.mode.point.z(), r.mode.axis.x(), r.mode.axis.y(), r.mode.axis.z(), to_string(r.xz),
        to_string(r.yz));
  }
  fmt::print("  total mass {:.6g} kg, centre of gravity ({:.4f}, {:.4f}, {:.4f}) m\n", total_mass, cog.x(), cog.y(),
             cog.z());
  fmt::print("  mass matrix about the reference point (kg, kg m, kg m^2):\n{}", matrix_text(mass));
  fmt::print("  gravity stiffness (N/m, N, N m/rad):\n{}", matrix_text(gravity));
  for (const auto& [request, result] : clearances) {
    fmt::print("  clearance of {} over ±{}: {:.4g} m (closest at {:.4g})\n", modes[request.mode].name,
               request.amplitude, result.distance, result.at);
  }
  fmt::print("wrote {}\n", output);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shapefn: generalized modes of the WEC joints as shape functions at panel centroids"};
  std::string input, mesh, output, vtk;
  bool json = false;
  std::vector<std::string> displace, check;
  app.add_option("substructure", input, "substructure YAML file")->required();
  app.add_option("--mesh", mesh, "panel mesh (.gdf with its .tags sidecar)")->required();
  app.add_option("-o,--output", output, "output .modes file")->required();
  app.add_option("--vtk", vtk, "VTK of the whole mesh with the mode shapes as point vectors");
  app.add_option("--displace", displace, "<mode>=<amplitude>: also write the mesh so displaced (beside --vtk)");
  app.add_option("--check", check, "<mode>=<amplitude>: fail if the WEC touches the platform within ±amplitude");
  app.add_flag("--json", json, "print modes, T, mass matrix and gravity stiffness as JSON");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return meshes::run_guarded("shapefn", [&] { return run(input, mesh, output, vtk, json, displace, check); });
}
