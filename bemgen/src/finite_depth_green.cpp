#include "bemgen/finite_depth_green.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "tensor_chebyshev.hpp"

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

// K₀(x) and K₁(x) for the series, fast: e^{x}√x Kᵥ(x), smooth and → √(π/2), as Chebyshev series
// on octaves [2ᵖ/2, 2ᵖ⁺¹/2] of x ∈ [1/2, 64] (x = 0, where they are singular, lies an octave's width below),
// built once from std::cyl_bessel_k; that function outside.
class BesselKTable {
 public:
  static constexpr double kLow = 0.5, kHigh = 64.0;
  BesselKTable() {
    for (int p = 0; p < kOctaves; ++p) {
      const double low = kLow * std::ldexp(1.0, p), high = 2.0 * low;
      std::array<std::array<double, 2>, kTerms> samples;
      for (int a = 0; a < kTerms; ++a) {
        const double x = 0.5 * (low + high) + 0.5 * (high - low) * std::cos(kPi * (a + 0.5) / kTerms);
        const double scale = std::exp(x) * std::sqrt(x);
        samples[a] = {scale * std::cyl_bessel_k(0.0, x), scale * std::cyl_bessel_k(1.0, x)};
      }
      for (int i = 0; i < kTerms; ++i) {
        std::array<double, 2> c{};
        for (int a = 0; a < kTerms; ++a) {
          const double weight = (i == 0 ? 1.0 : 2.0) / kTerms * std::cos(kPi * i * (a + 0.5) / kTerms);
          c[0] += weight * samples[a][0];
          c[1] += weight * samples[a][1];
        }
        coefficients_[p][i] = c;
      }
    }
  }
  /// {K₀(x), K₁(x)}, x > 0.
  std::array<double, 2> operator()(double x) const {
    if (!(x >= kLow && x < kHigh)) return {std::cyl_bessel_k(0.0, x), std::cyl_bessel_k(1.0, x)};
    int exponent = 0;
    const double mantissa = std::frexp(x / kLow, &exponent);  // x = kLow 2^{exponent − 1} (2 mantissa)
    const int p = exponent - 1;
    const double u = 4.0 * mantissa - 3.0, two_u = 2.0 * u;  // mantissa ∈ [1/2, 1) → u ∈ [−1, 1)
    // Clenshaw's recurrence for Σ cᵢ Tᵢ(u).
    std::array<double, 2> b1{}, b2{};
    for (int i = kTerms - 1; i >= 1; --i) {
      for (int f = 0; f < 2; ++f) {
        const double b = two_u * b1[f] - b2[f] + coefficients_[p][i][f];
        b2[f] = b1[f];
        b1[f] = b;
      }
    }
    const double scale = std::exp(-x) / std::sqrt(x);
    return {scale * (u * b1[0] - b2[0] + coefficients_[p][0][0]), scale * (u * b1[1] - b2[1] + coefficients_[p][0][1])};
  }

 private:
  static constexpr int kOctaves = 7, kTerms = 22;
  std::array<std::array<std::array<double, 2>, kTerms>, kOctaves> coefficients_;
};

const BesselKTable& bessel_k_table() {
  static const BesselKTable table;
  return table;
}

// The length of the Gauss pieces from k = a on: ≤ 2/h for the e^{−2kh} scale, ≤ 3/R for the
// oscillation of J₀(kR), and in shallow water (k₀h ≪ 1) ≤ k₀/2 below 4k₀, since Δ's zero at −k₀,
// not subtracted, is then only 2k₀ from the pole.
double piece_length(double a, double h, double R, double k0) {
  const double piece = std::min(2.0 / h, R > 0.0 ? 3.0 / R : 2.0 / h);
  return a < 4.0 * k0 ? std::min(piece, 0.5 * k0) : piece;
}

// The near form's PV integral as Σₘ wₘ g(kₘ) for any g(k) = J₀(kR) × exponential, one rule for
// all points: the nodes kₘ with the weights of the e^{k(z+ζ)} family (f₁ = (k+K)² e^{−2kh}/((k−K)Δ),
// the integrand (k+K)/Δ less the deep-water one (k+K)/(k−K), whose residues at K and k₀ stay finite
// however close the poles) and of the three image exponentials (f₂ = (k+K)/Δ). Each pole p (residue
// r) is taken out over a window [p − w, p + w], whose PV integral r PV∫ g/(k − p) =
// r ∫₀^w (g(p + t) − g(p − t))/t dt is a sum over nodes p ± t too.
// At ω = 0 (K = 0) both families grow like 1/(kh) as k → 0 (the divergent (2/h) ln(1/k₀) of G): each
// has e^{−2kh}/(kh) taken out; `regularization` is the rule's sum of that (independent of R, s, d),
// and its integral returns as the constant zero_frequency_constant.
struct WavenumberRule {
  std::vector<double> k, surface_weight, image_weight;
  double regularization = 0.0;
  void add(double node, double surface, double image) {
    k.push_back(node);
    surface_weight.push_back(surface);
    image_weight.push_back(image);
  }
};

