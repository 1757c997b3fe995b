// Shape functions on meshes: symmetry statements against the reflection rules of rigid motions,
// component matching, exact displacement, and the Embree clearance check.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "meshes/build.hpp"
#include "meshes/error.hpp"
#include "shapefn/shape_functions.hpp"

namespace {

using shapefn::ModeSymmetry;

// Platform cylinder at the origin plus WEC cylinders; `wecs` is YAML for the WEC components.
meshes::Substructure layout(const std::string& wecs) {
  return test::substructure_from(
      "name: l\nwater: {depth: 200}\ncomponents:\n"
      "  - name: platform\n    geometry: {type: cylinder, radius: 3, z_top: 5, z_bottom: -30}\n    panel_size: 2\n" +
      wecs);
}

std::string wec(const std::string& name, double x, double y, const std::string& joint) {
  return fmt::format(
      "  - name: {}\n    geometry: {{type: cylinder, radius: 2, z_top: 1, z_bottom: -2}}\n    position: [{}, {}, 0]\n"
      "    panel_size: 0.8\n    joint: {}\n",
      name, x, y, joint);
}

std::vector<ModeSymmetry> symmetries(const meshes::Substructure& s, int axis) {
  const auto whole = meshes::build_mesh(s).whole;
  std::vector<ModeSymmetry> result;
  for (const auto& m : shapefn::joint_modes(s)) result.push_back(shapefn::classify_symmetry(m, whole, axis));
  return result;
}

// A rigid mode about a point on the xz-plane is symmetric about it if it is a motion in the plane
// (surge, heave, pitch), antisymmetric otherwise (sway, roll, yaw) — the rule bemgen relies on.
TEST(ShapeFunctions, ModesOnTheXzPlaneFollowTheRigidBodyRule) {
  const auto s = layout(wec("float", 12, 0, "{type: free, point: [4, 0, 2], dofs: [x, y, z, rx, ry, rz]}"));
  const auto xz = symmetries(s, 1);
  const std::vector<ModeSymmetry> expected{ModeSymmetry::Symmetric, ModeSymmetry::Antisymmetric,
                                           ModeSymmetry::Symmetric, ModeSymmetry::Antisymmetric,
                                           ModeSymmetry::Symmetric, ModeSymmetry::Antisymmetric};
  EXPECT_EQ(xz, expected);
  // About the yz-plane the float at x = 12 has no image: every mode breaks that symmetry.
  for (auto m : symmetries(s, 0)) EXPECT_EQ(m, ModeSymmetry::Breaks);
}

TEST(ShapeFunctions, MirroredWecsBreakThePlaneBetweenThem) {
  const auto s = layout(wec("port", 0, 10, "{type: hinge, point: [0, 3, 2], axis: [1, 0, 0]}") +
                        wec("starboard", 0, -10, "{type: hinge, point: [0, -3, 2], axis: [1, 0, 0]}"));
  // Each mode moves one float only; its image is the other float's, which the mode leaves still.
  for (auto m : symmetries(s, 1)) EXPECT_EQ(m, ModeSymmetry::Breaks);
  // About the yz-plane each float is its own image; a hinge about +x on x = 0 is symmetric there.
  for (auto m : symmetries(s, 0)) EXPECT_EQ(m, ModeSymmetry::Symmetric);
}

TEST(ShapeFunctions, EvaluatedModesStateSymmetryOnlyForTheMeshPlanes) {
  const auto s = meshes::load_substructure(test::source_dir() / "examples/windwec/substructure-heaving.yaml");
  const auto built = meshes::build_mesh(s);
  const auto file = shapefn::evaluate_modes(s, shapefn::joint_modes(s), built.stored);
  ASSERT_EQ(file.modes.size(), 1u);
  EXPECT_EQ(file.modes[0].mode.name, "wec_z");
  EXPECT_EQ(file.modes[0].xz, ModeSymmetry::Symmetric);
  EXPECT_EQ(file.modes[0].yz, ModeSymmetry::None);
  EXPECT_EQ(file.centroids.size(), built.stored.panel_count());
  for (std::size_t i = 0; i < file.centroids.size(); ++i) {
    const bool on_wec = built.stored.panels[i].component == 1;
    EXPECT_EQ(file.shapes[i][0], on_wec ? Eigen::Vector3d(Eigen::Vector3d::UnitZ()) : Eigen::Vector3d::Zero());
  }
}

TEST(ShapeFunctions, MeshAndSubstructureMustAgree) {
  const auto s = layout(wec("float", 12, 0, "{type: slider, axis: [0, 0, 1]}"));
  auto mesh = meshes::build_mesh(s).stored;
  auto renamed = mesh;
  renamed.component_names[1] = "buoy";
  EXPECT_THROW(shapefn::match_components(renamed, s, "m.gdf"), meshes::InputError);
  const auto platform_only = mesh.select([&](std::size_t i) { return mesh.panels[i].component == 0; });
  try {
    shapefn::match_components(platform_only, s, "m.gdf");
    FAIL();
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'float' has no wetted panels"), std::string::npos) << e.what();
  }
}

TEST(ShapeFunctions, DisplacementIsARigidRotationAboutTheHinge) {
  const auto s = layout(wec("float", 12, 0, "{type: hinge, point: [3, 0, 2], axis: [0, 1, 0]}"));
  const auto modes = shapefn::joint_modes(s);
  const auto whole = meshes::build_mesh(s).whole;
  const auto moved = shapefn::displaced_mesh(s, modes, whole, 0, 0.3);
  const Eigen::Vector3d p(3, 0, 2);
  for (std::size_t v = 0; v < whole.vertices.size(); ++v) {
    EXPECT_NEAR((moved.vertices[v] - p).norm(), (whole.vertices[v] - p).norm(), 1e-9);
    EXPECT_NEAR(moved.vertices[v].y(), whole.vertices[v].y(), 1e-12);
  }
  // Platform vertices stay; float vertices turn by 0.3 rad about +y.
  const Eigen::Vector3d before = whole.vertices.back() - p, after = moved.vertices.back() - p;
  EXPECT_NEAR(std::atan2(before.z(), before.x()) - std::atan2(after.z(), after.x()), 0.3, 1e-9);
}

TEST(ShapeFunctions, ClearanceCheckFindsContact) {
  // A float ~1.5 m from the platform, hinged 4 m above the platform's edge: a rotation of 0.6 rad
  // about +y swings the float's centre from x = 6.5 to x ≈ 3.3, into the platform.
  const auto s = layout(wec("float", 6.5, 0, "{type: hinge, point: [3, 0, 4], axis: [0, 1, 0]}"));
  const auto modes = shapefn::joint_modes(s);
  const auto whole = meshes::build_mesh(s).whole;
  const auto small = shapefn::check_clearance(s, modes, whole, 0, 0.02);
  EXPECT_FALSE(small.touches);
  EXPECT_GT(small.distance, 1.0);
  EXPECT_LT(small.distance, 1.6);
  EXPECT_TRUE(shapefn::check_clearance(s, modes, whole, 0, 0.6).touches);
}

TEST(ShapeFunctions, UnknownModeNamesTheModes) {
  const auto s = layout(wec("float", 12, 0, "{type: slider, axis: [0, 0, 1]}"));
  try {
    shapefn::find_mode(shapefn::joint_modes(s), "float_x");
    FAIL();
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("float_z"), std::string::npos) << e.what();
  }
}

}  // namespace
