#include "tdsim/mooring/lumped_mooring.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "meshes/error.hpp"

namespace tdsim {

namespace {

/// Of the explicit method's stability limit, the share the lines' step uses: the drag and the
/// mixing of axial, transverse and seabed motions make the real eigenvalues somewhat larger than
/// the single-mode estimates.
constexpr double kStabilityMargin = 0.8;

}  // namespace

/// The lines' equations of motion, y = Lines::state, over one tdsim step: the vessel points on the
/// cubic Hermite between their positions and velocities at t0 and t1 (held at t0 when t1 = t0).
class LumpedMooring::LineOde final : public Ode {
 public:
  LineOde(const LumpedMooring& owner, double drag_scale, bool waves)
      : m_(owner), drag_scale_(drag_scale), waves_(waves && !owner.kinematics_.values.empty()) {
    if (waves_) kinematics_.resize(static_cast<std::size_t>(owner.kinematics_.count));
    std::size_t most = 0;
    for (const auto& l : owner.lines_) most = std::max(most, static_cast<std::size_t>(l.segments + 1));
    r_.resize(most);
    v_.resize(most);
    axial_.resize(most);
    direction_.resize(most);
    point_force_.resize(owner.system_.points.size());
    point_mass_.resize(owner.system_.points.size());
  }

  void path(double t0, double t1, const std::vector<Eigen::Vector3d>& p0, const std::vector<Eigen::Vector3d>& v0,
            const std::vector<Eigen::Vector3d>& p1, const std::vector<Eigen::Vector3d>& v1) {
    t0_ = t0;
    t1_ = t1;
    p0_ = p0;
    v0_ = v0;
    p1_ = p1;
    v1_ = v1;
  }

  void rates(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) override { evaluate(t, y, &dydt); }

  /// The net forces on every line's end nodes at `to` and at `from` (N) from the state y at t.
  void end_forces(double t, const Eigen::VectorXd& y, std::vector<Eigen::Vector3d>& to,
                  std::vector<Eigen::Vector3d>& from) {
    to_ = &to;
    from_ = &from;
    to.assign(m_.lines_.size(), Eigen::Vector3d::Zero());
    from.assign(m_.lines_.size(), Eigen::Vector3d::Zero());
    evaluate(t, y, nullptr);
    to_ = from_ = nullptr;
  }

 private:
  /// Position and velocity of vessel point j at t.
  void vessel(int j, double t, Eigen::Vector3d& r, Eigen::Vector3d& v) const {
    const auto k = static_cast<std::size_t>(j);
    const double h = t1_ - t0_;
    if (!(h > 0.0)) {
      r = p0_[k];
      v = v0_[k];
      return;
    }
    const double s = std::clamp((t - t0_) / h, 0.0, 1.0), s2 = s * s, s3 = s2 * s;
    r = (2 * s3 - 3 * s2 + 1) * p0_[k] + (s3 - 2 * s2 + s) * h * v0_[k] + (-2 * s3 + 3 * s2) * p1_[k] +
        (s3 - s2) * h * v1_[k];
    v = ((6 * s2 - 6 * s) * p0_[k] + (-6 * s2 + 6 * s) * p1_[k]) / h + (3 * s2 - 4 * s + 1) * v0_[k] +
        (3 * s2 - 2 * s) * v1_[k];
  }

  /// An end node's position and velocity from its point.
  void end(int point, double t, const Eigen::VectorXd& y, Eigen::Vector3d& r, Eigen::Vector3d& v) const {
    const auto& p = m_.system_.points[static_cast<std::size_t>(point)];
    const int slot = m_.connect_slot_[static_cast<std::size_t>(point)];
    if (p.kind == MooringPoint::Kind::Vessel) {
      vessel(m_.vessel_index_[static_cast<std::size_t>(point)], t, r, v);
    } else if (slot >= 0) {
      r = y.segment<3>(3 * slot);
      v = y.segment<3>(3 * (m_.slots_ + slot));
    } else {
      r = p.position;
      v.setZero();
    }
  }

