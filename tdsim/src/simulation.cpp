#include "tdsim/simulation.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>
#include <ostream>
#include <tuple>

#include "meshes/error.hpp"
#include "meshes/files.hpp"
#include "meshes/resources.hpp"
#include "tdsim/integrators.hpp"
#include "tdsim/structure/turbine_structure.hpp"

namespace tdsim {

namespace {

constexpr double degrees = 180.0 / std::numbers::pi;

/// Why the state has left what the model can mean (empty when it has not): the platform rolled or
/// pitched past 90° (capsized; the hydrostatics are linear) or turned past 170° in all (the rotation
/// vector is singular at 180°), a joint turned past 180° or any rigid translation went past 1 km
/// (the seabed first, in finite water). A run that got there has run away, finite or not.
std::string runaway(const System& system, const State& s) {
  const auto& names = system.dof_names();
  const double depth = system.structure().substructure().water.depth;
  for (int k = 3; k < 5; ++k) {
    if (std::abs(s.q[k]) > 0.5 * std::numbers::pi)
      return fmt::format("{} reached {:.4g}° (beyond ±90°: capsized)", names[std::size_t(k)], s.q[k] * degrees);
  }
  if (s.q.segment<3>(3).norm() > 170.0 / degrees)
    return fmt::format("the platform's rotation reached {:.4g}° (beyond 170°, where the rotation vector is singular)",
                       s.q.segment<3>(3).norm() * degrees);
  for (int k = 0; k < system.structure().first_flexible_dof(); ++k) {
    if (k >= 3 && k < 6) continue;
    const double limit = system.dof_is_rotation(k) ? std::numbers::pi : k == 2 ? std::min(depth, 1000.0) : 1000.0;
    if (std::abs(s.q[k]) > limit) {
      return system.dof_is_rotation(k)
                 ? fmt::format("{} reached {:.4g}° (beyond ±180°)", names[std::size_t(k)], s.q[k] * degrees)
                 : fmt::format("{} reached {:.4g} m (beyond ±{:g} m)", names[std::size_t(k)], s.q[k], limit);
    }
  }
  return {};
}

}  // namespace

std::vector<Channel> output_channels(const System& system) {
  std::vector<Channel> c;
  c.push_back({"Time", "s", "simulation time", [](const Sample& s) { return s.state.t; }});
  // A fixed base has neither a sea nor a platform that moves: no channels for them.
  const int platform_dofs = system.config().base == Base::Fixed ? 0 : 6;
  if (platform_dofs > 0) {
    c.push_back({"Wave1Elev", "m", "undisturbed wave elevation at the origin",
                 [](const Sample& s) { return s.system.wave_elevation(s.state.t); }});
  }
  const char* names[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  const char* axes[3] = {"x", "y", "z"};
  for (int k = 0; k < platform_dofs; ++k) {
    const bool angle = k >= 3;
    const double scale = angle ? degrees : 1.0;
    c.push_back({fmt::format("Ptfm{}", names[k]), angle ? "deg" : "m",
                 fmt::format("platform {} (rotation-vector component for angles)", names[k]),
                 [k, scale](const Sample& s) { return scale * s.state.q[k]; }});
  }
  const auto& out = system.config().output;
  if (out.velocities) {
    for (int k = 0; k < platform_dofs; ++k) {
      const bool angle = k >= 3;
      const double scale = angle ? degrees : 1.0;
      c.push_back({fmt::format("Ptfm{}V{}i", angle ? "R" : "T", axes[k % 3]), angle ? "deg/s" : "m/s",
                   fmt::format("rate of Ptfm{}", names[k]),
                   [k, scale](const Sample& s) { return scale * s.state.v[k]; }});
    }
  }
  if (out.accelerations) {
    for (int k = 0; k < platform_dofs; ++k) {
      const bool angle = k >= 3;
      const double scale = angle ? degrees : 1.0;
      c.push_back({fmt::format("Ptfm{}A{}i", angle ? "R" : "T", axes[k % 3]), angle ? "deg/s^2" : "m/s^2",
                   fmt::format("second derivative of Ptfm{}", names[k]),
                   [k, scale](const Sample& s) { return scale * s.acceleration[k]; }});
    }
  }
  // Per WEC (component ≥ 1), its DOFs in mode order.
  const auto& sub = system.structure().substructure();
  const auto wecs = system.structure().wecs();
  for (std::size_t w = 0; w < wecs.size(); ++w) {
    const auto& dofs = wecs[w].dofs;
    const int wec = static_cast<int>(w) + 1, component = wecs[w].component;
    for (std::size_t d = 0; d < dofs.size(); ++d) {
      const int dof = dofs[d];
      const bool angle = system.dof_is_rotation(dof);
      const double scale = angle ? degrees : 1.0;
      const std::string id = dofs.size() == 1 ? fmt::format("WEC{}Q", wec) : fmt::format("WEC{}Q{}", wec, d + 1);
      const std::string& mode = system.dof_names()[static_cast<std::size_t>(dof)];
      c.push_back({id, angle ? "deg" : "m", fmt::format("{} (relative to the platform)", mode),
                   [dof, scale](const Sample& s) { return scale * s.state.q[dof]; }});
      c.push_back({id + "Dot", angle ? "deg/s" : "m/s", fmt::format("rate of {}", mode),
                   [dof, scale](const Sample& s) { return scale * s.state.v[dof]; }});
      c.push_back({id + "DDot", angle ? "deg/s^2" : "m/s^2", fmt::format("second derivative of {}", mode),
                   [dof, scale](const Sample& s) { return scale * s.acceleration[dof]; }});
    }
    const Eigen::Vector3d reference = sub.components[static_cast<std::size_t>(component)].position;
    c.push_back({fmt::format("WEC{}ZDisp", wec), "m",
                 fmt::format("vertical displacement of {}'s reference point, global", wecs[w].name),
                 [component, reference](const Sample& s) {
                   return s.system.structure().position(component, s.state.q, reference).z() - reference.z();
                 }});
  }
  // The flexible modes: modal amplitudes, in the unit their shapes are normalised to (m for WAMIT's).
  const auto& structure = system.structure();
  for (int dof = structure.first_flexible_dof(), k = 1; dof < structure.hydro_dof_count(); ++dof, ++k) {
    const std::string id = fmt::format("Flex{}Q", k), &mode = system.dof_names()[static_cast<std::size_t>(dof)];
    c.push_back({id, "m", fmt::format("flexible mode {}, modal amplitude", mode),
                 [dof](const Sample& s) { return s.state.q[dof]; }});
    c.push_back(
        {id + "Dot", "m/s", fmt::format("rate of {}", mode), [dof](const Sample& s) { return s.state.v[dof]; }});
    c.push_back({id + "DDot", "m/s^2", fmt::format("second derivative of {}", mode),
                 [dof](const Sample& s) { return s.acceleration[dof]; }});
  }
  // The tower top's absolute acceleration in its own (deflected) axes, ElastoDyn's YawBrTAxp/Ayp:
  // J q̈ + J̇ q̇ of the turbine's tower-top frame.
  if (const int top = structure.superstructure().frame_index(kTowerTopFrame); top >= 0) {
    for (const int axis : {0, 1}) {
      c.push_back({axis == 0 ? "YawBrTAxp" : "YawBrTAyp", "m/s^2",
                   fmt::format("tower-top acceleration along its {} axis (fore-aft, side-side), absolute",
                               axis == 0 ? "x" : "y"),
                   [top, axis](const Sample& s) {
                     const FrameMotion m = s.system.structure().carried_motion(top, s.state.q, s.state.v);
                     const Eigen::Vector3d a = m.jacobian.topRows<3>() * s.acceleration + m.bias.head<3>();
                     return (m.rotation.transpose() * a)[axis];
                   }});
    }
  }
  const auto& declared = system.component_channels();
  for (std::size_t k = 0; k < declared.size(); ++k) {
    const auto index = static_cast<Eigen::Index>(k);
    c.push_back({declared[k].name, declared[k].unit, declared[k].description,
                 [index](const Sample& s) { return s.outputs[index]; }});
  }
  return c;
}

SystemOde::SystemOde(const System& system) : system_(system), n_(system.dof_count()), ns_(system.state_count()) {}

void SystemOde::pack(const State& s, Eigen::VectorXd& y) const {
  y.resize(2 * n_ + ns_);
  y << s.q, s.v, s.x;
}

void SystemOde::unpack(const Eigen::VectorXd& y, State& s) const {
  s.q = y.head(n_);
  s.v = y.segment(n_, n_);
  s.x = y.tail(ns_);
}

void SystemOde::rates(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) {
  stage_.t = t;
  stage_.q = y.head(n_);
  stage_.v = y.segment(n_, n_);
  stage_.x = y.tail(ns_);
  system_.rates(stage_, *held_, acceleration_, state_rates_, workspace_);
  dydt.resize(y.size());
  dydt << stage_.v, acceleration_, state_rates_;
}

Stepper::Stepper(const System& system, std::unique_ptr<Integrator> integrator)
    : system_(system), integrator_(std::move(integrator)), ode_(system) {}

void Stepper::advance(State& s, double dt) {
  ode_.hold(s);
  ode_.pack(s, y_);
  integrator_->step(ode_, s.t, y_, dt);
  ode_.unpack(y_, s);
  s.t += dt;
  system_.update(s);
}

namespace {

/// The rows a run with `o` keeps: every output time from 0 to the duration.
double output_rows(const RunOptions& o) {
  const double steps = std::round(o.duration / o.dt);
  const double every = o.output_dt > 0.0 ? std::max(1.0, std::round(o.output_dt / o.dt)) : 1.0;
  return std::floor(steps / every) + 1.0;
}

/// An InputError when the rows of a run with `o` (and its DOFs, when kept) would not fit in the
/// memory available.
void check_memory(const System& system, const RunOptions& o, std::size_t channels) {
  const double rows = output_rows(o);
  const double per_row = 8.0 * double(channels + (o.keep_dofs ? std::size_t(system.dof_count()) : 0)) + 64.0;
  const double needed = rows * per_row, available = meshes::available_memory_bytes();
  if (needed > 0.8 * available)
    throw meshes::InputError(fmt::format(
        "{}: the run would keep {:.3g} GB of outputs in memory ({:.0f} rows of {} channels), more than 80 % of the "
        "{:.3g} GB available; use a larger output.dt or a shorter simulation.duration",
        o.where, needed / 1e9, rows, channels, available / 1e9));
}

constexpr const char* checkpoint_magic = "tdsim checkpoint 1";

/// The run so far, from which a resumed run continues at step `next_step`.
void write_run_checkpoint(const RunOptions& o, const System& system, Stepper& stepper, const RunResult& r,
                          const State& s, long next_step, double elapsed) {
  CheckpointWriter out;
  out(std::string(checkpoint_magic), o.fingerprint, o.dt, o.duration, next_step, elapsed, r.channels.size(), r.rows,
      r.dofs, r.shapes);
  system.save_state(s, out);
  stepper.integrator().save(out);
  write_checkpoint_file(o.checkpoint, out.bytes());
}

/// What write_run_checkpoint wrote into r, s and the stepper; the step to continue at, and the wall
/// seconds the run had taken.
std::pair<long, double> read_run_checkpoint(const RunOptions& o, const System& system, Stepper& stepper, RunResult& r,
                                            State& s) {
  if (!meshes::is_file(o.checkpoint))
    throw meshes::InputError(
        fmt::format("--resume: there is no checkpoint '{}' (a run with --checkpoint-every "
                    "writes it)",
                    o.checkpoint.string()));
  auto in = read_checkpoint_file(o.checkpoint);
  std::string magic, fingerprint;
  in(magic);
  if (magic != checkpoint_magic) in.corrupt();
  in(fingerprint);
  if (fingerprint != o.fingerprint)
    throw meshes::InputError(fmt::format(
        "checkpoint '{}' was written for other inputs (the model, a file it reads, an override or the tdsim "
        "executable changed since); run without --resume to start again",
        o.checkpoint.string()));
  double dt = 0.0, duration = 0.0, elapsed = 0.0;
  long next_step = 0;
  std::size_t channels = 0;
  in(dt, duration, next_step, elapsed, channels, r.rows, r.dofs, r.shapes);
  if (dt != o.dt || duration != o.duration || channels != r.channels.size() || next_step < 0) in.corrupt();
  s = system.load_state(in);
  stepper.integrator().load(in);
  if (!in.at_end()) in.corrupt();
  return {next_step, elapsed};
}

}  // namespace

RunOptions run_options(const System& system) {
  const auto& sim = system.config().simulation;
  RunOptions o;
  o.duration = sim.duration;
  o.dt = sim.dt;
  o.output_dt = system.config().output.dt;
  o.discard = sim.discard;
  o.integrator = sim.integrator;
  o.where = fmt::format("{}: simulation", system.config().file.string());
  if (system.config().output.line_shapes) o.shapes_dt = system.config().output.line_shapes_dt;
  return o;
}

RunResult simulate(const System& system, State s, const RunOptions& o) {
  auto integrator = make_integrator(o.integrator, o.where + ".integrator");
  const double stability_limit = integrator->stability_limit();
  const double fastest = system.fastest_rate();
  if (fastest * o.dt > stability_limit) {
    const double suggestion = 0.5 * stability_limit / fastest;
    throw meshes::InputError(fmt::format(
        "{}.dt: {} s is too large for {}: the fastest mode of this model ({:.4g} rad/s) needs dt < {:.3g} s; use "
        "dt = {:.2g} s or integrator: trapezoidal",
        o.where, o.dt, o.integrator, fastest, stability_limit / fastest, suggestion));
  }
  const long steps = std::lround(o.duration / o.dt);
  const long every = o.output_dt > 0.0 ? std::max(1L, std::lround(o.output_dt / o.dt)) : 1L;
  const long shapes_every = o.shapes_dt > 0.0 ? std::max(1L, std::lround(o.shapes_dt / o.dt)) : every;
  if (o.output_dt > 0.0 && std::abs(every * o.dt - o.output_dt) > 1e-9 * o.output_dt) {
    throw meshes::InputError(fmt::format("{}: output.dt ({} s) must be a multiple of simulation.dt ({} s)",
                                         system.config().file.string(), o.output_dt, o.dt));
  }
  RunResult r;
  r.channels = output_channels(system);
  check_memory(system, o, r.channels.size());
  const auto start = std::chrono::steady_clock::now();
  int reported = -1;
  Eigen::VectorXd acceleration, rates, outputs;
  RatesWorkspace workspace;
  Stepper stepper(system, std::move(integrator));
  const long checkpoint_steps = o.checkpoint_every > 0.0 ? std::max(1L, std::lround(o.checkpoint_every / o.dt)) : 0L;
  long first = 0;
  double elapsed_before = 0.0;  // wall seconds of the run before it was resumed
  if (o.resume) {
    std::tie(first, elapsed_before) = read_run_checkpoint(o, system, stepper, r, s);
  } else if (checkpoint_steps > 0) {
    CheckpointWriter probe;  // a state that cannot be written is refused now, not at the first checkpoint
    system.save_state(s, probe);
  }
  const auto elapsed = [&] {
    return elapsed_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  try {
    for (long step = first;; ++step) {
      if (step % every == 0) {
        system.rates(s, s.discrete, acceleration, rates, workspace);
        system.component_outputs(s, outputs, &acceleration);
        const Sample sample{system, s, acceleration, outputs};
        std::vector<double> row;
        row.reserve(r.channels.size());
        for (const auto& c : r.channels) row.push_back(c.value(sample));
        for (std::size_t i = 0; i < row.size(); ++i) {
          if (!std::isfinite(row[i])) {
            throw meshes::Error(
                fmt::format("the simulation diverged at t = {:.4g} s ({} is not finite); reduce "
                            "simulation.dt or check the model",
                            s.t, r.channels[i].name));
          }
        }
        r.rows.push_back(std::move(row));
        if (o.keep_dofs) r.dofs.push_back(s.q);
      }
      if (o.shapes_dt >= 0.0 && step % shapes_every == 0) r.shapes.emplace_back(s.t, system.shapes(s));
      if (step == steps) break;
      stepper.advance(s, o.dt);
      if (const auto why = runaway(system, s); !why.empty()) {
        throw meshes::Error(
            fmt::format("the simulation ran away at t = {:.4g} s: {}; check the model's restoring "
                        "stiffness and damping (tdsim eig flags unstable modes)",
                        s.t, why));
      }
      if (checkpoint_steps > 0 && (step + 1) % checkpoint_steps == 0 && step + 1 < steps)
        write_run_checkpoint(o, system, stepper, r, s, step + 1, elapsed());
      if (o.progress) {
        const int percent = static_cast<int>(100 * (step + 1) / steps);
        if (percent != reported) {
          reported = percent;
          o.progress(percent, s.t, elapsed());
        }
      }
    }
  } catch (const meshes::Error& e) {
    r.wall_seconds = elapsed();
    r.final_state = s;
    throw RunStopped(e.what(), std::move(r));
  }
  r.steps = steps;
  r.wall_seconds = elapsed();
  r.statistics.assign(r.channels.size(), Statistics{});
  for (std::size_t c = 0; c < r.channels.size(); ++c) {
    // Two passes: the mean, then the spread about it (no cancellation for a large mean).
    double sum = 0.0, lo = INFINITY, hi = -INFINITY;
    long count = 0;
    for (const auto& row : r.rows) {
      if (row[0] < o.discard - 1e-9) continue;
      sum += row[c];
      lo = std::min(lo, row[c]);
      hi = std::max(hi, row[c]);
      ++count;
    }
    const double mean = count ? sum / count : 0.0;
    double squares = 0.0;
    for (const auto& row : r.rows) {
      if (row[0] >= o.discard - 1e-9) squares += (row[c] - mean) * (row[c] - mean);
    }
    r.statistics[c] = {mean, count ? std::sqrt(squares / count) : 0.0, lo, hi};
  }
  r.final_state = s;
  return r;
}

void check_disk_space(const System& system, const RunOptions& o, const std::filesystem::path& out) {
  const double rows = output_rows(o), channels = double(output_channels(system).size());
  const double needed = rows * channels * (14.0 + (o.checkpoint_every > 0.0 ? 16.0 : 0.0));
  const double free = meshes::free_disk_bytes(out);
  if (needed > free)
    throw meshes::InputError(fmt::format(
        "{}: the run would write {:.3g} GB ({:.0f} rows of {:.0f} channels{}), more than the {:.3g} GB free on its "
        "disk; use a larger output.dt, a shorter simulation.duration or another output.file",
        out.string(), needed / 1e9, rows, channels, o.checkpoint_every > 0.0 ? ", and two checkpoints" : "",
        free / 1e9));
}

void write_out(std::ostream& out, const System& system, const RunResult& r, const std::string& stopped) {
  const std::time_t now = std::time(nullptr);
  if (!stopped.empty()) out << fmt::format("INCOMPLETE: the run stopped ({}). ", stopped);
  out << fmt::format("These predictions were generated by tdsim 0.1.0 on {:%Y-%m-%d at %H:%M:%S}.\n",
                     fmt::localtime(now));
  std::vector<std::string> moving;
  for (const int k : system.free_dofs()) moving.push_back(system.dof_names()[std::size_t(k)]);
  out << fmt::format("Model '{}' ({}): {} DOFs ({}){}; SI units, angles in deg.\n\n", system.config().name,
                     system.config().file.string(), moving.size(), fmt::join(moving, ", "),
                     system.config().base == Base::Fixed ? " on a fixed base" : "");
  std::vector<std::string> names, units;
  for (const auto& c : r.channels) {
    names.push_back(c.name);
    units.push_back("(" + c.unit + ")");
  }
  out << fmt::format("{}\n{}\n", fmt::join(names, "\t"), fmt::join(units, "\t"));
  for (const auto& row : r.rows) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) line += fmt::format("{}{:.6E}", i ? "\t" : "", row[i]);
    out << line << '\n';
  }
}

void write_shapes_vtk(std::ostream& out, const std::vector<std::vector<Eigen::Vector3d>>& lines, double t) {
  std::size_t points = 0;
  for (const auto& l : lines) points += l.size();
  out << "# vtk DataFile Version 3.0\n" << fmt::format("tdsim mooring lines at t = {:.6g} s (m)\n", t);
  out << "ASCII\nDATASET POLYDATA\n" << fmt::format("POINTS {} double\n", points);
  for (const auto& l : lines) {
    for (const auto& p : l) out << fmt::format("{} {} {}\n", p.x(), p.y(), p.z());
  }
  out << fmt::format("LINES {} {}\n", lines.size(), points + lines.size());
  std::size_t first = 0;
  for (const auto& l : lines) {
    out << l.size();
    for (std::size_t i = 0; i < l.size(); ++i) out << ' ' << first + i;
    out << '\n';
    first += l.size();
  }
}

void write_shapes_collection(std::ostream& out, const std::vector<std::string>& files,
                             const std::vector<double>& times) {
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (std::size_t k = 0; k < files.size(); ++k)
    out << fmt::format("  <DataSet timestep=\"{:.6g}\" part=\"0\" file=\"{}\"/>\n", times[k], files[k]);
  out << "</Collection>\n</VTKFile>\n";
}

void write_statistics(std::ostream& out, const System& system, const RunResult& r, double discard) {
  out << fmt::format("# tdsim statistics of '{}' over t >= {} s\n", system.config().name, discard);
  for (std::size_t c = 0; c < r.channels.size(); ++c) {
    const auto& s = r.statistics[c];
    out << fmt::format("{}: {{unit: '{}', mean: {:.9g}, std: {:.9g}, min: {:.9g}, max: {:.9g}}}\n", r.channels[c].name,
                       r.channels[c].unit, s.mean, s.std, s.min, s.max);
  }
}

}  // namespace tdsim
