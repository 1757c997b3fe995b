// The interior lid (irregular_frequencies: lid) on a truncated vertical cylinder, radius a = 1 m,
// draft T = 1 m, deep water. Its irregular frequencies are the eigenvalues of the interior problem
// (φ = 0 on the wetted surface, φ_z = Kφ on the interior waterplane; see lid.hpp): separation of
// variables gives φ = J_m(kr) cos mθ sinh k(z + T) with J_m(ka) = 0 and K = k coth kT. Heave sees
// the axisymmetric ones: the first at k = j₀,₁/a, j₀,₁ = 2.404826 (Abramowitz & Stegun, table 9.5),
// K = 2.4443 /m (ω = 4.896 rad/s with g = 9.80665).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <iostream>
#include <numbers>

#include "bemgen/conditioning.hpp"
#include "bemgen/lid.hpp"
#include "bemgen/solver.hpp"
#include "helpers.hpp"
#include "meshes/build.hpp"
#include "meshes/error.hpp"
#include "meshes/substructure.hpp"

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFirstIrregularK = 2.404825557695773 / std::tanh(2.404825557695773);  // 1/m, a = T = 1 m

meshes::Substructure cylinders(const std::string& extra_component = "", double panel_size = 0.2) {
  return test::substructure_from(
      "name: cylinder\nwater: {depth: inf}\nsymmetry: auto\ncomponents:\n  - name: column\n"
      "    geometry: {type: cylinder, radius: 1.0, z_top: 0.5, z_bottom: -1.0}\n    panel_size: " +
      std::to_string(panel_size) + "\n" + extra_component);
}

// Area inside the waterline of a whole mesh by the shoelace formula over its edges on z = 0 that
// belong to one panel only — independent of the lid's triangulation.
double waterplane_area(const meshes::PanelMesh& whole) {
  double twice = 0.0;
  for (std::size_t p = 0; p < whole.panel_count(); ++p) {
    const int corners = whole.panels[p].vertex_count();
    for (int c = 0; c < corners; ++c) {
      const Eigen::Vector3d a = whole.vertex(p, c), b = whole.vertex(p, (c + 1) % corners);
      if (std::abs(a.z()) < 1e-9 && std::abs(b.z()) < 1e-9) twice += a.x() * b.y() - b.x() * a.y();
    }
  }
  return 0.5 * std::abs(twice);
}

double lid_area(const std::vector<bemgen::FlatPanel>& lid) {
  double area = 0.0;
  for (const auto& t : lid)
    area -= 0.5 * (t.vertex[1] - t.vertex[0]).cross(t.vertex[2] - t.vertex[0]).z();  // normal −z
  return area;
}

TEST(InteriorLid, CoversTheWaterplaneOfTheStoredQuarter) {
  const auto built = meshes::build_mesh(cylinders());
  ASSERT_TRUE(built.stored.symmetry.xz && built.stored.symmetry.yz);
  const double exact = waterplane_area(built.whole);
  EXPECT_NEAR(exact, kPi, 0.01 * kPi);  // the equal-area waterline polygon of the unit circle
  const auto whole_lid = bemgen::interior_lid(built.whole, {});
  const auto quarter = bemgen::interior_lid(built.whole, built.stored.symmetry);
  EXPECT_NEAR(lid_area(whole_lid), exact, 1e-12 * exact);
  EXPECT_NEAR(4.0 * lid_area(quarter), exact, 1e-12 * exact);
  // Clockwise from above, within the waterline polygon (its vertices at the largest radius), on z = 0,
  // in the quadrant x, y ≥ 0, with edges up to 1.5 waterline edges (0.2 m).
  double outer = 0.0;
  for (const auto& v : built.whole.vertices) {
    if (std::abs(v.z()) < 1e-9) outer = std::max(outer, v.head<2>().norm());
  }
  double longest = 0.0;
  for (const auto& t : quarter) {
    EXPECT_LT((t.vertex[1] - t.vertex[0]).cross(t.vertex[2] - t.vertex[0]).z(), 0.0);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(t.vertex[c].z(), 0.0);
      EXPECT_GE(t.vertex[c].x(), 0.0);
      EXPECT_GE(t.vertex[c].y(), 0.0);
      EXPECT_LE(t.vertex[c].head<2>().norm(), outer + 1e-9);
      longest = std::max(longest, (t.vertex[(c + 1) % 3] - t.vertex[c]).norm());
    }
  }
  EXPECT_LT(longest, 0.4);
  EXPECT_GT(quarter.size(), 10u);
}