  /// The loads on a node other than the segments' (weight, buoyancy, drag, fluid inertia, seabed),
  /// and its mass matrix α I + β q qᵀ.
  Eigen::Vector3d node_load(const Line& l, double length, const Eigen::Vector3d& r, const Eigen::Vector3d& v,
                            const Eigen::Vector3d& q, int sample, double& alpha, double& beta) const {
    const double rho = m_.water_.density;
    const double volume = l.area * length;
    Eigen::Vector3d f(0.0, 0.0, -l.weight_per_length * length);
    Eigen::Vector3d relative = -v;
    if (waves_) {
      const double* u = kinematics_.data() + 6 * sample;
      relative += Eigen::Vector3d(u[0], u[1], u[2]);
      const Eigen::Vector3d a(u[3], u[4], u[5]);
      const Eigen::Vector3d a_q = a.dot(q) * q;
      f += rho * volume * ((1.0 + l.can) * (a - a_q) + (1.0 + l.cat) * a_q);
    }
    const Eigen::Vector3d v_q = relative.dot(q) * q, v_p = relative - v_q;
    f += drag_scale_ * 0.5 * rho * length *
         (l.cdn * l.diameter * v_p.norm() * v_p + l.cdt * std::numbers::pi * l.diameter * v_q.norm() * v_q);
    const double bed = -m_.water_.depth, penetration = bed - r.z();
    if (penetration > 0.0) {
      const auto& o = m_.system_.lumped;
      const double contact = l.diameter * length;
      const double normal = std::max(0.0, (o.seabed_stiffness * penetration - o.seabed_damping * v.z()) * contact);
      f.z() += normal;
      // Friction as saturated damping: the contact's damping slope (so no stiffer than the normal
      // contact), capped at the Coulomb force μ·N.
      const Eigen::Vector2d slide = v.head<2>();
      const double speed = slide.norm();
      if (speed > 0.0 && l.friction > 0.0) {
        const double force = std::min(o.seabed_damping * contact * speed, l.friction * normal);
        f.head<2>() -= force / speed * slide;
      }
    }
    alpha = l.mass_per_length * length + rho * volume * l.can;
    beta = rho * volume * (l.cat - l.can);
    return f;
  }

