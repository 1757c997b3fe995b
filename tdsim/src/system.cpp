#include "tdsim/system.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>

#include "meshes/build.hpp"
#include "meshes/error.hpp"
#include "meshes/hydrostatics.hpp"
#include "tdsim/multibody.hpp"
#include "tdsim/structure/turbine_structure.hpp"
#include "tdsim/turbine/turbine.hpp"

namespace tdsim {

namespace {

constexpr double pi = std::numbers::pi;
/// Below this scaled λ_min (peak diagonals 1) the database's B is reported indefinite: 7 printed
/// digits leave ~1e-7, a real WAMIT run ~1e-5.
constexpr double kIndefiniteDamping = 1e-4;

/// F0 of a database without a sidecar: the buoyancy ρ g V at the centre of buoyancy, on the 6 rigid
/// DOFs about the reference point (HydroDyn's balance); V and the cob from the substructure's geometry.
Eigen::VectorXd rigid_static_buoyancy(const ModelConfig& c, const HydroDatabase& db, int n,
                                      std::vector<std::string>& notes) {
  double volume;
  Eigen::Vector3d cob;
  const WamitOutBody* body = db.out && db.out->bodies.size() == 1 ? &db.out->bodies[0] : nullptr;
  if (c.hydro.displaced_volume && c.hydro.cob) {
    volume = *c.hydro.displaced_volume;
    cob = *c.hydro.cob;
  } else if (body && body->volume && body->cob) {
    volume = c.hydro.displaced_volume.value_or(*body->volume);
    cob = c.hydro.cob.value_or(body_to_global(*body, *body->cob));
    notes.push_back(
        fmt::format("displaced volume {:.6g} m³ and centre of buoyancy ({:.4g}, {:.4g}, {:.4g}) m from "
                    "{}",
                    volume, cob.x(), cob.y(), cob.z(), db.out->path.filename().string()));
  } else {
    const auto built = meshes::build_mesh(c.substructure);
    const auto h = meshes::compute_hydrostatics(built.whole, c.substructure.reference_point);
    volume = c.hydro.displaced_volume.value_or(h.volume);
    cob = c.hydro.cob.value_or(h.cob);
    notes.push_back(
        fmt::format("displaced volume {:.6g} m³ and centre of buoyancy ({:.4g}, {:.4g}, {:.4g}) m from "
                    "the substructure's geometry",
                    volume, cob.x(), cob.y(), cob.z()));
  }
  const double w = c.substructure.water.density * c.substructure.water.gravity * volume;
  const Eigen::Vector3d arm = cob - c.substructure.reference_point;
  Eigen::VectorXd f0 = Eigen::VectorXd::Zero(n);
  f0[2] = w;
  f0[3] = w * arm.y();
  f0[4] = -w * arm.x();
  return f0;
}

/// Drops the rigid ↔ generalized blocks (coupling: neglect).
void decouple(Eigen::MatrixXd& m) {
  if (m.rows() <= 6) return;
  m.topRightCorner(6, m.cols() - 6).setZero();
  m.bottomLeftCorner(m.rows() - 6, 6).setZero();
}

/// Generalized WAMIT output without a sidecar (6 rigid modes, then NEWMDS generalized ones): `names`
/// says which DOF each mode 7… is; the modes are put in the DOF order. Without names a database of
/// more than 6 modes is refused — 12 modes may be two bodies as well as 6 generalized modes, and a
/// count that happens to match the DOFs proves nothing.
void name_generalized_modes(HydroDatabase& db, const std::vector<std::string>& names,
                            const std::vector<std::string>& dofs, const std::vector<bool>& rotation) {
  const int n = db.mode_count();
  if (names.empty()) {
    const bool bodies = db.out && db.out->bodies.size() > 1;
    throw meshes::InputError(fmt::format(
        "the database '{}' has {} modes and no sidecar to name them{}: for generalized modes (NEWMDS) name modes "
        "7…{} with hydro.modes (DOFs: {}); for several bodies use approach: multibody with hydro.bodies",
        db.prefix.string(), n,
        bodies ? fmt::format(" ({} lists {} bodies)", db.out->path.filename().string(), db.out->bodies.size()) : "", n,
        fmt::join(dofs.begin() + 6, dofs.end(), ", ")));
  }
  if (int(names.size()) != n - 6 || int(dofs.size()) != n) {
    throw meshes::InputError(fmt::format(
        "hydro.modes names {} modes; the database '{}' has {} beyond the 6 rigid ones "
        "and the substructure {} DOFs beyond them ({})",
        names.size(), db.prefix.string(), n - 6, dofs.size() - 6, fmt::join(dofs.begin() + 6, dofs.end(), ", ")));
  }
  Eigen::VectorXi order(n);  // DOF k is database mode order(k)
  for (int k = 0; k < 6; ++k) order(k) = k;
  for (int k = 6; k < n; ++k) {
    const auto it = std::find(names.begin(), names.end(), dofs[std::size_t(k)]);
    if (it == names.end() || std::find(it + 1, names.end(), *it) != names.end()) {
      throw meshes::InputError(fmt::format("hydro.modes [{}] must name each of the DOFs {} once",
                                           fmt::join(names, ", "), fmt::join(dofs.begin() + 6, dofs.end(), ", ")));
    }
    order(k) = 6 + int(it - names.begin());
  }
  if (db.ulen != 1.0) {  // WAMIT's scaling of a generalized mode depends on how its shape was defined
    throw meshes::InputError(
        fmt::format("the database '{}' has generalized modes and ULEN {:g}; tdsim reads "
                    "generalized modes from WAMIT output without a sidecar with ULEN = 1 only",
                    db.prefix.string(), db.ulen));
  }
  for (int k = 6; k < n; ++k) db.modes[std::size_t(k)] = {dofs[std::size_t(k)], rotation[std::size_t(k)]};
  db.reorder_coefficients(order);
}

}  // namespace

System::System(const ModelConfig& config)
    : config_(config),
      structure_(
          config.substructure, config.attachments, config.flexible_modes, config.gravity,
          config.turbine.definition ? turbine_superstructure(config.turbine, config.gravity) : Superstructure{}) {
  const int n = structure_.dof_count();
  // The waves first: a run whose wave samples would not fit is refused before the database is read,
  // the radiation fitted or anything sampled.
  const auto& sim = config.simulation;
  waves_ = std::make_unique<WaveField>(config.waves, sim.duration, sim.ramp, config.substructure.water.depth,
                                       config.substructure.water.gravity);
  waves_->require_memory(wave_samplings(config, n));
  if (std::abs(waves_->record_mean()) >= 1e-3) {  // a millimetre: below it, a record's round-off
    notes_.push_back(
        fmt::format("the elevation record's mean level, {:.4g} m, is removed (the hydrostatics are "
                    "about the still-water level)",
                    waves_->record_mean()));
  }
  if (config.base == Base::Floating) read_database();
  for (int k = 0; k < n; ++k) {
    if (!held(k)) free_dofs_.push_back(k);
  }
  for (const auto& e : config.initial.entries) {
    if (held(dof_index(e.row, e.where))) {
      throw meshes::InputError(fmt::format(
          "{}: the base is fixed (base: fixed): the platform's surge … yaw are held at 0, not offset", e.where));
    }
  }
  elevation_ = waves_->sample(
      1, [&](double omega, Eigen::Ref<Eigen::VectorXcd> out) { out[0] = waves_->elevation_transfer(omega, 0.0, 0.0); });
  const Eigen::VectorXd f0 = config.base == Base::Fixed ? Eigen::VectorXd::Zero(n)
                             : database_.static_buoyancy.size() == n
                                 ? database_.static_buoyancy
                                 : rigid_static_buoyancy(config, database_, n, notes_);
  components_ = build_components(config, structure_, database_, *waves_, f0, notes_);
  component_mass_ = Eigen::MatrixXd::Zero(n, n);
  for (const auto& c : components_) {
    c->add_mass(component_mass_);
    state_offsets_.push_back(state_count_);
    state_count_ += c->continuous_state_count();
    output_offsets_.push_back(static_cast<int>(channels_.size()));
    const auto declared = c->channels();
    channels_.insert(channels_.end(), declared.begin(), declared.end());
  }
  output_offsets_.push_back(static_cast<int>(channels_.size()));
  if (config.base == Base::Floating) note_table_range();
}

void System::read_database() {
  const int n = structure_.dof_count(), nh = structure_.hydro_dof_count();
  database_ = read_wamit(config_.hydro.database, config_.substructure.water, config_.hydro.ulen);
  notes_.insert(notes_.end(), database_.notes.begin(), database_.notes.end());
  if (!waves_->still()) {
    if (!database_.has_excitation()) {
      throw meshes::InputError(
          fmt::format("{}: the database '{}' has no exciting forces (no .3 file); waves need "
                      "them (static, eig, decay and still-water runs do not)",
                      config_.hydro.where, config_.hydro.database.string()));
    }
    database_.excitation_at(database_.omega(0), config_.waves.heading_deg);  // a heading outside it: refused now
  }
  try {
    if (config_.hydro.approach == Hydro::Approach::Multibody) {
      if (!config_.flexible_modes.names.empty()) {
        throw meshes::InputError(
            "structure.flexible_modes are a generalized database's modes 7…: they need approach: generalized");
      }
      if (!config_.hydro.bodies.empty())
        database_ = label_wamit_bodies(database_, config_.substructure, config_.hydro.bodies);
      database_ = reduce_multibody(database_, config_.substructure, structure_.modes());
    } else if (!database_.has_sidecar && database_.mode_count() > 6) {
      std::vector<bool> rotation;
      for (int k = 0; k < nh; ++k) rotation.push_back(dof_is_rotation(k));
      const std::vector<std::string> hydro_names(dof_names().begin(), dof_names().begin() + nh);
      name_generalized_modes(database_, config_.hydro.modes, hydro_names, rotation);
    } else if (!config_.hydro.modes.empty()) {
      throw meshes::InputError(fmt::format(
          "hydro.modes names the modes of WAMIT output without a sidecar; the database "
          "'{}' has {}",
          config_.hydro.database.string(), database_.has_sidecar ? "a sidecar naming them" : "only 6 rigid modes"));
    }
  } catch (const meshes::InputError& e) {
    throw meshes::InputError(fmt::format("{}: {}", config_.hydro.where, e.what()));
  }
  const double depth = config_.substructure.water.depth;
  if (database_.has_sidecar && database_.depth != depth && !(std::isinf(depth) && std::isinf(database_.depth))) {
    throw meshes::InputError(
        fmt::format("{}: the database '{}' was computed for a water depth of {} m but the "
                    "substructure's water is {} m deep",
                    config_.hydro.where, config_.hydro.database.string(), database_.depth, depth));
  }
  if (database_.has_sidecar) {
    for (int k = 0; k < std::min(nh, database_.mode_count()); ++k) {
      const bool rotation = dof_is_rotation(k);
      if (database_.modes[k].name != dof_names()[k] || database_.modes[k].rotation != rotation) {
        throw meshes::InputError(fmt::format(
            "{}: mode {} of the database '{}' is '{}' ({}) but DOF {} of the substructure is '{}' ({}); use the "
            "database bemgen wrote for this substructure",
            config_.hydro.where, k + 1, config_.hydro.database.string(), database_.modes[k].name,
            database_.modes[k].rotation ? "rotation" : "translation", k + 1, dof_names()[k],
            rotation ? "rotation" : "translation"));
      }
    }
  }
  if (database_.mode_count() != nh) {
    throw meshes::InputError(fmt::format(
        "{}: the database '{}' has {} modes but the substructure has {} DOFs ({}); use the database bemgen wrote "
        "for this substructure",
        config_.hydro.where, config_.hydro.database.string(), database_.mode_count(), nh,
        fmt::join(dof_names().begin(), dof_names().begin() + nh, ", ")));
  }
  if (!config_.hydro.coupling) {
    for (auto& a : database_.added_mass) decouple(a);
    for (auto& b : database_.damping) decouple(b);
    decouple(database_.added_mass_infinite);
    if (database_.added_mass_zero) decouple(*database_.added_mass_zero);
    decouple(database_.hydrostatic_stiffness);
  }
  if (n > nh) {  // the turbine's DOFs: out of the water
    std::vector<HydroModeInfo> dry;
    for (int k = nh; k < n; ++k) dry.push_back({dof_names()[std::size_t(k)], dof_is_rotation(k)});
    database_.append_dry_modes(dry);
  }
  if (const auto definiteness = database_.damping_definiteness(); definiteness.lowest < -kIndefiniteDamping) {
    notes_.push_back(fmt::format(
        "the database's B(ω) is not positive semidefinite: scaled λ_min {:.2g} at ω = {:.3g} rad/s, mostly {} — {}; "
        "the state-space fit is corrected to be dissipative, the convolution and constant routes use B as it is",
        definiteness.lowest, definiteness.omega, dof_names()[std::size_t(definiteness.dof)],
        database_.has_sidecar ? "irregular frequencies? (bemgen's irregular_frequencies: lid removes them)"
                              : "irregular frequencies or a coarse mesh in the program that wrote it?"));
  }
}

void System::note_table_range() {
  // Outside the table A, B and X are extrapolations (held, to A(0) and B(0) = 0, a tail, zero): say
  // when the model's slowest mode or the sea's energy lies there.
  const double first = database_.omega(0), last = database_.omega(database_.omega.size() - 1);
  const LinearModel m = linearize(first);
  const Eigen::EigenSolver<Eigen::MatrixXd> modes(m.mass.partialPivLu().solve(m.stiffness), true);
  double slowest = std::numeric_limits<double>::infinity();
  int dof = 0;
  // A mode without restoring stiffness (a free generator's azimuth) is no oscillation: as eig, below
  // 1e-8 of the largest eigenvalue.
  const double largest = modes.eigenvalues().real().cwiseAbs().maxCoeff();
  for (Eigen::Index k = 0; k < modes.eigenvalues().size(); ++k) {
    const double lambda = modes.eigenvalues()(k).real();
    if (lambda <= 1e-8 * largest || std::sqrt(lambda) >= slowest) continue;
    slowest = std::sqrt(lambda);
    modes.eigenvectors().col(k).cwiseAbs().maxCoeff(&dof);
  }
  if (slowest < first) {
    notes_.push_back(fmt::format(
        "the database's frequencies start at {:.3g} rad/s (T = {:.3g} s), above the model's slowest natural "
        "frequency {:.3g} rad/s (T = {:.3g} s, mostly {}): A, B and X there are extrapolations",
        first, 2.0 * pi / first, slowest, 2.0 * pi / slowest, dof_names()[std::size_t(dof)]));
  }
  double total = 0.0, below = 0.0, above = 0.0;
  const auto& a = waves_->amplitudes();
  for (std::size_t k = 1; k < a.size(); ++k) {
    const double w = static_cast<double>(k) * waves_->delta_omega(), energy = std::norm(a[k]);
    total += energy;
    if (w < first) below += energy;
    if (w > last) above += energy;
  }
  if (total > 0.0 && below + above > 0.01 * total) {
    notes_.push_back(
        fmt::format("{:.3g} % of the sea's variance lies below and {:.3g} % above the database's "
                    "{:.3g} … {:.3g} rad/s, where X is held and zero",
                    100.0 * below / total, 100.0 * above / total, first, last));
  }
}

System::~System() = default;

State System::initial_state() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(dof_count());
  for (const auto& e : config_.initial.entries) q[dof_index(e.row, e.where)] = e.value;
  return initial_state(q);
}

