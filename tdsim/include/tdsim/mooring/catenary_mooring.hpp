// Quasi-static catenary mooring (tdsim/src/mooring/README.md): every line an elastic catenary
// between its two points at the platform's current position; the free "connect" points (crowfoots,
// clump weights, buoys, joints of multi-segment lines) placed where the forces on them balance, by
// Newton on all of them at once with the lines' analytic stiffness. The last accepted step's line
// tensions and connect positions are the discrete state that warm-starts the next solves. Channels
// FAIRTENk and ANCHTENk (N): the tension at line k's end `to` (the fairlead end) and `from`.
// N, N m, m.
#pragma once

#include "tdsim/component.hpp"
#include "tdsim/model_config.hpp"
#include "tdsim/mooring/catenary.hpp"

namespace tdsim {

/// One line's state in a solved mooring, for reports and the VTK shapes.
struct CatenaryLineReport {
  std::string name;
  double fairlead_tension = 0.0, anchor_tension = 0.0;  ///< at ends `to` and `from`, N
  double horizontal = 0.0, vertical = 0.0;              ///< at the upper end, N
  double seabed_length = 0.0;                           ///< m
  std::vector<Eigen::Vector3d> shape;                   ///< node positions from `from` to `to`, m
};

class CatenaryMooring final : public Component {
 public:
  /// The discrete state: every line's solution and every connect point's position (m).
  struct Solved {
    std::vector<CatenarySolution> lines;
    std::vector<Eigen::Vector3d> connects;
    std::vector<double> to_tension, from_tension;  ///< per line, N
    template <class A, class S>                    // for checkpoints (tdsim/checkpoint.hpp)
    static void fields(A& a, S& s) {
      a(s.lines, s.connects, s.to_tension, s.from_tension);
    }
  };

  /// InputError (naming the point) unless the water has a seabed and every fixed point lies on it.
  CatenaryMooring(const Structure& structure, const MooringSystem& system, const meshes::Water& water);
  std::string name() const override { return "catenary mooring"; }
  std::any initial_discrete_state(const Context& c) const override;
  void update(const Context& c, std::any& discrete) const override;
  /// The held solve (the next solve's start) into a checkpoint, and back.
  void save_discrete(const std::any& discrete, CheckpointWriter& out) const override {
    out(std::any_cast<const Solved&>(discrete));
  }
  void load_discrete(CheckpointReader& in, std::any& discrete) const override { in(std::any_cast<Solved&>(discrete)); }
  void add_loads(const Context& c, Eigen::Ref<const Eigen::VectorXd> x, const std::any& discrete, Loads& loads,
                 Eigen::Ref<Eigen::VectorXd> rates, std::vector<double>& scratch) const override;
  /// −∂F/∂q of the platform's DOFs at the model's operating point, by central differences of the
  /// exact line forces.
  void add_linear(double omega, LinearModel& model) const override;
  /// Every line's `segments` + 1 nodes on its catenary, from `from` to `to`.
  std::vector<std::vector<Eigen::Vector3d>> shapes(const Context& c, const std::any& discrete) const override;
  std::vector<ChannelInfo> channels() const override;
  /// The tensions of the held solve (outputs are taken at accepted states, just updated).
  void outputs(const Context& c, Eigen::Ref<const Eigen::VectorXd> x, const std::any& discrete,
               Eigen::Ref<Eigen::VectorXd> values) const override;

  /// The generalized force of all lines at q, q̇ = 0 (N, N m), warm-started from `guess` when given.
  Eigen::VectorXd force_at(const Eigen::VectorXd& q, const Solved* guess = nullptr) const;
  /// −∂F/∂q (n × n, nonzero in the platform's 6 columns) at q by central differences.
  Eigen::MatrixXd stiffness_at(const Eigen::VectorXd& q) const;
  /// Every line at q, with `nodes` + 1 points along it from `from` to `to` (0: its segments + 1).
  std::vector<CatenaryLineReport> report(const Eigen::VectorXd& q, int nodes = 0) const;
  std::size_t line_count() const { return lines_.size(); }

 private:
  struct Line {
    std::string name, where;
    CatenaryLine catenary;  ///< anchored_on_seabed set per solve: the lower end a fixed point
    int from, to, segments;
  };
  /// One line between two positions: its solution and the forces on its two ends (world axes).
  struct Ends {
    CatenarySolution solution;
    Eigen::Vector3d on_from, on_to;
    Eigen::Matrix3d stiffness;  ///< −∂(force on the upper end)/∂(upper end's position)
    bool to_is_upper;
    Eigen::Vector3d direction;  ///< horizontal unit vector from the lower to the upper end
  };
  /// `final`: refuse a line stretched past the strain limit (Newton's trial positions may).
  Ends solve_line(std::size_t k, const Eigen::Vector3d& from, const Eigen::Vector3d& to, const CatenarySolution* guess,
                  bool final) const;
  /// Every point's position at c, the connect points solved, warm-started from `guess`; the lines'
  /// loads on the platform added to `loads` when given.
  Solved solve(const Context& c, const Solved* guess, Loads* loads) const;
  std::string offset_text(const Context& c) const;
  /// Where `point` is: a vessel point moved with the platform, a connect point at `connects` (its
  /// first guess when null), a fixed point where it is given.
  Eigen::Vector3d point_position(int point, const PlatformMotion& platform,
                                 const std::vector<Eigen::Vector3d>* connects) const;
  /// The reports of the lines as `solved` at c, with `nodes` + 1 points on each (0: its segments).
  std::vector<CatenaryLineReport> reports(const Context& c, const Solved& solved, int nodes) const;

  const Structure& structure_;
  MooringSystem system_;
  std::vector<Line> lines_;
  std::vector<int> connect_index_;               ///< per point: its index among the connect points, or −1
  std::vector<Eigen::Vector3d> connect_weight_;  ///< per connect point: buoyancy less weight, N
};

}  // namespace tdsim
