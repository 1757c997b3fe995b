// Symmetry planes: detection on the shipped examples, reduction, refusal of a false request, and why
// a plane is missing.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "helpers.hpp"
#include "meshes/atomic_file.hpp"
#include "meshes/build.hpp"
#include "meshes/error.hpp"
#include "meshes/mesh_io.hpp"
#include "meshes/symmetry.hpp"

namespace {

meshes::BuiltMesh built(const std::string& example) {
  return meshes::build_mesh(meshes::load_substructure(test::source_dir() / "examples" / example));
}

TEST(Symmetry, Oc3SparHasBothPlanes) {
  const auto b = built("oc3/substructure.yaml");
  EXPECT_TRUE(b.stored.symmetry.xz);
  EXPECT_TRUE(b.stored.symmetry.yz);
  EXPECT_EQ(4 * b.stored.panel_count(), b.whole.panel_count());
}

TEST(Symmetry, WindWecHasOnlyTheXzPlane) {
  const auto b = built("windwec/substructure-pitching.yaml");
  EXPECT_TRUE(b.stored.symmetry.xz);
  EXPECT_FALSE(b.stored.symmetry.yz);
  EXPECT_EQ(2 * b.stored.panel_count(), b.whole.panel_count());
  for (std::size_t i = 0; i < b.stored.panel_count(); ++i) EXPECT_GE(b.stored.geometry(i).centroid.y(), 0.0);
}

TEST(Symmetry, ReferencePointOffThePlaneBreaksIt) {
  const auto s = test::single("{type: cylinder, radius: 1, z_top: 1, z_bottom: -2}", 0.4);
  const auto whole = meshes::panel_component(s.components[0]);
  EXPECT_TRUE(meshes::detect_symmetry(whole, Eigen::Vector3d::Zero()).xz);
  EXPECT_FALSE(meshes::detect_symmetry(whole, Eigen::Vector3d(0, 0.5, 0)).xz);
  EXPECT_TRUE(meshes::detect_symmetry(whole, Eigen::Vector3d(0, 0.5, 0)).yz);
}

TEST(Symmetry, RequestedPlaneTheBodyLacksIsAnError) {
  auto s = meshes::load_substructure(test::source_dir() / "examples/windwec/substructure-pitching.yaml");
  s.symmetry = meshes::SymmetryRequest::Both;
  EXPECT_THROW(meshes::build_mesh(s), meshes::InputError);
  s.symmetry = meshes::SymmetryRequest::None;
  const auto b = meshes::build_mesh(s);
  EXPECT_FALSE(b.stored.symmetry.any());
  EXPECT_EQ(b.stored.panel_count(), b.whole.panel_count());
}

TEST(Symmetry, AutoSaysWhyAPlaneIsMissing) {
  // WindWEC pitching has no yz plane (the float at x = 20 m): auto names the first panel without
  // a mirror image and how far the nearest centroid is; a request for the plane says the same.
  const auto b = built("windwec/substructure-pitching.yaml");
  ASSERT_EQ(b.summary_notes.size(), 1u);
  EXPECT_NE(b.summary_notes[0].find("symmetry auto: no yz (x = 0) plane: panel "), std::string::npos);
  EXPECT_NE(b.summary_notes[0].find(" of 'wec' at ("), std::string::npos) << b.summary_notes[0];
  EXPECT_NE(b.summary_notes[0].find("has no mirror image: the nearest centroid to its image is"), std::string::npos);
  EXPECT_TRUE(built("oc3/substructure.yaml").summary_notes.empty());
  auto s = meshes::load_substructure(test::source_dir() / "examples/windwec/substructure-pitching.yaml");
  s.symmetry = meshes::SymmetryRequest::YZ;
  try {
    meshes::build_mesh(s);
    ADD_FAILURE() << "accepted";
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not symmetric about the yz (x = 0) plane: panel "), std::string::npos)
        << e.what();
  }
  // The reference point off the plane; a mirror pair of components is symmetric, but not a
  // component whose mirror images lie in two components.
  const auto cylinder = test::single("{type: cylinder, radius: 1, z_top: 1, z_bottom: -2}", 0.4);
  const auto whole = meshes::panel_component(cylinder.components[0]);
  EXPECT_EQ(meshes::symmetry_failure(whole, Eigen::Vector3d(0, 0.5, 0), 1),
            "the reference point is 0.5 m off the plane");
  EXPECT_EQ(meshes::symmetry_failure(whole, Eigen::Vector3d::Zero(), 1), "");
  auto left = cylinder.components[0], right = cylinder.components[0];
  left.name = "left";
  right.name = "right";
  left.position = Eigen::Vector3d(0, 5, 0);
  right.position = Eigen::Vector3d(0, -5, 0);
  auto pair = meshes::panel_component(left);
  pair.append(meshes::panel_component(right));
  EXPECT_EQ(meshes::symmetry_failure(pair, Eigen::Vector3d::Zero(), 1), "");
  pair.component_names.push_back("extra");
  for (std::size_t i = 0; i < pair.panel_count(); ++i) {
    if (pair.panels[i].component == 1 && pair.geometry(i).centroid.x() > 0.0) pair.panels[i].component = 2;
  }
  const auto why = meshes::symmetry_failure(pair, Eigen::Vector3d::Zero(), 1);
  EXPECT_NE(why.find("of 'left' at ("), std::string::npos) << why;
  EXPECT_NE(why.find("has its mirror image in '"), std::string::npos) << why;
  EXPECT_NE(why.find("(a component must mirror onto one component)"), std::string::npos) << why;
}

// Issue #19's layout: three columns at 60°, 180° and 300°, the first and last mirror images of
// each other. The xz plane is found, the stored half names each component's image, and expanding
// it (also after writing and reading the .gdf and .tags) gives back every panel in its component.
TEST(Symmetry, MirrorImageComponentsKeepThePlane) {
  const auto s = test::substructure_from(test::three_columns_yaml());
  const auto b = meshes::build_mesh(s);
  EXPECT_TRUE(b.stored.symmetry.xz);
  EXPECT_FALSE(b.stored.symmetry.yz);
  EXPECT_TRUE(b.summary_notes.size() == 1 && b.summary_notes[0].find("no yz") != std::string::npos);
  EXPECT_EQ(2 * b.stored.panel_count(), b.whole.panel_count());
  EXPECT_EQ(b.stored.mirror_components[1], (std::vector<int>{2, 1, 0}));
  EXPECT_TRUE(b.stored.mirror_components[0].empty());
  const auto file = std::filesystem::temp_directory_path() / fmt::format("three-columns-{}.gdf", ::getpid());
  {
    meshes::AtomicOutputs outputs;
    meshes::write_mesh(outputs, file, b.stored, "three columns");
    outputs.commit();
  }
  const auto read = meshes::read_gdf(file);
  std::filesystem::remove(file);
  std::filesystem::remove(meshes::tags_path(file));
  EXPECT_EQ(read.mirror_components, b.stored.mirror_components);
  for (const auto& stored : {b.stored, read}) {
    const auto whole = stored.expanded();
    ASSERT_EQ(whole.panel_count(), b.whole.panel_count());
    for (int c = 0; c < 3; ++c) {
      const auto mine = whole.component(c), reference = b.whole.component(c);
      ASSERT_EQ(mine.panel_count(), reference.panel_count()) << c;
      const auto [lo, hi] = mine.bounds();
      const auto [reference_lo, reference_hi] = reference.bounds();
      EXPECT_LT((lo - reference_lo).norm() + (hi - reference_hi).norm(), 1e-6) << c;  // the .gdf digits
    }
  }
}

TEST(Symmetry, SummaryDescribesTheWholeBody) {
  const auto b = built("oc3/substructure.yaml");
  EXPECT_EQ(b.summary.panels, static_cast<int>(b.whole.panel_count()));
  EXPECT_EQ(b.summary.stored_panels, static_cast<int>(b.stored.panel_count()));
  EXPECT_GT(b.summary.total.volume, 8000.0);
}

}  // namespace
