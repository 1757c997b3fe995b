#include "tdsim/mooring/catenary_mooring.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "meshes/error.hpp"

namespace tdsim {

namespace {

/// No line stays linear-elastic past this strain (fibre ropes break near it; chain and wire far
/// below): a line that would have to stretch more cannot reach.
constexpr double kStrainLimit = 0.2;
/// The largest move of a fairlead (relative to the line's length) since the last accepted step
/// for which a stage takes the line's first-order prediction instead of a solve.
constexpr double kPredictedMove = 1e-3;

}  // namespace

CatenaryMooring::CatenaryMooring(const Structure& structure, const MooringSystem& system, const meshes::Water& water)
    : structure_(structure), system_(system) {
  if (!std::isfinite(water.depth)) {
    throw meshes::InputError(
        fmt::format("{}: a catenary mooring needs a seabed: give the water a finite depth", system.source));
  }
  system.validate(water.depth);
  int connects = 0;
  for (const auto& p : system.points) {
    if (p.kind == MooringPoint::Kind::Fixed && std::abs(p.position.z() + water.depth) > 1e-6 * water.depth) {
      throw meshes::InputError(
          fmt::format("{}: fixed point '{}' must lie on the seabed (z = -{} m), not at z = {} m (a point in the water "
                      "is a connect point)",
                      p.where, p.name, water.depth, p.position.z()));
    }
    const bool connect = p.kind == MooringPoint::Kind::Connect;
    connect_index_.push_back(connect ? connects++ : -1);
    if (connect) {
      connect_weight_.push_back(water.gravity * (water.density * p.volume - p.mass) * Eigen::Vector3d::UnitZ());
    }
  }
  for (const auto& l : system.lines) {
    const auto& t = system.types[static_cast<std::size_t>(l.type)];
    // The weight in water per length: gravity less the buoyancy of the line's displaced volume.
    const double weight =
        water.gravity * (t.mass_per_length - water.density * std::numbers::pi * t.diameter * t.diameter / 4.0);
    if (!(weight > 0.0)) {
      throw meshes::InputError(
          fmt::format("{}: {} floats (its weight in water is {:.4g} N/m)", l.where, l.name, weight));
    }
    lines_.push_back({l.name, l.where, {l.length, weight, t.ea, t.seabed_friction, true}, l.from, l.to, l.segments});
  }
}

CatenaryMooring::Ends CatenaryMooring::solve_line(std::size_t k, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                                  const CatenarySolution* guess, bool final) const {
  const auto& line = lines_[k];
  Ends out;
  out.to_is_upper = to.z() >= from.z();
  const Eigen::Vector3d& lower = out.to_is_upper ? from : to;
  const Eigen::Vector3d d = (out.to_is_upper ? to : from) - lower;
  CatenaryLine catenary = line.catenary;
  catenary.anchored_on_seabed =
      system_.points[static_cast<std::size_t>(out.to_is_upper ? line.from : line.to)].kind == MooringPoint::Kind::Fixed;
  if (final && d.norm() > (1.0 + kStrainLimit) * catenary.length) {
    throw meshes::Error(fmt::format(
        "{} ({} m) cannot reach between its points {:.1f} m apart: it would stretch {:.0f} %, beyond the {:.0f} % "
        "that any line stays elastic",
        line.name, catenary.length, d.norm(), 100.0 * (d.norm() / catenary.length - 1.0), 100.0 * kStrainLimit));
  }
  const double l = std::hypot(d.x(), d.y());
  out.direction = l > 0.0 ? Eigen::Vector3d(d.x() / l, d.y() / l, 0.0) : Eigen::Vector3d::UnitX();
  out.solution = guess ? solve_catenary(catenary, l, std::max(d.z(), 0.0), *guess)
                       : solve_catenary(catenary, l, std::max(d.z(), 0.0));
  const auto& s = out.solution;
  const Eigen::Vector3d& e = out.direction;
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d on_upper = -s.horizontal * e - s.vertical * z;
  const Eigen::Vector3d on_lower = s.anchor_horizontal * e + s.anchor_vertical * z;
  out.on_to = out.to_is_upper ? on_upper : on_lower;
  out.on_from = out.to_is_upper ? on_lower : on_upper;
  // ∂(H e + V ẑ)/∂(upper end): the in-plane stiffness along e and ẑ, and H/l across (the line turns).
  const Eigen::Matrix2d& K = s.stiffness;
  const double across = l > 0.0 ? s.horizontal / l : K(0, 0);
  const Eigen::Matrix3d horizontal = Eigen::Vector3d(1.0, 1.0, 0.0).asDiagonal();
  out.stiffness = K(0, 0) * e * e.transpose() + across * (horizontal - e * e.transpose()) +
                  K(0, 1) * e * z.transpose() + K(1, 0) * z * e.transpose() + K(1, 1) * z * z.transpose();
  return out;
}

Eigen::Vector3d CatenaryMooring::point_position(int point, const PlatformMotion& platform,
                                                const std::vector<Eigen::Vector3d>* connects) const {
  const auto& p = system_.points[static_cast<std::size_t>(point)];
  if (p.kind == MooringPoint::Kind::Vessel) return platform.position(p.position);
  if (p.kind == MooringPoint::Kind::Connect && connects) return (*connects)[std::size_t(connect_index_[point])];
  return p.position;
}

std::string CatenaryMooring::offset_text(const Context& c) const {
  const auto& p = c.platform();
  std::string text = fmt::format("t = {:.4g} s, platform offset ({:.3g}, {:.3g}, {:.3g}) m", c.t, p.translation.x(),
                                 p.translation.y(), p.translation.z());
  if (c.q.size() >= 6) {
    const double deg = 180.0 / std::numbers::pi;
    text += fmt::format(", ({:.3g}, {:.3g}, {:.3g}) deg", c.q[3] * deg, c.q[4] * deg, c.q[5] * deg);
  }
  return text;
}

CatenaryMooring::Solved CatenaryMooring::solve(const Context& c, const Solved* guess, Loads* loads) const {
  const auto& platform = c.platform();
  const std::size_t n_connect = connect_weight_.size();
  std::vector<Eigen::Vector3d> position(system_.points.size());
  std::vector<std::size_t> connect_point;
  for (std::size_t i = 0; i < system_.points.size(); ++i) {
    const auto& p = system_.points[i];
    const bool warm_connects = guess && guess->connects.size() == n_connect;
    position[i] = point_position(static_cast<int>(i), platform, warm_connects ? &guess->connects : nullptr);
    if (p.kind == MooringPoint::Kind::Connect) connect_point.push_back(i);
  }
  Solved out;
  out.lines.resize(lines_.size());
  std::vector<Ends> ends(lines_.size());
  const bool warm = guess && guess->lines.size() == lines_.size();
  // Every line at the current positions; the residual force on each connect point and its Jacobian.
  // `final`: the positions are the answer, and a line stretched past the strain limit is an error.
  const auto evaluate = [&](Eigen::VectorXd& residual, Eigen::MatrixXd* jacobian, bool final) {
    residual = Eigen::VectorXd::Zero(3 * Eigen::Index(n_connect));
    for (std::size_t j = 0; j < n_connect; ++j) residual.segment<3>(3 * Eigen::Index(j)) = connect_weight_[j];
    if (jacobian) jacobian->setZero(residual.size(), residual.size());
    for (std::size_t k = 0; k < lines_.size(); ++k) {
      const auto& line = lines_[k];
      const auto from = static_cast<std::size_t>(line.from), to = static_cast<std::size_t>(line.to);
      try {
        ends[k] = solve_line(k, position[from], position[to], warm ? &guess->lines[k] : nullptr, final);
      } catch (const meshes::Error& e) {
        throw meshes::Error(fmt::format("{}: {} at {}: {}", line.where, line.name, offset_text(c), e.what()));
      }
      const std::array<std::pair<std::size_t, const Eigen::Vector3d*>, 2> both{
          {{from, &ends[k].on_from}, {to, &ends[k].on_to}}};
      for (const auto& [point, force] : both) {
        if (connect_index_[point] >= 0) residual.segment<3>(3 * connect_index_[point]) += *force;
      }
      if (!jacobian) continue;
      // The force on the upper end changes by −K d(upper − lower); the lower end's by the opposite,
      // exactly for a suspended line (a lower end on the seabed is a fixed point, never a connect).
      const std::size_t upper = ends[k].to_is_upper ? to : from, lower = ends[k].to_is_upper ? from : to;
      const Eigen::Matrix3d& K = ends[k].stiffness;
      const int u = connect_index_[upper], w = connect_index_[lower];
      if (u >= 0) jacobian->block<3, 3>(3 * u, 3 * u) -= K;
      if (u >= 0 && w >= 0) jacobian->block<3, 3>(3 * u, 3 * w) += K;
      if (w >= 0) jacobian->block<3, 3>(3 * w, 3 * w) -= K;
      if (w >= 0 && u >= 0) jacobian->block<3, 3>(3 * w, 3 * u) += K;
    }
  };
  Eigen::VectorXd residual;
  if (n_connect == 0) {
    evaluate(residual, nullptr, true);
  } else {
    double scale = 0.0;  // the forces the connect points balance
    for (const auto& l : lines_) scale = std::max(scale, l.catenary.weight * l.catenary.length);
    for (const auto& w : connect_weight_) scale = std::max(scale, w.norm());
    Eigen::MatrixXd jacobian;
    evaluate(residual, &jacobian, false);
    int iteration = 0;
    for (; residual.lpNorm<Eigen::Infinity>() > 1e-9 * scale; ++iteration) {
      if (iteration == 60 || !residual.allFinite()) {
        throw meshes::Error(fmt::format("{}: the connect points find no equilibrium at {} (force left {:.3g} N)",
                                        system_.source, offset_text(c), residual.lpNorm<Eigen::Infinity>()));
      }
      const Eigen::VectorXd step = jacobian.fullPivLu().solve(-residual);
      const auto start = position;
      const double before = residual.norm();
      // Backtrack while a step raises the unbalanced force (a line passing through slack).
      for (double fraction = 1.0;; fraction *= 0.5) {
        for (std::size_t j = 0; j < n_connect; ++j)
          position[connect_point[j]] = start[connect_point[j]] + fraction * step.segment<3>(3 * Eigen::Index(j));
        try {
          evaluate(residual, &jacobian, false);
          if (residual.norm() < before || fraction < 1e-3) break;
        } catch (const meshes::Error&) {
          if (fraction < 1e-3) throw;
        }
      }
    }
  }
  if (n_connect > 0) evaluate(residual, nullptr, true);
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    out.lines[k] = ends[k].solution;
    out.to_tension.push_back(ends[k].on_to.norm());
    out.from_tension.push_back(ends[k].on_from.norm());
  }
  for (const std::size_t i : connect_point) out.connects.push_back(position[i]);
  if (loads) {
    for (std::size_t k = 0; k < lines_.size(); ++k) {
      const std::array<std::pair<int, const Eigen::Vector3d*>, 2> both{
          {{lines_[k].from, &ends[k].on_from}, {lines_[k].to, &ends[k].on_to}}};
      for (const auto& [point, force] : both) {
        const auto& p = system_.points[static_cast<std::size_t>(point)];
        if (p.kind != MooringPoint::Kind::Vessel) continue;
        const Eigen::Vector3d arm = platform.arm(p.position);
        loads->add_platform_wrench(*force, arm.cross(*force));
      }
    }
  }
  return out;
}

