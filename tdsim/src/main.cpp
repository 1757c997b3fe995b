// tdsim: the time-domain simulator's CLI (tdsim/README.md, *Command line and files*). Subcommands run, static, decay,
// eig, rao (each takes --set key=value and --json), powercurve (a turbine file) and batch (a study file). Errors are
// one sentence and exit code 1.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <sstream>

#include "batch/mpi_exchange.hpp"
#include "meshes/atomic_file.hpp"
#include "meshes/cli.hpp"
#include "meshes/error.hpp"
#include "meshes/json.hpp"
#include "tdsim/analysis.hpp"
#include "tdsim/batch/batch.hpp"
#include "tdsim/batch/study.hpp"
#include "tdsim/model_config.hpp"
#include "tdsim/mooring/catenary_mooring.hpp"
#include "tdsim/provenance.hpp"
#include "tdsim/simulation.hpp"
#include "tdsim/system.hpp"
#include "tdsim/turbine/turbine_definition.hpp"

namespace {

constexpr double pi = std::numbers::pi;

struct Common {
  std::string model;
  std::vector<std::string> overrides;
  bool json = false, quiet = false;
};

std::filesystem::path statistics_path(const std::filesystem::path& out) {
  auto p = out;
  return p.replace_extension(".summary.yaml");
}

/// Value of DOF `dof` in user units: m, or deg for angles.
double user_units(const tdsim::System& system, int dof, double value) {
  return system.dof_is_rotation(dof) ? value * 180.0 / pi : value;
}
const char* unit_of(const tdsim::System& system, int dof) { return system.dof_is_rotation(dof) ? "deg" : "m"; }

/// A bar on a terminal; elsewhere a line every 10 % once the run has taken a few seconds.
std::function<void(int, double, double)> progress_printer() {
  const bool terminal = ::isatty(STDERR_FILENO);
  return [terminal](int percent, double t, double elapsed) {
    if (!terminal && (percent % 10 != 0 || elapsed <= 3.0)) return;
    const double eta = elapsed * (100.0 - percent) / std::max(percent, 1);
    if (terminal) {
      const int filled = percent / 5;
      fmt::print(stderr, "\r[{}{}] {:3d} %  t = {:.1f} s  elapsed {:.1f} s  ETA {:.1f} s", std::string(filled, '#'),
                 std::string(20 - filled, '.'), percent, t, elapsed, eta);
      if (percent == 100) fmt::print(stderr, "\n");
    } else {
      fmt::print(stderr, "tdsim: {:3d} %  t = {:.1f} s  elapsed {:.1f} s  ETA {:.1f} s\n", percent, t, elapsed, eta);
    }
  };
}

void print_notes(const tdsim::System& system, bool quiet) {
  if (quiet) return;
  for (const auto& note : system.notes()) fmt::print(stderr, "tdsim: {}\n", note);
}

/// `<out>.lines/lines_<k>.vtk` per shape time and `<out>.lines.pvd` that lists them for ParaView.
void write_line_shapes(meshes::AtomicOutputs& outputs, const std::filesystem::path& out,
                       const tdsim::RunResult& result) {
  auto directory = out;
  directory.replace_extension(".lines");
  std::filesystem::create_directories(directory);
  std::vector<std::string> files;
  std::vector<double> times;
  for (std::size_t k = 0; k < result.shapes.size(); ++k) {
    const auto& [t, lines] = result.shapes[k];
    files.push_back((directory.filename() / fmt::format("lines_{:06d}.vtk", k)).string());
    times.push_back(t);
    outputs.write(directory.parent_path() / files.back(),
                  [&](std::ostream& o) { tdsim::write_shapes_vtk(o, lines, t); });
  }
  auto collection = out;
  collection.replace_extension(".lines.pvd");
  outputs.write(collection, [&](std::ostream& o) { tdsim::write_shapes_collection(o, files, times); });
}

/// The model in still water, keeping the wave heading (rao and eig take the excitation at it).
tdsim::ModelConfig still_water(tdsim::ModelConfig config) {
  tdsim::Waves still;
  still.heading_deg = config.waves.heading_deg;
  config.waves = still;
  return config;
}

/// Where a run or a decay starts before its own offsets: at rest (zero), or with `simulation.start:
/// equilibrium` at the static balance of the model in still water.
Eigen::VectorXd start_offsets(const tdsim::System& system) {
  if (!system.config().simulation.start_at_equilibrium) return Eigen::VectorXd::Zero(system.dof_count());
  return tdsim::static_equilibrium(tdsim::System(still_water(system.config()))).offsets;
}

/// A run's checkpoints: every `every` s of simulated time (0: none), and whether to resume from one.
struct Checkpoints {
  double every = 0.0;
  bool resume = false;
};

int run(const Common& c, const Checkpoints& checkpoints) {
  const auto config = tdsim::load_model_config(c.model, c.overrides);
  if (checkpoints.every < 0.0 || !std::isfinite(checkpoints.every))
    throw meshes::InputError(fmt::format(
        "--checkpoint-every: {} s is not a time (expected a positive number of seconds)", checkpoints.every));
  const tdsim::System system(config);
  print_notes(system, c.quiet);
  auto options = tdsim::run_options(system);
  if (!c.quiet) options.progress = progress_printer();
  options.checkpoint_every = checkpoints.every;
  options.resume = checkpoints.resume;
  options.checkpoint = config.output.file;
  options.checkpoint += ".checkpoint";
  if (options.checkpoint_every > 0.0 || options.resume)
    options.fingerprint = tdsim::inputs_sha256(config, c.overrides, "run");
  meshes::AtomicOutputs::check_writable(config.output.file);
  tdsim::check_disk_space(system, options, config.output.file);
  const auto start =
      options.resume ? tdsim::State{} : system.initial_state(start_offsets(system) + system.initial_state().q);
  tdsim::RunResult result;
  try {
    result = tdsim::simulate(system, start, options);
  } catch (const tdsim::RunStopped& stopped) {
    // What the run has, marked INCOMPLETE, then the error (exit code 1).
    meshes::AtomicOutputs partial;
    partial.write(config.output.file,
                  [&](std::ostream& o) { tdsim::write_out(o, system, stopped.partial, stopped.what()); });
    partial.commit();
    throw meshes::Error(
        fmt::format("{} (the outputs until then, marked INCOMPLETE: {})", stopped.what(), config.output.file.string()));
  }
  meshes::AtomicOutputs outputs;
  outputs.write(config.output.file, [&](std::ostream& o) { tdsim::write_out(o, system, result); });
  outputs.write(statistics_path(config.output.file),
                [&](std::ostream& o) { tdsim::write_statistics(o, system, result, options.discard); });
  if (!result.shapes.empty()) write_line_shapes(outputs, config.output.file, result);
  outputs.commit();
  std::error_code ignored;  // the run is complete: its checkpoint has served
  std::filesystem::remove(options.checkpoint, ignored);
  const double speed = result.steps / result.wall_seconds;
  const double wave_memory_mb = static_cast<double>(system.waves().sampled_bytes()) / (1024.0 * 1024.0);
  if (c.json) {
    meshes::JsonWriter j;
    j.begin_object().field("name", config.name).field("output", config.output.file.string());
    j.field("steps", static_cast<int>(result.steps)).field("wall_seconds", result.wall_seconds);
    j.field("steps_per_second", speed).field("real_time_factor", options.duration / result.wall_seconds);
    j.field("wave_memory_mb", wave_memory_mb);
    j.key("statistics").begin_object();
    for (std::size_t k = 0; k < result.channels.size(); ++k) {
      const auto& s = result.statistics[k];
      j.key(result.channels[k].name).begin_object().field("unit", result.channels[k].unit).field("mean", s.mean);
      j.field("std", s.std).field("min", s.min).field("max", s.max).end_object();
    }
    j.end_object().end_object();
    fmt::print("{}\n", j.str());
  } else if (!c.quiet) {
    fmt::print("{}: {} steps in {:.2f} s ({:.0f} steps/s, {:.0f}× real time; wave samples {:.1f} MB) -> {}\n",
               config.name, result.steps, result.wall_seconds, speed, options.duration / result.wall_seconds,
               wave_memory_mb, config.output.file.string());
  }
  return 0;
}

/// The model in a steady wind of `speed` m/s (NaN: as it is) with the rotor at that wind's operating
/// point — the fixed-base rigid rotor's steady speed and pitch under the controller's laws (the
/// turbine's defaults), whatever initial_rotor_speed_rpm and initial_pitch_deg the model gives.
tdsim::ModelConfig at_wind(tdsim::ModelConfig config, double speed) {
  if (std::isnan(speed)) return config;
  if (!config.turbine.definition) throw meshes::InputError("--wind: the model has no turbine (turbine: {file: ...})");
  if (!(speed > 0.0)) throw meshes::InputError(fmt::format("--wind: expected a wind speed > 0 m/s, got {}", speed));
  tdsim::Wind wind;
  wind.type = tdsim::Wind::Type::Steady;
  wind.speed = speed;
  wind.heading_deg = config.wind.heading_deg;
  wind.where = "--wind";
  config.wind = wind;
  config.turbine.initial_rotor_speed.reset();
  config.turbine.initial_pitch.reset();
  return config;
}

/// The mooring lines (catenary or lumped: their quasi-static form) at the offsets q: each line's
/// tensions and the 6×6 stiffness of the platform's DOFs, in the JSON and as a table.
void print_mooring(const tdsim::System& system, const Eigen::VectorXd& q, meshes::JsonWriter* j) {
  const auto& config = system.config();
  if (config.mooring.type == tdsim::Mooring::Type::Linear) return;
  const tdsim::CatenaryMooring mooring(system.structure(), config.mooring.system, config.substructure.water);
  const auto lines = mooring.report(q);
  const Eigen::MatrixXd k = mooring.stiffness_at(q).topLeftCorner(6, 6);
  if (j) {
    j->key("lines").begin_array();
    for (const auto& l : lines) {
      j->begin_object().field("name", l.name).field("fairlead_tension", l.fairlead_tension);
      j->field("anchor_tension", l.anchor_tension).field("horizontal", l.horizontal).field("vertical", l.vertical);
      j->field("seabed_length", l.seabed_length).end_object();
    }
    j->end_array().field("stiffness_unit", "N/m, N/rad, N m/m, N m/rad").key("stiffness").begin_array();
    for (int r = 0; r < 6; ++r) {
      j->begin_array();
      for (int col = 0; col < 6; ++col) j->value(k(r, col));
      j->end_array();
    }
    j->end_array();
    return;
  }
  fmt::print("mooring lines (N, m):\n  {:>12} {:>14} {:>14} {:>14} {:>14} {:>10}\n", "line", "fairlead T", "anchor T",
             "horizontal", "vertical", "on seabed");
  for (const auto& l : lines) {
    fmt::print("  {:>12} {:14.6g} {:14.6g} {:14.6g} {:14.6g} {:10.4g}\n", l.name, l.fairlead_tension, l.anchor_tension,
               l.horizontal, l.vertical, l.seabed_length);
  }
  fmt::print("mooring stiffness of surge … yaw (N/m, N/rad; N m/m, N m/rad):\n");
  for (int r = 0; r < 6; ++r) {
    std::string row;
    for (int col = 0; col < 6; ++col) row += fmt::format(" {:12.5g}", k(r, col));
    fmt::print(" {}\n", row);
  }
}

int run_static(const Common& c, bool solve, double wind) {
  const tdsim::System system(still_water(at_wind(tdsim::load_model_config(c.model, c.overrides), wind)));
  print_notes(system, c.quiet);
  tdsim::StaticResult r;
  if (solve) {
    r = tdsim::static_equilibrium(system);
  } else {
    r.offsets = system.initial_state().q;
  }
  if (c.json) {
    meshes::JsonWriter j;
    j.begin_object().field("solved", solve).field("iterations", r.iterations).field("residual", r.residual);
    j.key("offsets").begin_object();
    for (const int k : system.free_dofs()) j.field(system.dof_names()[k], user_units(system, k, r.offsets[k]));
    j.end_object().field("angle_unit", "deg").key("units").begin_object();
    for (const int k : system.free_dofs()) j.field(system.dof_names()[k], unit_of(system, k));
    j.end_object().key("unrestrained").begin_object();
    for (std::size_t i = 0; i < r.unrestrained.size(); ++i)
      j.field(system.dof_names()[std::size_t(r.unrestrained[i])], r.unrestrained_force[i]);
    j.end_object();
    print_mooring(system, r.offsets, &j);
    j.end_object();
    fmt::print("{}\n", j.str());
    return 0;
  }
  if (solve) {
    fmt::print("static equilibrium after {} Newton steps (largest force left {:.2g}):\n", r.iterations, r.residual);
  } else {
    fmt::print("at the initial offsets (not solved):\n");
  }
  if (system.config().base == tdsim::Base::Fixed) fmt::print("  (base: fixed: surge … yaw held at 0)\n");
  for (const int k : system.free_dofs()) {
    const auto held = std::find(r.unrestrained.begin(), r.unrestrained.end(), k);
    if (held == r.unrestrained.end()) {
      fmt::print("  {:>10} {:14.6g} {}\n", system.dof_names()[k], user_units(system, k, r.offsets[k]),
                 unit_of(system, k));
      continue;
    }
    const double force = r.unrestrained_force[std::size_t(held - r.unrestrained.begin())];
    if (system.dof_names()[k] == "GenDOF") {
      fmt::print("  {:>10} {:>14} the rotor's azimuth, held as it starts (the steady torque on it {:.4g} N m)\n",
                 system.dof_names()[k], "-", force);
      continue;
    }
    fmt::print("  {:>10} {:>14} no restoring stiffness: held at 0, any offset is an equilibrium{}\n",
               system.dof_names()[k], "-",
               std::abs(force) < 1.0 ? ""
                                     : fmt::format(" — but a steady {:.4g} {} acts on it: it drifts", force,
                                                   system.dof_is_rotation(k) ? "N m" : "N"));
  }
  print_mooring(system, r.offsets, nullptr);
  return 0;
}

int run_decay(const Common& c, const std::string& dof, double offset, double duration, bool all) {
  auto config = still_water(tdsim::load_model_config(c.model, c.overrides));
  if (duration > 0.0) config.simulation.duration = duration;
  config.simulation.discard = 0.0;
  config.initial.entries.clear();
  const tdsim::System probe(config);
  print_notes(probe, c.quiet);
  std::vector<int> dofs;
  if (all) {
    dofs = probe.free_dofs();
  } else {
    if (dof.empty()) throw meshes::InputError("decay needs --dof <name> or --all");
    dofs.push_back(probe.dof_index(dof, "--dof"));
    if (probe.held(dofs.back()))
      throw meshes::InputError(fmt::format("--dof {}: the base is fixed (base: fixed), its DOFs are held", dof));
  }
  meshes::JsonWriter j;
  j.begin_object();
  const Eigen::VectorXd balance = start_offsets(probe);
  for (int k : dofs) {
    const double given = std::isnan(offset) ? 1.0 : offset;  // m or deg
    const double value = probe.dof_is_rotation(k) ? given * pi / 180.0 : given;
    Eigen::VectorXd offsets = balance;
    offsets[k] += value;
    const auto state = probe.initial_state(offsets);
    auto options = tdsim::run_options(probe);
    options.output_dt = 0.0;
    options.keep_dofs = true;
    if (!c.quiet && !all) options.progress = progress_printer();
    const auto result = tdsim::simulate(probe, state, options);
    std::vector<double> time, signal;
    for (std::size_t i = 0; i < result.rows.size(); ++i) {
      time.push_back(result.rows[i][0]);
      signal.push_back(result.dofs[i][k]);
    }
    const auto r = tdsim::analyse_decay(time, signal);
    const auto& name = probe.dof_names()[static_cast<std::size_t>(k)];
    if (c.json) {
      j.key(name).begin_object().field("offset", given).field("unit", unit_of(probe, k)).field("period", r.period);
      j.field("damping_ratio", r.damping_ratio).field("cycles", r.cycles);
      j.end_object();
    } else {
      fmt::print("{:>10}: offset {} {}, natural period {:.4g} s, damping ratio {:.4g} over {} cycles\n", name, given,
                 unit_of(probe, k), r.period, r.damping_ratio, r.cycles);
    }
  }
  j.end_object();
  if (c.json) fmt::print("{}\n", j.str());
  return 0;
}

/// What eig and rao linearise about when the rotor turns (tdsim::operating_point).
void note_turning_rotor(const tdsim::System& system, bool quiet) {
  if (quiet || !tdsim::rotor_turns(system)) return;
  fmt::print(stderr,
             "tdsim: about the turning rotor's static balance, the rotor frozen at its starting azimuth: the "
             "centrifugal and aerodynamic stiffness in C, the gyroscopic and aerodynamic damping left out\n");
}

int run_eig(const Common& c, double wind) {
  const tdsim::System system(still_water(at_wind(tdsim::load_model_config(c.model, c.overrides), wind)));
  print_notes(system, c.quiet);
  note_turning_rotor(system, c.quiet);
  const auto modes = tdsim::eigen_analysis(system);
  meshes::JsonWriter j;
  j.begin_object().key("modes").begin_array();
  // The shapes over the DOFs that move (a fixed base holds the platform's).
  std::vector<std::string> names;
  for (const int k : system.free_dofs()) names.push_back(system.dof_names()[std::size_t(k)]);
  if (!c.json) fmt::print("undamped modes of (M + A(ω), C), shapes over {}:\n", fmt::join(names, ", "));
  // Modes are numbered: two may be dominated by one DOF (a float and its spar both heaving).
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const auto& m = modes[k];
    const auto& name = system.dof_names()[static_cast<std::size_t>(m.dominant)];
    using Kind = tdsim::EigenMode::Kind;
    if (c.json) {
      j.begin_object().field("mode", static_cast<int>(k + 1)).field("period", m.period).field("omega", m.omega);
      j.field("dominant", name).field("kind", tdsim::kind_name(m.kind)).field("omega_squared", m.omega_squared);
      const Eigen::VectorXd moving = m.shape(system.free_dofs());
      j.field("shape", std::vector<double>(moving.data(), moving.data() + moving.size())).end_object();
      continue;
    }
    std::vector<std::string> shape;
    for (const int i : system.free_dofs()) shape.push_back(fmt::format("{:.3g}", m.shape[i]));
    std::string what;
    if (m.kind == Kind::Oscillating) {
      what = fmt::format("T = {:9.4f} s  ω = {:.5f} rad/s", m.period, m.omega);
    } else if (m.kind == Kind::NoStiffness) {
      what = "no restoring stiffness: any offset is an equilibrium, it drifts";
    } else {
      what = fmt::format("UNSTABLE: ω² = {:.4g} rad²/s², an offset grows as e^(t/τ), τ = {:.4g} s", m.omega_squared,
                         1.0 / std::sqrt(-m.omega_squared));
    }
    fmt::print("{:3d} {:>10}: {}  shape [{}]\n", k + 1, name, what, fmt::join(shape, ", "));
  }
  j.end_array().field("dofs", fmt::format("{}", fmt::join(names, " "))).end_object();
  if (c.json) fmt::print("{}\n", j.str());
  return 0;
}

