// Blade-element momentum theory for a rotor (tdsim/aero/rotor.hpp), solved per element on the
// inflow angle φ with one residual whose root is always bracketed (Ning 2014, "A simple solution
// method for the blade element momentum equations with guaranteed convergence", Wind Energy 17,
// 1327–1345), with Prandtl tip and hub losses, Buhl's high-induction correction and, as an option,
// the Pitt–Peters skewed-wake correction of AeroDyn. Equations and choices: src/aero/README.md.
// SI units: m, s, rad, N/m for the loads per blade length, N and N m for the rotor sums.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <numbers>
#include <span>
#include <vector>

#include "tdsim/aero/rotor.hpp"

namespace tdsim::aero {

struct BemOptions {
  bool tip_loss = true;
  bool hub_loss = true;
  bool tangential_induction = true;
  /// Drag in the induction equations (CCBlade does; AeroDyn's AIDrag/TIDrag, False in the OC3 deck).
  bool drag_in_induction = false;
  /// a → a (1 + K (r/R) tan(χ/2) cos ψ), χ = (1 + 0.6 a) χ0 (AeroDyn's Skew_Mod 1, SkewRedistr_Mod 1).
  bool skewed_wake = false;
  double skew_factor = 15.0 * std::numbers::pi / 32.0;  ///< K
  /// Warm steps stop at |residual| ≤ tolerance (φ then within ~tolerance rad, the loads within
  /// ~10 tolerance relative); the bracketed search narrows φ to 1e-3 tolerance.
  double tolerance = 1e-8;
};

/// One element's inflow, in the element frame: x normal to the (coned) rotor plane, downwind; y the
/// direction the element moves in when the rotor turns; z along the blade, outwards.
struct ElementInflow {
  Eigen::Vector3d wind = Eigen::Vector3d::Zero();              ///< undisturbed air velocity at the element (m/s)
  Eigen::Vector3d element_velocity = Eigen::Vector3d::Zero();  ///< the element's own velocity (m/s)
  double pitch = 0.0;                                          ///< blade pitch, positive towards feather (rad)
  double skew_angle = 0.0;        ///< χ0: between the rotor axis and the inflow (rad), for skewed_wake
  double cos_skew_azimuth = 0.0;  ///< cos ψ, ψ from the disc's most downwind position, for skewed_wake
};

/// The solved element. Forces per blade length: normal along x, tangential along y (driving).
struct ElementSolution {
  double axial_induction = 0.0;       ///< a (after the skew correction when it is on)
  double tangential_induction = 0.0;  ///< a'
  double inflow_angle = 0.0;          ///< φ (rad), from the rotor plane
  double angle_of_attack = 0.0;       ///< α = φ − twist − pitch (rad)
  double cl = 0.0;
  double cd = 0.0;
  double cm = 0.0;
  double relative_speed = 0.0;    ///< W (m/s)
  double normal_force = 0.0;      ///< N/m
  double tangential_force = 0.0;  ///< N/m
  int residual_evaluations = 0;
};

/// What a solve remembers for the next one: φ, the residual's slopes there, the polar interval.
struct WarmStart {
  double inflow_angle = 0.0;
  double slope = 0.0;                  ///< ∂f/∂φ at the last solution
  double speed_ratio = 0.0;            ///< λ_r = V_y / V_x of the last solve
  double angle_per_speed_ratio = 0.0;  ///< dφ/dλ_r at the last solution
  std::size_t polar_hint = 0;
  bool valid = false;
  /// The last solve's final φ (after any skew correction), its sine and cosine: the reference
  /// from which solve_with_induction finds φ without an atan2.
  double solved_angle = 0.0, solved_sin = 0.0, solved_cos = 1.0;
};

/// The residual's terms at one inflow angle (Ning 2014).
struct ResidualTerms {
  double residual = 0.0;
  double axial_induction = 0.0;
  double tangential_induction = 0.0;
  double loss_factor = 1.0;             ///< F = F_tip F_hub
  double sin_phi = 0.0, cos_phi = 1.0;  ///< of the φ the terms are at (the solve reuses them at the root)
  PolarCoefficients coefficients;
};

/// A uniform inflow on the rigid rotor turning at a constant speed.
struct OperatingPoint {
  /// Air velocity in the rotor frame: x along the shaft, downwind; z up in the plane of the shaft
  /// and the vertical (tilt and yaw misalignment are its directions), m/s.
  Eigen::Vector3d wind = Eigen::Vector3d::Zero();
  double rotor_speed = 0.0;  ///< rad/s, about +x
  double pitch = 0.0;        ///< rad, all blades
  double azimuth = 0.0;      ///< rad, blade 1 from z, turning with the rotor
};

struct RotorLoads {
  double thrust = 0.0;                    ///< N, along the shaft
  double torque = 0.0;                    ///< N m, about the shaft
  double power = 0.0;                     ///< W, torque × rotor speed
  double power_coefficient = 0.0;         ///< power / (½ ρ A |wind|³), A the coned disc
  double thrust_coefficient = 0.0;        ///< thrust / (½ ρ A |wind|²)
  std::vector<ElementSolution> elements;  ///< blade-major: blade b, node k at b × nodes + k
};

class BladeElementMomentum {
 public:
  /// A node whose airfoil index is not in rotor.airfoils is a meshes::InputError.
  explicit BladeElementMomentum(Rotor rotor, BemOptions options = {});