std::any CatenaryMooring::initial_discrete_state(const Context& c) const { return solve(c, nullptr, nullptr); }

void CatenaryMooring::update(const Context& c, std::any& discrete) const {
  auto& held = std::any_cast<Solved&>(discrete);
  held = solve(c, &held, nullptr);
}

void CatenaryMooring::add_loads(const Context& c, Eigen::Ref<const Eigen::VectorXd>, const std::any& discrete,
                                Loads& loads, Eigen::Ref<Eigen::VectorXd>, std::vector<double>&) const {
  const auto* held = std::any_cast<Solved>(&discrete);
  if (!connect_weight_.empty()) {
    solve(c, held, &loads);
    return;
  }
  // Without connect points every line stands alone: solved and applied in turn, nothing allocated.
  // An anchored line's fairlead that moved little since the last accepted step (an integrator's
  // stage) takes the first-order prediction from that step's analytic stiffness: its error is
  // second order in the move (below 0.1 N on OC3's centimetres), and every accepted step is solved
  // exactly (update). Larger moves, slack lines and other layouts are solved.
  const auto& platform = c.platform();
  const bool warm = held && held->lines.size() == lines_.size();
  const auto position = [&](int point) { return point_position(point, platform, nullptr); };
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    const auto& line = lines_[k];
    const auto& from = system_.points[static_cast<std::size_t>(line.from)];
    const auto& to = system_.points[static_cast<std::size_t>(line.to)];
    if (warm && from.kind == MooringPoint::Kind::Fixed && to.kind == MooringPoint::Kind::Vessel &&
        !held->lines[k].slack && held->lines[k].horizontal > 0.0) {
      const auto& last = held->lines[k];
      const Eigen::Vector3d d = position(line.to) - from.position;
      const double l = std::hypot(d.x(), d.y());
      const Eigen::Vector2d move = Eigen::Vector2d(l, d.z()) - last.span;
      if (move.norm() <= kPredictedMove * line.catenary.length && l > 0.0) {
        const Eigen::Vector2d hv = Eigen::Vector2d(last.horizontal, last.vertical) + last.stiffness * move;
        const Eigen::Vector3d force(-hv[0] * d.x() / l, -hv[0] * d.y() / l, -hv[1]);
        loads.add_platform_wrench(force, platform.arm(to.position).cross(force));
        continue;
      }
    }
    Ends ends;
    try {
      ends = solve_line(k, position(line.from), position(line.to), warm ? &held->lines[k] : nullptr, true);
    } catch (const meshes::Error& e) {
      throw meshes::Error(fmt::format("{}: {} at {}: {}", line.where, line.name, offset_text(c), e.what()));
    }
    for (const auto& [point, force] : {std::pair{line.from, ends.on_from}, std::pair{line.to, ends.on_to}}) {
      const auto& p = system_.points[static_cast<std::size_t>(point)];
      if (p.kind == MooringPoint::Kind::Vessel) loads.add_platform_wrench(force, platform.arm(p.position).cross(force));
    }
  }
}

