// The substructure file: the documented schema loads; every bad input is one clear InputError that
// names the file, the line and the key.
#include <gtest/gtest.h>

#include <fstream>

#include "helpers.hpp"
#include "meshes/error.hpp"
#include "meshes/substructure.hpp"

namespace {

// The example of the foundation issue, verbatim.
const char* kIssueExample = R"(name: windwec-pitching
water: {depth: 320.0, density: 1025.0, gravity: 9.80665}   # depth: inf allowed
reference_point: [0, 0, 0]        # platform rigid-mode reference (WAMIT body origin)
symmetry: auto                    # auto | none | xz | yz | xz+yz
components:
  - name: platform
    geometry:                     # revolution: [radius, z] from top to keel, global z
      type: revolution
      profile: [[3.25, 10.0], [3.25, -4.0], [4.7, -12.0], [4.7, -120.0], [0.0, -120.0]]
    panel_size: 1.5               # target panel edge (m)
    mass: 7466330
    cog: [0, 0, -89.9155]
    inertia: [4.22923e9, 4.22923e9, 1.6423e8, 0, 0, 0]   # Ixx Iyy Izz Ixy Ixz Iyz about own cog
  - name: wec
    geometry: {type: frustum, r_top: 5.04, r_bottom: 4.904, z_top: 1.0, z_bottom: -2.375}
    position: [20, 0, 0]          # translation of the local geometry
    panel_size: 0.6
    mass: 180000
    cog: [20, 0, -1.5]
    inertia: [4.87e7, 4.87e7, 3.0e6, 0, 0, 0]
    joint: {type: hinge, point: [3.25, 0, 2.0], axis: [0, 1, 0]}   # read by shapefn
)";

