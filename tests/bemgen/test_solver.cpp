// The radiation–diffraction solver on the floating hemisphere (examples/hemisphere, 944 panels)
// against Hulme (1982), J. Fluid Mech. 121, tables 1 (heave) and 2 (surge), as transcribed in
// MarineHydro.jl paper/HulmeData.jl (heave also in LHEEA Hulme_Heaving_Sphere); normalised as
// A/(ρ 2πa³/3) and B/(ρ 2πa³ω/3) at Ka = ω²a/g. Plus physics checks that need no table.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Eigenvalues>
#include <numbers>

#include "bemgen/solver.hpp"
#include "helpers.hpp"
#include "meshes/build.hpp"

namespace {

constexpr double kPi = std::numbers::pi;

class Hemisphere : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    substructure_ = new meshes::Substructure(
        meshes::load_substructure(test::source_dir() / "examples/hemisphere/substructure.yaml"));
    const auto whole = meshes::build_mesh(*substructure_).whole;
    solver_ = new bemgen::Solver(bemgen::make_body(whole, bemgen::rigid_modes(substructure_->reference_point)),
                                 substructure_->water);
  }
  static void TearDownTestSuite() {
    delete solver_;
    delete substructure_;
  }
  static bemgen::FrequencyResult at(double ka, std::vector<double> headings = {}) {
    bemgen::Problem p;
    p.omega = std::sqrt(ka * substructure_->water.gravity);
    p.headings_rad = std::move(headings);
    return solver_->solve(p);
  }
  static double scale() { return substructure_->water.density * 2.0 * kPi / 3.0; }
  static meshes::Substructure* substructure_;
  static bemgen::Solver* solver_;
};
meshes::Substructure* Hemisphere::substructure_ = nullptr;
bemgen::Solver* Hemisphere::solver_ = nullptr;

struct HulmeRow {
  double ka, heave_a, heave_b, surge_a, surge_b;
};
// Hulme (1982) tables 1 (heave) and 2 (surge), every row from Ka = 0.1 to 3 but Ka = 2.5: that is
// the hemisphere's first irregular frequency, where a solver without the interior lid is wrong
// (heave damping 3 % low at 944 panels); it is checked with the lid below.
constexpr HulmeRow kHulme[] = {
    {0.1, 0.8627, 0.1816, 0.5223, 0.001},  {0.2, 0.7938, 0.2793, 0.5515, 0.0082}, {0.3, 0.7157, 0.3254, 0.5848, 0.0255},
    {0.4, 0.6452, 0.3410, 0.6175, 0.0557}, {0.5, 0.5861, 0.3391, 0.6439, 0.0987}, {0.6, 0.5381, 0.3271, 0.6586, 0.1516},
    {0.7, 0.4999, 0.3098, 0.6682, 0.2092}, {0.8, 0.4698, 0.2899, 0.6421, 0.2653}, {0.9, 0.4464, 0.2691, 0.6127, 0.3145},
    {1.0, 0.4284, 0.2484, 0.5740, 0.3535}, {1.2, 0.4047, 0.2096, 0.4860, 0.3978}, {1.4, 0.3924, 0.1756, 0.4038, 0.406},
    {1.6, 0.3871, 0.1469, 0.3371, 0.3929}, {1.8, 0.3864, 0.1229, 0.2866, 0.3695}, {2.0, 0.3884, 0.1031, 0.2493, 0.3424},
    {3.0, 0.4111, 0.0452, 0.1720, 0.2237}};