State System::initial_state(const Eigen::VectorXd& offsets) const {
  State s;
  s.q = offsets;
  s.v = Eigen::VectorXd::Zero(dof_count());
  for (const auto& component : components_) component->initial_rates(s.v);
  s.x = Eigen::VectorXd::Zero(state_count_);
  const Context c(s.t, s.q, s.v, structure_);
  for (const auto& component : components_) s.discrete.push_back(component->initial_discrete_state(c));
  s.updates.assign(components_.size(), 0);
  return s;
}

void System::rates(const State& s, Eigen::VectorXd& acceleration, Eigen::VectorXd& state_rates) const {
  RatesWorkspace workspace;
  rates(s, s.discrete, acceleration, state_rates, workspace);
}

void System::rates(const ContinuousState& s, const std::vector<std::any>& discrete, Eigen::VectorXd& acceleration,
                   Eigen::VectorXd& state_rates, RatesWorkspace& w) const {
  prescribed_inputs(discrete, w.prescribed);
  structure_.dynamics(s.q, s.v, w.mass, w.force, w.jacobian, w.prescribed, &w.frames);
  w.mass += component_mass_;
  const Context c(s.t, s.q, s.v, structure_, nullptr, &w.frames);
  Loads loads(w.force, c);
  state_rates.resize(state_count_);
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const int offset = state_offsets_[k], count = components_[k]->continuous_state_count();
    components_[k]->add_loads(c, s.x.segment(offset, count), discrete[k], loads, state_rates.segment(offset, count),
                              w.buffer);
  }
  if (free_dofs_.size() == std::size_t(dof_count())) {
    w.factor.compute(w.mass);
    acceleration = w.force;
    w.factor.solveInPlace(acceleration);
  } else {
    // Some DOFs held (a fixed base): M_ff q̈_f = Q_f, q̈ = 0 on the held ones.
    w.free_mass = w.mass(free_dofs_, free_dofs_);
    w.free_force = w.force(free_dofs_);
    w.factor.compute(w.free_mass);
    w.factor.solveInPlace(w.free_force);
    acceleration.setZero(dof_count());
    acceleration(free_dofs_) = w.free_force;
  }
  if (!acceleration.allFinite() || !state_rates.allFinite())
    throw meshes::Error(
        fmt::format("the rates are not finite at t = {:.6g} s: {}", s.t, non_finite_source(s, discrete)));
}