TEST(InteriorLid, OneLidPerSurfacePiercingComponentAndNoneForASubmergedOne) {
  const auto built = meshes::build_mesh(cylinders(
      "  - name: second\n    geometry: {type: cylinder, radius: 0.5, z_top: 0.5, z_bottom: -1.0}\n"
      "    position: [4.0, 0.0, 0.0]\n    panel_size: 0.2\n"
      "  - name: deep\n    geometry: {type: sphere, radius: 0.5, center: [0.0, 4.0, -2.0]}\n    panel_size: 0.2\n"));
  const auto lid = bemgen::interior_lid(built.whole, {});
  EXPECT_NEAR(lid_area(lid), waterplane_area(built.whole), 1e-12 * waterplane_area(built.whole));
  int on_second = 0;
  for (const auto& t : lid) {
    const Eigen::Vector3d c = (t.vertex[0] + t.vertex[1] + t.vertex[2]) / 3.0;
    EXPECT_TRUE(c.head<2>().norm() < 1.0 || (c.head<2>() - Eigen::Vector2d(4.0, 0.0)).norm() < 0.5);
    on_second += c.x() > 2.0;
  }
  EXPECT_GT(on_second, 0);
}

TEST(InteriorLid, RefusesAWaterlineThatDoesNotClose) {
  auto whole = meshes::build_mesh(cylinders()).whole;
  // Drop one panel at the waterline: its neighbours' edges on z = 0 no longer join.
  for (std::size_t p = 0; p < whole.panel_count(); ++p) {
    if (whole.geometry(p).centroid.z() > -0.1 && whole.geometry(p).centroid.x() > 0.9) {
      whole = whole.select([p](std::size_t q) { return q != p; });
      break;
    }
  }
  try {
    bemgen::interior_lid(whole, {});
    FAIL() << "an open waterline was accepted";
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("closed waterlines"), std::string::npos) << e.what();
  }
}

// A lid panel's own integrals of the wave term W (log-singular) against a fine midpoint rule, and of
// ∂W/∂z (1/R-singular) against the free-surface identity ∂W/∂z = K (2/R + W) on z = 0, whose 1/R
// part is the exact Rankine integral (panel_integrals.hpp).
TEST(InteriorLid, SelfIntegralsOfTheWaveTermMatchIndependentRoutes) {
  bemgen::FlatPanel t;
  t.vertex_count = 3;
  t.vertex = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0.25, 0), Eigen::Vector3d(0.3, 0.05, 0),
              Eigen::Vector3d(0.3, 0.05, 0)};
  const Eigen::Vector3d c = (t.vertex[0] + t.vertex[1] + t.vertex[2]) / 3.0;
  const double K = 2.0;
  const auto wave = [&](const Eigen::Vector3d& xi) { return bemgen::infinite_depth_wave_term(c, xi, K).value; };
  const auto wave_dz = [&](const Eigen::Vector3d& xi) {
    return bemgen::infinite_depth_wave_term(c, xi, K).gradient.z();
  };
  const bemgen::Complex integral = bemgen::singular_panel_integral(t, wave, -2.0 * K, 0.0);
  // Midpoint rule on a 600² split of the triangle's barycentric square (the log is integrable;
  // the error falls like h² ln h).
  const int m = 600;
  bemgen::Complex reference = 0.0;
  const double area = 0.5 * (t.vertex[1] - t.vertex[0]).cross(t.vertex[2] - t.vertex[0]).norm();
  for (int i = 0; i < m; ++i) {
    for (int j = 0; i + j < m; ++j) {
      for (int upper = 0; upper < (i + j + 1 < m ? 2 : 1); ++upper) {
        const double shift = upper ? 2.0 / 3.0 : 1.0 / 3.0;
        const double u = (i + shift) / m, v = (j + shift) / m;
        reference += wave(t.vertex[0] + u * (t.vertex[1] - t.vertex[0]) + v * (t.vertex[2] - t.vertex[0])) * area /
                     double(m * m);
      }
    }
  }
  EXPECT_LT(std::abs(integral - reference), 2e-4 * std::abs(reference)) << integral << " vs " << reference;
  const bemgen::Complex dz = bemgen::singular_panel_integral(t, wave_dz, -2.0 * K * K, 2.0 * K);
  const bemgen::Complex identity = K * (2.0 * bemgen::rankine_source(t, c, true).potential + integral);
  EXPECT_LT(std::abs(dz - identity), 1e-4 * std::abs(identity)) << dz << " vs " << identity;
}

