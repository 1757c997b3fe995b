#include "bemgen/green_function.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace bemgen {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kEulerGamma = 0.57721566490153286061;

// E₁ by its power series, E₁(z) = −γ − ln z − Σ (−z)ⁿ / (n n!); fine for |z| up to ~45 off the
// positive real axis (near the negative axis the terms never cancel, E₁ grows like them).
Complex e1_series(Complex z) {
  Complex sum = 0.0, term = 1.0;
  for (int n = 1; n < 400; ++n) {
    term *= -z / double(n);
    const Complex add = term / double(n);
    sum += add;
    if (std::norm(add) < 1e-32 * std::norm(sum)) break;  // |·|² avoids hypot
  }
  return -kEulerGamma - std::log(z) - sum;
}

// e^z E₁(z) by the continued fraction 1/(z + 1 − 1²/(z + 3 − 2²/(z + 5 − ...))) (modified Lentz).
bool exp_e1_continued_fraction(Complex z, Complex& result) {
  constexpr double tiny = 1e-300;
  Complex b = z + 1.0, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 300; ++i) {
    const double a = -double(i) * double(i);
    b += 2.0;
    d = 1.0 / (a * d + b);
    c = b + a / c;
    const Complex delta = c * d;
    h *= delta;
    if (std::norm(delta - 1.0) < 1e-28) {
      result = h;
      return true;
    }
  }
  return false;
}

// The asymptotic series e^z E₁(z) ~ Σ (−1)ⁿ n! / z^{n+1}, valid for |arg z| < 3π/2 and large |z|.
Complex exp_e1_asymptotic(Complex z) {
  Complex sum = 0.0, term = 1.0 / z;
  for (int n = 0; n < 60; ++n) {
    sum += term;
    const Complex next = -term * double(n + 1) / z;
    if (std::norm(next) >= std::norm(term) || std::norm(next) < 1e-34 * std::norm(sum)) break;
    term = next;
  }
  return sum;
}

