// The infinite-depth Green function against independent routes: tabulated values of E₁, a direct
// principal-value quadrature of the defining integral, the far-field series, finite differences; the
// table the solver reads against the adaptive quadrature.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include "bemgen/green_function.hpp"

namespace {

using bemgen::Complex;

// Gauss–Legendre nodes and weights on [−1, 1] by Newton's method on Pₙ, independent of the library.
struct GaussLegendre {
  std::vector<double> x, w;
  explicit GaussLegendre(int n) {
    for (int i = 0; i < n; ++i) {
      double t = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = t;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (t * p1 - p0) / (t * t - 1);
        const double step = p1 / dp;
        t -= step;
        if (std::abs(step) < 1e-16) break;
      }
      x.push_back(t);
      w.push_back(2.0 / ((1 - t * t) * dp * dp));
    }
  }
};

double integrate(const std::function<double(double)>& f, double a, double b, int pieces) {
  static const GaussLegendre rule(24);
  double sum = 0.0;
  const double h = (b - a) / pieces;
  for (int p = 0; p < pieces; ++p) {
    const double c = a + (p + 0.5) * h;
    for (std::size_t k = 0; k < rule.x.size(); ++k) sum += 0.5 * h * rule.w[k] * f(c + 0.5 * h * rule.x[k]);
  }
  return sum;
}

// PV ∫₀^∞ e^{−tY} J_n(tX)/(t − 1) dt straight from the definition: the pole is removed by
// subtracting its residue over [0, 2] (where PV ∫ dt/(t − 1) = 0), the tail decays like e^{−tY}.
double direct(int n, double X, double Y) {
  const auto g = [=](double t) { return std::exp(-t * Y) * std::cyl_bessel_j(double(n), t * X); };
  const double at_pole = g(1.0);
  const double near = integrate([&](double t) { return (g(t) - at_pole) / (t - 1); }, 0.0, 2.0, 16);
  const double end = 2.0 + 40.0 / Y;
  const int pieces = static_cast<int>((end - 2.0) * (1.0 + X) / 2.0) + 4;
  return near + integrate([&](double t) { return g(t) / (t - 1); }, 2.0, end, pieces);
}

TEST(GreenFunction, ExponentialIntegralKnownValues) {
  // Abramowitz & Stegun table 5.1: E₁(1) = 0.219383934395520, E₁(0.5) = 0.559773594776161,
  // Ei(1) = 1.89511781635594 (so Re E₁(−1 ± i0) = −Ei(1)), E₁(5) = 1.14829559127532e-3.
  EXPECT_NEAR((std::exp(-1.0) * bemgen::exp_e1(1.0)).real(), 0.219383934395520, 1e-14);
  EXPECT_NEAR((std::exp(-0.5) * bemgen::exp_e1(0.5)).real(), 0.559773594776161, 1e-14);
  EXPECT_NEAR((std::exp(1.0) * bemgen::exp_e1(Complex(-1.0, 1e-300))).real(), -1.89511781635594, 1e-13);
  EXPECT_NEAR((std::exp(-5.0) * bemgen::exp_e1(5.0)).real(), 1.14829559127532e-3, 1e-16);
}

TEST(GreenFunction, ExponentialIntegralBranchesAgree) {
  // Evaluate on circles that cross the switches between series, continued fraction and asymptotics.
  for (double r : {1.9, 2.1, 8.0, 39.0, 41.0, 80.0}) {
    for (int k = 0; k <= 24; ++k) {
      const double angle = -std::numbers::pi * 0.999 + k * 2 * std::numbers::pi * 0.999 / 24;
      const Complex z = std::polar(r, angle);
      // d/dz [e^z E₁(z)] = e^z E₁(z) − 1/z: check by a centred difference.
      const Complex h(1e-5 * r, 0.0);
      const Complex derivative = (bemgen::exp_e1(z + h) - bemgen::exp_e1(z - h)) / (2.0 * h);
      EXPECT_LT(std::abs(derivative - (bemgen::exp_e1(z) - 1.0 / z)), 1e-6 * (1 + std::abs(bemgen::exp_e1(z))))
          << "z = " << z;
    }
  }
}

