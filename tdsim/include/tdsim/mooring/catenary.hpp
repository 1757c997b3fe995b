// One quasi-static elastic catenary line (tdsim/src/mooring/README.md, §1: Irvine's elastic catenary
// with the seabed portion and friction of FAST v7 / MAP++): the fairlead's horizontal and vertical
// tension (H, V) for a given span, by Newton on the two closed-form equations with their analytic
// Jacobian, whose inverse is the line's in-plane stiffness. SI units: m, N, N/m.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace tdsim {

struct CatenaryLine {
  double length = 0.0;             ///< unstretched, m
  double weight = 0.0;             ///< in water per unstretched length, N/m (> 0)
  double axial_stiffness = 0.0;    ///< EA, N
  double seabed_friction = 0.0;    ///< C_B (0: none)
  bool anchored_on_seabed = true;  ///< the lower end on the seabed: a part of the line may rest there
};

struct CatenarySolution {
  double horizontal = 0.0;  ///< H, N
  double vertical = 0.0;    ///< V at the fairlead, N (> 0: the line pulls it down)
  /// ∂(l, h)/∂(H, V) at the solution (m/N); its inverse is the in-plane stiffness ∂(H, V)/∂(l, h).
  Eigen::Matrix2d jacobian = Eigen::Matrix2d::Zero();
  /// ∂(H, V)/∂(l, h) (N/m): the inverse of `jacobian`, or for a slack line only ∂V/∂h.
  Eigen::Matrix2d stiffness = Eigen::Matrix2d::Zero();
  Eigen::Vector2d span = Eigen::Vector2d::Zero();  ///< (l, h) solved for, m
  bool slack = false;                              ///< L shape: hanging straight down, the rest on the seabed, H = 0
  double seabed_length = 0.0;                      ///< unstretched length resting on the seabed, m
  double anchor_horizontal = 0.0;                  ///< N
  double anchor_vertical = 0.0;                    ///< N (> 0: the line pulls the anchor up)
  int iterations = 0;
  template <class A, class S>  // for checkpoints (tdsim/checkpoint.hpp)
  static void fields(A& a, S& s) {
    a(s.horizontal, s.vertical, s.jacobian, s.stiffness, s.span, s.slack, s.seabed_length, s.anchor_horizontal,
      s.anchor_vertical, s.iterations);
  }
};

/// The line's (l, h) and ∂(l, h)/∂(H, V) at (H, V): equations (1)–(4) of the README's §1.
struct CatenarySpan {
  Eigen::Vector2d span;
  Eigen::Matrix2d jacobian;
};
CatenarySpan catenary_span(const CatenaryLine& line, double horizontal, double vertical);

/// (H, V) for the horizontal span l ≥ 0 and the height h ≥ 0 of the fairlead above the lower end;
/// `guess` warm-starts Newton (else the λ₀ guess of Peyrot & Goulois). A line on the seabed with
/// more length than the span needs is slack (an L shape: H = 0, the hanging part's weight); a
/// suspended line with l ≈ 0 hangs vertically. A Error when Newton does not converge.
CatenarySolution solve_catenary(const CatenaryLine& line, double l, double h,
                                std::optional<Eigen::Vector2d> guess = {});

/// Warm-started from the solution at a nearby span: its stiffness predicts (H, V) at (l, h), so a
/// small move costs one evaluation of the equations.
CatenarySolution solve_catenary(const CatenaryLine& line, double l, double h, const CatenarySolution& previous);

/// The point of the line at unstretched arc length s ∈ [0, L] from its lower end: (horizontal
/// distance from the lower end, height above it), m.
Eigen::Vector2d catenary_profile(const CatenaryLine& line, const CatenarySolution& solution, double s);

}  // namespace tdsim
