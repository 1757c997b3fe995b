// BEM on the inflow angle (Ning 2014): the residual, its warm-started solve and the rotor sums.
#include "tdsim/aero/bem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "meshes/error.hpp"

namespace tdsim::aero {
namespace {

constexpr double pi = std::numbers::pi;
// Ning's ε: the brackets stop short of φ = 0 and φ = π, where the residual is singular.
constexpr double bracket_margin = 1e-6;

/// Prandtl's factor F = (2/π) acos(exp(−f)), f = scale/|sin φ|: for the tip, scale = (B/2)(R − r)/r;
/// for the hub, (B/2)(r − R_hub)/R_hub (per element, BladeElementMomentum's constructor).
double prandtl(double scale, double sin_phi) {
  const double f = scale / std::abs(sin_phi);
  // exp(−37) < 1e-16: F is 1 to rounding, and most elements are that far from the hub.
  if (f > 37.0) return 1.0;
  const double x = std::exp(-f);
  // acos x = π/2 − asin x; for x < e⁻⁸ asin's series to x⁵ is exact to rounding (next term 5x⁷/112).
  if (f > 8.0) return 1.0 - 2.0 / pi * x * (1.0 + x * x * (1.0 / 6.0 + 0.075 * x * x));
  return 2.0 / pi * std::acos(x);
}

/// Brent's method (zeroin) on [a, b] with f(a) f(b) ≤ 0; `f` returns ResidualTerms. Returns the
/// terms at the root and its φ.
template <class F>
std::pair<double, ResidualTerms> brent(F&& f, double a, double b, ResidualTerms fa, ResidualTerms fb, double tolerance,
                                       int& evaluations) {
  double c = a;
  ResidualTerms fc = fa;
  double d = b - a;
  double e = d;
  for (int iteration = 0; iteration < 200; ++iteration) {
    if ((fb.residual > 0.0) == (fc.residual > 0.0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc.residual) < std::abs(fb.residual)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.5 * tolerance;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb.residual == 0.0) break;
    if (std::abs(e) >= tol && std::abs(fa.residual) > std::abs(fb.residual)) {
      // Inverse quadratic interpolation, or secant when only two points differ.
      double p = 0.0;
      double q = 0.0;
      const double s = fb.residual / fa.residual;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qa = fa.residual / fc.residual;
        const double r = fb.residual / fc.residual;
        p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) {
        q = -q;
      } else {
        p = -p;
      }
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = e = m;
      }
    } else {
      d = e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0.0 ? tol : -tol);
    fb = f(b);
    ++evaluations;
  }
  return {b, fb};
}

}  // namespace

BladeElementMomentum::BladeElementMomentum(Rotor rotor, BemOptions options)
    : rotor_(std::move(rotor)), options_(options) {
  const double cone = std::cos(rotor_.precone);
  for (const BladeNode& node : rotor_.nodes) {
    if (node.airfoil >= rotor_.airfoils.size()) {
      throw meshes::InputError(fmt::format("the blade node at span {} m uses airfoil {}, but the rotor has {}",
                                           node.span, node.airfoil, rotor_.airfoils.size()));
    }
    const double distance = rotor_.hub_radius + node.span;
    const double radius = distance * cone;
    elements_.push_back(
        {.distance = distance,
         .radius = radius,
         .tip_loss_scale = 0.5 * rotor_.blade_count * (rotor_.tip_radius - distance) / distance,
         .hub_loss_scale = 0.5 * rotor_.blade_count * (distance - rotor_.hub_radius) / rotor_.hub_radius,
         .solidity = rotor_.blade_count * node.chord / (2.0 * pi * radius),
         .chord = node.chord,
         .twist = node.twist,
         .airfoil = node.airfoil});
  }
}

ResidualTerms BladeElementMomentum::residual(std::size_t node, double phi, double vx, double vy, double pitch,
                                             std::size_t& polar_hint) const {
  const Element& e = elements_.at(node);
  const double reynolds = std::sqrt(vx * vx + vy * vy) * e.chord / rotor_.kinematic_viscosity;
  return residual(e, phi, std::sin(phi), std::cos(phi), vy / vx, reynolds, pitch, polar_hint);
}

