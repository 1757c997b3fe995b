// The coupled system against closed forms and against the frequency domain (issue #5 acceptance):
// a 1-DOF free decay, energy conservation, the OC3 spar's regular-wave response vs `rao`, PTO power.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "../meshes/helpers.hpp"
#include "meshes/error.hpp"
#include "synthetic_database.hpp"
#include "tdsim/analysis.hpp"
#include "tdsim/integrators.hpp"
#include "tdsim/simulation.hpp"
#include "tdsim/system.hpp"

namespace {

constexpr double pi = std::numbers::pi;
constexpr double rho = 1025.0, g = 9.80665;

// A floating cylinder, radius 5 m, draft 20 m: V = 500π m³, floating freely with m = ρV.
const double volume = 500.0 * pi, mass = rho * volume;

std::filesystem::path write_cylinder(const std::filesystem::path& dir, const std::string& depth = "inf") {
  std::ofstream(dir / "substructure.yaml") << fmt::format(
      "name: cylinder\nwater: {{depth: {}}}\ncomponents:\n  - name: platform\n    geometry: {{type: cylinder, radius: "
      "5.0, z_top: 5.0, z_bottom: -20.0}}\n    panel_size: 2.0\n    mass: {}\n    cog: [0, 0, -10]\n    inertia: "
      "[2.0e8, 2.0e8, 2.0e7, 0, 0, 0]\n",
      depth, mass);
  return dir / "substructure.yaml";
}

/// Diagonal synthetic coefficients for the cylinder.
test::SyntheticHydro cylinder_hydro(double heave_damping) {
  test::SyntheticHydro h;
  h.added_mass = Eigen::VectorXd::Constant(6, 1.0e6).asDiagonal();
  h.added_mass(3, 3) = h.added_mass(4, 4) = 1.0e8;
  h.added_mass(5, 5) = 1.0e7;
  h.damping = Eigen::MatrixXd::Zero(6, 6);
  h.damping(2, 2) = heave_damping;
  h.stiffness = Eigen::MatrixXd::Zero(6, 6);
  h.stiffness(2, 2) = rho * g * 25.0 * pi;  // ρ g A_wp
  h.stiffness(3, 3) = h.stiffness(4, 4) = 5.0e7;
  h.excitation = Eigen::VectorXcd::Zero(6);
  return h;
}

tdsim::ModelConfig cylinder_model(const std::string& name, const test::SyntheticHydro& h, const std::string& extra,
                                  const std::string& depth = "inf") {
  const auto dir = test::scratch_dir("tdsim-" + name);
  write_cylinder(dir, depth);
  test::write_synthetic_database(dir / "cyl", h);
  std::ofstream(dir / "model.yaml") << fmt::format(
      "name: {}\nsubstructure: substructure.yaml\nhydro: {{database: cyl, radiation: constant, constant_omega: 1.0, "
      "displaced_volume: {}, cob: [0, 0, -10]}}\noutput: {{file: out/{}.out}}\n{}",
      name, volume, name, extra);
  return tdsim::load_model_config(dir / "model.yaml");
}

}  // namespace

