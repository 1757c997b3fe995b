#include "tdsim/wind/wind_field.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "meshes/error.hpp"

namespace tdsim {

namespace {

Eigen::Vector2d direction(double heading_deg) {
  const double heading = heading_deg * std::numbers::pi / 180.0;
  return {std::cos(heading), std::sin(heading)};
}

}  // namespace

SteadyWind::SteadyWind(double speed, double heading_deg) {
  const Eigen::Vector2d d = direction(heading_deg);
  velocity_ = {speed * d.x(), speed * d.y(), 0.0};
}

Eigen::Vector3d SteadyWind::velocity(double, const Eigen::Vector3d&) const { return velocity_; }

PowerLawWind::PowerLawWind(double reference_speed, double reference_height, double exponent, double heading_deg)
    : reference_height_(reference_height), exponent_(exponent) {
  if (!(reference_height > 0.0)) {
    throw meshes::InputError(fmt::format(
        "wind: the shear's reference height must be above the still water line, not {} m", reference_height));
  }
  const Eigen::Vector2d d = direction(heading_deg);
  reference_velocity_ = {reference_speed * d.x(), reference_speed * d.y(), 0.0};
}

Eigen::Vector3d PowerLawWind::velocity(double, const Eigen::Vector3d& point) const {
  if (point.z() <= 0.0) return Eigen::Vector3d::Zero();
  return std::pow(point.z() / reference_height_, exponent_) * reference_velocity_;
}

FullFieldWind::FullFieldWind(WindGrid grid, double heading_deg, std::string source)
    : grid_(std::move(grid)), source_(std::move(source)) {
  const WindGrid& g = grid_;
  if (g.ny < 2 || g.nz < 2 || g.nt < 2 || !(g.dy > 0.0) || !(g.dz > 0.0) || !(g.dt > 0.0) || !(g.hub_speed > 0.0) ||
      g.velocity.size() != static_cast<std::size_t>(g.nt) * g.ny * g.nz * 3) {
    throw meshes::InputError(fmt::format(
        "{}: a wind grid needs at least 2 × 2 points and 2 time steps, positive spacings and a positive hub speed "
        "(it has {} × {} points, {} steps, dy = {} m, dz = {} m, dt = {} s, {} m/s)",
        source_, g.ny, g.nz, g.nt, g.dy, g.dz, g.dt, g.hub_speed));
  }
  const Eigen::Vector2d d = direction(heading_deg);
  cos_ = d.x();
  sin_ = d.y();
  half_width_ = 0.5 * g.width();
  top_ = g.bottom + g.height();
  per_dy_ = 1.0 / g.dy;
  per_dz_ = 1.0 / g.dz;
  per_dt_ = 1.0 / g.dt;
  planes_per_metre_ = 1.0 / (g.hub_speed * g.dt);
  per_nt_ = 1.0 / g.nt;
}

Eigen::Vector3d FullFieldWind::velocity(double t, const Eigen::Vector3d& point) const {
  const WindGrid& g = grid_;
  // The point in the wind's axes.
  const double x = cos_ * point.x() + sin_ * point.y();
  const double y = -sin_ * point.x() + cos_ * point.y();
  const double z = point.z();
  const double slack = 1e-9 * (half_width_ + top_);  // a point on the edge, up to rounding
  if (!(std::abs(y) <= half_width_ + slack && z >= g.bottom - slack && z <= top_ + slack)) {
    throw meshes::InputError(fmt::format(
        "{}: the point ({:g}, {:g}, {:g}) m at t = {:g} s is at y = {:g} m, z = {:g} m in the wind's axes, outside "
        "the wind grid's y = {:g} … {:g} m, z = {:g} … {:g} m; use a grid that covers the rotor's whole motion",
        source_, point.x(), point.y(), point.z(), t, y, z, -half_width_, half_width_, g.bottom, top_));
  }
  const double sy = std::clamp((y + half_width_) * per_dy_, 0.0, static_cast<double>(g.ny - 1));
  const double sz = std::clamp((z - g.bottom) * per_dz_, 0.0, static_cast<double>(g.nz - 1));
  const int iy = std::min(static_cast<int>(sy), g.ny - 2), iz = std::min(static_cast<int>(sz), g.nz - 2);
  const double fy = sy - iy, fz = sz - iz;

  // Taylor's frozen turbulence: the plane that passed x' = 0 at τ reaches x' at τ + x'/U. In planes:
  // s = τ/dt.
  int it0, it1;
  double ft;
  if (g.periodic) {
    const double s = t * per_dt_ - x * planes_per_metre_;
    const double wrapped = s - g.nt * std::floor(s * per_nt_);
    it0 = std::min(static_cast<int>(wrapped), g.nt - 1);
    ft = wrapped - it0;
    it1 = it0 + 1 == g.nt ? 0 : it0 + 1;
  } else {
    const double s = t * per_dt_ + (half_width_ - x) * planes_per_metre_, last = g.nt - 1;
    if (!(s >= -1e-9 && s <= last * (1.0 + 1e-12) + 1e-9)) {
      throw meshes::InputError(fmt::format(
          "{}: the point ({:g}, {:g}, {:g}) m at t = {:g} s needs the wind file's plane of {:g} s, outside its 0 … "
          "{:g} s; use a longer (or periodic) wind file",
          source_, point.x(), point.y(), point.z(), t, s * g.dt, last * g.dt));
    }
    const double within = std::clamp(s, 0.0, last);
    it0 = std::min(static_cast<int>(within), g.nt - 2);
    ft = within - it0;
    it1 = it0 + 1;
  }

  // Each corner's two planes side by side (WindGrid's layout), its (u, v, w) at τ0 then at τ1; the
  // corners a column and a row apart. The eight weighted samples summed as two triples: a loop the
  // compiler vectorizes.
  const float* const v0 = g.velocity.data() + g.index(it0, iz, iy);
  const std::ptrdiff_t next_plane = 3 * (it1 - it0), next_column = 3 * static_cast<std::ptrdiff_t>(g.nt),
                       next_row = next_column * g.ny;
  const float* const corners[4] = {v0, v0 + next_column, v0 + next_row, v0 + next_row + next_column};
  const double weights[4] = {(1.0 - fy) * (1.0 - fz), fy * (1.0 - fz), (1.0 - fy) * fz, fy * fz};
  double sum[6] = {};  // (u, v, w) at τ0, then at τ1
  for (int k = 0; k < 4; ++k) {
    for (int c = 0; c < 3; ++c) {
      sum[c] += weights[k] * corners[k][c];
      sum[3 + c] += weights[k] * corners[k][next_plane + c];
    }
  }
  double local[3];
  for (int c = 0; c < 3; ++c) local[c] = (1.0 - ft) * sum[c] + ft * sum[3 + c];
  return {cos_ * local[0] - sin_ * local[1], sin_ * local[0] + cos_ * local[1], local[2]};
}

}  // namespace tdsim