  void evaluate(double t, const Eigen::VectorXd& y, Eigen::VectorXd* dydt) {
    const int slots = m_.slots_;
    if (dydt) {
      dydt->resize(y.size());
      dydt->head(3 * slots) = y.tail(3 * slots);
    }
    if (waves_) m_.kinematics_.at(t, kinematics_.data());
    for (std::size_t i = 0; i < point_force_.size(); ++i) {
      const auto& p = m_.system_.points[i];
      if (m_.connect_slot_[i] < 0) continue;
      const double rho = m_.water_.density;
      point_mass_[i] = (p.mass + rho * p.ca_volume) * Eigen::Matrix3d::Identity();
      point_force_[i] = Eigen::Vector3d(0.0, 0.0, m_.water_.gravity * (rho * p.volume - p.mass));
      const int slot = m_.connect_slot_[i];
      Eigen::Vector3d relative = -y.segment<3>(3 * (slots + slot));
      if (waves_) {
        const double* u = kinematics_.data() + 6 * m_.connect_sample_[i];
        relative += Eigen::Vector3d(u[0], u[1], u[2]);
        point_force_[i] += rho * (p.volume + p.ca_volume) * Eigen::Vector3d(u[3], u[4], u[5]);
      }
      point_force_[i] += drag_scale_ * 0.5 * rho * p.cd_area * relative.norm() * relative;
    }
    for (std::size_t k = 0; k < m_.lines_.size(); ++k) {
      const Line& l = m_.lines_[k];
      const int n = l.segments;
      end(l.from, t, y, r_[0], v_[0]);
      end(l.to, t, y, r_[static_cast<std::size_t>(n)], v_[static_cast<std::size_t>(n)]);
      for (int i = 1; i < n; ++i) {
        const int slot = l.first_slot + i - 1;
        r_[static_cast<std::size_t>(i)] = y.segment<3>(3 * slot);
        v_[static_cast<std::size_t>(i)] = y.segment<3>(3 * (slots + slot));
      }
      // Segment j from node j to j + 1: tension (none in compression) and internal damping along it.
      for (int j = 0; j < n; ++j) {
        const auto a = static_cast<std::size_t>(j), b = a + 1;
        const Eigen::Vector3d d = r_[b] - r_[a];
        const double length = d.norm();
        direction_[a] = d / length;
        const double strain = length / l.segment_length - 1.0;
        const double rate = direction_[a].dot(v_[b] - v_[a]) / l.segment_length;
        axial_[a] = (l.ea * std::max(strain, 0.0) + l.damping * rate) * direction_[a];
      }
      for (int i = 0; i <= n; ++i) {
        const auto u = static_cast<std::size_t>(i);
        const bool interior = i > 0 && i < n;
        const int point = i == 0 ? l.from : l.to;
        const int slot = interior ? -1 : m_.connect_slot_[static_cast<std::size_t>(point)];
        const bool wanted = interior || slot >= 0 || (i == 0 && from_) || (i == n && to_);
        if (!wanted) continue;
        Eigen::Vector3d q;
        if (interior) {
          q = (r_[u + 1] - r_[u - 1]).normalized();
        } else {
          q = direction_[i == 0 ? 0 : u - 1];
        }
        double alpha, beta;
        const double length = interior ? l.segment_length : 0.5 * l.segment_length;
        Eigen::Vector3d f = node_load(l, length, r_[u], v_[u], q, m_.node_offset_[k] + i, alpha, beta);
        if (i < n) f += axial_[u];
        if (i > 0) f -= axial_[u - 1];
        if (interior) {
          if (dydt) {
            const Eigen::Vector3d acceleration = (f - beta / (alpha + beta) * q.dot(f) * q) / alpha;
            dydt->segment<3>(3 * (slots + l.first_slot + i - 1)) = acceleration;
          }
          continue;
        }
        if (slot >= 0) {
          const auto p = static_cast<std::size_t>(point);
          point_force_[p] += f;
          point_mass_[p] += alpha * Eigen::Matrix3d::Identity() + beta * q * q.transpose();
        }
        if (i == 0 && from_) (*from_)[k] = f;
        if (i == n && to_) (*to_)[k] = f;
      }
    }
    if (!dydt) return;
    for (std::size_t i = 0; i < point_force_.size(); ++i) {
      const int slot = m_.connect_slot_[i];
      if (slot >= 0) dydt->segment<3>(3 * (slots + slot)) = point_mass_[i].inverse() * point_force_[i];
    }
  }

