#include "shapefn/shape_functions.hpp"

#include <fmt/format.h>

#include <limits>

#include "meshes/embree_queries.hpp"
#include "meshes/error.hpp"

namespace shapefn {

meshes::PanelMesh match_components(const meshes::PanelMesh& mesh, const meshes::Substructure& s,
                                   const std::string& mesh_name) {
  std::vector<int> index_of(mesh.component_names.size());
  for (std::size_t k = 0; k < mesh.component_names.size(); ++k) {
    index_of[k] = s.find(mesh.component_names[k]);
    if (index_of[k] < 0) {
      throw meshes::InputError(
          fmt::format("mesh '{}': component '{}' (from its .tags) is not in the substructure file '{}'", mesh_name,
                      mesh.component_names[k], s.file.string()));
    }
  }
  meshes::PanelMesh matched = mesh;
  matched.component_names.clear();
  for (const auto& c : s.components) matched.component_names.push_back(c.name);
  for (int axis : {0, 1}) {
    auto& map = matched.mirror_components[std::size_t(axis)];
    if (map.empty()) continue;
    std::vector<int> renumbered(s.components.size());
    for (std::size_t c = 0; c < s.components.size(); ++c) renumbered[c] = int(c);
    for (std::size_t k = 0; k < map.size(); ++k) renumbered[std::size_t(index_of[k])] = index_of[std::size_t(map[k])];
    map = std::move(renumbered);
  }
  std::vector<int> panels(s.components.size(), 0);
  for (auto& p : matched.panels) {
    p.component = index_of[p.component];
    ++panels[p.component];
  }
  for (std::size_t c = 0; c < s.components.size(); ++c) {
    if (panels[c] == 0) {
      throw meshes::InputError(fmt::format("{}: component '{}' has no wetted panels in mesh '{}'",
                                           s.components[c].where, s.components[c].name, mesh_name));
    }
  }
  return matched;
}

ModeSymmetry classify_symmetry(const GeneralizedMode& mode, const meshes::PanelMesh& whole, int axis) {
  return classify_field([&mode](int component, const Eigen::Vector3d& x) { return mode_shape(mode, component, x); },
                        whole, axis);
}

ModeSymmetry classify_field(const DisplacementField& field, const meshes::PanelMesh& whole, int axis) {
  const auto reflect = [axis](Eigen::Vector3d v) {
    v[axis] = -v[axis];
    return v;
  };
  std::vector<Eigen::Vector3d> centroids;
  for (std::size_t i = 0; i < whole.panel_count(); ++i) centroids.push_back(whole.geometry(i).centroid);
  // The component each component maps onto: the component of the panel nearest its first panel's image.
  std::vector<int> image_of(whole.component_count(), -1);
  for (std::size_t i = 0; i < whole.panel_count(); ++i) {
    const int c = whole.panels[i].component;
    if (image_of[c] >= 0) continue;
    const Eigen::Vector3d target = reflect(centroids[i]);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < centroids.size(); ++k) {
      const double d = (centroids[k] - target).squaredNorm();
      if (d < best) {
        best = d;
        image_of[c] = whole.panels[k].component;
      }
    }
  }
  bool symmetric = true, antisymmetric = true;
  for (std::size_t i = 0; i < whole.panel_count(); ++i) {
    const int c = whole.panels[i].component;
    const Eigen::Vector3d x = centroids[i];
    const Eigen::Vector3d mirrored_shape = reflect(field(c, x));
    const Eigen::Vector3d shape_at_image = field(image_of[c], reflect(x));
    const double tolerance = 1e-9 * (1.0 + x.norm()) * (1.0 + mirrored_shape.norm());
    symmetric &= (shape_at_image - mirrored_shape).norm() <= tolerance;
    antisymmetric &= (shape_at_image + mirrored_shape).norm() <= tolerance;
  }
  if (symmetric) return ModeSymmetry::Symmetric;
  if (antisymmetric) return ModeSymmetry::Antisymmetric;
  return ModeSymmetry::Breaks;
}

