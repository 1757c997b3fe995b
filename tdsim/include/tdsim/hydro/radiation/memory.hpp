// The radiation force of the Cummins equation as a component: −A∞ q̈ (in the mass) − ∫ K(t − τ) q̇ dτ,
// by the dissipative state-space fit of K (continuous states), by direct convolution over the q̇
// history (a discrete state, pushed after every accepted step), or, constant, −A(ω_c) q̈ − B(ω_c) q̇.
// Each linearises to A(ω), B(ω) (constant: A(ω_c), B(ω_c)). N, N m.
#pragma once

#include <memory>

#include "tdsim/component.hpp"
#include "tdsim/hydro_database.hpp"
#include "tdsim/model_config.hpp"
#include "tdsim/radiation.hpp"

namespace tdsim {

/// ẋ = A x + B q̇, F = −C x, in one pass over the states.
class StateSpaceMemory final : public Component {
 public:
  StateSpaceMemory(const HydroDatabase& database, StateSpaceRadiation fit);
  std::string name() const override { return "radiation (state-space)"; }
  int continuous_state_count() const override { return rates_.state_count(); }
  void add_loads(const Context& c, Eigen::Ref<const Eigen::VectorXd> x, const std::any& discrete, Loads& loads,
                 Eigen::Ref<Eigen::VectorXd> rates, std::vector<double>& scratch) const override;
  void add_mass(Eigen::MatrixXd& mass) const override { mass += database_.added_mass_infinite; }
  void add_linear(double omega, LinearModel& model) const override;
  /// The fastest pole of the fit.
  double own_fastest_rate() const override;
  const StateSpaceRadiation& fit() const { return fit_; }

 private:
  const HydroDatabase& database_;
  StateSpaceRadiation fit_;
  StateSpaceRates rates_;
};

/// −∫ K(t − τ) q̇(τ) dτ over the q̇ history of the State (its discrete state).
class ConvolutionMemory final : public Component {
 public:
  ConvolutionMemory(const HydroDatabase& database, RetardationFunctions k);
  std::string name() const override { return "radiation (convolution)"; }
  std::any initial_discrete_state(const Context& c) const override;
  void update(const Context& c, std::any& discrete) const override;
  void save_discrete(const std::any& discrete, CheckpointWriter& out) const override {
    out(std::any_cast<const ConvolutionRadiation&>(discrete));
  }
  void load_discrete(CheckpointReader& in, std::any& discrete) const override {
    in(std::any_cast<ConvolutionRadiation&>(discrete));
  }
  void add_loads(const Context& c, Eigen::Ref<const Eigen::VectorXd> x, const std::any& discrete, Loads& loads,
                 Eigen::Ref<Eigen::VectorXd> rates, std::vector<double>& scratch) const override;
  void add_mass(Eigen::MatrixXd& mass) const override { mass += database_.added_mass_infinite; }
  void add_linear(double omega, LinearModel& model) const override;

 private:
  const HydroDatabase& database_;
  ConvolutionRadiation empty_;  ///< an empty history on K: every initial state is a copy (sharing K)
};

/// −A(ω_c) q̈ − B(ω_c) q̇ of one frequency.
class ConstantRadiation final : public Component {
 public:
  ConstantRadiation(const HydroDatabase& database, double omega);
  std::string name() const override { return "radiation (constant)"; }
  void add_loads(const Context& c, Eigen::Ref<const Eigen::VectorXd> x, const std::any& discrete, Loads& loads,
                 Eigen::Ref<Eigen::VectorXd> rates, std::vector<double>& scratch) const override;
  void add_mass(Eigen::MatrixXd& mass) const override { mass += a_; }
  void add_linear(double omega, LinearModel& model) const override;

 private:
  Eigen::MatrixXd a_, b_;
};

/// The radiation component the model's `hydro` asks for; the fit's notes into `notes`. A fit outside
/// its tolerance, without a stable realisation, or not dissipative (unless allowed) is an InputError
/// that says what to change.
std::unique_ptr<Component> build_radiation(const ModelConfig& config, const HydroDatabase& database,
                                           std::vector<std::string>& notes);

}  // namespace tdsim