int run_rao(const Common& c, const std::vector<double>& periods) {
  const tdsim::System system(still_water(tdsim::load_model_config(c.model, c.overrides)));
  if (system.config().base == tdsim::Base::Fixed)
    throw meshes::InputError(
        fmt::format("{}: rao is the response to waves; a fixed base (base: fixed) has no sea", c.model));
  print_notes(system, c.quiet);
  note_turning_rotor(system, c.quiet);
  meshes::JsonWriter j;
  const tdsim::OperatingPoint point = tdsim::operating_point(system);
  j.begin_object().field("per", "m of wave amplitude").field("angle_unit", "deg").key("rao").begin_array();
  if (!c.json) fmt::print("per metre of wave amplitude; amplitude (m or deg) and phase (deg) relative to Wave1Elev\n");
  for (double period : periods) {
    if (!(period > 0.0)) throw meshes::InputError(fmt::format("--periods: expected periods > 0 s, got {}", period));
    const double omega = 2.0 * pi / period;
    const auto& table = system.database().omega;
    if (!c.quiet && (omega < table(0) || omega > table(table.size() - 1))) {
      fmt::print(stderr,
                 "tdsim: T = {:g} s is outside the database's periods {:.3g} … {:.3g} s: A, B and X there are "
                 "extrapolations\n",
                 period, 2.0 * pi / table(table.size() - 1), 2.0 * pi / table(0));
    }
    const Eigen::VectorXcd r = tdsim::response_amplitude(system, omega, point);
    j.begin_object().field("period", period).field("omega", omega);
    std::string line = fmt::format("T = {:7.3f} s:", period);
    for (int k = 0; k < system.dof_count(); ++k) {
      const double amplitude = user_units(system, k, std::abs(r[k])), phase = std::arg(r[k]) * 180.0 / pi;
      j.key(system.dof_names()[k]).begin_object().field("amplitude", amplitude).field("phase_deg", phase).end_object();
      line += fmt::format("  {} {:.4g} ({:.1f}°)", system.dof_names()[k], amplitude, phase);
    }
    j.end_object();
    if (!c.json) fmt::print("{}\n", line);
  }
  j.end_array().end_object();
  if (c.json) fmt::print("{}\n", j.str());
  return 0;
}