// ω = 0: with (2/h) e^{−2kh}/k taken out of the integrand, W is the integral less (2/h) ln 4, since
// ∫₀^∞ (J₀(kR) − e^{−kb}) dk/k = ln(2b/R) (Mellin transforms of J₀ and e^{−t}) and G → −(2/h) ln(R/h)
// far away (the divergent −(2/h)(ln(k₀h/2) + γ) and −iπ/h of G dropped): b = 2h.
double zero_frequency_constant(double h) { return -2.0 / h * std::log(4.0); }

// The break points of the composite wavenumber rule on [0, k_end]: the pole windows at k₀ and K
// (when `with_poles`); between the poles one point when they are close (deep water: k₀ − K ≈
// 2K e^{−2Kh}), so that no node falls in the sliver where Δ(k) cancels, else both poles; and 4k₀,
// where piece_length changes.
std::vector<double> wavenumber_breaks(double k_end, double k0, double k0_half_width, double K, double K_half_width,
                                      bool with_poles) {
  std::vector<double> breaks{0.0, k_end};
  if (with_poles) {
    for (const auto& [at, half_width] : {std::pair{k0, k0_half_width}, std::pair{K, K_half_width}}) {
      breaks.push_back(at - half_width);
      breaks.push_back(at + half_width);
    }
    if (k0 - K < 0.25 * K_half_width) {
      breaks.push_back(0.5 * (k0 + K));
    } else {
      breaks.push_back(k0);
      breaks.push_back(K);
    }
  }
  if (4.0 * k0 < k_end) breaks.push_back(4.0 * k0);
  std::sort(breaks.begin(), breaks.end());
  return breaks;
}

// The Gauss nodes and weights of the composite rule on [0, k_end] between `breaks`, each interval
// cut into equal pieces no longer than piece_length: node(k, weight) for each.
template <typename Node>
void for_each_wavenumber_node(const std::vector<double>& breaks, double k_end, double h, double R, double k0,
                              Node&& node) {
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    const double a = breaks[b], length = breaks[b + 1] - a;
    if (!(length > 1e-14 * k_end)) continue;
    const int pieces = static_cast<int>(std::ceil(length / piece_length(a, h, R, k0)));
    const double step = length / pieces;
    for (int s = 0; s < pieces; ++s) {
      for (std::size_t q = 0; q < kRule.node.size(); ++q) node(a + step * (s + kRule.node[q]), step * kRule.weight[q]);
    }
  }
}

WavenumberRule wavenumber_rule(double K, double h, double k0, double pole_factor, double radius) {
  const bool infinite = std::isinf(K), zero = K == 0.0;
  // Every exponential of the table decays at least like e^{−kh} (|z − ζ| ≤ h).
  double k_end = kSeriesEnd / h;
  struct Pole {
    double at, half_width, surface_residue, image_residue;
  };
  std::vector<Pole> poles;
  if (!infinite && !zero && K - std::min(K, 2.0 / h) < k_end) {
    // Residues of f₁ at K: 4K² e^{−2Kh}/Δ(K) = −2K; at k₀ (k₀ − K = (k₀ + K) e^{−2k₀h}): A, as f₂.
    poles = {{k0, std::min(k0, 2.0 / h), pole_factor, pole_factor}, {K, std::min(K, 2.0 / h), -2.0 * K, 0.0}};
    k_end = std::max(k_end, k0 + poles[0].half_width);
  }
  const std::vector<double> breaks = wavenumber_breaks(k_end, k0, poles.empty() ? 0.0 : poles[0].half_width, K,
                                                       poles.empty() ? 0.0 : poles[1].half_width, !poles.empty());
  WavenumberRule rule;
  for_each_wavenumber_node(breaks, k_end, h, radius, k0, [&](double k, double weight) {
    const double decay = std::exp(-2.0 * k * h);
    double surface = 0.0, image = 0.0;
    if (infinite) {
      surface = decay / (1.0 + decay);
      image = -1.0 / (1.0 + decay);
    } else {
      image = (k + K) / (k - K - (k + K) * decay);
      surface = image * (k + K) * decay / (k - K);
    }
    for (const Pole& p : poles) {
      if (std::abs(k - p.at) >= p.half_width) continue;
      surface -= p.surface_residue / (k - p.at);
      image -= p.image_residue / (k - p.at);
    }
    rule.add(k, weight * surface, weight * image);
    if (zero) rule.regularization += weight * decay / (k * h);
  });
  for (const Pole& p : poles) {
    for (std::size_t q = 0; q < kRule.node.size(); ++q) {
      const double t = p.half_width * kRule.node[q], weight = p.half_width * kRule.weight[q] / t;
      rule.add(p.at + t, weight * p.surface_residue, weight * p.image_residue);
      rule.add(p.at - t, -weight * p.surface_residue, -weight * p.image_residue);
    }
  }
  return rule;
}

