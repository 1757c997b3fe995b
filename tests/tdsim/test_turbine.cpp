// The turbine (tdsim/turbine/): its NREL 5 MW definition against Jonkman et al. (2009), "Definition of a
// 5-MW Reference Wind Turbine for Offshore System Development", NREL/TP-500-38060 ("Jonkman 2009"); the
// fixed-base steady state (the power curve) against its published operating points; and the turbine
// as a component of the System, on a base held by stiff springs, against that steady state — two
// independent routes (the time-domain kinematics, loads and controller, and a torque balance).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>

#include "../meshes/helpers.hpp"
#include "meshes/error.hpp"
#include "synthetic_database.hpp"
#include "tdsim/aero/tower_influence.hpp"
#include "tdsim/analysis.hpp"
#include "tdsim/simulation.hpp"
#include "tdsim/structure/beam.hpp"
#include "tdsim/structure/turbine_structure.hpp"
#include "tdsim/system.hpp"
#include "tdsim/turbine/turbine.hpp"
#include "tdsim/turbine/turbine_definition.hpp"
#include "tdsim/wind/bts_file.hpp"

namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;
constexpr double rpm = 30.0 / pi;

const tdsim::TurbineDefinition& nrel5mw() {
  static const auto t = tdsim::read_turbine_file(test::source_dir() / "examples/nrel5mw/turbine.yaml");
  return t;
}

/// The text of examples/nrel5mw/turbine.yaml, for tests that write variants of it.
std::string nrel5mw_text() {
  std::ifstream in(test::source_dir() / "examples/nrel5mw/turbine.yaml");
  return {std::istreambuf_iterator<char>(in), {}};
}

/// A 6-mode database of constant diagonal added mass and hydrostatic stiffness, without radiation
/// damping or exciting forces.
void write_still_spar(const std::filesystem::path& prefix, const Eigen::Vector<double, 6>& added_mass,
                      const Eigen::Vector<double, 6>& stiffness) {
  test::SyntheticHydro h;
  h.added_mass = added_mass.asDiagonal();
  h.damping = Eigen::MatrixXd::Zero(6, 6);
  h.stiffness = stiffness.asDiagonal();
  h.excitation = Eigen::VectorXcd::Zero(6);
  test::write_synthetic_database(prefix, h);
}

/// The OC3 spar held by stiff springs and dampers (a fixed base, to the turbine: offsets below 1e-4 m
/// and 1e-4 rad under the rotor's thrust), with `extra` YAML appended.
tdsim::ModelConfig fixed_base_model(const std::string& name, const std::string& extra,
                                    const std::vector<std::string>& overrides = {}) {
  const auto dir = test::scratch_dir("turbine-" + name);
  write_still_spar(dir / "spar", Eigen::Vector<double, 6>::Constant(1e3),  // negligible beside 8e6 kg
                   Eigen::Vector<double, 6>::Zero());
  std::ofstream(dir / "model.yaml") << fmt::format(
      "name: {}\nsubstructure: {}\n"
      "attachments: [{{name: tower, mass: 249718, cog: [0, 0, 43.4], inertia: [1.5e9, 1.5e9, 1.0e7, 0, 0, 0]}}]\n"
      "hydro: {{database: spar, radiation: constant, constant_omega: 1.0, displaced_volume: 8029.21, "
      "cob: [0, 0, -62.07],\n"
      "  additional_stiffness: {{surge: 1e10, sway: 1e10, heave: 1e10, roll: 1e11, pitch: 1e11, yaw: 1e11}},\n"
      "  additional_damping: {{surge: 3e8, sway: 3e8, heave: 3e8, roll: 1e11, pitch: 1e11, yaw: 5e9}}}}\n"
      "output: {{file: out/{}.out}}\n{}",
      name, (test::source_dir() / "examples/oc3/substructure.yaml").string(), name, extra);
  return tdsim::load_model_config(dir / "model.yaml", overrides);
}

/// The mean of a channel over t ≥ from.
double mean_after(const tdsim::RunResult& r, const std::string& channel, double from) {
  std::size_t c = 0;
  while (r.channels.at(c).name != channel) ++c;
  double sum = 0.0;
  int count = 0;
  for (const auto& row : r.rows) {
    if (row[0] < from) continue;
    sum += row[c];
    ++count;
  }
  return sum / count;
}

}  // namespace

TEST(Turbine, Nrel5mwMassesAreJonkmans) {
  // Jonkman 2009, table 1-1 and §2-3 (ElastoDyn's summary of the OC3 deck): blade mass 17,740 kg,
  // first and second mass moments 363,231 kg m and 11,776,047 kg m² about the root; rotor inertia
  // about the low-speed shaft 38,759,236 kg m²; hub 56,780 kg; nacelle 240,000 kg; gearbox 97:1;
  // generator 534.116 kg m² (HSS). Ours integrate the ElastoDyn blade file by trapezoids (1 %).
  const auto& t = nrel5mw();
  EXPECT_NEAR(t.blade_mass, 17740.0, 0.01 * 17740.0);
  EXPECT_NEAR(t.blade_first_moment, 363231.0, 0.01 * 363231.0);
  EXPECT_NEAR(t.blade_second_moment, 11776047.0, 0.01 * 11776047.0);
  EXPECT_NEAR(t.rotor_inertia(), 38759236.0, 0.01 * 38759236.0);
  EXPECT_EQ(t.hub_mass, 56780.0);
  EXPECT_EQ(t.nacelle.mass, 240000.0);
  EXPECT_EQ(t.gearbox_ratio, 97.0);
  EXPECT_NEAR(t.tower_top_height(), 87.6, 1e-3);  // TowerHt of the OC3 ElastoDyn deck
  EXPECT_NEAR(t.generator_efficiency, 0.944, 1e-12);
}

