// The radiation memory μ(t) = ∫₀^t K(t−τ) q̇(τ) dτ of the Cummins equation by direct convolution.
//
// Units: t in s, K in the units of B per second, q̇ in m/s or rad/s, μ in N or N m.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "tdsim/hydro/radiation/retardation.hpp"

namespace tdsim {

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

  double dt() const { return kernel_->k.dt; }
  int dof_count() const { return kernel_->k.dof_count(); }
  long pushes() const { return pushes_; }
  /// The history, for a checkpoint (tdsim/checkpoint.hpp); the kernel is the model's.
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.history_, s.pushes_, s.older_part_, s.next_part_, s.k0_last_, s.k1_last_);
  }

 private:
  /// What never changes, shared by the copies (a copy is a history, the State's value).
  struct Kernel {
    RetardationFunctions k;
    Eigen::MatrixXd lags;  ///< [K(steps) … K(1)], n × n·steps
  };
  std::shared_ptr<const Kernel> kernel_;
  Eigen::MatrixXd history_;  ///< q̇ per column, a ring buffer of the last steps + 1 pushes, stored twice
  long pushes_ = 0;
  /// Σ_{j≥1} w_j K(j dt) q̇_{m−j} (trapezoid weights of t_m) and the same sum of the next step,
  /// Σ_{j≥0} w'_j K((j+1) dt) q̇_{m−j} (weights of t_{m+1}, without its own sample); K(0) q̇_m, K(dt) q̇_m.
  Eigen::VectorXd older_part_, next_part_, k0_last_, k1_last_;
};

}  // namespace tdsim
