// Symmetry planes: detection on the shipped examples, reduction, and refusal of a false request.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "meshes/build.hpp"
#include "meshes/error.hpp"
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

TEST(Symmetry, SummaryDescribesTheWholeBody) {
  const auto b = built("oc3/substructure.yaml");
  EXPECT_EQ(b.summary.panels, static_cast<int>(b.whole.panel_count()));
  EXPECT_EQ(b.summary.stored_panels, static_cast<int>(b.stored.panel_count()));
  EXPECT_GT(b.summary.total.volume, 8000.0);
}

}  // namespace
