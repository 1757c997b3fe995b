// The elastic catenary against independent routes: the OC3-Hywind lines at rest against the published
// pretension and linearised stiffness (Jonkman (2010), NREL/TP-500-47535, as carried by
// examples/oc3/regular.yaml: the three lines' vertical force 1.607e6 N, K11 = 41,180 N/m, K33 = 11,940
// N/m); the closed-form span against a numerical integration of the elastic catenary's ODE; the
// analytic Jacobian against finite differences in every regime.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "meshes/error.hpp"
#include "tdsim/mooring/catenary.hpp"

namespace {

// OC3 (the MAP++ deck in ../shared/data/oc3/openfast-inputs): 902.2 m of 77.7066 kg/m chain of
// 0.09 m, EA 384.243e6 N, C_B 0.001; anchors at 853.87 m radius, 320 m deep; fairleads at 5.2 m
// radius, 70 m below the water line.
tdsim::CatenaryLine oc3_line(double friction = 0.001) {
  const double weight = 9.80665 * (77.7066 - 1025.0 * 3.14159265358979 * 0.09 * 0.09 / 4.0);
  return {902.2, weight, 384.243e6, friction, true};
}
constexpr double oc3_span = 853.87 - 5.2, oc3_height = 320.0 - 70.0;

/// (l, h) of the line with fairlead tension (H, V) by integrating dx/ds = H/T + H/EA and
/// dz/ds = V(s)/T + V(s)/EA (unstretched arc length s, T = √(H² + V(s)²)) with Simpson's rule over
/// the suspended part; the seabed part (no friction) adds its stretched length.
Eigen::Vector2d integrated_span(const tdsim::CatenaryLine& line, double H, double V) {
  const double suspended = line.anchored_on_seabed ? std::min(line.length, V / line.weight) : line.length;
  const double v_low = V - line.weight * suspended;
  const int n = 20000;
  const double ds = suspended / n;
  Eigen::Vector2d span = Eigen::Vector2d::Zero();
  for (int k = 0; k <= n; ++k) {
    const double vs = v_low + line.weight * k * ds, t = std::hypot(H, vs);
    const double weight = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    span += weight * ds / 3.0 * Eigen::Vector2d(H / t + H / line.axial_stiffness, vs / t + vs / line.axial_stiffness);
  }
  span[0] += (line.length - suspended) * (1.0 + H / line.axial_stiffness);
  return span;
}

}  // namespace

TEST(Catenary, Oc3LinesAtRestHaveThePublishedPretensionAndStiffness) {
  const auto s = tdsim::solve_catenary(oc3_line(), oc3_span, oc3_height);
  EXPECT_NEAR(3.0 * s.vertical, 1.607e6, 0.002 * 1.607e6);
  EXPECT_GT(s.seabed_length, 0.0);
  // Three lines at 0°, 120°, 240°: Σcos² = Σsin² = 3/2 of the in-plane ∂H/∂l and the transverse H/l.
  const Eigen::Matrix2d stiffness = s.jacobian.inverse();
  EXPECT_NEAR(1.5 * (stiffness(0, 0) + s.horizontal / oc3_span), 41180.0, 0.005 * 41180.0);
  EXPECT_NEAR(3.0 * stiffness(1, 1), 11940.0, 0.005 * 11940.0);
  // The anchor holds H less the seabed friction of the resting part.
  EXPECT_NEAR(s.anchor_horizontal, s.horizontal - 0.001 * oc3_line().weight * s.seabed_length, 1e-6);
  // Warm-started from its own answer it stays there.
  const auto again = tdsim::solve_catenary(oc3_line(), oc3_span, oc3_height, Eigen::Vector2d(s.horizontal, s.vertical));
  EXPECT_LE(again.iterations, 2);
  EXPECT_NEAR(again.horizontal, s.horizontal, 1e-6 * s.horizontal);
}

TEST(Catenary, ClosedFormSpanIsTheIntegratedOne) {
  // OC3 without friction (part on the seabed), and a fully suspended line between two points.
  const auto seabed = oc3_line(0.0);
  const auto s = tdsim::solve_catenary(seabed, oc3_span, oc3_height);
  EXPECT_LT((integrated_span(seabed, s.horizontal, s.vertical) - Eigen::Vector2d(oc3_span, oc3_height)).norm(), 1e-6);
  const tdsim::CatenaryLine hanging{400.0, 1000.0, 1.0e8, 0.0, false};
  const auto f = tdsim::solve_catenary(hanging, 300.0, 200.0);
  EXPECT_LT((integrated_span(hanging, f.horizontal, f.vertical) - Eigen::Vector2d(300.0, 200.0)).norm(), 1e-6);
  EXPECT_NEAR(f.anchor_vertical, f.vertical - 1000.0 * 400.0, 1e-6);
}

