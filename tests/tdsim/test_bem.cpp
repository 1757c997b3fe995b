// Blade-element momentum (tdsim/aero/bem.hpp): one element against its closed form and against the
// momentum balance, the rotor against a plain fixed-point BEM written here, the NREL 5 MW rotor
// against Jonkman et al. 2009 (NREL/TP-500-38060), warm starts, the skewed-wake option, and
// convergence over a grid of operating points. The rotor is the committed examples/nrel5mw/turbine.yaml.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "helpers.hpp"
#include "tdsim/aero/bem.hpp"

namespace {

using namespace tdsim::aero;
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;
constexpr double rpm = 2.0 * pi / 60.0;

const Rotor& nrel5mw() {
  static const Rotor rotor = read_rotor_file(test::source_dir() / "examples" / "nrel5mw" / "turbine.yaml");
  return rotor;
}

/// A rotor of one airfoil with constant coefficients (so the closed forms need no interpolation).
Rotor constant_polar_rotor(double cl, double cd) {
  Rotor rotor;
  rotor.blade_count = 3;
  rotor.hub_radius = 1.5;
  rotor.tip_radius = 63.0;
  rotor.hub_height = 90.0;
  rotor.nodes = {{.span = 0.0, .chord = 3.0, .twist = 0.0, .airfoil = 0},
                 {.span = 30.0, .chord = 3.0, .twist = 0.0, .airfoil = 0},
                 {.span = 61.5, .chord = 1.0, .twist = 0.0, .airfoil = 0}};
  PolarTable table{.reynolds = 1e6,
                   .user_property = 0.0,
                   .alpha = {-pi, pi},
                   .cl = {cl, cl},
                   .cd = {cd, cd},
                   .cm = {0.0, 0.0},
                   .has_cm = true};
  rotor.airfoils = {Airfoil{.name = "constant", .tables = {table}}};
  return rotor;
}

TEST(Bem, PolarInterpolationLinearAndWrapped) {
  const Airfoil& du40 = nrel5mw().airfoils[2];
  const PolarTable& t = du40.tables[0];
  std::size_t hint = 0;
  const double mid = 0.5 * (t.alpha[1] + t.alpha[2]);
  EXPECT_NEAR(du40.at(mid, 0.0, hint).cl, 0.5 * (t.cl[1] + t.cl[2]), 1e-14);
  EXPECT_NEAR(du40.at(mid, 0.0, hint).cm, 0.5 * (t.cm[1] + t.cm[2]), 1e-14);
  std::size_t other = 100;
  EXPECT_NEAR(du40.at(0.1 + 2.0 * pi, 0.0, other).cl, du40.at(0.1, 0.0, hint).cl, 1e-12);
  EXPECT_NEAR(du40.at(0.1 - 4.0 * pi, 0.0, other).cd, du40.at(0.1, 0.0, hint).cd, 1e-12);
  EXPECT_NEAR(wrap_angle(3.0 * pi / 2.0), -pi / 2.0, 1e-15);
}

// Two tables, interpolated linearly in ln Re.
TEST(Bem, PolarInterpolationInReynolds) {
  PolarTable low{.reynolds = 1e5,
                 .user_property = 0.0,
                 .alpha = {-pi, pi},
                 .cl = {0.5, 0.5},
                 .cd = {0.1, 0.1},
                 .cm = {0.0, 0.0},
                 .has_cm = true};
  PolarTable high = low;
  high.reynolds = 1e7;
  high.cl = {1.5, 1.5};
  const Airfoil a{.name = "two", .tables = {low, high}};
  std::size_t hint = 0;
  EXPECT_NEAR(a.at(0.0, 1e6, hint).cl, 1.0, 1e-14);
  EXPECT_NEAR(a.at(0.0, 1e9, hint).cl, 1.5, 1e-14);
  EXPECT_NEAR(a.at(0.0, 1e3, hint).cl, 0.5, 1e-14);
}

// Ning 2014 written out for one element at a given φ: σ' = Bc/(2πr), F = F_tip F_hub,
// k = σ' c_n / (4 F sin²φ), k' = σ' c_t / (4 F sin φ cos φ), a = k/(1+k), residual
// sin φ/(1 − a) − cos φ (1 − k')/λ_r.
TEST(Bem, ResidualClosedForm) {
  const BladeElementMomentum bem(constant_polar_rotor(0.8, 0.02));
  const double phi = 0.2, vx = 10.0, vy = 40.0;
  std::size_t hint = 0;
  const ResidualTerms t = bem.residual(1, phi, vx, vy, 0.0, hint);
  const double s = std::sin(phi), c = std::cos(phi), r = 31.5;
  const double sigma = 3.0 * 3.0 / (2.0 * pi * r);
  const double f_tip = 2.0 / pi * std::acos(std::exp(-1.5 * (63.0 - r) / (r * s)));
  const double f_hub = 2.0 / pi * std::acos(std::exp(-1.5 * (r - 1.5) / (1.5 * s)));
  const double F = f_tip * f_hub;
  const double k = sigma * 0.8 * c / (4.0 * F * s * s);  // drag out of the induction (AeroDyn's AIDrag False)
  const double kp = sigma * 0.8 * s / (4.0 * F * s * c);
  ASSERT_LT(k, 2.0 / 3.0);
  EXPECT_NEAR(t.loss_factor, F, 1e-14);
  EXPECT_NEAR(t.axial_induction, k / (1.0 + k), 1e-14);
  EXPECT_NEAR(t.tangential_induction, kp / (1.0 - kp), 1e-14);
  EXPECT_NEAR(t.residual, s / (1.0 - k / (1.0 + k)) - c / (vy / vx) * (1.0 - kp), 1e-14);

  // At φ = 0.1 the element is in Buhl's region (k > 2/3): a = (g1 − √g2)/g3 (Ning 2014),
  // and the tip factor's exponent (15) takes the series branch of acos.
  const double phi2 = 0.1, s2 = std::sin(phi2), c2 = std::cos(phi2);
  const ResidualTerms high = bem.residual(1, phi2, vx, vy, 0.0, hint);
  const double F2 = 2.0 / pi * std::acos(std::exp(-1.5 * (63.0 - r) / (r * s2)));
  const double k2 = sigma * 0.8 * c2 / (4.0 * F2 * s2 * s2);
  ASSERT_GT(k2, 2.0 / 3.0);
  const double g1 = 2.0 * F2 * k2 - (10.0 / 9.0 - F2);
  const double g2 = 2.0 * F2 * k2 - F2 * (4.0 / 3.0 - F2);
  const double g3 = 2.0 * F2 * k2 - (25.0 / 9.0 - 2.0 * F2);
  EXPECT_NEAR(high.loss_factor, F2, 1e-15);
  EXPECT_NEAR(high.axial_induction, (g1 - std::sqrt(g2)) / g3, 1e-13);
  EXPECT_GT(high.axial_induction, 0.4);
}

// At the solution, without losses and with drag in the induction, the blade-element loads equal the
// momentum balance of the annulus (Ning 2014): B N' = 4π r ρ V_x² a (1 − a) and
// B T' = 4π r ρ V_x (1 − a) V_y a'; and the residual is zero there.
TEST(Bem, ElementLoadsEqualTheMomentumBalance) {
  const BladeElementMomentum bem(constant_polar_rotor(0.8, 0.02),
                                 {.tip_loss = false, .hub_loss = false, .drag_in_induction = true});
  const double vx = 10.0, vy = 40.0, r = 31.5, rho = 1.225;
  WarmStart warm;
  const ElementSolution e = bem.solve(1,
                                      {.wind = {vx, 0.0, 0.0},
                                       .element_velocity = {0.0, vy, 0.0},
                                       .pitch = 0.0,
                                       .skew_angle = 0.0,
                                       .cos_skew_azimuth = 0.0},
                                      warm);
  std::size_t hint = 0;
  EXPECT_LT(std::abs(bem.residual(1, e.inflow_angle, vx, vy, 0.0, hint).residual), 1e-9);
  ASSERT_LT(e.axial_induction, 0.4);
  const double a = e.axial_induction, ap = e.tangential_induction;
  EXPECT_NEAR(std::tan(e.inflow_angle), vx * (1.0 - a) / (vy * (1.0 + ap)), 1e-10);
  EXPECT_NEAR(3.0 * e.normal_force, 4.0 * pi * r * rho * vx * vx * a * (1.0 - a), 1e-9 * e.normal_force);
  EXPECT_NEAR(3.0 * e.tangential_force, 4.0 * pi * r * rho * vx * (1.0 - a) * vy * ap, 1e-9 * e.tangential_force);
  EXPECT_NEAR(e.relative_speed, std::hypot(vx * (1.0 - a), vy * (1.0 + ap)), 1e-12);
  EXPECT_NEAR(e.normal_force,
              0.5 * rho * e.relative_speed * e.relative_speed * 3.0 *
                  (0.8 * std::cos(e.inflow_angle) + 0.02 * std::sin(e.inflow_angle)),
              1e-9);
}

/// The reference: classic fixed-point BEM (a, a' iterated with relaxation), Buhl's correction in its
/// thrust-coefficient form C_T > 0.96 F (Buhl 2005, NREL/TP-500-36834), the same losses and polars.
struct FixedPointResult {
  double thrust = 0.0;
  double torque = 0.0;
};

FixedPointResult fixed_point_bem(const Rotor& rotor, double wind, double omega, double pitch) {
  const double cone = std::cos(rotor.precone);
  const int B = rotor.blade_count;
  std::vector<double> normal, tangential, distance;
  for (const BladeNode& node : rotor.nodes) {
    const double s_apex = rotor.hub_radius + node.span;
    const double r = s_apex * cone;
    distance.push_back(s_apex);
    const double vx = wind * cone, vy = omega * r;
    const double sigma = B * node.chord / (2.0 * pi * r);
    const Airfoil& foil = rotor.airfoils[node.airfoil];
    const double reynolds = std::hypot(vx, vy) * node.chord / rotor.kinematic_viscosity;
    double a = 0.0, ap = 0.0, phi = 0.0;
    PolarCoefficients coef;
    const bool at_edge = s_apex - rotor.hub_radius < 1e-6 || rotor.tip_radius - s_apex < 1e-6;
    for (int it = 0; it < 5000 && !at_edge; ++it) {
      phi = std::atan2(vx * (1.0 - a), vy * (1.0 + ap));
      std::size_t hint = 0;
      coef = foil.at(phi - node.twist - pitch, reynolds, hint);
      const double s = std::sin(phi), c = std::cos(phi);
      const double F = 2.0 / pi * std::acos(std::exp(-0.5 * B * (rotor.tip_radius - s_apex) / (s_apex * s))) * 2.0 /
                       pi * std::acos(std::exp(-0.5 * B * (s_apex - rotor.hub_radius) / (rotor.hub_radius * s)));
      const double cn = coef.cl * c, ct = coef.cl * s;
      const double ct_local = sigma * (1.0 - a) * (1.0 - a) * cn / (s * s);
      double a_new = 1.0 / (1.0 + 4.0 * F * s * s / (sigma * cn));
      if (ct_local > 0.96 * F) {
        a_new = (18.0 * F - 20.0 - 3.0 * std::sqrt(ct_local * (50.0 - 36.0 * F) + 12.0 * F * (3.0 * F - 4.0))) /
                (36.0 * F - 50.0);
      }
      const double ap_new = 1.0 / (4.0 * F * s * c / (sigma * ct) - 1.0);
      if (std::abs(a_new - a) < 1e-13 && std::abs(ap_new - ap) < 1e-13) break;
      a += 0.2 * (a_new - a);
      ap += 0.2 * (ap_new - ap);
    }
    const double w2 = std::pow(vx * (1.0 - a), 2) + std::pow(vy * (1.0 + ap), 2);
    const double q = 0.5 * rotor.air_density * w2 * node.chord;
    const double s = std::sin(phi), c = std::cos(phi);
    normal.push_back(at_edge ? 0.0 : q * (coef.cl * c + coef.cd * s));
    tangential.push_back(at_edge ? 0.0 : q * (coef.cl * s - coef.cd * c) * r);
  }
  FixedPointResult out;
  for (std::size_t k = 0; k + 1 < normal.size(); ++k) {
    const double ds = distance[k + 1] - distance[k];
    out.thrust += B * 0.5 * ds * cone * (normal[k] + normal[k + 1]);
    out.torque += B * 0.5 * ds * (tangential[k] + tangential[k + 1]);
  }
  return out;
}

OperatingPoint axial(double wind, double omega, double pitch = 0.0) {
  return {.wind = {wind, 0.0, 0.0}, .rotor_speed = omega, .pitch = pitch, .azimuth = 0.0};
}

TEST(Bem, RotorAgainstFixedPointBem) {
  const BladeElementMomentum bem(nrel5mw());
  std::vector<WarmStart> warm;
  const RotorLoads loads = bem.evaluate(axial(8.0, 9.2 * rpm), warm);
  const FixedPointResult reference = fixed_point_bem(nrel5mw(), 8.0, 9.2 * rpm, 0.0);
  EXPECT_NEAR(loads.thrust, reference.thrust, 1e-6 * reference.thrust);
  EXPECT_NEAR(loads.torque, reference.torque, 1e-6 * reference.torque);
  EXPECT_NEAR(loads.power, loads.torque * 9.2 * rpm, 1e-9 * loads.power);
}

// Jonkman et al. 2009, fig. 9-1 (from WT_Perf on these blades and polars): maximum C_p 0.482 at
// tip-speed ratio 7.55, pitch 0.
TEST(Bem, PeakPowerCoefficientOfTheNrel5mw) {
  const BladeElementMomentum bem(nrel5mw());
  std::vector<WarmStart> warm;
  double best_cp = 0.0, best_tsr = 0.0;
  for (double tsr = 5.0; tsr <= 10.0 + 1e-9; tsr += 0.05) {
    const double cp = bem.evaluate(axial(8.0, tsr * 8.0 / 63.0), warm).power_coefficient;
    if (cp > best_cp) {
      best_cp = cp;
      best_tsr = tsr;
    }
  }
  EXPECT_NEAR(best_cp, 0.482, 0.01);
  EXPECT_NEAR(best_tsr, 7.55, 0.4);
}

// Rated point of Jonkman et al. 2009, 11.4 m/s, 12.1 rpm, pitch 0: 5 MW electrical at the 94.4 %
// generator efficiency (ch. 5) is 5.30 MW of rotor power; the steady-state rotor thrust (ch. 9,
// fig. 9-3) peaks there, between 0.7 and 0.8 MN.
TEST(Bem, RatedPointOfTheNrel5mw) {
  const BladeElementMomentum bem(nrel5mw());
  std::vector<WarmStart> warm;
  const RotorLoads loads = bem.evaluate(axial(11.4, 12.1 * rpm), warm);
  EXPECT_NEAR(loads.power, 5.30e6, 0.35e6);
  EXPECT_GT(loads.thrust, 700e3);
  EXPECT_LT(loads.thrust, 830e3);
}

// A warm start from the last solution gives the cold solution, in one or two residuals per
// element for a time step's change of the inflow (here 1 mm/s of wind, 0.001 rpm).
TEST(Bem, WarmStartMatchesColdSolve) {
  const BladeElementMomentum bem(nrel5mw());
  std::vector<WarmStart> warm;
  bem.evaluate(axial(8.0, 9.2 * rpm), warm);
  bem.evaluate(axial(8.001, 9.201 * rpm), warm);  // the slopes of a warm solve
  const RotorLoads warm_loads = bem.evaluate(axial(8.002, 9.202 * rpm), warm);
  std::vector<WarmStart> cold;
  const RotorLoads cold_loads = bem.evaluate(axial(8.002, 9.202 * rpm), cold);
  int warm_evaluations = 0, cold_evaluations = 0;
  for (std::size_t i = 0; i < warm_loads.elements.size(); ++i) {
    EXPECT_NEAR(warm_loads.elements[i].inflow_angle, cold_loads.elements[i].inflow_angle, 2e-8) << i;
    warm_evaluations += warm_loads.elements[i].residual_evaluations;
    cold_evaluations += cold_loads.elements[i].residual_evaluations;
  }
  EXPECT_NEAR(warm_loads.thrust, cold_loads.thrust, 1e-6 * cold_loads.thrust);
  EXPECT_LE(warm_evaluations, 2 * static_cast<int>(warm_loads.elements.size()));
  EXPECT_LT(warm_evaluations * 3, cold_evaluations);
}

// AeroDyn's skewed wake (Pitt–Peters): a_skew = a (1 + 15π/32 (r/R) tan(χ/2) cos ψ), χ = (1 + 0.6 a) χ0,
// ψ from the disc's most downwind position; with 20° yaw the blade pointing into +y (where the
// in-plane wind goes) has cos ψ = 1.
TEST(Bem, SkewedWakeCorrection) {
  BemOptions skewed;
  skewed.skewed_wake = true;
  const BladeElementMomentum plain(nrel5mw());
  const BladeElementMomentum with_skew(nrel5mw(), skewed);
  const double yaw = 20.0 * deg;
  const OperatingPoint point{.wind = {8.0 * std::cos(yaw), 8.0 * std::sin(yaw), 0.0},
                             .rotor_speed = 9.2 * rpm,
                             .pitch = 0.0,
                             .azimuth = -pi / 2.0};
  const std::vector<ElementInflow> inflows = plain.inflows(point);
  EXPECT_NEAR(inflows[0].skew_angle, yaw, 1e-12);
  EXPECT_NEAR(inflows[0].cos_skew_azimuth, 1.0, 1e-12);
  std::vector<WarmStart> w1, w2;
  const RotorLoads a0 = plain.evaluate(point, w1);
  const RotorLoads a1 = with_skew.evaluate(point, w2);
  const std::size_t n = plain.node_count();
  for (std::size_t i = 0; i < inflows.size(); ++i) {
    const double a = a0.elements[i].axial_induction;
    const double r_over_R = (1.5 + nrel5mw().nodes[i % n].span) / 63.0;
    const double chi = (1.0 + 0.6 * a) * yaw;
    const double expected = a * (1.0 + 15.0 * pi / 32.0 * r_over_R * std::tan(chi / 2.0) * inflows[i].cos_skew_azimuth);
    EXPECT_NEAR(a1.elements[i].axial_induction, expected, 1e-12) << i;
  }
  EXPECT_GT(a1.elements[10].axial_induction, a0.elements[10].axial_induction);  // blade 1, downwind side
}

// Every element converges (residual zero at the returned φ) over idling, optimal, stalled and
// feathered operating points, including the high-induction and propeller-brake regions.
TEST(Bem, ConvergesOverOperatingPoints) {
  const BladeElementMomentum bem(nrel5mw());
  int high_induction = 0;
  for (double wind : {3.0, 8.0, 11.4, 25.0}) {
    for (double omega_rpm : {2.0, 9.2, 12.1, 20.0}) {
      for (double pitch_deg : {-5.0, 0.0, 10.0, 25.0, 90.0}) {
        std::vector<WarmStart> warm;
        const RotorLoads loads = bem.evaluate(axial(wind, omega_rpm * rpm, pitch_deg * deg), warm);
        ASSERT_TRUE(std::isfinite(loads.thrust) && std::isfinite(loads.torque)) << wind << " " << omega_rpm;
        const std::size_t n = bem.node_count();
        for (std::size_t k = 1; k + 1 < n; ++k) {
          const ElementSolution& e = loads.elements[k];
          const double r = (1.5 + nrel5mw().nodes[k].span) * std::cos(nrel5mw().precone);
          std::size_t hint = 0;
          const double f = bem.residual(k, e.inflow_angle, wind * std::cos(nrel5mw().precone), omega_rpm * rpm * r,
                                        pitch_deg * deg, hint)
                               .residual;
          EXPECT_LT(std::abs(f), 1e-8) << wind << " m/s " << omega_rpm << " rpm " << pitch_deg << " deg node " << k;
          if (e.axial_induction > 0.4) ++high_induction;
        }
      }
    }
  }
  EXPECT_GT(high_induction, 0);
}

}  // namespace