TEST(GreenFunction, WaveIntegralsMatchTheDefinition) {
  for (double X : {0.0, 0.05, 0.5, 1.0, 3.0, 8.0, 20.0}) {
    for (double Y : {0.3, 1.0, 2.5, 6.0}) {
      const auto w = bemgen::wave_integrals_by_quadrature(X, Y);
      EXPECT_NEAR(w.F, direct(0, X, Y), 1e-8 * (1 + std::abs(w.F))) << "X " << X << " Y " << Y;
      EXPECT_NEAR(w.F1, direct(1, X, Y), 1e-8 * (1 + std::abs(w.F1))) << "X " << X << " Y " << Y;
    }
  }
}

TEST(GreenFunction, FarFieldSeriesMatchesTheIntegral) {
  // At and beyond the switch at ρ = 40, along rays from the free surface to the vertical.
  for (double rho : {32.0, 40.0, 60.0}) {
    for (double angle : {0.0, 0.02, 0.3, 0.8, 1.3, 1.5707}) {
      const double X = rho * std::cos(angle), Y = rho * std::sin(angle);
      const auto exact = bemgen::wave_integrals_by_quadrature(X, Y);
      const auto far = bemgen::wave_integrals_far_field(X, Y);
      EXPECT_NEAR(far.F, exact.F, 1e-9) << rho << " " << angle;
      EXPECT_NEAR(far.F1, exact.F1, 1e-9) << rho << " " << angle;
    }
  }
  // On the vertical through the source far below it, F(0, Y) = −e^{−Y} Ei(Y) (the defining integral
  // at X = 0, t = 1 + u), whose asymptotic series Σ n!/Y^{n+1} is good to ~1e-21 at Y ≥ 50
  // (Abramowitz & Stegun 5.1.51); F₁(0, Y) = 0 since J₁(0) = 0.
  for (double Y : {50.0, 80.0}) {
    double series = 0.0, term = 1.0 / Y;
    for (int n = 0; n < 40; ++n, term *= n / Y) series += term;
    for (const auto& w : {bemgen::wave_integrals(0.0, Y), bemgen::wave_integrals_far_field(0.0, Y)}) {
      EXPECT_NEAR(w.F, -series, 1e-15) << Y;
      EXPECT_EQ(w.F1, 0.0) << Y;
    }
    const auto fast = bemgen::wave_functions(0.0, Y);
    EXPECT_NEAR(fast.F, -series, 1e-15) << Y;
    EXPECT_EQ(fast.decay_j0, 0.0);
  }
  // Deep below the surface the direct quadrature converges fast: compare there too.
  const auto w = bemgen::wave_integrals(25.0, 45.0);
  EXPECT_NEAR(w.F, direct(0, 25.0, 45.0), 1e-9);
  EXPECT_NEAR(w.F1, direct(1, 25.0, 45.0), 1e-9);
}

// On the vertical (X = 0, a panel's own wave term and panels above one another) the integral is
// elementary, F(0, Y) = PV∫ e^{−tY}/(t − 1) dt = −e^{−Y} Ei(Y), on both sides of the switch at 40.
TEST(GreenFunction, OnTheVerticalIsTheExponentialIntegral) {
  for (double Y : {5.0, 30.0, 39.9, 40.1, 60.0, 200.0}) {
    const auto w = bemgen::wave_integrals(0.0, Y);
    const double exact = -std::exp(-Y) * std::expint(Y);
    EXPECT_NEAR(w.F, exact, 1e-9 * std::abs(exact)) << Y;
    EXPECT_EQ(w.F1, 0.0) << Y;
  }
}