// Issue #4: within 2 % of Hulme with at most 2,000 panels. Measured with the example's 944 panels
// (mean normal velocity collocated near each source): within 0.4 % but at Ka = 0.7 in surge, −1.3 %
// from a table value that lies off the smooth curve of its neighbours. Hulme prints the surge damping
// at Ka = 0.1 as 0.001, to three decimals; it is held to that rounding (we find 0.0011, as the
// neighbours' K^2.9 trend gives).
TEST_F(Hemisphere, RadiationMatchesHulme) {
  ASSERT_LE(solver_->body().panels.size() * (1u << solver_->body().symmetry.count()), 2000u);
  const auto within = [](double value, double table, double rounding = 5e-5) {
    return std::abs(value - table) <= 0.02 * table + rounding;
  };
  for (const auto& row : kHulme) {
    const auto r = at(row.ka, {0.0, 0.6});
    const double omega = r.problem.omega;
    EXPECT_TRUE(within(r.added_mass(2, 2) / scale(), row.heave_a)) << "heave A, ka " << row.ka;
    EXPECT_TRUE(within(r.damping(2, 2) / scale() / omega, row.heave_b)) << "heave B, ka " << row.ka;
    EXPECT_TRUE(within(r.added_mass(0, 0) / scale(), row.surge_a)) << "surge A, ka " << row.ka;
    EXPECT_TRUE(within(r.damping(0, 0) / scale() / omega, row.surge_b, row.ka < 0.15 ? 5e-4 : 5e-5))
        << "surge B, ka " << row.ka;
    // Symmetry of the coupled matrices and a non-negative damping matrix.
    EXPECT_LT((r.added_mass - r.added_mass.transpose()).norm(), 0.01 * r.added_mass.norm());
    EXPECT_LT((r.damping - r.damping.transpose()).norm(), 0.01 * r.damping.norm());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (r.damping + r.damping.transpose()));
    EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-3 * r.damping.norm());
    // Haskind (radiation potentials only) = pressure integration of the diffraction solution.
    for (int mode : {0, 1, 2, 4}) {
      for (int h = 0; h < 2; ++h) {
        EXPECT_LT(std::abs(r.haskind(mode, h) - r.excitation(mode, h)), 0.02 * r.excitation.col(h).norm())
            << "ka " << row.ka << " mode " << mode;
      }
    }
  }
}

// At Ka = 2.5, the hemisphere's first irregular frequency, the interior lid restores Hulme's values
// (tables 1 and 2: heave 0.3988, 0.0674; surge 0.1961, 0.2769) within the same 2 %.
TEST_F(Hemisphere, RadiationMatchesHulmeAtTheIrregularFrequencyWithTheLid) {
  const auto whole = meshes::build_mesh(*substructure_).whole;
  const bemgen::Solver lid(bemgen::make_body(whole, bemgen::rigid_modes(substructure_->reference_point), true),
                           substructure_->water);
  bemgen::Problem p;
  p.omega = std::sqrt(2.5 * substructure_->water.gravity);
  const auto r = lid.solve(p);
  EXPECT_NEAR(r.added_mass(2, 2) / scale(), 0.3988, 0.02 * 0.3988);
  EXPECT_NEAR(r.damping(2, 2) / scale() / p.omega, 0.0674, 0.02 * 0.0674);
  EXPECT_NEAR(r.added_mass(0, 0) / scale(), 0.1961, 0.02 * 0.1961);
  EXPECT_NEAR(r.damping(0, 0) / scale() / p.omega, 0.2769, 0.02 * 0.2769);
  RecordProperty("heave_a_b_surge_a_b", fmt::format("{:.4f} {:.4f} {:.4f} {:.4f}", r.added_mass(2, 2) / scale(),
                                                    r.damping(2, 2) / scale() / p.omega, r.added_mass(0, 0) / scale(),
                                                    r.damping(0, 0) / scale() / p.omega));
}

TEST_F(Hemisphere, LongWavesExciteTheHydrostaticForce) {
  // As K → 0 the heave exciting force tends to ρ g A_wp (Froude–Krylov of a long wave).
  const auto r = at(0.005, {0.0});
  const double hydrostatic = substructure_->water.density * substructure_->water.gravity * kPi;
  EXPECT_NEAR(std::abs(r.excitation(2, 0)), hydrostatic, 0.02 * hydrostatic);
  EXPECT_NEAR(std::abs(r.excitation(1, 0)), 0.0, 1e-6 * hydrostatic);  // no sway in a head sea
}

TEST_F(Hemisphere, OneAndTwoThreadsAgreeTo1e12) {
  // Determinism (issue #16): the threads share out the influence matrices' panels and the LU's
  // blocks, so the sums' order is fixed but for the LU's; one and two threads agree to 1e-12 of
  // each matrix's largest entry, with the lid, in two headings.
  const bemgen::Solver lid(bemgen::make_body(meshes::build_mesh(*substructure_).whole,
                                             bemgen::rigid_modes(substructure_->reference_point), true),
                           substructure_->water);
  bemgen::Problem p;
  p.omega = std::sqrt(0.7 * substructure_->water.gravity);
  p.headings_rad = {0.0, 0.6};
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = lid.solve(p);
  omp_set_num_threads(2);
  const auto two = lid.solve(p);
  omp_set_num_threads(threads);
  EXPECT_LE((two.added_mass - one.added_mass).cwiseAbs().maxCoeff(), 1e-12 * one.added_mass.cwiseAbs().maxCoeff());
  EXPECT_LE((two.damping - one.damping).cwiseAbs().maxCoeff(), 1e-12 * one.damping.cwiseAbs().maxCoeff());
  EXPECT_LE((two.excitation - one.excitation).cwiseAbs().maxCoeff(), 1e-12 * one.excitation.cwiseAbs().maxCoeff());
}

