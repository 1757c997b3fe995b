// The coupled system (tdsim/README.md, *Equations*; paper eqs. 5-23): the structure's tree of bodies
// plus the list of components (components.hpp builds it), each behind the one interface of
// component.hpp. The System is the immutable model: it reads and checks the database and wires the
// components; a State is what a run changes (many states per system are fine).
//   (M(q) + Σ A_c) q̈ = Q_structure(q, q̇) + Σ_components F(t, q, q̇, x, d),   ẋ = f_components(t, q, q̇, x, d)
// with A_c the components' mass terms (A∞, or A(ω_c) for constant radiation) and d their discrete
// states, held during a step. Evaluation order: the platform's motion, then the components in list
// order; after an accepted step, the discrete updates that are due. SI units.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <any>
#include <memory>
#include <string>
#include <vector>

#include "tdsim/component.hpp"
#include "tdsim/components.hpp"
#include "tdsim/hydro_database.hpp"
#include "tdsim/model_config.hpp"
#include "tdsim/state.hpp"
#include "tdsim/structure.hpp"
#include "tdsim/waves.hpp"

namespace tdsim {

/// What System::rates reuses from call to call: one per caller (integrator), so that a step
/// allocates nothing once the sizes are set.
struct RatesWorkspace {
  Eigen::MatrixXd mass;
  Eigen::VectorXd force;  ///< the generalized force of the last evaluation, N or N m
  Jacobian jacobian;
  Eigen::VectorXd prescribed;  ///< the structure's prescribed inputs (the blades' pitch), rad
  CarriedFrames frames;        ///< the carried frames' motions of the evaluation, for the components
  Eigen::LLT<Eigen::MatrixXd> factor;
  Eigen::MatrixXd free_mass;  ///< M on the free DOFs (a fixed base holds the platform's)
  Eigen::VectorXd free_force;
  std::vector<double> buffer;
};

class System {
 public:
  explicit System(const ModelConfig& config);
  ~System();
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  const ModelConfig& config() const { return config_; }
  const Structure& structure() const { return structure_; }
  const HydroDatabase& database() const { return database_; }
  const WaveField& waves() const { return *waves_; }
  const Components& components() const { return components_; }
  int dof_count() const { return structure_.dof_count(); }
  const std::vector<std::string>& dof_names() const { return structure_.dof_names(); }
  /// Index of a DOF by name; an unknown one is an InputError at `where`.
  int dof_index(const std::string& name, const std::string& where) const { return structure_.dof_index(name, where); }
  bool dof_is_rotation(int dof) const { return structure_.dof_is_rotation(dof); }
  /// The DOFs that move: all of them, or with a fixed base all but the platform's surge … yaw, which
  /// are held at 0 (their q, q̇ and q̈; the rest of the equations is M_ff q̈_f = Q_f).
  const std::vector<int>& free_dofs() const { return free_dofs_; }
  bool held(int dof) const { return config_.base == Base::Fixed && dof < 6; }
  int state_count() const { return state_count_; }  ///< continuous states of the components
  double wave_elevation(double t) const { return elevation_.at(t, 0); }

  /// At rest (or the model's initial offsets), every component's states initialised.
  State initial_state() const;
  /// At rest at the DOFs `offsets` (m, rad), every component's states initialised there (a free
  /// decay's start: the mooring lines settle at the offset).
  State initial_state(const Eigen::VectorXd& offsets) const;
  /// q̈ and ẋ at the continuous state `s` with the components' discrete states held at `discrete`;
  /// `w.force` keeps the generalized force. A q̈ or ẋ that is not finite is an Error saying where it
  /// came from (non_finite_source).
  void rates(const ContinuousState& s, const std::vector<std::any>& discrete, Eigen::VectorXd& acceleration,
             Eigen::VectorXd& state_rates, RatesWorkspace& w) const;
  void rates(const State& s, Eigen::VectorXd& acceleration, Eigen::VectorXd& state_rates) const;
  /// The structure's prescribed inputs (rad) the components hold in `discrete` (the blades' pitch).
  void prescribed_inputs(const std::vector<std::any>& discrete, Eigen::VectorXd& u) const;
  /// The discrete updates due at s.t, after an accepted step (the simulation loop calls it).
  void update(State& s) const;
  /// The whole of `s` into a checkpoint: time, DOFs, rates, continuous and discrete states, update
  /// counts. An InputError names a component whose discrete state cannot be written.
  void save_state(const State& s, CheckpointWriter& out) const;
  /// The State a checkpoint holds (read after what save_state wrote), built on this model's initial state.
  State load_state(CheckpointReader& in) const;
  /// The channels the components declare, in component order, and their values at s.
  const std::vector<ChannelInfo>& component_channels() const { return channels_; }
  /// With q̈ (`acceleration`, m/s², rad/s²) the components' load channels have their values, else NaN.
  void component_outputs(const State& s, Eigen::VectorXd& values, const Eigen::VectorXd* acceleration = nullptr) const;
  /// Every component's polylines at s (Component::shapes), in component order.
  std::vector<std::vector<Eigen::Vector3d>> shapes(const State& s) const;
  /// The linear model at ω (rad/s); the nonlinear static laws linearised about `about` (m, rad; empty: q = 0).
  LinearModel linearize(double omega, const Eigen::VectorXd& about = {}) const;
  /// The highest rate the integrator must resolve (rad/s): the stiffest linear mode, the damping
  /// rates with the components' tangents of their nonlinear laws at a representative velocity, and
  /// their own fastest rates (radiation poles).
  double fastest_rate() const;
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  /// What made the rates at `s` not finite: a DOF of the state itself (an unstable step), the
  /// structure's inertia, or the first component whose load (on which DOF) or own rates are not.
  std::string non_finite_source(const ContinuousState& s, const std::vector<std::any>& discrete) const;
  /// Notes when the model's slowest natural frequency or more than 1 % of the sea's variance lies
  /// outside the database's frequencies (where A, B and X are extrapolated).
  void note_table_range();
  /// Reads the hydrodynamic database and checks it against the structure's DOFs (a floating base's).
  void read_database();

  ModelConfig config_;
  Structure structure_;
  HydroDatabase database_;
  std::unique_ptr<WaveField> waves_;
  WaveField::Responses elevation_;
  Components components_;
  Eigen::MatrixXd component_mass_;  ///< Σ of the components' add_mass (A∞, or A(ω_c))
  std::vector<int> state_offsets_;
  std::vector<int> output_offsets_;  ///< each component's first channel, then the total
  int state_count_ = 0;
  std::vector<int> free_dofs_;
  std::vector<ChannelInfo> channels_;
  std::vector<std::string> notes_;  ///< what the set-up chose (A∞ extrapolated, fit orders, …)
};

}  // namespace tdsim
