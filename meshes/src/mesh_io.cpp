#include "meshes/mesh_io.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <Eigen/Geometry>
#include <fstream>
#include <sstream>

#include "meshes/cad.hpp"
#include "meshes/error.hpp"
#include "meshes/files.hpp"

namespace meshes {

namespace {

// Whitespace-separated tokens of a text file, each with its line number.
class TokenReader {
 public:
  explicit TokenReader(const std::filesystem::path& path) : path_(path) {
    std::ifstream in(path);
    if (!in) throw IoError(fmt::format("cannot open '{}'", path.string()));
    std::string line;
    while (std::getline(in, line)) lines_.push_back(line);
  }
  std::size_t line_count() const { return lines_.size(); }
  const std::string& line(std::size_t i) const { return lines_.at(i); }
  /// The numbers at the start of line `i` (0-based); fails unless there are at least `count`.
  std::vector<double> numbers_on_line(std::size_t i, std::size_t count, const std::string& expected) const {
    if (i >= lines_.size()) fail(i, fmt::format("expected {}, found the end of the file", expected));
    std::istringstream in(lines_[i]);
    std::vector<double> numbers;
    double x;
    while (numbers.size() < count && in >> x) numbers.push_back(x);
    if (numbers.size() < count) fail(i, fmt::format("expected {}, found '{}'", expected, lines_[i]));
    return numbers;
  }
  /// All numbers from line `first` on, with the line each one came from.
  void numbers_from(std::size_t first, std::vector<double>& values, std::vector<std::size_t>& lines) const {
    for (std::size_t i = first; i < lines_.size(); ++i) {
      std::istringstream in(lines_[i]);
      std::string token;
      while (in >> token) {
        try {
          std::size_t used = 0;
          values.push_back(std::stod(token, &used));
          if (used != token.size()) throw std::invalid_argument(token);
        } catch (const std::exception&) {
          fail(i, fmt::format("expected a number, found '{}'", token));
        }
        lines.push_back(i);
      }
    }
  }
  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw InputError(fmt::format("{}:{}: {}", path_.string(), line + 1, what));
  }

 private:
  std::filesystem::path path_;
  std::vector<std::string> lines_;
};

void read_tags(const std::filesystem::path& path, PanelMesh& mesh) {
  TokenReader reader(path);
  std::size_t line = 0;
  auto next_line = [&]() -> std::string {
    while (line < reader.line_count()) {
      const auto& text = reader.line(line++);
      if (text.find_first_not_of(" \t\r") == std::string::npos || text[text.find_first_not_of(" \t")] == '#') continue;
      return text;
    }
    reader.fail(line, "unexpected end of file");
  };
  auto counted = [&](const std::string& word, const std::string& text) {
    std::istringstream in(text);
    std::string key;
    long count = -1;
    if (!(in >> key >> count) || key != word || count < 0) {
      reader.fail(line - 1, fmt::format("expected '{} <count>'", word));
    }
    return static_cast<std::size_t>(count);
  };
  const auto components = counted("components", next_line());
  std::vector<std::string> names;
  for (std::size_t i = 0; i < components; ++i) {
    std::istringstream in(next_line());
    std::string name;
    in >> name;
    names.push_back(name);
  }
  // Optional: "mirror yz|xz" and each component's mirror image under that plane (1-based).
  std::string text = next_line();
  for (; text.rfind("mirror", 0) == 0; text = next_line()) {
    std::istringstream in(text);
    std::string word, plane;
    in >> word >> plane;
    if (plane != "yz" && plane != "xz") reader.fail(line - 1, "expected 'mirror yz' or 'mirror xz'");
    auto& map = mesh.mirror_components[plane == "yz" ? 0 : 1];
    map.clear();
    for (int index = 0; in >> index;) {
      if (index < 1 || index > static_cast<int>(components)) {
        reader.fail(line - 1, fmt::format("mirror component {} is outside 1..{}", index, components));
      }
      map.push_back(index - 1);
    }
    if (!in.eof() || map.size() != components) {
      reader.fail(line - 1, fmt::format("expected 'mirror {}' and {} component indices", plane, components));
    }
    for (std::size_t c = 0; c < components; ++c) {
      if (map[std::size_t(map[c])] != int(c)) {
        reader.fail(line - 1, fmt::format("mirror {}: component {} mirrors onto {}, which does not mirror back onto it",
                                          plane, c + 1, map[c] + 1));
      }
    }
  }
  const auto panels = counted("panels", text);
  if (panels != mesh.panel_count()) {
    reader.fail(line - 1, fmt::format("names {} panels but the mesh has {}", panels, mesh.panel_count()));
  }
  for (std::size_t i = 0; i < panels; ++i) {
    const auto text = next_line();
    int index = 0;
    try {
      index = std::stoi(text);
    } catch (const std::exception&) {
      reader.fail(line - 1, fmt::format("expected a component index, found '{}'", text));
    }
    if (index < 1 || index > static_cast<int>(components)) {
      reader.fail(line - 1, fmt::format("component index {} is outside 1..{}", index, components));
    }
    mesh.panels[i].component = index - 1;
  }
  mesh.component_names = names;
}

std::vector<std::array<Eigen::Vector3d, 3>> triangles_of(const PanelMesh& mesh) {
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
  for (std::size_t i = 0; i < mesh.panel_count(); ++i) {
    mesh.for_each_triangle(i, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
      triangles.push_back({a, b, c});
    });
  }
  return triangles;
}

}  // namespace