std::string System::non_finite_source(const ContinuousState& s, const std::vector<std::any>& discrete) const {
  const auto& names = dof_names();
  for (Eigen::Index k = 0; k < s.q.size(); ++k) {
    if (!std::isfinite(s.q[k]) || !std::isfinite(s.v[k]))
      return fmt::format("{} is not finite: the step is unstable (reduce simulation.dt)", names[std::size_t(k)]);
  }
  for (std::size_t k = 0; k < components_.size(); ++k) {
    if (!s.x.segment(state_offsets_[k], components_[k]->continuous_state_count()).allFinite())
      return fmt::format("the {}'s own states are not finite: the step is unstable (reduce simulation.dt)",
                         components_[k]->name());
  }
  // Each component alone, on a zero force: the first whose loads or own rates are not finite.
  Eigen::MatrixXd mass;
  Eigen::VectorXd force, prescribed;
  Jacobian jacobian;
  CarriedFrames frames;
  prescribed_inputs(discrete, prescribed);
  structure_.dynamics(s.q, s.v, mass, force, jacobian, prescribed, &frames);
  for (Eigen::Index k = 0; k < force.size(); ++k) {
    if (!std::isfinite(force[k]) || !mass.row(k).allFinite())
      return fmt::format("the structure's inertia is not finite on {}", names[std::size_t(k)]);
  }
  const Context c(s.t, s.q, s.v, structure_, nullptr, &frames);
  std::vector<double> scratch;
  for (std::size_t k = 0; k < components_.size(); ++k) {
    Eigen::VectorXd alone = Eigen::VectorXd::Zero(dof_count());
    Eigen::VectorXd own = Eigen::VectorXd::Zero(state_count_);
    Loads loads(alone, c);
    const int offset = state_offsets_[k], count = components_[k]->continuous_state_count();
    components_[k]->add_loads(c, s.x.segment(offset, count), discrete[k], loads, own.segment(offset, count), scratch);
    for (Eigen::Index d = 0; d < alone.size(); ++d) {
      if (!std::isfinite(alone[d]))
        return fmt::format("the {} gave a load on {} that is not finite", components_[k]->name(),
                           names[std::size_t(d)]);
    }
    if (!own.allFinite())
      return fmt::format("the {} gave rates of its own states that are not finite", components_[k]->name());
  }
  return "the mass matrix cannot be solved (not positive definite)";
}