// The fast composite rule the solver uses against the adaptive quadrature, over the whole range:
// on and near the free surface (Y/X down to 1e-9), at the origin's neighbourhood, far out.
TEST(GreenFunction, FastRuleMatchesTheAdaptiveQuadrature) {
  double worst = 0.0;
  for (double X : {0.0, 1e-4, 0.01, 0.3, 1.0, 2.7, 6.0, 11.0, 19.0, 27.0, 33.0, 39.0}) {
    for (double Y : {0.0, 1e-9, 1e-6, 1e-4, 1e-3, 0.01, 0.05, 0.2, 0.7, 1.5, 4.0, 9.0, 20.0, 38.0}) {
      if (X == 0.0 && Y == 0.0) continue;
      const auto fast = bemgen::wave_integrals(X, Y), exact = bemgen::wave_integrals_by_quadrature(X, Y);
      worst = std::max({worst, std::abs(fast.F - exact.F) / (1 + std::abs(exact.F)),
                        std::abs(fast.F1 - exact.F1) / (1 + std::abs(exact.F1))});
      EXPECT_NEAR(fast.F, exact.F, 1e-7 * (1 + std::abs(exact.F))) << "X " << X << " Y " << Y;
      EXPECT_NEAR(fast.F1, exact.F1, 1e-7 * (1 + std::abs(exact.F1))) << "X " << X << " Y " << Y;
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

// The table against the adaptive quadrature (an independent route: its own θ-substitution and
// Gauss–Kronrod bisection) at random points of every regime: the log-singular origin, the free
// surface Y/X → 0, the vertical X → 0, the far field beyond the switch at ρ = 40, cells' edges.
TEST(GreenFunction, TableMatchesTheAdaptiveQuadrature) {
  std::mt19937 random(20261213);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<std::pair<double, double>> points;
  for (int k = 0; k < 4000; ++k) {
    const double rho = std::pow(10.0, -6.0 + 7.8 * uniform(random));  // 1e-6 … 63
    double angle = 0.5 * std::numbers::pi * uniform(random);
    if (k % 4 == 1) angle = std::pow(10.0, -10.0 + 9.0 * uniform(random));                           // free surface
    if (k % 4 == 2) angle = 0.5 * std::numbers::pi - std::pow(10.0, -10.0 + 9.0 * uniform(random));  // vertical
    points.emplace_back(rho * std::cos(angle), rho * std::sin(angle));
  }
  for (int band = 1; band <= 21; ++band) {  // both sides of every multiple of 2 in ρ (bands, ρ = 40 switch)
    for (double side : {-1e-9, 1e-9}) {
      for (double angle : {0.0, 1e-5, 0.03, 0.2, 0.7, 1.2, 1.5707}) {
        const double rho = 2.0 * band + side;
        points.emplace_back(rho * std::cos(angle), rho * std::sin(angle));
      }
    }
  }
  double worst = 0.0, worst_bessel = 0.0;
  for (const auto& [X, Y] : points) {
    const auto fast = bemgen::wave_functions(X, Y);
    const auto exact = bemgen::wave_integrals_by_quadrature(X, Y);
    const double scale_F = std::max(1.0, std::abs(exact.F)), scale_F1 = std::max(1.0, std::abs(exact.F1));
    worst = std::max({worst, std::abs(fast.F - exact.F) / scale_F, std::abs(fast.F1 - exact.F1) / scale_F1});
    EXPECT_NEAR(fast.F, exact.F, 2e-8 * scale_F) << "X " << X << " Y " << Y;
    EXPECT_NEAR(fast.F1, exact.F1, 2e-8 * scale_F1) << "X " << X << " Y " << Y;
    const double decay = std::exp(-Y);
    worst_bessel = std::max({worst_bessel, std::abs(fast.decay_j0 - decay * std::cyl_bessel_j(0.0, X)),
                             std::abs(fast.decay_j1 - decay * std::cyl_bessel_j(1.0, X))});
  }
  EXPECT_LT(worst_bessel, 1e-8);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(GreenFunction, GradientIsTheDerivativeOfTheValue) {
  const double K = 0.7;
  const Eigen::Vector3d xi(0.3, -0.2, -0.8);
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(1.1, 0.4, -0.3), Eigen::Vector3d(-3.0, 2.0, -0.05),
                                   Eigen::Vector3d(0.3, -0.2, -2.5), Eigen::Vector3d(40.0, 30.0, -1.0)}) {
    const auto t = bemgen::infinite_depth_wave_term(x, xi, K);
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-5;
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(k) * h;
      const Complex fd = (bemgen::infinite_depth_wave_term(x + e, xi, K).value -
                          bemgen::infinite_depth_wave_term(x - e, xi, K).value) /
                         (2 * h);
      EXPECT_LT(std::abs(fd - t.gradient[k]), 1e-6 * (1 + std::abs(t.gradient[k]))) << x.transpose() << " " << k;
    }
  }
}

TEST(GreenFunction, SymmetricInItsPoints) {
  const Eigen::Vector3d a(1.0, 2.0, -0.5), b(-0.4, 0.3, -1.7);
  EXPECT_LT(
      std::abs(bemgen::infinite_depth_wave_term(a, b, 1.3).value - bemgen::infinite_depth_wave_term(b, a, 1.3).value),
      1e-12);
}

}  // namespace