std::filesystem::path tags_path(const std::filesystem::path& mesh_path) {
  auto p = mesh_path;
  return p.replace_extension(".tags");
}

void write_gdf(std::ostream& out, const PanelMesh& mesh, const std::string& title, const GdfHeader& header) {
  fmt::print(out, "{}\n", title);
  fmt::print(out, " {:.6f} {:.6f}   ULEN GRAV\n", header.ulen, header.gravity);
  fmt::print(out, " {} {}   ISX ISY\n", mesh.symmetry.yz ? 1 : 0, mesh.symmetry.xz ? 1 : 0);
  fmt::print(out, " {}\n", mesh.panel_count());
  for (std::size_t i = 0; i < mesh.panel_count(); ++i) {
    const auto& p = mesh.panels[i];
    for (int c = 0; c < 4; ++c) {
      // WAMIT reads a triangle as a quad whose last vertex repeats the first.
      const auto& v = mesh.vertices[p.vertex[p.is_triangle() && c == 3 ? 0 : c]];
      fmt::print(out, " {:16.9e} {:16.9e} {:16.9e}\n", v.x(), v.y(), v.z());
    }
  }
}

void write_tags(std::ostream& out, const PanelMesh& mesh) {
  fmt::print(out, "# meshes tags v1: the component of every panel of the mesh beside this file\n");
  fmt::print(out, "components {}\n", mesh.component_count());
  for (const auto& name : mesh.component_names) fmt::print(out, "{}\n", name);
  for (int axis : {0, 1}) {
    if (mesh.mirror_components[std::size_t(axis)].empty()) continue;
    fmt::print(out, "mirror {}", axis == 0 ? "yz" : "xz");
    for (int c : mesh.mirror_components[std::size_t(axis)]) fmt::print(out, " {}", c + 1);
    fmt::print(out, "\n");
  }
  fmt::print(out, "panels {}\n", mesh.panel_count());
  for (const auto& p : mesh.panels) fmt::print(out, "{}\n", p.component + 1);
}

PanelMesh read_gdf(const std::filesystem::path& path, GdfHeader* header) {
  TokenReader reader(path);
  const auto ulen_grav = reader.numbers_on_line(1, 2, "'ULEN GRAV'");
  const auto isx_isy = reader.numbers_on_line(2, 2, "'ISX ISY'");
  const auto npan = reader.numbers_on_line(3, 1, "the panel count NPAN");
  if (npan[0] < 1 || npan[0] != std::floor(npan[0])) reader.fail(3, "NPAN must be a positive integer");
  for (int k = 0; k < 2; ++k) {
    if (isx_isy[k] != 0.0 && isx_isy[k] != 1.0) reader.fail(2, "ISX and ISY must be 0 or 1");
  }
  std::vector<double> values;
  std::vector<std::size_t> lines;
  reader.numbers_from(4, values, lines);
  // Compared as doubles: an absurd NPAN is refused before it becomes a count.
  if (static_cast<double>(values.size()) < 12.0 * npan[0]) {
    reader.fail(reader.line_count() - 1, fmt::format("NPAN = {:g} needs {:g} coordinates, the file has {}", npan[0],
                                                     12.0 * npan[0], values.size()));
  }
  const auto panels = static_cast<std::size_t>(npan[0]);
  PanelMesh mesh;
  mesh.component_names = {path.stem().string()};
  mesh.symmetry.yz = isx_isy[0] == 1.0;
  mesh.symmetry.xz = isx_isy[1] == 1.0;
  for (std::size_t i = 0; i < panels; ++i) {
    Panel p;
    for (int c = 0; c < 4; ++c) {
      const std::size_t k = 12 * i + 3 * c;
      p.vertex[c] = static_cast<int>(mesh.vertices.size());
      mesh.vertices.emplace_back(values[k], values[k + 1], values[k + 2]);
    }
    mesh.panels.push_back(p);
  }
  // Shared corners are written once per panel; weld them (1 µm) and detect triangles.
  mesh.weld(1e-6);
  if (mesh.panel_count() != panels) {
    reader.fail(
        4, fmt::format("{} of its {} panels have fewer than 3 distinct vertices", panels - mesh.panel_count(), panels));
  }
  if (header) *header = {ulen_grav[0], ulen_grav[1]};
  if (meshes::path_exists(tags_path(path))) read_tags(tags_path(path), mesh);
  return mesh;
}

