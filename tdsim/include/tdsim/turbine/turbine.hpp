// The wind turbine as a component of the System (tdsim/src/turbine/README.md; paper eq. 7, F_aer and
// F_cont): the rotor's blade-element momentum loads on the relative wind each blade node sees (the
// wind field at the node's current position, the motion of the rotor carried by the platform, the
// tower's deflection, the nacelle's yaw, the rotor's rotation and the blade's own bending; the loads
// projected on the blades' modes as on the rest through the rotor's Jacobian), the generator torque on the
// generator's DOF, and the controller sampled after accepted steps. The rotor, nacelle and generator
// are bodies of the structure's superstructure (tdsim/structure/turbine_structure.hpp: the rotor
// azimuth is GenDOF + DrTrDOF, ElastoDyn's). The induction factors are solved on every accepted step
// and held through the step's stages (a wake frozen for one step), or solved at every stage
// (`induction: stage`). Units: N, N m, m, rad, rad/s, W, s.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "tdsim/aero/bem.hpp"
#include "tdsim/aero/dynamic_inflow.hpp"
#include "tdsim/aero/dynamic_stall.hpp"
#include "tdsim/component.hpp"
#include "tdsim/control/controller.hpp"
#include "tdsim/model_config.hpp"
#include "tdsim/structure.hpp"
#include "tdsim/structure/turbine_structure.hpp"
#include "tdsim/wind/wind_field.hpp"

namespace tdsim {

class Turbine final : public Component {
 public:
  /// The rotor's aerodynamic sums at one evaluation.
  struct Aero {
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();  ///< about the apex, world
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();                                     ///< the shaft, downwind, world
    Eigen::Vector3d apex = Eigen::Vector3d::Zero();
    Jacobian apex_jacobian;                               ///< of the apex's velocity and the rotor's angular velocity
    std::array<Eigen::Vector3d, 3> modal{};               ///< per blade, the loads' generalized force on its modes
    std::array<Eigen::Vector3d, 3> blade_force{};         ///< per blade, the sum of its loads
    std::array<Eigen::Vector3d, 3> blade_moment{};        ///< per blade, their moment about the apex
    Eigen::Vector3d disc_wind = Eigen::Vector3d::Zero();  ///< mean relative wind over the elements, world
    double skew = 0.0;                                    ///< rad
    template <class A, class S>                           // for checkpoints (tdsim/checkpoint.hpp)
    static void fields(A& a, S& s) {
      a(s.force, s.moment, s.axis, s.apex, s.apex_jacobian, s.modal, s.blade_force, s.blade_moment, s.disc_wind,
        s.skew);
    }
  };
  /// What the turbine carries between steps.
  struct Held {
    std::any controller;                           ///< the controller's own state
    ControllerDemand demand;                       ///< the torque and pitch acting until the next sample
    std::vector<double> axial, tangential;         ///< induction per element (blade-major), from the last solve
    std::vector<aero::WarmStart> warm;             ///< the last solve's, per element
    std::vector<aero::DynamicInflowState> inflow;  ///< per element, with dynamic inflow
    std::vector<double> separation, alpha;         ///< per element, with dynamic stall: f and α of the last update
    double time = 0.0;                             ///< s, of the last update
    double disc_induction = 0.0;                   ///< the last solve's disc-mean a (annulus-weighted)
    double disc_speed = 0.1;                       ///< m/s, the last update's disc-mean wind along the shaft
    /// The state of the last update and the sums there: the next step's first stage and the outputs
    /// at that state reuse them (the same induction, the same loads).
    Eigen::VectorXd q, v;
    Aero aero;
    /// For checkpoints (tdsim/checkpoint.hpp): all but the controller's state, which is the controller's.
    template <class A, class S>
    static void fields(A& a, S& s) {
      a(s.demand, s.axial, s.tangential, s.warm, s.inflow, s.separation, s.alpha, s.time, s.disc_induction,
        s.disc_speed, s.q, s.v, s.aero);
    }
  };

  Turbine(const Structure& structure, const TurbineConfig& config, std::shared_ptr<const WindField> wind,
          std::unique_ptr<Controller> controller, double step);
  std::string name() const override { return "turbine"; }