  const Rotor& rotor() const { return rotor_; }
  const BemOptions& options() const { return options_; }
  std::size_t node_count() const { return rotor_.nodes.size(); }

  /// Node k's residual at inflow angle φ for the relative-wind components vx (normal, > 0) and
  /// vy (tangential, > 0); the polar is read at Re of √(vx² + vy²).
  ResidualTerms residual(std::size_t node, double phi, double vx, double vy, double pitch,
                         std::size_t& polar_hint) const;

  /// Solves node k: the warm start's φ moved along dφ/dλ_r to the new λ_r, a Newton step with its
  /// slope, then secant steps; any failure (no warm start, a step out of (0, π/2], no convergence in
  /// a few steps) falls back to Ning's bracketed Brent search, which always converges.
  ElementSolution solve(std::size_t node, const ElementInflow& inflow, WarmStart& warm) const;

  /// Node k's loads at `inflow` with the induction held at a and a' (a wake frozen since the last
  /// solve, `last`: the velocity triangle and the polar, no iteration).
  ElementSolution solve_with_induction(std::size_t node, const ElementInflow& inflow, double axial_induction,
                                       double tangential_induction, const WarmStart& last) const;

  /// All blades' elements, blade-major (element b × nodes + k), warm starts alike.
  void solve_all(std::span<const ElementInflow> inflows, std::span<WarmStart> warm,
                 std::span<ElementSolution> solutions) const;

  /// The elements' inflow at an operating point (blade-major), as solve_all takes it.
  std::vector<ElementInflow> inflows(const OperatingPoint& point) const;

  /// Thrust, torque, power and their coefficients at an operating point. `warm` holds one WarmStart
  /// per element (resized when it does not fit).
  RotorLoads evaluate(const OperatingPoint& point, std::vector<WarmStart>& warm) const;

 private:
  struct Element {
    double distance = 0.0;  ///< from the rotor apex along the blade (m)
    double radius = 0.0;    ///< from the shaft axis (m)
    /// Prandtl's f = scale/|sin φ| at the tip, (B/2)(R − r)/r, and at the hub, (B/2)(r − R_hub)/R_hub.
    double tip_loss_scale = 0.0, hub_loss_scale = 0.0;
    double solidity = 0.0;  ///< B c / (2π r)
    double chord = 0.0;
    double twist = 0.0;
    std::size_t airfoil = 0;  ///< index into rotor_.airfoils (an index survives copies)
  };
  /// The residual at φ whose sine and cosine are s and c.
  ResidualTerms residual(const Element& e, double phi, double s, double c, double lambda_r, double reynolds,
                         double pitch, std::size_t& polar_hint) const;

  Rotor rotor_;
  BemOptions options_;
  std::vector<Element> elements_;
};

}  // namespace tdsim::aero