Eigen::VectorXd CatenaryMooring::force_at(const Eigen::VectorXd& q, const Solved* guess) const {
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(q.size());
  const Context c(0.0, q, v, structure_);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(q.size());
  Loads loads(f, c);
  solve(c, guess, &loads);
  return f;
}

Eigen::MatrixXd CatenaryMooring::stiffness_at(const Eigen::VectorXd& q) const {
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(q.size());
  const Solved at = solve(Context(0.0, q, v, structure_), nullptr, nullptr);
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(q.size(), q.size());
  for (int j = 0; j < std::min<int>(6, static_cast<int>(q.size())); ++j) {
    const double h = j < 3 ? 1e-3 : 1e-5;  // m, rad
    Eigen::VectorXd shifted = q;
    shifted[j] = q[j] + h;
    const Eigen::VectorXd plus = force_at(shifted, &at);
    shifted[j] = q[j] - h;
    k.col(j) = -(plus - force_at(shifted, &at)) / (2.0 * h);
  }
  return k;
}

void CatenaryMooring::add_linear(double, LinearModel& m) const { m.stiffness += stiffness_at(m.operating_point); }

std::vector<CatenaryLineReport> CatenaryMooring::report(const Eigen::VectorXd& q, int nodes) const {
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(q.size());
  const Context c(0.0, q, v, structure_);
  return reports(c, solve(c, nullptr, nullptr), nodes);
}