// Chebyshev nodes per direction and patch; with R² in 2 patches, s in 4 and d² in 2 the tables are
// within 3e-8 of the direct integral (test_finite_depth_green), at ~300 multiply-adds a point.
constexpr int kTableNodes = 7;

// An interval cut into equal patches.
struct Axis {
  double low, high;
  int patches;
  double width() const { return (high - low) / patches; }
  /// The patch holding x (the end ones extended) and x in its local coordinate, −1 to 1.
  std::pair<int, double> locate(double x) const {
    const int p = std::clamp(static_cast<int>((x - low) / width()), 0, patches - 1);
    return {p, 2.0 * (x - low) / width() - 2.0 * p - 1.0};
  }
  /// The Chebyshev (first-kind) nodes of patch p.
  std::array<double, kTableNodes> nodes(int p) const {
    std::array<double, kTableNodes> x;
    for (int a = 0; a < kTableNodes; ++a) {
      x[a] = low + width() * (p + 0.5 + 0.5 * std::cos(kPi * (a + 0.5) / kTableNodes));
    }
    return x;
  }
};

using TableValues = std::array<double, 3>;
using Patch = TensorPatch<kTableNodes, 3>;

}  // namespace

// L(R, s) = PV∫ [f₁ e^{ks} + f₂ e^{−k(4h+s)}] J₀(kR) dk for s = z + ζ ∈ [−2h, 0] and
// J(R, d) = PV∫ f₂ [e^{−k(2h−d)} + e^{−k(2h+d)}] J₀(kR) dk for d = z − ζ ∈ [−h, h], with
// (1/R) ∂/∂R of both, ∂L/∂s and (1/d) ∂J/∂d, on Chebyshev patches in (R², s) and (R², d²): all are
// analytic there (the exponentials' decay keeps their singularities ≥ h away, at R = ±i(2h ∓ d) and
// s = 2h or −4h), even in R, J also in d.
class FiniteDepthTable {
 public:
  struct Smooth {
    double value = 0.0, radial = 0.0;    ///< L + J and (1/R) ∂(L + J)/∂R
    double sum = 0.0, difference = 0.0;  ///< ∂L/∂s and (1/d) ∂J/∂d
  };