  const LumpedMooring& m_;
  double drag_scale_;
  bool waves_;
  std::vector<double> kinematics_;
  double t0_ = 0.0, t1_ = 0.0;
  std::vector<Eigen::Vector3d> p0_, v0_, p1_, v1_;
  std::vector<Eigen::Vector3d> r_, v_, axial_, direction_;
  std::vector<Eigen::Vector3d> point_force_;
  std::vector<Eigen::Matrix3d> point_mass_;
  std::vector<Eigen::Vector3d>* to_ = nullptr;
  std::vector<Eigen::Vector3d>* from_ = nullptr;
};

int LumpedMooring::wave_sampling_count(const MooringSystem& system) {
  int points = 0;
  for (const auto& l : system.lines) points += l.segments + 1;
  for (const auto& p : system.points) points += p.kind == MooringPoint::Kind::Connect ? 1 : 0;
  return 6 * points;
}

LumpedMooring::LumpedMooring(const Structure& structure, const MooringSystem& system, const meshes::Water& water,
                             const WaveField& waves, const Eigen::VectorXd& initial, std::vector<std::string>& notes)
    : structure_(structure),
      system_(system),
      water_(water),
      catenary_(structure, system, water),
      initial_(initial),
      bias_(Eigen::VectorXd::Zero(structure.dof_count())) {
  const double rho = water.density, g = water.gravity;
  int slots = 0, vessels = 0, sampled = 0;
  for (const auto& l : system.lines) {
    const auto& t = system.types[static_cast<std::size_t>(l.type)];
    Line line{};
    line.name = l.name;
    line.from = l.from;
    line.to = l.to;
    line.segments = l.segments;
    line.segment_length = l.length / l.segments;
    line.ea = t.ea;
    // A negative input is a fraction of the critical damping of the segments' highest axial mode
    // (README §3.2): BA = ζ l₀ √(EA μ).
    line.damping = t.internal_damping >= 0.0
                       ? t.internal_damping
                       : -t.internal_damping * line.segment_length * std::sqrt(t.ea * t.mass_per_length);
    line.diameter = t.diameter;
    line.area = std::numbers::pi * t.diameter * t.diameter / 4.0;
    line.mass_per_length = t.mass_per_length;
    line.weight_per_length = g * (t.mass_per_length - rho * line.area);
    line.cdn = t.cdn;
    line.cdt = t.cdt;
    line.can = t.can;
    line.cat = t.cat;
    line.friction = t.seabed_friction;
    line.first_slot = slots;
    slots += l.segments - 1;
    node_offset_.push_back(sampled);
    sampled += l.segments + 1;
    lines_.push_back(line);
  }
  for (const auto& t : system.types) {
    const bool used = std::any_of(system.lines.begin(), system.lines.end(),
                                  [&](const MooringLine& l) { return &system.types[std::size_t(l.type)] == &t; });
    if (used && t.cdn == 0.0 && t.cdt == 0.0) {
      notes.push_back(
          fmt::format("{}: line type '{}' has no drag coefficients (cdn, cdt): its lumped-mass lines have "
                      "no hydrodynamic damping",
                      t.where.empty() ? system.source : t.where, t.name));
    }
  }
  for (const auto& p : system.points) {
    const bool connect = p.kind == MooringPoint::Kind::Connect;
    connect_slot_.push_back(connect ? slots++ : -1);
    connect_sample_.push_back(connect ? sampled++ : -1);
    vessel_index_.push_back(p.kind == MooringPoint::Kind::Vessel ? vessels++ : -1);
  }
  slots_ = slots;

  // The stiffest rate of the lines (rad/s or 1/s), mode by mode: the segments' highest axial mode
  // (node mass μ l₀ against 4EA/l₀ and 4BA/l₀), the seabed's spring-damper per unit length, and a
  // connect point against the axial stiffness of its segments.
  const auto fastest = [](double mass, double damping, double stiffness) {
    const double omega = std::sqrt(stiffness / mass), zeta = damping / (2.0 * std::sqrt(stiffness * mass));
    return zeta > 1.0 ? omega * (zeta + std::sqrt(zeta * zeta - 1.0)) : omega;
  };
  double rate = 0.0;
  std::vector<double> point_stiffness(system.points.size(), 0.0), point_mass(system.points.size(), 0.0);
  for (const auto& l : lines_) {
    const double l0 = l.segment_length;
    rate =
        std::max(rate, fastest((l.mass_per_length + rho * l.area * l.cat) * l0, 4.0 * l.damping / l0, 4.0 * l.ea / l0));
    const double normal_mass = l.mass_per_length + rho * l.area * l.can;
    if (system.lumped.seabed_stiffness > 0.0) {
      rate = std::max(rate, fastest(normal_mass, system.lumped.seabed_damping * l.diameter,
                                    system.lumped.seabed_stiffness * l.diameter));
    } else {
      rate = std::max(rate, system.lumped.seabed_damping * l.diameter / normal_mass);
    }
    for (const int p : {l.from, l.to}) {
      point_stiffness[std::size_t(p)] += l.ea / l0;
      point_mass[std::size_t(p)] += 0.5 * normal_mass * l0;
    }
  }
  for (std::size_t i = 0; i < system.points.size(); ++i) {
    const auto& p = system.points[i];
    if (connect_slot_[i] < 0) continue;
    rate = std::max(rate, 2.0 * std::sqrt(point_stiffness[i] / (point_mass[i] + p.mass + rho * p.ca_volume)));
  }
  const double limit = make_integrator("rk4", system.source)->stability_limit();
  const double bound = kStabilityMargin * limit / rate;
  step_ = system.lumped.dt > 0.0 ? std::min(system.lumped.dt, bound) : bound;

  // The undisturbed velocity and acceleration at every node's quasi-static position at rest.
  const Lines rest = quasi_static_lines(Eigen::VectorXd::Zero(structure.dof_count()));
  if (!waves.still() && system.lumped.wave_kinematics) {
    std::vector<Eigen::Vector3d> where;
    for (std::size_t k = 0; k < lines_.size(); ++k) {
      const auto shape = nodes(rest, k);
      where.insert(where.end(), shape.begin(), shape.end());
    }
    for (std::size_t i = 0; i < system.points.size(); ++i) {
      if (connect_slot_[i] >= 0) where.push_back(rest.state.segment<3>(3 * connect_slot_[i]));
    }
    kinematics_ = waves.sample(6 * static_cast<int>(where.size()), [&](double omega, Eigen::Ref<Eigen::VectorXcd> out) {
      const std::complex<double> derivative(0.0, omega);
      for (std::size_t i = 0; i < where.size(); ++i) {
        const Eigen::Vector3d point(where[i].x(), where[i].y(), std::min(where[i].z(), 0.0));
        const Eigen::Vector3cd u = waves.velocity_transfer(omega, point);
        out.segment<3>(6 * Eigen::Index(i)) = u;
        out.segment<3>(6 * Eigen::Index(i) + 3) = derivative * u;
      }
    });
  }

  settled_ = quasi_static_lines(initial);
  const double seconds = settle(settled_, initial);
  // What the settled lines' force differs from the catenary's by (discretisation, seabed penetration)
  // is left out, so that at rest the platform sees the catenary's equilibrium.
  bias_ = settled_.excess;
  settled_.excess.setZero();
  if (seconds < 0.0) {
    notes.push_back(
        fmt::format("{}: the lumped-mass lines did not settle within {} s (settle_duration): their fairlead "
                    "tensions still changed by more than {} between checks",
                    system.source, system.lumped.settle_duration, system.lumped.settle_threshold));
  } else {
    notes.push_back(
        fmt::format("lumped-mass lines: own step {:.3g} s, settled in {:.4g} s; their force at rest differs "
                    "from the catenary's by {:.3g} N (left out: at rest the platform sees the catenary's)",
                    step_, seconds, bias_.head(std::min<Eigen::Index>(3, bias_.size())).norm()));
  }
}

LumpedMooring::~LumpedMooring() = default;

LumpedMooring::Lines LumpedMooring::quasi_static_lines(const Eigen::VectorXd& q) const {
  Lines out;
  out.state = Eigen::VectorXd::Zero(6 * slots_);
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    const auto& l = lines_[k];
    const auto shape = catenary_.report(q, l.segments)[k].shape;
    for (int i = 1; i < l.segments; ++i) out.state.segment<3>(3 * (l.first_slot + i - 1)) = shape[std::size_t(i)];
    for (const auto& [point, at] : {std::pair{l.from, shape.front()}, std::pair{l.to, shape.back()}}) {
      const int slot = connect_slot_[std::size_t(point)];
      if (slot >= 0) out.state.segment<3>(3 * slot) = at;
    }
  }
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(q.size());
  finish(Context(0.0, q, v, structure_), out, false);
  return out;
}