class TruncatedCylinder : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    substructure_ =
        new meshes::Substructure(meshes::load_substructure(test::source_dir() / "examples/cylinder/substructure.yaml"));
    const auto stored = meshes::build_mesh(*substructure_).stored;
    const std::vector<bemgen::Mode> heave{bemgen::rigid_modes(Eigen::Vector3d::Zero())[2]};
    plain_ = new bemgen::Solver(bemgen::make_body(stored, heave), substructure_->water);
    lid_ = new bemgen::Solver(bemgen::make_body(stored, heave, true), substructure_->water);
  }
  static void TearDownTestSuite() {
    delete plain_;
    delete lid_;
    delete substructure_;
  }
  struct Heave {
    double a, b;          ///< A33 / (ρ π a² T), B33 / (ρ π a² T ω)
    double energy_ratio;  ///< B33 over the far-field energy value ωK|X3|²/(2ρg²)
  };
  static Heave heave(const bemgen::Solver& solver, double K) {
    bemgen::Problem p;
    p.omega = std::sqrt(K * substructure_->water.gravity);
    p.headings_rad = {0.0};
    const auto r = solver.solve(p);
    const double rho = substructure_->water.density, g = substructure_->water.gravity;
    const double scale = rho * kPi;
    return {r.added_mass(0, 0) / scale, r.damping(0, 0) / scale / p.omega,
            r.damping(0, 0) / (p.omega * K * std::norm(r.excitation(0, 0)) / (2.0 * rho * g * g))};
  }
  static meshes::Substructure* substructure_;
  static bemgen::Solver *plain_, *lid_;
};
meshes::Substructure* TruncatedCylinder::substructure_ = nullptr;
bemgen::Solver* TruncatedCylinder::plain_ = nullptr;
bemgen::Solver* TruncatedCylinder::lid_ = nullptr;

TEST_F(TruncatedCylinder, TheLidChangesNothingAwayFromIrregularFrequencies) {
  EXPECT_EQ(lid_->body().panels.size(), plain_->body().panels.size());
  EXPECT_GT(lid_->body().lid_panels.size(), 0u);
  for (double K : {0.2, 0.5, 0.8}) {  // where B33 is largest
    const auto plain = heave(*plain_, K), lid = heave(*lid_, K);
    EXPECT_NEAR(lid.a, plain.a, 0.01 * plain.a) << "K " << K;
    EXPECT_NEAR(lid.b, plain.b, 0.01 * plain.b) << "K " << K;
  }
  // ω = 0 and ω = ∞ have no irregular frequencies and are solved without the lid: identical.
  for (auto kind : {bemgen::Problem::Kind::Zero, bemgen::Problem::Kind::Infinite}) {
    bemgen::Problem p;
    p.kind = kind;
    EXPECT_EQ(lid_->solve(p).added_mass(0, 0), plain_->solve(p).added_mass(0, 0));
  }
}

// Through K from 0.94 to 1.06 times the first irregular value. The roughness of a curve is its
// largest second difference relative to the curve's largest value. The energy relation
// B33 = ωK|X3|²/(2ρg²) of an axisymmetric body in deep water (Newman 1962, J. Ship Res. 6; Newman
// 1977, Marine Hydrodynamics §6.18) ties the radiation solution to the diffraction one: measured on
// this 336-panel mesh 0.995 at K = 0.1, 1.000 at K = 1.6 with either setting.
TEST_F(TruncatedCylinder, TheLidRemovesTheSpikeAtTheFirstIrregularFrequency) {
  std::vector<double> a_plain, b_plain, a_lid, b_lid;
  double worst_plain = 0.0, worst_lid = 0.0;  // largest |energy ratio − 1|
  for (int k = 0; k <= 12; ++k) {
    const double K = kFirstIrregularK * (0.94 + 0.01 * k);
    const auto plain = heave(*plain_, K), lid = heave(*lid_, K);
    a_plain.push_back(plain.a);
    b_plain.push_back(plain.b);
    a_lid.push_back(lid.a);
    b_lid.push_back(lid.b);
    worst_plain = std::max(worst_plain, std::abs(plain.energy_ratio - 1.0));
    worst_lid = std::max(worst_lid, std::abs(lid.energy_ratio - 1.0));
  }
  const auto roughness = [](const std::vector<double>& f) {
    double largest = 0.0, size = 0.0;
    for (std::size_t i = 1; i + 1 < f.size(); ++i)
      largest = std::max(largest, std::abs(f[i - 1] - 2 * f[i] + f[i + 1]));
    for (double v : f) size = std::max(size, std::abs(v));
    return largest / size;
  };
  std::cout << "roughness A33, B33: none " << roughness(a_plain) << ", " << roughness(b_plain) << "; lid "
            << roughness(a_lid) << ", " << roughness(b_lid) << "; energy relation off by at most: none " << worst_plain
            << ", lid " << worst_lid << "\n";
  EXPECT_GT(roughness(a_plain), 0.02);
  EXPECT_GT(roughness(b_plain), 0.5);
  EXPECT_LT(roughness(a_lid), 0.001);
  EXPECT_LT(roughness(b_lid), 0.02);
  EXPECT_GT(worst_plain, 0.5);
  EXPECT_LT(worst_lid, 0.12);
  // Outside the spike both agree.
  EXPECT_NEAR(a_lid.front(), a_plain.front(), 0.01 * a_plain.front());
  EXPECT_NEAR(a_lid.back(), a_plain.back(), 0.01 * a_plain.back());
}

