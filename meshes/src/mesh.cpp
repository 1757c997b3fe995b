#include "meshes/mesh.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <tuple>

namespace meshes {

std::string SymmetryPlanes::name() const {
  if (xz && yz) return "xz+yz";
  if (xz) return "xz";
  if (yz) return "yz";
  return "none";
}

PanelGeometry PanelMesh::geometry(std::size_t panel) const {
  Eigen::Vector3d area_vector = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double triangle_area_sum = 0.0;
  for_each_triangle(panel, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d s = 0.5 * (b - a).cross(c - a);
    area_vector += s;
    triangle_area_sum += s.norm();
    moment += s.norm() * (a + b + c) / 3.0;
  });
  PanelGeometry g;
  g.area = area_vector.norm();
  g.normal = g.area > 0.0 ? Eigen::Vector3d(area_vector / g.area) : Eigen::Vector3d::Zero();
  g.centroid = triangle_area_sum > 0.0 ? Eigen::Vector3d(moment / triangle_area_sum) : vertex(panel, 0);
  return g;
}

void PanelMesh::for_each_triangle(
    std::size_t panel,
    const std::function<void(const Eigen::Vector3d&, const Eigen::Vector3d&, const Eigen::Vector3d&)>& visit) const {
  const auto& p = panels[panel];
  visit(vertices[p.vertex[0]], vertices[p.vertex[1]], vertices[p.vertex[2]]);
  if (!p.is_triangle()) visit(vertices[p.vertex[0]], vertices[p.vertex[2]], vertices[p.vertex[3]]);
}

void PanelMesh::append(const PanelMesh& other) {
  const int vertex_offset = static_cast<int>(vertices.size());
  const int component_offset = component_count();
  for (int axis : {0, 1}) {
    auto& map = mirror_components[std::size_t(axis)];
    if (map.empty() && other.mirror_components[std::size_t(axis)].empty()) continue;
    if (map.empty()) {
      for (int c = 0; c < component_offset; ++c) map.push_back(c);
    }
    for (int c = 0; c < other.component_count(); ++c) map.push_back(other.mirror_of(c, axis) + component_offset);
  }
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (auto p : other.panels) {
    for (int& v : p.vertex) {
      if (v >= 0) v += vertex_offset;
    }
    p.component += component_offset;
    panels.push_back(p);
  }
  component_names.insert(component_names.end(), other.component_names.begin(), other.component_names.end());
}

PanelMesh PanelMesh::select(const std::function<bool(std::size_t)>& keep) const {
  PanelMesh part;
  part.component_names = component_names;
  part.symmetry = symmetry;
  part.mirror_components = mirror_components;
  std::vector<int> renumber(vertices.size(), -1);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    if (!keep(i)) continue;
    Panel q = panels[i];
    for (int& v : q.vertex) {
      if (v < 0) continue;
      if (renumber[v] < 0) {
        renumber[v] = static_cast<int>(part.vertices.size());
        part.vertices.push_back(vertices[v]);
      }
      v = renumber[v];
    }
    part.panels.push_back(q);
  }
  return part;
}

PanelMesh PanelMesh::component(int index) const {
  PanelMesh part = select([&](std::size_t i) { return panels[i].component == index; });
  part.component_names = {component_names.at(index)};
  part.mirror_components = {};
  for (auto& p : part.panels) p.component = 0;
  return part;
}

PanelMesh PanelMesh::expanded() const {
  PanelMesh whole = *this;
  whole.symmetry = {};
  auto mirror = [&whole](int axis) {
    PanelMesh image = whole;
    for (auto& v : image.vertices) v[axis] = -v[axis];
    // A reflection reverses the orientation; reversing the vertex order restores the outward normal.
    for (auto& p : image.panels) {
      p.component = whole.mirror_of(p.component, axis);
      if (p.is_triangle()) {
        std::swap(p.vertex[1], p.vertex[2]);
      } else {
        std::swap(p.vertex[1], p.vertex[3]);
      }
    }
    const int vertex_offset = static_cast<int>(whole.vertices.size());
    whole.vertices.insert(whole.vertices.end(), image.vertices.begin(), image.vertices.end());
    for (auto p : image.panels) {
      for (int& v : p.vertex) {
        if (v >= 0) v += vertex_offset;
      }
      whole.panels.push_back(p);
    }
  };
  if (symmetry.yz) mirror(0);
  if (symmetry.xz) mirror(1);
  whole.weld();
  return whole;
}

void PanelMesh::weld(double tolerance) {
  std::map<std::tuple<long long, long long, long long>, int> index_of;
  std::vector<Eigen::Vector3d> merged;
  std::vector<int> renumber(vertices.size());
  const auto key = [tolerance](double x) { return static_cast<long long>(std::llround(x / tolerance)); };
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const auto& v = vertices[i];
    const auto k = std::make_tuple(key(v.x()), key(v.y()), key(v.z()));
    auto [it, inserted] = index_of.emplace(k, static_cast<int>(merged.size()));
    if (inserted) merged.push_back(v);
    renumber[i] = it->second;
  }
  std::vector<Panel> kept;
  for (auto p : panels) {
    for (int& v : p.vertex) {
      if (v >= 0) v = renumber[v];
    }
    // A quad with two equal consecutive corners is a triangle; fewer than 3 distinct corners: gone.
    std::vector<int> distinct;
    for (int c = 0; c < p.vertex_count(); ++c) {
      const int v = p.vertex[c];
      if (distinct.empty() || (distinct.back() != v && distinct.front() != v)) distinct.push_back(v);
    }
    if (distinct.size() < 3) continue;
    Panel q;
    q.component = p.component;
    for (std::size_t c = 0; c < distinct.size(); ++c) q.vertex[c] = distinct[c];
    kept.push_back(q);
  }
  vertices = std::move(merged);
  panels = std::move(kept);
}

void PanelMesh::translate(const Eigen::Vector3d& offset) {
  for (auto& v : vertices) v += offset;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> PanelMesh::bounds() const {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

}  // namespace meshes
