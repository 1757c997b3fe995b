#include "bemgen/finite_depth_green.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace bemgen {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kEvanescentCount = 128;  // enough for the series down to R = h/10 (kₙR ≥ 40)
constexpr double kSeriesEnd = 36.0;    // stop the series where kₙR exceeds this: K₀ < 1e-16

const GaussRule kRule(16);  // on [0, 1]

// A root of f in [lo, hi] (f(lo), f(hi) of opposite signs) by Newton steps kept inside the bracket.
template <typename F, typename D>
double bracketed_newton(const F& f, const D& df, double lo, double hi, double start) {
  const bool rising = f(hi) > 0.0;
  double u = start;
  for (int it = 0; it < 200; ++it) {
    const double value = f(u);
    if (value == 0.0) return u;
    ((value > 0.0) == rising ? hi : lo) = u;
    double next = u - value / df(u);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - u) <= 1e-15 * std::abs(u)) return next;
    u = next;
  }
  return u;
}

// The exponentials of E(k) for the source-field pair, and E with its z- and ζ-derivatives.
struct Images {
  double sum, minus_difference, mean_depth;              // z + ζ, z − ζ (field minus source), h
  double E = 0.0, Ez = 0.0, Ezeta = 0.0, surface = 0.0;  // E(k), ∂E/∂z, ∂E/∂ζ, e^{k(z+ζ)}
  /// At k, with decay = e^{−2kh}: three of the four exponentials are products of e^{k(z+ζ)},
  /// e^{k(z−ζ)} and the decay (exact, not needing more exp calls) unless e^{k(z+ζ)} underflows.
  void at(double k, double decay) {
    const double h = mean_depth;
    surface = std::exp(k * sum);
    const double shift = std::exp(k * minus_difference);
    const double above = decay * shift, below = decay / shift;
    const double bottom = surface > 1e-250 ? decay * decay / surface : std::exp(-k * (sum + 4 * h));
    E = surface + above + below + bottom;
    Ez = k * (surface + above - below - bottom);
    Ezeta = k * (surface - above + below - bottom);
  }
};

Eigen::Vector3d rankine_gradient(const Eigen::Vector3d& x, const Eigen::Vector3d& source) {
  const Eigen::Vector3d d = x - source;
  return -d / std::pow(d.norm(), 3);
}

}  // namespace

double finite_depth_wavenumber(double K, double depth) {
  if (!(K > 0.0) || !(depth > 0.0)) throw std::invalid_argument("finite_depth_wavenumber needs K > 0 and h > 0");
  const double c = K * depth;
  const auto f = [c](double u) { return u * std::tanh(u) - c; };
  const auto df = [](double u) { return std::tanh(u) + u / std::pow(std::cosh(std::min(u, 300.0)), 2); };
  return bracketed_newton(f, df, 0.0, c + 1.0, c > 1.0 ? c : std::sqrt(c)) / depth;
}

std::vector<double> evanescent_wavenumbers(double K, double depth, int count) {
  std::vector<double> k;
  const double c = K * depth;
  for (int n = 1; n <= count; ++n) {
    const double lo = (n - 0.5) * kPi, hi = n * kPi;
    if (std::isinf(c)) {
      k.push_back(lo / depth);
      continue;
    }
    // u tan u = −c written without the pole of tan: u sin u + c cos u = 0.
    const auto f = [c](double u) { return u * std::sin(u) + c * std::cos(u); };
    const auto df = [c](double u) { return std::sin(u) + u * std::cos(u) - c * std::sin(u); };
    k.push_back(bracketed_newton(f, df, lo, hi, 0.5 * (lo + hi)) / depth);
  }
  return k;
}

FiniteDepthGreen::FiniteDepthGreen(double K, double depth) : K_(K), h_(depth), infinite_(std::isinf(K)) {
  if (!(K > 0.0) || !(depth > 0.0) || !std::isfinite(depth)) {
    throw std::invalid_argument("FiniteDepthGreen needs K > 0 (or inf) and a finite depth h > 0");
  }
  evanescent_ = evanescent_wavenumbers(K, depth, kEvanescentCount);
  for (double k : evanescent_) {
    norms_.push_back(infinite_ ? 1.0 / depth : (k * k + K * K) / (depth * (k * k + K * K) - K));
  }
  if (infinite_) {
    k0_ = std::numeric_limits<double>::infinity();
    return;
  }
  k0_ = finite_depth_wavenumber(K, depth);
  const double q = std::exp(-2.0 * k0_ * depth);
  pole_factor_ = (k0_ + K) / (1.0 - q + 2.0 * depth * (k0_ + K) * q);
}