  void initial_rates(Eigen::Ref<Eigen::VectorXd> v) const override;
  std::any initial_discrete_state(const Context& c) const override;
  void update(const Context& c, std::any& discrete) const override;
  void save_discrete(const std::any& discrete, CheckpointWriter& out) const override;
  void load_discrete(CheckpointReader& in, std::any& discrete) const override;
  void add_loads(const Context& c, Eigen::Ref<const Eigen::VectorXd> x, const std::any& discrete, Loads& loads,
                 Eigen::Ref<Eigen::VectorXd> rates, std::vector<double>& scratch) const override;
  void prescribed_inputs(const std::any& discrete, Eigen::Ref<Eigen::VectorXd> u) const override;
  std::vector<ChannelInfo> channels() const override;
  void outputs(const Context& c, Eigen::Ref<const Eigen::VectorXd> x, const std::any& discrete,
               Eigen::Ref<Eigen::VectorXd> values) const override;

  /// The rotor speed (rad/s) and pitch (rad) it starts at: the model's, else the fixed-base steady
  /// state of the controller's laws at the hub's wind speed at t = 0.
  double initial_rotor_speed() const { return initial_speed_; }
  double initial_pitch() const { return initial_pitch_; }

 private:
  enum class Solve { Held, Full, FullUpdate };
  /// The loads with the held induction, or solved (updating `held`'s induction and warm starts when
  /// asked).
  Aero aerodynamics(const Context& c, const Held& held, Solve solve, Held* update) const;
  ControllerInputs measure(const Context& c, const Held& held) const;
  double reynolds(std::size_t node, const aero::ElementInflow& inflow) const;
  /// The loads at `c`: the last update's when `c` is its state, else the held induction's (or solved).
  Aero loads_at(const Context& c, const Held& held) const;

  /// The prescribed inputs of the structure (the blades' pitch, rad) that `held` holds.
  Eigen::VectorXd prescribed(const Held& held) const;
  /// The nacelle's yaw (rad): the model's fixed angle plus YawDOF.
  double nacelle_yaw(const Eigen::VectorXd& q) const;
  /// The rotor's azimuth (rad) and speed (rad/s): the generator's plus the drivetrain's twist.
  double rotor_azimuth(const Eigen::VectorXd& q) const;
  double rotor_speed(const Eigen::VectorXd& v) const;
  /// The generator's speed on the low-speed shaft (rad/s): 0 when it is locked (no GenDOF).
  double generator_speed(const Eigen::VectorXd& v) const { return generator_ < 0 ? 0.0 : v[generator_]; }

  TurbineConfig config_;
  aero::BladeElementMomentum bem_;
  std::shared_ptr<const WindField> wind_;
  std::unique_ptr<Controller> controller_;
  int generator_ = -1, drivetrain_ = -1, yaw_ = -1;  ///< DOF indices, −1 when held
  std::array<int, 2> fore_aft_{-1, -1}, side_side_{-1, -1};
  int rotor_frame_ = 0;
  int tower_base_frame_ = -1, blade_root_frame_ = -1, blade_member_ = -1;  ///< for the load channels; −1: none
  double ratio_ = 1.0, efficiency_ = 1.0;
  Eigen::Vector3d apex_rest_;   ///< platform axes
  Eigen::Vector3d shaft_rest_;  ///< platform axes, unit
  Eigen::Vector3d hub_rest_;    ///< the point of the Wind1Vel channels, at rest
  /// A blade at zero azimuth and pitch (platform axes at rest) and its modes (at most 3) at the
  /// nodes and the tip, the columns and rows of the modes it lacks zero.
  struct Blade {
    BladeAxes axes;
    int first_dof = -1;  ///< its modes' first DOF, −1: rigid
    Eigen::Index modes = 0;
    std::vector<Eigen::Matrix3d> deflection;  ///< per node, 3 × modes, m per unit
    std::vector<Eigen::Matrix3d> shortening;  ///< per node: ½ qᵀ S q along the axis
    Eigen::Matrix3d tip_deflection = Eigen::Matrix3d::Zero();
    /// Its modes' values in `x` (zero beyond them).
    Eigen::Vector3d of(const Eigen::VectorXd& x) const;
  };
  std::vector<Blade> blades_;
  bool flexible_blades_ = false;              ///< the blades are the structure's members, their pitch its inputs
  std::vector<aero::OyeDynamicStall> stall_;  ///< per airfoil, with dynamic stall
  std::vector<double> distance_, weight_;     ///< per node: from the apex along the blade; the trapezoid's span
  double step_ = 0.0;                         ///< s, the simulation's (the controller's communication interval)
  double initial_speed_ = 0.0, initial_pitch_ = 0.0;
};

}  // namespace tdsim
