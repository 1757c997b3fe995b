#include "tdsim/integrators.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <deque>
#include <limits>

#include "meshes/error.hpp"

namespace tdsim {

namespace {

class RungeKutta4 final : public Integrator {
 public:
  void step(Ode& ode, double t, Eigen::VectorXd& y, double dt) override {
    ode.rates(t, y, k1_);
    trial_ = y + 0.5 * dt * k1_;
    ode.rates(t + 0.5 * dt, trial_, k2_);
    trial_ = y + 0.5 * dt * k2_;
    ode.rates(t + 0.5 * dt, trial_, k3_);
    trial_ = y + dt * k3_;
    ode.rates(t + dt, trial_, k4_);
    y += dt / 6.0 * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  }
  double stability_limit() const override { return 2.8; }

 private:
  Eigen::VectorXd trial_, k1_, k2_, k3_, k4_;
};

/// PECE with the 4-step Adams-Bashforth predictor and the 3-step Adams-Moulton corrector.
class AdamsBashforthMoulton4 final : public Integrator {
 public:
  void step(Ode& ode, double t, Eigen::VectorXd& y, double dt) override {
    Eigen::VectorXd f_new;
    if (history_.empty()) {
      ode.rates(t, y, f_new);
      history_.push_front(f_new);
    }
    if (history_.size() < 4) {  // start-up by rk4, keeping the rates it passes through
      starter_.step(ode, t, y, dt);
      ode.rates(t + dt, y, f_new);
      history_.push_front(f_new);
      return;
    }
    const auto& f = history_;  // f[0] = f_n, f[1] = f_{n−1}, …
    const Eigen::VectorXd predicted = y + dt / 24.0 * (55.0 * f[0] - 59.0 * f[1] + 37.0 * f[2] - 9.0 * f[3]);
    Eigen::VectorXd f_predicted;
    ode.rates(t + dt, predicted, f_predicted);
    y += dt / 24.0 * (9.0 * f_predicted + 19.0 * f[0] - 5.0 * f[1] + f[2]);
    ode.rates(t + dt, y, f_new);
    history_.push_front(f_new);
    history_.pop_back();
  }
  // PECE amplifies an undamped oscillation slightly at every ω·dt (1.6e-7 per step at 0.1, 1e-4 at
  // 0.3, 0.12 at 1.0): 0.3 keeps that below 1e-4 per step; damping in the model absorbs it.
  double stability_limit() const override { return 0.3; }
  void save(CheckpointWriter& out) const override { out(history_); }
  void load(CheckpointReader& in) override { in(history_); }

 private:
  std::deque<Eigen::VectorXd> history_;
  RungeKutta4 starter_;
};

/// y_{n+1} = y_n + dt/2 (f_n + f_{n+1}), solved by modified Newton.
class Trapezoidal final : public Integrator {
 public:
  void step(Ode& ode, double t, Eigen::VectorXd& y, double dt) override {
    Eigen::VectorXd f0, f1;
    ode.rates(t, y, f0);
    Eigen::VectorXd next = y + dt * f0;
    for (int attempt = 0; attempt < 2; ++attempt) {
      if (!solver_ || dt != jacobian_dt_) refresh(ode, t + dt, next, dt);
      bool converged = false;
      Eigen::VectorXd trial = next;
      for (int iteration = 0; iteration < 8 && !converged; ++iteration) {
        ode.rates(t + dt, trial, f1);
        const Eigen::VectorXd residual = trial - y - 0.5 * dt * (f0 + f1);
        const Eigen::VectorXd delta = solver_->solve(residual);
        trial -= delta;
        converged = delta.norm() <= 1e-10 * (1.0 + trial.norm());
      }
      if (converged) {
        next = trial;
        break;
      }
      if (attempt == 1) {
        throw meshes::Error(
            fmt::format("the trapezoidal integrator did not converge at t = {} s; reduce "
                        "simulation.dt",
                        t));
      }
      solver_.reset();  // a fresh Jacobian, once
    }
    y = next;
  }
  double stability_limit() const override { return std::numeric_limits<double>::infinity(); }
  /// The kept iteration matrix, factorised again on load (the same factors: LU is deterministic).
  void save(CheckpointWriter& out) const override { out(bool(solver_), iteration_matrix_, jacobian_dt_); }
  void load(CheckpointReader& in) override {
    bool kept = false;
    in(kept, iteration_matrix_, jacobian_dt_);
    solver_.reset();
    if (kept) solver_ = std::make_unique<Eigen::PartialPivLU<Eigen::MatrixXd>>(iteration_matrix_);
  }

 private:
  void refresh(Ode& ode, double t, const Eigen::VectorXd& y, double dt) {
    const auto m = y.size();
    Eigen::MatrixXd j(m, m);
    Eigen::VectorXd f, fh;
    ode.rates(t, y, f);
    for (Eigen::Index i = 0; i < m; ++i) {
      const double h = 1e-7 * (1.0 + std::abs(y[i]));
      Eigen::VectorXd yh = y;
      yh[i] += h;
      ode.rates(t, yh, fh);
      j.col(i) = (fh - f) / h;
    }
    iteration_matrix_ = Eigen::MatrixXd::Identity(m, m) - 0.5 * dt * j;
    solver_ = std::make_unique<Eigen::PartialPivLU<Eigen::MatrixXd>>(iteration_matrix_);
    jacobian_dt_ = dt;
  }
  Eigen::MatrixXd iteration_matrix_;  ///< I − dt/2 ∂f/∂y, kept with its factors
  std::unique_ptr<Eigen::PartialPivLU<Eigen::MatrixXd>> solver_;
  double jacobian_dt_ = 0.0;
};

}  // namespace

const std::vector<std::string>& integrator_names() {
  static const std::vector<std::string> names{"rk4", "abm4", "trapezoidal"};
  return names;
}

std::unique_ptr<Integrator> make_integrator(const std::string& name, const std::string& where) {
  if (name == "rk4") return std::make_unique<RungeKutta4>();
  if (name == "abm4") return std::make_unique<AdamsBashforthMoulton4>();
  if (name == "trapezoidal") return std::make_unique<Trapezoidal>();
  throw meshes::InputError(fmt::format("{}: unknown integrator '{}' (expected one of: {})", where, name,
                                       fmt::join(integrator_names(), ", ")));
}

}  // namespace tdsim
