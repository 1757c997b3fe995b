// The undisturbed wind (tdsim/src/wind/README.md): its velocity at any time and point, read by the
// rotor at its blade nodes. Steady and uniform, a power-law shear, or a full field on a TurbSim grid
// (read from a .bts file, tdsim/wind/bts_file.hpp, or generated, tdsim/wind/kaimal.hpp) advected by
// Taylor's frozen turbulence. Global axes: x downwind for heading 0, z up, z = 0 at the still water
// line. The heading (the direction the wind blows towards, counter-clockwise from x seen from above)
// is the wind's own, independent of the waves'. Units: m, s, m/s; headings in degrees.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace tdsim {

/// A wind field: immutable once built, so one field serves any number of runs.
class WindField {
 public:
  virtual ~WindField() = default;
  /// The wind velocity (m/s, global axes) at time t (s) at a point (m, global axes).
  virtual Eigen::Vector3d velocity(double t, const Eigen::Vector3d& point) const = 0;
};

/// The same velocity everywhere and at all times.
class SteadyWind final : public WindField {
 public:
  SteadyWind(double speed, double heading_deg);
  Eigen::Vector3d velocity(double t, const Eigen::Vector3d& point) const override;

 private:
  Eigen::Vector3d velocity_;
};

/// V(z) = V_ref (z / z_ref)^α along the heading, steady; no wind at or below the still water line.
class PowerLawWind final : public WindField {
 public:
  PowerLawWind(double reference_speed, double reference_height, double exponent, double heading_deg);
  Eigen::Vector3d velocity(double t, const Eigen::Vector3d& point) const override;

 private:
  double reference_height_, exponent_;
  Eigen::Vector3d reference_velocity_;
};

/// A full-field grid as TurbSim writes it, in the wind's axes (x' downwind, y' to the left looking
/// downwind, z up): ny × nz points at y' = −width/2 + iy dy, z = bottom + iz dz, nt planes dt apart.
/// The velocities are the full wind (mean profile and turbulence), stored point by point, each
/// point's series in time: a lookup's two planes are then adjacent in memory, and a blade node that
/// stays in a cell for a few planes reads the same cache lines (a .bts file is plane by plane).
struct WindGrid {
  int ny = 0, nz = 0, nt = 0;
  double dy = 0.0, dz = 0.0, dt = 0.0;  ///< m, m, s
  double hub_speed = 0.0;               ///< mean wind speed at the hub, m/s: the field advects at it
  double hub_height = 0.0;              ///< m above the still water line
  double bottom = 0.0;                  ///< z of the lowest row, m
  bool periodic = false;                ///< the plane after the last is the first (period nt dt)
  std::string description;
  std::vector<float> velocity;  ///< m/s, velocity[index(it, iz, iy) + component]

  double width() const { return (ny - 1) * dy; }
  double height() const { return (nz - 1) * dz; }
  std::size_t index(int it, int iz, int iy) const { return ((static_cast<std::size_t>(iz) * ny + iy) * nt + it) * 3; }
  float& at(int it, int iz, int iy, int component) { return velocity[index(it, iz, iy) + component]; }
  float at(int it, int iz, int iy, int component) const { return velocity[index(it, iz, iy) + component]; }
};

/// A grid advected by Taylor's frozen turbulence at the hub speed U, turned by the heading: the point
/// x' downwind of the origin sees at time t the plane of time τ = t − x'/U — for a periodic grid,
/// wrapped into its period; for a non-periodic one (TurbSim's usual file) shifted by half the grid's
/// width as OpenFAST's InflowWind does, τ = t + (width/2 − x')/U, and refused outside the file's
/// 0 … (nt − 1) dt. Bilinear in y'–z, linear in τ. A point outside the grid in y'–z is an InputError
/// stating the grid's extent and the point.
class FullFieldWind final : public WindField {
 public:
  /// `source` names the field in messages (the .bts file, or what generated it).
  FullFieldWind(WindGrid grid, double heading_deg, std::string source);
  FullFieldWind(const FullFieldWind&) = delete;
  FullFieldWind& operator=(const FullFieldWind&) = delete;

  const WindGrid& grid() const { return grid_; }
  Eigen::Vector3d velocity(double t, const Eigen::Vector3d& point) const override;

 private:
  WindGrid grid_;
  std::string source_;
  double cos_, sin_, half_width_, top_;
  // Reciprocals, so that a lookup multiplies: 1/dy, 1/dz, 1/dt, 1/(U dt) (planes per metre of x'), 1/nt.
  double per_dy_, per_dz_, per_dt_, planes_per_metre_, per_nt_;
};

}  // namespace tdsim