void LumpedMooring::vessel_motion(const PlatformMotion& platform, std::vector<Eigen::Vector3d>& position,
                                  std::vector<Eigen::Vector3d>& velocity) const {
  position.clear();
  velocity.clear();
  for (const auto& p : system_.points) {
    if (p.kind != MooringPoint::Kind::Vessel) continue;
    position.push_back(platform.position(p.position));
    velocity.push_back(platform.velocity_at(p.position));
  }
}

void LumpedMooring::finish(const Context& c, Lines& lines, bool waves) const {
  const auto& platform = c.platform();
  lines.t = c.t;
  vessel_motion(platform, lines.vessel_position, lines.vessel_velocity);
  LineOde ode(*this, 1.0, waves);
  ode.path(c.t, c.t, lines.vessel_position, lines.vessel_velocity, lines.vessel_position, lines.vessel_velocity);
  std::vector<Eigen::Vector3d> to, from;
  ode.end_forces(c.t, lines.state, to, from);
  const Eigen::Index n = c.q.size();
  Eigen::VectorXd lumped = Eigen::VectorXd::Zero(n), quasi_static = Eigen::VectorXd::Zero(n);
  Loads on_platform(lumped, c);
  lines.to_tension.clear();
  lines.from_tension.clear();
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    lines.to_tension.push_back(to[k].norm());
    lines.from_tension.push_back(from[k].norm());
    for (const auto& [point, force] : {std::pair{lines_[k].to, to[k]}, std::pair{lines_[k].from, from[k]}}) {
      const auto& p = system_.points[std::size_t(point)];
      if (p.kind != MooringPoint::Kind::Vessel) continue;
      on_platform.add_platform_wrench(force, platform.arm(p.position).cross(force));
    }
  }
  if (lines.quasi_static.has_value()) {
    catenary_.update(c, lines.quasi_static);
  } else {
    lines.quasi_static = catenary_.initial_discrete_state(c);
  }
  Loads catenary_loads(quasi_static, c);
  Eigen::VectorXd none;
  std::vector<double> scratch;
  catenary_.add_loads(c, none, lines.quasi_static, catenary_loads, none, scratch);
  lines.excess = lumped - quasi_static - bias_;
}

