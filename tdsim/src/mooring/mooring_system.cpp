#include "tdsim/mooring/mooring_system.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>

#include "meshes/error.hpp"

namespace tdsim {

void MooringSystem::add_copy(const MooringSystem& base, double angle, int copy) {
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const int offset = static_cast<int>(points.size());
  for (auto p : base.points) {
    p.name = fmt::format("{}/{}", p.name, copy);
    p.position = turn * p.position;
    points.push_back(p);
  }
  for (auto l : base.lines) {
    l.name = fmt::format("{}/{}", l.name, copy);
    l.from += offset;
    l.to += offset;
    lines.push_back(l);
  }
}

void MooringSystem::validate(double seabed_depth) const {
  const auto fail = [&](const std::string& where, const std::string& what) {
    throw meshes::InputError(fmt::format("{}: {}", where.empty() ? source : where, what));
  };
  if (lines.empty()) fail(source, "a mooring needs at least one line");
  for (const auto& t : types) {
    if (!(t.diameter > 0.0) || !(t.mass_per_length > 0.0) || !(t.ea > 0.0))
      fail(t.where, fmt::format("line type '{}' needs a diameter, a mass per length and an EA > 0", t.name));
    if (!(t.seabed_friction >= 0.0) || !(t.cdn >= 0.0) || !(t.cdt >= 0.0) || !(t.can >= 0.0) || !(t.cat >= 0.0))
      fail(t.where, fmt::format("line type '{}': friction, drag and added-mass coefficients must be >= 0", t.name));
    if (!std::isfinite(t.internal_damping))
      fail(t.where, fmt::format("line type '{}': the internal damping must be finite", t.name));
  }
  std::vector<int> held(points.size(), 0);
  for (const auto& l : lines) {
    if (l.type < 0 || l.type >= static_cast<int>(types.size()))
      fail(l.where, fmt::format("{}: no such line type", l.name));
    const int n = static_cast<int>(points.size());
    if (l.from < 0 || l.from >= n || l.to < 0 || l.to >= n) fail(l.where, fmt::format("{}: no such point", l.name));
    if (l.from == l.to) fail(l.where, fmt::format("{} starts and ends at the same point", l.name));
    if (!(l.length > 0.0) || !std::isfinite(l.length))
      fail(l.where, fmt::format("{}: expected an unstretched length > 0, got {} m", l.name, l.length));
    if (l.segments < 1) fail(l.where, fmt::format("{}: expected at least 1 segment, got {}", l.name, l.segments));
    ++held[static_cast<std::size_t>(l.from)];
    ++held[static_cast<std::size_t>(l.to)];
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (!p.position.allFinite()) fail(p.where, fmt::format("point '{}': the position must be finite", p.name));
    // Above the water line is allowed for vessel points only (a fairlead on deck).
    if (p.kind != MooringPoint::Kind::Vessel && p.position.z() > 0.0)
      fail(p.where, fmt::format("point '{}' is above the water line (z = {} m)", p.name, p.position.z()));
    if (p.position.z() < -seabed_depth * (1.0 + 1e-9))
      fail(p.where, fmt::format("point '{}' is below the seabed (z = {} m, the depth is {} m)", p.name, p.position.z(),
                                seabed_depth));
    if (p.kind == MooringPoint::Kind::Connect && held[i] == 0)
      fail(p.where, fmt::format("connect point '{}' is held by no line", p.name));
    if (p.kind == MooringPoint::Kind::Connect && !(p.mass >= 0.0 && p.volume >= 0.0))
      fail(p.where, fmt::format("connect point '{}': mass and volume must be >= 0", p.name));
  }
}

}  // namespace tdsim