void System::prescribed_inputs(const std::vector<std::any>& discrete, Eigen::VectorXd& u) const {
  u.setZero(structure_.prescribed_count());
  if (u.size() == 0) return;
  for (std::size_t k = 0; k < components_.size(); ++k) components_[k]->prescribed_inputs(discrete[k], u);
}

void System::save_state(const State& s, CheckpointWriter& out) const {
  out(s.t, s.q, s.v, s.x, s.updates);
  for (std::size_t k = 0; k < components_.size(); ++k) components_[k]->save_discrete(s.discrete[k], out);
}

State System::load_state(CheckpointReader& in) const {
  State s = initial_state();
  const auto shape = std::make_tuple(s.q.size(), s.x.size(), s.updates.size());
  in(s.t, s.q, s.v, s.x, s.updates);
  if (std::make_tuple(s.q.size(), s.x.size(), s.updates.size()) != shape || s.v.size() != s.q.size()) in.corrupt();
  for (std::size_t k = 0; k < components_.size(); ++k) components_[k]->load_discrete(in, s.discrete[k]);
  return s;
}

void System::update(State& s) const {
  const Context c(s.t, s.q, s.v, structure_);
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const double period = components_[k]->sample_period();
    // Sample n of a periodic component is due at n T (sample 0 is its initial state).
    if (period > 0.0 && s.t < double(s.updates[k] + 1) * period - 1e-9 * period) continue;
    components_[k]->update(c, s.discrete[k]);
    ++s.updates[k];
  }
}