double LumpedMooring::settle(Lines& lines, const Eigen::VectorXd& q) const {
  const auto& o = system_.lumped;
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(q.size());
  const Context c(lines.t, q, v, structure_);
  finish(c, lines, false);
  if (!(o.settle_duration > 0.0)) return 0.0;
  LineOde ode(*this, o.settle_drag_scale, false);
  ode.path(0.0, 0.0, lines.vessel_position, lines.vessel_velocity, lines.vessel_position, lines.vessel_velocity);
  const auto integrator = make_integrator("rk4", system_.source);
  const int steps = std::max(1, static_cast<int>(std::ceil(o.settle_check / step_ - 1e-9)));
  const double h = o.settle_check / steps;
  std::vector<Eigen::Vector3d> to, from;
  ode.end_forces(0.0, lines.state, to, from);
  double elapsed = 0.0;
  bool converged = false;
  while (!converged && elapsed < o.settle_duration * (1.0 - 1e-12)) {
    std::vector<double> before;
    for (const auto& f : to) before.push_back(f.norm());
    for (int s = 0; s < steps; ++s) integrator->step(ode, 0.0, lines.state, h);
    elapsed += o.settle_check;
    ode.end_forces(0.0, lines.state, to, from);
    converged = true;
    for (std::size_t k = 0; k < to.size(); ++k)
      converged = converged && std::abs(to[k].norm() - before[k]) <= o.settle_threshold * before[k];
  }
  finish(c, lines, false);
  return converged ? elapsed : -1.0;
}

std::vector<std::vector<Eigen::Vector3d>> LumpedMooring::shapes(const Context&, const std::any& discrete) const {
  const auto& lines = std::any_cast<const Lines&>(discrete);
  std::vector<std::vector<Eigen::Vector3d>> out;
  for (std::size_t k = 0; k < lines_.size(); ++k) out.push_back(nodes(lines, k));
  return out;
}

std::vector<Eigen::Vector3d> LumpedMooring::nodes(const Lines& lines, std::size_t k) const {
  const auto& l = lines_[k];
  const auto end = [&](int point) -> Eigen::Vector3d {
    const auto i = static_cast<std::size_t>(point);
    if (vessel_index_[i] >= 0) return lines.vessel_position[std::size_t(vessel_index_[i])];
    if (connect_slot_[i] >= 0) return lines.state.segment<3>(3 * connect_slot_[i]);
    return system_.points[i].position;
  };
  std::vector<Eigen::Vector3d> out{end(l.from)};
  for (int i = 1; i < l.segments; ++i) out.emplace_back(lines.state.segment<3>(3 * (l.first_slot + i - 1)));
  out.push_back(end(l.to));
  return out;
}

