// Lumped-mass mooring lines (MoorDyn's model, Hall & Goupee 2015; tdsim/src/mooring/README.md §3):
// every line N segments and N + 1 nodes, axial stiffness and internal damping per segment, weight,
// buoyancy, drag and added mass on the water's velocity relative to each node, seabed contact as a
// spring-damper with friction; free "connect" points as 3-DOF point masses. The nodes are the
// component's discrete state, advanced after every accepted step with the lines' own sub-steps along
// a cubic Hermite path of the fairleads: ETDRK4 (the seabed contact's damping and friction
// exponentially, the rest as RK4; `solver.scheme: imex`, the default) or plain RK4 (`rk4`). The platform sees the
// quasi-static catenary's force at the trial position plus the lines' dynamic excess over it at the last accepted step
// (README §3.7). Channels FAIRTENk and ANCHTENk (N): the net force on line k's end node at `to` and at `from`. SI
// units: m, kg, N, s.
#pragma once

#include <any>
#include <memory>
#include <mutex>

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
    /// For checkpoints (tdsim/checkpoint.hpp): all but quasi_static, which is the catenary's.
    template <class A, class S>
    static void fields(A& a, S& s) {
      a(s.t, s.state, s.vessel_position, s.vessel_velocity, s.to_tension, s.from_tension, s.excess);
    }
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
  void save_discrete(const std::any& discrete, CheckpointWriter& out) const override;
  void load_discrete(CheckpointReader& in, std::any& discrete) const override;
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
  /// The lines' own time step (s): lumped.dt or the stability bound of what the scheme treats
  /// explicitly, whichever is smaller. RK4: the stiffest segment's axial mode, the seabed contact
  /// and the connect points; IMEX: the same less the contact's damping and friction (README §3.7).
  double line_step() const { return step_; }
  /// The lines' equations of motion with the platform held at q in still water (the settling's),
  /// with y = Lines::state: for the benchmark and the tests.
  std::unique_ptr<Ode> held_platform_ode(const Eigen::VectorXd& q) const;
  /// One own step of h seconds of `lines.state` with the platform held where `lines` has it, in
  /// still water, by the configured scheme (for the benchmark).
  void held_step(Lines& lines, double h) const;
  std::size_t line_count() const { return lines_.size(); }

 private:
  struct Workspace;
  class HeldOde;
  /// A workspace from the pool (or a new one), handed back when the lease ends.
  class Lease {
   public:
    explicit Lease(const LumpedMooring& owner);
    ~Lease();
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    Workspace& operator*() const { return *w_; }

   private:
    const LumpedMooring& owner_;
    std::unique_ptr<Workspace> w_;
  };
  /// Per-node constants of a line at its interior nodes (ℓ = l₀) or end nodes (ℓ = l₀/2).
  struct NodeConstants {
    double length;                ///< ℓ, m
    double weight;                ///< in water, N
    double drag_n, drag_t;        ///< ½ρ C_dn d ℓ and ½ρ C_dt π d ℓ (N s²/m²)
    double inertia, inertia_q;    ///< ρV(1 + C_an) and ρV(C_at − C_an) (kg)
    double alpha, gamma;          ///< mass matrix α I + β q qᵀ: α (kg) and β/(α + β)
    double contact_k, contact_c;  ///< seabed: k_b d ℓ (N/m), c_b d ℓ (N s/m)
  };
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
    NodeConstants interior, end;
    double stiffness, damping_rate;  ///< EA/l₀ (N/m) and BA/l₀ (N s/m)
    int kinematics;                  ///< index of its node 0's first response in the wave kinematics
  };
  /// What a slot's seabed contact (an interior node's, or a connect point's through its lines' end
  /// nodes) gives the exponential part of a step.
  struct ContactRecord {
    double c = 0.0;        ///< c_b d ℓ summed over the contacting nodes, N s/m (0: no contact)
    double k = 0.0;        ///< k_b d ℓ × penetration summed, N
    double cap = 0.0;      ///< Σ μ × the normal force: the friction's Coulomb limit, N
    double alpha = 0.0;    ///< the isotropic part of the slot's mass, kg
    bool landing = false;  ///< above the seabed but reaching it within the step, with friction
  };
  /// Line l's nodes at t from y (its ends from their points) into w.
  void load_line(Workspace& w, const Line& l, double t, const double* y) const;
  /// The net force on line l's end node `end` (0 or l.segments), from w's nodes and segment forces,
  /// and its tangent; its seabed contact added to `record` when given.
  void end_node_force(Workspace& w, const Line& l, int end, const double* kinematics, ContactRecord* record,
                      Eigen::Vector3d& force, Eigen::Vector3d& tangent) const;
  /// The rates dydt of the lines' states y at t (the vessel points on w's path); with `record`, the
  /// seabed contact of every slot, for the exponential part of the next stages.
  void rates(Workspace& w, double t, const double* y, double* dydt, bool record) const;
  /// The net forces on every line's end nodes at `to` and at `from` (N) at t from y.
  void end_forces(Workspace& w, double t, const double* y, std::vector<Eigen::Vector3d>& to,
                  std::vector<Eigen::Vector3d>& from) const;
  /// One own step of `y` from t to t + h on w's path: ETDRK4 with the contact's linear rates (IMEX)
  /// or RK4.
  void advance(Workspace& w, double t, Eigen::VectorXd& y, double h) const;
  /// The wave kinematics at t into w (kept while t is the same).
  const double* kinematics_at(Workspace& w, double t) const;
  /// Sets the held fairleads, tensions and force of `lines` at c from `lines.state` (after a
  /// settling or an update), with the wave kinematics when w has them.
  void finish(const Context& c, Lines& lines, Workspace& w) const;
  /// Every vessel point's position (m) and velocity (m/s) with the platform's motion, in point order.
  void vessel_motion(const PlatformMotion& platform, std::vector<Eigen::Vector3d>& position,
                     std::vector<Eigen::Vector3d>& velocity) const;

  const Structure& structure_;
  MooringSystem system_;
  meshes::Water water_;
  CatenaryMooring catenary_;
  std::vector<Line> lines_;
  std::vector<int> connect_slot_;    ///< per point: its state slot, or −1
  std::vector<int> connect_sample_;  ///< per point: the index of its first wave response, or −1
  std::vector<int> vessel_index_;    ///< per point: its index among the vessel points, or −1
  int slots_ = 0;                    ///< free nodes plus connect points
  /// Per line, its nodes' velocities u_x, u_y, u_z, then accelerations, each N + 1 long; then per
  /// connect point its velocity and acceleration.
  WaveField::Responses kinematics_;
  double step_;
  Eigen::VectorXd initial_;
  /// The settled lines' generalized force less the catenary's at `initial_` (N, N m), taken out of
  /// every excess.
  Eigen::VectorXd bias_;
  Lines settled_;
  mutable std::mutex pool_mutex_;
  mutable std::vector<std::unique_ptr<Workspace>> pool_;
};

}  // namespace tdsim
