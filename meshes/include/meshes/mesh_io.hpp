// Mesh files: WAMIT .gdf with the .tags sidecar (component of every panel), legacy VTK for
// ParaView, STL/OBJ for CAD tools, and any format assimp reads. Units: m.
//
// .gdf (WAMIT): title line; "ULEN GRAV"; "ISX ISY"; NPAN; then 4 vertices (x y z) per panel,
// counterclockwise seen from the water (normal out of the body). A triangle repeats a vertex.
// .tags: "# meshes tags v1", "components <N>", N names, for a stored half or quarter in which a
// component mirrors onto another one "mirror yz|xz" and the N components' images, "panels <NP>",
// then NP 1-based indices.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "meshes/atomic_file.hpp"
#include "meshes/mesh.hpp"

namespace meshes {

struct GdfHeader {
  double ulen = 1.0;
  double gravity = 9.80665;
};

/// The sidecar path of a mesh: the same path with the extension `.tags`.
std::filesystem::path tags_path(const std::filesystem::path& mesh_path);

void write_gdf(std::ostream& out, const PanelMesh& mesh, const std::string& title, const GdfHeader& header);
void write_tags(std::ostream& out, const PanelMesh& mesh);
/// Reads a .gdf; panels get component 0 named after the file unless a .tags sidecar is next to it.
PanelMesh read_gdf(const std::filesystem::path& path, GdfHeader* header = nullptr);

/// Cell data for VTK: one value per stored panel.
struct CellScalars {
  std::string name;
  std::vector<double> values;
};
/// Point data for VTK: one vector per mesh vertex.
struct PointVectors {
  std::string name;
  std::vector<Eigen::Vector3d> values;
};
void write_vtk(std::ostream& out, const PanelMesh& mesh, const std::string& title,
               const std::vector<CellScalars>& cell_scalars = {}, const std::vector<PointVectors>& point_vectors = {});
void write_stl(std::ostream& out, const PanelMesh& mesh, const std::string& title);
void write_obj(std::ostream& out, const PanelMesh& mesh, const std::string& title);

/// Reads .gdf natively, anything else through assimp (triangles as they are, no processing).
PanelMesh read_mesh(const std::filesystem::path& path);
/// Writes `mesh` to `path` in the format its extension names (.gdf with .tags, .vtk, .stl, .obj).
void write_mesh(AtomicOutputs& outputs, const std::filesystem::path& path, const PanelMesh& mesh,
                const std::string& title, const GdfHeader& header = {});

}  // namespace meshes
