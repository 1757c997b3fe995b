// `approach: multibody` (issue #5) on a coarse deep-water WindWEC pitching case: bemgen writes the
// generalized database (6 rigid + the hinge) and the per-component-rigid one (6 modes per body) from
// the same mesh; tdsim reduces the second through shapefn's T. The two routes must give the same
// linear model and the same time series; the PTO power must be the damper's ½ b ω² |q̂|²; the
// reduced hydrostatics must be the Hessian of the buoyancy under shapefn's exact kinematics.
// Units: SI (m, rad, N, N m, W).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include "../meshes/helpers.hpp"
#include "meshes/build.hpp"
#include "meshes/error.hpp"
#include "meshes/hydrostatics.hpp"
#include "shapefn/kinematics.hpp"
#include "tdsim/analysis.hpp"
#include "tdsim/multibody.hpp"
#include "tdsim/simulation.hpp"
#include "tdsim/system.hpp"

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

/// The two databases: the example's substructure coarsened (as scripts/bench_tdsim.sh) and in deep
/// water; 20 frequencies 0.1…3 rad/s, ω = 0 and ∞, one heading. ctest runs every test in its own
/// process, so they are built once per set of tool binaries (keyed by their times) and shared.
class Multibody : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::size_t key = std::hash<std::string>{}(test::source_dir().string());
    for (const char* tool : {"meshes", "shapefn", "bemgen"}) {
      const auto stamp = std::filesystem::last_write_time(std::filesystem::path(BIN_DIR) / tool);
      key = key * 31 + static_cast<std::size_t>(stamp.time_since_epoch().count());
    }
    dir_ = std::filesystem::temp_directory_path() / fmt::format("howiwaes-test-tdsim-multibody-{:x}", key);
    if (std::filesystem::exists(dir_ / "complete")) return;
    const auto work = test::scratch_dir(fmt::format("tdsim-multibody-{}", ::getpid()));
    build_databases(work);
    if (HasFatalFailure()) return;
    std::ofstream(work / "complete") << "done\n";
    std::error_code ignored;  // another test process may have finished first: then its copy is used
    std::filesystem::rename(work, dir_, ignored);
    std::filesystem::remove_all(work, ignored);
  }

  static void build_databases(const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir / "db");
    std::string sub = slurp(test::source_dir() / "examples/windwec/substructure-pitching.yaml");
    replace(sub, "panel_size: 1.5", "panel_size: 4.0");
    replace(sub, "panel_size: 0.6", "panel_size: 1.2");
    replace(sub, "depth: 320.0", "depth: inf");
    std::ofstream(dir / "substructure.yaml") << sub;
    const auto ok = [](const test::Run& r) { ASSERT_EQ(r.status, 0) << r.err; };
    const std::string s = (dir / "substructure.yaml").string(), mesh = (dir / "m.gdf").string();
    ok(test::run_tool("meshes", "build " + s + " -o " + mesh));
    ok(test::run_tool("shapefn", s + " --mesh " + mesh + " -o " + (dir / "m.modes").string()));
    for (const std::string modes : {"m.modes", "per-component-rigid"}) {
      const std::string name = modes == "m.modes" ? "generalized" : "multibody";
      std::ofstream(dir / (name + ".yaml"))
          << "substructure: substructure.yaml\nmesh: m.gdf\nmodes: " << modes
          << "\nfrequencies: {omega: {start: 0.1, stop: 3.0, step: 0.15}}\ninclude_limits: true\n"
             "headings_deg: [0]\noutput: db/"
          << name << "\n";
      ok(test::run_tool("bemgen", (dir / (name + ".yaml")).string() + " --quiet"));
    }
  }

  /// The WindWEC model on `database` (generalized or multibody) in regular waves, drag off (linear).
  static tdsim::ModelConfig model(const std::string& database, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> o = {
        "substructure=" + (dir_ / "substructure.yaml").string(),
        "hydro.database=" + (dir_ / "db" / database).string(),
        "hydro.approach=" + database,
        "hydro.drag_members=[]",
        "mooring={type: linear, stiffness: {surge: 41180, sway: 41180, heave: 11940, roll: 3.111e8, pitch: 3.111e8, "
        "yaw: 1.156e7, surge-pitch: -2.821e6, sway-roll: 2.821e6}, force: {heave: -1.607e6}}",  // deep water: no seabed
        "waves={type: regular, height: 2.0, period: 8.0, heading_deg: 0}",
        "simulation={duration: 400, dt: 0.0125, integrator: rk4, ramp: 20, discard: 200}",
        "output.file=" + (dir_ / (database + ".out")).string(),
    };
    o.insert(o.end(), extra.begin(), extra.end());
    return tdsim::load_model_config(test::source_dir() / "examples/windwec/hydro-pitching.yaml", o);
  }

  /// The regular-wave run on `database`, simulated once for every test that reads it.
  static const tdsim::RunResult& run(const std::string& database) {
    auto& slot = runs_[database];
    if (!slot) {
      const tdsim::System system(model(database));
      slot = tdsim::simulate(system, system.initial_state(), tdsim::run_options(system));
    }
    return *slot;
  }

  static int channel(const tdsim::RunResult& r, const std::string& name) {
    for (std::size_t k = 0; k < r.channels.size(); ++k) {
      if (r.channels[k].name == name) return static_cast<int>(k);
    }
    ADD_FAILURE() << "no channel " << name;
    return 0;
  }

  static std::filesystem::path dir_;
  static std::map<std::string, std::optional<tdsim::RunResult>> runs_;
};

