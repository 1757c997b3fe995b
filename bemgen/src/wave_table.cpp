// Fast F, F₁, e^{−Y}J₀(X) and e^{−Y}J₁(X) for the infinite-depth Green function (dimensionless
// X = KR ≥ 0, Y = −K(z + ζ) ≥ 0): piecewise 2D polynomials within ρ = √(X² + Y²) ≤ 40, built once
// from wave_integrals; the far-field series beyond.
//
// Why the remainders are smooth: F obeys ∂F/∂Y + F = −1/ρ, and L = ln(ρ + Y) has ∂L/∂Y = 1/ρ.
// Integrating e^{Y}/ρ term by term (∫ Yⁿ/ρ dY = polynomial·ρ + polynomial in X²·L) gives
// F = −e^{−Y}[J₀(X) L + ρ B(X, Y) + C(X)] with B, C power series: the L-coefficients sum to J₀(X).
// So T₀ = F + e^{−Y}J₀(X) L and, differentiating in X, T₁ = F₁ + e^{−Y}J₁(X) L are analytic in
// polar coordinates (ρ, θ), though not in (X, Y) at the origin (ρ is not). They are tabulated in
// (ρ, t), t = tan(θ/2) = Y/(ρ + X) ∈ [0, 1] (analytic in θ at both ends, no atan2): bands of ρ,
// each split in t into cells graded towards the free surface t = 0, where e^{−Y} = e^{−ρ sin θ}
// varies on the scale 1/ρ. On every cell a tensor Chebyshev interpolant, stored as monomials in
// the cell's local coordinates.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "bemgen/green_function.hpp"
#include "tensor_chebyshev.hpp"

namespace bemgen {

namespace {

constexpr int kDegree = 9;  // per direction
constexpr int kNodes = kDegree + 1;
constexpr double kTableRadius = 40.0;  // the far-field switch of wave_integrals
constexpr double kBandWidth = 2.0;     // in ρ: ~2 rad of the e^{±iX} oscillation per band

using Values = std::array<double, 4>;  // T₀, T₁, e^{−Y}J₀, e^{−Y}J₁

Values tabulated_functions(double rho, double t) {
  const double cos_theta = (1 - t * t) / (1 + t * t), sin_theta = 2 * t / (1 + t * t);
  const double X = rho * cos_theta, Y = rho * sin_theta;
  const WaveIntegrals w = wave_integrals(X, Y);
  const double decay = std::exp(-Y), j0 = decay * std::cyl_bessel_j(0.0, X), j1 = decay * std::cyl_bessel_j(1.0, X);
  const double log_term = std::log(rho + Y);
  return {w.F + j0 * log_term, w.F1 + j1 * log_term, j0, j1};
}

struct Cell {
  double t_low = 0.0, t_high = 0.0;
  TensorPatch<kNodes, 4> coefficients{};  // [m·kNodes + n]: u^m v^n
};

class WaveTable {
 public:
  WaveTable() {
    for (double rho_low = 0.0; rho_low < kTableRadius - 1e-9; rho_low += kBandWidth) {
      const double rho_high = rho_low + kBandWidth;
      Band band{rho_low, rho_high, cells_.size(), 0};
      // First cell ~2.5 decay lengths of e^{−2ρt} wide, then wider by 1.5 each.
      double width = std::min(0.25, 1.25 / rho_high), edge = 0.0;
      while (edge < 1.0) {
        double next = edge + width;
        if (next > 1.0 - 0.5 * width) next = 1.0;
        Cell c;
        c.t_low = edge;
        c.t_high = next;
        cells_.push_back(c);
        edge = next;
        width *= 1.5;
      }
      band.cell_count = cells_.size() - band.first_cell;
      bands_.push_back(band);
    }
    std::vector<std::size_t> band_of_cell;
    for (std::size_t b = 0; b < bands_.size(); ++b) band_of_cell.insert(band_of_cell.end(), bands_[b].cell_count, b);
#pragma omp parallel for schedule(dynamic)
    for (std::size_t k = 0; k < cells_.size(); ++k) fit(bands_[band_of_cell[k]], cells_[k]);
  }

  WaveFunctions operator()(double X, double Y) const {
    const double rho = std::sqrt(X * X + Y * Y);
    const double t = Y / (rho + X);
    const Band& band = bands_[std::min(static_cast<std::size_t>(rho / kBandWidth), bands_.size() - 1)];
    std::size_t k = band.first_cell;
    while (k + 1 < band.first_cell + band.cell_count && t >= cells_[k].t_high) ++k;
    const Cell& c = cells_[k];
    const double u = (2.0 * rho - band.rho_low - band.rho_high) / (band.rho_high - band.rho_low);
    const double v = (2.0 * t - c.t_low - c.t_high) / (c.t_high - c.t_low);
    const Values sum = tensor_chebyshev_value<kNodes>(c.coefficients, u, v);
    const double log_term = std::log(rho + Y);
    return {sum[0] - sum[2] * log_term, sum[1] - sum[3] * log_term, sum[2], sum[3]};
  }

 private:
  struct Band {
    double rho_low, rho_high;
    std::size_t first_cell, cell_count;
  };

  // Chebyshev interpolation at the (kNodes)² first-kind nodes, then the change to monomials.
  static void fit(const Band& band, Cell& cell) {
    std::array<double, kNodes> node;
    for (int a = 0; a < kNodes; ++a) node[a] = std::cos(std::numbers::pi * (a + 0.5) / kNodes);
    TensorPatch<kNodes, 4> samples;
    for (int a = 0; a < kNodes; ++a) {
      for (int b = 0; b < kNodes; ++b) {
        const double rho = 0.5 * (band.rho_low + band.rho_high) + 0.5 * (band.rho_high - band.rho_low) * node[a];
        const double t = 0.5 * (cell.t_low + cell.t_high) + 0.5 * (cell.t_high - cell.t_low) * node[b];
        samples[a * kNodes + b] = tabulated_functions(rho, t);
      }
    }
    cell.coefficients = tensor_chebyshev_fit<kNodes>(samples);
  }

  std::vector<Band> bands_;
  std::vector<Cell> cells_;
};

const WaveTable& wave_table() {
  static const WaveTable table;
  return table;
}

}  // namespace

void build_wave_table() { wave_table(); }

WaveFunctions wave_functions(double X, double Y) {
  if (X * X + Y * Y > kTableRadius * kTableRadius) {
    const WaveIntegrals w = wave_integrals_far_field(X, Y);
    // Beyond Y = 40 the e^{−Y} terms are < 1e-17, far under the series' 1/ρ: not worth the Bessel functions.
    if (Y > 40.0) return {w.F, w.F1, 0.0, 0.0};
    const double decay = std::exp(-Y);
    return {w.F, w.F1, decay * std::cyl_bessel_j(0.0, X), decay * std::cyl_bessel_j(1.0, X)};
  }
  return wave_table()(X, Y);
}

}  // namespace bemgen