std::vector<std::vector<Eigen::Vector3d>> CatenaryMooring::shapes(const Context& c, const std::any& discrete) const {
  std::vector<std::vector<Eigen::Vector3d>> out;
  for (auto& r : reports(c, std::any_cast<const Solved&>(discrete), 0)) out.push_back(std::move(r.shape));
  return out;
}

std::vector<CatenaryLineReport> CatenaryMooring::reports(const Context& c, const Solved& solved, int nodes) const {
  const auto& platform = c.platform();
  const auto position = [&](int point) { return point_position(point, platform, &solved.connects); };
  std::vector<CatenaryLineReport> out;
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    const auto& line = lines_[k];
    const Eigen::Vector3d from = position(line.from), to = position(line.to);
    const auto ends = solve_line(k, from, to, &solved.lines[k], true);
    const auto& s = ends.solution;
    CatenaryLineReport r{line.name, ends.on_to.norm(), ends.on_from.norm(), s.horizontal, s.vertical, s.seabed_length,
                         {}};
    CatenaryLine catenary = line.catenary;
    catenary.anchored_on_seabed = s.seabed_length > 0.0 || s.slack;
    const Eigen::Vector3d& lower = ends.to_is_upper ? from : to;
    const int n = nodes > 0 ? nodes : line.segments;
    for (int i = 0; i <= n; ++i) {
      const double along = catenary.length * (ends.to_is_upper ? i : n - i) / n;
      const Eigen::Vector2d xz = catenary_profile(catenary, s, along);
      r.shape.push_back(lower + xz[0] * ends.direction + xz[1] * Eigen::Vector3d::UnitZ());
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<ChannelInfo> CatenaryMooring::channels() const {
  std::vector<ChannelInfo> out;
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    out.push_back({fmt::format("FAIRTEN{}", k + 1), "N", fmt::format("tension of {} at its end 'to'", lines_[k].name)});
    out.push_back(
        {fmt::format("ANCHTEN{}", k + 1), "N", fmt::format("tension of {} at its end 'from'", lines_[k].name)});
  }
  return out;
}

void CatenaryMooring::outputs(const Context&, Eigen::Ref<const Eigen::VectorXd>, const std::any& discrete,
                              Eigen::Ref<Eigen::VectorXd> values) const {
  // Outputs are taken at accepted states, where update() has just solved the lines.
  const auto& solved = std::any_cast<const Solved&>(discrete);
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    values[Eigen::Index(2 * k)] = solved.to_tension[k];
    values[Eigen::Index(2 * k + 1)] = solved.from_tension[k];
  }
}

}  // namespace tdsim