std::filesystem::path Multibody::dir_;
std::map<std::string, std::optional<tdsim::RunResult>> Multibody::runs_;

TEST_F(Multibody, ReducedCoefficientsEqualTheGeneralizedDatabase) {
  const tdsim::System gen(model("generalized")), mb(model("multibody"));
  const auto &g = gen.database(), &m = mb.database();
  ASSERT_EQ(m.mode_count(), 7);
  ASSERT_EQ(m.omega.size(), g.omega.size());
  // bemgen's own identity A_gen = Tᵀ A_mb T (tests/bemgen/test_generalized.cpp), here through the
  // WAMIT files (6 significant digits) and tdsim's reader.
  const double digits = 2e-5;
  for (Eigen::Index k = 0; k < g.omega.size(); ++k) {
    const auto i = static_cast<std::size_t>(k);
    EXPECT_LT((m.added_mass[i] - g.added_mass[i]).norm(), digits * g.added_mass[i].norm()) << g.omega[k];
    EXPECT_LT((m.damping[i] - g.damping[i]).norm(), digits * g.damping[i].norm()) << g.omega[k];
    EXPECT_LT((m.excitation[i] - g.excitation[i]).norm(), digits * g.excitation[i].norm()) << g.omega[k];
  }
  EXPECT_LT((m.added_mass_infinite - g.added_mass_infinite).norm(), digits * g.added_mass_infinite.norm());
  ASSERT_TRUE(m.added_mass_zero && g.added_mass_zero);
  EXPECT_LT((*m.added_mass_zero - *g.added_mass_zero).norm(), digits * g.added_mass_zero->norm());
  // F0 is first order, so Tᵀ F0_mb is bemgen's ρg ∬ z (U·n) dS of the generalized modes.
  EXPECT_LT((m.static_buoyancy - g.static_buoyancy).norm(), digits * g.static_buoyancy.norm());
}