  FiniteDepthTable(double K, double h, double k0, double pole_factor, double radius)
      : radial_{0.0, radius * radius, 2}, sum_{-2.0 * h, 0.0, 4}, difference_{0.0, h * h, 2} {
    const WavenumberRule rule = wavenumber_rule(K, h, k0, pole_factor, radius);
    const std::size_t count = rule.k.size();
    for (int pv = 0; pv < radial_.patches; ++pv) {
      // J₀(kR) and (1/R) ∂J₀(kR)/∂R = −k J₁(kR)/R at the R nodes (R > 0: the nodes are interior).
      const auto squares = radial_.nodes(pv);
      std::vector<double> bessel(count * kTableNodes), bessel_radial(count * kTableNodes);
      for (std::size_t m = 0; m < count; ++m) {
        for (int a = 0; a < kTableNodes; ++a) {
          const double R = std::sqrt(squares[a]), k = rule.k[m];
          bessel[m * kTableNodes + a] = ::j0(k * R);
          bessel_radial[m * kTableNodes + a] = -k * ::j1(k * R) / R;
        }
      }
      // Σₘ over the rule of the R factors times the vertical factors (value, derivative) at each node.
      const auto tabulate = [&](const std::vector<double>& vertical, const std::vector<double>& vertical_derivative) {
        Patch samples{};
        for (auto& sample : samples) sample[0] = -rule.regularization;  // ω = 0: less e^{−2kh}/(kh), without J₀
        for (std::size_t m = 0; m < count; ++m) {
          for (int a = 0; a < kTableNodes; ++a) {
            const double j = bessel[m * kTableNodes + a], jr = bessel_radial[m * kTableNodes + a];
            for (int b = 0; b < kTableNodes; ++b) {
              const double e = vertical[m * kTableNodes + b];
              samples[a * kTableNodes + b][0] += j * e;
              samples[a * kTableNodes + b][1] += jr * e;
              samples[a * kTableNodes + b][2] += j * vertical_derivative[m * kTableNodes + b];
            }
          }
        }
        return tensor_chebyshev_fit<kTableNodes>(samples);
      };
      std::vector<double> vertical(count * kTableNodes), vertical_derivative(count * kTableNodes);
      for (int ps = 0; ps < sum_.patches; ++ps) {
        const auto s = sum_.nodes(ps);
        for (std::size_t m = 0; m < count; ++m) {
          const double k = rule.k[m];
          for (int b = 0; b < kTableNodes; ++b) {
            const double up = rule.surface_weight[m] * std::exp(k * s[b]);
            const double down = rule.image_weight[m] * std::exp(-k * (4.0 * h + s[b]));
            vertical[m * kTableNodes + b] = up + down;
            vertical_derivative[m * kTableNodes + b] = k * (up - down);
          }
        }
        sum_patches_.push_back(tabulate(vertical, vertical_derivative));
      }
      for (int pd = 0; pd < difference_.patches; ++pd) {
        const auto squares_d = difference_.nodes(pd);
        for (std::size_t m = 0; m < count; ++m) {
          const double k = rule.k[m];
          for (int b = 0; b < kTableNodes; ++b) {
            const double d = std::sqrt(squares_d[b]);
            const double above = rule.image_weight[m] * std::exp(-k * (2.0 * h - d));
            const double below = rule.image_weight[m] * std::exp(-k * (2.0 * h + d));
            vertical[m * kTableNodes + b] = above + below;
            vertical_derivative[m * kTableNodes + b] = k * (above - below) / d;
          }
        }
        difference_patches_.push_back(tabulate(vertical, vertical_derivative));
      }
    }
  }

  /// At R², s = z + ζ and d² = (z − ζ)².
  Smooth operator()(double R2, double s, double d2) const {
    const auto [pv, u] = radial_.locate(R2);
    const auto [ps, w_sum] = sum_.locate(s);
    const auto [pd, w_difference] = difference_.locate(d2);
    const TableValues l = tensor_chebyshev_value<kTableNodes>(sum_patches_[pv * sum_.patches + ps], u, w_sum);
    const TableValues j =
        tensor_chebyshev_value<kTableNodes>(difference_patches_[pv * difference_.patches + pd], u, w_difference);
    return {l[0] + j[0], l[1] + j[1], l[2], j[2]};
  }

 private:
  Axis radial_, sum_, difference_;                       // in R², s, d²
  std::vector<Patch> sum_patches_, difference_patches_;  // [R² patch · patches + s or d² patch]
};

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
    if (std::isinf(c) || c == 0.0) {
      k.push_back((c == 0.0 ? hi : lo) / depth);
      continue;
    }
    // u tan u = −c written without the pole of tan: u sin u + c cos u = 0.
    const auto f = [c](double u) { return u * std::sin(u) + c * std::cos(u); };
    const auto df = [c](double u) { return std::sin(u) + u * std::cos(u) - c * std::sin(u); };
    k.push_back(bracketed_newton(f, df, lo, hi, 0.5 * (lo + hi)) / depth);
  }
  return k;
}

FiniteDepthGreen::FiniteDepthGreen(double K, double depth)
    : K_(K), h_(depth), infinite_(std::isinf(K)), zero_frequency_(K == 0.0) {
  if (!(K >= 0.0) || !(depth > 0.0) || !std::isfinite(depth)) {
    throw std::invalid_argument("FiniteDepthGreen needs K ≥ 0 (or inf) and a finite depth h > 0");
  }
  evanescent_ = evanescent_wavenumbers(K, depth, kEvanescentCount);
  for (double k : evanescent_) {
    norms_.push_back(infinite_ ? 1.0 / depth : (k * k + K * K) / (depth * (k * k + K * K) - K));
  }
  if (infinite_) {
    k0_ = std::numeric_limits<double>::infinity();
  } else if (!zero_frequency_) {
    k0_ = finite_depth_wavenumber(K, depth);
    const double q = std::exp(-2.0 * k0_ * depth);
    pole_factor_ = (k0_ + K) / (1.0 - q + 2.0 * depth * (k0_ + K) * q);
  }
  table_ = std::make_shared<const FiniteDepthTable>(K, depth, k0_, pole_factor_, kFarFieldDistance * depth);
}

