// Exact integrals of the Rankine source 1/|x − ξ| over a flat polygonal panel and their gradient
// with respect to the field point x (Newman 1986, J. Eng. Math. 20; Hess & Smith 1967):
//   Φ(x) = ∫ dS/r = Σ_k [(ξ_k − x)·m_k] Q_k − h Ω,   ∇Φ = −Σ_k m_k Q_k − n Ω,
// with n the panel normal from its vertex order (right-hand rule), h = (x − ξ₁)·n, m_k = t_k × n the
// in-plane outward normal of edge k, Q_k = ln[(r_k + r_{k+1} + s_k)/(r_k + r_{k+1} − s_k)] the integral
// of 1/r along the edge, and Ω = ∫ h/r³ dS the signed solid angle (→ ±2π on the panel).
#pragma once

#include <Eigen/Core>
#include <array>

namespace bemgen {

struct FlatPanel {
  std::array<Eigen::Vector3d, 4> vertex;
  int vertex_count = 4;
};

struct SourceIntegral {
  double potential = 0.0;
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
};

/// ∫ over the panel of 1/|x − ξ| dS and its x-gradient. With `on_panel`, x is a point of the panel
/// itself and the gradient is the limit from the side the normal points to (n·∇Φ = −2π).
SourceIntegral rankine_source(const FlatPanel& panel, const Eigen::Vector3d& x, bool on_panel = false);

/// The panel mirrored in the free surface z = 0.
FlatPanel mirrored(const FlatPanel& panel);

}  // namespace bemgen