ResidualTerms BladeElementMomentum::residual(const Element& e, double phi, double s, double c, double lambda_r,
                                             double reynolds, double pitch, std::size_t& polar_hint) const {
  ResidualTerms t;
  t.sin_phi = s;
  t.cos_phi = c;
  t.coefficients = rotor_.airfoils[e.airfoil].at(phi - e.twist - pitch, reynolds, polar_hint);
  const double cl = t.coefficients.cl;
  const double cd = options_.drag_in_induction ? t.coefficients.cd : 0.0;
  const double cn = cl * c + cd * s;
  const double ct = cl * s - cd * c;

  double loss = 1.0;
  if (options_.tip_loss) loss *= prandtl(e.tip_loss_scale, s);
  if (options_.hub_loss) loss *= prandtl(e.hub_loss_scale, s);
  t.loss_factor = loss;

  const double scale = e.solidity / (4.0 * loss * s);
  const double k = scale * cn / s;
  const double kp = options_.tangential_induction ? scale * ct / c : 0.0;
  if (phi > 0.0) {
    if (k <= 2.0 / 3.0) {
      t.axial_induction = k / (1.0 + k);  // momentum region, a ≤ 0.4
    } else {
      // Buhl's empirical thrust curve, written in k (Ning 2014).
      const double g1 = 2.0 * loss * k - (10.0 / 9.0 - loss);
      const double g2 = 2.0 * loss * k - loss * (4.0 / 3.0 - loss);
      const double g3 = 2.0 * loss * k - (25.0 / 9.0 - 2.0 * loss);
      t.axial_induction = std::abs(g3) < 1e-6 ? 1.0 - 0.5 / std::sqrt(g2) : (g1 - std::sqrt(g2)) / g3;
    }
    t.residual = s / (1.0 - t.axial_induction) - c / lambda_r * (1.0 - kp);
  } else {
    // Propeller-brake region: the momentum balance holds with a > 1 when k > 1.
    t.axial_induction = k > 1.0 ? k / (k - 1.0) : 0.0;
    t.residual = s * (1.0 - k) - c / lambda_r * (1.0 - kp);
  }
  t.tangential_induction = kp / (1.0 - kp);
  return t;
}

namespace {

/// The coefficients and the loads per blade length (N/m) on the velocity triangle (wx, wy):
/// sin φ and cos φ from it, which a converged φ satisfies (Ning 2014).
void set_loads(ElementSolution& out, const PolarCoefficients& c, double q_chord, double wx, double wy) {
  const double w2 = wx * wx + wy * wy, w = std::sqrt(w2);
  const double s = w > 0.0 ? wx / w : 0.0, co = w > 0.0 ? wy / w : 1.0;
  out.cl = c.cl;
  out.cd = c.cd;
  out.cm = c.cm;
  out.relative_speed = w;
  out.normal_force = q_chord * w2 * (c.cl * co + c.cd * s);
  out.tangential_force = q_chord * w2 * (c.cl * s - c.cd * co);
}

void remember_angle(WarmStart& warm, double phi, double sin_phi, double cos_phi) {
  warm.solved_angle = phi;
  warm.solved_sin = sin_phi;
  warm.solved_cos = cos_phi;
}

/// |δ| up to which small_angle_sin_cos is exact to round-off.
constexpr double near_angle = 0.02;

/// sin δ and cos δ for |δ| ≤ near_angle by their series: the first terms left out, δ⁹/9! and δ¹⁰/10!,
/// are below 1e-21 there.
std::pair<double, double> small_angle_sin_cos(double delta) {
  const double d2 = delta * delta;
  return {delta * (1.0 - d2 * (1.0 / 6.0) * (1.0 - d2 * (1.0 / 20.0) * (1.0 - d2 * (1.0 / 42.0)))),
          1.0 - d2 * 0.5 * (1.0 - d2 * (1.0 / 12.0) * (1.0 - d2 * (1.0 / 30.0) * (1.0 - d2 * (1.0 / 56.0))))};
}

/// atan2(wx, wy) as the last solve's φ plus the turn δ from its triangle to this one: tan δ = t, a
/// few terms of atan's series while |t| < 0.02 (to round-off), atan2 beyond.
double angle_from(const WarmStart& last, double wx, double wy) {
  const double across = wx * last.solved_cos - wy * last.solved_sin;
  const double along = wy * last.solved_cos + wx * last.solved_sin;
  if (!(along > 0.0) || std::abs(across) > 0.02 * along) return std::atan2(wx, wy);
  const double t = across / along, t2 = t * t;
  return last.solved_angle + t * (1.0 - t2 * (1.0 / 3.0 - t2 * (1.0 / 5.0 - t2 * (1.0 / 7.0))));
}

}  // namespace