// (m + a) ẍ + b ẋ + c x = 0 from x(0) = x₀: x = x₀ e^{−ζω t}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t).
TEST(System, HeaveDecayEqualsTheClosedFormWithEveryIntegrator) {
  const double b = 2.0e5;
  const auto h = cylinder_hydro(b);
  for (const std::string integrator : {"rk4", "abm4", "trapezoidal"}) {
    const auto config = cylinder_model(
        "decay-" + integrator, h,
        fmt::format("simulation: {{duration: 60, dt: 0.01, integrator: {}}}\ninitial: {{heave: 0.5}}\n", integrator));
    const tdsim::System system(config);
    auto options = tdsim::run_options(system);
    options.keep_dofs = true;
    const auto result = tdsim::simulate(system, system.initial_state(), options);
    const double m = mass + h.added_mass(2, 2), c = h.stiffness(2, 2);
    const double omega = std::sqrt(c / m), zeta = b / (2.0 * std::sqrt(c * m)), wd = omega * std::sqrt(1 - zeta * zeta);
    double worst = 0.0;
    for (std::size_t i = 0; i < result.rows.size(); ++i) {
      const double t = result.rows[i][0];
      const double exact =
          0.5 * std::exp(-zeta * omega * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
      worst = std::max(worst, std::abs(result.dofs[i][2] - exact));
    }
    EXPECT_LT(worst, 1e-3 * 0.5) << integrator;  // 0.1 % of the initial offset
    EXPECT_LT(result.dofs.back().cwiseAbs().maxCoeff(), 0.5) << integrator;
  }
}

// Without damping in still water the total energy — kinetic (structure + added mass), gravity, and the
// hydrostatic potential F0ᵀq − ½ qᵀ C q taken with a minus — is constant; large offsets exercise the
// structure's large-rotation terms.
TEST(System, EnergyIsConservedWithoutDamping) {
  auto h = cylinder_hydro(0.0);
  h.stiffness(0, 0) = h.stiffness(1, 1) = 4.0e4;  // a soft horizontal spring (as a mooring would be)
  h.stiffness(5, 5) = 1.0e7;
  const auto config = cylinder_model(
      "energy", h,
      "simulation: {duration: 1000, dt: 0.05, integrator: rk4}\ninitial: {surge: 3.0, heave: 0.5, roll: 0.05, "
      "pitch: 0.15, yaw: 0.1}\n");
  const tdsim::System system(config);
  const Eigen::MatrixXd a = system.database().added_mass_at(1.0);
  const Eigen::MatrixXd c = system.database().hydrostatic_stiffness;
  Eigen::VectorXd f0 = Eigen::VectorXd::Zero(6);
  f0[2] = rho * g * volume;
  const auto energy = [&](const tdsim::State& s) {
    return system.structure().kinetic_energy(s.q, s.v) + 0.5 * s.v.dot(a * s.v) +
           system.structure().potential_energy(s.q) - f0.dot(s.q) + 0.5 * s.q.dot(c * s.q);
  };
  auto options = tdsim::run_options(system);
  const auto initial = system.initial_state();
  const auto result = tdsim::simulate(system, initial, options);
  const double e0 = energy(initial) - system.structure().potential_energy(Eigen::VectorXd::Zero(6));
  const double e1 = energy(result.final_state) - system.structure().potential_energy(Eigen::VectorXd::Zero(6));
  EXPECT_GT(e0, 0.0);
  EXPECT_LT(std::abs(e1 - e0), 1e-3 * e0);
}

TEST(System, BadInputIsOneClearError) {
  const auto h = cylinder_hydro(0.0);
  const auto expect_error = [&](const std::string& extra, const std::string& words) {
    try {
      const auto config = cylinder_model("bad", h, extra);
      const tdsim::System system(config);
      tdsim::simulate(system, system.initial_state(), tdsim::run_options(system));
      ADD_FAILURE() << "no error for: " << extra;
    } catch (const meshes::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expect_error("simulation: {duration: 10, dt: 0.01}\npto: [{dof: wec_ry, damping: 1.0e6}]\n", "unknown DOF 'wec_ry'");
  expect_error("simulation: {duration: 10, dt: -0.01}\n", "dt");
  expect_error("simulation: {duration: 10, dt: 0.01, integrator: rk5}\n", "unknown integrator 'rk5'");
  // Heave at ~0.24 rad/s is slow; a 30 s step is not.
  expect_error("simulation: {duration: 300, dt: 30.0}\n", "too large for rk4");
}

// In finite depth (320 m and 30 m, where k h at the 9 s wave is 0.63 and the record's ω = 0 bin meets
// k(0) = 0) an elevation record written from a regular wave drives the cylinder as that regular wave
// does: the same heave and elevation once the record's start has passed (it begins 288 s before the run).
TEST(System, ElevationRecordInFiniteDepthEqualsTheRegularWave) {
  auto h = cylinder_hydro(2.0e5);
  h.excitation[2] = rho * g * 25.0 * pi;  // Froude–Krylov heave force of the waterplane, per m
  for (const std::string depth : {"320", "30"}) {
    const std::string rest = "simulation: {duration: 300, dt: 0.02}\noutput: {file: out/x.out}\n";
    const auto regular_config =
        cylinder_model("regular-" + depth, h, "waves: {type: regular, height: 2.0, period: 9.0}\n" + rest, depth);
    const tdsim::System regular(regular_config);
    const auto& field = regular.waves();
    const auto eta = field.sample(
        1, [&](double om, Eigen::Ref<Eigen::VectorXcd> out) { out[0] = field.elevation_transfer(om, 0.0, 0.0); });
    const auto record = regular_config.file.parent_path() / "eta.txt";
    {
      std::ofstream f(record);
      // 76 whole periods, from 288 s before the run to 96 s after it (between samples, the band-limited
      // record rings from its cut ends as 1/(π × samples away)): the mean removed is an endpoint's 1/6841.
      for (int i = -2880; i <= 3960; ++i) f << fmt::format("{:.17g} {:.17g}\n", 0.1 * i, eta.at(0.1 * i, 0));
    }
    const tdsim::System recorded(cylinder_model(
        "record-" + depth, h, fmt::format("waves: {{type: elevation, file: {}}}\n", record.string()) + rest, depth));
    auto options = tdsim::run_options(regular);
    options.keep_dofs = true;
    const auto a = tdsim::simulate(regular, regular.initial_state(), options);
    const auto b = tdsim::simulate(recorded, recorded.initial_state(), options);
    ASSERT_EQ(a.rows.size(), b.rows.size());
    double worst = 0.0, largest = 0.0;
    for (std::size_t i = 0; i < a.rows.size(); ++i) {
      if (a.rows[i][0] < 150.0) continue;  // the heave's transient (ζ ≈ 0.05) from the common start
      worst = std::max(worst, std::abs(a.dofs[i][2] - b.dofs[i][2]));
      largest = std::max(largest, std::abs(a.dofs[i][2]));
      EXPECT_NEAR(a.rows[i][1], b.rows[i][1], 1e-3) << "Wave1Elev at " << a.rows[i][0] << " s, depth " << depth;
    }
    EXPECT_GT(largest, 0.5) << depth;
    EXPECT_LT(worst, 1e-3 * largest) << depth;
  }
}

// What a database cannot serve is refused before the radiation fit, in one sentence: waves without a
// .3, a heading outside the database's; a fit that cannot meet its tolerance says what to change.
TEST(System, DatabaseLimitsAreRefusedUpFront) {
  auto h = cylinder_hydro(2.0e5);
  h.damping_of = [](double w) {  // a smooth B(ω) with memory to fit
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(6, 6);
    b(2, 2) = 4.0e5 * w * w / std::pow(1.0 + w * w, 2);
    return b;
  };
  const auto base = cylinder_model("limits", h, "simulation: {duration: 100, dt: 0.02}\n");
  const auto error = [&](const std::vector<std::string>& overrides) {
    try {
      const tdsim::System system(tdsim::load_model_config(base.file, overrides));
    } catch (const meshes::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string regular = "waves={type: regular, height: 1.0, period: 9.0, heading_deg: 30}";
  EXPECT_NE(error({regular}).find("wave heading 30 deg is outside the headings 0 .. 0 deg"), std::string::npos)
      << error({regular});
  EXPECT_NE(error({"hydro.radiation=state-space", "hydro.state_space_tolerance=1e-9"}).find("only within"),
            std::string::npos)
      << error({"hydro.radiation=state-space", "hydro.state_space_tolerance=1e-9"});
  EXPECT_EQ(error({"hydro.radiation=state-space"}), "no error");
  std::filesystem::remove(base.file.parent_path() / "cyl.3");
  EXPECT_NE(error({"waves={type: regular, height: 1.0, period: 9.0}"}).find("has no exciting forces (no .3 file)"),
            std::string::npos);
  EXPECT_EQ(error({}), "no error");  // still water needs no .3
  // The model's water.depth replaces the substructure's (as bemgen's case key): a sidecar of another
  // depth is then refused, naming both.
  test::write_synthetic_database(base.file.parent_path() / "cyl", h);
  std::ofstream(base.file.parent_path() / "cyl.yaml")
      << "ulen: 1\ndensity: 1025\ngravity: 9.80665\ndepth: 320\nmodes:\n"
      << "  - {name: surge, type: translation}\n  - {name: sway, type: translation}\n"
      << "  - {name: heave, type: translation}\n  - {name: roll, type: rotation}\n"
      << "  - {name: pitch, type: rotation}\n  - {name: yaw, type: rotation}\n";
  EXPECT_NE(error({}).find("computed for a water depth of 320 m but the substructure's water is inf m deep"),
            std::string::npos)
      << error({});
  EXPECT_EQ(error({"water={depth: 320}"}), "no error");
  EXPECT_NE(error({"water={depth: 0}"}).find("expected a positive depth or inf"), std::string::npos)
      << error({"water={depth: 0}"});
}

// A table of periods ≤ 3.1 s (ω ≥ 2 rad/s) cannot describe the cylinder's heave at its natural
// frequency √(ρ g A_wp / (m + a)) = 0.55 rad/s, nor a 9 s wave: both are said, with the range missing.
TEST(System, TableRangeShortOfTheModelAndTheSeaIsReported) {
  auto h = cylinder_hydro(2.0e5);
  h.excitation[2] = rho * g * 25.0 * pi;
  const auto mentions = [](const tdsim::System& s, const std::string& words) {
    return std::ranges::any_of(s.notes(), [&](const std::string& n) { return n.find(words) != std::string::npos; });
  };
  const std::string rest = "simulation: {duration: 100, dt: 0.02}\nwaves: {type: regular, height: 1.0, period: 9.0}\n";
  const tdsim::System full(cylinder_model("range-full", h, rest));
  EXPECT_FALSE(mentions(full, "extrapolations"));
  EXPECT_FALSE(mentions(full, "of the sea's variance"));
  h.omega_min = 2.0;
  const tdsim::System short_table(cylinder_model("range-short", h, rest));
  const double natural = std::sqrt(rho * g * 25.0 * pi / (mass + 1.0e6));
  EXPECT_TRUE(mentions(short_table, fmt::format("slowest natural frequency {:.3g} rad/s", natural)));
  EXPECT_TRUE(mentions(short_table, "100 % of the sea's variance lies below"))
      << fmt::format("{}", fmt::join(short_table.notes(), "\n"));
}

// The wave samplings' memory is checked before anything expensive: a model over waves.memory_limit_mb
// is refused even though its database does not exist (so it was neither read nor its radiation fitted,
// nor any response sampled). JONSWAP Tp 10 s over 600 s: 128 samples per period of ω_max = 5 ω_p = π
// rad/s (waves.hpp) are 38,400 samples, 0.29 MB per response; the elevation, 6 DOFs and 3 × 40 wet
// strips (a member from z = 5 to −20 m in 50 strips of 0.5 m: the 10 above the MWL are dry) are 127
// responses, 37 MB, above 16 MB; the same model within 64 MB holds what the estimate said.
TEST(System, IndefiniteDatabaseDampingIsReported) {
  // Surge–pitch coupling beyond √(B11 B55): sym B has the scaled eigenvalue 1 − 1.5 = −0.5 at every
  // frequency, which radiation damping cannot have (it is the energy radiated). Heave alone is fine.
  auto h = cylinder_hydro(2.0e5);
  const std::string short_run = "simulation: {duration: 10, dt: 0.01}\n";
  const auto indefinite_note = [](const tdsim::System& s) {
    return std::ranges::any_of(
        s.notes(), [](const std::string& n) { return n.find("not positive semidefinite") != std::string::npos; });
  };
  EXPECT_FALSE(indefinite_note(tdsim::System(cylinder_model("definite", h, short_run))));
  h.damping(0, 0) = 1.0e5;
  h.damping(4, 4) = 1.0e7;
  h.damping(0, 4) = h.damping(4, 0) = 1.5e6;
  const tdsim::System system(cylinder_model("indefinite", h, short_run));
  ASSERT_TRUE(indefinite_note(system));
  const auto d = system.database().damping_definiteness();
  EXPECT_NEAR(d.lowest, -0.5, 1e-5);  // the .1 file's 7 digits
  EXPECT_TRUE(d.dof == 0 || d.dof == 4);
}

TEST(System, WaveMemoryIsRefusedBeforeTheDatabaseIsRead) {
  const auto dir = test::scratch_dir("tdsim-wave-memory");
  write_cylinder(dir);
  test::write_synthetic_database(dir / "cyl", cylinder_hydro(0.0));
  const auto model = [&](const std::string& database, const std::string& radiation, double limit_mb) {
    std::ofstream(dir / "model.yaml") << fmt::format(
        "name: wave-memory\nsubstructure: substructure.yaml\nhydro: {{database: {}, radiation: {}, constant_omega: "
        "1.0, displaced_volume: {}, cob: [0, 0, -10], drag_members: [{{top: [0, 0, 5], bottom: [0, 0, -20], "
        "diameter: 10, cd: 0.6, strips: 50}}]}}\nwaves: {{type: jonswap, hs: 2.0, tp: 10.0, memory_limit_mb: {}}}\n"
        "simulation: {{duration: 600, dt: 0.05}}\noutput: {{file: out/wave-memory.out}}\n",
        database, radiation, volume, limit_mb);
    return tdsim::load_model_config(dir / "model.yaml");
  };
  try {
    const tdsim::System system(model("absent", "state-space", 16.0));
    ADD_FAILURE() << "a model above its wave memory limit was accepted";
  } catch (const meshes::Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("sampling 127 wave response(s)"), std::string::npos) << message;
    EXPECT_NE(message.find("above waves.memory_limit_mb = 16;"), std::string::npos) << message;
    EXPECT_NE(message.find("use fewer drag strips"), std::string::npos) << message;
  }
  const auto config = model("cyl", "constant", 64.0);
  const tdsim::System system(config);
  const double omega_max = 5.0 * 2.0 * pi / 10.0, per_response = 600.0 / (2.0 * pi / omega_max / 128.0) * 8.0;
  const auto sampled = static_cast<double>(system.waves().sampled_bytes());
  EXPECT_NEAR(sampled, 127 * per_response, 0.01 * 127 * per_response);
  // The up-front estimate of those samplings is exactly what the System sampled.
  const auto& water = config.substructure.water;
  const tdsim::WaveField fresh(config.waves, 600.0, config.simulation.ramp, water.depth, water.gravity);
  EXPECT_EQ(fresh.sampling_memory({1, 6, 3 * 40}).kept, sampled);
  EXPECT_LE(fresh.sampling_memory({1, 6, 3 * 40}).peak, 64.0 * 1024.0 * 1024.0);
}

// OC3 spar on the real WAMIT database: the steady state in regular waves equals the frequency-domain
// response of the same linear model (issue #5). Mooring, additional damping and stiffness: Jonkman
// (2010), NREL/TP-500-47535, and the HydroDyn deck in ../shared/data/oc3.
TEST(System, Oc3RegularWavesMatchTheFrequencyDomain) {
  const auto data = test::shared_data();
  if (data.empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto dir = test::scratch_dir("tdsim-oc3-regular");
  for (const std::string radiation : {"state-space", "convolution"}) {
    for (double period : {6.0, 10.0, 15.0, 20.0}) {
      std::ofstream(dir / "model.yaml") << fmt::format(
          "name: oc3\nsubstructure: {}\nattachments:\n  - {{name: tower, mass: 249718, cog: [0, 0, 43.4], inertia: "
          "[1.5e9, 1.5e9, 1.0e7, 0, 0, 0]}}\n  - {{name: rna, mass: 350000, cog: [-0.3, 0, 89.5], inertia: [4.4e7, "
          "2.3e7, 2.6e7, 0, 0, 0]}}\nhydro:\n  database: {}\n  radiation: {}\n  additional_damping: {{surge: 1.0e5, "
          "sway: 1.0e5, heave: 1.3e5, yaw: 1.3e7}}\n  additional_stiffness: {{yaw: 9.834e7}}\nmooring: {{type: "
          "linear, stiffness: {{surge: 41180, sway: 41180, heave: 11940, roll: 3.111e8, pitch: 3.111e8, yaw: "
          "1.156e7, surge-pitch: -2.821e6, sway-roll: 2.821e6}}, force: {{heave: -1.607e6}}}}\nwaves: {{type: "
          "regular, height: 2.0, period: {}}}\nsimulation: {{duration: 1500, dt: 0.05, ramp: 100}}\noutput: {{file: "
          "out.out}}\n",
          (test::source_dir() / "examples/oc3/substructure.yaml").string(), (data / "oc3/Spar").string(), radiation,
          period);
      const tdsim::System system(tdsim::load_model_config(dir / "model.yaml"));
      auto options = tdsim::run_options(system);
      options.keep_dofs = true;
      const auto result = tdsim::simulate(system, system.initial_state(), options);
      const double omega = 2.0 * pi / period;
      const Eigen::VectorXcd rao = tdsim::response_amplitude(system, omega);
      // Least-squares amplitude of cos/sin ωt (plus a constant) over the last 10 wave periods.
      for (int dof : {0, 2, 4}) {
        Eigen::MatrixXd basis(0, 3);
        Eigen::VectorXd values(0);
        std::vector<std::array<double, 4>> rows;
        for (std::size_t i = 0; i < result.rows.size(); ++i) {
          const double t = result.rows[i][0];
          if (t < 1500.0 - 10.0 * period) continue;
          rows.push_back({std::cos(omega * t), std::sin(omega * t), 1.0, result.dofs[i][dof]});
        }
        basis.resize(static_cast<Eigen::Index>(rows.size()), 3);
        values.resize(static_cast<Eigen::Index>(rows.size()));
        for (std::size_t i = 0; i < rows.size(); ++i) {
          basis.row(static_cast<Eigen::Index>(i)) << rows[i][0], rows[i][1], rows[i][2];
          values[static_cast<Eigen::Index>(i)] = rows[i][3];
        }
        const Eigen::Vector3d fit = basis.colPivHouseholderQr().solve(values);
        const double simulated = std::hypot(fit[0], fit[1]), expected = std::abs(rao[dof]) * 1.0;  // amplitude 1 m
        EXPECT_NEAR(simulated, expected, 0.01 * expected) << radiation << " T = " << period << " s, DOF " << dof;
      }
    }
  }
}

// A smoothed Coulomb PTO is stiff where it matters, at q̇ = 0: its tangent F_c/v_c = 1e9 N s/m on
// heave over m + a = 2.61e6 kg is a decay rate of 383 /s, and rk4 holds rate · dt < 2.8 (its real
// stability interval, 2.785). A dt above that is refused with a suggestion; stepped anyway, rk4
// chatters where the exact motion sticks; the suggested dt sticks and agrees with half of it.
TEST(System, StiffCoulombPtoIsRefusedWithADtThatHolds) {
  const auto h = cylinder_hydro(0.0);
  const std::string pto = "pto: [{dof: heave, coulomb: 2.0e5, coulomb_velocity: 2.0e-4}]\ninitial: {heave: 0.5}\n";
  const auto config = cylinder_model("coulomb", h, "simulation: {duration: 60, dt: 0.02}\n" + pto);
  const tdsim::System system(config);
  EXPECT_NEAR(system.fastest_rate(), 1.0e9 / (mass + h.added_mass(2, 2)), 0.01 * 1.0e9 / (mass + h.added_mass(2, 2)));
  double suggested = 0.0;
  try {
    tdsim::simulate(system, system.initial_state(), tdsim::run_options(system));
    ADD_FAILURE() << "dt = 0.02 s was accepted";
  } catch (const meshes::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("too large for rk4"), std::string::npos) << message;
    const auto at = message.find("use dt = ");
    ASSERT_NE(at, std::string::npos) << message;
    suggested = std::stod(message.substr(at + 9));
  }
  // Heave after the friction has stopped it (|c x| < F_c from t ≈ 8 s): the largest speed left.
  const auto speed_after_sticking = [&](double dt) -> double {
    tdsim::Stepper stepper(system, tdsim::make_integrator("rk4", "test"));
    auto s = system.initial_state();
    double fastest = 0.0;
    for (long k = 0; k * dt < 60.0; ++k) {
      stepper.advance(s, dt);
      if (!std::isfinite(s.v[2])) return INFINITY;
      if (s.t > 30.0) fastest = std::max(fastest, std::abs(s.v[2]));
    }
    return fastest;
  };
  // Stuck, the exact motion creeps at v_c atanh(c x / F_c) ≈ 5e-6 m/s; at 0.02 s rk4 chatters about
  // q̇ = 0 with more than v_c, where its tangent has dropped enough for the step to hold.
  const double chatter = speed_after_sticking(0.02);
  EXPECT_GT(chatter, 2.0e-4);
  ASSERT_GT(suggested, 0.0);
  EXPECT_LT(speed_after_sticking(suggested), 0.05 * chatter);
  auto options = tdsim::run_options(system);
  options.dt = suggested;
  options.output_dt = 0.0;
  options.keep_dofs = true;
  const auto held = tdsim::simulate(system, system.initial_state(), options);
  options.dt = 0.5 * suggested;
  const auto finer = tdsim::simulate(system, system.initial_state(), options);
  EXPECT_NEAR(held.final_state.q[2], finer.final_state.q[2], 1e-3 * 0.5);
}

namespace {

/// The cylinder as a generalized WAMIT database of 8 modes (no sidecar): the rigid 6 of cylinder_hydro
/// and two beam modes, written as modes 7 = beam2 and 8 = beam1 with a coupled added mass and
/// hydrostatic stiffness. `structure` is the model's structure map, `hydro_extra` more hydro keys.
struct BeamCase {
  Eigen::Matrix2d added_mass{{2.0e4, 3.0e3}, {3.0e3, 1.0e4}};  ///< beam1, beam2 order
  Eigen::Matrix2d hydrostatic{{1.0e5, 0.0}, {0.0, 4.0e5}};
};

std::filesystem::path write_beam_model(const std::string& name, const BeamCase& beams, const std::string& structure,
                                       const std::string& hydro_extra = ", modes: [beam2, beam1]") {
  const auto dir = test::scratch_dir("tdsim-" + name);
  write_cylinder(dir);
  auto rigid = cylinder_hydro(0.0);
  test::SyntheticHydro h;
  h.added_mass = Eigen::MatrixXd::Zero(8, 8);
  h.added_mass.topLeftCorner(6, 6) = rigid.added_mass;
  h.stiffness = Eigen::MatrixXd::Zero(8, 8);
  h.stiffness.topLeftCorner(6, 6) = rigid.stiffness;
  const Eigen::Matrix2d swap{{0.0, 1.0}, {1.0, 0.0}};  // WAMIT's modes 7, 8 are beam2, beam1
  h.added_mass.bottomRightCorner(2, 2) = swap * beams.added_mass * swap;
  h.stiffness.bottomRightCorner(2, 2) = swap * beams.hydrostatic * swap;
  h.damping = Eigen::MatrixXd::Zero(8, 8);
  h.excitation = Eigen::VectorXcd::Zero(8);
  test::write_synthetic_database(dir / "cyl", h);
  std::ofstream(dir / "model.yaml") << fmt::format(
      "name: {}\nsubstructure: substructure.yaml\nstructure: {}\nhydro: {{database: cyl, radiation: constant, "
      "constant_omega: 1.0, displaced_volume: {}, cob: [0, 0, -10]{}}}\nsimulation: {{duration: 60, dt: 0.01}}\n"
      "initial: {{beam1: 0.1}}\noutput: {{file: out/{}.out}}\n",
      name, structure, volume, hydro_extra, name);
  return dir / "model.yaml";
}

}  // namespace

// Structural modes of a flexible hull from a generalized WAMIT database (WEC-Sim's generalized body
// modes): structure.flexible_modes gives their modal mass, stiffness and damping as rows of matrices,
// hydro.modes says which WAMIT mode each is. With M = M_s + A and K = K_s + C (the beam block, uncoupled
// from the rigid one) and Rayleigh damping D = β K, the free response from q(0) = q₀ is the closed form
// q(t) = Σ φ_k (φ_kᵀ M q₀) e^{−ζ_k ω_k t} (cos ω_dk t + ζ_k/√(1−ζ_k²) sin ω_dk t), ζ_k = β ω_k / 2, over
// the mass-normalised eigenvectors φ_k of K φ = ω² M φ; the eigen-analysis gives the ω_k.
TEST(System, FlexibleModesOfAGeneralizedWamitDatabaseDecayAsTheClosedForm) {
  const BeamCase beams;
  const Eigen::Matrix2d structural_mass{{5.0e4, 1.0e4}, {1.0e4, 3.0e4}},
      structural_stiffness{{2.0e6, -3.0e5}, {-3.0e5, 6.0e6}};
  const double beta = 0.004;
  const Eigen::Matrix2d mass_total = structural_mass + beams.added_mass;
  const Eigen::Matrix2d stiffness_total = structural_stiffness + beams.hydrostatic;
  const Eigen::Matrix2d damping = beta * stiffness_total;
  const auto row = [](const Eigen::Matrix2d& m, int i) { return fmt::format("[{:.17g}, {:.17g}]", m(i, 0), m(i, 1)); };
  const std::string structure = fmt::format(
      "{{flexible_modes: [{{name: beam1, mass: {}, stiffness: {}, damping: {}}}, {{name: beam2, mass: {}, "
      "stiffness: {}, damping: {}}}]}}",
      row(structural_mass, 0), row(structural_stiffness, 0), row(damping, 0), row(structural_mass, 1),
      row(structural_stiffness, 1), row(damping, 1));
  const tdsim::System system(tdsim::load_model_config(write_beam_model("beams", beams, structure)));
  ASSERT_EQ(system.dof_count(), 8);
  EXPECT_EQ(system.dof_names()[6], "beam1");
  EXPECT_EQ(system.dof_names()[7], "beam2");

  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> exact(stiffness_total, mass_total);
  std::vector<double> found;
  for (const auto& mode : tdsim::eigen_analysis(system)) {
    if (mode.dominant >= 6) found.push_back(mode.omega);
  }
  ASSERT_EQ(found.size(), 2u);
  for (int k = 0; k < 2; ++k)
    EXPECT_NEAR(found[k], std::sqrt(exact.eigenvalues()[k]), 1e-6 * found[k]) << k;  // 7 digits in the files

  auto options = tdsim::run_options(system);
  options.keep_dofs = true;
  const auto result = tdsim::simulate(system, system.initial_state(), options);
  const Eigen::Vector2d q0(0.1, 0.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < result.rows.size(); ++i) {
    const double t = result.rows[i][0];
    Eigen::Vector2d exact_q = Eigen::Vector2d::Zero();
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d phi = exact.eigenvectors().col(k);
      const double omega = std::sqrt(exact.eigenvalues()[k]), zeta = 0.5 * beta * omega;
      const double wd = omega * std::sqrt(1.0 - zeta * zeta);
      exact_q += phi * phi.dot(mass_total * q0) * std::exp(-zeta * omega * t) *
                 (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
    }
    worst = std::max(worst, (result.dofs[i].tail<2>() - exact_q).cwiseAbs().maxCoeff());
    EXPECT_EQ(result.rows[i][1 + 1 + 6], result.dofs[i][6]) << "Flex1Q at " << t;
    EXPECT_NEAR(result.dofs[i][2], 0.0, 1e-9);  // the rigid modes stay at rest
  }
  EXPECT_EQ(result.channels[8].name, "Flex1Q");
  EXPECT_EQ(result.channels[11].name, "Flex2Q");
  EXPECT_LT(worst, 1e-3 * 0.1);                          // 0.1 % of the initial offset
  EXPECT_LT(result.dofs.back().tail<2>().norm(), 0.05);  // it has decayed
}

TEST(System, FlexibleModesAreCheckedAtLoad) {
  const BeamCase beams;
  const auto error = [&](const std::string& structure, const std::string& hydro_extra = ", modes: [beam2, beam1]") {
    try {
      const tdsim::System system(
          tdsim::load_model_config(write_beam_model("beams-bad", beams, structure, hydro_extra)));
    } catch (const meshes::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string two =
      "{flexible_modes: [{name: beam1, mass: 5.0e4, stiffness: 2.0e6}, {name: beam2, mass: 3.0e4, "
      "stiffness: 6.0e6}]}";
  EXPECT_EQ(error(two), "no error");
  EXPECT_NE(error("{flexible_modes: [{name: beam1, mass: [5.0e4, 1.0], stiffness: 2.0e6}, {name: beam2, mass: [2.0, "
                  "3.0e4], stiffness: 6.0e6}]}")
                .find("mass matrix is not symmetric"),
            std::string::npos);
  EXPECT_NE(error("{flexible_modes: [{name: beam1, mass: -5.0e4, stiffness: 2.0e6}, {name: beam2, mass: 3.0e4, "
                  "stiffness: 6.0e6}]}")
                .find("positive definite"),
            std::string::npos);
  EXPECT_NE(error("{flexible_modes: [{name: beam1, mass: [5.0e4, 1.0, 2.0], stiffness: 2.0e6}]}")
                .find("expected a number or a row of 1 numbers"),
            std::string::npos);
  EXPECT_NE(error("{flexible_modes: [{name: heave, mass: 5.0e4, stiffness: 2.0e6}, {name: beam2, mass: 3.0e4, "
                  "stiffness: 6.0e6}]}")
                .find("the flexible mode 'heave' has the name of a DOF"),
            std::string::npos);
  EXPECT_NE(error(two, ", modes: [beam1]").find("hydro.modes names 1 modes"), std::string::npos);
  EXPECT_NE(error(two, ", modes: [beam1, beam1]").find("must name each of the DOFs beam1, beam2 once"),
            std::string::npos);
  EXPECT_NE(error(two, ", approach: multibody").find("need approach: generalized"), std::string::npos);
}

// Rates that are not finite are traced to where they came from: a heave stiffness of 1e308 N/m at
// 10 m of heave overflows in the hydrostatics, which the error names with the DOF and the time.
TEST(System, RatesThatAreNotFiniteNameTheComponentAndTheDof) {
  auto h = cylinder_hydro(0.0);
  h.stiffness(2, 2) = 1.0e308;
  const tdsim::System system(cylinder_model("overflow", h, "simulation: {duration: 10, dt: 0.01}\n"));
  auto s = system.initial_state();
  s.q[2] = 10.0;
  s.t = 2.5;
  Eigen::VectorXd acceleration, rates;
  try {
    system.rates(s, acceleration, rates);
    ADD_FAILURE() << "no error";
  } catch (const meshes::Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("the rates are not finite at t = 2.5 s: the ", 0), 0u) << message;
    EXPECT_NE(message.find("gave a load on heave that is not finite"), std::string::npos) << message;
  }
  s.q[2] = std::nan("");  // a state that is not finite: the step, not a component
  try {
    system.rates(s, acceleration, rates);
    ADD_FAILURE() << "no error";
  } catch (const meshes::Error& e) {
    EXPECT_NE(std::string(e.what()).find("heave is not finite: the step is unstable"), std::string::npos) << e.what();
  }
}

// An unstable pitch (hydrostatic −4e8 N m/rad against gravity's 1.6e8) grows as e^{t/1.2 s} and stays
// finite while the platform turns over: the run stops at 90° with the DOF and the time.
TEST(System, RunawayAmplitudeStopsTheRunWithTheDofAndTime) {
  auto h = cylinder_hydro(0.0);
  h.stiffness(4, 4) = -4.0e8;
  const auto config = cylinder_model("runaway", h, "simulation: {duration: 60, dt: 0.01}\ninitial: {pitch: 0.001}\n");
  const tdsim::System system(config);
  try {
    tdsim::simulate(system, system.initial_state(), tdsim::run_options(system));
    ADD_FAILURE() << "the capsizing run finished";
  } catch (const meshes::Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("the simulation ran away at t = "), std::string::npos) << message;
    EXPECT_NE(message.find("pitch reached"), std::string::npos) << message;
    const double t = std::stod(message.substr(message.find("t = ") + 4));
    // from 0.001 rad to π/2 at the growth rate 1/τ: t ≈ τ ln(1571 / 2) (cosh start), τ ≈ 1.2 s
    EXPECT_GT(t, 4.0);
    EXPECT_LT(t, 15.0);
    // The rows up to the stop are kept (the CLI writes them, marked INCOMPLETE).
    const auto* stopped = dynamic_cast<const tdsim::RunStopped*>(&e);
    ASSERT_NE(stopped, nullptr);
    ASSERT_FALSE(stopped->partial.rows.empty());
    EXPECT_LE(stopped->partial.rows.back()[0], t + 0.01);
    EXPECT_GT(stopped->partial.rows.back()[0], t - 1.0);
  }
}

// A State is a value: a copy taken mid-run with convolution radiation (its q̇ history is the
// component's discrete state) and advanced on its own leaves the original as it was, and the
// original advanced the same way afterwards ends bit-identical to the copy.
TEST(System, StateCopiedMidRunIsIndependent) {
  auto h = cylinder_hydro(0.0);
  h.damping_of = [](double w) {  // a B(ω) with memory
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(6, 6);
    b(2, 2) = 4.0e5 * w * w / std::pow(1.0 + w * w, 2);
    return b;
  };
  const auto config = cylinder_model("state-copy", h, "simulation: {duration: 60, dt: 0.02}\ninitial: {heave: 0.5}\n");
  const tdsim::System system(tdsim::load_model_config(config.file, {"hydro.radiation=convolution"}));
  tdsim::Stepper stepper(system, tdsim::make_integrator("rk4", "test"));
  auto original = system.initial_state();
  for (int k = 0; k < 200; ++k) stepper.advance(original, 0.02);
  const auto memory_force = [&](const tdsim::State& s) {
    Eigen::VectorXd a, rates;
    tdsim::RatesWorkspace w;
    system.rates(s, s.discrete, a, rates, w);
    return Eigen::VectorXd(w.force);
  };
  const Eigen::VectorXd force_before = memory_force(original);
  const Eigen::VectorXd q_before = original.q, v_before = original.v;
  auto copy = original;
  tdsim::Stepper other(system, tdsim::make_integrator("rk4", "test"));
  for (int k = 0; k < 300; ++k) other.advance(copy, 0.02);
  EXPECT_GT((copy.q - q_before).norm(), 1e-3);  // the copy moved on
  EXPECT_EQ(original.q, q_before);
  EXPECT_EQ(original.v, v_before);
  EXPECT_EQ(memory_force(original), force_before);  // the original's history is untouched
  tdsim::Stepper again(system, tdsim::make_integrator("rk4", "test"));
  for (int k = 0; k < 300; ++k) again.advance(original, 0.02);
  EXPECT_EQ(original.q, copy.q);
  EXPECT_EQ(original.v, copy.v);
  EXPECT_EQ(original.t, copy.t);
}

// A state-space fit the passivity correction leaves not dissipative stops the run, saying how to go
// on; hydro.allow_not_dissipative runs it anyway. The surge–heave B exceeds √(B11 B33) by 1 % at every
// ω (indefinite), and hydro.passivity_seconds: 0 leaves the correction no time.
TEST(System, NotDissipativeFitIsRefusedUnlessAllowed) {
  auto h = cylinder_hydro(0.0);
  h.damping_of = [](double w) {
    const double f = 4.0e5 * w * w / std::pow(1.0 + w * w, 2);
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(6, 6);
    b(0, 0) = f;
    b(2, 2) = 2.0 * f;
    b(0, 2) = b(2, 0) = 1.01 * std::sqrt(2.0) * f;
    return b;
  };
  const auto base = cylinder_model("not-dissipative", h, "simulation: {duration: 10, dt: 0.02}\n");
  const std::vector<std::string> fit = {"hydro.radiation=state-space", "hydro.passivity_seconds=0"};
  try {
    const tdsim::System system(tdsim::load_model_config(base.file, fit));
    ADD_FAILURE() << "a fit that is not dissipative was accepted";
  } catch (const meshes::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("is not dissipative"), std::string::npos) << message;
    EXPECT_NE(message.find("ran out of time"), std::string::npos) << message;
    EXPECT_NE(message.find("hydro.allow_not_dissipative: true"), std::string::npos) << message;
  }
  auto allowed = fit;
  allowed.push_back("hydro.allow_not_dissipative=true");
  const tdsim::System system(tdsim::load_model_config(base.file, allowed));
  const auto& notes = system.notes();
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(),
                          [](const std::string& n) { return n.find("NOT dissipative") != std::string::npos; }));
}
