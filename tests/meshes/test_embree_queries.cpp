// Embree queries against geometry with known answers, and the component checks built on them.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "meshes/build.hpp"
#include "meshes/embree_queries.hpp"
#include "meshes/error.hpp"
#include "meshes/primitives.hpp"

namespace {

meshes::PanelMesh box_mesh() {
  const auto s = test::single("{type: box, length: 2.0, width: 2.0, z_top: 1.0, z_bottom: -2.0}", 0.5);
  return meshes::panel_component(s.components[0]);
}

TEST(EmbreeQueries, InsideOutside) {
  const meshes::SurfaceQueries box(box_mesh());
  EXPECT_TRUE(box.contains({0.0, 0.0, -1.0}));
  EXPECT_TRUE(box.contains({0.9, -0.9, -0.05}));
  EXPECT_FALSE(box.contains({1.1, 0.0, -1.0}));
  EXPECT_FALSE(box.contains({0.0, 0.0, -2.1}));
}

TEST(EmbreeQueries, DistanceToABox) {
  const meshes::SurfaceQueries box(box_mesh());
  EXPECT_NEAR(box.distance({3.0, 0.0, -1.0}, 10.0), 2.0, 1e-5);
  EXPECT_NEAR(box.distance({2.0, 2.0, -1.0}, 10.0), std::sqrt(2.0), 1e-5);  // nearest: a vertical edge
  EXPECT_NEAR(box.distance({0.0, 0.0, -5.0}, 10.0), 3.0, 1e-5);
  EXPECT_EQ(box.distance({30.0, 0.0, -1.0}, 5.0), 5.0);
}

TEST(EmbreeQueries, SegmentCrossing) {
  const meshes::SurfaceQueries box(box_mesh());
  EXPECT_TRUE(box.segment_hits({0, 0, -1}, {3, 0, -1}));
  EXPECT_FALSE(box.segment_hits({2, 0, -1}, {3, 0, -1}));
}

std::string two_cylinders(double x_second, double radius_second) {
  return "name: two\nwater: {depth: 100}\ncomponents:\n"
         "  - name: spar\n    geometry: {type: cylinder, radius: 2.0, z_top: 2.0, z_bottom: -10.0}\n    panel_size: "
         "0.8\n"
         "  - name: float\n    geometry: {type: cylinder, radius: " +
         std::to_string(radius_second) + ", z_top: 1.0, z_bottom: -1.0}\n    position: [" + std::to_string(x_second) +
         ", 0, 0]\n    panel_size: 0.4\n";
}

TEST(EmbreeQueries, OverlappingComponentsNameBoth) {
  try {
    meshes::build_mesh(test::substructure_from(two_cylinders(3.0, 1.5)));
    FAIL() << "overlap accepted";
  } catch (const meshes::GeometryError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'spar'"), std::string::npos) << what;
    EXPECT_NE(what.find("'float'"), std::string::npos) << what;
  }
}

TEST(EmbreeQueries, ComponentInsideAnotherIsAnOverlap) {
  EXPECT_THROW(meshes::build_mesh(test::substructure_from(two_cylinders(0.0, 0.5))), meshes::GeometryError);
}

TEST(EmbreeQueries, CloseComponentsWarn) {
  // Gap 0.1 m between the true surfaces, below the 0.4 m panels; the equal-area polygons put their
  // vertices at r * equal_area_factor(n) on the x axis (16 sides for the spar, 24 for the float).
  const auto built = meshes::build_mesh(test::substructure_from(two_cylinders(3.6, 1.5)));
  ASSERT_EQ(built.warnings.size(), 1u);
  EXPECT_NE(built.warnings[0].find("apart"), std::string::npos);
  const auto clearances = meshes::component_clearances(built.whole, 5.0);
  ASSERT_EQ(clearances.size(), 1u);
  const double vertex_gap = 3.6 - 1.5 * meshes::equal_area_factor(24) - 2.0 * meshes::equal_area_factor(16);
  EXPECT_NEAR(clearances[0].gap, vertex_gap, 1e-5);
  EXPECT_TRUE(meshes::build_mesh(test::substructure_from(two_cylinders(6.0, 1.5))).warnings.empty());
}

}  // namespace
