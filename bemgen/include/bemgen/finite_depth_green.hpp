// Free-surface Green function in water of finite depth h (seabed z = −h, free surface z = 0; time
// dependence e^{iωt}, K = ω²/g, k₀ tanh k₀h = K). Units: m, 1/m. Normalised like the deep-water one,
// G ~ 1/r near the source, with the field point x = (x, y, z) and the source ξ = (ξ, η, ζ):
//   G = 1/r + 1/r₁ + 1/r₂ + W,   r₁ = |x − (ξ, η, −ζ)|,  r₂ = |x − (ξ, η, −2h − ζ)| (seabed image).
// W, the part returned here, has two representations (John 1950; Wehausen & Laitone 1960 §13):
// near (R < h/2): G − 1/r − 1/r₂ = PV∫₀^∞ (k + K) E(k) J₀(kR) / Δ(k) dk − iπ Res(k₀), with
//   Δ(k) = k − K − (k + K) e^{−2kh},
//   E(k) = e^{k(z+ζ)} + e^{−k(2h−z+ζ)} + e^{−k(2h+z−ζ)} + e^{−k(z+ζ+4h)};
// its slowly decaying part (k + K) e^{k(z+ζ)} J₀/(k − K) is the deep-water integrand, whose PV
// integral is 1/r₁ + Re of the deep-water wave term (green_function.hpp), so the rest decays like
// e^{−k(2h − |z − ζ|)} and is integrated by a composite Gauss rule, each pole's residue subtracted
// over a symmetric window (where PV∫ dk/(k − p) = 0);
// far (R ≥ h/2): the eigenfunction series
//   G = −π A E(k₀) [Y₀(k₀R) + i J₀(k₀R)] + 4 Σₙ Nₙ cos kₙ(z+h) cos kₙ(ζ+h) K₀(kₙR),
//   A = (k₀ + K)/Δ'(k₀),  Nₙ = (kₙ² + K²)/(h(kₙ² + K²) − K),  kₙ tan kₙh = −K,
// (A E(k₀)/2 = (k₀² − K²) cosh k₀(z+h) cosh k₀(ζ+h)/(h(k₀² − K²) + K), John's coefficient, written
// without overflow). The imaginary part is −iπ A E(k₀) J₀(k₀R) in both.
// Fast route (wave_term, R < h/2): the integrand's exponentials come in two families, e^{k(z+ζ)}
// and e^{−k(4h+z+ζ)} (functions of R and s = z + ζ) and e^{−k(2h∓(z−ζ))} (of R and d = z − ζ), so
// the PV integral is L(R, s) + J(R, d), each tabulated once per frequency on Chebyshev patches in
// (R², s) and (R², d²) (both even in R, J even in d) from one wavenumber rule shared by all nodes.
// ω = ∞ (K = ∞): φ = 0 on the free surface, G = 1/r − 1/r₁ + 1/r₂ + W with the integrand
// −E(k) J₀/(1 + e^{−2kh}) and kₙ = (n − ½)π/h, Nₙ = 1/h.
// ω = 0 (K = 0): ∂φ/∂z = 0 on the free surface and the seabed. G has no limit: it grows like
// −(2/h)(ln(k₀h/2) + γ) − iπ/h. What is left without that constant (as WAMIT's PER = −1 in finite
// depth, tests) is G₀ = −(2/h) ln(R/h) + (4/h) Σₙ cos nπ(z+h)/h cos nπ(ζ+h)/h K₀(nπR/h), kₙ = nπ/h.
// Its near form is the integral of E(k) J₀/(1 − e^{−2kh}), less the deep-water part, and
// regularised at k = 0 (finite_depth_green.cpp). The added mass that follows differs from the
// finite-frequency one by (ρ/(2πh)) Q_i Q_j (ln(2/(k₀h)) − γ) + o(1), Q the flux ∬ n_i dS (heave:
// the waterplane area).
#pragma once

#include <memory>
#include <vector>

#include "bemgen/green_function.hpp"

namespace bemgen {

/// The real root k₀ of k tanh kh = K (1/m); K > 0, h > 0.
double finite_depth_wavenumber(double K, double depth);
/// The first `count` roots kₙ > 0 of k tan kh = −K, kₙh ∈ ((n − ½)π, nπ); K = ∞ gives (n − ½)π/h.
std::vector<double> evanescent_wavenumbers(double K, double depth, int count);

/// W with, besides its field-point gradient, its derivative with respect to the source depth ζ
/// (W depends on z and ζ apart, not on z + ζ alone as in deep water).
struct FiniteDepthTerm : WaveTerm {
  Complex source_dz = 0.0;
};

class FiniteDepthTable;

class FiniteDepthGreen {
 public:
  /// K = ω²/g > 0, 0 for the ω = 0 limit (G₀ above) or +infinity for the ω = ∞ limit; depth h > 0 (m).
  FiniteDepthGreen(double K, double depth);

  double wavenumber() const { return k0_; }  ///< k₀ (0 for K = 0, infinite for K = ∞)
  /// The sign of 1/r₁ in G: +1, or −1 for K = ∞.
  double image_sign() const { return infinite_ ? -1.0 : 1.0; }

  /// W = G − 1/r − (image sign)/r₁ − 1/r₂ and its gradient with respect to x; both points in the
  /// water (−h ≤ z, ζ ≤ 0), not both on the free surface above each other. Fast: the near form
  /// from this frequency's tables (within 1e-6 of the direct near_field, tests), the far series
  /// with tabulated K₀, K₁.
  FiniteDepthTerm wave_term(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const;
  /// The two representations alone: near (any R, costly for R ≫ h) and far (R > 0, slow as R → 0).
  FiniteDepthTerm near_field(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const;
  FiniteDepthTerm far_field(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const;

  /// Beyond this horizontal distance (in depths) the series is used.
  static constexpr double kFarFieldDistance = 0.5;

 private:
  /// far_field, with K₀ and K₁ from std::cyl_bessel_k or, fast, from a table of it (1e-14).
  FiniteDepthTerm eigenfunction_series(const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                                       bool tabulated_bessel) const;
  /// Adds Re of the deep-water wave term (the deep-water integrand's PV integral less 1/r₁).
  void add_deep_water_part(FiniteDepthTerm& t, const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double R) const;
  /// 0 < K < ∞: the pole at k₀, its residue and the deep-water part.
  bool has_propagating_mode() const { return !infinite_ && !zero_frequency_; }

  double K_, h_, k0_ = 0.0;
  bool infinite_, zero_frequency_;
  double pole_factor_ = 0.0;                       ///< A = (k₀ + K)/Δ'(k₀)
  std::vector<double> evanescent_, norms_;         ///< kₙ and Nₙ
  std::shared_ptr<const FiniteDepthTable> table_;  ///< L and J of the near form (shared by copies)
};

}  // namespace bemgen