FiniteDepthTerm FiniteDepthGreen::wave_term(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
  const Eigen::Vector2d horizontal = (x - xi).head<2>();
  const double R = horizontal.norm();
  if (R >= kFarFieldDistance * h_) return eigenfunction_series(x, xi, true);
  const double sum = x.z() + xi.z(), difference = x.z() - xi.z();
  const FiniteDepthTable::Smooth smooth = (*table_)(R * R, sum, difference * difference);
  FiniteDepthTerm t;
  t.value = smooth.value;
  t.gradient.setZero();
  t.gradient.head<2>() = (smooth.radial * horizontal).cast<Complex>();
  t.gradient.z() = smooth.sum + smooth.difference * difference;
  t.source_dz = smooth.sum - smooth.difference * difference;
  if (zero_frequency_) t.value += zero_frequency_constant(h_);
  if (has_propagating_mode()) {
    // The residue at k₀: −iπ A E(k₀) J₀(k₀R), as in near_field; (1/R) ∂J₀(k₀R)/∂R → −k₀²/2 at R = 0.
    Images images{sum, difference, h_};
    images.at(k0_, std::exp(-2.0 * k0_ * h_));
    const double kR = k0_ * R, j0 = ::j0(kR), j1_over_R = R > 1e-14 * h_ ? ::j1(kR) / R : 0.5 * k0_;
    const Complex c(0.0, -kPi * pole_factor_);
    t.value += c * images.E * j0;
    t.gradient.head<2>() += (c * images.E * (-k0_ * j1_over_R)) * horizontal.cast<Complex>();
    t.gradient.z() += c * images.Ez * j0;
    t.source_dz += c * images.Ezeta * j0;
    add_deep_water_part(t, x, xi, R);
  }
  return t;
}

void FiniteDepthGreen::add_deep_water_part(FiniteDepthTerm& t, const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                                           double R) const {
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
  if (has_propagating_mode()) {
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
  const std::vector<double> breaks =
      wavenumber_breaks(k_end, k0_, poles[0].half_width, K_, poles[1].half_width, pole_count == 2);
  double sum = 0.0, sum_R = 0.0, sum_z = 0.0, sum_zeta = 0.0;
  for_each_wavenumber_node(breaks, k_end, h_, R, k0_, [&](double k, double weight) {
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
    if (zero_frequency_) v -= 2.0 * decay / (k * h_);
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
  });
  FiniteDepthTerm t;
  t.value = value + sum + (zero_frequency_ ? zero_frequency_constant(h_) : 0.0);
  t.gradient.setZero();
  if (R > 1e-14) t.gradient.head<2>() = ((dR + sum_R) / R) * horizontal.cast<Complex>();
  t.gradient.z() = dz + sum_z;
  t.source_dz = dzeta + sum_zeta;
  if (has_propagating_mode()) add_deep_water_part(t, x, xi, R);
  return t;
}

FiniteDepthTerm FiniteDepthGreen::far_field(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
  return eigenfunction_series(x, xi, false);
}

FiniteDepthTerm FiniteDepthGreen::eigenfunction_series(const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                                                       bool tabulated_bessel) const {
  const Eigen::Vector2d horizontal = (x - xi).head<2>();
  const double R = horizontal.norm();
  if (!(evanescent_.back() * R >= kSeriesEnd)) {
    throw std::invalid_argument("FiniteDepthGreen::far_field needs R ≥ h/10");
  }
  Complex value = 0.0, dR = 0.0, dz = 0.0, dzeta = 0.0;
  if (zero_frequency_) {
    // The propagating mode's limit less its divergent constant (zero_frequency_constant).
    value += -2.0 / h_ * std::log(R / h_);
    dR += -2.0 / (h_ * R);
  } else if (!infinite_) {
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
    const auto [k0, k1] = tabulated_bessel ? bessel_k_table()(k * R)
                                           : std::array{std::cyl_bessel_k(0.0, k * R), std::cyl_bessel_k(1.0, k * R)};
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
