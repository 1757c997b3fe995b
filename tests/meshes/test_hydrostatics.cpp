// Divergence-theorem hydrostatics on hand-built meshes with known answers.
#include <gtest/gtest.h>

#include <fstream>

#include "helpers.hpp"
#include "meshes/build.hpp"
#include "meshes/hydrostatics.hpp"

namespace {

// An open-topped box [x0, x0+a] x [y0, y0+b] x [-t, 0], hand-built, normals out of the body.
meshes::PanelMesh open_box(double x0, double y0, double a, double b, double t) {
  meshes::PanelMesh m;
  m.component_names = {"box"};
  auto v = [&](double x, double y, double z) {
    m.vertices.emplace_back(x, y, z);
    return static_cast<int>(m.vertices.size()) - 1;
  };
  const int p000 = v(x0, y0, -t), p100 = v(x0 + a, y0, -t), p110 = v(x0 + a, y0 + b, -t), p010 = v(x0, y0 + b, -t);
  const int q000 = v(x0, y0, 0), q100 = v(x0 + a, y0, 0), q110 = v(x0 + a, y0 + b, 0), q010 = v(x0, y0 + b, 0);
  m.panels = {{{p000, p010, p110, p100}, 0},   // bottom, normal -z
              {{p000, p100, q100, q000}, 0},   // y = y0, normal -y
              {{p100, p110, q110, q100}, 0},   // x = x0 + a, normal +x
              {{p110, p010, q010, q110}, 0},   // y = y0 + b, normal +y
              {{p010, p000, q000, q010}, 0}};  // x = x0, normal -x
  return m;
}

TEST(Hydrostatics, OpenBoxIntegralsAreExact) {
  const double x0 = 1.0, y0 = -2.0, a = 3.0, b = 2.0, t = 1.5;
  const auto h = meshes::compute_hydrostatics(open_box(x0, y0, a, b, t), Eigen::Vector3d(0.5, 0.25, 0.0));
  EXPECT_DOUBLE_EQ(h.volume, a * b * t);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(h.volume_xyz[k], a * b * t, 1e-12);
  EXPECT_NEAR(h.cob.x(), x0 + a / 2, 1e-12);
  EXPECT_NEAR(h.cob.y(), y0 + b / 2, 1e-12);
  EXPECT_NEAR(h.cob.z(), -t / 2, 1e-12);
  EXPECT_NEAR(h.waterplane_area, a * b, 1e-12);
  EXPECT_NEAR(h.waterplane_centroid.x(), x0 + a / 2, 1e-12);
  EXPECT_NEAR(h.waterplane_centroid.y(), y0 + b / 2, 1e-12);
  // Second moments about (0.5, 0.25): centroidal + parallel axis.
  const double dx = x0 + a / 2 - 0.5, dy = y0 + b / 2 - 0.25;
  EXPECT_NEAR(h.waterplane_ixx, a * b * b * b / 12 + a * b * dy * dy, 1e-12);
  EXPECT_NEAR(h.waterplane_iyy, b * a * a * a / 12 + a * b * dx * dx, 1e-12);
  EXPECT_NEAR(h.waterplane_ixy, a * b * dx * dy, 1e-12);
  EXPECT_NEAR(h.wetted_area, a * b + 2 * t * (a + b), 1e-12);
}

TEST(Hydrostatics, ReversedNormalsGiveNegativeVolume) {
  auto m = open_box(0, 0, 1, 1, 1);
  for (auto& p : m.panels) std::swap(p.vertex[1], p.vertex[3]);
  EXPECT_NEAR(meshes::compute_hydrostatics(m, Eigen::Vector3d::Zero()).volume, -1.0, 1e-12);
}

TEST(Hydrostatics, ComponentSelection) {
  auto m = open_box(0, 0, 1, 1, 1);
  auto other = open_box(5, 0, 2, 1, 1);
  other.component_names = {"second"};
  m.append(other);
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  EXPECT_NEAR(meshes::compute_hydrostatics(m, origin, 0).volume, 1.0, 1e-12);
  EXPECT_NEAR(meshes::compute_hydrostatics(m, origin, 1).volume, 2.0, 1e-12);
  const auto total = meshes::compute_hydrostatics(m, origin);
  EXPECT_NEAR(total.volume, 3.0, 1e-12);
  EXPECT_NEAR(total.cob.x(), (0.5 * 1 + 6.0 * 2) / 3, 1e-12);
}

}  // namespace

namespace {

// The real WAMIT hydrostatics of the OC3-Hywind spar (../shared/data/oc3/Spar.hst, ULEN = 1,
// nondimensionalised by ρg): C33 = A_wp, C44 = C55 = ∬y² dA + V z_B. WAMIT's own mesh differs
// from ours, so the two agree to its discretization (~0.2 %), not to round-off.
TEST(Hydrostatics, Oc3SparMatchesWamitHst) {
  const auto data = test::shared_data();
  if (data.empty()) GTEST_SKIP() << "../shared/data is absent";
  std::ifstream in(data / "oc3/Spar.hst");
  ASSERT_TRUE(in);
  double c[7][7] = {};
  int i, j;
  double value;
  while (in >> i >> j >> value) c[i][j] = value;
  const auto s = meshes::load_substructure(test::source_dir() / "examples/oc3/substructure.yaml");
  const auto h = meshes::compute_hydrostatics(meshes::build_mesh(s).stored, s.reference_point);
  EXPECT_LT(test::relative_error(h.waterplane_area, c[3][3]), 3e-3) << h.waterplane_area << " vs " << c[3][3];
  EXPECT_LT(test::relative_error(h.waterplane_ixx + h.volume * h.cob.z(), c[4][4]), 3e-3);
  EXPECT_LT(test::relative_error(h.waterplane_iyy + h.volume * h.cob.z(), c[5][5]), 3e-3);
}

}  // namespace