ElementSolution BladeElementMomentum::solve(std::size_t node, const ElementInflow& inflow, WarmStart& warm) const {
  const Element& e = elements_.at(node);
  const Eigen::Vector3d relative = inflow.wind - inflow.element_velocity;
  const double vx = relative.x();
  const double vy = -relative.y();
  const double q_chord = 0.5 * rotor_.air_density * e.chord;
  ElementSolution out;
  const double gap_tolerance = 1e-9 * rotor_.tip_radius;
  if ((options_.hub_loss && e.distance - rotor_.hub_radius <= gap_tolerance) ||
      (options_.tip_loss && rotor_.tip_radius - e.distance <= gap_tolerance)) {
    // At the very root or tip the Prandtl factor is 0: no circulation, no load.
    out.inflow_angle = std::atan2(vx, vy);
    out.angle_of_attack = out.inflow_angle - e.twist - inflow.pitch;
    remember_angle(warm, out.inflow_angle, std::sin(out.inflow_angle), std::cos(out.inflow_angle));
    return out;
  }
  const double reynolds = std::sqrt(vx * vx + vy * vy) * e.chord / rotor_.kinematic_viscosity;
  const double lambda_r = vy / vx;
  std::size_t hint = warm.polar_hint;
  // The residuals of a solve lie close together: sin φ and cos φ from the last angle where they were
  // computed (none yet: NaN), by the angle sums, while that is exact to round-off.
  double anchor = std::numeric_limits<double>::quiet_NaN(), anchor_sin = 0.0, anchor_cos = 1.0;
  auto f = [&](double phi) {
    double s, c;
    if (std::abs(phi - anchor) <= near_angle) {
      const auto [sin_delta, cos_delta] = small_angle_sin_cos(phi - anchor);
      s = anchor_sin * cos_delta + anchor_cos * sin_delta;
      c = anchor_cos * cos_delta - anchor_sin * sin_delta;
    } else {
      s = anchor_sin = std::sin(phi);
      c = anchor_cos = std::cos(phi);
      anchor = phi;
    }
    return residual(e, phi, s, c, lambda_r, reynolds, inflow.pitch, hint);
  };

  ResidualTerms terms;
  double phi = 0.0;
  bool solved = false;
  // Through a disc turning in still air, or an element moving downwind almost as fast as the wind
  // (λ_r beyond 1000, where a turbine's stays below ~30), the momentum balance's induction factor
  // grows without bound (a hovering rotor, which BEM does not describe): there, as outside the
  // working quadrant, the airfoil alone. So without a wind through the disc: a parked blade's own
  // vibration in still air drives no wake (its induction, held for a step, fed the vibration).
  const bool working = vy > 0.0 && vx > 1e-3 * vy && inflow.wind.x() > 1e-3 * vy;
  if (!working) {
    // Outside the turbine's working quadrant (reversed or tangential-less flow: a parked or
    // backwards-turning rotor): the airfoil alone, without induction.
    phi = std::atan2(vx, vy);
    terms.sin_phi = std::sin(phi);
    terms.cos_phi = std::cos(phi);
    terms.coefficients = rotor_.airfoils[e.airfoil].at(phi - e.twist - inflow.pitch, reynolds, hint);
    solved = true;
  } else if (warm.valid && warm.inflow_angle > 0.0 && warm.inflow_angle <= 0.5 * pi) {
    // The last φ moved to the new λ_r along dφ/dλ_r, then Newton with the last slope, then secant:
    // one or two residuals at a time step.
    double phi0 = warm.inflow_angle;
    const double predicted = phi0 + warm.angle_per_speed_ratio * (lambda_r - warm.speed_ratio);
    if (predicted > bracket_margin && predicted <= 0.5 * pi) phi0 = predicted;
    ResidualTerms t0 = f(phi0);
    ++out.residual_evaluations;
    double slope = warm.slope;
    for (int step = 0; step < 4 && !solved; ++step) {
      if (std::abs(t0.residual) <= options_.tolerance) {
        phi = phi0;
        terms = t0;
        solved = true;
        break;
      }
      if (!(std::abs(slope) > 0.0) || !std::isfinite(slope)) break;
      const double phi1 = phi0 - t0.residual / slope;
      if (!(phi1 > bracket_margin && phi1 <= 0.5 * pi)) break;
      const ResidualTerms t1 = f(phi1);
      ++out.residual_evaluations;
      if (phi1 != phi0) slope = (t1.residual - t0.residual) / (phi1 - phi0);
      if ((t0.residual > 0.0) != (t1.residual > 0.0) && std::abs(t1.residual) > options_.tolerance) {
        // A bracket already: finish there.
        auto [root, at_root] = brent(f, phi0, phi1, t0, t1, options_.tolerance, out.residual_evaluations);
        phi = root;
        terms = at_root;
        solved = true;
        break;
      }
      phi0 = phi1;
      t0 = t1;
    }
    if (solved) warm.slope = slope;
  }
  if (!solved) {
    // Ning's brackets in order: (0, π/2], the propeller brake (−π/4, 0), then (π/2, π).
    const std::pair<double, double> brackets[] = {
        {bracket_margin, 0.5 * pi}, {-0.25 * pi, -bracket_margin}, {0.5 * pi, pi - bracket_margin}};
    for (const auto& [lo, hi] : brackets) {
      const ResidualTerms f_lo = f(lo);
      const ResidualTerms f_hi = f(hi);
      out.residual_evaluations += 2;
      if ((f_lo.residual > 0.0) == (f_hi.residual > 0.0)) continue;
      auto [root, at_root] = brent(f, lo, hi, f_lo, f_hi, 1e-3 * options_.tolerance, out.residual_evaluations);
      phi = root;
      terms = at_root;
      solved = true;
      // The slope for the next warm start, from one more residual next to the root.
      const double h = 1e-7;
      const ResidualTerms near = f(phi + (phi + h <= hi ? h : -h));
      ++out.residual_evaluations;
      warm.slope = (near.residual - terms.residual) / (phi + h <= hi ? h : -h);
      break;
    }
    if (!solved) {
      // Not reached for vx, vy > 0 (Ning 2014 proves a bracket exists): no induction.
      phi = std::atan2(vx, vy);
      terms = ResidualTerms{};
      terms.sin_phi = std::sin(phi);
      terms.cos_phi = std::cos(phi);
      terms.coefficients = rotor_.airfoils[e.airfoil].at(phi - e.twist - inflow.pitch, reynolds, hint);
    }
  }
  warm.inflow_angle = phi;
  warm.polar_hint = hint;
  warm.valid = working;

  double a = terms.axial_induction;
  const double ap = terms.tangential_induction;
  warm.speed_ratio = lambda_r;
  warm.angle_per_speed_ratio = 0.0;
  if (warm.valid && phi > 0.0 && std::isfinite(warm.slope) && warm.slope != 0.0) {
    // At fixed φ only the last term of f depends on λ_r: ∂f/∂λ_r = cos φ (1 − k')/λ_r², and the
    // implicit function theorem gives dφ/dλ_r = −(∂f/∂λ_r)/(∂f/∂φ).
    const double kp = ap / (1.0 + ap);
    warm.angle_per_speed_ratio = -terms.cos_phi * (1.0 - kp) / (lambda_r * lambda_r * warm.slope);
  }
  PolarCoefficients coefficients = terms.coefficients;
  double sin_phi = terms.sin_phi, cos_phi = terms.cos_phi;
  if (options_.skewed_wake && inflow.skew_angle != 0.0) {
    const double chi = (1.0 + 0.6 * a) * inflow.skew_angle;
    a *= 1.0 + options_.skew_factor * e.distance / rotor_.tip_radius * std::tan(0.5 * chi) * inflow.cos_skew_azimuth;
    phi = std::atan2(vx * (1.0 - a), vy * (1.0 + ap));
    sin_phi = std::sin(phi);
    cos_phi = std::cos(phi);
    coefficients = rotor_.airfoils[e.airfoil].at(phi - e.twist - inflow.pitch, reynolds, hint);
  }
  out.axial_induction = a;
  out.tangential_induction = ap;
  out.inflow_angle = phi;
  out.angle_of_attack = phi - e.twist - inflow.pitch;
  set_loads(out, coefficients, q_chord, vx * (1.0 - a), vy * (1.0 + ap));
  remember_angle(warm, phi, sin_phi, cos_phi);
  return out;
}