// 15-point Gauss–Kronrod rule with its embedded 7-point Gauss rule (QUADPACK's qk15 nodes).
constexpr std::array<double, 8> kKronrodNodes{0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                              0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                              0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                              0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kKronrodWeights{
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204, 0.104790010322250183839876322541518,
    0.140653259715525918745189590510238, 0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kGaussWeights{0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                              0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

// ∫ of a 2-vector function over [a, b], adaptively bisected until the Gauss–Kronrod difference
// falls below `tolerance`.
template <typename F>
Eigen::Vector2d integrate(const F& f, double a, double b, double tolerance, int depth = 0) {
  const double half = 0.5 * (b - a), centre = 0.5 * (a + b);
  Eigen::Vector2d kronrod = kKronrodWeights[7] * f(centre), gauss = kGaussWeights[3] * f(centre);
  for (int k = 0; k < 7; ++k) {
    const Eigen::Vector2d sum = f(centre - half * kKronrodNodes[k]) + f(centre + half * kKronrodNodes[k]);
    kronrod += kKronrodWeights[k] * sum;
    if (k % 2 == 1) gauss += kGaussWeights[k / 2] * sum;
  }
  kronrod *= half;
  gauss *= half;
  if ((kronrod - gauss).lpNorm<Eigen::Infinity>() <= tolerance || depth > 40) return kronrod;
  return integrate(f, a, centre, 0.5 * tolerance, depth + 1) + integrate(f, centre, b, 0.5 * tolerance, depth + 1);
}

// Beyond this ρ the far-field series is used.
constexpr double kFarField = 40.0;

// The integrand of F and F₁ in s, θ = π/2 − (π/2) s²: (π s Re w, π s cos θ Im w),
// w = e^{z} (E₁(z) + iπ), z = −Y + iX cos θ.
Eigen::Vector2d theta_integrand(double X, double Y, double s) {
  const double c = std::sin(0.5 * kPi * s * s);  // cos θ
  const Complex z(-Y, X * c);
  const Complex w = exp_e1(z) + Complex(0.0, kPi) * std::exp(z);
  return kPi * s * Eigen::Vector2d(w.real(), c * w.imag());
}

}  // namespace

// Far from the origin: F = −π e^{−Y} Y₀(X) − Σ n! Pₙ(Y/ρ)/ρ^{n+1} (asymptotic), and F₁ from its X-derivative.

WaveIntegrals wave_integrals_far_field(double X, double Y) {
  const double rho = std::hypot(X, Y), c = Y / rho;
  // Σ n! Pₙ(c)/ρ^{n+1} and its derivative in X, by the Legendre recurrence.
  double p_prev = 1.0, p = c, dp_prev = 0.0, dp = 1.0;  // Pₙ(c), dPₙ/dc
  double factorial = 1.0, power = 1.0 / rho;
  double sum = p_prev * power, dsum_dx = 0.0;
  const double dc_dx = -Y * X / (rho * rho * rho), drho_dx = X / rho;
  dsum_dx += -1.0 * p_prev * power / rho * drho_dx;
  for (int n = 1; n < 30; ++n) {
    factorial *= n;
    power /= rho;
    const double term = factorial * p * power;
    sum += term;
    dsum_dx += factorial * (dp * dc_dx * power - (n + 1) * p * power / rho * drho_dx);
    if (factorial * power < 1e-17 * std::abs(sum)) break;  // the bound, since Pₙ(0) = 0 for odd n
    const double p_next = ((2 * n + 1) * c * p - n * p_prev) / (n + 1);
    const double dp_next = dp_prev + (2 * n + 1) * p;
    p_prev = p;
    p = p_next;
    dp_prev = dp;
    dp = dp_next;
  }
  // Beyond Y = 40, e^{−Y} < 5e-18 and the Bessel terms are left out: negligible, and on the vertical
  // through the source (X = 0, only reached there since ρ > 40) Y₀(0) = −∞ while the series alone is
  // the right limit, F(0, Y) = −e^{−Y} Ei(Y) ~ −Σ n!/Y^{n+1}.
  const bool bessel_terms = Y < 40.0;
  WaveIntegrals w;
  w.F = (bessel_terms ? -kPi * std::exp(-Y) * std::cyl_neumann(0.0, X) : 0.0) - sum;
  // ∂F/∂X = −(1/X)(1 − Y/ρ) − F₁  ⇒  F₁ = −∂F/∂X − (1/X)(1 − Y/ρ); ∂Y₀/∂X = −Y₁.
  const double dF_dx = (bessel_terms ? kPi * std::exp(-Y) * std::cyl_neumann(1.0, X) : 0.0) - dsum_dx;
  w.F1 = -dF_dx - (X > 0.0 ? (1.0 - c) / X : 0.0);
  return w;
}

Complex exp_e1(Complex z) {
  const double modulus = std::abs(z);
  if (modulus < 5.0) return std::exp(z) * e1_series(z);
  Complex result;
  if (z.real() > -modulus * 0.7 && exp_e1_continued_fraction(z, result)) return result;
  if (modulus < 40.0) return std::exp(z) * e1_series(z);
  return exp_e1_asymptotic(z);
}

WaveIntegrals wave_integrals(double X, double Y) {
  if (std::hypot(X, Y) > kFarField) return wave_integrals_far_field(X, Y);
  // The integrand of wave_integrals_by_quadrature on a fixed composite rule: intervals graded by 3
  // around s₀ = √(2Y/(πX)), where the 1/z-like peak sits, each with enough points for the
  // oscillation e^{iX cos θ}.
  static const GaussRule rule(12);
  const auto integrand = [X, Y](double s) { return theta_integrand(X, Y, s); };
  // Graded breaks towards s₀, then every interval split so that it spans at most 4 rad of phase.
  double graded[24];
  int count = 0;
  graded[count++] = 0.0;
  const double s0 = X > 0.0 ? std::sqrt(2.0 * Y / (kPi * X)) : 1.0;
  if (s0 < 0.5) {
    for (double b = std::max(s0 / 3.0, 1e-7); b < 0.75; b *= 3.0) graded[count++] = b;
  }
  graded[count++] = 1.0;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int i = 0; i + 1 < count; ++i) {
    const double phase =
        X * (std::sin(0.5 * kPi * graded[i + 1] * graded[i + 1]) - std::sin(0.5 * kPi * graded[i] * graded[i]));
    const int pieces = 1 + static_cast<int>(phase / 4.0);
    const double h = (graded[i + 1] - graded[i]) / pieces;
    for (int p = 0; p < pieces; ++p) {
      const double a = graded[i] + p * h;
      for (std::size_t k = 0; k < rule.node.size(); ++k) sum += h * rule.weight[k] * integrand(a + h * rule.node[k]);
    }
  }
  sum *= 2.0 / kPi;
  return {sum.x(), sum.y()};
}

WaveIntegrals wave_integrals_by_quadrature(double X, double Y) {
  // θ = π/2 − (π/2) s²: the logarithmic singularity (Y = 0) and the narrow peak of width ~Y/X at
  // θ = π/2 become smooth in s; dθ = π s ds.
  const auto integrand = [X, Y](double s) { return theta_integrand(X, Y, s); };
  const Eigen::Vector2d sums = (2.0 / kPi) * integrate(integrand, 0.0, 1.0, 1e-11);
  return {sums.x(), sums.y()};
}

WaveTerm infinite_depth_wave_term(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K) {
  const Eigen::Vector2d horizontal = (x - xi).head<2>();
  const double R = horizontal.norm();
  const double X = K * R, Y = -K * (x.z() + xi.z());
  const double rho = std::sqrt(X * X + Y * Y);
  const WaveFunctions w = wave_functions(X, Y);
  // Derivatives of F: ∂F/∂Y = −F − 1/ρ, ∂F/∂X = −(1/X)(1 − Y/ρ) − F₁ = −X/(ρ(ρ + Y)) − F₁ (no
  // cancellation near the free surface; → 0 as X → 0).
  const double dF_dY = -w.F - 1.0 / rho;
  const double dF_dX = -X / (rho * (rho + Y)) - w.F1;
  WaveTerm t;
  t.value = Complex(2.0 * K * w.F, -2.0 * kPi * K * w.decay_j0);
  const Complex d_dX(2.0 * K * dF_dX, 2.0 * kPi * K * w.decay_j1);
  const Complex d_dY(2.0 * K * dF_dY, 2.0 * kPi * K * w.decay_j0);
  // X = K R ⇒ ∂X/∂x = K (x − ξ)/R; Y = −K (z + ζ) ⇒ ∂Y/∂z = −K.
  const Eigen::Vector2d dX = R > 1e-14 ? Eigen::Vector2d(K * horizontal / R) : Eigen::Vector2d::Zero();
  t.gradient << d_dX * dX.x(), d_dX * dX.y(), -K * d_dY;
  return t;
}

}  // namespace bemgen