ModesFile evaluate_modes(const meshes::Substructure& s, const std::vector<GeneralizedMode>& modes,
                         const meshes::PanelMesh& mesh) {
  ModesFile file;
  const meshes::PanelMesh whole = mesh.symmetry.any() ? mesh.expanded() : mesh;
  for (const auto& m : modes) {
    ModeRecord r{m, s.components[m.component].name};
    if (mesh.symmetry.xz) r.xz = classify_symmetry(m, whole, 1);
    if (mesh.symmetry.yz) r.yz = classify_symmetry(m, whole, 0);
    file.modes.push_back(r);
  }
  for (std::size_t i = 0; i < mesh.panel_count(); ++i) {
    const Eigen::Vector3d x = mesh.geometry(i).centroid;
    file.centroids.push_back(x);
    std::vector<Eigen::Vector3d> shapes;
    for (const auto& m : modes) shapes.push_back(mode_shape(m, mesh.panels[i].component, x));
    file.shapes.push_back(shapes);
  }
  return file;
}

meshes::PanelMesh displaced_mesh(const meshes::Substructure& s, const std::vector<GeneralizedMode>& modes,
                                 const meshes::PanelMesh& whole, int mode, double amplitude) {
  meshes::PanelMesh moved = whole;
  const int component = modes.at(mode).component;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6 + modes.size());
  q[6 + mode] = amplitude;
  std::vector<bool> on_component(whole.vertices.size(), false);
  for (const auto& p : whole.panels) {
    for (int c = 0; c < p.vertex_count(); ++c)
      on_component[p.vertex[c]] = on_component[p.vertex[c]] || p.component == component;
  }
  for (std::size_t v = 0; v < moved.vertices.size(); ++v) {
    if (on_component[v]) moved.vertices[v] = moved_point(s, modes, component, q, whole.vertices[v]);
  }
  return moved;
}

ClearanceResult check_clearance(const meshes::Substructure& s, const std::vector<GeneralizedMode>& modes,
                                const meshes::PanelMesh& whole, int mode, double amplitude, int steps) {
  const meshes::PanelMesh platform = whole.component(0);
  const meshes::SurfaceQueries platform_surface(platform);
  ClearanceResult result{std::numeric_limits<double>::infinity(), 0.0, false};
  const int component = modes.at(mode).component;
  for (int k = 0; k <= steps; ++k) {
    const double a = -amplitude + 2.0 * amplitude * k / steps;
    const meshes::PanelMesh wec = displaced_mesh(s, modes, whole, mode, a).component(component);
    const meshes::SurfaceQueries wec_surface(wec);
    auto record = [&](double d) {
      if (d < result.distance) result = {d, a, result.touches};
    };
    for (const auto& v : wec.vertices) record(platform_surface.distance(v, result.distance));
    for (const auto& v : platform.vertices) record(wec_surface.distance(v, result.distance));
    for (const auto& p : wec.panels) {
      for (int c = 0; c < p.vertex_count(); ++c) {
        const auto& from = wec.vertices[p.vertex[c]];
        const auto& to = wec.vertices[p.vertex[(c + 1) % p.vertex_count()]];
        if (platform_surface.segment_hits(from, to)) {
          result = {0.0, a, true};
          return result;
        }
      }
    }
  }
  result.touches = result.distance < 1e-3;
  return result;
}

int find_mode(const std::vector<GeneralizedMode>& modes, const std::string& name) {
  std::string names;
  for (std::size_t j = 0; j < modes.size(); ++j) {
    if (modes[j].name == name) return static_cast<int>(j);
    names += (names.empty() ? "" : ", ") + modes[j].name;
  }
  throw meshes::InputError(fmt::format("unknown mode '{}' (the modes are: {})", name, names.empty() ? "none" : names));
}

}  // namespace shapefn