ElementSolution BladeElementMomentum::solve_with_induction(std::size_t node, const ElementInflow& inflow,
                                                           double axial_induction, double tangential_induction,
                                                           const WarmStart& last) const {
  const Element& e = elements_[node];
  const Eigen::Vector3d relative = inflow.wind - inflow.element_velocity;
  const double vx = relative.x(), vy = -relative.y();
  ElementSolution out;
  out.axial_induction = axial_induction;
  out.tangential_induction = tangential_induction;
  const double wx = vx * (1.0 - axial_induction), wy = vy * (1.0 + tangential_induction);
  out.inflow_angle = angle_from(last, wx, wy);
  out.angle_of_attack = out.inflow_angle - e.twist - inflow.pitch;
  const double gap_tolerance = 1e-9 * rotor_.tip_radius;
  if ((options_.hub_loss && e.distance - rotor_.hub_radius <= gap_tolerance) ||
      (options_.tip_loss && rotor_.tip_radius - e.distance <= gap_tolerance)) {
    return out;  // as solve: no load where the Prandtl factor is 0
  }
  const double reynolds = std::sqrt(vx * vx + vy * vy) * e.chord / rotor_.kinematic_viscosity;
  std::size_t hint = last.polar_hint;
  const PolarCoefficients c = rotor_.airfoils[e.airfoil].at(out.angle_of_attack, reynolds, hint);
  set_loads(out, c, 0.5 * rotor_.air_density * e.chord, wx, wy);
  return out;
}

