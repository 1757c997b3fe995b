// Gauss–Legendre quadrature on [0, 1], shared by the panel integrals (bemgen) and the beam modes
// (tdsim): ∫₀¹ f ≈ Σ weight_i f(node_i), exact for polynomials of degree ≤ 2n − 1.
#pragma once

#include <vector>

namespace meshes {

/// The n-point Gauss–Legendre rule on [0, 1] (nodes by Newton's method on Pₙ).
struct GaussRule {
  explicit GaussRule(int n);
  std::vector<double> node, weight;
};

}  // namespace meshes
