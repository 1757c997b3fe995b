// The finite-depth Green function against routes nobody here tuned: the dispersion relations
// themselves, John's (1950) eigenfunction series against the wavenumber integral where both hold,
// the deep-water function (green_function.hpp) as h → ∞, the seabed and free-surface conditions,
// finite differences of the value, and reciprocity. Lengths in m, K in 1/m.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "bemgen/finite_depth_green.hpp"

namespace {

using bemgen::Complex;
using bemgen::FiniteDepthGreen;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The Rankine parts FiniteDepthGreen leaves to the caller: 1/r + s/r₁ + 1/r₂ and their x-gradient.
struct Rankine {
  double value;
  Vector3d gradient;
};
Rankine rankine_parts(const Vector3d& x, const Vector3d& xi, double h, double image_sign) {
  Rankine sum{0.0, Vector3d::Zero()};
  const std::pair<Vector3d, double> sources[] = {
      {xi, 1.0}, {{xi.x(), xi.y(), -xi.z()}, image_sign}, {{xi.x(), xi.y(), -2.0 * h - xi.z()}, 1.0}};
  for (const auto& [p, s] : sources) {
    const Vector3d d = x - p;
    sum.value += s / d.norm();
    sum.gradient -= s * d / std::pow(d.norm(), 3);
  }
  return sum;
}

// The whole G and its gradient.
bemgen::WaveTerm total(const FiniteDepthGreen& g, const Vector3d& x, const Vector3d& xi, double h) {
  auto t = g.wave_term(x, xi);
  const auto r = rankine_parts(x, xi, h, g.image_sign());
  t.value += r.value;
  t.gradient += r.gradient.cast<Complex>();
  return t;
}

double difference(const bemgen::WaveTerm& a, const bemgen::WaveTerm& b) {
  return std::max(std::abs(a.value - b.value), (a.gradient - b.gradient).cwiseAbs().maxCoeff());
}
double size(const bemgen::WaveTerm& a) { return std::max(std::abs(a.value), a.gradient.cwiseAbs().maxCoeff()); }

TEST(FiniteDepthGreen, WavenumbersSolveTheDispersionRelations) {
  const double h = 7.0;
  for (double Kh : {1e-3, 0.05, 0.5, 2.0, 30.0, 400.0}) {
    const double K = Kh / h, k0 = bemgen::finite_depth_wavenumber(K, h);
    EXPECT_NEAR(k0 * std::tanh(k0 * h), K, 1e-13 * K) << Kh;
    const auto kn = bemgen::evanescent_wavenumbers(K, h, 40);
    for (int n = 1; n <= 40; ++n) {
      const double u = kn[n - 1] * h;
      EXPECT_GT(u, (n - 0.5) * kPi);
      EXPECT_LT(u, n * kPi);
      EXPECT_NEAR(u * std::sin(u) + Kh * std::cos(u), 0.0, 1e-11 * (u + Kh)) << Kh << " n " << n;
    }
  }
  // Shallow water: u = k₀h from u tanh u = Kh ≈ u² − u⁴/3, so u ≈ √(Kh)(1 + Kh/6); deep: k₀ → K.
  EXPECT_NEAR(bemgen::finite_depth_wavenumber(1e-6, 10.0), std::sqrt(1e-7) * (1 + 1e-5 / 6), 1e-9 * std::sqrt(1e-7));
  EXPECT_NEAR(bemgen::finite_depth_wavenumber(5.0, 10.0), 5.0, 1e-14);
}

// Points in a layer of depth h = 10 m, from the free surface to the seabed.
std::vector<double> depths(double h) { return {-1e-3 * h, -0.05 * h, -0.3 * h, -0.7 * h, -0.98 * h, -h}; }

TEST(FiniteDepthGreen, NearAndFarRepresentationsAgree) {
  const double h = 10.0;
  double worst = 0.0;
  for (double Kh : {0.0, 0.02, 0.4, 1.0, 3.0, 12.0, kInf}) {
    const FiniteDepthGreen g(Kh / h, h);
    for (double R : {0.3 * h, 0.5 * h, 0.9 * h, 1.7 * h}) {
      for (double z : depths(h)) {
        for (double zeta : depths(h)) {
          const Vector3d x(0.6 * R, 0.8 * R, z), xi(0.0, 0.0, zeta);
          const auto near = g.near_field(x, xi), far = g.far_field(x, xi);
          const auto whole = total(g, x, xi, h);
          const double error = difference(near, far) / size(whole);
          worst = std::max(worst, error);
          // The near form calls the deep-water function, read from its table (1e-8 of max(1, |F|)):
          // relative to G, which has decayed at large KR, that is up to ~2e-6 (at R = 1.7h, past the
          // switch to the far form at h/2; 6e-7 at the switch).
          EXPECT_LT(error, 2.5e-6) << "Kh " << Kh << " R " << R << " z " << z << " zeta " << zeta;
        }
      }
    }
  }
  std::printf("near vs far: worst relative difference %.2e\n", worst);
}

TEST(FiniteDepthGreen, ImaginaryPartIsJohnsPropagatingMode) {
  // Im G = −2π (k₀² − K²)/(h(k₀² − K²) + K) cosh k₀(z+h) cosh k₀(ζ+h) J₀(k₀R) (John 1950, e^{iωt}).
  const double h = 10.0;
  for (double Kh : {0.1, 1.0, 5.0}) {
    const double K = Kh / h;
    const FiniteDepthGreen g(K, h);
    const double k0 = g.wavenumber();
    for (double R : {0.2, 3.0, 12.0}) {
      const Vector3d x(R, 0.0, -2.0), xi(0.0, 0.0, -6.5);
      const double john = -2.0 * kPi * (k0 * k0 - K * K) / (h * (k0 * k0 - K * K) + K) * std::cosh(k0 * (x.z() + h)) *
                          std::cosh(k0 * (xi.z() + h)) * std::cyl_bessel_j(0.0, k0 * R);
      EXPECT_NEAR(g.wave_term(x, xi).value.imag(), john, 1e-11 * std::abs(john) + 1e-15) << Kh << " " << R;
    }
  }
}

TEST(FiniteDepthGreen, TendsToDeepWaterAsDepthGrows) {
  // G_h − G_∞ is dominated, for large h, by the low-wavenumber part of the seabed images,
  // ~1/(2Kh²): the differences must fall like 1/h² and reach 1e-6 by Kh = 2000.
  const double K = 0.8;
  const std::pair<Vector3d, Vector3d> pairs[] = {{{0.3, 0.1, -0.4}, {-0.2, 0.5, -1.1}},
                                                 {{2.0, -1.0, -0.05}, {0.0, 0.0, -0.02}},
                                                 {{0.0, 0.0, -3.0}, {0.0, 0.0, -1.0}},
                                                 {{6.0, 2.0, -1.5}, {0.0, 0.0, -0.7}}};
  for (const auto& [x, xi] : pairs) {
    const auto deep = bemgen::infinite_depth_wave_term(x, xi, K);
    std::vector<double> errors;
    for (double Kh : {50.0, 200.0, 2000.0}) {
      const double h = Kh / K;
      const FiniteDepthGreen g(K, h);
      auto finite = g.wave_term(x, xi);
      const Vector3d seabed(xi.x(), xi.y(), -2.0 * h - xi.z());
      finite.value += 1.0 / (x - seabed).norm();  // deep water has no seabed image
      finite.gradient -= ((x - seabed) / std::pow((x - seabed).norm(), 3)).cast<Complex>();
      errors.push_back(difference(finite, deep) / size(deep));
    }
    EXPECT_LT(errors[1], errors[0]);
    EXPECT_LT(errors[2], 1e-6) << x.transpose() << " / " << xi.transpose();
  }
}

TEST(FiniteDepthGreen, ZeroFrequencyIsTheLimitLessTheDivergentConstant) {
  // As K → 0, G + (2/h)(ln(k₀h/2) + γ) + iπ/h → G₀ (John's series at small K, against the K = 0
  // function): the propagating mode's −(π/h)(Y₀(k₀R) + iJ₀(k₀R)) expanded for small k₀R. The rest
  // vanishes like Kh.
  const double h = 10.0, gamma = std::numbers::egamma;
  const FiniteDepthGreen zero(0.0, h);
  EXPECT_EQ(zero.image_sign(), 1.0);
  const std::pair<Vector3d, Vector3d> pairs[] = {{{2.0, 1.0, -0.5}, {0.0, 0.0, -3.0}},
                                                 {{6.0, -3.0, -9.9}, {0.0, 0.0, -0.1}},
                                                 {{25.0, 4.0, -5.0}, {0.0, 0.0, -5.0}}};
  for (const auto& [x, xi] : pairs) {
    const auto limit = zero.far_field(x, xi);
    std::vector<double> errors;
    for (double Kh : {1e-3, 1e-4, 1e-5}) {
      const FiniteDepthGreen g(Kh / h, h);
      auto t = g.far_field(x, xi);
      t.value += 2.0 / h * (std::log(g.wavenumber() * h / 2.0) + gamma) + Complex(0.0, kPi / h);
      errors.push_back(difference(t, limit) / size(limit));
    }
    EXPECT_LT(errors[2], 2e-4) << x.transpose();
    EXPECT_LT(errors[2], 0.02 * errors[0]) << x.transpose();  // ~ Kh
  }
}

TEST(FiniteDepthGreen, SatisfiesTheSeabedAndFreeSurfaceConditions) {
  const double h = 10.0;
  for (double Kh : {0.0, 0.05, 1.0, 4.0, 25.0, kInf}) {
    const double K = Kh / h;
    const FiniteDepthGreen g(K, h);
    for (double R : {0.7, 3.0, 8.0, 22.0}) {
      for (double zeta : {-0.5, -4.0, -9.6}) {
        const Vector3d xi(0.0, 0.0, zeta);
        const auto bottom = total(g, {R, 0.0, -h}, xi, h), top = total(g, {0.0, R, 0.0}, xi, h);
        const double scale = size(bottom) + size(top);
        EXPECT_LT(std::abs(bottom.gradient.z()), 1e-8 * scale) << "Kh " << Kh << " R " << R << " zeta " << zeta;
        // φ_z = Kφ at z = 0 (φ_z = 0 for ω = 0, φ = 0 for ω = ∞).
        const Complex surface = std::isinf(K) ? top.value : top.gradient.z() - K * top.value;
        EXPECT_LT(std::abs(surface), 1e-8 * scale * (std::isinf(K) ? 1.0 : 1.0 + K))
            << "Kh " << Kh << " R " << R << " zeta " << zeta;
      }
    }
  }
}

TEST(FiniteDepthGreen, GradientIsTheDerivativeOfTheValueAndGIsReciprocal) {
  const double h = 12.0;
  for (double Kh : {0.0, 0.3, 2.0, 15.0, kInf}) {
    const FiniteDepthGreen g(Kh / h, h);
    const std::pair<Vector3d, Vector3d> pairs[] = {{{1.0, 0.5, -0.6}, {0.0, -0.3, -2.0}},
                                                   {{4.0, 3.0, -11.0}, {0.0, 0.0, -10.5}},
                                                   {{5.0, 1.0, -3.0}, {0.0, 0.0, -8.0}},   // across the switch
                                                   {{9.0, 7.0, -0.2}, {0.5, 0.0, -6.0}}};  // far
    for (const auto& [x, xi] : pairs) {
      const auto t = g.wave_term(x, xi);
      for (int c = 0; c < 3; ++c) {
        const Vector3d e = 1e-5 * Vector3d::Unit(c);
        const Complex fd = (g.wave_term(x + e, xi).value - g.wave_term(x - e, xi).value) / 2e-5;
        EXPECT_LT(std::abs(fd - t.gradient[c]), 1e-6 * size(t) + 1e-9) << "Kh " << Kh << " component " << c;
      }
      const Vector3d e = 1e-5 * Vector3d::UnitZ();
      const Complex fd_source = (g.wave_term(x, xi + e).value - g.wave_term(x, xi - e).value) / 2e-5;
      EXPECT_LT(std::abs(fd_source - t.source_dz), 1e-6 * size(t) + 1e-9) << "Kh " << Kh << " source depth";
      EXPECT_LT(std::abs(t.value - g.wave_term(xi, x).value), 1e-10 * std::abs(t.value)) << "Kh " << Kh;
    }
  }
}

TEST(FiniteDepthGreen, FastTermMatchesTheDirectRepresentations) {
  // wave_term (this frequency's tables within R < h/2, the series beyond) against the direct
  // wavenumber integral (near_field) and John's series (far_field) at random points of the layer,
  // with points crowded at the free surface, the seabed, R → 0, the switch R = h/2 and R ≫ h.
  const double h = 10.0;
  std::mt19937 random(4);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto depth_sample = [&] {
    const double u = unit(random);
    if (u < 0.2) return -h * 1e-3 * unit(random);          // at the free surface
    if (u < 0.4) return -h * (1.0 - 1e-3 * unit(random));  // at the seabed
    return -h * unit(random);
  };
  const auto distance_sample = [&] {
    const double u = unit(random);
    if (u < 0.15) return 1e-4 * h * unit(random);                 // R → 0
    if (u < 0.3) return h * (0.5 + 0.02 * (unit(random) - 0.5));  // the switch
    if (u < 0.4) return h * (0.5 + 4.0 * unit(random));           // far
    return 0.5 * h * unit(random);
  };
  for (double Kh : {0.0, 0.01, 0.2, 1.0, 2.5, 6.0, 20.0, 200.0, kInf}) {
    const FiniteDepthGreen g(Kh / h, h);
    double worst_value = 0.0, worst_gradient = 0.0;
    for (int sample = 0; sample < 1500; ++sample) {
      const double R = distance_sample(), angle = 2.0 * kPi * unit(random);
      const Vector3d x(R * std::cos(angle), R * std::sin(angle), depth_sample()), xi(0.0, 0.0, depth_sample());
      if (R < 1e-3 * h && x.z() > -1e-3 * h && xi.z() > -1e-3 * h) continue;  // both on the surface, aligned
      const auto fast = g.wave_term(x, xi);
      const auto direct = R < FiniteDepthGreen::kFarFieldDistance * h ? g.near_field(x, xi) : g.far_field(x, xi);
      const double value_error = std::abs(fast.value - direct.value) / std::max(std::abs(direct.value), 1.0 / h);
      Eigen::Vector4cd fast_gradient, direct_gradient;
      fast_gradient << fast.gradient, fast.source_dz;
      direct_gradient << direct.gradient, direct.source_dz;
      const double gradient_error = (fast_gradient - direct_gradient).cwiseAbs().maxCoeff() /
                                    std::max(direct_gradient.cwiseAbs().maxCoeff(), 1.0 / (h * h));
      worst_value = std::max(worst_value, value_error);
      worst_gradient = std::max(worst_gradient, gradient_error);
      ASSERT_LT(value_error, 1e-6) << "Kh " << Kh << " x " << x.transpose() << " xi " << xi.transpose();
      ASSERT_LT(gradient_error, 1e-6) << "Kh " << Kh << " x " << x.transpose() << " xi " << xi.transpose();
    }
    std::printf("Kh %g: fast vs direct, worst relative error %.2e (value), %.2e (gradient)\n", Kh, worst_value,
                worst_gradient);
  }
}

TEST(FiniteDepthGreen, CostPerEvaluation) {
  // Not a pass/fail test: records the cost of one value + gradient in both regimes.
  const double h = 20.0;
  const FiniteDepthGreen g(0.5, h);
  for (const double R : {2.0, 15.0}) {
    const int count = 2000;
    Complex sum = 0.0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < count; ++i) sum += g.wave_term({R, 0.001 * i, -1.0 - 0.001 * i}, {0.0, 0.0, -3.0}).value;
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    RecordProperty(R < h / 2 ? "near_field_microseconds" : "far_field_microseconds", std::to_string(us / count));
    std::printf("R = %g m: %.2f us per evaluation\n", R, us / count);
    EXPECT_TRUE(std::isfinite(sum.real()));
  }
}

}  // namespace