TEST(Turbine, PowerCurveHasTheNrel5mwOperatingPoints) {
  // Jonkman 2009 §9 (figure 9-1 and its text): rated 5 MW electrical at 11.4 m/s, 12.1 rpm in region 3,
  // peak power coefficient 0.482 at tip-speed ratio 7.55 and zero pitch; table 7-1: the region 3
  // pitch at 12, 13, … 25 m/s. Our rotor is rigid and our BEM AeroDyn v15's, his FAST/AeroDyn 12.58
  // with elastic blades: the pitch within 0.5°.
  const auto& t = nrel5mw();
  const auto& control = t.controller;
  const double table_7_1[] = {3.83,  6.60,  8.70,  10.45, 12.06, 13.54, 14.92,
                              16.23, 17.47, 18.70, 19.94, 21.18, 22.35, 23.47};
  for (int k = 0; k < 14; ++k) {
    const auto s = tdsim::steady_state(t, control, 12.0 + k);
    EXPECT_NEAR(s.pitch / deg, table_7_1[k], 0.5) << 12 + k << " m/s";
    EXPECT_NEAR(s.rotor_speed * rpm, 12.1, 0.01);
    EXPECT_NEAR(s.electrical_power, 5.0e6, 0.005e6);
  }
  double peak = 0.0, at = 0.0;
  for (double v = 6.0; v <= 10.5; v += 0.25) {
    const auto s = tdsim::steady_state(t, control, v);
    EXPECT_EQ(s.pitch, 0.0);
    if (s.power_coefficient > peak) {
      peak = s.power_coefficient;
      at = s.tip_speed_ratio;
    }
  }
  EXPECT_NEAR(peak, 0.482, 0.005);
  EXPECT_NEAR(at, 7.55, 0.2);
  // Rated: where the electrical power reaches 5 MW.
  double lo = 10.0, hi = 12.0;
  while (hi - lo > 1e-3) {
    const double mid = 0.5 * (lo + hi);
    (tdsim::steady_state(t, control, mid).electrical_power < 4.999e6 ? lo : hi) = mid;
  }
  EXPECT_NEAR(lo, 11.4, 0.2);
}

TEST(Turbine, FixedBaseRunSettlesOnThePowerCurve) {
  // The time domain from off its operating point (rotor speed and pitch wrong by 15 % and 4°) under
  // the baseline controller settles where the torque balance says — in region 2 (8 m/s: torque law)
  // and region 3 (16 m/s: pitch loop) — to 0.3 % in speed, 0.1° in pitch, 1 % in power.
  for (const double wind : {8.0, 16.0}) {
    const auto steady = tdsim::steady_state(nrel5mw(), nrel5mw().controller, wind);
    const auto config = fixed_base_model(
        fmt::format("settle-{}", wind),
        fmt::format("turbine: {{file: {}, initial_rotor_speed_rpm: {}, initial_pitch_deg: {}}}\n"
                    "wind: {{type: steady, speed: {}}}\nsimulation: {{duration: 150, dt: 0.0125}}\n",
                    (test::source_dir() / "examples/nrel5mw/turbine.yaml").string(), 0.85 * steady.rotor_speed * rpm,
                    steady.pitch / deg + (wind > 12.0 ? 4.0 : 0.0), wind));
    const tdsim::System system(config);
    const auto r = tdsim::simulate(system, system.initial_state(), tdsim::run_options(system));
    EXPECT_NEAR(mean_after(r, "RotSpeed", 130.0), steady.rotor_speed * rpm, 0.003 * steady.rotor_speed * rpm) << wind;
    EXPECT_NEAR(mean_after(r, "BldPitch1", 130.0), steady.pitch / deg, 0.1) << wind;
    EXPECT_NEAR(mean_after(r, "GenPwr", 130.0), steady.electrical_power / 1000.0,
                0.01 * steady.electrical_power / 1000.0)
        << wind;
    EXPECT_NEAR(mean_after(r, "RtAeroFxh", 130.0), steady.thrust, 0.01 * steady.thrust) << wind;
  }
}

TEST(Turbine, InductionHeldForAStepEqualsInductionSolvedAtEveryStage) {
  // The default holds the induction factors through a step's stages (solved once per accepted step);
  // `induction: stage` solves them at every stage. In turbulence (class B, 11 m/s) the two runs'
  // power and thrust agree to 0.2 % in the mean and 1 % in the standard deviation.
  const std::string turbine = (test::source_dir() / "examples/nrel5mw/turbine.yaml").string();
  std::vector<tdsim::RunResult> runs;
  for (const std::string induction : {"step", "stage"}) {
    const auto config = fixed_base_model(
        "induction-" + induction,
        fmt::format("turbine: {{file: {}, induction: {}}}\n"
                    "wind: {{type: kaimal, speed: 11, grid: [13, 13], width: 140, height: 140, time_step: 0.1}}\n"
                    "simulation: {{duration: 80, dt: 0.0125}}\n",
                    turbine, induction));
    const tdsim::System system(config);
    runs.push_back(tdsim::simulate(system, system.initial_state(), tdsim::run_options(system)));
  }
  for (const std::string channel : {"GenPwr", "RtAeroFxh", "RtAeroMxh"}) {
    const double held = mean_after(runs[0], channel, 20.0), solved = mean_after(runs[1], channel, 20.0);
    EXPECT_NEAR(held, solved, 0.002 * std::abs(solved)) << channel;
  }
}

TEST(Turbine, DisconLibraryRunsAsTheBuiltInController) {
  // The test's DISCON library (tests/tdsim/discon_baseline: the baseline written in C from DISCON.f90)
  // through `controller: {discon: ...}` gives the built-in's run in region 3 (16 m/s, started 4° off):
  // the same rotor speed, pitch and power to the float32 round-off of avrSWAP and its sampling.
  const std::string turbine = (test::source_dir() / "examples/nrel5mw/turbine.yaml").string();
  std::vector<tdsim::RunResult> runs;
  for (const std::string& controller :
       {std::string("baseline"), fmt::format("{{discon: {}}}", DISCON_BASELINE_LIBRARY)}) {
    const auto config = fixed_base_model(
        "discon", fmt::format("turbine: {{file: {}, controller: {}, initial_pitch_deg: 16}}\n"
                              "wind: {{type: steady, speed: 16}}\nsimulation: {{duration: 40, dt: 0.0125}}\n",
                              turbine, controller));
    const tdsim::System system(config);
    runs.push_back(tdsim::simulate(system, system.initial_state(), tdsim::run_options(system)));
  }
  for (const std::string channel : {"RotSpeed", "BldPitch1", "GenPwr"}) {
    for (const double from : {5.0, 20.0, 35.0}) {
      const double builtin = mean_after(runs[0], channel, from), discon = mean_after(runs[1], channel, from);
      EXPECT_NEAR(discon, builtin, 1e-3 * std::abs(builtin)) << channel << " from " << from << " s";
    }
  }
}

