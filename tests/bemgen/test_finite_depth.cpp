// The solver in finite depth on the floating hemisphere of radius a = 1 m (examples/hemisphere,
// coarser panels for speed). References nobody here wrote: the deep-water solution (depth 10 a must
// agree to 1 %, issue #4), the symmetry and sign of A and B, Haskind = pressure integration, and
// the energy balance between damping and exciting force (Newman 1977, Marine Hydrodynamics §6.19):
//   B_ii = k₀/(8π ρ g V_g) ∫₀^{2π} |X_i(β)|² dβ,  V_g = (ω/2k₀)(1 + 2k₀h/sinh 2k₀h),
// so for the axisymmetric body B₃₃ = k₀|X₃|²/(4ρgV_g) and B₁₁ = k₀|X₁(0)|²/(8ρgV_g). On 272 panels
// the discrete solution misses it by 3–4 % (first-order convergence), in deep and shallow water
// alike: the two ratios must agree to 0.3 %. SI units.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "bemgen/finite_depth_green.hpp"
#include "bemgen/solver.hpp"
#include "helpers.hpp"
#include "meshes/build.hpp"
#include "meshes/error.hpp"
#include "meshes/hydrostatics.hpp"

namespace {

constexpr double kPi = std::numbers::pi;

class FiniteDepthHemisphere : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    substructure_ = new meshes::Substructure(
        meshes::load_substructure(test::source_dir() / "examples/hemisphere/substructure.yaml"));
    substructure_->components[0].panel_size = 0.2;
    substructure_->components[0].waterline_panel_size = 0.1;
    mesh_ = new meshes::PanelMesh(meshes::build_mesh(*substructure_).stored);  // a quarter: xz and yz planes
  }
  static void TearDownTestSuite() {
    delete mesh_;
    delete substructure_;
  }
  static bemgen::Solver solver(double depth) {
    meshes::Water water = substructure_->water;
    water.depth = depth;
    return bemgen::Solver(bemgen::make_body(*mesh_, bemgen::rigid_modes(substructure_->reference_point)), water);
  }
  static bemgen::FrequencyResult at(const bemgen::Solver& s, double ka, std::vector<double> headings = {}) {
    bemgen::Problem p;
    p.omega = std::sqrt(ka * substructure_->water.gravity);
    p.headings_rad = std::move(headings);
    return s.solve(p);
  }
  static meshes::Substructure* substructure_;
  static meshes::PanelMesh* mesh_;
};
meshes::Substructure* FiniteDepthHemisphere::substructure_ = nullptr;
meshes::PanelMesh* FiniteDepthHemisphere::mesh_ = nullptr;

TEST_F(FiniteDepthHemisphere, TenDraftsDeepIsDeepWater) {
  const auto deep = solver(std::numeric_limits<double>::infinity()), finite = solver(10.0);
  for (double ka : {0.5, 2.0}) {
    const auto d = at(deep, ka), f = at(finite, ka);
    for (int i : {0, 2}) {
      EXPECT_NEAR(f.added_mass(i, i), d.added_mass(i, i), 0.01 * d.added_mass(i, i)) << "ka " << ka << " mode " << i;
      EXPECT_NEAR(f.damping(i, i), d.damping(i, i), 0.01 * d.damping(i, i)) << "ka " << ka << " mode " << i;
    }
  }
  bemgen::Problem infinity;
  infinity.kind = bemgen::Problem::Kind::Infinite;
  const auto d = deep.solve(infinity).added_mass, f = finite.solve(infinity).added_mass;
  for (int i : {0, 2}) EXPECT_NEAR(f(i, i), d(i, i), 0.01 * d(i, i)) << "A(inf) mode " << i;
}

