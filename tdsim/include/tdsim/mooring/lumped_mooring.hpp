// Lumped-mass mooring lines (MoorDyn's model, Hall & Goupee 2015; tdsim/src/mooring/README.md §3):
// every line N segments and N + 1 nodes, axial stiffness and internal damping per segment, weight,
// buoyancy, drag and added mass on the water's velocity relative to each node, seabed contact as a
// spring-damper with friction; free "connect" points as 3-DOF point masses. The nodes are the
// component's discrete state, advanced after every accepted step with the lines' own RK4 sub-steps
// along a cubic Hermite path of the fairleads. The platform sees the quasi-static catenary's force at
// the trial position plus the lines' dynamic excess over it at the last accepted step (README §3.7).
// Channels FAIRTENk and ANCHTENk (N): the net force on line k's end node at `to` and at `from`.
// SI units: m, kg, N, s.
#pragma once

#include <any>
#include <memory>

#include "tdsim/component.hpp"
#include "tdsim/integrators.hpp"
#include "tdsim/mooring/catenary_mooring.hpp"
#include "tdsim/waves.hpp"

namespace tdsim {

class LumpedMooring final : public Component {
 public:
  /// The discrete state: the lines at time t and what the next update and add_loads need of it.
  struct Lines {
    double t = 0.0;
    /// Positions (m) of every free node and connect point, then their velocities (m/s).
    Eigen::VectorXd state;
    std::vector<Eigen::Vector3d> vessel_position, vessel_velocity;  ///< per point (vessel points only), at t
    std::vector<double> to_tension, from_tension;                   ///< per line, N
    /// The lines' generalized force at t less the quasi-static catenary's at the same position, and
    /// less that difference in the settled state at the initial offsets (N, N m).
    Eigen::VectorXd excess;
    std::any quasi_static;  ///< the catenary's solution at t (its warm start)
  };

  /// InputError unless the catenary can model the same system (a seabed, fixed points on it) — it
  /// gives the initial shape, the linearisation and the coupling. Settles the lines at the DOFs
  /// `initial` (m, rad) and says in `notes` how long that took or that it did not converge.
  LumpedMooring(const Structure& structure, const MooringSystem& system, const meshes::Water& water,
                const WaveField& waves, const Eigen::VectorXd& initial, std::vector<std::string>& notes);
  ~LumpedMooring() override;
  std::string name() const override { return "lumped-mass mooring"; }
  /// The lines settled at c's position (the constructor's when it is the same).
  std::any initial_discrete_state(const Context& c) const override;
  /// Advances the lines from the held time to c.t in sub-steps of line_step() or less.
  void update(const Context& c, std::any& discrete) const override;
  void add_loads(const Context& c, Eigen::Ref<const Eigen::VectorXd> x, const std::any& discrete, Loads& loads,
                 Eigen::Ref<Eigen::VectorXd> rates, std::vector<double>& scratch) const override;
  /// The quasi-static catenary's stiffness at rest.
  void add_linear(double omega, LinearModel& model) const override;
  /// Every line's nodes as the last accepted step left them, from `from` to `to`.
  std::vector<std::vector<Eigen::Vector3d>> shapes(const Context& c, const std::any& discrete) const override;
  std::vector<ChannelInfo> channels() const override;
  void outputs(const Context& c, Eigen::Ref<const Eigen::VectorXd> x, const std::any& discrete,
               Eigen::Ref<Eigen::VectorXd> values) const override;

  /// The responses it samples from the waves (velocity and acceleration at every node and connect point).
  static int wave_sampling_count(const MooringSystem& system);

  /// The lines on their quasi-static shapes at the DOFs q, at rest (no settling).
  Lines quasi_static_lines(const Eigen::VectorXd& q) const;
  /// Relaxes `lines` in still water with the platform held at q (drag scaled by settle_drag_scale)
  /// until the fairlead tensions change by less than settle_threshold between checks; the seconds
  /// it took, or −1 when settle_duration passed first.
  double settle(Lines& lines, const Eigen::VectorXd& q) const;
  /// Node positions of line k (m), from `from` to `to`, in `lines`.
  std::vector<Eigen::Vector3d> nodes(const Lines& lines, std::size_t k) const;
  /// Puts line k's interior nodes at `positions` (from `from` to `to`, ends included), at rest.
  void place(Lines& lines, std::size_t k, const std::vector<Eigen::Vector3d>& positions) const;
  /// The lines' own time step (s): lumped.dt or the stability bound of the stiffest segment, the
  /// seabed contact and the connect points, whichever is smaller.
  double line_step() const { return step_; }
  /// The lines' equations of motion with the platform held at q in still water (the settling's),
  /// with y = Lines::state: for the benchmark.
  std::unique_ptr<Ode> held_platform_ode(const Eigen::VectorXd& q) const;
  std::size_t line_count() const { return lines_.size(); }

 private:
  class LineOde;
  struct Line {
    std::string name;
    int from, to;
    int segments;
    double segment_length;                      ///< unstretched, m
    double ea, damping;                         ///< N, N s
    double diameter, area;                      ///< m, m²
    double mass_per_length, weight_per_length;  ///< in air kg/m; in water N/m
    double cdn, cdt, can, cat, friction;
    int first_slot;  ///< state slot of node 1
  };
  /// Sets the held fairleads, tensions and force of `lines` at c from `lines.state` (after a
  /// settling or an update), with the wave kinematics when `waves`.
  void finish(const Context& c, Lines& lines, bool waves) const;
  /// Every vessel point's position (m) and velocity (m/s) with the platform's motion, in point order.
  void vessel_motion(const PlatformMotion& platform, std::vector<Eigen::Vector3d>& position,
                     std::vector<Eigen::Vector3d>& velocity) const;

  const Structure& structure_;
  MooringSystem system_;
  meshes::Water water_;
  CatenaryMooring catenary_;
  std::vector<Line> lines_;
  std::vector<int> connect_slot_;    ///< per point: its state slot, or −1
  std::vector<int> connect_sample_;  ///< per point: its index among the sampled points, or −1
  std::vector<int> vessel_index_;    ///< per point: its index among the vessel points, or −1
  int slots_ = 0;                    ///< free nodes plus connect points
  std::vector<int> node_offset_;     ///< per line: index of its node 0 among all nodes (wave samples)
  WaveField::Responses kinematics_;  ///< per sampled point: velocity (3), then acceleration (3)
  double step_;
  Eigen::VectorXd initial_;
  /// The settled lines' generalized force less the catenary's at `initial_` (N, N m), taken out of
  /// every excess.
  Eigen::VectorXd bias_;
  Lines settled_;
};

}  // namespace tdsim
