#include "tdsim/mooring/catenary.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "meshes/error.hpp"

namespace tdsim {

CatenarySpan catenary_span(const CatenaryLine& line, double H, double V) {
  const double L = line.length, w = line.weight, ea = line.axial_stiffness, cb = line.seabed_friction;
  const double a = V / H, s = std::sqrt(1.0 + a * a);
  CatenarySpan out;
  if (!line.anchored_on_seabed || V >= w * L) {  // fully suspended: equations (1), (2)
    const double va = V - w * L, b = va / H, sb = std::sqrt(1.0 + b * b);
    out.span << H / w * (std::asinh(a) - std::asinh(b)) + H * L / ea, H / w * (s - sb) + (V * L - 0.5 * w * L * L) / ea;
    const double cross = (1.0 / s - 1.0 / sb) / w;
    out.jacobian << (std::asinh(a) - std::asinh(b)) / w - (a / s - b / sb) / w + L / ea, cross, cross,
        (a / s - b / sb) / w + L / ea;
    return out;
  }
  // Part of the line on the seabed: equations (3), (4); friction from the touchdown point.
  const double lb = L - V / w;
  const double x0 = cb > 0.0 ? lb - H / (cb * w) : 0.0, lambda = std::max(x0, 0.0);
  out.span << lb + H / w * std::asinh(a) + H * L / ea - cb * w / (2.0 * ea) * (lb * lb - lambda * lambda),
      H / w * (s - 1.0) + V * V / (2.0 * w * ea);
  const double friction = lambda > 0.0 ? H / (w * ea) : cb * lb / ea;
  out.jacobian << std::asinh(a) / w - a / (w * s) + (L - lambda) / ea, (1.0 / s - 1.0) / w + friction,
      (1.0 / s - 1.0) / w, a / (w * s) + V / (w * ea);
  return out;
}

namespace {

/// The line hanging straight down from the upper end: slack on the seabed (an L shape, H = 0), or
/// suspended vertically between two points (H grows with l as the pendulum of its tension).
CatenarySolution vertical_or_slack(const CatenaryLine& line, double l, double h, double hanging) {
  const double L = line.length, w = line.weight, ea = line.axial_stiffness;
  CatenarySolution out;
  out.iterations = 1;
  out.span << l, h;
  if (line.anchored_on_seabed && L >= l + hanging) {
    // h = s + w s²/(2 EA) for the hanging length s; the rest lies on the seabed without tension.
    out.slack = true;
    out.vertical = w * hanging;
    out.seabed_length = L - hanging;
    out.stiffness(1, 1) = w / (1.0 + out.vertical / ea);
    out.jacobian << std::numeric_limits<double>::infinity(), 0.0, 0.0, 1.0 / out.stiffness(1, 1);
    return out;
  }
  // Suspended and vertical: h = L + (V L − w L²/2)/EA; l = H (∫ds/T + L/EA) for small H.
  const double v = ea * (h - L) / L + 0.5 * w * L, v_low = v - w * L;
  if (!(v_low > 0.0)) {
    throw meshes::Error(
        fmt::format("catenary: the vertical line is slack ({} m long between two points {} m apart)", L, h));
  }
  const double compliance = std::log(v / v_low) / w + L / ea;
  out.horizontal = l / compliance;
  out.vertical = v;
  out.stiffness << 1.0 / compliance, 0.0, 0.0, ea / L;
  out.jacobian << compliance, 0.0, 0.0, L / ea;
  out.anchor_horizontal = out.horizontal;
  out.anchor_vertical = v_low;
  return out;
}

}  // namespace

CatenarySolution solve_catenary(const CatenaryLine& line, double l, double h, std::optional<Eigen::Vector2d> guess) {
  const double L = line.length, w = line.weight, ea = line.axial_stiffness;
  if (!(l >= 0.0) || !(h >= 0.0) || !(L > 0.0) || !(w > 0.0) || !(ea > 0.0)) {
    throw meshes::InputError(fmt::format(
        "catenary: expected a horizontal span and a height >= 0 (got {} m, {} m) on a line of length, weight in "
        "water and EA > 0",
        l, h));
  }
  const double hanging = std::sqrt(ea * ea / (w * w) + 2.0 * h * ea / w) - ea / w;
  if ((line.anchored_on_seabed && L >= l + hanging) || l <= 1e-6 * L) return vertical_or_slack(line, l, h, hanging);
  Eigen::Vector2d x;
  if (guess && (*guess)[0] > 0.0) {
    x = *guess;
  } else {
    const double chord = std::hypot(l, h);
    const double lambda0 = chord >= L ? 0.2 : std::sqrt(3.0 * ((L * L - h * h) / (l * l) - 1.0));
    x << std::abs(w * l / (2.0 * lambda0)), 0.5 * w * (h / std::tanh(lambda0) + L);
  }
  const Eigen::Vector2d target(l, h);
  CatenarySolution out;
  CatenarySpan at;
  for (out.iterations = 1; out.iterations <= 100; ++out.iterations) {
    at = catenary_span(line, x[0], x[1]);
    const Eigen::Vector2d residual = at.span - target;
    if (residual.cwiseAbs().maxCoeff() <= 1e-9 * std::max(L, 1.0)) break;
    Eigen::Vector2d step = at.jacobian.inverse() * residual;  // 2 × 2: the closed-form inverse
    // Keep H positive (the equations divide by it): at most halve it per step.
    if (x[0] - step[0] < 0.5 * x[0]) step *= 0.5 * x[0] / step[0];
    x -= step;
    if (!x.allFinite()) break;
  }
  if (out.iterations > 100 || !x.allFinite()) {
    throw meshes::Error(fmt::format("catenary: no equilibrium found for a span of {} m and a height of {} m", l, h));
  }
  out.horizontal = x[0];
  out.vertical = x[1];
  out.span = target;
  out.jacobian = at.jacobian;  // at the converged (H, V)
  out.stiffness = out.jacobian.inverse();
  if (line.anchored_on_seabed && x[1] < w * L) {
    out.seabed_length = L - x[1] / w;
    out.anchor_horizontal = std::max(x[0] - line.seabed_friction * w * out.seabed_length, 0.0);
  } else {
    out.anchor_horizontal = x[0];
    out.anchor_vertical = x[1] - w * L;
  }
  return out;
}

CatenarySolution solve_catenary(const CatenaryLine& line, double l, double h, const CatenarySolution& previous) {
  Eigen::Vector2d guess(previous.horizontal, previous.vertical);
  if (!previous.slack && previous.horizontal > 0.0) {
    const Eigen::Vector2d predicted = guess + previous.stiffness * (Eigen::Vector2d(l, h) - previous.span);
    if (predicted[0] > 0.5 * guess[0] && predicted.allFinite()) guess = predicted;
  }
  return solve_catenary(line, l, h, guess);
}

Eigen::Vector2d catenary_profile(const CatenaryLine& line, const CatenarySolution& sol, double s) {
  const double L = line.length, w = line.weight, ea = line.axial_stiffness, cb = line.seabed_friction;
  const double H = sol.horizontal;
  if (sol.slack) {  // along the seabed (gathered into the span), then straight up
    const double lb = sol.seabed_length;
    if (s <= lb) return {s * sol.span[0] / lb, 0.0};
    const double p = s - lb;
    return {sol.span[0], p + w * p * p / (2.0 * ea)};
  }
  if (H <= 0.0 || sol.seabed_length <= 0.0) {  // suspended from the lower end, V_A + w s at s
    const double va = sol.vertical - w * L;
    if (H <= 0.0) return {0.0, s + (va * s + 0.5 * w * s * s) / ea};
    const double a = va / H, b = (va + w * s) / H;
    return {H / w * (std::asinh(b) - std::asinh(a)) + H * s / ea,
            H / w * (std::sqrt(1.0 + b * b) - std::sqrt(1.0 + a * a)) + (va * s + 0.5 * w * s * s) / ea};
  }
  // On the seabed up to the touchdown lb (tension H less the friction, not below 0), then suspended.
  const double lb = sol.seabed_length;
  const double s0 = cb > 0.0 ? std::max(lb - H / (cb * w), 0.0) : 0.0;
  const auto seabed = [&](double x) {
    return x <= s0 ? x : x + (H * (x - s0) - 0.5 * cb * w * ((lb - s0) * (lb - s0) - (lb - x) * (lb - x))) / ea;
  };
  if (s <= lb) return {seabed(s), 0.0};
  const double p = s - lb, b = w * p / H;
  return {seabed(lb) + H / w * std::asinh(b) + H * p / ea,
          H / w * (std::sqrt(1.0 + b * b) - 1.0) + w * p * p / (2.0 * ea)};
}

}  // namespace tdsim
