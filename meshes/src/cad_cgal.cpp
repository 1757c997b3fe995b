// All of CGAL lives in this translation unit (its headers are slow to compile).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Surface_mesh.h>
#include <fmt/format.h>

#include <map>

#include "meshes/cad.hpp"
#include "meshes/error.hpp"

namespace meshes {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

// ∮ z n_z dS of some faces: the volume they enclose with the waterplane, signed by orientation.
double signed_volume(const SurfaceMesh& mesh, const std::vector<SurfaceMesh::Face_index>& faces) {
  double volume = 0.0;
  for (auto f : faces) {
    std::vector<Point> p;
    for (auto v : vertices_around_face(mesh.halfedge(f), mesh)) p.push_back(mesh.point(v));
    const auto s = CGAL::cross_product(p[1] - p[0], p[2] - p[0]);
    volume += 0.5 * s.z() * (p[0].z() + p[1].z() + p[2].z()) / 3.0;
  }
  return volume;
}

}  // namespace

PanelMesh process_cad_mesh(const TriangleSoup& soup, const CadProcessing& settings) {
  std::vector<Point> points;
  for (const auto& p : soup.points) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : soup.triangles) polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});

  // Repair: merge duplicate points, drop degenerate and duplicate faces, make orientation consistent.
  PMP::repair_polygon_soup(points, polygons);
  PMP::orient_polygon_soup(points, polygons);
  SurfaceMesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (mesh.number_of_faces() == 0) throw GeometryError(fmt::format("{}: the mesh has no valid faces", settings.label));

  double extent = 0.0;
  for (auto v : mesh.vertices()) {
    for (int k = 0; k < 3; ++k) extent = std::max(extent, std::abs(mesh.point(v)[k]));
  }
  const double tolerance = 1e-7 * std::max(extent, 1.0);
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_border(h)) continue;
    const auto a = mesh.point(mesh.source(h)), b = mesh.point(mesh.target(h));
    if (std::min(a.z(), b.z()) < -tolerance) {
      throw GeometryError(
          fmt::format("{}: the mesh is not closed below the waterline: an open edge from ({:.4g}, {:.4g}, {:.4g}) to "
                      "({:.4g}, {:.4g}, {:.4g})",
                      settings.label, a.x(), a.y(), a.z(), b.x(), b.y(), b.z()));
    }
  }

  try {
    PMP::clip(mesh, Kernel::Plane_3(0.0, 0.0, 1.0, 0.0), CGAL::parameters::clip_volume(false));
  } catch (const std::exception& e) {
    throw GeometryError(fmt::format("{}: clipping at the waterline failed ({}); is the mesh self-intersecting?",
                                    settings.label, e.what()));
  }
  mesh.collect_garbage();
  if (mesh.number_of_faces() == 0) {
    throw GeometryError(fmt::format("{}: the mesh has no part below the waterline (z < 0)", settings.label));
  }

  // Orient every connected shell outward: its signed volume with the waterplane must be positive.
  auto shell = mesh.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:shell", 0).first;
  const std::size_t shells = PMP::connected_components(mesh, shell);
  std::vector<std::vector<SurfaceMesh::Face_index>> faces_of(shells);
  for (auto f : mesh.faces()) faces_of[shell[f]].push_back(f);
  for (const auto& faces : faces_of) {
    if (signed_volume(mesh, faces) < 0.0) PMP::reverse_face_orientations(faces, mesh);
  }

  // Remesh; sharp edges and the waterline stay where they are (split, never moved off).
  auto feature = mesh.add_property_map<SurfaceMesh::Edge_index, bool>("e:feature", false).first;
  PMP::detect_sharp_edges(mesh, 60.0, feature);
  for (auto e : mesh.edges()) {
    if (mesh.is_border(e)) feature[e] = true;
  }
  PMP::isotropic_remeshing(mesh.faces(), settings.panel_size, mesh,
                           CGAL::parameters::number_of_iterations(3).edge_is_constrained_map(feature));
  mesh.collect_garbage();

  PanelMesh result;
  result.component_names = {"cad"};
  std::map<SurfaceMesh::Vertex_index, int> index;
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    index[v] = static_cast<int>(result.vertices.size());
    result.vertices.emplace_back(p.x(), p.y(), std::abs(p.z()) < tolerance ? 0.0 : p.z());
  }
  for (auto f : mesh.faces()) {
    Panel panel;
    int corner = 0;
    for (auto v : vertices_around_face(mesh.halfedge(f), mesh)) {
      if (corner < 4) panel.vertex[corner] = index[v];
      ++corner;
    }
    if (corner == 3) result.panels.push_back(panel);
  }
  return result;
}

}  // namespace meshes
