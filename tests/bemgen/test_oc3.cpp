// The OC3-Hywind spar (examples/oc3, meshed by meshes) against the real WAMIT run in
// ../shared/data/oc3 (Spar.1, Spar.3, Spar.hst: the OpenFAST regression case 5MW_OC3Spar_DLL_WTurb_WavesIrr,
// Jonkman 2010, NREL/TP-500-47535; h = 320 m): issue #4's acceptance. A11, A33, A55, A15, B11, B33,
// B55 and |X1|, |X3|, |X5| at heading 0 within 3 % of the WAMIT curve's maximum over ω = 0.1–2.5
// rad/s; C33 and C55 within 1 %. WAMIT's files are nondimensional (ULEN = 1): Ā = A/ρ, B̄ = B/(ρω),
// X̄ = X/(ρg), C̄ = C/(ρg); here everything is compared in those units. Skips without ../shared.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <numbers>

#include "bemgen/hydrostatics.hpp"
#include "bemgen/solver.hpp"
#include "helpers.hpp"
#include "meshes/build.hpp"
#include "wamit_files.hpp"

namespace {

constexpr double kPi = std::numbers::pi;

// One WAMIT curve: ω (rad/s, from the file's period) → value.
using Curve = std::map<double, double>;

struct WamitRun {
  std::map<std::pair<int, int>, Curve> added_mass, damping;  // .1: PER I J Ā B̄
  std::map<int, Curve> excitation;                           // .3 at β = 0: |X̄|
  Eigen::MatrixXd stiffness;                                 // .hst: C̄
  Eigen::MatrixXd zero_frequency;                            // .1 at PER = −1: Ā(0)
};

// The six rigid modes' curves at the finite periods (the limits left out), from the files as read.
WamitRun curves(const test::WamitFiles& files) {
  WamitRun run;
  for (const auto& [period, a] : files.added_mass) {
    if (period <= 0.0) continue;
    for (int i = 1; i <= 6; ++i) {
      for (int j = 1; j <= 6; ++j) {
        run.added_mass[{i, j}][2.0 * kPi / period] = a(i - 1, j - 1);
        run.damping[{i, j}][2.0 * kPi / period] = files.damping.at(period)(i - 1, j - 1);
      }
    }
  }
  for (const auto& [key, x] : files.excitation) {
    const auto [period, heading] = key;
    if (period <= 0.0 || heading != 0.0) continue;
    for (int i = 1; i <= 6; ++i) run.excitation[i][2.0 * kPi / period] = std::abs(x(i - 1));
  }
  run.stiffness = files.stiffness;
  run.zero_frequency = files.added_mass.at(-1.0);
  return run;
}

constexpr double kOmegaMin = 0.1, kOmegaMax = 2.5;

double curve_maximum(const Curve& curve) {
  double m = 0.0;
  for (const auto& [omega, value] : curve) {
    if (omega > kOmegaMin - 1e-4 && omega < kOmegaMax + 1e-4) m = std::max(m, std::abs(value));
  }
  return m;
}

// The file's value at the WAMIT frequency nearest to ω (the test solves at those frequencies).
double at(const Curve& curve, double omega) {
  auto it = curve.lower_bound(omega - 1e-4);
  EXPECT_TRUE(it != curve.end() && std::abs(it->first - omega) < 1e-4) << "no WAMIT frequency at " << omega;
  return it == curve.end() ? 0.0 : it->second;
}

class Oc3 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (test::shared_data().empty()) return;
    wamit_ = new WamitRun(curves(test::read_wamit_files(test::shared_data() / "oc3/Spar", 6)));
    substructure_ =
        new meshes::Substructure(meshes::load_substructure(test::source_dir() / "examples/oc3/substructure.yaml"));
    whole_ = new meshes::PanelMesh(meshes::build_mesh(*substructure_).whole);
    const auto body = bemgen::make_body(*whole_, bemgen::rigid_modes(substructure_->reference_point));
    finite_depth_ = new bemgen::Solver(body, substructure_->water);
    meshes::Water deep = substructure_->water;
    deep.depth = std::numeric_limits<double>::infinity();
    deep_ = new bemgen::Solver(body, deep);
  }
  static void TearDownTestSuite() {
    delete deep_;
    delete finite_depth_;
    delete whole_;
    delete substructure_;
    delete wamit_;
  }
  void SetUp() override {
    if (!wamit_) GTEST_SKIP() << "../shared/data is absent";
  }
  static bemgen::FrequencyResult solve(const bemgen::Solver& solver, double omega) {
    bemgen::Problem p;
    p.omega = omega;
    p.headings_rad = {0.0};
    return solver.solve(p);
  }
  static WamitRun* wamit_;
  static meshes::Substructure* substructure_;
  static meshes::PanelMesh* whole_;
  static bemgen::Solver *finite_depth_, *deep_;
};
WamitRun* Oc3::wamit_ = nullptr;
meshes::Substructure* Oc3::substructure_ = nullptr;
meshes::PanelMesh* Oc3::whole_ = nullptr;
bemgen::Solver* Oc3::finite_depth_ = nullptr;
bemgen::Solver* Oc3::deep_ = nullptr;