/// The periods of `rao`, in either order with the model: CLI11 gives --periods every word up to the
/// next option, so the model's too when it follows them; it is the last word and not a number.
std::vector<double> rao_periods(std::vector<std::string> words, std::string& model) {
  const auto number = [](const std::string& word, double& value) {
    try {
      std::size_t used = 0;
      value = std::stod(word, &used);
      return used == word.size();
    } catch (const std::exception&) {
      return false;
    }
  };
  double value = 0.0;
  if (model.empty() && !words.empty() && !number(words.back(), value)) {
    model = words.back();
    words.pop_back();
  }
  if (model.empty()) throw CLI::RequiredError("model");
  std::vector<double> periods;
  for (const auto& word : words) {
    if (!number(word, value)) throw CLI::ConversionError(word, "--periods");
    periods.push_back(value);
  }
  return periods;
}

/// Wind speeds from "start:stop:step" (stop included) or "a,b,c", m/s.
std::vector<double> parse_speeds(const std::string& text) {
  const auto fail = [&] {
    throw meshes::InputError(
        fmt::format("--speeds '{}': expected start:stop:step or a list a,b,c of speeds > 0 m/s", text));
  };
  std::vector<double> parts;
  std::string word;
  const char separator = text.find(':') != std::string::npos ? ':' : ',';
  std::stringstream stream(text);
  while (std::getline(stream, word, separator)) {
    try {
      std::size_t used = 0;
      parts.push_back(std::stod(word, &used));
      if (used != word.size()) fail();
    } catch (const std::exception&) {
      fail();
    }
  }
  std::vector<double> speeds;
  if (separator == ':') {
    if (parts.size() != 3 || !(parts[2] > 0.0) || parts[1] < parts[0]) fail();
    for (int k = 0; parts[0] + k * parts[2] <= parts[1] * (1.0 + 1e-12); ++k) speeds.push_back(parts[0] + k * parts[2]);
  } else {
    speeds = parts;
  }
  if (speeds.empty() || *std::min_element(speeds.begin(), speeds.end()) <= 0.0) fail();
  return speeds;
}

