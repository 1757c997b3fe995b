#include "tdsim/integrators.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <array>
#include <deque>
#include <limits>

#include "meshes/error.hpp"

namespace tdsim {

namespace {

/// y = [q, v, x] and its rate [v, q̈, ẋ].
struct Layout {
  int n, ns;
  Eigen::VectorXd pack(const State& s) const {
    Eigen::VectorXd y(2 * n + ns);
    y << s.q, s.v, s.x;
    return y;
  }
  void unpack(const Eigen::VectorXd& y, State& s) const {
    s.q = y.head(n);
    s.v = y.segment(n, n);
    s.x = y.tail(ns);
  }
};

Eigen::VectorXd rate(const System& system, const Layout& layout, State& scratch, double t, const Eigen::VectorXd& y) {
  scratch.t = t;
  layout.unpack(y, scratch);
  Eigen::VectorXd acceleration, state_rates;
  system.rates(scratch, acceleration, state_rates);
  Eigen::VectorXd out(y.size());
  out << scratch.v, acceleration, state_rates;
  return out;
}

class RungeKutta4 final : public Integrator {
 public:
  void step(const System& system, State& s, double dt) override {
    const Layout layout{system.dof_count(), system.state_count()};
    State stage = s;
    const Eigen::VectorXd y = layout.pack(s);
    const Eigen::VectorXd k1 = rate(system, layout, stage, s.t, y);
    const Eigen::VectorXd k2 = rate(system, layout, stage, s.t + 0.5 * dt, y + 0.5 * dt * k1);
    const Eigen::VectorXd k3 = rate(system, layout, stage, s.t + 0.5 * dt, y + 0.5 * dt * k2);
    const Eigen::VectorXd k4 = rate(system, layout, stage, s.t + dt, y + dt * k3);
    layout.unpack(y + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4), s);
    s.t += dt;
    system.commit(s);
  }
  double stability_limit() const override { return 2.8; }
};

/// PECE with the 4-step Adams-Bashforth predictor and the 3-step Adams-Moulton corrector.
class AdamsBashforthMoulton4 final : public Integrator {
 public:
  void step(const System& system, State& s, double dt) override {
    const Layout layout{system.dof_count(), system.state_count()};
    State stage = s;
    const Eigen::VectorXd y = layout.pack(s);
    if (history_.empty()) history_.push_front(rate(system, layout, stage, s.t, y));
    if (history_.size() < 4) {  // start-up by rk4, keeping the rates it passes through
      starter_.step(system, s, dt);
      history_.push_front(rate(system, layout, stage, s.t, layout.pack(s)));
      return;
    }
    const auto& f = history_;  // f[0] = f_n, f[1] = f_{n−1}, …
    const Eigen::VectorXd predicted = y + dt / 24.0 * (55.0 * f[0] - 59.0 * f[1] + 37.0 * f[2] - 9.0 * f[3]);
    const Eigen::VectorXd f_predicted = rate(system, layout, stage, s.t + dt, predicted);
    const Eigen::VectorXd corrected = y + dt / 24.0 * (9.0 * f_predicted + 19.0 * f[0] - 5.0 * f[1] + f[2]);
    layout.unpack(corrected, s);
    s.t += dt;
    system.commit(s);
    history_.push_front(rate(system, layout, stage, s.t, corrected));
    history_.pop_back();
  }
  // PECE amplifies an undamped oscillation slightly at every ω·dt (1.6e-7 per step at 0.1, 1e-4 at
  // 0.3, 0.12 at 1.0): 0.3 keeps that below 1e-4 per step; damping in the model absorbs it.
  double stability_limit() const override { return 0.3; }

 private:
  std::deque<Eigen::VectorXd> history_;
  RungeKutta4 starter_;
};

/// y_{n+1} = y_n + dt/2 (f_n + f_{n+1}), solved by modified Newton.
class Trapezoidal final : public Integrator {
 public:
  void step(const System& system, State& s, double dt) override {
    const Layout layout{system.dof_count(), system.state_count()};
    State stage = s;
    const Eigen::VectorXd y = layout.pack(s);
    const Eigen::VectorXd f0 = rate(system, layout, stage, s.t, y);
    Eigen::VectorXd next = y + dt * f0;
    for (int attempt = 0; attempt < 2; ++attempt) {
      if (!solver_ || dt != jacobian_dt_) refresh(system, layout, stage, s.t + dt, next, dt);
      bool converged = false;
      Eigen::VectorXd trial = next;
      for (int iteration = 0; iteration < 8 && !converged; ++iteration) {
        const Eigen::VectorXd residual = trial - y - 0.5 * dt * (f0 + rate(system, layout, stage, s.t + dt, trial));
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
                        s.t));
      }
      solver_.reset();  // a fresh Jacobian, once
    }
    layout.unpack(next, s);
    s.t += dt;
    system.commit(s);
  }
  double stability_limit() const override { return std::numeric_limits<double>::infinity(); }

 private:
  void refresh(const System& system, const Layout& layout, State& stage, double t, const Eigen::VectorXd& y,
               double dt) {
    const auto m = y.size();
    Eigen::MatrixXd j(m, m);
    const Eigen::VectorXd f = rate(system, layout, stage, t, y);
    for (Eigen::Index i = 0; i < m; ++i) {
      const double h = 1e-7 * (1.0 + std::abs(y[i]));
      Eigen::VectorXd yh = y;
      yh[i] += h;
      j.col(i) = (rate(system, layout, stage, t, yh) - f) / h;
    }
    solver_ = std::make_unique<Eigen::PartialPivLU<Eigen::MatrixXd>>(Eigen::MatrixXd::Identity(m, m) - 0.5 * dt * j);
    jacobian_dt_ = dt;
  }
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
