// The tower's potential-flow influence (tdsim/aero/tower_influence.hpp). Units: m, m/s.
#include "tdsim/aero/tower_influence.hpp"

#include <Eigen/Geometry>
#include <algorithm>

namespace tdsim::aero {

double tower_diameter(const std::vector<TowerStation>& tower, double elevation) {
  if (tower.size() < 2 || elevation < tower.front().elevation || elevation > tower.back().elevation) return 0.0;
  // The first station from the second on at or above the elevation (the last one at the top).
  const auto upper = std::lower_bound(tower.begin() + 1, tower.end() - 1, elevation,
                                      [](const TowerStation& s, double z) { return s.elevation < z; });
  const TowerStation &lo = upper[-1], &hi = *upper;
  const double f = (elevation - lo.elevation) / (hi.elevation - lo.elevation);
  return (1.0 - f) * lo.diameter + f * hi.diameter;
}

Eigen::Vector3d tower_potential_flow(const std::vector<TowerStation>& tower, const Eigen::Vector3d& axis,
                                     const Eigen::Vector3d& offset, const Eigen::Vector3d& wind) {
  const double elevation = offset.dot(axis);
  const double radius = 0.5 * tower_diameter(tower, elevation);
  const Eigen::Vector3d across = wind - wind.dot(axis) * axis;  // the stream U across the tower
  const double speed2 = across.squaredNorm();
  if (!(radius > 0.0) || !(speed2 > 0.0)) return wind;
  // With X = p·U and Y = p·(axis × U), p the point from the axis, x̄ = X/(|U| R) and ȳ = Y/(|U| R):
  // the disturbance |U| ((x̄² − ȳ²) Û + 2 x̄ ȳ (axis × Û))/r̄⁴ is ((X² − Y²) U + 2 X Y (axis × U)) |U|² R²/(X² + Y²)²,
  // without a square root and with one division.
  const Eigen::Vector3d lateral = axis.cross(across);
  const Eigen::Vector3d in_plane = offset - elevation * axis;
  const double x = in_plane.dot(across), y = in_plane.dot(lateral);
  const double r2 = x * x + y * y, scale2 = speed2 * radius * radius;
  if (r2 <= scale2) return wind;  // inside the tower: a blade never is; leave the wind alone
  return wind - scale2 / (r2 * r2) * ((x * x - y * y) * across + 2.0 * x * y * lateral);
}

}  // namespace tdsim::aero