FiniteDepthTerm FiniteDepthGreen::wave_term(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
  return (x - xi).head<2>().norm() >= kFarFieldDistance * h_ ? far_field(x, xi) : near_field(x, xi);
}

FiniteDepthTerm FiniteDepthGreen::near_field(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
  const Eigen::Vector2d horizontal = (x - xi).head<2>();
  const double R = horizontal.norm();
  Images images{x.z() + xi.z(), x.z() - xi.z(), h_};
  // The remainder decays like e^{−kd}; the poles' residues are subtracted over windows of half-width w.
  const double d = 2.0 * h_ - std::abs(images.minus_difference);
  double k_end = kSeriesEnd / d;
  Complex value = 0.0, dR = 0.0, dz = 0.0, dzeta = 0.0;
  struct Pole {
    double at = 0.0, half_width = 0.0;
    double sign = 0.0;  // +1: subtracted (the pole of f), −1: added back (the deep-water pole)
    double value = 0.0, dR = 0.0, dz = 0.0, dzeta = 0.0;
  };
  std::array<Pole, 2> poles;
  int pole_count = 0;
  if (!infinite_) {
    images.at(k0_, std::exp(-2.0 * k0_ * h_));
    const double j0 = ::j0(k0_ * R), j1 = ::j1(k0_ * R);
    poles[0] = {k0_,
                std::min(k0_, 2.0 / h_),
                1.0,
                pole_factor_ * images.E * j0,
                -pole_factor_ * images.E * k0_ * j1,
                pole_factor_ * images.Ez * j0,
                pole_factor_ * images.Ezeta * j0};
    const double surface = 2.0 * K_ * std::exp(K_ * images.sum);
    const double J0 = ::j0(K_ * R), J1 = ::j1(K_ * R);
    poles[1] = {
        K_, std::min(K_, 2.0 / h_), -1.0, surface * J0, -surface * K_ * J1, surface * K_ * J0, surface * K_ * J0};
    // Beyond e^{−kd} < e^{−36} the integrand is negligible, its pole parts subtracted or not (their
    // residues differ by as little), so the windows count only when they start below that.
    if (K_ - poles[1].half_width < k_end) {
      pole_count = 2;
      k_end = std::max(k_end, k0_ + poles[0].half_width);
    }
    // The imaginary part is the residue at k₀ (outgoing waves for e^{iωt}).
    const Complex minus_i_pi(0.0, -kPi);
    value += minus_i_pi * poles[0].value;
    dR += minus_i_pi * poles[0].dR;
    dz += minus_i_pi * poles[0].dz;
    dzeta += minus_i_pi * poles[0].dzeta;
  }
  std::vector<double> breaks{0.0, k_end};
  for (int p = 0; p < pole_count; ++p) {
    breaks.push_back(poles[p].at - poles[p].half_width);
    breaks.push_back(poles[p].at + poles[p].half_width);
  }
  // Split at the poles, but at one point between them when they are close (deep water: k₀ − K ≈
  // 2K e^{−2Kh}), so that no node falls in the sliver between them where Δ(k) cancels.
  if (pole_count == 2) {
    if (k0_ - K_ < 0.25 * poles[1].half_width) {
      breaks.push_back(0.5 * (k0_ + K_));
    } else {
      breaks.push_back(k0_);
      breaks.push_back(K_);
    }
  }
  std::sort(breaks.begin(), breaks.end());
  const double piece = std::min(2.0 / h_, R > 0.0 ? 3.0 / R : 2.0 / h_);
  double sum = 0.0, sum_R = 0.0, sum_z = 0.0, sum_zeta = 0.0;
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    const double a = breaks[b], length = breaks[b + 1] - a;
    if (!(length > 1e-14 * k_end)) continue;
    const int pieces = static_cast<int>(std::ceil(length / piece));
    const double step = length / pieces;
    for (int s = 0; s < pieces; ++s) {
      const double centre = a + (s + 0.5) * step;
      for (std::size_t q = 0; q < kRule.node.size(); ++q) {
        const double k = centre + step * (kRule.node[q] - 0.5), weight = step * kRule.weight[q];
        const double decay = std::exp(-2.0 * k * h_);
        images.at(k, decay);
        // The integrand less its slowly decaying deep-water part (for ω = ∞: less −e^{k(z+ζ)}).
        const double full = infinite_ ? -1.0 / (1.0 + decay) : (k + K_) / (k - K_ - (k + K_) * decay);
        const double deep = infinite_ ? -1.0 : (k + K_) / (k - K_);
        const double amplitude = full * images.E - deep * images.surface;
        const double amplitude_z = full * images.Ez - deep * k * images.surface;
        const double amplitude_zeta = full * images.Ezeta - deep * k * images.surface;
        const double j0 = ::j0(k * R), j1 = ::j1(k * R);
        double v = amplitude * j0, vR = -amplitude * k * j1, vz = amplitude_z * j0, vzeta = amplitude_zeta * j0;
        for (int p = 0; p < pole_count; ++p) {
          if (std::abs(k - poles[p].at) >= poles[p].half_width) continue;
          const double inverse = poles[p].sign / (k - poles[p].at);
          v -= poles[p].value * inverse;
          vR -= poles[p].dR * inverse;
          vz -= poles[p].dz * inverse;
          vzeta -= poles[p].dzeta * inverse;
        }
        sum += weight * v;
        sum_R += weight * vR;
        sum_z += weight * vz;
        sum_zeta += weight * vzeta;
      }
    }
  }
  FiniteDepthTerm t;
  t.value = value + sum;
  t.gradient.setZero();
  if (R > 1e-14) t.gradient.head<2>() = ((dR + sum_R) / R) * horizontal.cast<Complex>();
  t.gradient.z() = dz + sum_z;
  t.source_dz = dzeta + sum_zeta;
  if (!infinite_) {
    // PV∫ of the deep-water integrand less 1/r₁: the real part of the deep-water wave term, a
    // function of z + ζ (so its ζ-derivative is its z-derivative).
    // Its far-field series carries e^{−Y} Y₀(KR), infinite at R = 0 exactly (vertically aligned
    // centroids): take R = 1e-12 h there (the function is even and smooth in R).
    Eigen::Vector3d field = x;
    if (R < 1e-12 * h_) field.x() += 1e-12 * h_;
    const WaveTerm deep = infinite_depth_wave_term(field, xi, K_);
    t.value += deep.value.real();
    t.gradient += deep.gradient.real().cast<Complex>();
    t.source_dz += deep.gradient.z().real();
  }
  return t;
}

