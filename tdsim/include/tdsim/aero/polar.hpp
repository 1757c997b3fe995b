// Airfoil polars: lift, drag and pitching-moment coefficients against the angle of attack (rad),
// one table per Reynolds number. Interpolation is linear in α (AeroDyn's default, InterpOrd 1),
// with α wrapped to [−π, π], and linear in ln Re between tables (clamped outside them).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tdsim::aero {

struct PolarCoefficients {
  double cl = 0.0;
  double cd = 0.0;
  double cm = 0.0;
};

/// One table: α strictly increasing and covering [−π, π] (the files' −180…180 deg).
struct PolarTable {
  double reynolds = 0.0;       ///< Re of the table (-)
  double user_property = 0.0;  ///< AeroDyn's UserProp (control setting), kept for completeness
  std::vector<double> alpha;   ///< rad
  std::vector<double> cl;
  std::vector<double> cd;
  std::vector<double> cm;  ///< zeros when the file has no Cm column
  bool has_cm = false;

  /// Coefficients at α (rad, any value: wrapped to [−π, π]); `hint` is the table interval found
  /// last time, updated so that slowly varying α costs one or two comparisons.
  PolarCoefficients at(double alpha_rad, std::size_t& hint) const;
};

struct Airfoil {
  std::string name;
  std::vector<PolarTable> tables;  ///< Re strictly increasing when there are several

  /// Coefficients at α (rad) and Re; one table ignores Re. `hint` as in PolarTable::at.
  PolarCoefficients at(double alpha_rad, double reynolds, std::size_t& hint) const;
};

/// α wrapped to [−π, π].
double wrap_angle(double angle_rad);

}  // namespace tdsim::aero
