// The one interface every physical component of tdsim implements (tdsim/README.md, *Adding a
// component*): wave excitation, hydrostatics, radiation memory, linear terms and mooring, PTOs, Morison
// drag now; mooring lines, wind, rotor aerodynamics and controllers next. A component is immutable
// once built (the model); what it changes lives in the State (its continuous states, integrated with
// the DOFs, and its discrete state, updated after accepted steps at its sample period and held in
// between; both go into a checkpoint). It sees a Context — time, DOFs, the platform's motion (computed once per
// evaluation when a component asks), the structure — and puts its loads into Loads: generalized forces, or forces and
// moments on bodies that the structure's Jacobians map to them. SI units: N, N m, m, rad, s.
#pragma once

#include <Eigen/Core>
#include <any>
#include <optional>
#include <string>
#include <vector>

#include "tdsim/checkpoint.hpp"
#include "tdsim/structure.hpp"

namespace tdsim {

/// The linear model at one frequency: (−ω² M + iω B + C) q̂ = X a.
struct LinearModel {
  Eigen::MatrixXd mass, damping, stiffness;
  Eigen::VectorXcd excitation;  ///< per unit wave amplitude at the wave heading
  /// The DOFs (m, rad) about which the components with nonlinear static laws (a catenary mooring)
  /// linearise: the still-water equilibrium for rao and eig. The others' laws are linear in q.
  Eigen::VectorXd operating_point;
};

/// The platform's motion, computed once per evaluation for every component that needs it.
struct PlatformMotion {
  Eigen::Vector3d reference;      ///< the reference point at rest, m
  Eigen::Vector3d translation;    ///< of the reference point, m
  Eigen::Matrix3d rotation;       ///< R(φ), platform axes to world axes
  Eigen::Matrix3d left_jacobian;  ///< ω = J_l(φ) φ̇
  Eigen::Vector3d velocity;       ///< of the reference point, m/s
  Eigen::Vector3d omega;          ///< angular velocity, rad/s, world axes
  /// The lever arm (world axes) of the point at `rest` about the moved reference point.
  Eigen::Vector3d arm(const Eigen::Vector3d& rest) const { return rotation * (rest - reference); }
  /// Where the point at `rest` is now (m), and its velocity (m/s).
  Eigen::Vector3d position(const Eigen::Vector3d& rest) const { return reference + translation + arm(rest); }
  Eigen::Vector3d velocity_at(const Eigen::Vector3d& rest) const { return velocity + omega.cross(arm(rest)); }
  static PlatformMotion at(const Structure& structure, const Eigen::VectorXd& q, const Eigen::VectorXd& v);
};

/// What a component sees at one evaluation. The platform's motion is computed on first use, once
/// per evaluation, for every component that asks.
class Context {
 public:
  Context(double time, const Eigen::VectorXd& dofs, const Eigen::VectorXd& rates, const Structure& tree,
          const Eigen::VectorXd* accelerations = nullptr, const CarriedFrames* carried = nullptr)
      : t(time), q(dofs), v(rates), structure(tree), a(accelerations), frames(carried) {}
  const double t;
  const Eigen::VectorXd& q;  ///< DOFs, m and rad
  const Eigen::VectorXd& v;  ///< their rates
  const Structure& structure;
  /// q̈ where it is known (the outputs of a run: load channels); nullptr in an evaluation of the rates.
  const Eigen::VectorXd* const a;
  /// The carried frames' motions at (q, v) as the structure's evaluation left them (nullptr: not
  /// at hand; Structure::carried_motion computes one).
  const CarriedFrames* const frames;
  const PlatformMotion& platform() const {
    if (!platform_) platform_ = PlatformMotion::at(structure, q, v);
    return *platform_;
  }

 private:
  mutable std::optional<PlatformMotion> platform_;
};

/// Where a component's loads go: the generalized force on every DOF (N or N m).
class Loads {
 public:
  Loads(Eigen::VectorXd& generalized, const Context& context) : generalized_(generalized), context_(context) {}
  Eigen::VectorXd& generalized() { return generalized_; }
  /// A force (N) and a moment about the moved reference point (N m), world axes, on the platform's body.
  void add_platform_wrench(const Eigen::Vector3d& force, const Eigen::Vector3d& moment);
  /// A force (N, world axes) at the point `rest` (its position at rest) of `component`'s body.
  void add_point_force(int component, const Eigen::Vector3d& rest, const Eigen::Vector3d& force);