void LumpedMooring::place(Lines& lines, std::size_t k, const std::vector<Eigen::Vector3d>& positions) const {
  const auto& l = lines_[k];
  if (positions.size() != static_cast<std::size_t>(l.segments + 1)) {
    throw meshes::Error(
        fmt::format("{}: expected {} node positions, got {}", l.name, l.segments + 1, positions.size()));
  }
  for (int i = 1; i < l.segments; ++i) {
    lines.state.segment<3>(3 * (l.first_slot + i - 1)) = positions[std::size_t(i)];
    lines.state.segment<3>(3 * (slots_ + l.first_slot + i - 1)).setZero();
  }
}

std::unique_ptr<Ode> LumpedMooring::held_platform_ode(const Eigen::VectorXd& q) const {
  const Lines at = quasi_static_lines(q);
  auto ode = std::make_unique<LineOde>(*this, 1.0, false);
  ode->path(0.0, 0.0, at.vessel_position, at.vessel_velocity, at.vessel_position, at.vessel_velocity);
  return ode;
}

std::any LumpedMooring::initial_discrete_state(const Context& c) const {
  Lines lines = settled_;
  if (c.q.size() != initial_.size() || c.q != initial_) {
    lines = quasi_static_lines(c.q);
    settle(lines, c.q);
  }
  finish(c, lines, false);
  return lines;
}

void LumpedMooring::update(const Context& c, std::any& discrete) const {
  auto& lines = std::any_cast<Lines&>(discrete);
  const double span = c.t - lines.t;
  if (!(span > 0.0)) return;
  std::vector<Eigen::Vector3d> position, velocity;
  vessel_motion(c.platform(), position, velocity);
  LineOde ode(*this, 1.0, system_.lumped.wave_kinematics);
  ode.path(lines.t, c.t, lines.vessel_position, lines.vessel_velocity, position, velocity);
  const auto integrator = make_integrator("rk4", system_.source);
  const int steps = std::max(1, static_cast<int>(std::ceil(span / step_ - 1e-9)));
  const double h = span / steps;
  for (int s = 0; s < steps; ++s) integrator->step(ode, lines.t + s * h, lines.state, h);
  finish(c, lines, system_.lumped.wave_kinematics);
}

void LumpedMooring::add_loads(const Context& c, Eigen::Ref<const Eigen::VectorXd> x, const std::any& discrete,
                              Loads& loads, Eigen::Ref<Eigen::VectorXd> rates, std::vector<double>& scratch) const {
  const auto& lines = std::any_cast<const Lines&>(discrete);
  catenary_.add_loads(c, x, lines.quasi_static, loads, rates, scratch);
  loads.generalized() += lines.excess;
}

void LumpedMooring::add_linear(double omega, LinearModel& model) const { catenary_.add_linear(omega, model); }

std::vector<ChannelInfo> LumpedMooring::channels() const {
  std::vector<ChannelInfo> out;
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    out.push_back({fmt::format("FAIRTEN{}", k + 1), "N",
                   fmt::format("net force on the end node of {} at its end 'to'", lines_[k].name)});
    out.push_back({fmt::format("ANCHTEN{}", k + 1), "N",
                   fmt::format("net force on the end node of {} at its end 'from'", lines_[k].name)});
  }
  return out;
}

void LumpedMooring::outputs(const Context&, Eigen::Ref<const Eigen::VectorXd>, const std::any& discrete,
                            Eigen::Ref<Eigen::VectorXd> values) const {
  const auto& lines = std::any_cast<const Lines&>(discrete);
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    values[Eigen::Index(2 * k)] = lines.to_tension[k];
    values[Eigen::Index(2 * k + 1)] = lines.from_tension[k];
  }
}

}  // namespace tdsim
