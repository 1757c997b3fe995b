#include "bemgen/solver.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
// LAPACKE's complex type is std::complex<double> in C++, layout-compatible with Eigen's.
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
#include <cblas.h>
#include <lapacke.h>
#include <sys/mman.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "bemgen/finite_depth_green.hpp"
#include "bemgen/lid.hpp"
#include "meshes/error.hpp"
#include "meshes/symmetry.hpp"
#include "shapefn/kinematics.hpp"
#include "shapefn/shape_functions.hpp"

namespace bemgen {

Eigen::Vector3d Mode::displacement(int panel_component, const Eigen::Vector3d& x) const {
  if (component >= 0 && panel_component != component) return Eigen::Vector3d::Zero();
  return translation ? axis : Eigen::Vector3d(axis.cross(x - point));
}

std::vector<Mode> rigid_modes(const Eigen::Vector3d& reference, int component, const std::string& prefix) {
  std::vector<Mode> modes;
  for (int k = 0; k < 6; ++k) {
    modes.push_back({prefix + shapefn::rigid_dof_names[std::size_t(k)], k < 3, component, reference,
                     Eigen::Vector3d::Unit(k % 3), true});
  }
  return modes;
}

BemBody make_body(const meshes::PanelMesh& mesh, const std::vector<Mode>& modes, bool interior_lid) {
  const meshes::PanelMesh whole = mesh.symmetry.any() ? mesh.expanded() : mesh;
  BemBody body;
  body.modes = modes;
  std::vector<std::array<int, 2>> signs(modes.size(), {1, 1});
  meshes::SymmetryPlanes used;
  for (int axis : {1, 0}) {
    const bool wanted = axis == 1 ? mesh.symmetry.xz : mesh.symmetry.yz;
    if (!wanted) continue;
    bool all_respect = true;
    std::vector<int> axis_signs;
    for (const auto& m : modes) {
      const auto c = shapefn::classify_field(
          [&m](int component, const Eigen::Vector3d& x) { return m.displacement(component, x); }, whole, axis);
      all_respect &= c != shapefn::ModeSymmetry::Breaks;
      axis_signs.push_back(c == shapefn::ModeSymmetry::Antisymmetric ? -1 : 1);
    }
    if (!all_respect) continue;
    (axis == 1 ? used.xz : used.yz) = true;
    for (std::size_t j = 0; j < modes.size(); ++j) signs[j][axis == 1 ? 0 : 1] = axis_signs[j];
  }
  body.symmetry = used;
  body.mode_signs = signs;
  const meshes::PanelMesh stored = meshes::reduce_by_symmetry(whole, used);
  const auto n = stored.panel_count();
  body.areas.resize(static_cast<Eigen::Index>(n));
  body.mode_normals.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(modes.size()));
  for (std::size_t i = 0; i < n; ++i) {
    FlatPanel p;
    p.vertex_count = stored.panels[i].vertex_count();
    for (int c = 0; c < p.vertex_count; ++c) p.vertex[c] = stored.vertex(i, c);
    const auto g = stored.geometry(i);
    body.panels.push_back(p);
    body.components.push_back(stored.panels[i].component);
    body.centroids.push_back(g.centroid);
    body.normals.push_back(g.normal);
    body.areas[static_cast<Eigen::Index>(i)] = g.area;
    for (std::size_t j = 0; j < modes.size(); ++j) {
      body.mode_normals(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          modes[j].displacement(stored.panels[i].component, g.centroid).dot(g.normal);
    }
  }
  if (interior_lid) {
    body.lid_panels = bemgen::interior_lid(whole, used);
    body.lid_areas.resize(static_cast<Eigen::Index>(body.lid_panels.size()));
    for (std::size_t i = 0; i < body.lid_panels.size(); ++i) {
      const FlatPanel& p = body.lid_panels[i];
      body.lid_centroids.push_back((p.vertex[0] + p.vertex[1] + p.vertex[2]) / 3.0);
      body.lid_areas[static_cast<Eigen::Index>(i)] =
          0.5 * (p.vertex[1] - p.vertex[0]).cross(p.vertex[2] - p.vertex[0]).norm();
    }
  }
  return body;
}

Solver::Solver(BemBody body, meshes::Water water) : body_(std::move(body)), water_(water) {
  panels_ = body_.panels;
  panels_.insert(panels_.end(), body_.lid_panels.begin(), body_.lid_panels.end());
  centroids_ = body_.centroids;
  centroids_.insert(centroids_.end(), body_.lid_centroids.begin(), body_.lid_centroids.end());
  normals_ = body_.normals;
  normals_.resize(panels_.size(), -Eigen::Vector3d::UnitZ());  // the lid's: its condition is ∂φ/∂z = 0 from below
  areas_.resize(static_cast<Eigen::Index>(panels_.size()));
  areas_.head(body_.areas.size()) = body_.areas;
  areas_.tail(body_.lid_areas.size()) = body_.lid_areas;
  if (!(water_.depth > 0.0)) {
    throw meshes::InputError(fmt::format("bemgen: water.depth must be positive or inf, got {}", water_.depth));
  }
  for (std::size_t p = 0; p < body_.panels.size(); ++p) {
    for (int c = 0; c < body_.panels[p].vertex_count; ++c) {
      const double z = body_.panels[p].vertex[c].z();
      if (z < -water_.depth * (1.0 + 1e-9)) {
        throw meshes::InputError(fmt::format(
            "bemgen: panel {} reaches below the seabed (z = {:.4g} m, water.depth = {} m)", p + 1, z, water_.depth));
      }
    }
  }
}

double Solver::memory_bytes() const {
  // Potential and normal-velocity influence of every image of the stored panels, plus one class's
  // sum; the real Rankine part of every image, kept; the single-precision copy the LU works on.
  const double n = static_cast<double>(panels_.size());  // the lid's unknowns included
  const double images = std::ldexp(1.0, body_.symmetry.count());
  return 2.0 * (body_.symmetry.count() + 1) * n * n * sizeof(Complex) + 2.0 * images * n * n * sizeof(double) +
         n * n * sizeof(std::complex<float>);
}

namespace {

// An element of the symmetry group: reflections about x = 0 and/or y = 0.
struct Reflection {
  bool x = false, y = false;
  Eigen::Vector3d operator()(Eigen::Vector3d p) const {
    if (x) p.x() = -p.x();
    if (y) p.y() = -p.y();
    return p;
  }
  Eigen::Vector3cd operator()(Eigen::Vector3cd p) const {
    if (x) p.x() = -p.x();
    if (y) p.y() = -p.y();
    return p;
  }
  /// The character of this element in the class with signs (about xz, about yz).
  int character(const std::array<int, 2>& signs) const { return (y ? signs[0] : 1) * (x ? signs[1] : 1); }
};

// The identity and the reflections in the planes in use.
std::vector<Reflection> symmetry_group(const meshes::SymmetryPlanes& planes) {
  std::vector<Reflection> group{{false, false}};
  if (planes.xz) group.push_back({false, true});
  if (planes.yz) group.push_back({true, false});
  if (planes.xz && planes.yz) group.push_back({true, true});
  return group;
}

// A dense matrix of tens of MB, allocated and not yet touched: ask for transparent huge pages, so
// that touching it the first time costs one page fault per 2 MB instead of one per 4 kB (in a
// virtual machine those faults took more time than the whole wave part of a frequency).
template <typename Matrix>
void prefer_huge_pages(Matrix& m) {
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(m.data()) + huge - 1) & ~(huge - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(m.data() + m.size()) & ~(huge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

FlatPanel reflected(const FlatPanel& panel, const Reflection& g) {
  FlatPanel image = panel;
  for (auto& v : image.vertex) v = g(v);
  return image;
}

// The panel mirrored in the seabed z = −h.
FlatPanel seabed_image(const FlatPanel& panel, double depth) {
  FlatPanel image = panel;
  for (auto& v : image.vertex) v.z() = -2.0 * depth - v.z();
  return image;
}

}  // namespace

Solver::RankineInfluence Solver::rankine_influence(double image_sign, std::size_t count) const {
  const auto n = static_cast<Eigen::Index>(count);
  const auto lid_begin = static_cast<Eigen::Index>(body_.panels.size());
  const std::vector<Reflection> group = symmetry_group(body_.symmetry);
  RankineInfluence influence;
  // The normal velocity near a source panel is collocated as its mean over the target panel
  // (panel_integrals.hpp): each target's rules and radius.
  std::vector<PanelRule> fine(static_cast<std::size_t>(n)), coarse(static_cast<std::size_t>(n));
  std::vector<double> target_radius(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(dynamic, 16)
  for (Eigen::Index i = 0; i < n; ++i) {
    fine[i] = panel_rule(panels_[i], kFineRuleOrder, true);
    coarse[i] = panel_rule(panels_[i], kCoarseRuleOrder);
    target_radius[i] = panel_moments(panels_[i]).radius;
  }
  for (std::size_t e = 0; e < group.size(); ++e) {
    Eigen::MatrixXd S(n, n), D(n, n);
    prefer_huge_pages(S);
    prefer_huge_pages(D);
    // Exact integrals near a panel, its multipole expansion (1e-5) beyond kRankineExpansionRadii.
#pragma omp parallel for schedule(dynamic, 8)
    for (Eigen::Index j = 0; j < n; ++j) {
      const FlatPanel source = reflected(panels_[j], group[e]), image = mirrored(source);
      const PanelMoments source_moments = panel_moments(source), image_moments = panel_moments(image);
      // Finite depth: the seabed image 1/r₂ exactly as well (+ at every frequency, ω = ∞ included).
      std::optional<FlatPanel> seabed;
      std::optional<PanelMoments> seabed_moments;
      if (std::isfinite(water_.depth)) {
        seabed = seabed_image(source, water_.depth);
        seabed_moments = panel_moments(*seabed);
      }
      const auto integral = [](const FlatPanel& panel, const PanelMoments& moments, const Eigen::Vector3d& x,
                               bool on_panel) {
        const double far = kRankineExpansionRadii * moments.radius;
        return !on_panel && (x - moments.centroid).squaredNorm() > far * far ? rankine_source_expanded(moments, x)
                                                                             : rankine_source(panel, x, on_panel);
      };
      const auto normal_velocity = [&](const FlatPanel& panel, const PanelMoments& moments, Eigen::Index i,
                                       const SourceIntegral& at_centroid) {
        const double reach = target_radius[i] + moments.radius;
        const double distance = (centroids_[i] - moments.centroid).norm();
        if (distance > kMeanNormalRadii * reach) return normals_[i].dot(at_centroid.gradient);
        return mean_normal_velocity(panel, distance < kAdjacentRadii * reach ? fine[i] : coarse[i], normals_[i]);
      };
      for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Vector3d& x = centroids_[i];
        const bool self = e == 0 && i == j;
        const auto direct = integral(source, source_moments, x, self);
        const auto mirror = integral(image, image_moments, x, false);
        S(i, j) = direct.potential + image_sign * mirror.potential;
        if (i >= lid_begin && j >= lid_begin) {
          // Two lid panels (z = 0, where the image coincides with the panel): no normal velocity from
          // another one; on itself, the direct jump twice (from below, like the image's).
          D(i, j) = self ? 2.0 * normals_[i].dot(direct.gradient) : 0.0;
        } else {
          // On its own panel the normal velocity is the jump alone, the same at every point.
          D(i, j) = (self ? normals_[i].dot(direct.gradient) : normal_velocity(source, source_moments, i, direct)) +
                    image_sign * normal_velocity(image, image_moments, i, mirror);
        }
        if (seabed) {
          const auto below = integral(*seabed, *seabed_moments, x, false);
          S(i, j) += below.potential;
          D(i, j) += normal_velocity(*seabed, *seabed_moments, i, below);
        }
      }
    }
    influence.potential.push_back(std::move(S));
    influence.normal_velocity.push_back(std::move(D));
  }
  return influence;
}

const Solver::RankineInfluence& Solver::rankine_with_positive_image() const {
  const std::lock_guard lock(rankine_mutex_);
  if (!rankine_positive_)
    rankine_positive_ = std::make_unique<const RankineInfluence>(rankine_influence(1.0, panels_.size()));
  return *rankine_positive_;
}

namespace {

// The water's depth as the solver sees it, one strategy per Green function (as Capytaine passes its
// Green function to the solver): G = 1/r + (image sign)/r₁ [+ 1/r₂] + W, the Rankine part kept
// between frequencies, W (`wave`) evaluated per pair of centroids; and the incident wave's wavenumber
// and vertical profile.

/// Deep water: W of green_function.hpp (a function of z + ζ), φ_I ∝ e^{Kz}.
class DeepWater {
 public:
  DeepWater(double K, bool finite_frequency) : K_(K), finite_frequency_(finite_frequency) {}
  /// ω = 0 and ∞: G is its Rankine part alone.
  bool has_wave_part() const { return finite_frequency_; }
  double K() const { return K_; }
  /// W at x of a source at ξ, its gradient in x, and ∂W/∂ζ (in deep water the gradient's z part).
  FiniteDepthTerm wave(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
    FiniteDepthTerm term;
    static_cast<WaveTerm&>(term) = infinite_depth_wave_term(x, xi, K_);
    term.source_dz = term.gradient.z();
    return term;
  }
  double wavenumber() const { return K_; }
  /// The incident wave's vertical profile at z and its derivative.
  void profile(double z, double& value, double& dz) const {
    value = std::exp(K_ * z);
    dz = K_ * value;
  }

 private:
  double K_;
  bool finite_frequency_;
};

/// Water of depth h: John's W (finite_depth_green.hpp, at every frequency, ω = 0 without G's divergent
/// constant, and ω = ∞; the seabed image 1/r₂ is in the Rankine part), φ_I ∝ cosh k₀(z+h)/cosh k₀h.
class FiniteDepth {
 public:
  FiniteDepth(double K, Problem::Kind kind, double depth)
      : green_(kind == Problem::Kind::Infinite ? std::numeric_limits<double>::infinity() : K, depth),
        K_(K),
        depth_(depth) {}
  bool has_wave_part() const { return true; }
  double K() const { return K_; }
  FiniteDepthTerm wave(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const { return green_.wave_term(x, xi); }
  double wavenumber() const { return green_.wavenumber(); }
  /// cosh k₀(z+h)/cosh k₀h and its derivative, written without overflow.
  void profile(double z, double& value, double& dz) const {
    const double k0 = green_.wavenumber();
    const double up = std::exp(k0 * z), down = std::exp(-k0 * (z + 2.0 * depth_));
    const double scale = 1.0 + std::exp(-2.0 * k0 * depth_);
    value = (up + down) / scale;
    dz = k0 * (up - down) / scale;
  }

 private:
  FiniteDepthGreen green_;
  double K_, depth_;
};

// The symmetry classes: the sign pairs (about xz, about yz) of the planes in use.
std::vector<std::array<int, 2>> symmetry_classes(const meshes::SymmetryPlanes& planes) {
  std::vector<std::array<int, 2>> classes;
  for (int a : {1, -1}) {
    for (int b : {1, -1}) {
      if ((a < 0 && !planes.xz) || (b < 0 && !planes.yz)) continue;
      classes.push_back({a, b});
    }
  }
  return classes;
}

// The solution of a dense system and the reciprocal of its 1-norm condition number (LAPACK's
// estimate from the LU factors: O(n²), a few back-substitutions).
struct Solved {
  Eigen::MatrixXcd solution;
  double reciprocal_condition = 0.0;
};

// Dense complex LU through LAPACK (OpenBLAS), one factorization for every right-hand side: in
// single precision, at twice the speed, refined to the double-precision solution by iterating on
// the double-precision residual, as zcgesv does (at most 30 corrections, until ‖r‖∞ ≤ ‖x‖∞ ‖A‖₁ ε √n
// for every column); a double LU should that not converge. Overwrites `matrix` by the double factors
// in that case only.
Solved factor_and_solve(Eigen::MatrixXcd& matrix, const Eigen::MatrixXcd& rhs) {
  using ComplexFloat = std::complex<float>;
  const Eigen::Index n = matrix.rows(), columns = rhs.cols();
  const auto lapack_n = static_cast<lapack_int>(n), lapack_columns = static_cast<lapack_int>(columns);
  std::vector<lapack_int> pivots(static_cast<std::size_t>(n));
  Eigen::VectorXd real_work(2 * n);
  const double norm =
      LAPACKE_zlange_work(LAPACK_COL_MAJOR, '1', lapack_n, lapack_n, matrix.data(), lapack_n, real_work.data());
  Solved out;
  Eigen::Matrix<ComplexFloat, Eigen::Dynamic, Eigen::Dynamic> single = matrix.cast<ComplexFloat>();
  prefer_huge_pages(single);
  if (LAPACKE_cgetrf_work(LAPACK_COL_MAJOR, lapack_n, lapack_n, single.data(), lapack_n, pivots.data()) == 0) {
    Eigen::Matrix<ComplexFloat, Eigen::Dynamic, 1> float_work(2 * n);
    Eigen::VectorXf float_real_work(2 * n);
    float reciprocal = 0.0F;
    LAPACKE_cgecon_work(LAPACK_COL_MAJOR, '1', lapack_n, single.data(), lapack_n, static_cast<float>(norm), &reciprocal,
                        float_work.data(), float_real_work.data());
    out.reciprocal_condition = reciprocal;
    const auto single_solve = [&](const Eigen::MatrixXcd& b) {
      Eigen::Matrix<ComplexFloat, Eigen::Dynamic, Eigen::Dynamic> x = b.cast<ComplexFloat>();
      LAPACKE_cgetrs_work(LAPACK_COL_MAJOR, 'N', lapack_n, lapack_columns, single.data(), lapack_n, pivots.data(),
                          x.data(), lapack_n);
      return Eigen::MatrixXcd(x.cast<Complex>());
    };
    const double tolerance = norm * std::numeric_limits<double>::epsilon() * std::sqrt(double(n));
    out.solution = single_solve(rhs);
    Eigen::MatrixXcd residual(n, columns);
    const Complex one(1.0), minus_one(-1.0);
    for (int correction = 0; correction <= 30; ++correction) {
      residual = rhs;
      cblas_zgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, lapack_n, lapack_columns, lapack_n, &minus_one,
                  matrix.data(), lapack_n, out.solution.data(), lapack_n, &one, residual.data(), lapack_n);
      bool converged = true;
      for (Eigen::Index j = 0; j < columns && converged; ++j) {
        converged = residual.col(j).cwiseAbs().maxCoeff() <= tolerance * out.solution.col(j).cwiseAbs().maxCoeff();
      }
      if (converged) return out;
      if (correction < 30) out.solution += single_solve(residual);
    }
  }
  // The single-precision LU failed or its refinement did not converge: a double LU.
  if (LAPACKE_zgetrf_work(LAPACK_COL_MAJOR, lapack_n, lapack_n, matrix.data(), lapack_n, pivots.data()) != 0) {
    throw std::runtime_error("the influence matrix is singular");
  }
  Eigen::VectorXcd work(2 * n);
  LAPACKE_zgecon_work(LAPACK_COL_MAJOR, '1', lapack_n, matrix.data(), lapack_n, norm, &out.reciprocal_condition,
                      work.data(), real_work.data());
  out.solution = rhs;
  LAPACKE_zgetrs_work(LAPACK_COL_MAJOR, 'N', lapack_n, lapack_columns, matrix.data(), lapack_n, pivots.data(),
                      out.solution.data(), lapack_n);
  return out;
}

}  // namespace

FrequencyResult Solver::solve(const Problem& problem) const {
  const auto started = std::chrono::steady_clock::now();
  const bool finite = problem.kind == Problem::Kind::Finite;
  const double K = finite ? problem.omega * problem.omega / water_.gravity : 0.0;
  if (std::isinf(water_.depth)) return solve_in(problem, DeepWater(K, finite), started);
  return solve_in(problem, FiniteDepth(K, problem.kind, water_.depth), started);
}

template <typename Water>
Solver::Influence Solver::assemble(const Problem& problem, const Water& water) const {
  const auto body_count = static_cast<Eigen::Index>(body_.panels.size());
  const bool finite = problem.kind == Problem::Kind::Finite;
  // Unknowns: the body's sources, then (finite frequencies only) the lid's.
  const Eigen::Index n = body_count + (finite ? static_cast<Eigen::Index>(body_.lid_panels.size()) : 0);
  const double K = water.K();
  // The image 1/r₁ enters with + for ω → 0 (and for the finite-frequency Green function), with −
  // for ω → ∞ (φ = 0 on the free surface).
  const double image_sign = problem.kind == Problem::Kind::Infinite ? -1.0 : 1.0;
  const std::vector<Reflection> group = symmetry_group(body_.symmetry);

  // Influence of every image of every stored panel on every stored collocation point: the Rankine
  // part (kept between frequencies) plus the wave part.
  RankineInfluence uncached;
  if (image_sign < 0) uncached = rankine_influence(image_sign, body_.panels.size());
  const RankineInfluence& rankine = image_sign < 0 ? uncached : rankine_with_positive_image();
  if (finite) build_wave_table();
  Influence influence;
  influence.potential.resize(group.size());
  influence.normal_velocity.resize(group.size());
  // ∬ ∂W/∂z over a lid panel at its own centroid: W's gradient has the singularities of the deep-water
  // ∂W/∂z = K (2/R + W) there, 2K/R and −2K² ln R (lid.hpp).
  const auto lid_self_wave_dz = [&](Eigen::Index panel) {
    const Eigen::Vector3d& c = centroids_[panel];
    const auto dz = [&](const Eigen::Vector3d& xi) { return water.wave(c, xi).gradient.z(); };
    return singular_panel_integral(panels_[panel], dz, -2.0 * K * K, 2.0 * K);
  };
  for (std::size_t e = 0; e < group.size(); ++e) {
    const Eigen::MatrixXd &S_rankine = rankine.potential[e], &D_rankine = rankine.normal_velocity[e];
    auto& S = influence.potential[e];
    auto& D = influence.normal_velocity[e];
    if (!water.has_wave_part()) {
      S = S_rankine.topLeftCorner(n, n).cast<Complex>();
      D = D_rankine.topLeftCorner(n, n).cast<Complex>();
      continue;
    }
    const Reflection& r = group[e];
    S.resize(n, n);
    D.resize(n, n);
    prefer_huge_pages(S);
    prefer_huge_pages(D);
    // The wave part by a one-point rule (smooth over a panel), once per pair: with collocation at
    // the centroids G(x_i, g c_j) = G(x_j, g c_i), and the gradient at x_j has the reflected,
    // reversed horizontal part and the same vertical part. Square tiles at and above the diagonal,
    // each also filling its transpose, keep both writes in cache.
    constexpr Eigen::Index kTile = 64;
    const Eigen::Index tiles = (n + kTile - 1) / kTile;
#pragma omp parallel for collapse(2) schedule(dynamic)
    for (Eigen::Index row_tile = 0; row_tile < tiles; ++row_tile) {
      for (Eigen::Index column_tile = 0; column_tile < tiles; ++column_tile) {
        if (column_tile < row_tile) continue;
        const Eigen::Index i_end = std::min(n, (row_tile + 1) * kTile), j_end = std::min(n, (column_tile + 1) * kTile);
        for (Eigen::Index j = column_tile * kTile; j < j_end; ++j) {
          const Eigen::Vector3d source = r(centroids_[j]);
          const Eigen::Vector3cd normal_j = normals_[j].cast<Complex>();
          for (Eigen::Index i = row_tile * kTile; i < std::min(i_end, j + 1); ++i) {
            // A lid panel on itself: both points on z = 0, where W is logarithmically singular.
            if (e == 0 && i == j && i >= body_count) {
              S(i, i) = S_rankine(i, i);  // the lid's rows of S are not used (no forces there)
              D(i, i) = D_rankine(i, i) + normals_[i].z() * lid_self_wave_dz(i);
              continue;
            }
            // In finite depth W depends on z and ζ apart: the vertical part at x_j is ∂/∂ζ at x_i.
            const FiniteDepthTerm wave = water.wave(centroids_[i], source);
            S(i, j) = S_rankine(i, j) + areas_[j] * wave.value;
            D(i, j) = D_rankine(i, j) + areas_[j] * normals_[i].cast<Complex>().dot(wave.gradient);
            if (j == i) continue;
            Eigen::Vector3cd other = r(Eigen::Vector3cd(-wave.gradient.x(), -wave.gradient.y(), 0.0));
            other.z() = wave.source_dz;
            S(j, i) = S_rankine(j, i) + areas_[i] * wave.value;
            D(j, i) = D_rankine(j, i) + areas_[i] * normal_j.dot(other);
          }
        }
      }
    }
  }
  return influence;
}

template <typename Water>
Solver::IncidentWave Solver::incident_wave(const Problem& problem, const Water& water) const {
  const auto body_count = static_cast<Eigen::Index>(body_.panels.size());
  const auto headings =
      problem.kind == Problem::Kind::Finite ? static_cast<Eigen::Index>(problem.headings_rad.size()) : 0;
  const double g = water_.gravity, omega = problem.omega, k0 = water.wavenumber();
  const auto incident_at = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& normal, double beta, Complex& phi,
                               Complex& dphi_dn) {
    double profile, profile_dz;
    water.profile(x.z(), profile, profile_dz);
    const Complex wave =
        Complex(0.0, g / omega) * std::exp(Complex(0.0, -k0 * (x.x() * std::cos(beta) + x.y() * std::sin(beta))));
    phi = wave * profile;
    dphi_dn =
        phi * (Complex(0.0, -k0 * std::cos(beta)) * normal.x() + Complex(0.0, -k0 * std::sin(beta)) * normal.y()) +
        wave * profile_dz * normal.z();
  };
  const std::vector<Reflection> group = symmetry_group(body_.symmetry);
  IncidentWave incident{std::vector<Eigen::MatrixXcd>(group.size(), Eigen::MatrixXcd(body_count, headings)),
                        std::vector<Eigen::MatrixXcd>(group.size(), Eigen::MatrixXcd(body_count, headings))};
  for (std::size_t e = 0; e < group.size(); ++e) {
    for (Eigen::Index h = 0; h < headings; ++h) {
      for (Eigen::Index i = 0; i < body_count; ++i) {
        incident_at(group[e](body_.centroids[i]), group[e](body_.normals[i]), problem.headings_rad[h],
                    incident.potential[e](i, h), incident.normal_velocity[e](i, h));
      }
    }
  }
  return incident;
}

template <typename Water>
FrequencyResult Solver::solve_in(const Problem& problem, const Water& water,
                                 std::chrono::steady_clock::time_point started) const {
  Influence influence = assemble(problem, water);
  const auto assembled = std::chrono::steady_clock::now();
  const bool finite = problem.kind == Problem::Kind::Finite;
  const auto modes = static_cast<Eigen::Index>(body_.modes.size());
  const IncidentWave incident = incident_wave(problem, water);
  Forces forces = solve_symmetry_classes(problem, influence, incident);

  FrequencyResult result;
  result.problem = problem;
  result.added_mass = forces.radiation.real();
  result.damping =
      finite ? Eigen::MatrixXd(-problem.omega * forces.radiation.imag()) : Eigen::MatrixXd::Zero(modes, modes);
  if (forces.scattering.cols() > 0) {
    result.froude_krylov = forces.froude_krylov;
    result.scattering = forces.scattering;
    result.excitation = forces.froude_krylov + forces.scattering;
    result.haskind = forces.haskind;
  }
  result.reciprocal_condition = forces.reciprocal_condition;
  result.assembly_seconds = std::chrono::duration<double>(assembled - started).count();
  result.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - assembled).count();
  return result;
}

Solver::Forces Solver::solve_symmetry_classes(const Problem& problem, Influence& influence,
                                              const IncidentWave& incident) const {
  const auto body_count = static_cast<Eigen::Index>(body_.panels.size());
  const Eigen::Index n = influence.potential[0].rows();
  const double rho = water_.density, omega = problem.omega;
  const std::vector<Reflection> group = symmetry_group(body_.symmetry);
  const double order = static_cast<double>(group.size());
  const auto modes = static_cast<Eigen::Index>(body_.modes.size());
  const Eigen::Index headings = incident.potential[0].cols();

  // One LU per symmetry class; radiation of the modes of that class and the class's part of every
  // diffraction problem.
  const std::vector<std::array<int, 2>> classes = symmetry_classes(body_.symmetry);
  const Eigen::MatrixXcd weights = (body_.mode_normals.array().colwise() * body_.areas.array()).cast<Complex>();
  Forces forces;
  forces.radiation = Eigen::MatrixXcd::Zero(modes, modes);
  forces.scattering = Eigen::MatrixXcd::Zero(modes, headings);
  forces.froude_krylov = forces.scattering;
  forces.haskind = forces.scattering;
  for (const auto& c : classes) {
    std::vector<Eigen::Index> members;
    for (Eigen::Index j = 0; j < modes; ++j) {
      if (body_.mode_signs[j] == c) members.push_back(j);
    }
    if (members.empty() && headings == 0) continue;
    // Σ over the images of the character × their matrices (the identity's is 1); the LU overwrites
    // D, so with a single class the assembled matrices are taken over rather than copied.
    Eigen::MatrixXcd D, S;
    if (classes.size() == 1) {
      D = std::move(influence.normal_velocity[0]);
      S = std::move(influence.potential[0]);
    } else {
      D.resize(n, n);
      S.resize(n, n);
      prefer_huge_pages(D);
      prefer_huge_pages(S);
      D = influence.normal_velocity[0];
      S = influence.potential[0];
    }
    Eigen::MatrixXcd incident_c = incident.potential[0], incident_normal_c = incident.normal_velocity[0];
    for (std::size_t e = 1; e < group.size(); ++e) {
      const double chi = group[e].character(c);
      D += chi * influence.normal_velocity[e];
      S += chi * influence.potential[e];
      incident_c += chi * incident.potential[e];
      incident_normal_c += chi * incident.normal_velocity[e];
    }
    const auto m = static_cast<Eigen::Index>(members.size());
    // The lid's rows: ∂φ/∂z = 0, for the radiation and the scattering potentials alike.
    Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(n, m + headings);
    for (Eigen::Index k = 0; k < m; ++k) {
      rhs.col(k).head(body_count) = body_.mode_normals.col(members[k]).cast<Complex>();
    }
    rhs.topRightCorner(body_count, headings) = -incident_normal_c / order;  // this class's part of −∂φ_I/∂n
    Solved solved = factor_and_solve(D, rhs);
    forces.reciprocal_condition = std::min(forces.reciprocal_condition, solved.reciprocal_condition);
    rhs = std::move(solved.solution);
    const Eigen::MatrixXcd phi = S.topRows(body_count) * rhs;  // on the body panels
    // ∬ over the whole body = |G| × the stored panels for functions of the same class.
    for (Eigen::Index k = 0; k < m; ++k) {
      for (Eigen::Index i : members) {
        forces.radiation(i, members[k]) = -rho * order * weights.col(i).dot(phi.col(k));
      }
    }
    if (headings == 0) continue;
    const Complex factor(0.0, omega * rho);
    for (Eigen::Index i : members) {
      for (Eigen::Index h = 0; h < headings; ++h) {
        forces.scattering(i, h) = factor * order * weights.col(i).dot(phi.col(m + h));
        forces.froude_krylov(i, h) = factor * weights.col(i).dot(incident_c.col(h));
      }
    }
    // Haskind: Green's identity between φ_S and φ_i turns ∬ φ_S ∂φ_i/∂n into −∬ φ_i ∂φ_I/∂n, so
    // X_i = iωρ ∬ (φ_I ∂φ_i/∂n − φ_i ∂φ_I/∂n) dS needs no diffraction solution.
    for (Eigen::Index k = 0; k < m; ++k) {
      const Eigen::VectorXcd radiated = phi.col(k).array() * body_.areas.cast<Complex>().array();
      for (Eigen::Index h = 0; h < headings; ++h) {
        forces.haskind(members[k], h) = factor * (weights.col(members[k]).dot(incident_c.col(h)) -
                                                  radiated.cwiseProduct(incident_normal_c.col(h)).sum());
      }
    }
  }
  return forces;
}

}  // namespace bemgen
