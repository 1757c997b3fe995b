// Øye's dynamic inflow model (Snel & Schepers 1995, "Joint investigation of dynamic inflow effects and
// implementation of an engineering method", ECN-C--94-107, JOULE II; AeroDyn's DBEMT_Mod 1/2, OpenFAST
// AeroDyn theory manual "Dynamic BEM Theory"): per blade element the induced velocity W lags the
// quasi-steady BEM one, W_qs, through two first-order filters,
//   W_int + τ1 dW_int/dt = W_qs + k τ1 dW_qs/dt,     W + τ2 dW/dt = W_int,
//   τ1 = 1.1 / (1 − 1.3 min(ā, 0.5)) R / Ū0,          τ2 = (0.39 − 0.26 (r/R)²) τ1,   k = 0.6.
// Discrete in time: advanced once per accepted step, exact for W_qs linear over the step and τ1, τ2
// held. Equations and choices: src/aero/README.md, "Dynamic stall and dynamic inflow". SI units.
#pragma once

#include <Eigen/Core>
#include <span>

#include "tdsim/aero/bem.hpp"

namespace tdsim::aero {

/// Øye's coupling constant k (Snel & Schepers 1995; AeroDyn's DBEMT: "usually chosen as k = 0.6").
inline constexpr double kOyeCoupling = 0.6;

struct DynamicInflowOptions {
  bool enabled = false;
  double coupling = kOyeCoupling;  ///< k
};

/// One element's filter state. Vectors are (axial, tangential) induced velocities in the element frame
/// of bem.hpp (x normal to the rotor plane downwind, y along the element's motion), m/s: see
/// induced_velocity for their signs.
struct DynamicInflowState {
  Eigen::Vector2d intermediate = Eigen::Vector2d::Zero();       ///< W_int
  Eigen::Vector2d induced = Eigen::Vector2d::Zero();            ///< W, the dynamic induced velocity
  Eigen::Vector2d last_quasi_steady = Eigen::Vector2d::Zero();  ///< W_qs at the end of the last advance
  bool initialised = false;
  template <class A, class S>  // for checkpoints (tdsim/checkpoint.hpp)
  static void fields(A& a, S& s) {
    a(s.intermediate, s.induced, s.last_quasi_steady, s.initialised);
  }
};

struct DynamicInflowTimes {
  double tau1 = 0.0;  ///< s
  double tau2 = 0.0;  ///< s
};

/// Øye's τ1 and τ2 for an element at `radius` (from the shaft) of a rotor of `tip_radius`, with the
/// disc-mean axial induction ā (min(ā, 0.5) as in the formula) and the disc-mean wind speed Ū0 (m/s,
/// along the shaft). τ1 is capped at 100 s (AeroDyn's DBEMT plateau) and r/R at 1.
DynamicInflowTimes oye_time_constants(double mean_axial_induction, double tip_radius, double wind_speed, double radius);

/// The steady state at `quasi_steady`: W = W_int = W_qs (the first call of advance does this too).
void initialise(DynamicInflowState& state, const Eigen::Vector2d& quasi_steady);

/// Advances `state` by dt with W_qs linear in time from state.last_quasi_steady to `quasi_steady`
/// (exact to round-off for that input and τ1, τ2 held over the step). dt = 0 is a jump of W_qs at an
/// instant: W and the continuous part W_int − k W_qs keep their values, W_int jumps by k ΔW_qs. An
/// uninitialised state is initialised at `quasi_steady` instead.
void advance(DynamicInflowState& state, const Eigen::Vector2d& quasi_steady, const DynamicInflowTimes& times, double dt,
             double coupling = kOyeCoupling);

/// The induced velocity (m/s) in the element frame of the induction factors a, a' on `inflow`:
/// W = (−a V_x, −a' V_y), V_x = (wind − element velocity)·x, V_y = −(wind − element velocity)·y, so
/// that the induced relative wind is (V_x (1 − a), V_y (1 + a')) as in BladeElementMomentum::solve.
Eigen::Vector2d induced_velocity(const ElementInflow& inflow, double axial_induction, double tangential_induction);

struct InductionFactors {
  double axial = 0.0;       ///< a
  double tangential = 0.0;  ///< a'
};

/// The inverse of induced_velocity on `inflow`: a = −W_x / V_x, a' = −W_y / V_y (0 where |V_x| or
/// |V_y| ≤ 1e-6 m/s), for BladeElementMomentum::solve_with_induction.
InductionFactors induction_factors(const ElementInflow& inflow, const Eigen::Vector2d& induced);

/// The disc-mean axial induction ā of all elements (blade-major, as solve_all gives them): the
/// annulus-area (r dr, trapezoids over the nodes) weighted mean over the blades, r = distance cos(precone).
double disc_mean_axial_induction(const Rotor& rotor, std::span<const ElementSolution> elements);

}  // namespace tdsim::aero
