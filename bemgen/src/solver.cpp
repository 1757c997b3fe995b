#include "bemgen/solver.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
// LAPACKE's complex type is std::complex<double> in C++, layout-compatible with Eigen's.
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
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
#include "shapefn/shape_functions.hpp"

namespace bemgen {

Eigen::Vector3d Mode::displacement(int panel_component, const Eigen::Vector3d& x) const {
  if (component >= 0 && panel_component != component) return Eigen::Vector3d::Zero();
  return translation ? axis : Eigen::Vector3d(axis.cross(x - point));
}

std::vector<Mode> rigid_modes(const Eigen::Vector3d& reference, int component, const std::string& prefix) {
  const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  std::vector<Mode> modes;
  for (int k = 0; k < 6; ++k) {
    modes.push_back({prefix + names[k], k < 3, component, reference, Eigen::Vector3d::Unit(k % 3), true});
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

FrequencyResult Solver::solve(const Problem& problem) const {
  const auto started = std::chrono::steady_clock::now();
  const auto body_count = static_cast<Eigen::Index>(body_.panels.size());
  const double g = water_.gravity, rho = water_.density;
  const double omega = problem.omega;
  const bool finite = problem.kind == Problem::Kind::Finite;
  // Unknowns: the body's sources, then (finite frequencies only) the lid's.
  const auto lid_count = finite ? static_cast<Eigen::Index>(body_.lid_panels.size()) : Eigen::Index{0};
  const Eigen::Index n = body_count + lid_count;
  const double K = finite ? omega * omega / g : 0.0;
  // The image 1/r₁ enters with + for ω → 0 (and for the finite-frequency Green function), with −
  // for ω → ∞ (φ = 0 on the free surface).
  const double image_sign = problem.kind == Problem::Kind::Infinite ? -1.0 : 1.0;
  // Finite depth: the seabed image 1/r₂ exactly over the panels as well, the rest of G (finite
  // frequency or ω = ∞) by the centroid rule like the deep-water wave term.
  const double depth = water_.depth;
  const bool finite_depth = std::isfinite(depth);
  if (finite_depth && problem.kind == Problem::Kind::Zero) {
    throw meshes::InputError(fmt::format(
        "bemgen: water depth {} m: the ω = 0 limit does not exist in finite depth (the heave added mass grows like "
        "ln(1/ω)); give frequencies only",
        depth));
  }
  std::optional<FiniteDepthGreen> finite_depth_green;
  if (finite_depth) finite_depth_green.emplace(finite ? K : std::numeric_limits<double>::infinity(), depth);
  // The incident wave's wavenumber: k₀ tanh k₀h = K.
  const double k0 = finite && finite_depth ? finite_depth_green->wavenumber() : K;

  const std::vector<Reflection> group = symmetry_group(body_.symmetry);
  const double order = static_cast<double>(group.size());

  // Influence of every image of every stored panel on every stored collocation point: the Rankine
  // part (kept between frequencies) plus the wave part.
  RankineInfluence uncached;
  if (image_sign < 0) uncached = rankine_influence(image_sign, body_.panels.size());
  const RankineInfluence& rankine = image_sign < 0 ? uncached : rankine_with_positive_image();
  if (finite) build_wave_table();
  std::vector<Eigen::MatrixXcd> potential(group.size()), normal_velocity(group.size());
  // ∬ ∂W/∂z over a lid panel at its own centroid: W's gradient has the singularities of the deep-water
  // ∂W/∂z = K (2/R + W) there, 2K/R and −2K² ln R (lid.hpp).
  const auto lid_self_wave_dz = [&](Eigen::Index panel) {
    const Eigen::Vector3d& c = centroids_[panel];
    const auto dz = [&](const Eigen::Vector3d& xi) {
      return finite_depth_green ? finite_depth_green->wave_term(c, xi).gradient.z()
                                : infinite_depth_wave_term(c, xi, K).gradient.z();
    };
    return singular_panel_integral(panels_[panel], dz, -2.0 * K * K, 2.0 * K);
  };
  for (std::size_t e = 0; e < group.size(); ++e) {
    const Eigen::MatrixXd &S_rankine = rankine.potential[e], &D_rankine = rankine.normal_velocity[e];
    if (!finite && !finite_depth) {
      potential[e] = S_rankine.topLeftCorner(n, n).cast<Complex>();
      normal_velocity[e] = D_rankine.topLeftCorner(n, n).cast<Complex>();
      continue;
    }
    const Reflection& r = group[e];
    auto& S = potential[e];
    auto& D = normal_velocity[e];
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
            // In finite depth G depends on z and ζ apart: the vertical part at x_j is ∂/∂ζ at x_i.
            WaveTerm wave;
            Complex source_dz;
            if (finite_depth_green) {
              const auto w = finite_depth_green->wave_term(centroids_[i], source);
              wave = w;
              source_dz = w.source_dz;
            } else {
              wave = infinite_depth_wave_term(centroids_[i], source, K);
              source_dz = wave.gradient.z();
            }
            S(i, j) = S_rankine(i, j) + areas_[j] * wave.value;
            D(i, j) = D_rankine(i, j) + areas_[j] * normals_[i].cast<Complex>().dot(wave.gradient);
            if (j == i) continue;
            Eigen::Vector3cd other = r(Eigen::Vector3cd(-wave.gradient.x(), -wave.gradient.y(), 0.0));
            other.z() = source_dz;
            S(j, i) = S_rankine(j, i) + areas_[i] * wave.value;
            D(j, i) = D_rankine(j, i) + areas_[i] * normal_j.dot(other);
          }
        }
      }
    }
  }
  uncached = {};  // ω = ∞ only: not needed past the assembly
  const auto assembled = std::chrono::steady_clock::now();

  const auto modes = static_cast<Eigen::Index>(body_.modes.size());
  const auto headings = finite ? static_cast<Eigen::Index>(problem.headings_rad.size()) : 0;
  // The incident wave and its normal velocity at every image of every stored centroid; in finite
  // depth the vertical profile is cosh k₀(z+h)/cosh k₀h, written without overflow.
  const auto incident_at = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& normal, double beta, Complex& phi,
                               Complex& dphi_dn) {
    double profile = std::exp(K * x.z()), profile_dz = K * profile;
    if (finite_depth) {
      const double up = std::exp(k0 * x.z()), down = std::exp(-k0 * (x.z() + 2.0 * depth));
      const double scale = 1.0 + std::exp(-2.0 * k0 * depth);
      profile = (up + down) / scale;
      profile_dz = k0 * (up - down) / scale;
    }
    const Complex wave =
        Complex(0.0, g / omega) * std::exp(Complex(0.0, -k0 * (x.x() * std::cos(beta) + x.y() * std::sin(beta))));
    phi = wave * profile;
    dphi_dn =
        phi * (Complex(0.0, -k0 * std::cos(beta)) * normal.x() + Complex(0.0, -k0 * std::sin(beta)) * normal.y()) +
        wave * profile_dz * normal.z();
  };
  std::vector<Eigen::MatrixXcd> incident(group.size(), Eigen::MatrixXcd(body_count, headings)),
      incident_normal(group.size(), Eigen::MatrixXcd(body_count, headings));
  for (std::size_t e = 0; e < group.size(); ++e) {
    for (Eigen::Index h = 0; h < headings; ++h) {
      for (Eigen::Index i = 0; i < body_count; ++i) {
        incident_at(group[e](body_.centroids[i]), group[e](body_.normals[i]), problem.headings_rad[h],
                    incident[e](i, h), incident_normal[e](i, h));
      }
    }
  }

  // One LU per symmetry class; radiation of the modes of that class and the class's part of every
  // diffraction problem. Classes are the sign pairs (about xz, about yz).
  std::vector<std::array<int, 2>> classes;
  for (int a : {1, -1}) {
    for (int b : {1, -1}) {
      if ((a < 0 && !body_.symmetry.xz) || (b < 0 && !body_.symmetry.yz)) continue;
      classes.push_back({a, b});
    }
  }
  const Eigen::MatrixXcd weights = (body_.mode_normals.array().colwise() * body_.areas.array()).cast<Complex>();
  Eigen::MatrixXcd radiation = Eigen::MatrixXcd::Zero(modes, modes);
  Eigen::MatrixXcd scattering = Eigen::MatrixXcd::Zero(modes, headings), froude_krylov = scattering,
                   haskind = scattering;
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
      D = std::move(normal_velocity[0]);
      S = std::move(potential[0]);
    } else {
      D.resize(n, n);
      S.resize(n, n);
      prefer_huge_pages(D);
      prefer_huge_pages(S);
      D = normal_velocity[0];
      S = potential[0];
    }
    Eigen::MatrixXcd incident_c = incident[0], incident_normal_c = incident_normal[0];
    for (std::size_t e = 1; e < group.size(); ++e) {
      const double chi = group[e].character(c);
      D += chi * normal_velocity[e];
      S += chi * potential[e];
      incident_c += chi * incident[e];
      incident_normal_c += chi * incident_normal[e];
    }
    const auto m = static_cast<Eigen::Index>(members.size());
    // The lid's rows: ∂φ/∂z = 0, for the radiation and the scattering potentials alike.
    Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(n, m + headings);
    for (Eigen::Index k = 0; k < m; ++k) {
      rhs.col(k).head(body_count) = body_.mode_normals.col(members[k]).cast<Complex>();
    }
    rhs.topRightCorner(body_count, headings) = -incident_normal_c / order;  // this class's part of −∂φ_I/∂n
    // Dense complex LU through LAPACK (OpenBLAS), one factorization for every mode and heading: in
    // single precision, at twice the speed, refined to the double-precision solution by iterating on
    // the double-precision residual (zcgesv; it falls back to a double LU should that not converge).
    std::vector<lapack_int> pivots(static_cast<std::size_t>(n));
    const auto lapack_n = static_cast<lapack_int>(n);
    Eigen::MatrixXcd solution(n, rhs.cols()), work(n, rhs.cols());
    Eigen::Matrix<std::complex<float>, Eigen::Dynamic, Eigen::Dynamic> single(n, n + rhs.cols());
    prefer_huge_pages(single);
    Eigen::VectorXd real_work(n);
    lapack_int iterations = 0;
    if (LAPACKE_zcgesv_work(LAPACK_COL_MAJOR, lapack_n, static_cast<lapack_int>(rhs.cols()), D.data(), lapack_n,
                            pivots.data(), rhs.data(), lapack_n, solution.data(), lapack_n, work.data(), single.data(),
                            real_work.data(), &iterations) != 0) {
      throw std::runtime_error("the influence matrix is singular");
    }
    rhs = std::move(solution);
    const Eigen::MatrixXcd phi = S.topRows(body_count) * rhs;  // on the body panels
    // ∬ over the whole body = |G| × the stored panels for functions of the same class.
    for (Eigen::Index k = 0; k < m; ++k) {
      for (Eigen::Index i : members) {
        radiation(i, members[k]) = -rho * order * weights.col(i).dot(phi.col(k));
      }
    }
    if (headings == 0) continue;
    const Complex factor(0.0, omega * rho);
    for (Eigen::Index i : members) {
      for (Eigen::Index h = 0; h < headings; ++h) {
        scattering(i, h) = factor * order * weights.col(i).dot(phi.col(m + h));
        froude_krylov(i, h) = factor * weights.col(i).dot(incident_c.col(h));
      }
    }
    // Haskind: Green's identity between φ_S and φ_i turns ∬ φ_S ∂φ_i/∂n into −∬ φ_i ∂φ_I/∂n, so
    // X_i = iωρ ∬ (φ_I ∂φ_i/∂n − φ_i ∂φ_I/∂n) dS needs no diffraction solution.
    for (Eigen::Index k = 0; k < m; ++k) {
      const Eigen::VectorXcd radiated = phi.col(k).array() * body_.areas.cast<Complex>().array();
      for (Eigen::Index h = 0; h < headings; ++h) {
        haskind(members[k], h) = factor * (weights.col(members[k]).dot(incident_c.col(h)) -
                                           radiated.cwiseProduct(incident_normal_c.col(h)).sum());
      }
    }
  }

  FrequencyResult result;
  result.problem = problem;
  result.added_mass = radiation.real();
  result.damping = finite ? Eigen::MatrixXd(-omega * radiation.imag()) : Eigen::MatrixXd::Zero(modes, modes);
  if (headings > 0) {
    result.froude_krylov = froude_krylov;
    result.scattering = scattering;
    result.excitation = froude_krylov + scattering;
    result.haskind = haskind;
  }
  result.assembly_seconds = std::chrono::duration<double>(assembled - started).count();
  result.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - assembled).count();
  return result;
}

}  // namespace bemgen
