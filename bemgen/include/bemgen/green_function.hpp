// Free-surface Green function for infinite depth (time dependence e^{iωt}, wavenumber K = ω²/g):
//   G(x, ξ) = 1/r + 1/r₁ + 2K F(X, Y) − 2πiK e^{−Y} J₀(X),   X = K R, Y = −K (z + ζ) ≥ 0,
// r = |x − ξ|, r₁ = |x − ξ̄| (ξ̄ the image above the free surface), R the horizontal distance, and
//   F(X, Y) = PV ∫₀^∞ e^{−tY} J₀(tX) / (t − 1) dt.
// The sign of the imaginary part makes waves radiate outwards for e^{iωt} (damping ≥ 0).
// F is evaluated from   F = (2/π) ∫₀^{π/2} Re w dθ,   F₁ = (2/π) ∫₀^{π/2} cos θ Im w dθ,
// w = e^{z} (E₁(z) + iπ), z = −Y + iX cos θ, where F₁ = PV ∫ e^{−tY} J₁(tX)/(t − 1) dt gives ∂F/∂X;
// far away (ρ = √(X² + Y²) large) by the asymptotic series of the same integral. The solver reads
// F and F₁ from a table built once from these (wave_functions, src/wave_table.cpp).
#pragma once

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "meshes/quadrature.hpp"

namespace bemgen {

using Complex = std::complex<double>;

using meshes::GaussRule;

/// e^{z} E₁(z) for complex z ≠ 0 (principal branch, cut along the negative real axis).
Complex exp_e1(Complex z);

struct WaveIntegrals {
  double F = 0.0;   ///< PV ∫ e^{−tY} J₀(tX)/(t−1) dt
  double F1 = 0.0;  ///< PV ∫ e^{−tY} J₁(tX)/(t−1) dt
};

/// The two principal-value integrals at X ≥ 0, Y ≥ 0, (X, Y) ≠ 0, to ~1e-10: the θ-integral
/// within ρ ≤ 40, the far-field series beyond.
WaveIntegrals wave_integrals(double X, double Y);
/// The θ-integral alone (any ρ; slow and exact) and the far-field series alone (ρ ≳ 30).
WaveIntegrals wave_integrals_by_quadrature(double X, double Y);
WaveIntegrals wave_integrals_far_field(double X, double Y);

/// F, F₁ and the two Bessel terms of the wave part together, fast (~0.08 µs): within ρ ≤ 40 from
/// a table of piecewise polynomials built from wave_integrals on first use (thread-safe, ~0.3 s CPU),
/// with the logarithmic singularity at the origin subtracted analytically; the far-field series
/// beyond. Within 2e-8 of max(1, |F|) (tests; 1.1e-8 measured).
struct WaveFunctions {
  double F = 0.0, F1 = 0.0;
  double decay_j0 = 0.0;  ///< e^{−Y} J₀(X)
  double decay_j1 = 0.0;  ///< e^{−Y} J₁(X)
};
WaveFunctions wave_functions(double X, double Y);
/// Builds that table now if not yet built: outside a parallel region its construction runs on
/// every OpenMP thread (on first use inside one, on one thread while the others wait).
void build_wave_table();

/// The wave part of G (everything but 1/r + 1/r₁) and its gradient with respect to the field point x.
struct WaveTerm {
  Complex value;
  Eigen::Vector3cd gradient;
};
WaveTerm infinite_depth_wave_term(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K);

}  // namespace bemgen