TEST_F(FiniteDepthHemisphere, ShallowWaterKeepsThePhysics) {
  const double depth = 2.0, g = substructure_->water.gravity, rho = substructure_->water.density;
  const auto shallow = solver(depth), deep = solver(std::numeric_limits<double>::infinity());
  for (double ka : {0.2, 1.2}) {
    const auto r = at(shallow, ka, {0.0, 0.7}), d = at(deep, ka, {0.0});
    const double omega = r.problem.omega, k0 = bemgen::finite_depth_wavenumber(ka, depth);
    EXPECT_LT((r.added_mass - r.added_mass.transpose()).norm(), 0.01 * r.added_mass.norm()) << ka;
    EXPECT_LT((r.damping - r.damping.transpose()).norm(), 0.01 * r.damping.norm()) << ka;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (r.damping + r.damping.transpose()));
    EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-3 * r.damping.norm()) << ka;
    for (int mode : {0, 1, 2, 4}) {
      for (int h = 0; h < 2; ++h) {
        EXPECT_LT(std::abs(r.haskind(mode, h) - r.excitation(mode, h)), 0.02 * r.excitation.col(h).norm())
            << "ka " << ka << " mode " << mode;
      }
    }
    const double group = omega / (2 * k0) * (1 + 2 * k0 * depth / std::sinh(2 * k0 * depth));
    const double deep_group = g / (2 * omega);
    for (const auto& [mode, factor] : {std::pair{2, 4.0}, std::pair{0, 8.0}}) {
      const double shallow_ratio =
          r.damping(mode, mode) * factor * rho * g * group / (k0 * std::norm(r.excitation(mode, 0)));
      const double deep_ratio =
          d.damping(mode, mode) * factor * rho * g * deep_group / (ka * std::norm(d.excitation(mode, 0)));
      EXPECT_NEAR(shallow_ratio, 1.0, 0.05) << "ka " << ka << " mode " << mode;
      EXPECT_NEAR(shallow_ratio, deep_ratio, 0.003) << "ka " << ka << " mode " << mode;
    }
    // The seabed matters at two drafts: heave damping differs from deep water by more than 5 %.
    if (ka < 1.0) {
      EXPECT_GT(std::abs(r.damping(2, 2) - d.damping(2, 2)), 0.05 * r.damping(2, 2)) << ka;
    }
  }
}

// A published-method value in strongly finite depth: two coaxial cylinders heaving together (radius
// 0.5 m to draft 0.5 m under radius 1 m to draft 0.25 m) in h = 1.001 m, propagating wavenumber
// m₀ = 1/m, ρ = 1023, g = 9.81: A33 = 1600.79 kg, B33 = 3222.35 N s/m by the matched eigenfunction
// expansion (Chau & Yeung 2010, IWWWFB 25; 100 terms per region) as tabulated in OpenFLASH
// (symbiotic-engineering/OpenFLASH, dev/python/test/data/config-key.md, config0). 1,040 panels (three
// keel/step edges graded to 0.05 m) give +1.0 % and −0.4 % (with point collocation, 848 panels
// without edge grading: −0.8 % and −2.1 %).
TEST(FiniteDepthCompoundCylinder, HeaveMatchesTheEigenfunctionExpansion) {
  const auto substructure = test::substructure_from(
      "name: compound\nwater: {depth: 1.001, density: 1023.0, gravity: 9.81}\nsymmetry: auto\ncomponents:\n"
      "  - name: body\n    geometry:\n      type: revolution\n"
      "      profile: [[1.0, 0.1], [1.0, -0.25], [0.5, -0.25], [0.5, -0.5], [0.0, -0.5]]\n    panel_size: 0.1\n");
  const auto mesh = meshes::build_mesh(substructure).stored;
  const bemgen::Solver solver(bemgen::make_body(mesh, bemgen::rigid_modes(Eigen::Vector3d::Zero())),
                              substructure.water);
  bemgen::Problem p;
  p.omega = std::sqrt(substructure.water.gravity * std::tanh(1.0 * substructure.water.depth));  // K = m₀ tanh m₀h
  const auto r = solver.solve(p);
  EXPECT_NEAR(r.added_mass(2, 2), 1600.79, 0.015 * 1600.79);
  EXPECT_NEAR(r.damping(2, 2), 3222.35, 0.03 * 3222.35);
}