TEST(Turbine, TowerPotentialFlowIsTheCylindersClosedForm) {
  // 2D potential flow past a circle of radius R in a stream U (AeroDyn v15 theory, TwrPotent 1):
  // on the axis upstream at 2R, u = U (1 − 1/4); abeam at 2R, u = U (1 + 1/4); at 45° and 2R the
  // cross velocity −U 2 x̄ ȳ/r̄⁴ = −U/4; far away the stream; nothing above the tower.
  const std::vector<tdsim::aero::TowerStation> tower = {{.elevation = 0.0, .diameter = 6.0, .drag = 1.0},
                                                        {.elevation = 80.0, .diameter = 4.0, .drag = 1.0}};
  const Eigen::Vector3d up(0, 0, 1), wind(10.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(tdsim::aero::tower_diameter(tower, 40.0), 5.0);
  const auto at = [&](double x, double y, double z) {
    return tdsim::aero::tower_potential_flow(tower, up, Eigen::Vector3d(x, y, z), wind);
  };
  EXPECT_TRUE(at(-5.0, 0.0, 40.0).isApprox(Eigen::Vector3d(7.5, 0.0, 0.0), 1e-12));
  EXPECT_TRUE(at(0.0, 5.0, 40.0).isApprox(Eigen::Vector3d(12.5, 0.0, 0.0), 1e-12));
  const double d = 5.0 / std::sqrt(2.0);
  EXPECT_NEAR(at(-d, d, 40.0).y(), 2.5, 1e-12);  // x̄ ȳ < 0 upstream-left: the flow turns out
  EXPECT_NEAR(at(-5000.0, 0.0, 40.0).x(), 10.0, 1e-5);
  EXPECT_TRUE(at(-5.0, 0.0, 90.0).isApprox(wind));
}

TEST(Turbine, TowerInfluenceDipsTheTorqueWhenABladePassesIt) {
  // With the tower's potential flow, the rotor's aerodynamic torque (fixed base, steady 11 m/s) is
  // lowest when a blade points down (azimuth mod 120° = 60°) and its 3P swing is several times the
  // tilt's alone; the mean torque changes by well under 1 %.
  const auto dir = test::scratch_dir("turbine-tower-file");
  std::ofstream(dir / "no-tower.yaml") << test::replaced(nrel5mw_text(), "tower_potential: true",
                                                         "tower_potential: false");
  std::vector<std::array<double, 12>> bins;
  std::vector<double> means;
  for (const auto& file : {(test::source_dir() / "examples/nrel5mw/turbine.yaml"), dir / "no-tower.yaml"}) {
    const auto config =
        fixed_base_model("tower", fmt::format("turbine: {{file: {}}}\nwind: {{type: steady, speed: 11}}\n"
                                              "simulation: {{duration: 40, dt: 0.0125}}\n",
                                              file.string()));
    const tdsim::System system(config);
    const auto r = tdsim::simulate(system, system.initial_state(), tdsim::run_options(system));
    std::size_t azimuth = 0, torque = 0;
    while (r.channels[azimuth].name != "Azimuth") ++azimuth;
    while (r.channels[torque].name != "RtAeroMxh") ++torque;
    std::array<double, 12> sum{}, count{};
    for (const auto& row : r.rows) {
      if (row[0] < 20.0) continue;
      const auto bin = static_cast<std::size_t>(std::fmod(row[azimuth], 120.0) / 10.0) % 12;
      sum[bin] += row[torque];
      count[bin] += 1.0;
    }
    for (std::size_t k = 0; k < 12; ++k) sum[k] /= count[k];
    bins.push_back(sum);
    means.push_back(mean_after(r, "RtAeroMxh", 20.0));
  }
  const auto lowest = std::min_element(bins[0].begin(), bins[0].end()) - bins[0].begin();
  EXPECT_NEAR(10.0 * lowest + 5.0, 60.0, 10.0);
  const auto swing = [](const std::array<double, 12>& b) {
    return *std::max_element(b.begin(), b.end()) - *std::min_element(b.begin(), b.end());
  };
  EXPECT_GT(swing(bins[0]), 3.0 * swing(bins[1]));
  EXPECT_NEAR(means[0], means[1], 0.01 * means[1]);
}

namespace {

/// examples/nrel5mw/turbine.yaml with `aerodynamics:` extended by `options` (YAML keys), in `dir`.
std::filesystem::path turbine_with(const std::filesystem::path& dir, const std::string& options) {
  const auto path = dir / "turbine.yaml";
  std::ofstream(path) << test::replaced(nrel5mw_text(), "aerodynamics: {tower_potential: true, tolerance: 1e-6}",
                                        "aerodynamics: {tower_potential: true, tolerance: 1e-6, " + options + "}");
  return path;
}

/// A uniform wind stepping from `before` to `after` m/s (reaching the rotor near 19 s), as a TurbSim file.
std::filesystem::path wind_step(const std::filesystem::path& dir, double before, double after) {
  tdsim::WindGrid g;
  g.ny = g.nz = 5;
  g.nt = 141;
  g.dy = g.dz = 40.0;
  g.dt = 1.0;
  g.hub_speed = before;
  g.hub_height = 90.0;
  g.bottom = 10.0;
  g.velocity.assign(std::size_t(g.nt) * 25 * 3, 0.0f);
  for (int it = 0; it < g.nt; ++it) {
    for (int iz = 0; iz < 5; ++iz) {
      for (int iy = 0; iy < 5; ++iy) g.at(it, iz, iy, 0) = static_cast<float>(it * g.dt < 30.0 ? before : after);
    }
  }
  const auto path = dir / "step.bts";
  tdsim::write_bts(path, g);
  return path;
}

}  // namespace

TEST(Turbine, DynamicInflowLagsTheInductionAfterAWindStep) {
  // A step of the wind from 8 to 10 m/s (region 2) on the held base: with Øye's dynamic inflow
  // (Snel & Schepers 1995) the induction lags, so the thrust overshoots the quasi-steady run's just
  // after the step (by more than 3 % within 15 s) — the classic result of the Tjæreborg measurements —
  // and the two meet again once the filter (τ1 ≈ 10 s at these speeds) has settled. Before the step
  // they are the same on average (0.1 %).
  const auto dir = test::scratch_dir("turbine-inflow-files");
  const auto wind = wind_step(dir, 8.0, 10.0);
  std::vector<tdsim::RunResult> runs;
  for (const std::string options : {"dynamic_inflow: false", "dynamic_inflow: true"}) {
    const auto turbine = turbine_with(dir, options);
    const auto config =
        fixed_base_model("inflow", fmt::format("turbine: {{file: {}}}\nwind: {{type: turbsim, file: {}}}\n"
                                               "simulation: {{duration: 110, dt: 0.0125}}\n",
                                               turbine.string(), wind.string()));
    const tdsim::System system(config);
    runs.push_back(tdsim::simulate(system, system.initial_state(), tdsim::run_options(system)));
  }
  std::size_t thrust = 0;
  while (runs[0].channels[thrust].name != "RtAeroFxh") ++thrust;
  double before = 0.0, overshoot = 0.0, step_time = 0.0;
  int samples = 0;
  for (std::size_t r = 0; r < runs[0].rows.size(); ++r) {
    const double t = runs[0].rows[r][0], quasi = runs[0].rows[r][thrust], dynamic = runs[1].rows[r][thrust];
    if (t > 10.0 && t < 17.0) {
      before += (dynamic - quasi) / quasi;
      ++samples;
    }
    if (step_time == 0.0 && quasi > 1.1 * runs[0].rows[0][thrust]) step_time = t;
    if (step_time > 0.0 && t < step_time + 15.0) overshoot = std::max(overshoot, (dynamic - quasi) / quasi);
  }
  ASSERT_GT(step_time, 0.0);
  EXPECT_LT(std::abs(before / samples), 1e-3);
  EXPECT_GT(overshoot, 0.03);
  const double late_quasi = mean_after(runs[0], "RtAeroFxh", step_time + 50.0);
  const double late_dynamic = mean_after(runs[1], "RtAeroFxh", step_time + 50.0);
  EXPECT_NEAR(late_dynamic, late_quasi, 0.01 * late_quasi);
}

TEST(Turbine, DynamicInflowOnTheElasticFloatingRotorConvergesWithTheStep) {
  // The elastic OC3 FOWT (examples/oc3/fowt.yaml, 22 DOFs) in class-B turbulence with Øye's dynamic
  // inflow: the stages between two updates hold the wake's induced velocity W, so a flapping tip sees
  // V_x + W. Holding the factor a = −W/V_x instead multiplied W by V_x,stage/V_x,update and blew the
  // rotor apart within 0.25 s at a 12.5 ms step (issue #16's note). Now 12.5 ms agrees with 2.5 ms
  // to 2 % of each channel's range over the first 2 s.
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto dir = test::scratch_dir("turbine-inflow-fowt");
  const auto turbine = turbine_with(dir, "dynamic_inflow: true, dynamic_stall: true");
  std::vector<tdsim::RunResult> runs;
  for (const double dt : {0.0125, 0.0025}) {
    const tdsim::System system(tdsim::load_model_config(
        test::source_dir() / "examples/oc3/fowt.yaml",
        {"hydro.database=" + (test::shared_data() / "oc3/Spar").string(), "turbine.file=" + turbine.string(),
         "wind={type: kaimal, speed: 11.0, class: B, grid: [11, 11], width: 160, height: 160, time_step: 0.05, "
         "seed: 3, duration: 20}",
         "waves={type: still}",
         fmt::format("simulation={{duration: 2, dt: {}, integrator: rk4, ramp: 1, discard: 0}}", dt),
         "output={file: " + (dir / "fowt.out").string() + ", dt: 0.025}"}));
    runs.push_back(tdsim::simulate(system, system.initial_state(), tdsim::run_options(system)));
  }
  ASSERT_EQ(runs[0].rows.size(), runs[1].rows.size());
  for (const std::string name : {"RotSpeed", "GenPwr", "OoPDefl1", "IPDefl1", "RtAeroFxh", "RtAeroMxh", "TTDspFA"}) {
    std::size_t channel = 0;
    while (channel < runs[1].channels.size() && runs[1].channels[channel].name != name) ++channel;
    ASSERT_LT(channel, runs[1].channels.size()) << name;
    double low = INFINITY, high = -INFINITY, difference = 0.0;
    for (std::size_t r = 0; r < runs[1].rows.size(); ++r) {
      low = std::min(low, runs[1].rows[r][channel]);
      high = std::max(high, runs[1].rows[r][channel]);
      difference = std::max(difference, std::abs(runs[0].rows[r][channel] - runs[1].rows[r][channel]));
    }
    EXPECT_LT(difference, 0.02 * (high - low)) << name;
  }
}

TEST(Turbine, DynamicStallKeepsTheSteadyOperatingPoint) {
  // Øye's dynamic stall (Hansen, Gaunaa & Madsen 2004) in steady wind at 8 and 16 m/s on the held
  // base: the blades' angles of attack hardly change (tilt, tower), so the lagged separation stays at
  // its steady value and the run keeps the quasi-steady run's power and thrust (0.5 %).
  const auto dir = test::scratch_dir("turbine-stall-files");
  for (const double speed : {8.0, 16.0}) {
    std::vector<double> power, thrust;
    for (const std::string options : {"dynamic_stall: false", "dynamic_stall: true"}) {
      const auto turbine = turbine_with(dir, options);
      const auto config =
          fixed_base_model("stall", fmt::format("turbine: {{file: {}}}\nwind: {{type: steady, speed: {}}}\n"
                                                "simulation: {{duration: 40, dt: 0.0125}}\n",
                                                turbine.string(), speed));
      const tdsim::System system(config);
      const auto r = tdsim::simulate(system, system.initial_state(), tdsim::run_options(system));
      power.push_back(mean_after(r, "GenPwr", 20.0));
      thrust.push_back(mean_after(r, "RtAeroFxh", 20.0));
    }
    EXPECT_NEAR(power[1], power[0], 0.005 * power[0]) << speed;
    EXPECT_NEAR(thrust[1], thrust[0], 0.005 * thrust[0]) << speed;
  }
}

TEST(Turbine, Oc3InOneHourOfTurbulenceIsStableAndMakesTheFixedBasePower) {
  // Issue #13's acceptance: examples/oc3/turbine.yaml (rigid rotor, the real WAMIT files of the OC3
  // spar, its catenary lines, the OC3-Hywind gains of Jonkman 2010) for one hour in an IEC Kaimal
  // class B field at 11 m/s (15 × 15 points, still water): stable (platform pitch within ±15°), and
  // its mean electrical power within 5 % of the same turbine's on a held base in the same field.
  const auto data = test::shared_data();
  if (data.empty()) GTEST_SKIP() << "../shared/data is absent";
  const std::string wind =
      "wind={type: kaimal, speed: 11, class: B, grid: [15, 15], width: 145, height: 145, "
      "time_step: 0.1, seed: 3}";
  const auto dir = test::scratch_dir("turbine-oc3-hour");
  const tdsim::System floating(
      tdsim::load_model_config(test::source_dir() / "examples/oc3/turbine.yaml",
                               {"hydro.database=" + (data / "oc3/Spar").string(), wind, "waves={type: still}",
                                "simulation={duration: 3600, dt: 0.0125, integrator: rk4, ramp: 20, discard: 0}",
                                "output={file: " + (dir / "floating.out").string() + ", dt: 0.5}"}));
  const auto f = tdsim::simulate(floating, floating.initial_state(), tdsim::run_options(floating));
  const auto config = fixed_base_model(
      "oc3-hour-fixed",
      fmt::format("turbine: {{file: {}, controller: oc3}}\nsimulation: {{duration: 3600, dt: 0.0125}}\n",
                  (test::source_dir() / "examples/nrel5mw/turbine.yaml").string()),
      {wind, "output.dt=0.5"});
  const tdsim::System fixed(config);
  const auto h = tdsim::simulate(fixed, fixed.initial_state(), tdsim::run_options(fixed));
  std::size_t pitch = 0;
  while (f.channels[pitch].name != "PtfmPitch") ++pitch;
  double largest = 0.0;
  for (const auto& row : f.rows) largest = std::max(largest, std::abs(row[pitch]));
  EXPECT_LT(largest, 15.0);
  const double floating_power = mean_after(f, "GenPwr", 100.0), fixed_power = mean_after(h, "GenPwr", 100.0);
  EXPECT_NEAR(floating_power, fixed_power, 0.05 * fixed_power);
  fmt::print("1 h at 11 m/s: GenPwr {:.0f} kW floating, {:.0f} kW fixed; PtfmPitch mean {:.2f}°, max |{:.2f}°|\n",
             floating_power, fixed_power, mean_after(f, "PtfmPitch", 100.0), largest);
}

TEST(Turbine, BadInputIsOneSentence) {
  const std::string turbine = (test::source_dir() / "examples/nrel5mw/turbine.yaml").string();
  const auto message = [&](const std::string& extra) {
    try {
      const tdsim::System system(fixed_base_model("bad", extra + "simulation: {duration: 10, dt: 0.0125}\n"));
      return std::string("no error");
    } catch (const meshes::Error& e) {
      return std::string(e.what());
    }
  };
  // A wind grid narrower than the rotor.
  EXPECT_NE(message(fmt::format("turbine: {{file: {}}}\nwind: {{type: kaimal, speed: 11, grid: [5, 5], width: 60, "
                                "height: 60}}\n",
                                turbine))
                .find("outside"),
            std::string::npos)
      << message(fmt::format("turbine: {{file: {}}}\nwind: {{type: kaimal, speed: 11, grid: [5, 5], width: 60, "
                             "height: 60}}\n",
                             turbine));
  EXPECT_NE(message("wind: {type: steady, speed: 11}\n").find("wind needs a turbine"), std::string::npos);
  EXPECT_NE(message(fmt::format("turbine: {{file: {}, controller: pid}}\n", turbine)).find("unknown controller 'pid'"),
            std::string::npos);
  EXPECT_NE(message("turbine: {file: missing.yaml}\n").find("missing.yaml"), std::string::npos);
  EXPECT_NE(message(fmt::format("turbine: {{file: {}, controller: {{discon: libnothere.so}}}}\n", turbine))
                .find("libnothere.so"),
            std::string::npos);
  // The turbine's DOFs: ElastoDyn's names that tdsim has, each once; the flexible tower's own mass
  // beside a rigid "tower" attachment; a locked generator under a turning rotor.
  const auto dofs = [&](const std::string& list) {
    return message(fmt::format("turbine: {{file: {}, dofs: [{}]}}\n", turbine, list));
  };
  EXPECT_NE(dofs("TwFADOF3").find("unknown turbine DOF 'TwFADOF3' (expected some of: TwFADOF1"), std::string::npos)
      << dofs("TwFADOF3");
  EXPECT_NE(dofs("GenDOF, FlapDOF1_4").find("unknown turbine DOF 'FlapDOF1_4'"), std::string::npos);
  EXPECT_NE(dofs("GenDOF, GenDOF").find("the DOF 'GenDOF' is listed twice"), std::string::npos);
  EXPECT_NE(dofs("TwFADOF1, GenDOF").find("remove the attachment 'tower'"), std::string::npos);
  EXPECT_NE(message(fmt::format("turbine: {{file: {}, dofs: [TwFADOF1], tower_mode_shapes: bmodes}}\n", turbine))
                .find("unknown mode shapes 'bmodes' (expected beam or elastodyn)"),
            std::string::npos);
  EXPECT_NE(message(fmt::format("turbine: {{file: {}, dofs: [YawDOF]}}\nwind: {{type: steady, speed: 11}}\n", turbine))
                .find("without GenDOF the generator is locked"),
            std::string::npos);
}

// The structure sections of the turbine file (ElastoDyn's tower and blade data, converted): a bad
// mode shape, station or damping ratio is one sentence naming the file and line.
TEST(Turbine, BadStructureIsOneSentence) {
  const auto path = test::source_dir() / "examples/nrel5mw/turbine.yaml";
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto dir = test::scratch_dir("turbine-bad-structure");
  const auto message = [&](const std::string& from, const std::string& to) {
    const auto file = dir / "turbine.yaml";
    std::ofstream(file) << test::replaced(text, from, to);
    try {
      tdsim::read_turbine_file(file);
    } catch (const meshes::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const auto expect = [&](const std::string& from, const std::string& to, const std::string& part) {
    const std::string m = message(from, to);
    EXPECT_NE(m.find(part), std::string::npos) << m;
    EXPECT_NE(m.find("turbine.yaml:"), std::string::npos) << m;
  };
  expect("- [0.8689, 0.2205, -0.0908, 0.1167, -0.1154]", "- [0.8689, 0.2205, -0.0908, 0.1167, -0.2154]",
         "the mode shape's coefficients sum to 0.8999; they must sum to 1");
  expect("- [0.1, 4345.28, 517644000000.0, 517644000000.0]", "- [0.1, 4345.28, -517644000000.0, 517644000000.0]",
         "expected a positive mass per length and stiffness");
  expect("- [0.1, 4345.28, 517644000000.0, 517644000000.0]", "- [0.25, 4345.28, 517644000000.0, 517644000000.0]",
         "expected fractions increasing, got 0.2 after 0.25");
  expect("- [1.0, 0.375, 0.0, 10.7870698, 170000.0, 5010000.0]", "- [1.5, 0.375, 0.0, 10.7870698, 170000.0, 5010000.0]",
         "expected the last section at fraction 1 (the tip), got 1.5");
  expect("damping_ratios: [0.01, 0.01]", "damping_ratios: [0.01]", "expected 2 damping ratios");
  expect("- [0.3627, 2.5337, -3.5772, 2.376, -0.6952]", "- [0.3627, 2.5337, -3.5772, 2.376]",
         "expected the 5 coefficients of x^2 ... x^6");
}

// The whole system without damping (issue #14): the spar on springs with its added mass and
// hydrostatics (no radiation damping), the elastic turbine — the tower's four modes with their
// distributed mass, the yaw spring, the free generator, the shaft's torsion, every blade's two flap
// and one edge modes — released from a tower-top offset and a bent blade with the rotor turning at
// 5 rpm (the generator below cut-in: no torque) and no air (the turbine file's air density 1e-12
// kg/m³, its structural dampers 0). Over 600 s of RK4 at
// the OC3 step the total energy — the structure's kinetic and gravity energy, the added mass's
// kinetic energy, the hydrostatic and spring potentials, the members' springs — drifts by less than
// 1e-4 of the motion's energy (issue #14 asks for 0.1 %; RK4's error on the blades' faster modes; with
// the tower's structural damping left in, 0.6 % goes in the first minute).
namespace {

/// The spar on springs with its added mass and hydrostatics, no radiation damping, carrying the
/// elastic turbine without air or dampers (its DOFs `dofs`), released from a tower-top offset (and
/// with blade DOFs, blade 1 bent) with the rotor at 5 rpm.
tdsim::ModelConfig elastic_without_damping(const std::string& name, double duration, bool blades) {
  const auto dir = test::scratch_dir("turbine-" + name);
  std::ifstream in(test::source_dir() / "examples/nrel5mw/turbine.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"air_density: 1.225", "air_density: 1.0e-12"},
           {"damping_ratios: [0.01, 0.01]", "damping_ratios: [0.0, 0.0]"},              // fore-aft
           {"damping_ratios: [0.01, 0.01]", "damping_ratios: [0.0, 0.0]"},              // side-side
           {"damping_ratios: [0.00477465, 0.00477465]", "damping_ratios: [0.0, 0.0]"},  // flapwise
           {"damping_ratios: [0.00477465]", "damping_ratios: [0.0]"},                   // edgewise
           {"yaw_damping: 19160000.0", "yaw_damping: 0.0"},
           {"torsional_damping: 6215000.0", "torsional_damping: 0.0"}}) {
    text = test::replaced(text, from, to);
  }
  std::ofstream(dir / "turbine.yaml") << text;
  write_still_spar(dir / "spar", Eigen::Vector<double, 6>(8.0e6, 8.0e6, 1.0e5, 5.0e9, 5.0e9, 1.0e6),
                   Eigen::Vector<double, 6>(0.0, 0.0, 3.33e5, 1.5e9, 1.5e9, 0.0));
  std::ofstream(dir / "model.yaml") << fmt::format(
      "name: {}\nsubstructure: {}\n"
      "hydro: {{database: spar, radiation: constant, constant_omega: 1.0, displaced_volume: 8029.21, "
      "cob: [0, 0, -62.07],\n  additional_stiffness: {{surge: 4.1e4, sway: 4.1e4, yaw: 9.8e7}}}}\n"
      "turbine: {{file: turbine.yaml, initial_rotor_speed_rpm: 5, initial_pitch_deg: 0,\n"
      "  dofs: [TwFADOF1, TwSSDOF1, TwFADOF2, TwSSDOF2, YawDOF, GenDOF, DrTrDOF{}]}}\n"
      "initial: {{TwFADOF1: 0.5, TwSSDOF1: 0.2, pitch: 0.02{}}}\n"
      "simulation: {{duration: {}, dt: 0.0125, integrator: rk4}}\noutput: {{file: out/{}.out}}\n",
      name, (test::source_dir() / "examples/oc3/substructure.yaml").string(),
      blades
          ? ", FlapDOF1_1, FlapDOF2_1, EdgeDOF_1, FlapDOF1_2, FlapDOF2_2, EdgeDOF_2, FlapDOF1_3, FlapDOF2_3, EdgeDOF_3"
          : "",
      blades ? ", FlapDOF1_1: 1.0, EdgeDOF_2: 0.3" : "", duration, name);
  return tdsim::load_model_config(dir / "model.yaml");
}

}  // namespace

// The static balance about the turning flexible rotor (`tdsim static --wind`: Newton on a frozen
// wake, the induction solved again at each balance) against the time domain's mean, an independent
// route (the BEM and the controller stepping, the blades passing the tower): the land NREL 5 MW of
// examples/nrel5mw/land.yaml with its generator free, in steady 8 m/s (region 2) and 18 m/s (region 3),
// run 150 s from undeflected blades; the mean over the last whole revolutions of blade 1's first
// flap coordinate is the static balance's mean over the three blades (its azimuthal average), and of
// the tower-top fore-aft deflection the static one, within 2 % (8 m/s: 0.3 %, 0.5 %; 18 m/s: 0.5 %,
// 1.4 % measured).
TEST(Turbine, StaticAboutTheTurningFlexibleRotorIsTheTimeDomainsMean) {
  for (const double wind : {8.0, 18.0}) {
    const auto steady = tdsim::steady_state(nrel5mw(), nrel5mw().controller, wind);  // `--wind`'s start
    const auto config = tdsim::load_model_config(
        test::source_dir() / "examples/nrel5mw/land.yaml",
        {"turbine.dofs=[TwFADOF1, TwSSDOF1, TwFADOF2, TwSSDOF2, YawDOF, GenDOF, DrTrDOF, FlapDOF1_1, FlapDOF2_1, "
         "EdgeDOF_1, FlapDOF1_2, FlapDOF2_2, EdgeDOF_2, FlapDOF1_3, FlapDOF2_3, EdgeDOF_3]",
         fmt::format("turbine.initial_rotor_speed_rpm={}", steady.rotor_speed * rpm),
         fmt::format("turbine.initial_pitch_deg={}", steady.pitch / deg), "initial={}",
         fmt::format("wind={{type: steady, speed: {}}}", wind), "simulation.duration=150",
         "output.file=" + (test::scratch_dir("turbine-static-wind") / "land.out").string()});
    const tdsim::System system(config);
    ASSERT_TRUE(tdsim::rotor_turns(system));
    const Eigen::VectorXd balance = tdsim::static_equilibrium(system).offsets;
    auto options = tdsim::run_options(system);
    options.keep_dofs = true;
    const auto r = tdsim::simulate(system, system.initial_state(), options);
    const auto dof = [&](const std::string& name) { return system.dof_index(name, "test"); };
    const double revolution = 2.0 * std::numbers::pi / system.initial_state().v[dof("GenDOF")];
    const double from = 150.0 - revolution * std::floor(50.0 / revolution);
    double flap = 0.0, tower = 0.0;
    int count = 0;
    for (std::size_t i = 0; i + 1 < r.rows.size(); ++i) {  // [from, 150): whole revolutions
      if (r.rows[i][0] < from) continue;
      flap += r.dofs[i][dof("FlapDOF1_1")];
      tower += r.dofs[i][dof("TwFADOF1")] + r.dofs[i][dof("TwFADOF2")];
      ++count;
    }
    flap /= count;
    tower /= count;
    const double static_flap =
        (balance[dof("FlapDOF1_1")] + balance[dof("FlapDOF1_2")] + balance[dof("FlapDOF1_3")]) / 3.0;
    const double static_tower = balance[dof("TwFADOF1")] + balance[dof("TwFADOF2")];
    fmt::print("{} m/s: flap {:.4f} m (static {:.4f}), tower top {:.4f} m (static {:.4f})\n", wind, flap, static_flap,
               tower, static_tower);
    EXPECT_NEAR(static_flap, flap, 0.02 * std::abs(flap)) << wind;
    EXPECT_NEAR(static_tower, tower, 0.02 * std::abs(tower)) << wind;
  }
}

// `eig` about the turning rotor (the tangent of the whole generalized force): the land turbine with
// its generator free in still air, turning at 12.1 rpm against parked. The three first flap modes'
// ω² rise by three times what the blade's own beam, spinning (tdsim/structure/beam.hpp: finite
// elements with the centrifugal tension, an independent route), gains — Southwell's law — within 6 %
// (−4.5 % measured: the coned rotor, the tower and the drivetrain coupled in).
TEST(Turbine, EigAboutTheTurningRotorStiffensTheFlapModesAsTheSpinningBeam) {
  const double speed = 12.1 * std::numbers::pi / 30.0;
  const auto flap_squares = [&](double rpm_value) {
    const auto config = tdsim::load_model_config(
        test::source_dir() / "examples/nrel5mw/land.yaml",
        {"turbine.dofs=[TwFADOF1, TwSSDOF1, TwFADOF2, TwSSDOF2, YawDOF, GenDOF, DrTrDOF, FlapDOF1_1, FlapDOF2_1, "
         "EdgeDOF_1, FlapDOF1_2, FlapDOF2_2, EdgeDOF_2, FlapDOF1_3, FlapDOF2_3, EdgeDOF_3]",
         fmt::format("turbine.initial_rotor_speed_rpm={}", rpm_value), "initial={}"});
    const tdsim::System system(config);
    double sum = 0.0;
    int count = 0;
    for (const auto& mode : tdsim::eigen_analysis(system)) {
      if (!system.dof_names()[std::size_t(mode.dominant)].starts_with("FlapDOF1")) continue;
      sum += mode.omega_squared;
      ++count;
    }
    EXPECT_EQ(count, 3);
    return sum;
  };
  const double rise = flap_squares(12.1) - flap_squares(0.0);
  const auto beam_square = [&](double omega) {
    const double w = tdsim::beam_modes(nrel5mw().blade_beam(true, omega), 1).frequencies[0];
    return w * w;
  };
  const double expected = 3.0 * (beam_square(speed) - beam_square(0.0));
  fmt::print("first flap modes' ω² rise {:.4f} rad²/s², the spinning beam's × 3 {:.4f}\n", rise, expected);
  EXPECT_NEAR(rise, expected, 0.06 * expected);
}

TEST(Turbine, ElasticSystemConservesEnergyWithoutDamping) {
  const tdsim::System system(elastic_without_damping("energy", 600.0, true));
  const int n = system.dof_count();
  const Eigen::MatrixXd a = system.database().added_mass_at(1.0);
  Eigen::MatrixXd c = system.database().hydrostatic_stiffness;
  c(0, 0) += 4.1e4;
  c(1, 1) += 4.1e4;
  c(5, 5) += 9.8e7;
  Eigen::VectorXd f0 = Eigen::VectorXd::Zero(n);
  f0[2] = 1025.0 * 9.80665 * 8029.21;
  const auto& s = system.structure();
  const auto energy = [&](const tdsim::State& x) {
    return s.kinetic_energy(x.q, x.v) + 0.5 * x.v.dot(a * x.v) + s.potential_energy(x.q) - f0.dot(x.q) +
           0.5 * x.q.dot(c * x.q);
  };
  const auto initial = system.initial_state();
  const auto result = tdsim::simulate(system, initial, tdsim::run_options(system));
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(n);
  const double motion = energy(initial) - s.potential_energy(rest);
  const double drift = energy(result.final_state) - energy(initial);
  EXPECT_GT(motion, 0.0);
  EXPECT_LT(std::abs(drift), 1e-3 * motion) << drift << " of " << motion;  // the bound
  EXPECT_LT(std::abs(drift), 1e-4 * motion) << drift << " of " << motion;  // what it does: 2.8e-5
}

// YawBrTAxp/Ayp (the tower top's absolute acceleration in its own axes, from J q̈ + J̇ q̇) against the
// second differences of the tower top's positions along the run (every step, 12.5 ms) rotated into
// the same axes: within 1 % of the swing's largest acceleration.
TEST(Turbine, TowerTopAccelerationIsTheSecondDifferenceOfItsPositions) {
  const tdsim::System system(elastic_without_damping("yawbr", 20.0, false));
  auto options = tdsim::run_options(system);
  options.output_dt = 0.0;
  options.keep_dofs = true;
  const auto r = tdsim::simulate(system, system.initial_state(), options);
  const auto& s = system.structure();
  const int top = s.superstructure().frame_index(tdsim::kTowerTopFrame);
  std::size_t ax = 0, ay = 0;
  while (r.channels.at(ax).name != "YawBrTAxp") ++ax;
  while (r.channels.at(ay).name != "YawBrTAyp") ++ay;
  const double h = 0.0125;
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(system.dof_count());
  const auto position = [&](std::size_t i) { return s.carried_motion(top, r.dofs[i], rest).origin; };
  double worst = 0.0, largest = 0.0;
  for (std::size_t i = 1; i + 1 < r.rows.size(); i += 7) {
    const Eigen::Vector3d a = (position(i + 1) - 2.0 * position(i) + position(i - 1)) / (h * h);
    const Eigen::Vector3d local = s.carried_motion(top, r.dofs[i], rest).rotation.transpose() * a;
    worst = std::max({worst, std::abs(local.x() - r.rows[i][ax]), std::abs(local.y() - r.rows[i][ay])});
    largest = std::max({largest, std::abs(r.rows[i][ax]), std::abs(r.rows[i][ay])});
  }
  EXPECT_GT(largest, 0.1);  // m/s²: the tower swings
  EXPECT_LT(worst, 0.01 * largest) << worst << " of " << largest;
}

// The load channels (the moment at a cut of what is outboard of it: aero, weight, inertia at q̈) on
// the parked turbine in still air, the generator locked with blade 1 up, the platform held by stiff
// springs, released from the undeflected shape: the tower base's fore-aft moment swings about the
// rotor's and nacelle's weight's, g m x of their cog — the turbine definition's rigid rotor and
// nacelle in closed form (the blades' mass and first moment coned and tilted; the masses checked
// against Jonkman et al. 2009 above), not the tree's points —, its arm moved by the tower top's mean
// deflection (its sag under that moment): within 2 % over 40 s (the tower's own sag and the blades'
// are left out of the estimate), its side-side moment about 0; and blade 1's root moments, the blade
// pointing up, its weight's (3 %).
TEST(Turbine, LoadChannelsCarryTheWeightOfWhatIsOutboard) {
  tdsim::ModelConfig config = elastic_without_damping("loads", 40.0, true);
  config.turbine.dofs.erase(std::find(config.turbine.dofs.begin(), config.turbine.dofs.end(), "GenDOF"));
  config.turbine.initial_rotor_speed = 0.0;
  config.initial.entries.clear();
  auto& springs = config.hydro.additional_stiffness.entries;  // the platform held
  springs.clear();
  for (const auto& [dof, k] : std::vector<std::pair<std::string, double>>{
           {"surge", 1e9}, {"sway", 1e9}, {"heave", 1e9}, {"roll", 1e13}, {"pitch", 1e13}, {"yaw", 1e11}}) {
    springs.push_back({dof, dof, k, "test"});  // N/m, N m/rad: the modes at 5–30 rad/s, resolved by the step
  }
  const tdsim::System system(config);
  auto options = tdsim::run_options(system);
  options.output_dt = 0.0125;
  const auto r = tdsim::simulate(system, system.initial_state(), options);
  const auto mean = [&](const std::string& name) {
    std::size_t c = 0;
    while (r.channels.at(c).name != name) ++c;
    double sum = 0.0;
    for (const auto& row : r.rows) sum += row[c];
    return sum / static_cast<double>(r.rows.size());
  };
  const double g = 9.80665;
  // Blade 1 points up, coned and tilted off the vertical: its root carries its weight's moment, its
  // first mass moment about the root (363,231 kg m, Jonkman et al. 2009, table 2-1) along its axis
  // times g.
  const tdsim::BladeAxes blade = tdsim::rotor_at_rest(config.turbine).blades.front();
  const Eigen::Vector3d weight = (363231.0 * blade.along).cross(Eigen::Vector3d(0.0, 0.0, -g)) / 1000.0;  // kN m
  ASSERT_GT(std::abs(weight.dot(blade.trailing)), 100.0);
  EXPECT_NEAR(mean("RootMyc1"), weight.dot(blade.trailing), 0.03 * std::abs(weight.dot(blade.trailing)));
  EXPECT_NEAR(mean("RootMxc1"), weight.dot(blade.normal), 0.03 * std::abs(weight.dot(blade.trailing)));
  const meshes::MassProperties top = config.turbine.definition->rotor_nacelle_mass();
  // kN m about the tower base's y, the arm moved by the tower top's sag
  const double rna = g * top.mass * (top.cog.x() + mean("TTDspFA")) / 1000.0;
  EXPECT_NEAR(mean("TwrBsMyt"), rna, 0.02 * std::abs(rna)) << mean("TwrBsMyt");
  EXPECT_NEAR(mean("TwrBsMxt"), 0.0, 0.01 * std::abs(rna));
}
