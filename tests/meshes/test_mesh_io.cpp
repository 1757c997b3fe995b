// File formats: .gdf + .tags round trip, reduced meshes, VTK, STL/OBJ, atomic writes, bad files.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "helpers.hpp"
#include "meshes/build.hpp"
#include "meshes/error.hpp"
#include "meshes/mesh_io.hpp"

namespace {

meshes::BuiltMesh windwec() {
  return meshes::build_mesh(
      meshes::load_substructure(test::source_dir() / "examples/windwec/substructure-pitching.yaml"));
}

TEST(MeshIo, GdfAndTagsRoundTrip) {
  const auto built = windwec();
  const auto dir = test::scratch_dir("gdf");
  meshes::AtomicOutputs outputs;
  meshes::write_mesh(outputs, dir / "ww.gdf", built.stored, "windwec", {1.0, 9.80665});
  outputs.commit();
  meshes::GdfHeader header;
  const auto back = meshes::read_gdf(dir / "ww.gdf", &header);
  EXPECT_EQ(header.gravity, 9.80665);
  EXPECT_TRUE(back.symmetry.xz);
  EXPECT_FALSE(back.symmetry.yz);
  ASSERT_EQ(back.panel_count(), built.stored.panel_count());
  EXPECT_EQ(back.component_names, built.stored.component_names);
  for (std::size_t i = 0; i < back.panel_count(); ++i) {
    EXPECT_EQ(back.panels[i].component, built.stored.panels[i].component);
    EXPECT_EQ(back.panels[i].vertex_count(), built.stored.panels[i].vertex_count());
    EXPECT_LT((back.geometry(i).centroid - built.stored.geometry(i).centroid).norm(), 1e-7);
  }
  const auto summary = meshes::summarize(back, Eigen::Vector3d::Zero());
  EXPECT_EQ(summary.panels, built.summary.panels);
  EXPECT_NEAR(summary.total.volume, built.summary.total.volume, 1e-6);
}

TEST(MeshIo, ExpandedReducedMeshIsTheWholeMesh) {
  const auto built = windwec();
  const auto whole = built.stored.expanded();
  EXPECT_EQ(whole.panel_count(), built.whole.panel_count());
  const auto a = meshes::compute_hydrostatics(whole, Eigen::Vector3d::Zero());
  const auto b = meshes::compute_hydrostatics(built.whole, Eigen::Vector3d::Zero());
  EXPECT_NEAR(a.volume, b.volume, 1e-9 * b.volume);
  EXPECT_NEAR(a.waterplane_iyy, b.waterplane_iyy, 1e-9 * b.waterplane_iyy);
}

TEST(MeshIo, VtkStlObjCarryTheWholeBody) {
  const auto built = windwec();
  const auto dir = test::scratch_dir("vtk");
  meshes::AtomicOutputs outputs;
  for (const char* name : {"ww.vtk", "ww.stl", "ww.obj"}) meshes::write_mesh(outputs, dir / name, built.stored, "ww");
  outputs.commit();
  std::ifstream vtk(dir / "ww.vtk");
  std::string line;
  std::size_t polygons = 0;
  while (std::getline(vtk, line)) {
    if (line.rfind("POLYGONS", 0) == 0) polygons = std::stoul(line.substr(9));
  }
  EXPECT_EQ(polygons, built.whole.panel_count());
  const auto stl = meshes::read_mesh(dir / "ww.stl");
  EXPECT_NEAR(meshes::compute_hydrostatics(stl, Eigen::Vector3d::Zero()).volume, built.summary.total.volume,
              1e-5 * built.summary.total.volume);
  const auto obj = meshes::read_mesh(dir / "ww.obj");
  EXPECT_NEAR(meshes::compute_hydrostatics(obj, Eigen::Vector3d::Zero()).volume, built.summary.total.volume,
              1e-5 * built.summary.total.volume);
}

TEST(MeshIo, FailedWriteLeavesNoFile) {
  const auto dir = test::scratch_dir("atomic");
  {
    meshes::AtomicOutputs outputs;
    outputs.write(dir / "a.txt", [](std::ostream& out) { out << "complete"; });
    EXPECT_THROW(outputs.write(dir / "missing-dir" / "b.txt", [](std::ostream&) {}), meshes::IoError);
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(MeshIo, TruncatedGdfNamesTheProblem) {
  const auto dir = test::scratch_dir("bad-gdf");
  std::ofstream(dir / "bad.gdf") << "title\n1.0 9.81\n0 0\n2\n0 0 0  1 0 0  1 1 0  0 1 0\n";
  try {
    meshes::read_gdf(dir / "bad.gdf");
    FAIL();
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("NPAN = 2 needs 24 coordinates"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "bad2.gdf") << "title\n1.0 9.81\nx y\n";
  try {
    meshes::read_gdf(dir / "bad2.gdf");
    FAIL();
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad2.gdf:3"), std::string::npos) << e.what();
  }
}

TEST(MeshIo, TagsThatDoNotMatchTheMeshAreRejected) {
  const auto dir = test::scratch_dir("bad-tags");
  std::ofstream(dir / "m.gdf") << "title\n1.0 9.81\n0 0\n1\n0 0 -1  1 0 -1  1 1 -1  0 1 -1\n";
  std::ofstream(dir / "m.tags") << "# meshes tags v1\ncomponents 1\nbody\npanels 3\n1\n1\n1\n";
  EXPECT_THROW(meshes::read_gdf(dir / "m.gdf"), meshes::InputError);
  // The mirror images of a stored half: the plane, one image per component, each mirroring back.
  const std::pair<const char*, const char*> bad_mirrors[] = {
      {"mirror xy 1 2 3", "m.tags:6: expected 'mirror yz' or 'mirror xz'"},
      {"mirror xz 1 2", "m.tags:6: expected 'mirror xz' and 3 component indices"},
      {"mirror xz 3 2 4", "m.tags:6: mirror component 4 is outside 1..3"},
      {"mirror xz 2 3 1", "m.tags:6: mirror xz: component 1 mirrors onto 2, which does not mirror back onto it"},
  };
  for (const auto& [line, message] : bad_mirrors) {
    std::ofstream(dir / "m.tags") << "# meshes tags v1\ncomponents 3\na\nb\nc\n" << line << "\npanels 1\n1\n";
    try {
      meshes::read_gdf(dir / "m.gdf");
      ADD_FAILURE() << line;
    } catch (const meshes::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  std::ofstream(dir / "m.tags") << "# meshes tags v1\ncomponents 3\na\nb\nc\nmirror xz 3 2 1\npanels 1\n1\n";
  EXPECT_EQ(meshes::read_gdf(dir / "m.gdf").mirror_components[1], (std::vector<int>{2, 1, 0}));
}

TEST(MeshIo, UnknownOutputFormatIsAnError) {
  meshes::AtomicOutputs outputs;
  EXPECT_THROW(meshes::write_mesh(outputs, "x.unknown", meshes::PanelMesh{}, "t"), meshes::InputError);
}

}  // namespace