TEST_F(Hemisphere, LimitsBracketTheFrequencyRange) {
  bemgen::Problem zero, infinity;
  zero.kind = bemgen::Problem::Kind::Zero;
  infinity.kind = bemgen::Problem::Kind::Infinite;
  const auto a0 = solver_->solve(zero).added_mass, ainf = solver_->solve(infinity).added_mass;
  // Hulme: heave A → 0.8310 as Ka → 0 (LHEEA's table, kA = 0), surge A(∞) = 0.2732 (table 2).
  EXPECT_NEAR(a0(2, 2) / scale(), 0.8310, 0.03 * 0.8310);
  EXPECT_NEAR(ainf(0, 0) / scale(), 0.2732, 0.05 * 0.2732);
  // Between the limits: heave A(ω) at Ka = 2 lies below both (Hulme's minimum near Ka = 1.8).
  EXPECT_LT(at(2.0).added_mass(2, 2), std::min(a0(2, 2), ainf(2, 2)));
}

// A(ω) → A(∞) on a submerged sphere (radius a, centre 2a deep). A surface-piercing body has
// irregular frequencies that crowd together as Ka grows (the hemisphere's first near Ka ≈ 2.5 and
// more every ΔKa of order 1 beyond), and resolving waves of length 2πa/Ka on it needs panels far
// below a/Ka; a submerged body has no interior free surface, hence no irregular frequencies, and its
// wave field decays like e^{−K|z|}, so a coarse mesh resolves every Ka. For large K at fixed
// distance, F(X, Y) = −1/ρ − Y/ρ³ + O(ρ⁻³) (ρ = √(X² + Y²), Newman 1985), so
// G = 1/r − 1/r₁ − 2|z + ζ|/(K r₁³) + O(K⁻²): A(ω) − A(∞) falls like 1/K, and B like e^{−2K·depth}.
TEST(SubmergedSphere, AddedMassTendsToItsInfiniteFrequencyLimitLikeOneOverK) {
  const auto s = test::single("{type: sphere, radius: 1.0, center: [0, 0, -2.0]}", 0.3);
  const bemgen::Solver solver(bemgen::make_body(meshes::build_mesh(s).whole, bemgen::rigid_modes(s.reference_point)),
                              s.water);
  bemgen::Problem infinity;
  infinity.kind = bemgen::Problem::Kind::Infinite;
  const Eigen::MatrixXd limit = solver.solve(infinity).added_mass;
  std::vector<Eigen::MatrixXd> difference;
  for (double ka : {10.0, 20.0, 40.0}) {
    bemgen::Problem p;
    p.omega = std::sqrt(ka * s.water.gravity);
    const auto r = solver.solve(p);
    EXPECT_LT(r.damping.cwiseAbs().maxCoeff(), 1e-9 * p.omega * limit.cwiseAbs().maxCoeff()) << "Ka " << ka;
    difference.push_back(r.added_mass - limit);
  }
  // Measured (240 panels): A∞ = 2,288 (surge), 2,218 kg (heave); A − A∞ = −9.1, −4.3, −2.1 and
  // −17.6, −8.3, −4.0 kg at Ka = 10, 20, 40. The O(K⁻²) term makes each ratio 2 (1 + O(1/Ka)).
  for (int k : {0, 2}) {  // surge and heave
    const double d10 = difference[0](k, k), d20 = difference[1](k, k), d40 = difference[2](k, k);
    EXPECT_LT(std::abs(d10), 0.01 * limit(k, k)) << k;
    EXPECT_NEAR(d10 / d20, 2.0, 0.25) << k;
    EXPECT_NEAR(d20 / d40, 2.0, 0.15) << k;
  }
  // Every entry converges, the rotations about the origin (2a above the centre) included.
  EXPECT_LT(difference[2].cwiseAbs().maxCoeff(), difference[0].cwiseAbs().maxCoeff() / 3.0);
}

}  // namespace
