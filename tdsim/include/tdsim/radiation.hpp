// Radiation memory of the Cummins equation, F_rad = −A∞ q̈ − ∫₀^t K(t−τ) q̇(τ) dτ, over the full n×n
// coupled matrices: retardation functions from B(ω), their inverse transforms (checks), direct
// convolution and a fitted state-space realisation.
//
// Units: t in s, ω in rad/s, K in the units of B per second (N/m/s …), q̇ in m/s or rad/s, forces in
// N or N m. Phase convention e^{iωt}: ∫₀^∞ K(t) e^{−iωt} dt = B(ω) + iω (A(ω) − A∞).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tdsim/hydro_database.hpp"

namespace tdsim {

/// K(t) = (2/π) ∫₀^∞ B(ω) cos(ωt) dω, n×n at t_k = k·dt, k = 0..steps.
struct RetardationFunctions {
  double dt = 0.0;
  std::vector<Eigen::MatrixXd> values;

  int dof_count() const { return values.empty() ? 0 : static_cast<int>(values.front().rows()); }
  double duration() const { return dt * static_cast<double>(values.size() - 1); }
};

/// B(ω) is taken piecewise linear through (0, 0) and the database's frequencies, then the power-law
/// tail of HydroDatabase::damping_tail_exponents() beyond ω_max; the transform of that curve is exact.
struct RetardationOptions {
  double dt = 0.05;        ///< s
  double duration = 60.0;  ///< cut-off, s
};

RetardationFunctions retardation_functions(const HydroDatabase& db, const RetardationOptions& options);
/// The inverse transforms of the piecewise-linear K over [0, T] (checks):
/// B(ω) = ∫₀^T K(t) cos ωt dt, A(ω) − A∞ = −(1/ω) ∫₀^T K(t) sin ωt dt.
Eigen::MatrixXd damping_from_retardation(const RetardationFunctions& k, double omega);
Eigen::MatrixXd added_mass_from_retardation(const RetardationFunctions& k, double omega, const Eigen::MatrixXd& a_inf);
/// A∞ from Ogilvie's relation A∞ = A(ω) + (1/ω) ∫₀^T K(t) sin ωt dt: per entry the median of its
/// values at the database's frequencies with ω T ≥ 4π (all of them when none is), robust to an
/// irregular-frequency spike (used when the database has no PER = 0).
Eigen::MatrixXd infinite_frequency_added_mass(const HydroDatabase& db, const RetardationFunctions& k);

/// Direct convolution μ(t) = ∫₀^t K(t−τ) q̇(τ) dτ over the stored history (trapezoid rule at the
/// spacing dt of K, which is zero beyond its duration); the caller pushes q̇ at every committed step
/// of that same dt. Between pushes (the stages of a step, t = t_m + c·dt) the history integral takes
/// K at the shifted lags (linear in c between the neighbouring samples) and the partial interval
/// [t_m, t] is added by the trapezoid rule with the stage's own q̇ at its end, so μ is consistent
/// (second order) at every stage offset, not only at the pushes.
class ConvolutionRadiation {
 public:
  explicit ConvolutionRadiation(RetardationFunctions k);
  void reset();
  /// q̇ at t = t_last + dt (first push: t = 0).
  void push(const Eigen::VectorXd& velocity);
  /// Adds −μ(t_m + offset·dt) to `force`, t_m the time of the last push, with `velocity` the q̇ at
  /// that time (the partial step since t_m by the trapezoid rule; at offset 0 that interval is empty
  /// and the pushed q̇ counts). offset is clamped to [0, 1].
  void add_force(const Eigen::VectorXd& velocity, double offset, Eigen::VectorXd& force) const;
  Eigen::VectorXd force(const Eigen::VectorXd& velocity, double offset = 0.0) const;

  double dt() const { return k_.dt; }
  int dof_count() const { return k_.dof_count(); }
  long pushes() const { return pushes_; }