std::string error_of(const std::string& yaml) {
  try {
    test::substructure_from(yaml);
  } catch (const meshes::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Substructure, IssueExampleLoads) {
  const auto s = test::substructure_from(kIssueExample);
  EXPECT_EQ(s.name, "windwec-pitching");
  EXPECT_EQ(s.water.depth, 320.0);
  ASSERT_EQ(s.components.size(), 2u);
  EXPECT_EQ(s.components[1].position, Eigen::Vector3d(20, 0, 0));
  ASSERT_TRUE(s.components[1].joint);
  EXPECT_EQ(s.components[1].joint->type, meshes::Joint::Type::Hinge);
  EXPECT_EQ(s.components[1].joint->axis, Eigen::Vector3d(0, 1, 0));
  ASSERT_TRUE(s.components[0].mass);
  EXPECT_EQ(s.components[0].mass->inertia(2, 2), 1.6423e8);
  EXPECT_EQ(s.components[0].waterline_panel_size, 0.75);
}

TEST(Substructure, MassZeroIsAComponentWithoutMass) {
  // A column of a multi-column platform whose mass the platform's first component carries (issue
  // #19): `mass: 0` (with a zero inertia) is the same as no mass keys.
  const auto s = test::substructure_from(test::replaced(
      kIssueExample, "mass: 180000\n    cog: [20, 0, -1.5]\n    inertia: [4.87e7, 4.87e7, 3.0e6, 0, 0, 0]",
      "mass: 0\n    cog: [20, 0, -1.5]\n    inertia: [0, 0, 0, 0, 0, 0]"));
  EXPECT_FALSE(s.components[1].mass);
  EXPECT_TRUE(s.components[0].mass);
}

TEST(Substructure, InfiniteDepth) {
  EXPECT_TRUE(
      std::isinf(test::substructure_from(test::replaced(kIssueExample, "depth: 320.0", "depth: inf")).water.depth));
}

TEST(Substructure, UnknownKeyNamesItsLine) {
  const auto what =
      error_of(test::replaced(kIssueExample, "    panel_size: 0.6\n", "    panel_size: 0.6\n    colour: red\n"));
  EXPECT_NE(what.find("test.yaml:18"), std::string::npos) << what;
  EXPECT_NE(what.find("unknown key 'colour'"), std::string::npos) << what;
  EXPECT_NE(what.find("components[1]"), std::string::npos) << what;
}

TEST(Substructure, BadValuesAreOneClearSentence) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {test::replaced(kIssueExample, "panel_size: 0.6", "panel_size: -0.6"),
       "components[1].panel_size: expected a positive number"},
      {test::replaced(kIssueExample, "panel_size: 1.5", "panel_size: 0"),
       "components[0].panel_size: expected a positive number"},
      {test::replaced(kIssueExample, "[4.7, -12.0], [4.7, -120.0]", "[4.7, -12.0], [4.7, -1.0]"), "not monotonic"},
      {test::replaced(kIssueExample, "r_top: 5.04", "r_top: -5.04"), "must be >= 0"},
      {test::replaced(kIssueExample, "z_top: 1.0, z_bottom: -2.375", "z_top: -3.0, z_bottom: -2.375"),
       "z_top (-3) must be above"},
      {test::replaced(kIssueExample, "axis: [0, 1, 0]", "axis: [0, 0, 0]"), "axis must not be zero"},
      {test::replaced(kIssueExample, "type: hinge", "type: weld"), "unknown joint type 'weld'"},
      {test::replaced(kIssueExample, "type: frustum", "type: torus"), "unknown geometry type 'torus'"},
      {test::replaced(kIssueExample, "symmetry: auto", "symmetry: maybe"), "expected auto, none, xz, yz or xz+yz"},
      {test::replaced(kIssueExample, "depth: 320.0", "depth: -5"), "expected a positive depth or inf"},
      {test::replaced(kIssueExample, "mass: 180000", "mass: lots"), "expected a number, got 'lots'"},
      {test::replaced(kIssueExample, "cog: [20, 0, -1.5]", "cog: [20, 0]"), "expected a list of 3 numbers"},
      {test::replaced(kIssueExample, "    mass: 180000\n", ""), "'mass' is missing"},
      {test::replaced(kIssueExample, "mass: 180000", "mass: -1"), "components[1].mass: expected a mass >= 0 kg"},
      {test::replaced(kIssueExample, "mass: 180000", "mass: 0"),
       "components[1].inertia: a component of mass 0 has no inertia either"},
      {test::replaced(kIssueExample, "name: wec", "name: platform"), "used twice"},
      {test::replaced(kIssueExample, "    mass: 7466330\n",
                      "    joint: {type: slider, axis: [0, 0, 1]}\n    mass: 7466330\n"),
       "is the platform and cannot have a joint"},
      {test::replaced(kIssueExample, "name: windwec-pitching\n", ""), "missing key 'name'"},
  };
  for (const auto& [yaml, expected] : cases) {
    const auto what = error_of(yaml);
    EXPECT_NE(what.find(expected), std::string::npos) << "expected '" << expected << "', got '" << what << "'";
    EXPECT_EQ(what.rfind("test.yaml", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(Substructure, MissingFilesAreErrors) {
  EXPECT_THROW(meshes::load_substructure("/nonexistent/substructure.yaml"), meshes::IoError);
  const auto what = error_of(
      test::replaced(kIssueExample, "{type: frustum, r_top: 5.04, r_bottom: 4.904, z_top: 1.0, z_bottom: -2.375}",
                     "{type: file, path: nowhere.stl}"));
  EXPECT_NE(what.find("does not exist"), std::string::npos) << what;
}

TEST(Substructure, InvalidYamlNamesItsLine) {
  const auto dir = test::scratch_dir("bad-yaml");
  std::ofstream(dir / "s.yaml") << "name: x\nwater: {depth: 10\ncomponents: []\n";
  try {
    meshes::load_substructure(dir / "s.yaml");
    FAIL();
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("invalid YAML"), std::string::npos) << e.what();
  }
}

TEST(Substructure, FreeJointKeepsTranslationsBeforeRotations) {
  const auto s =
      test::substructure_from(test::replaced(kIssueExample, "{type: hinge, point: [3.25, 0, 2.0], axis: [0, 1, 0]}",
                                             "{type: free, point: [20, 0, 0], dofs: [ry, z, x]}"));
  EXPECT_EQ(s.components[1].joint->dofs, (std::vector<std::string>{"x", "z", "ry"}));
}

}  // namespace
