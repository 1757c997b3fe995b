// Tensor Chebyshev interpolation on one patch (the Green-function tables of wave_table.cpp and
// finite_depth_green.cpp): F functions sampled at the N × N first-kind nodes cos(π(a + ½)/N) of the
// local coordinates (u, w) ∈ [−1, 1]², stored as monomial coefficients [m·N + n] of u^m w^n, so that
// an evaluation is a plain double sum. Dimensionless.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace bemgen {

template <int N, std::size_t F>
using TensorPatch = std::array<std::array<double, F>, std::size_t(N) * N>;

/// The interpolant of samples[a·N + b] (at node a in u, node b in w) in monomial form.
template <int N, std::size_t F>
TensorPatch<N, F> tensor_chebyshev_fit(const TensorPatch<N, F>& samples) {
  std::array<std::array<double, N>, N> cosine;  // T_i at node a
  for (int i = 0; i < N; ++i) {
    for (int a = 0; a < N; ++a) cosine[i][a] = std::cos(std::numbers::pi * i * (a + 0.5) / N);
  }
  TensorPatch<N, F> chebyshev{};
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) {
      const double scale = (i == 0 ? 1.0 : 2.0) * (j == 0 ? 1.0 : 2.0) / (N * N);
      for (int a = 0; a < N; ++a) {
        for (int b = 0; b < N; ++b) {
          const double weight = scale * cosine[i][a] * cosine[j][b];
          for (std::size_t f = 0; f < F; ++f) chebyshev[i * N + j][f] += weight * samples[a * N + b][f];
        }
      }
    }
  }
  // T_j(u) = Σ_m monomial[j][m] u^m.
  std::array<std::array<double, N>, N> monomial{};
  monomial[0][0] = 1.0;
  if constexpr (N > 1) monomial[1][1] = 1.0;
  for (int j = 2; j < N; ++j) {
    for (int m = 0; m < N; ++m) monomial[j][m] = (m > 0 ? 2.0 * monomial[j - 1][m - 1] : 0.0) - monomial[j - 2][m];
  }
  TensorPatch<N, F> patch{};
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) {
      for (int m = 0; m <= i; ++m) {
        for (int l = 0; l <= j; ++l) {
          const double weight = monomial[i][m] * monomial[j][l];
          if (weight == 0.0) continue;
          for (std::size_t f = 0; f < F; ++f) patch[m * N + l][f] += weight * chebyshev[i * N + j][f];
        }
      }
    }
  }
  return patch;
}

/// Σ_m u^m Σ_n w^n a_mn, with the powers of w once: independent rows, short dependency chains.
template <int N, std::size_t F>
std::array<double, F> tensor_chebyshev_value(const TensorPatch<N, F>& patch, double u, double w) {
  std::array<double, N> w_power;
  w_power[0] = 1.0;
  for (int n = 1; n < N; ++n) w_power[n] = w_power[n - 1] * w;
  std::array<double, F> sum{};
  for (int m = N - 1; m >= 0; --m) {
    std::array<double, F> row{};
    for (int n = 0; n < N; ++n) {
      const auto& a = patch[m * N + n];
      for (std::size_t f = 0; f < F; ++f) row[f] += a[f] * w_power[n];
    }
    for (std::size_t f = 0; f < F; ++f) sum[f] = sum[f] * u + row[f];
  }
  return sum;
}

}  // namespace bemgen
