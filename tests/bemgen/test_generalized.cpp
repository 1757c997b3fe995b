// The generalized-mode approach against the multi-body one (DESIGN §4.1, §6): on WindWEC pitching,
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