void System::component_outputs(const State& s, Eigen::VectorXd& values, const Eigen::VectorXd* acceleration) const {
  values.resize(static_cast<Eigen::Index>(channels_.size()));
  const Context c(s.t, s.q, s.v, structure_, acceleration);
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const int offset = state_offsets_[k], count = components_[k]->continuous_state_count();
    const int outputs = output_offsets_[k + 1] - output_offsets_[k];
    components_[k]->outputs(c, s.x.segment(offset, count), s.discrete[k], values.segment(output_offsets_[k], outputs));
  }
}

std::vector<std::vector<Eigen::Vector3d>> System::shapes(const State& s) const {
  const Context c(s.t, s.q, s.v, structure_);
  std::vector<std::vector<Eigen::Vector3d>> out;
  for (std::size_t k = 0; k < components_.size(); ++k) {
    for (auto& line : components_[k]->shapes(c, s.discrete[k])) out.push_back(std::move(line));
  }
  return out;
}

LinearModel System::linearize(double omega, const Eigen::VectorXd& about) const {
  const int n = dof_count();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  LinearModel m;
  m.operating_point = about.size() == n ? about : zero;
  m.mass = structure_.mass_matrix(zero);
  m.damping = structure_.modal_damping();
  m.stiffness = structure_.gravity_stiffness(zero) + structure_.modal_stiffness();
  m.excitation = Eigen::VectorXcd::Zero(n);
  for (const auto& c : components_) c->add_linear(omega, m);
  return m;
}