// ω = 0 in finite depth is the rigid-lid problem with the seabed, its Green function without the
// divergent constant (finite_depth_green.hpp). As h grows it must become the deep-water ω = 0:
// within 1 % 200 radii above the seabed, the difference falling like 1/h (measured: A33 3.6 %,
// 0.37 %, 0.037 % at h = 20a, 200a, 2000a).
TEST_F(FiniteDepthHemisphere, ZeroFrequencyTendsToDeepWaterAsDepthGrows) {
  bemgen::Problem zero;
  zero.kind = bemgen::Problem::Kind::Zero;
  const auto deep = solver(std::numeric_limits<double>::infinity()).solve(zero).added_mass;
  std::vector<double> heave_errors;
  for (double depth : {20.0, 200.0, 2000.0}) {
    const auto finite = solver(depth).solve(zero);
    EXPECT_EQ(finite.damping.norm(), 0.0);
    heave_errors.push_back(std::abs(finite.added_mass(2, 2) / deep(2, 2) - 1.0));
    if (depth < 200.0) continue;
    for (int i : {0, 2, 4}) {
      EXPECT_NEAR(finite.added_mass(i, i), deep(i, i), 0.01 * deep(i, i)) << "h " << depth << " mode " << i;
    }
  }
  std::printf("A33(0) in depth 20, 200, 2000 m against deep water: %.2e %.2e %.2e\n", heave_errors[0], heave_errors[1],
              heave_errors[2]);
  EXPECT_LT(heave_errors[2], 0.2 * heave_errors[1]);
  EXPECT_LT(heave_errors[1], 0.2 * heave_errors[0]);
}

// The second route: the finite-frequency solution at small ω, where the heave added mass grows like
// the dropped constant: A33(ω) − A33(0) = (ρ A_wp²/(2πh)) (ln(2/(k₀h)) − γ) + O(k₀h) (the
// propagating mode's Y₀(k₀R) for small k₀R, its source strength the body's flux A_wp). The
// hemisphere one radius above the seabed (h = 2a).
TEST_F(FiniteDepthHemisphere, ZeroFrequencyIsTheSmallFrequencyLimitLessItsLogarithm) {
  const double depth = 2.0, rho = substructure_->water.density;
  const auto shallow = solver(depth);
  bemgen::Problem zero;
  zero.kind = bemgen::Problem::Kind::Zero;
  const auto limit = shallow.solve(zero).added_mass;
  const double waterplane = meshes::compute_hydrostatics(mesh_->expanded(), Eigen::Vector3d::Zero()).waterplane_area;
  std::vector<double> errors;
  for (double Kh : {1e-2, 1e-3}) {
    const auto r = at(shallow, Kh / depth);
    const double k0 = bemgen::finite_depth_wavenumber(Kh / depth, depth);
    const double logarithm =
        rho * waterplane * waterplane / (2.0 * kPi * depth) * (std::log(2.0 / (k0 * depth)) - std::numbers::egamma);
    errors.push_back(std::abs(r.added_mass(2, 2) - logarithm - limit(2, 2)) / limit(2, 2));
    // Surge and pitch carry no flux: their limits are finite.
    for (int i : {0, 4}) EXPECT_NEAR(r.added_mass(i, i), limit(i, i), 0.01 * limit(i, i)) << "Kh " << Kh;
  }
  std::printf("A33(omega) less the logarithm against A33(0), Kh = 1e-2, 1e-3: %.2e %.2e\n", errors[0], errors[1]);
  EXPECT_LT(errors[1], 2e-3);
  EXPECT_LT(errors[1], errors[0]);
}

TEST_F(FiniteDepthHemisphere, RefusesTheSeabedInsideTheBody) {
  EXPECT_THROW(solver(0.5), meshes::InputError);  // the hemisphere reaches z = −1
  EXPECT_THROW(solver(0.0), meshes::InputError);
}

}  // namespace
