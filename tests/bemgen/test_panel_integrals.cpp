// Exact Rankine panel integrals against closed forms and brute-force quadrature; their multipole
// expansion against the exact integrals.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "bemgen/panel_integrals.hpp"

namespace {

bemgen::FlatPanel square(double a) {  // side a in the plane z = −1, centred on the z axis, normal +z
  bemgen::FlatPanel p;
  p.vertex = {Eigen::Vector3d(-a / 2, -a / 2, -1), Eigen::Vector3d(a / 2, -a / 2, -1),
              Eigen::Vector3d(a / 2, a / 2, -1), Eigen::Vector3d(-a / 2, a / 2, -1)};
  return p;
}

// Midpoint rule on an n×n grid of a quadrilateral given by its bilinear map (exact for flat ones).
bemgen::SourceIntegral brute_force(const bemgen::FlatPanel& p, const Eigen::Vector3d& x, int n) {
  bemgen::SourceIntegral s;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double u = (i + 0.5) / n, v = (j + 0.5) / n;
      const Eigen::Vector3d point =
          (1 - u) * (1 - v) * p.vertex[0] + u * (1 - v) * p.vertex[1] + u * v * p.vertex[2] + (1 - u) * v * p.vertex[3];
      const Eigen::Vector3d du = (1 - v) * (p.vertex[1] - p.vertex[0]) + v * (p.vertex[2] - p.vertex[3]);
      const Eigen::Vector3d dv = (1 - u) * (p.vertex[3] - p.vertex[0]) + u * (p.vertex[2] - p.vertex[1]);
      const double area = du.cross(dv).norm() / (n * n);
      const Eigen::Vector3d d = x - point;
      s.potential += area / d.norm();
      s.gradient -= area * d / std::pow(d.norm(), 3);
    }
  }
  return s;
}