 private:
  Eigen::VectorXd& generalized_;
  const Context& context_;
};

/// What the time step's choice needs of a component's nonlinear laws: a representative speed of
/// every DOF (m/s, rad/s) and the representative wave (rad/s, m; 0 in still water).
struct TangentContext {
  const Eigen::VectorXd& speed;
  double wave_omega, wave_amplitude;
  const Structure& structure;
};

/// An output channel a component declares: its values come from Component::outputs, in this order.
struct ChannelInfo {
  std::string name, unit, description;
};

class Component {
 public:
  virtual ~Component() = default;
  virtual std::string name() const = 0;

  /// The DOF rates it starts with (a turning rotor); left at rest by default.
  virtual void initial_rates(Eigen::Ref<Eigen::VectorXd> v) const { (void)v; }
  /// Continuous states: integrated with the DOFs; their rates come from add_loads.
  virtual int continuous_state_count() const { return 0; }
  /// The discrete state at t = 0 (none when empty); the State holds it by value.
  virtual std::any initial_discrete_state(const Context& c) const {
    (void)c;
    return {};
  }
  /// Seconds between discrete updates (0: after every accepted step).
  virtual double sample_period() const { return 0.0; }
  /// Its discrete update at a sample time, on the accepted state.
  virtual void update(const Context& c, std::any& discrete) const {
    (void)c;
    (void)discrete;
  }

  /// Adds its loads at `c`, with its continuous states `x` and its discrete state (held); writes the
  /// rates of `x`. `scratch` is the caller's, kept across calls, for the component to resize and use.
  virtual void add_loads(const Context& c, Eigen::Ref<const Eigen::VectorXd> x, const std::any& discrete, Loads& loads,
                         Eigen::Ref<Eigen::VectorXd> rates, std::vector<double>& scratch) const = 0;

  /// Its discrete state into a checkpoint (tdsim/README.md, *Checkpoints*), and back into `discrete`
  /// (the initial one of the same model). Components with a discrete state override both; the
  /// default refuses one, so a state nobody writes can never be lost silently.
  virtual void save_discrete(const std::any& discrete, CheckpointWriter& out) const;
  virtual void load_discrete(CheckpointReader& in, std::any& discrete) const;

  /// Writes the structure's prescribed inputs it holds in `discrete` (Superstructure::prescribed: the
  /// turbine's blade pitch, rad) into `u`; none by default.
  virtual void prescribed_inputs(const std::any& discrete, Eigen::Ref<Eigen::VectorXd> u) const {
    (void)discrete;
    (void)u;
  }
  /// Loads proportional to q̈ that belong in the mass matrix of the time domain (A∞), kg or kg m².
  virtual void add_mass(Eigen::MatrixXd& mass) const { (void)mass; }
  /// Its linearisation about q = 0 at ω (rad/s), for rao, eig and the step size.
  virtual void add_linear(double omega, LinearModel& model) const {
    (void)omega;
    (void)model;
  }
  /// The damping tangent of its nonlinear laws at representative velocities (N s/m, N m s/rad).
  virtual void add_tangent_damping(const TangentContext& c, Eigen::MatrixXd& tangent) const {
    (void)c;
    (void)tangent;
  }
  /// The fastest rate of its own states (rad/s) that the linear model does not show.
  virtual double own_fastest_rate() const { return 0.0; }

  /// Polylines to draw (mooring lines: node positions, m, world axes) at `c`; none by default.
  virtual std::vector<std::vector<Eigen::Vector3d>> shapes(const Context& c, const std::any& discrete) const {
    (void)c;
    (void)discrete;
    return {};
  }

  virtual std::vector<ChannelInfo> channels() const { return {}; }
  /// The values of its channels at `c` (as many as channels()).
  virtual void outputs(const Context& c, Eigen::Ref<const Eigen::VectorXd> x, const std::any& discrete,
                       Eigen::Ref<Eigen::VectorXd> values) const {
    (void)c;
    (void)x;
    (void)discrete;
    (void)values;
  }
};

}  // namespace tdsim