// bemgen's report of ill-conditioned systems (bemgen/conditioning.hpp) on a sweep of ω = 4.0 …
// 6.5 rad/s by 0.1: without the lid it flags the one frequency nearest the first irregular one of
// the closed form (John 1950: the interior Dirichlet eigenvalue K = j₀,₁ coth j₀,₁ for a = T, ω =
// 4.896 rad/s; heave sees the axisymmetric interior modes only, the next, m = 0 n = 2, is at 7.4
// rad/s), where κ₁ rises more than tenfold; with the lid κ₁ grows smoothly and none is flagged.
TEST_F(TruncatedCylinder, IllConditionedSystemsAreReportedAtTheIrregularFrequency) {
  std::vector<double> omegas, plain, lid;
  for (int k = 0; k <= 25; ++k) {
    bemgen::Problem p;
    p.omega = 4.0 + 0.1 * k;
    omegas.push_back(p.omega);
    plain.push_back(1.0 / plain_->solve(p).reciprocal_condition);
    lid.push_back(1.0 / lid_->solve(p).reciprocal_condition);
  }
  const auto flagged = bemgen::ill_conditioned(omegas, plain);
  ASSERT_EQ(flagged.size(), 1u);
  const double irregular = std::sqrt(kFirstIrregularK * substructure_->water.gravity);
  EXPECT_NEAR(omegas[flagged[0].index], irregular, 0.05);
  EXPECT_GT(plain[flagged[0].index], 10.0 * plain.front());
  EXPECT_GT(flagged[0].neighbour_median, 0.0);
  EXPECT_TRUE(bemgen::ill_conditioned(omegas, lid).empty());
}

TEST(Conditioning, SpikesAndHugeConditionNumbersAreFlaggedTheSmoothGrowthIsNot) {
  // Synthetic curves through the two rules: a smooth rise 10 → 600 (the lid's), one spike of 4×
  // the median of its neighbours, and κ = 10⁹ at a single frequency without neighbours.
  std::vector<double> omegas, smooth;
  for (int k = 0; k < 60; ++k) {
    omegas.push_back(0.2 * (k + 1));
    smooth.push_back(10.0 * std::exp(0.07 * k));
  }
  EXPECT_TRUE(bemgen::ill_conditioned(omegas, smooth).empty());
  auto spiky = smooth;
  spiky[30] *= 4.0;
  const auto flagged = bemgen::ill_conditioned(omegas, spiky);
  ASSERT_EQ(flagged.size(), 1u);
  EXPECT_EQ(flagged[0].index, 30u);
  const std::vector<double> one{1.0}, huge{1e9};
  ASSERT_EQ(bemgen::ill_conditioned(one, huge).size(), 1u);
  EXPECT_EQ(bemgen::ill_conditioned(one, huge)[0].neighbour_median, 0.0);
  EXPECT_TRUE(bemgen::ill_conditioned(one, one).empty());
}

// In water of depth 5 T the interior problem is the same (it does not see the seabed), and so is
// the spike; the lid's own ∂W/∂z integral then uses the finite-depth W. Measured: with none A33
// 1.793, 1.762, 1.811 at ω = 4.8, 4.9, 5.0 rad/s, with lid 1.796, 1.801, 1.805.
TEST_F(TruncatedCylinder, TheLidWorksInFiniteDepth) {
  meshes::Water water = substructure_->water;
  water.depth = 5.0;
  const auto stored = meshes::build_mesh(*substructure_).stored;
  const std::vector<bemgen::Mode> heave_only{bemgen::rigid_modes(Eigen::Vector3d::Zero())[2]};
  const bemgen::Solver plain(bemgen::make_body(stored, heave_only), water);
  const bemgen::Solver lid(bemgen::make_body(stored, heave_only, true), water);
  const auto second_difference = [](const bemgen::Solver& solver) {
    std::vector<double> a;
    for (double omega : {4.8, 4.9, 5.0}) {
      bemgen::Problem p;
      p.omega = omega;
      a.push_back(solver.solve(p).added_mass(0, 0));
    }
    return std::abs(a[0] - 2 * a[1] + a[2]) / a[1];
  };
  EXPECT_GT(second_difference(plain), 0.02);
  EXPECT_LT(second_difference(lid), 0.001);
}

}  // namespace