// The consistent C against two routes it is not computed from: (1) the generalized database's .hst,
// where bemgen writes its exact linearisation from the whole mesh (bemgen/README.md, "Outputs"); (2) the
// Hessian of the buoyancy potential by central differences of shapefn's moved_point — the waterplane
// term ρg ∬ w_i w_j dA (meshes' waterplane moments, w affine per component) plus −ρg V_c ∂²z_B,c/∂q_i∂q_j
// — with WAMIT's rotation convention on the platform's rotations (C46 = −ρgV x_B, C64 = 0, as the
// classic matrix of the WAMIT User Manual, "hydrostatic coefficients").
TEST_F(Multibody, HydrostaticsAreTheExactLinearisation) {
  const tdsim::System gen(model("generalized")), mb(model("multibody"));
  const Eigen::MatrixXd c = mb.database().hydrostatic_stiffness, hst = gen.database().hydrostatic_stiffness;
  const double scale = hst.norm();
  EXPECT_LT((c - hst).norm(), 1e-7 * scale) << "multibody\n" << c << "\ngeneralized .hst\n" << hst;
  EXPECT_LT((c - c.transpose()).bottomRightCorner(1, 7).norm(), 1e-9 * scale);  // the hinge rows: a Hessian

  const auto& s = mb.structure().substructure();
  const auto& modes = mb.structure().modes();
  const auto whole = meshes::build_mesh(s).whole;
  const double rho_g = s.water.density * s.water.gravity;
  const int n = 7;
  Eigen::MatrixXd hessian = Eigen::MatrixXd::Zero(n, n);
  const double h = 1e-3;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d r = shapefn::component_reference(s, k);
    const auto hk = meshes::compute_hydrostatics(whole, r, k);
    const Eigen::MatrixXd t = shapefn::kinematic_map(s, modes, k);
    // w = t_z + θ_x (y − y_r) − θ_y (x − x_r) on the waterplane: ∬ w w dA in (heave, roll, pitch).
    Eigen::Matrix3d moments;
    const double xf = hk.waterplane_centroid.x() - r.x(), yf = hk.waterplane_centroid.y() - r.y();
    const double area = hk.waterplane_area;
    moments << area, area * yf, -area * xf, area * yf, hk.waterplane_ixx, -hk.waterplane_ixy, -area * xf,
        -hk.waterplane_ixy, hk.waterplane_iyy;
    const Eigen::MatrixXd w = t.middleRows(2, 3);
    hessian += rho_g * w.transpose() * moments * w;
    const auto height = [&](const Eigen::VectorXd& q) { return shapefn::moved_point(s, modes, k, q, hk.cob).z(); };
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const Eigen::VectorXd ei = h * Eigen::VectorXd::Unit(n, i), ej = h * Eigen::VectorXd::Unit(n, j);
        const double d2 = (height(ei + ej) - height(ei - ej) - height(ej - ei) + height(-ei - ej)) / (4 * h * h);
        hessian(i, j) -= rho_g * hk.volume * d2;
      }
    }
  }
  const auto all = meshes::compute_hydrostatics(whole, s.reference_point);
  const Eigen::Vector3d arm = all.cob - s.reference_point;
  const double weight = rho_g * all.volume;
  Eigen::MatrixXd wamit = hessian;
  wamit(3, 5) -= 0.5 * weight * arm.x();
  wamit(5, 3) += 0.5 * weight * arm.x();
  wamit(4, 5) -= 0.5 * weight * arm.y();
  wamit(5, 4) += 0.5 * weight * arm.y();
  EXPECT_LT((c - wamit).norm(), 1e-6 * scale) << "C\n" << c << "\nfinite differences\n" << wamit;
  // The lever-arm terms are there: Tᵀ C_mb T alone misses ρgV_wec (z_p − z_r) in pitch–hinge.
  const Eigen::MatrixXd t = tdsim::stacked_kinematic_map(s, modes);
  const tdsim::HydroDatabase raw = tdsim::read_wamit(dir_ / "db/multibody", s.water);
  const Eigen::MatrixXd naive = t.transpose() * raw.hydrostatic_stiffness * t;
  EXPECT_GT(std::abs(naive(4, 6) - c(4, 6)), 1e-3 * std::abs(c(6, 6)));
}

