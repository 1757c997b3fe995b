// The analyses of tdsim's CLI (tdsim/README.md, *Analyses*): frequency-domain response of the linear model, static
// equilibrium, free decay (natural period and damping ratio), linearised eigen-analysis. SI units.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tdsim/simulation.hpp"
#include "tdsim/system.hpp"

namespace tdsim {

/// Where rao and eig linearise: the still-water equilibrium when the mooring is nonlinear, else q = 0.
Eigen::VectorXd linearisation_point(const System& system);
/// Where rao and eig linearise, and what a turning rotor changes there: about its static balance,
/// the rotor frozen at its starting azimuth, C the tangent −∂Q/∂q of the whole generalized force
/// (centrifugal stiffening, aerodynamic stiffness; the azimuth's column zero, the derivative of
/// forces periodic in it averaged over a revolution) and M the tree's at the bent blades and the
/// pitch; the gyroscopic and aerodynamic damping are left out (no multi-blade transform).
struct OperatingPoint {
  Eigen::VectorXd offsets;  ///< m, rad
  bool turning = false;
  Eigen::MatrixXd stiffness;    ///< turning: the tangent (N/m, N m/rad), zero on the held DOFs
  Eigen::MatrixXd mass_change;  ///< turning: M(offsets, pitch) − M(0)
};
/// At `about` (empty: the turning rotor's static balance, else linearisation_point).
OperatingPoint operating_point(const System& system, const Eigen::VectorXd& about = {});
/// System::linearize at the point, with a turning rotor's stiffness and mass.
LinearModel linear_model(const System& system, double omega, const OperatingPoint& point);
/// q̂(ω) per metre of wave amplitude: (−ω²(M + A(ω)) + iω(B(ω) + B_lin) + C) q̂ = X(ω, β), linearised
/// at `point`, or about `about` (empty: operating_point's).
Eigen::VectorXcd response_amplitude(const System& system, double omega, const OperatingPoint& point);
Eigen::VectorXcd response_amplitude(const System& system, double omega, const Eigen::VectorXd& about = {});

struct StaticResult {
  Eigen::VectorXd offsets;  ///< m, rad
  int iterations = 0;
  double residual = 0.0;  ///< largest generalized force left on the restrained DOFs, N or N m
  /// DOFs with no restoring stiffness at rest (held at 0: any offset is an equilibrium), and the
  /// steady force on each there (N or N m; not zero: it drifts).
  std::vector<int> unrestrained;
  std::vector<double> unrestrained_force;
};
/// Newton-Raphson on the still-water generalized force (gravity, buoyancy, mooring, stiffness) of
/// the restrained DOFs, Jacobian by central differences. A turbine's rotor turns at its initial
/// speed (its thrust and spin in the balance, its azimuth held as it starts), its induction solved
/// again at each equilibrium found until the equilibrium stays.
StaticResult static_equilibrium(const System& system);

/// Whether the model's rotor turns at its start (turbine.initial_rotor_speed_rpm > 0).
bool rotor_turns(const System& system);

struct DecayResult {
  double period = 0.0;         ///< s: the FFT peak of the 8× zero-padded record, refined parabolically
  double damping_ratio = 0.0;  ///< from the mean logarithmic decrement of the peak-to-peak swings
  int cycles = 0;
};
/// The natural period and damping of one DOF's free decay (a run in still water from an offset).
DecayResult analyse_decay(const std::vector<double>& time, const std::vector<double>& signal);

struct EigenMode {
  /// Oscillating: λ = ω² > 0. Without restoring stiffness λ ≈ 0 (below 1e-8 of the largest |λ|: any
  /// offset is an equilibrium, it drifts). Unstable: λ < 0, an offset grows as e^{t/τ}, τ = 1/√−λ.
  enum class Kind { Oscillating, NoStiffness, Unstable } kind = Kind::Oscillating;
  double omega_squared = 0.0;  ///< λ, rad²/s²
  double period = 0.0;         ///< s; infinite unless oscillating
  double omega = 0.0;          ///< rad/s, with A(ω) at this ω; 0 unless oscillating
  Eigen::VectorXd shape;       ///< largest component 1
  int dominant = 0;            ///< the DOF with the largest share of the mode's kinetic energy
};
/// "oscillating", "no stiffness", "unstable".
const char* kind_name(EigenMode::Kind kind);
/// Undamped modes of (M + A(ω), C), A iterated to ω = ω_n for every mode (each followed by its
/// shape, the modal assurance criterion against the previous iterate); sorted by λ = ω², so the
/// unstable modes come first, then those without stiffness, then the oscillating ones; at
/// operating_point (a turning rotor's balance).
std::vector<EigenMode> eigen_analysis(const System& system);

}  // namespace tdsim
