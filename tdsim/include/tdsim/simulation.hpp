// A time-domain run and its outputs (tdsim/README.md, *Outputs*): channels declared once (name, unit, description,
// how to compute it) and every header derived from that list; OpenFAST's text .out layout; statistics
// after the transient is discarded. Units: SI, angles in deg and angular rates in deg/s in channels.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "meshes/error.hpp"
#include "tdsim/integrators.hpp"
#include "tdsim/system.hpp"

namespace tdsim {

/// The System as an Ode over y = [q, q̇, x], the components' discrete states held at those of the
/// state last given to hold() while a step evaluates its stages.
class SystemOde final : public Ode {
 public:
  explicit SystemOde(const System& system);
  void pack(const State& s, Eigen::VectorXd& y) const;
  /// q, q̇ and x of s from y (not t, not the discrete states).
  void unpack(const Eigen::VectorXd& y, State& s) const;
  void hold(const State& s) { held_ = &s.discrete; }
  void rates(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) override;

 private:
  const System& system_;
  int n_, ns_;
  ContinuousState stage_;
  RatesWorkspace workspace_;
  Eigen::VectorXd acceleration_, state_rates_;
  const std::vector<std::any>* held_ = nullptr;
};

/// One accepted step of a run: the integrator advances the continuous state by dt, then the
/// discrete updates that are due (the integrator commits nothing itself).
class Stepper {
 public:
  Stepper(const System& system, std::unique_ptr<Integrator> integrator);
  void advance(State& s, double dt);
  Integrator& integrator() { return *integrator_; }

 private:
  const System& system_;
  std::unique_ptr<Integrator> integrator_;
  SystemOde ode_;
  Eigen::VectorXd y_;
};

struct Sample {
  const System& system;
  const State& state;
  const Eigen::VectorXd& acceleration;
  const Eigen::VectorXd& outputs;  ///< the components' declared channels (System::component_channels)
};

struct Channel {
  std::string name, unit, description;
  std::function<double(const Sample&)> value;
};

/// Time, Wave1Elev, the platform DOFs (and their rates/accelerations when asked), then per WEC
/// WECkQ WECkQDot WECkQDDot WECkZDisp (WECkQ1… when a WEC has several DOFs), per flexible mode
/// FlexkQ FlexkQDot FlexkQDDot, then the components' channels (WECkPwr of the PTOs).
std::vector<Channel> output_channels(const System& system);

struct Statistics {
  double mean = 0, std = 0, min = 0, max = 0;
};

struct RunResult {
  std::vector<Channel> channels;
  std::vector<std::vector<double>> rows;  ///< one per output time
  std::vector<Statistics> statistics;     ///< per channel, over t ≥ discard
  std::vector<Eigen::VectorXd> dofs;      ///< q per output time, when RunOptions::keep_dofs
  /// The components' polylines (m) every RunOptions::shapes_dt: (t, lines).
  std::vector<std::pair<double, std::vector<std::vector<Eigen::Vector3d>>>> shapes;
  long steps = 0;
  double wall_seconds = 0.0;
  State final_state;
};

struct RunOptions {
  double duration = 0.0;   ///< s
  double dt = 0.0;         ///< s
  double output_dt = 0.0;  ///< s (0: every step)
  double discard = 0.0;    ///< s
  std::string integrator = Simulation{}.integrator;
  std::string where;        ///< the config key the step came from, for messages
  bool keep_dofs = false;   ///< also keep q at every output time (RunResult::dofs)
  double shapes_dt = -1.0;  ///< s between RunResult::shapes (0: every output time; < 0: none)
  /// Called when the completed percentage changes: (percent, t, elapsed wall seconds).
  std::function<void(int, double, double)> progress;
  /// Checkpoints (tdsim/README.md, *Checkpoints*): every `checkpoint_every` s of simulated time (0:
  /// never) the run so far — the State, the integrator's history, the rows kept — is written to
  /// `checkpoint`, tagged with `fingerprint` (what the run's inputs hash to).
  double checkpoint_every = 0.0;
  std::filesystem::path checkpoint;
  std::string fingerprint;
  /// Continue from `checkpoint` (the state given to simulate is then not used): the result is the
  /// uninterrupted run's, bit for bit. An InputError when it was written for other inputs.
  bool resume = false;
};
RunOptions run_options(const System& system);

/// A run that stopped in its middle (not finite, ran away, a wind point off its grid …): its message
/// says when and where; `partial` holds the rows up to the last accepted output time.
class RunStopped : public meshes::Error {
 public:
  RunStopped(const std::string& message, RunResult partial) : meshes::Error(message), partial(std::move(partial)) {}
  RunResult partial;
};

/// Integrates from `initial`; a time step the integrator cannot hold is an InputError with a suggestion.
/// An error after the first step is a RunStopped with the rows so far.
/// With checkpoints, a component or controller whose state cannot be written is an InputError before
/// the first step.
RunResult simulate(const System& system, State initial, const RunOptions& options);

/// An InputError when the files of a run with `options` would not fit on the disk that holds `out`:
/// its .out (OpenFAST's text, 14 bytes a value) and, with checkpoints, two checkpoints (8 bytes a
/// value). simulate itself refuses rows that would not fit in the memory available.
void check_disk_space(const System& system, const RunOptions& options, const std::filesystem::path& out);

/// OpenFAST-style text output: header lines, channel names, units in parentheses, tab-separated rows.
/// A run that stopped (`stopped`: why) is marked INCOMPLETE on the first header line.
void write_out(std::ostream& out, const System& system, const RunResult& result, const std::string& stopped = "");
/// One time's polylines (m) as legacy VTK POLYDATA, one LINES cell each.
void write_shapes_vtk(std::ostream& out, const std::vector<std::vector<Eigen::Vector3d>>& lines, double t);
/// A ParaView collection (.pvd) of `files` (relative to it) at `times` (s).
void write_shapes_collection(std::ostream& out, const std::vector<std::string>& files,
                             const std::vector<double>& times);
/// The statistics as YAML (channel: {unit, mean, std, min, max}).
void write_statistics(std::ostream& out, const System& system, const RunResult& result, double discard);

}  // namespace tdsim
