// Polar interpolation: linear in α on the table's own grid, linear in ln Re between tables.
#include "tdsim/aero/polar.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tdsim::aero {

double wrap_angle(double angle_rad) {
  constexpr double pi = std::numbers::pi;
  if (angle_rad >= -pi && angle_rad <= pi) return angle_rad;
  return angle_rad - 2.0 * pi * std::floor((angle_rad + pi) / (2.0 * pi));
}

PolarCoefficients PolarTable::at(double alpha_rad, std::size_t& hint) const {
  const double a = std::clamp(wrap_angle(alpha_rad), alpha.front(), alpha.back());
  const std::size_t last = alpha.size() - 2;
  std::size_t k = std::min(hint, last);
  // Walk from the last interval: α changes little between calls (warm-started solves, time steps).
  if (a < alpha[k]) {
    if (k > 0 && a >= alpha[k - 1]) {
      --k;
    } else {
      k = static_cast<std::size_t>(std::upper_bound(alpha.begin(), alpha.end(), a) - alpha.begin());
      k = std::min(k == 0 ? 0 : k - 1, last);
    }
  } else if (a > alpha[k + 1]) {
    if (k < last && a <= alpha[k + 2]) {
      ++k;
    } else {
      k = static_cast<std::size_t>(std::upper_bound(alpha.begin(), alpha.end(), a) - alpha.begin());
      k = std::min(k == 0 ? 0 : k - 1, last);
    }
  }
  hint = k;
  const double t = (a - alpha[k]) / (alpha[k + 1] - alpha[k]);
  return {.cl = cl[k] + t * (cl[k + 1] - cl[k]),
          .cd = cd[k] + t * (cd[k + 1] - cd[k]),
          .cm = cm[k] + t * (cm[k + 1] - cm[k])};
}

PolarCoefficients Airfoil::at(double alpha_rad, double reynolds, std::size_t& hint) const {
  if (tables.size() == 1 || reynolds <= tables.front().reynolds) return tables.front().at(alpha_rad, hint);
  if (reynolds >= tables.back().reynolds) return tables.back().at(alpha_rad, hint);
  std::size_t j = 1;
  while (tables[j].reynolds < reynolds) ++j;
  const PolarTable& lo = tables[j - 1];
  const PolarTable& hi = tables[j];
  const double t = std::log(reynolds / lo.reynolds) / std::log(hi.reynolds / lo.reynolds);
  std::size_t hint_hi = hint;
  const PolarCoefficients a = lo.at(alpha_rad, hint);
  const PolarCoefficients b = hi.at(alpha_rad, hint_hi);
  return {.cl = a.cl + t * (b.cl - a.cl), .cd = a.cd + t * (b.cd - a.cd), .cm = a.cm + t * (b.cm - a.cm)};
}

}  // namespace tdsim::aero