int run_powercurve(const std::string& file, const std::string& speeds_text, const std::string& controller, bool json) {
  const tdsim::TurbineDefinition turbine = tdsim::read_turbine_file(file);
  if (controller != "baseline" && controller != "oc3") {
    throw meshes::InputError(fmt::format("--controller '{}': expected baseline or oc3", controller));
  }
  const tdsim::BaselineParameters parameters =
      controller == "oc3" ? tdsim::BaselineParameters::oc3_hywind() : turbine.controller;
  meshes::JsonWriter j;
  j.begin_array();
  if (!json) {
    fmt::print("fixed-base steady state, rigid rotor, {} controller laws ({})\n", controller, file);
    fmt::print("{:>8} {:>10} {:>9} {:>10} {:>10} {:>7} {:>7} {:>6}\n", "wind m/s", "rotor rpm", "pitch deg", "power kW",
               "thrust kN", "Cp", "Ct", "TSR");
  }
  for (const double speed : parse_speeds(speeds_text)) {
    const tdsim::SteadyState s = tdsim::steady_state(turbine, parameters, speed);
    if (json) {
      j.begin_object()
          .field("wind_speed", speed)
          .field("rotor_speed_rpm", s.rotor_speed * 30.0 / pi)
          .field("pitch_deg", s.pitch * 180.0 / pi)
          .field("power_kw", s.electrical_power / 1000.0)
          .field("thrust_kn", s.thrust / 1000.0)
          .field("cp", s.power_coefficient)
          .field("ct", s.thrust_coefficient)
          .field("tip_speed_ratio", s.tip_speed_ratio)
          .end_object();
    } else {
      fmt::print("{:8.2f} {:10.3f} {:9.3f} {:10.1f} {:10.1f} {:7.4f} {:7.4f} {:6.2f}\n", speed,
                 s.rotor_speed * 30.0 / pi, s.pitch * 180.0 / pi, s.electrical_power / 1000.0, s.thrust / 1000.0,
                 s.power_coefficient, s.thrust_coefficient, s.tip_speed_ratio);
    }
  }
  if (json) fmt::print("{}\n", j.end_array().str());
  return 0;
}