TEST(PanelIntegrals, SelfPotentialOfASquare) {
  // From the centre of a square of side a: ∫ dS/r = 4a ln(1 + √2).
  const auto s = bemgen::rankine_source(square(2.0), Eigen::Vector3d(0, 0, -1), true);
  EXPECT_NEAR(s.potential, 8.0 * std::log(1 + std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(s.gradient.z(), -2 * std::numbers::pi, 1e-12);  // the jump towards the normal side
  EXPECT_NEAR(s.gradient.head<2>().norm(), 0.0, 1e-12);
}

TEST(PanelIntegrals, MatchesBruteForceNearAndFar) {
  // A skewed quad in a tilted plane.
  const Eigen::Vector3d origin(0, 0, -1), e1 = Eigen::Vector3d(1, 0.1, -0.2).normalized();
  const Eigen::Vector3d e2 = Eigen::Vector3d(0.3, 1, -0.4).cross(e1).cross(e1).normalized() * -1.0;
  bemgen::FlatPanel p;
  p.vertex = {origin, origin + 1.2 * e1 + 0.1 * e2, origin + 1.0 * e1 + 0.9 * e2, origin - 0.1 * e1 + 0.8 * e2};
  const Eigen::Vector3d normal = (p.vertex[2] - p.vertex[0]).cross(p.vertex[3] - p.vertex[1]).normalized();
  for (const Eigen::Vector3d& local : {Eigen::Vector3d(0.5, 0.4, 0.3), Eigen::Vector3d(2.0, -1.0, 0.5),
                                       Eigen::Vector3d(0.4, 0.5, -0.3), Eigen::Vector3d(8.0, 5.0, -3.0)}) {
    const Eigen::Vector3d x = origin + local.x() * e1 + local.y() * e2 + local.z() * normal;
    const auto exact = bemgen::rankine_source(p, x), brute = brute_force(p, x, 600);
    EXPECT_NEAR(exact.potential, brute.potential, 1e-5 * brute.potential) << x.transpose();
    EXPECT_LT((exact.gradient - brute.gradient).norm(), 1e-4 * brute.gradient.norm()) << x.transpose();
  }
}

TEST(PanelIntegrals, TrianglesAndOrientation) {
  bemgen::FlatPanel t;
  t.vertex_count = 3;
  t.vertex = {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, -1), Eigen::Vector3d(0, 1, -1), Eigen::Vector3d::Zero()};
  bemgen::FlatPanel reversed = t;
  std::swap(reversed.vertex[1], reversed.vertex[2]);
  const Eigen::Vector3d x(0.7, 0.6, -0.4);
  const auto a = bemgen::rankine_source(t, x), b = bemgen::rankine_source(reversed, x);
  EXPECT_NEAR(a.potential, b.potential, 1e-13);  // the potential does not depend on the vertex order
  EXPECT_LT((a.gradient - b.gradient).norm(), 1e-13);
  // Far away the panel is a point source of its area.
  const Eigen::Vector3d far(40, -30, -20), c(1.0 / 3, 1.0 / 3, -1);
  EXPECT_NEAR(bemgen::rankine_source(t, far).potential, 0.5 / (far - c).norm(), 1e-5);  // + O((L/R)²)
}

TEST(PanelIntegrals, MomentsOfASquare) {
  // Side a: ∫ x² dS = ∫ y² dS = a⁴/12, no product moments, centroid at the centre.
  const auto m = bemgen::panel_moments(square(2.0));
  EXPECT_NEAR(m.area, 4.0, 1e-14);
  EXPECT_LT((m.centroid - Eigen::Vector3d(0, 0, -1)).norm(), 1e-14);
  EXPECT_LT((m.second - Eigen::Vector3d(16.0 / 12, 16.0 / 12, 0).asDiagonal().toDenseMatrix()).norm(), 1e-13);
  EXPECT_NEAR(m.radius, std::sqrt(2.0), 1e-14);
  for (const auto& t : m.third) EXPECT_LT(t.norm(), 1e-13);  // centrally symmetric
}

// The far-field expansion against the exact integrals beyond kRankineExpansionRadii, in every
// direction, for a skewed quadrilateral, a trapezoid and a triangle (nonzero third moments):
// within 1e-5, potential and gradient.
TEST(PanelIntegrals, ExpansionMatchesTheExactIntegralFarAway) {
  bemgen::FlatPanel skewed, trapezoid, triangle;
  const Eigen::Vector3d origin(0, 0, -1), e1 = Eigen::Vector3d(1, 0.1, -0.2).normalized();
  const Eigen::Vector3d e2 = Eigen::Vector3d(0.3, 1, -0.4).cross(e1).cross(e1).normalized();
  skewed.vertex = {origin, origin + 1.2 * e1 + 0.1 * e2, origin + 1.0 * e1 + 0.9 * e2, origin - 0.1 * e1 + 0.8 * e2};
  trapezoid.vertex = {Eigen::Vector3d(0, 0, -2), Eigen::Vector3d(1, 0, -2), Eigen::Vector3d(0.7, 0, -1),
                      Eigen::Vector3d(0.3, 0, -1)};
  triangle.vertex_count = 3;
  triangle.vertex = {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, -1), Eigen::Vector3d(0, 1, -1.5),
                     Eigen::Vector3d::Zero()};
  double worst = 0.0;
  for (const auto& panel : {skewed, trapezoid, triangle}) {
    const auto m = bemgen::panel_moments(panel);
    for (double radii : {bemgen::kRankineExpansionRadii, 20.0, 40.0}) {
      for (int k = 0; k < 200; ++k) {  // a spiral of directions over the sphere
        const double z = -1.0 + (k + 0.5) / 100.0, phi = k * 2.399963;
        const Eigen::Vector3d direction(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
        const Eigen::Vector3d x = m.centroid + radii * m.radius * direction;
        const auto exact = bemgen::rankine_source(panel, x), expanded = bemgen::rankine_source_expanded(m, x);
        const double error = std::max(std::abs(expanded.potential - exact.potential) / exact.potential,
                                      (expanded.gradient - exact.gradient).norm() / exact.gradient.norm());
        worst = std::max(worst, error);
        EXPECT_LT(error, 1e-5) << radii << " radii, direction " << direction.transpose();
      }
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

}  // namespace