TEST(Catenary, JacobianIsTheFiniteDifferenceInEveryRegime) {
  const auto line = oc3_line(0.3);  // strong friction: the seabed tension reaches zero (λ > 0) at low H
  for (const Eigen::Vector2d& hv : {Eigen::Vector2d(7.4e5, 5.4e5), Eigen::Vector2d(5.0e4, 3.0e5),
                                    Eigen::Vector2d(7.4e5, 7.0e5)}) {  // seabed, seabed with λ > 0, suspended
    const auto at = tdsim::catenary_span(line, hv[0], hv[1]);
    Eigen::Matrix2d numeric;
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d e = Eigen::Vector2d::Zero();
      e[j] = 1e-3 * hv[j];
      numeric.col(j) = (tdsim::catenary_span(line, hv[0] + e[0], hv[1] + e[1]).span -
                        tdsim::catenary_span(line, hv[0] - e[0], hv[1] - e[1]).span) /
                       (2.0 * e[j]);
    }
    EXPECT_LT((at.jacobian - numeric).norm(), 1e-5 * at.jacobian.norm()) << hv.transpose();
  }
}

TEST(Catenary, SlackAndVerticalLinesHangStraightDown) {
  // Slack: an L shape, the hanging part's stretched length the height, h = V/w + V²/(2 w EA).
  const auto line = oc3_line();
  const auto slack = tdsim::solve_catenary(line, 600.0, oc3_height);
  EXPECT_TRUE(slack.slack);
  EXPECT_EQ(slack.horizontal, 0.0);
  const double v = slack.vertical, w = line.weight;
  EXPECT_NEAR(v / w + v * v / (2.0 * w * line.axial_stiffness), oc3_height, 1e-9 * oc3_height);
  EXPECT_NEAR(slack.seabed_length, line.length - v / w, 1e-9);
  // Suspended and vertical: the integrated ODE at the solved (H, V) gives back the tiny span.
  const tdsim::CatenaryLine hanging{400.0, 1000.0, 1.0e8, 0.0, false};
  const auto vertical = tdsim::solve_catenary(hanging, 1e-5, 401.5);  // its own weight stretches it 0.8 m
  const Eigen::Vector2d span = integrated_span(hanging, vertical.horizontal, vertical.vertical);
  EXPECT_NEAR(span[0], 1e-5, 1e-9);
  EXPECT_NEAR(span[1], 401.5, 1e-6);
  EXPECT_THROW(tdsim::solve_catenary(hanging, 1e-5, 400.5), meshes::Error);  // slack: would push its lower end
  EXPECT_THROW(tdsim::solve_catenary(line, -1.0, oc3_height), meshes::InputError);
}

TEST(Catenary, ProfileRunsFromTheLowerEndToTheSpan) {
  // Seabed with friction reaching zero tension (λ > 0), without, fully suspended and slack: the
  // profile starts at the lower end, ends at the solved span and stretches monotonically.
  const tdsim::CatenaryLine suspended{400.0, 1000.0, 1.0e8, 0.0, false};
  const struct {
    tdsim::CatenaryLine line;
    double l, h;
  } cases[] = {{oc3_line(0.3), oc3_span, oc3_height},
               {oc3_line(0.0), oc3_span, oc3_height},
               {suspended, 300.0, 200.0},
               {oc3_line(), 600.0, oc3_height}};
  for (const auto& c : cases) {
    const auto s = tdsim::solve_catenary(c.line, c.l, c.h);
    EXPECT_LT(tdsim::catenary_profile(c.line, s, 0.0).norm(), 1e-9);
    EXPECT_LT((tdsim::catenary_profile(c.line, s, c.line.length) - Eigen::Vector2d(c.l, c.h)).norm(), 1e-6 * c.l);
    // Between nodes a chord is never longer than the stretched arc (at most the top tension's strain).
    const double strain = std::hypot(s.horizontal, s.vertical) / c.line.axial_stiffness;
    for (int k = 0; k < 100; ++k) {
      const double a = c.line.length * k / 100.0, b = c.line.length * (k + 1) / 100.0;
      const double chord = (tdsim::catenary_profile(c.line, s, b) - tdsim::catenary_profile(c.line, s, a)).norm();
      EXPECT_LE(chord, (b - a) * (1.0 + strain) * (1.0 + 1e-9));
    }
  }
}