/// `tdsim batch`: the study's cases on this machine, `jobs` at a time, and under mpirun on every
/// rank (rank 0 hands the cases out and writes the table). Exit code: the number of failed cases.
int run_batch(const std::string& file, const Common& c, const std::string& output, int jobs,
              const tdsim::batch::MpiSession& mpi, bool& completed) {
  if (jobs < 1) throw meshes::InputError(fmt::format("--jobs {}: expected at least 1 case at a time", jobs));
  auto study = tdsim::batch::load_study(file);
  // --set key=value for every case, --set model:key=value for the cases of that model.
  for (const auto& o : c.overrides) {
    const auto colon = o.find(':');
    const bool scoped = colon < o.find('=');
    const std::string model = scoped ? o.substr(0, colon) : "";
    bool used = false;
    for (auto& each : study.cases) {
      if (scoped && each.model_name != model) continue;
      each.overrides.push_back(scoped ? o.substr(colon + 1) : o);
      used = true;
    }
    if (!used) throw meshes::InputError(fmt::format("--set {}: the study has no model '{}'", o, model));
  }
  if (!output.empty()) study.output = std::filesystem::absolute(output);
  if (mpi.rank() > 0) {
    tdsim::batch::MpiWorker worker;
    tdsim::batch::serve_cases(study, jobs, worker);
    completed = true;
    return 0;
  }
  tdsim::batch::BatchOptions options;
  options.jobs = jobs;
  options.quiet = c.quiet;
  std::optional<tdsim::batch::MpiCoordinator> coordinator;
  if (mpi.size() > 1) {
    coordinator.emplace(mpi);
    options.exchange = &*coordinator;
    options.workers = fmt::format(" on each of {} MPI ranks", mpi.size());
  }
  const auto summary = tdsim::batch::run_batch(study, options);
  completed = true;
  fmt::print("{}: {} cases ({} failed, {} unchanged and not run again) in {:.1f} s -> {}\n", study.name, summary.cases,
             summary.failed, summary.reused, summary.wall_seconds, summary.table.string());
  return std::min(summary.failed, 100);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tdsim: time-domain simulation of a floating wind turbine with wave energy converters"};
  app.require_subcommand(1);
  Common common;
  const auto add_common = [&](CLI::App* sub) {
    sub->add_option("model", common.model, "model YAML file")->required();
    sub->add_option("--set", common.overrides, "override a model key: key=value (YAML value)");
    sub->add_flag("--json", common.json, "print a JSON summary");
    sub->add_flag("--quiet", common.quiet, "no progress or notes");
  };
  auto* run_cmd = app.add_subcommand("run", "time series and statistics");
  add_common(run_cmd);
  Checkpoints checkpoints;
  run_cmd->add_option("--checkpoint-every", checkpoints.every,
                      "s of simulated time between checkpoints (<output>.checkpoint; removed when the run ends)");
  run_cmd->add_flag("--resume", checkpoints.resume, "continue from the checkpoint an interrupted run left");
  auto* static_cmd = app.add_subcommand("static", "static equilibrium offsets of every DOF");
  add_common(static_cmd);
  bool no_solve = false;
  static_cmd->add_flag("--no-solve", no_solve, "report the mooring at the initial offsets, without solving");
  double wind = std::nan("");
  const char* wind_help =
      "steady wind at the hub, m/s: about the rotor's operating point there (its steady speed, pitch)";
  static_cmd->add_option("--wind", wind, wind_help);
  auto* decay_cmd = app.add_subcommand("decay", "free decay: natural period and damping ratio");
  add_common(decay_cmd);
  std::string dof;
  double offset = std::nan(""), duration = 0.0;
  bool all = false;
  decay_cmd->add_option("--dof", dof, "DOF name (surge … yaw, or a mode name)");
  decay_cmd->add_option("--offset", offset, "initial offset, m or deg (default 1)");
  decay_cmd->add_option("--duration", duration, "s (default: simulation.duration)");
  decay_cmd->add_flag("--all", all, "every DOF in turn");
  auto* eig_cmd = app.add_subcommand("eig", "linearised natural periods and mode shapes");
  add_common(eig_cmd);
  eig_cmd->add_option("--wind", wind, wind_help);
  auto* rao_cmd = app.add_subcommand("rao", "frequency-domain response of the linear model");
  add_common(rao_cmd);
  rao_cmd->get_option("model")->required(false);  // it may come among the periods (rao_periods)
  std::vector<std::string> period_words;
  rao_cmd->add_option("--periods", period_words, "wave periods, s: 6 10 15 20 or 6,10,15,20")
      ->required()
      ->delimiter(',');
  auto* powercurve_cmd =
      app.add_subcommand("powercurve", "fixed-base steady state of a turbine file under its controller's laws");
  std::string turbine_file, speeds_text = "4:25:1", controller = "baseline";
  powercurve_cmd->add_option("turbine", turbine_file, "turbine YAML file")->required();
  powercurve_cmd->add_option("--speeds", speeds_text, "wind speeds, m/s: start:stop:step or a,b,c (default 4:25:1)");
  powercurve_cmd->add_option("--controller", controller, "baseline (the file's) or oc3 (OC3-Hywind gains)");
  powercurve_cmd->add_flag("--json", common.json, "print a JSON list");
  auto* batch_cmd = app.add_subcommand("batch", "a study's runs (study YAML), in parallel and on MPI ranks");
  std::string study_file;
  int jobs = 1;
  batch_cmd->add_option("study", study_file, "study YAML file")->required();
  batch_cmd->add_option("--jobs", jobs, "cases at once on this machine (under mpirun: on each rank); default 1");
  std::string batch_output;
  batch_cmd->add_option(
      "--set", common.overrides,
      "override a key of every case's model: key=value (YAML value); model:key=value for one model's");
  batch_cmd->add_option("--output", batch_output, "directory of the cases' files and the table (default: the study's)");
  batch_cmd->add_flag("--quiet", common.quiet, "no progress lines");
  std::vector<double> periods;
  try {
    app.parse(argc, argv);
    if (*rao_cmd) periods = rao_periods(period_words, common.model);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (*batch_cmd) {
    const tdsim::batch::MpiSession mpi(&argc, &argv);
    bool completed = false;
    const int code =
        meshes::run_guarded("tdsim", [&] { return run_batch(study_file, common, batch_output, jobs, mpi, completed); });
    if (!completed && mpi.size() > 1) mpi.abort(code);  // the other ranks would wait for this one
    return code;
  }
  return meshes::run_guarded("tdsim", [&] {
    if (*run_cmd) return run(common, checkpoints);
    if (*static_cmd) return run_static(common, !no_solve, wind);
    if (*decay_cmd) return run_decay(common, dof, offset, duration, all);
    if (*eig_cmd) return run_eig(common, wind);
    if (*powercurve_cmd) return run_powercurve(turbine_file, speeds_text, controller, common.json);
    return run_rao(common, periods);
  });
}
