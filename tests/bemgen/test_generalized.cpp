// The generalized-mode approach against the multi-body one (bemgen/README.md, *Verification*): on WindWEC pitching,
// A, B and X of the 6 rigid + 1 hinge modes equal Tᵀ (per-component-rigid result) T, including the
// rigid–generalized couplings, with T from shapefn — to round-off.
#include <gtest/gtest.h>

#include "bemgen/solver.hpp"
#include "helpers.hpp"
#include "meshes/build.hpp"
#include "shapefn/kinematics.hpp"

namespace {

TEST(Generalized, EqualsTransformedMultiBody) {
  auto s = meshes::load_substructure(test::source_dir() / "examples/windwec/substructure-pitching.yaml");
  s.water.depth = std::numeric_limits<double>::infinity();  // the identity holds at any depth and resolution
  s.components[0].panel_size = 8.0;
  s.components[0].waterline_panel_size = 3.0;
  s.components[1].panel_size = 2.0;
  s.components[1].waterline_panel_size = 1.5;
  const auto whole = meshes::build_mesh(s).whole;
  const auto generalized = shapefn::joint_modes(s);

  auto modes = bemgen::rigid_modes(s.reference_point);
  for (const auto& m : generalized) {
    modes.push_back({m.name, m.kind == shapefn::ModeKind::Translation, m.component, m.point, m.axis});
  }
  std::vector<bemgen::Mode> multibody;
  for (int c = 0; c < 2; ++c) {
    const auto block = bemgen::rigid_modes(shapefn::component_reference(s, c), c, s.components[c].name + "_");
    multibody.insert(multibody.end(), block.begin(), block.end());
  }
  Eigen::MatrixXd t(12, 7);
  t << shapefn::kinematic_map(s, generalized, 0), shapefn::kinematic_map(s, generalized, 1);

  bemgen::Problem p;
  p.omega = 0.7;
  p.headings_rad = {0.0, 0.5};
  const auto gen = bemgen::Solver(bemgen::make_body(whole, modes), s.water).solve(p);
  const auto mb = bemgen::Solver(bemgen::make_body(whole, multibody), s.water).solve(p);
  const Eigen::MatrixXd a = t.transpose() * mb.added_mass * t, b = t.transpose() * mb.damping * t;
  const Eigen::MatrixXcd x = t.transpose().cast<std::complex<double>>() * mb.excitation;
  EXPECT_LT((gen.added_mass - a).norm(), 1e-8 * a.norm());
  EXPECT_LT((gen.damping - b).norm(), 1e-8 * b.norm());
  EXPECT_LT((gen.excitation - x).norm(), 1e-8 * x.norm());
  // The couplings are there: the hinge mode interacts with platform pitch.
  EXPECT_GT(std::abs(gen.added_mass(4, 6)), 1e-3 * std::abs(gen.added_mass(6, 6)));
}

}  // namespace

namespace {

// Solving the symmetric and antisymmetric sub-problems of a reduced mesh gives what the whole mesh
// gives, to round-off (issue #4: 1e-8), for the quarter hemisphere, the half WindWEC and three columns.
void expect_symmetric_solve_equals_whole(const meshes::Substructure& s, const std::vector<bemgen::Mode>& modes,
                                         int expected_planes) {
  const auto built = meshes::build_mesh(s);
  const auto reduced = bemgen::make_body(built.stored, modes);
  const auto whole = bemgen::make_body(built.whole, modes);
  ASSERT_EQ(reduced.symmetry.count(), expected_planes);
  ASSERT_EQ(whole.symmetry.count(), 1);
  bemgen::Problem p;
  p.omega = 0.9;
  p.headings_rad = {0.0, 0.4, 2.0};
  const auto a = bemgen::Solver(reduced, s.water).solve(p), b = bemgen::Solver(whole, s.water).solve(p);
  EXPECT_LT((a.added_mass - b.added_mass).norm(), 1e-8 * b.added_mass.norm());
  EXPECT_LT((a.damping - b.damping).norm(), 1e-8 * b.damping.norm());
  EXPECT_LT((a.excitation - b.excitation).norm(), 1e-8 * b.excitation.norm());
  EXPECT_LT((a.haskind - b.haskind).norm(), 1e-8 * b.haskind.norm());
  for (auto kind : {bemgen::Problem::Kind::Zero, bemgen::Problem::Kind::Infinite}) {
    bemgen::Problem limit;
    limit.kind = kind;
    const auto la = bemgen::Solver(reduced, s.water).solve(limit), lb = bemgen::Solver(whole, s.water).solve(limit);
    EXPECT_LT((la.added_mass - lb.added_mass).norm(), 1e-8 * lb.added_mass.norm());
  }
}

TEST(Symmetry, QuarterHemisphereEqualsWhole) {
  auto s = meshes::load_substructure(test::source_dir() / "examples/hemisphere/substructure.yaml");
  s.components[0].panel_size = 0.25;
  expect_symmetric_solve_equals_whole(s, bemgen::rigid_modes(s.reference_point), 4);
}

TEST(Symmetry, HalfWindWecWithItsHingeEqualsWhole) {
  auto s = meshes::load_substructure(test::source_dir() / "examples/windwec/substructure-pitching.yaml");
  s.water.depth = std::numeric_limits<double>::infinity();
  s.components[0].panel_size = 8.0;
  s.components[0].waterline_panel_size = 3.0;
  s.components[1].panel_size = 2.0;
  s.components[1].waterline_panel_size = 1.5;
  auto modes = bemgen::rigid_modes(s.reference_point);
  for (const auto& m : shapefn::joint_modes(s)) {
    modes.push_back({m.name, m.kind == shapefn::ModeKind::Translation, m.component, m.point, m.axis});
  }
  expect_symmetric_solve_equals_whole(s, modes, 2);
}

}  // namespace

namespace {

// Issue #19: a mirror pair of components (three columns at 60°, 180°, 300°, in 200 m) keeps the xz
// plane. Rigid modes of the whole body use it; per-component rigid modes of the pair map onto each
// other, so bemgen solves the whole mesh, expanded with each image in its own component.
TEST(Symmetry, HalfOfThreeColumnsEqualsWhole) {
  const auto s = test::substructure_from(test::three_columns_yaml());
  expect_symmetric_solve_equals_whole(s, bemgen::rigid_modes(s.reference_point), 2);
  std::vector<bemgen::Mode> per_component;
  for (int c = 0; c < 3; ++c) {
    for (const auto& m : bemgen::rigid_modes(s.reference_point, c, s.components[std::size_t(c)].name + "_"))
      per_component.push_back(m);
  }
  expect_symmetric_solve_equals_whole(s, per_component, 1);
}

}  // namespace