void BladeElementMomentum::solve_all(std::span<const ElementInflow> inflows, std::span<WarmStart> warm,
                                     std::span<ElementSolution> solutions) const {
  const std::size_t n = elements_.size();
  for (std::size_t i = 0; i < inflows.size(); ++i) solutions[i] = solve(i % n, inflows[i], warm[i]);
}

std::vector<ElementInflow> BladeElementMomentum::inflows(const OperatingPoint& point) const {
  const int blades = rotor_.blade_count;
  const double cone_c = std::cos(rotor_.precone);
  const double cone_s = std::sin(rotor_.precone);
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  const double speed = point.wind.norm();
  const Eigen::Vector3d in_plane = point.wind - point.wind.dot(axis) * axis;
  const double skew = speed > 0.0 ? std::atan2(in_plane.norm(), point.wind.dot(axis)) : 0.0;
  const Eigen::Vector3d skew_direction =
      in_plane.norm() > 0.0 ? Eigen::Vector3d(in_plane.normalized()) : Eigen::Vector3d::Zero();
  std::vector<ElementInflow> out;
  out.reserve(static_cast<std::size_t>(blades) * elements_.size());
  for (int b = 0; b < blades; ++b) {
    const double psi = point.azimuth + 2.0 * pi * b / blades;
    // Radial direction at azimuth ψ (ψ = 0 up, increasing with the rotation about +x) and the
    // direction of motion, then the coned element frame.
    const Eigen::Vector3d radial(0.0, -std::sin(psi), std::cos(psi));
    const Eigen::Vector3d motion = axis.cross(radial);
    const Eigen::Vector3d normal = cone_c * axis - cone_s * radial;
    const Eigen::Vector3d along = cone_c * radial + cone_s * axis;
    for (const Element& e : elements_) {
      out.push_back({.wind = Eigen::Vector3d(point.wind.dot(normal), point.wind.dot(motion), point.wind.dot(along)),
                     .element_velocity = Eigen::Vector3d(0.0, point.rotor_speed * e.radius, 0.0),
                     .pitch = point.pitch,
                     .skew_angle = skew,
                     .cos_skew_azimuth = radial.dot(skew_direction)});
    }
  }
  return out;
}

RotorLoads BladeElementMomentum::evaluate(const OperatingPoint& point, std::vector<WarmStart>& warm) const {
  const std::vector<ElementInflow> inflow = inflows(point);
  if (warm.size() != inflow.size()) warm.assign(inflow.size(), WarmStart{});
  RotorLoads loads;
  loads.elements.resize(inflow.size());
  solve_all(inflow, warm, loads.elements);
  // Trapezoids along the blade (node spans), as AeroDyn integrates its nodes' loads.
  const double cone = std::cos(rotor_.precone);
  const std::size_t n = elements_.size();
  for (std::size_t b = 0; b < static_cast<std::size_t>(rotor_.blade_count); ++b) {
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const ElementSolution& lo = loads.elements[b * n + k];
      const ElementSolution& hi = loads.elements[b * n + k + 1];
      const double ds = elements_[k + 1].distance - elements_[k].distance;
      loads.thrust += 0.5 * ds * cone * (lo.normal_force + hi.normal_force);
      loads.torque +=
          0.5 * ds * (lo.tangential_force * elements_[k].radius + hi.tangential_force * elements_[k + 1].radius);
    }
  }
  loads.power = loads.torque * point.rotor_speed;
  const double radius = rotor_.tip_radius * cone;
  const double speed = point.wind.norm();
  const double q_area = 0.5 * rotor_.air_density * pi * radius * radius * speed * speed;
  if (q_area > 0.0) {
    loads.thrust_coefficient = loads.thrust / q_area;
    loads.power_coefficient = loads.power / (q_area * speed);
  }
  return loads;
}

}  // namespace tdsim::aero