TEST_F(Multibody, LinearisationEqualsTheGeneralizedOne) {
  const tdsim::System gen(model("generalized")), mb(model("multibody"));
  for (const double period : {5.0, 8.0, 12.0, 20.0}) {
    const double omega = 2 * std::numbers::pi / period;
    const Eigen::VectorXcd a = tdsim::response_amplitude(gen, omega), b = tdsim::response_amplitude(mb, omega);
    EXPECT_LT((a - b).norm(), 1e-4 * a.norm()) << "T = " << period << " s\n" << a << "\n" << b;
  }
}

TEST_F(Multibody, TimeSeriesEqualTheGeneralizedOnes) {
  const auto &a = run("generalized"), &b = run("multibody");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (const std::string name : {"PtfmSurge", "PtfmHeave", "PtfmPitch", "WEC1Q", "WEC1Pwr"}) {
    const int k = channel(a, name);
    double difference = 0, reference = 0;
    for (std::size_t i = 0; i < a.rows.size(); ++i) {
      difference += std::pow(a.rows[i][k] - b.rows[i][k], 2);
      reference += std::pow(a.rows[i][k], 2);
    }
    // Issue #5 asks for 0.5 % RMS. Both routes carry the same data to the files' 7 digits and fit at
    // the same tolerance (270 states each), but each corrects its own fit for passivity, and which
    // frequencies that iteration constrains follows 7-digit differences (K moved by 0.41 % and
    // 0.50 %): measured 3.3e-4 at most.
    EXPECT_LT(std::sqrt(difference / reference), 1e-3) << name;
  }
}

// Paper eq. 23 for a linear damper in steady sinusoidal motion q = q̂ cos(ωt + φ): the mean of
// −F q̇ = b q̇² is ½ b ω² |q̂|²; q̂ from a least-squares sinusoid fit of WEC1Q over whole periods.
TEST_F(Multibody, PtoPowerIsTheDampersMeanDissipation) {
  const auto& r = run("multibody");
  const int q = channel(r, "WEC1Q"), power = channel(r, "WEC1Pwr");
  const double omega = 2 * std::numbers::pi / 8.0, b = 1.146e9, t0 = 200.0, t1 = 200.0 + 25 * 8.0;
  std::vector<std::array<double, 4>> samples;  // t, cos, sin, q (rad)
  double mean_power = 0;
  for (const auto& row : r.rows) {
    if (row[0] < t0 - 1e-9 || row[0] >= t1 - 1e-9) continue;
    samples.push_back({row[0], std::cos(omega * row[0]), std::sin(omega * row[0]), row[q] * std::numbers::pi / 180});
    mean_power += row[power];
  }
  mean_power /= static_cast<double>(samples.size());
  Eigen::MatrixXd design(samples.size(), 3);
  Eigen::VectorXd values(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    design.row(static_cast<Eigen::Index>(i)) << 1.0, samples[i][1], samples[i][2];
    values[static_cast<Eigen::Index>(i)] = samples[i][3];
  }
  const Eigen::Vector3d fit = design.colPivHouseholderQr().solve(values);
  const double amplitude = std::hypot(fit[1], fit[2]);
  ASSERT_GT(amplitude, 1e-3);
  EXPECT_NEAR(mean_power, 0.5 * b * omega * omega * amplitude * amplitude, 0.01 * mean_power);
  // And the amplitude is the linear model's (both routes are linear here).
  const tdsim::System mb(model("multibody"));
  EXPECT_NEAR(amplitude, std::abs(tdsim::response_amplitude(mb, omega)[6]), 0.01 * amplitude);
}

