// Time integrators, a strategy chosen by name (tdsim/README.md, *Architecture*), each tested by name: `rk4` (classic
// Runge-Kutta), `abm4` (Adams-Bashforth-Moulton predictor-corrector, PECE, started by rk4, as
// ElastoDyn), `trapezoidal` (implicit, A-stable, second order; modified Newton with a finite-
// difference Jacobian kept while it converges) for stiff models.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "tdsim/checkpoint.hpp"

namespace tdsim {

/// dy/dt = f(t, y): what an integrator advances — the whole system (SystemOde, simulation.hpp), or a
/// component's own sub-stepped states (a lumped-mass mooring line).
class Ode {
 public:
  virtual ~Ode() = default;
  virtual void rates(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) = 0;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Advances y from t to t + dt. It does not accept the step for anything else: the caller does
  /// (the simulation loop updates the discrete states).
  virtual void step(Ode& ode, double t, Eigen::VectorXd& y, double dt) = 0;
  /// The largest ω·dt this method keeps stable for an undamped oscillator (∞: A-stable).
  virtual double stability_limit() const = 0;
  /// What it carries from step to step (a multistep history, a kept Jacobian) into a checkpoint, and
  /// back; nothing for a one-step method.
  virtual void save(CheckpointWriter& out) const { (void)out; }
  virtual void load(CheckpointReader& in) { (void)in; }
};

/// The integrator called `name`; an unknown name is an InputError naming `where` and the choices.
std::unique_ptr<Integrator> make_integrator(const std::string& name, const std::string& where);
const std::vector<std::string>& integrator_names();

}  // namespace tdsim