FiniteDepthTerm FiniteDepthGreen::far_field(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
  const Eigen::Vector2d horizontal = (x - xi).head<2>();
  const double R = horizontal.norm();
  if (!(evanescent_.back() * R >= kSeriesEnd)) {
    throw std::invalid_argument("FiniteDepthGreen::far_field needs R ≥ h/10");
  }
  Complex value = 0.0, dR = 0.0, dz = 0.0, dzeta = 0.0;
  if (!infinite_) {
    Images images{x.z() + xi.z(), x.z() - xi.z(), h_};
    images.at(k0_, std::exp(-2.0 * k0_ * h_));
    const double c = -kPi * pole_factor_, kR = k0_ * R;
    const Complex hankel0(::y0(kR), ::j0(kR)), hankel1(::y1(kR), ::j1(kR));
    value += c * images.E * hankel0;
    dR += -c * images.E * k0_ * hankel1;
    dz += c * images.Ez * hankel0;
    dzeta += c * images.Ezeta * hankel0;
  }
  for (std::size_t n = 0; n < evanescent_.size() && evanescent_[n] * R < kSeriesEnd; ++n) {
    const double k = evanescent_[n], c = 4.0 * norms_[n];
    const double field = std::cos(k * (x.z() + h_)), source = std::cos(k * (xi.z() + h_));
    const double k0 = std::cyl_bessel_k(0.0, k * R), k1 = std::cyl_bessel_k(1.0, k * R);
    value += c * field * source * k0;
    dR += -c * field * source * k * k1;
    dz += -c * k * std::sin(k * (x.z() + h_)) * source * k0;
    dzeta += -c * k * field * std::sin(k * (xi.z() + h_)) * k0;
  }
  FiniteDepthTerm t;
  t.gradient.setZero();
  if (R > 1e-14) t.gradient.head<2>() = (dR / R) * horizontal.cast<Complex>();
  t.gradient.z() = dz;
  t.source_dz = dzeta;
  // Less the Rankine parts the caller integrates over the panels.
  const Eigen::Vector3d surface_image(xi.x(), xi.y(), -xi.z()), seabed_image(xi.x(), xi.y(), -2.0 * h_ - xi.z());
  const double sign = image_sign();
  t.value = value - 1.0 / (x - xi).norm() - sign / (x - surface_image).norm() - 1.0 / (x - seabed_image).norm();
  const Eigen::Vector3d rankine =
      rankine_gradient(x, xi) + sign * rankine_gradient(x, surface_image) + rankine_gradient(x, seabed_image);
  t.gradient -= rankine.cast<Complex>();
  // ∂/∂ζ: −∂/∂z for 1/r, +∂/∂z for the images (functions of z + ζ).
  const Eigen::Vector3d direct = rankine_gradient(x, xi);
  t.source_dz -= -direct.z() + (rankine - direct).z();
  return t;
}

}  // namespace bemgen