namespace {

/// The InputError a System on `c` gives, or "no error".
std::string message(const tdsim::ModelConfig& c) {
  try {
    tdsim::System s(c);
  } catch (const meshes::InputError& e) {
    return e.what();
  }
  return "no error";
}

/// The database's files without the sidecar, as WAMIT output comes; `swap` exchanges bodies 1 and 2
/// (modes 1–6 and 7–12) in every index column, as a WAMIT run listing the bodies the other way round.
std::filesystem::path bare_copy(const std::filesystem::path& prefix, const std::string& name, bool swap = false) {
  const auto dir = test::scratch_dir("tdsim-multibody-" + name);
  const std::map<std::string, std::vector<int>> index_columns = {{".1", {1, 2}}, {".3", {2}}, {".hst", {0, 1}}};
  for (const auto& [ext, columns] : index_columns) {
    std::ifstream in(prefix.string() + ext);
    std::ofstream out(dir / (prefix.filename().string() + ext));
    out << " WAMIT Numeric Output -- Filename  " << prefix.filename().string() << ext << "\n";  // NUMHDR = 1
    for (std::string line; std::getline(in, line);) {
      std::istringstream words(line);
      std::vector<std::string> fields{std::istream_iterator<std::string>(words), {}};
      for (int c : columns) {
        const int mode = std::stoi(fields[std::size_t(c)]);
        if (swap) fields[std::size_t(c)] = std::to_string(mode <= 6 ? mode + 6 : mode - 6);
      }
      out << fmt::format("{}\n", fmt::join(fields, " "));
    }
  }
  return dir / prefix.filename();
}

}  // namespace

// WAMIT-format output without our sidecar, as other tools deliver it (with a NUMHDR header line):
// two bodies named by hydro.bodies — in either WAMIT order — and the generalized mode named by
// hydro.modes give the linear model of the sidecar routes; without those names a 12- or 7-mode
// database is refused, never matched to the DOFs by its count.
TEST_F(Multibody, WamitOutputWithoutSidecarNeedsItsBodiesAndModesNamed) {
  const tdsim::System gen(model("generalized"));
  const auto multibody = bare_copy(dir_ / "db/multibody", "plain"),
             swapped = bare_copy(dir_ / "db/multibody", "swapped", true);
  const auto generalized = bare_copy(dir_ / "db/generalized", "generalized");
  const tdsim::System plain(
      model("multibody", {"hydro.database=" + multibody.string(), "hydro.bodies=[platform, wec]"}));
  const tdsim::System reversed(
      model("multibody", {"hydro.database=" + swapped.string(), "hydro.bodies=[wec, platform]"}));
  const tdsim::System named(model("generalized", {"hydro.database=" + generalized.string(), "hydro.modes=[wec_ry]"}));
  for (const double period : {5.0, 8.0, 12.0, 20.0}) {
    const double omega = 2 * std::numbers::pi / period;
    const Eigen::VectorXcd expected = tdsim::response_amplitude(gen, omega);
    for (const tdsim::System* s : {&plain, &reversed, &named}) {
      EXPECT_LT((tdsim::response_amplitude(*s, omega) - expected).norm(), 1e-4 * expected.norm()) << period;
    }
  }
  EXPECT_NE(message(model("generalized", {"hydro.database=" + multibody.string()})).find("no sidecar to name them"),
            std::string::npos);
  EXPECT_NE(message(model("generalized", {"hydro.database=" + generalized.string()})).find("hydro.modes"),
            std::string::npos);
  EXPECT_NE(message(model("multibody", {"hydro.database=" + multibody.string(), "hydro.bodies=[platform, float]"}))
                .find("'float' is not a component"),
            std::string::npos);
}

TEST_F(Multibody, RefusesDatabasesThatAreNotPerComponentRigid) {
  // The generalized database: 7 modes, not 6 per component.
  EXPECT_NE(message(model("generalized", {"hydro.approach=multibody"})).find("needs 6 per component"),
            std::string::npos);
  // The per-component-rigid files without their sidecar.
  const auto bare = test::scratch_dir("tdsim-multibody-bare");
  for (const char* ext : {".1", ".3", ".hst"}) {
    std::filesystem::copy_file(dir_ / "db" / (std::string("multibody") + ext), bare / (std::string("multibody") + ext));
  }
  EXPECT_NE(message(model("multibody", {"hydro.database=" + (bare / "multibody").string()})).find("no sidecar"),
            std::string::npos);
}

}  // namespace