TEST_F(Oc3, HydrostaticsMatchWamit) {
  const double rho = substructure_->water.density, g = substructure_->water.gravity;
  const auto c = bemgen::rigid_hydrostatics(meshes::compute_hydrostatics(*whole_, substructure_->reference_point),
                                            substructure_->reference_point, rho, g);
  // Measured: C33 +0.18 % (WAMIT's waterline polygon has 0.18 % less than the circle's area), C55 +0.18 %.
  for (int k : {2, 4}) {
    const double reference = wamit_->stiffness(k, k);
    EXPECT_NEAR(c(k, k) / (rho * g), reference, 0.01 * std::abs(reference)) << "C" << k + 1 << k + 1;
  }
}

// Where the seabed matters (k₀h < 3, ω < 0.3 rad/s) the finite-depth solver; from ω = 0.4 on, deep
// water, which differs from the 320 m solution there by < 0.3 % (checked at ω = 0.4, B33 the most:
// 0.16 %; less beyond).
// Measured with the example's 1,860 panels at all 49 WAMIT frequencies in 0.1–2.5 rad/s (bemgen/README.md):
// A11 +1.33 %, A33 +0.28 %, A55 +1.30 %, A15 −1.32 %, B11 +1.57 %, B33 +0.39 %, B55 +1.75 %,
// |X1| +0.70 %, |X3| −0.35 %, |X5| +0.69 % of each curve's maximum at worst.
TEST_F(Oc3, RadiationAndExcitationMatchWamitWithinThreePercent) {
  const std::vector<double> finite_omegas{0.1, 0.25, 0.4}, deep_omegas{0.4, 0.5, 0.7, 0.9, 1.15, 1.5, 2.0, 2.5};
  const double rho = substructure_->water.density, g = substructure_->water.gravity;
  const std::pair<int, int> radiation[] = {{1, 1}, {3, 3}, {5, 5}, {1, 5}};
  const auto compare = [&](const bemgen::FrequencyResult& r) {
    const double omega = r.problem.omega;
    for (const auto& [i, j] : radiation) {
      const auto& a = wamit_->added_mass.at({i, j});
      EXPECT_NEAR(r.added_mass(i - 1, j - 1) / rho, at(a, omega), 0.03 * curve_maximum(a))
          << "A" << i << j << " at " << omega;
      if (i != j) continue;  // B15 is not among the criteria
      const auto& b = wamit_->damping.at({i, j});
      EXPECT_NEAR(r.damping(i - 1, j - 1) / (rho * omega), at(b, omega), 0.03 * curve_maximum(b))
          << "B" << i << j << " at " << omega;
    }
    for (int i : {1, 3, 5}) {
      const auto& x = wamit_->excitation.at(i);
      EXPECT_NEAR(std::abs(r.excitation(i - 1, 0)) / (rho * g), at(x, omega), 0.03 * curve_maximum(x))
          << "|X" << i << "| at " << omega;
    }
  };
  bemgen::FrequencyResult finite_at_switch;
  for (double omega : finite_omegas) {
    finite_at_switch = solve(*finite_depth_, omega);
    compare(finite_at_switch);
  }
  for (double omega : deep_omegas) {
    const auto r = solve(*deep_, omega);
    compare(r);
    if (omega != finite_omegas.back()) continue;
    for (int i : {0, 2, 4}) {
      EXPECT_NEAR(r.added_mass(i, i), finite_at_switch.added_mass(i, i), 0.003 * r.added_mass(i, i)) << i;
      EXPECT_NEAR(r.damping(i, i), finite_at_switch.damping(i, i), 0.003 * r.damping(i, i)) << i;
      EXPECT_NEAR(std::abs(r.excitation(i, 0)), std::abs(finite_at_switch.excitation(i, 0)),
                  0.003 * std::abs(r.excitation(i, 0)))
          << i;
    }
  }
}

// ω = 0 in 320 m (WAMIT's PER = −1): the rigid-lid problem with the seabed, without the divergent
// constant of the Green function (finite_depth_green.hpp). WAMIT's A33(0) = 244.21 lies 0.75 below
// its A33 at 0.05 rad/s, as the dropped (A_wp²/(2πh))(ln(2/(k₀h)) − γ) = 0.742 predicts.
// Measured: A11 +1.33 %, A33 +0.28 %, A55 +1.30 %, A15 +1.32 %, the offsets of the finite frequencies.
TEST_F(Oc3, ZeroFrequencyLimitMatchesWamit) {
  bemgen::Problem zero;
  zero.kind = bemgen::Problem::Kind::Zero;
  const auto r = finite_depth_->solve(zero);
  const double rho = substructure_->water.density;
  for (const auto& [i, j] : {std::pair{1, 1}, std::pair{3, 3}, std::pair{5, 5}, std::pair{1, 5}}) {
    const double reference = wamit_->zero_frequency(i - 1, j - 1);
    std::printf("A%d%d(0): bemgen %.5g, WAMIT %.5g (%+.2f %%)\n", i, j, r.added_mass(i - 1, j - 1) / rho, reference,
                100.0 * (r.added_mass(i - 1, j - 1) / rho / reference - 1.0));
    EXPECT_NEAR(r.added_mass(i - 1, j - 1) / rho, reference, 0.02 * std::abs(reference)) << "A" << i << j << "(0)";
  }
}

}  // namespace