namespace {

/// The wave's representative frequency (rad/s) — a regular wave's own, a sea's peak, a record's
/// strongest bin — and amplitude (m): twice the elevation's standard deviation (Hs/2; √2 a if regular).
std::pair<double, double> representative_wave(const WaveField& waves) {
  const auto& a = waves.amplitudes();
  double variance = 0.0, strongest = 0.0, omega = 0.0;
  for (std::size_t k = 1; k < a.size(); ++k) {
    variance += 0.5 * std::norm(a[k]);
    if (std::abs(a[k]) > strongest) strongest = std::abs(a[k]), omega = static_cast<double>(k) * waves.delta_omega();
  }
  return {omega, 2.0 * std::sqrt(variance)};
}

}  // namespace

double System::fastest_rate() const {
  // Undamped modes of (M(0) + A_c, C), the damping rates, and the components' own rates.
  const auto largest_modulus = [](const Eigen::MatrixXd& m) {
    if (m.size() == 0 || !m.allFinite()) return 0.0;
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(m, false);
    return solver.info() == Eigen::Success ? solver.eigenvalues().cwiseAbs().maxCoeff() : 0.0;
  };
  const int n = dof_count();
  LinearModel m = linearize(database_.omega.size() ? database_.omega[database_.omega.size() - 1] : 1.0);
  m.mass = structure_.mass_matrix(Eigen::VectorXd::Zero(n)) + component_mass_;
  const auto on_free = [&](const Eigen::MatrixXd& a) { return Eigen::MatrixXd(a(free_dofs_, free_dofs_)); };
  const auto lu = on_free(m.mass).partialPivLu();

  // The nonlinear laws' tangent damping at a representative velocity: each DOF's linear response to
  // the representative wave plus its initial offset swinging at its own undamped rate (without the
  // nonlinear damping, so on the large side). A force limit only lowers the tangent.
  Eigen::VectorXd speed = Eigen::VectorXd::Zero(n);
  const auto [wave_omega, wave_amplitude] = representative_wave(*waves_);
  if (wave_amplitude > 0.0 && wave_omega > 0.0) {
    const LinearModel w = linearize(wave_omega);
    const Eigen::MatrixXcd impedance = (-wave_omega * wave_omega * w.mass + w.stiffness).cast<std::complex<double>>() +
                                       std::complex<double>(0.0, wave_omega) * w.damping.cast<std::complex<double>>();
    speed = wave_omega * wave_amplitude * impedance.partialPivLu().solve(w.excitation).cwiseAbs();
  }
  for (const auto& e : config_.initial.entries) {
    const int k = dof_index(e.row, e.where);
    speed[k] += std::abs(e.value) * std::sqrt(std::max(m.stiffness(k, k), 0.0) / m.mass(k, k));
  }
  Eigen::MatrixXd tangent = m.damping;
  const TangentContext context{speed, wave_omega, wave_amplitude, structure_};
  for (const auto& c : components_) c->add_tangent_damping(context, tangent);
  double fastest = std::sqrt(largest_modulus(lu.solve(on_free(m.stiffness))));
  fastest = std::max(fastest, largest_modulus(lu.solve(on_free(tangent))));
  for (const auto& c : components_) fastest = std::max(fastest, c->own_fastest_rate());
  return fastest;
}

}  // namespace tdsim