void write_vtk(std::ostream& out, const PanelMesh& mesh, const std::string& title,
               const std::vector<CellScalars>& cell_scalars, const std::vector<PointVectors>& point_vectors) {
  fmt::print(out, "# vtk DataFile Version 3.0\n{}\nASCII\nDATASET POLYDATA\n", title);
  fmt::print(out, "POINTS {} double\n", mesh.vertices.size());
  for (const auto& v : mesh.vertices) fmt::print(out, "{:.9g} {:.9g} {:.9g}\n", v.x(), v.y(), v.z());
  std::size_t size = 0;
  for (const auto& p : mesh.panels) size += 1 + p.vertex_count();
  fmt::print(out, "POLYGONS {} {}\n", mesh.panel_count(), size);
  for (const auto& p : mesh.panels) {
    fmt::print(out, "{}", p.vertex_count());
    for (int c = 0; c < p.vertex_count(); ++c) fmt::print(out, " {}", p.vertex[c]);
    fmt::print(out, "\n");
  }
  fmt::print(out, "CELL_DATA {}\nSCALARS component int 1\nLOOKUP_TABLE default\n", mesh.panel_count());
  for (const auto& p : mesh.panels) fmt::print(out, "{}\n", p.component + 1);
  fmt::print(out, "NORMALS normal double\n");
  for (std::size_t i = 0; i < mesh.panel_count(); ++i) {
    const auto n = mesh.geometry(i).normal;
    fmt::print(out, "{:.9g} {:.9g} {:.9g}\n", n.x(), n.y(), n.z());
  }
  for (const auto& field : cell_scalars) {
    fmt::print(out, "SCALARS {} double 1\nLOOKUP_TABLE default\n", field.name);
    for (double v : field.values) fmt::print(out, "{:.9g}\n", v);
  }
  if (!point_vectors.empty()) {
    fmt::print(out, "POINT_DATA {}\n", mesh.vertices.size());
    for (const auto& field : point_vectors) {
      fmt::print(out, "VECTORS {} double\n", field.name);
      for (const auto& v : field.values) fmt::print(out, "{:.9g} {:.9g} {:.9g}\n", v.x(), v.y(), v.z());
    }
  }
}

void write_stl(std::ostream& out, const PanelMesh& mesh, const std::string& title) {
  fmt::print(out, "solid {}\n", title);
  for (const auto& t : triangles_of(mesh)) {
    const Eigen::Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
    fmt::print(out, "facet normal {:.9g} {:.9g} {:.9g}\n outer loop\n", n.x(), n.y(), n.z());
    for (const auto& v : t) fmt::print(out, "  vertex {:.9g} {:.9g} {:.9g}\n", v.x(), v.y(), v.z());
    fmt::print(out, " endloop\nendfacet\n");
  }
  fmt::print(out, "endsolid {}\n", title);
}

void write_obj(std::ostream& out, const PanelMesh& mesh, const std::string& title) {
  fmt::print(out, "# {}\n", title);
  for (const auto& v : mesh.vertices) fmt::print(out, "v {:.9g} {:.9g} {:.9g}\n", v.x(), v.y(), v.z());
  for (const auto& p : mesh.panels) {
    fmt::print(out, "f");
    for (int c = 0; c < p.vertex_count(); ++c) fmt::print(out, " {}", p.vertex[c] + 1);
    fmt::print(out, "\n");
  }
}

PanelMesh read_mesh(const std::filesystem::path& path) {
  if (!meshes::is_file(path)) throw IoError(fmt::format("cannot open '{}'", path.string()));
  if (extension_of(path) == ".gdf") return read_gdf(path);
  const auto soup = import_triangles(path);
  PanelMesh mesh;
  mesh.component_names = {path.stem().string()};
  mesh.vertices = soup.points;
  for (const auto& t : soup.triangles) mesh.panels.push_back({{t[0], t[1], t[2], -1}, 0});
  return mesh;
}

void write_mesh(AtomicOutputs& outputs, const std::filesystem::path& path, const PanelMesh& mesh,
                const std::string& title, const GdfHeader& header) {
  const auto ext = extension_of(path);
  // Only .gdf carries symmetry flags: every other format gets the whole body.
  const PanelMesh whole = ext != ".gdf" && mesh.symmetry.any() ? mesh.expanded() : PanelMesh{};
  const PanelMesh& shown = ext != ".gdf" && mesh.symmetry.any() ? whole : mesh;
  if (ext == ".gdf") {
    outputs.write(path, [&](std::ostream& out) { write_gdf(out, mesh, title, header); });
    outputs.write(tags_path(path), [&](std::ostream& out) { write_tags(out, mesh); });
  } else if (ext == ".vtk") {
    outputs.write(path, [&](std::ostream& out) { write_vtk(out, shown, title); });
  } else if (ext == ".stl") {
    outputs.write(path, [&](std::ostream& out) { write_stl(out, shown, title); });
  } else if (ext == ".obj") {
    outputs.write(path, [&](std::ostream& out) { write_obj(out, shown, title); });
  } else {
    throw InputError(fmt::format("cannot write '{}': unknown mesh format '{}' (expected .gdf, .vtk, .stl or .obj)",
                                 path.string(), ext));
  }
}

}  // namespace meshes