 private:
  RetardationFunctions k_;
  Eigen::MatrixXd kernel_;   ///< [K(steps) … K(1)], n × n·steps
  Eigen::MatrixXd history_;  ///< q̇ per column, a ring buffer of the last steps + 1 pushes, stored twice
  long pushes_ = 0;
  /// Σ_{j≥1} w_j K(j dt) q̇_{m−j} (trapezoid weights of t_m) and the same sum of the next step,
  /// Σ_{j≥0} w'_j K((j+1) dt) q̇_{m−j} (weights of t_{m+1}, without its own sample); K(0) q̇_m, K(dt) q̇_m.
  Eigen::VectorXd older_part_, next_part_, k0_last_, k1_last_;
};

/// State-space approximation, per matrix entry (i,j): ẋ = A x + B q̇_j, μ_ij = C x, assembled into one
/// block system ẋ_r = A_r x_r + B_r q̇, F_rad,memory = −C_r x_r, with residues corrected so that the
/// fit is dissipative (sym Re H(iω) ≥ 0 on a grid that follows its poles).
struct StateSpaceRadiation {
  Eigen::MatrixXd A, B, C;              ///< ns×ns (block diagonal), ns×n, n×ns
  std::vector<int> entry_order;         ///< n*n, row-major (i*n + j), the order of each entry (0 = skipped)
  double max_relative_rms_error = 0.0;  ///< of the fitted K vs K, relative to each entry's max |K|
  /// of the fitted H(iω) vs K's transform, max over the check grid relative to each entry's max |H|
  double max_relative_transfer_error = 0.0;
  bool dissipative = false;
  /// the tolerance the orders were chosen to: the stated one, halved (up to 4 times) until the
  /// passivity correction succeeds
  double tolerance = 0.0;
  /// min over the passivity grid of the smallest eigenvalue of S Re H(iω) S (symmetrised),
  /// S = diag(1/√max_ω Re H_ii): of the fit as chosen, and after the residue correction
  double raw_scaled_dissipation = 0.0, scaled_dissipation = 0.0;
  /// the correction's largest change of an entry's K, RMS relative to its max |K| (included in
  /// max_relative_rms_error)
  double passivity_change = 0.0;
  std::string passivity_stopped;  ///< why the correction stopped before it was done (empty: it was not cut short)
  struct Block {
    int row, col, offset, order;  ///< entry (row, col); its states offset .. offset + order − 1
  };
  std::vector<Block> blocks;

  int state_count() const { return static_cast<int>(A.rows()); }
  /// H(iω) = C (iωI − A)^{-1} B ≈ B(ω) + iω (A(ω) − A∞).
  Eigen::MatrixXcd transfer(double omega) const;
};

/// The realisation evaluated in one pass over its states: in real modal form A is tridiagonal and B
/// and C hold one coefficient per state, so ẋ_r and −C_r x_r cost O(states).
class StateSpaceRates {
 public:
  explicit StateSpaceRates(const StateSpaceRadiation& fit);
  int state_count() const { return static_cast<int>(diagonal_.size()); }
  /// rates = A_r x + B_r q̇ (overwritten) and force −= C_r x.
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::VectorXd& velocity,
                Eigen::Ref<Eigen::VectorXd> rates, Eigen::VectorXd& force) const;

 private:
  Eigen::VectorXd diagonal_, lower_, upper_, input_, output_;
  std::vector<int> column_, row_;  ///< per state: the DOF whose velocity drives it, the DOF it acts on
};

struct StateSpaceOptions {
  double tolerance = 0.02;  ///< relative RMS error of each entry's K, relative to its max |K|
  int max_order = 12;
  double passivity_seconds = 60.0;  ///< wall-clock budget of the passivity correction, all attempts together
};

/// Per entry: the eigensystem realisation (Kung) of the Hankel matrix of K samples gives the poles
/// of each order; the residues are then fitted to every sample by least squares; the lowest stable
/// order whose K (RMS) and H(iω) (max over ω = 0 and 400 frequencies from π/T to π/dt) are both
/// within the tolerance is kept (else the most accurate). Entries whose K vanishes are skipped. The
/// residues are then corrected, poles kept, until the fit is dissipative (residue perturbation); if
/// that fails the tolerance is halved and the whole repeated, up to 4 times, within the time and
/// size bounds of the correction (passivity_stopped says when one cut it short).
StateSpaceRadiation fit_state_space(const RetardationFunctions& k, const StateSpaceOptions& options);

}  // namespace tdsim
