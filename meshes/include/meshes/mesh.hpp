// Panel mesh of the wetted surface: flat constant-strength panels (triangles and quadrilaterals).
// Units: metres. Frame: global, origin on the mean water level, z up (meshes/README.md, *Coordinates and units*).
// Normals point out of the body, into the water: vertices run counterclockwise seen from the water,
// as in WAMIT's .gdf files.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

namespace meshes {

/// The symmetry planes a stored mesh is reduced by (WAMIT: ISY = xz-plane y = 0, ISX = yz-plane x = 0).
struct SymmetryPlanes {
  bool xz = false;  ///< y -> -y; WAMIT ISY = 1
  bool yz = false;  ///< x -> -x; WAMIT ISX = 1
  int count() const { return (xz ? 2 : 1) * (yz ? 2 : 1); }
  bool any() const { return xz || yz; }
  std::string name() const;
};

struct Panel {
  std::array<int, 4> vertex{-1, -1, -1, -1};  ///< vertex[3] < 0 for a triangle
  int component = 0;
  bool is_triangle() const { return vertex[3] < 0; }
  int vertex_count() const { return is_triangle() ? 3 : 4; }
};

struct PanelGeometry {
  Eigen::Vector3d centroid;
  Eigen::Vector3d normal;  ///< unit, out of the body into the water
  double area = 0.0;
};

class PanelMesh {
 public:
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Panel> panels;
  std::vector<std::string> component_names;
  SymmetryPlanes symmetry;  ///< planes the stored panels are reduced by; none for a whole mesh
  /// Per plane (index 0: yz, x → −x; 1: xz, y → −y) the component that each component's mirror
  /// image belongs to (two columns mirroring each other); empty when each is its own image.
  std::array<std::vector<int>, 2> mirror_components;

  std::size_t panel_count() const { return panels.size(); }
  int component_count() const { return static_cast<int>(component_names.size()); }
  /// The component of the mirror image of a panel of `component` about the plane normal to `axis`.
  int mirror_of(int component, int axis) const {
    const auto& map = mirror_components[std::size_t(axis)];
    return map.empty() ? component : map[std::size_t(component)];
  }
  PanelGeometry geometry(std::size_t panel) const;
  Eigen::Vector3d vertex(std::size_t panel, int corner) const { return vertices[panels[panel].vertex[corner]]; }
  /// Calls `visit(a, b, c)` for each flat triangle of `panel` (a quad gives two).
  void for_each_triangle(
      std::size_t panel,
      const std::function<void(const Eigen::Vector3d&, const Eigen::Vector3d&, const Eigen::Vector3d&)>& visit) const;
  /// Appends `other`'s panels; its components follow this mesh's.
  void append(const PanelMesh& other);
  /// The panels for which `keep(index)` holds, with their vertices renumbered.
  PanelMesh select(const std::function<bool(std::size_t)>& keep) const;
  /// The mesh of one component (vertices renumbered).
  PanelMesh component(int index) const;
  /// The whole mesh, the stored panels mirrored about every plane in `symmetry`, each image in the
  /// component mirror_of names.
  PanelMesh expanded() const;
  /// Merges vertices closer than `tolerance` (metres); panels that collapse are dropped.
  void weld(double tolerance = 1e-9);
  void translate(const Eigen::Vector3d& offset);
  /// Smallest and largest corner of the axis-aligned bounding box.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds() const;
};

}  // namespace meshes
