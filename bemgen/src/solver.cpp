#include "bemgen/solver.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
// LAPACKE's complex type is std::complex<double> in C++, layout-compatible with Eigen's.
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
#include <lapacke.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <vector>

#include "meshes/error.hpp"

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

BemBody make_body(const meshes::PanelMesh& whole, const std::vector<Mode>& modes) {
  BemBody body;
  const auto n = whole.panel_count();
  body.areas.resize(static_cast<Eigen::Index>(n));
  body.mode_normals.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(modes.size()));
  body.modes = modes;
  for (std::size_t i = 0; i < n; ++i) {
    FlatPanel p;
    p.vertex_count = whole.panels[i].vertex_count();
    for (int c = 0; c < p.vertex_count; ++c) p.vertex[c] = whole.vertex(i, c);
    const auto g = whole.geometry(i);
    body.panels.push_back(p);
    body.components.push_back(whole.panels[i].component);
    body.centroids.push_back(g.centroid);
    body.normals.push_back(g.normal);
    body.areas[static_cast<Eigen::Index>(i)] = g.area;
    for (std::size_t j = 0; j < modes.size(); ++j) {
      body.mode_normals(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          modes[j].displacement(whole.panels[i].component, g.centroid).dot(g.normal);
    }
  }
  return body;
}

Solver::Solver(BemBody body, meshes::Water water) : body_(std::move(body)), water_(water) {
  if (std::isfinite(water_.depth)) {
    throw meshes::InputError(fmt::format(
        "bemgen: water depth {} m: only infinite depth is solved so far (set water.depth: inf)", water_.depth));
  }
}

double Solver::memory_bytes() const {
  const double n = static_cast<double>(body_.panels.size());
  return 2.0 * n * n * sizeof(Complex);  // influence of potential and of normal velocity
}

FrequencyResult Solver::solve(const Problem& problem) const {
  const auto n = static_cast<Eigen::Index>(body_.panels.size());
  const double g = water_.gravity, rho = water_.density;
  const double omega = problem.omega;
  const bool finite = problem.kind == Problem::Kind::Finite;
  const double K = finite ? omega * omega / g : 0.0;
  // The image 1/r₁ enters with + for ω → 0 (and for the finite-frequency Green function), with −
  // for ω → ∞ (φ = 0 on the free surface).
  const double image_sign = problem.kind == Problem::Kind::Infinite ? -1.0 : 1.0;

  const auto started = std::chrono::steady_clock::now();
  Eigen::MatrixXcd potential(n, n), normal_velocity(n, n);
#pragma omp parallel for schedule(dynamic, 8)
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d& x = body_.centroids[i];
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto direct = rankine_source(body_.panels[j], x, i == j);
      const auto image = rankine_source(mirrored(body_.panels[j]), x);
      potential(i, j) = direct.potential + image_sign * image.potential;
      normal_velocity(i, j) = body_.normals[i].dot(direct.gradient + image_sign * image.gradient);
    }
  }
  if (finite) {
    // The wave part by a one-point rule (it is smooth over a panel). G(x, ξ) = G(ξ, x) with
    // collocation at the centroids, so each pair is evaluated once: the gradient with respect to
    // the other point has the opposite horizontal part and the same vertical part.
#pragma omp parallel for schedule(dynamic, 8)
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = i; j < n; ++j) {
        const auto wave = infinite_depth_wave_term(body_.centroids[i], body_.centroids[j], K);
        potential(i, j) += body_.areas[j] * wave.value;
        normal_velocity(i, j) += body_.areas[j] * body_.normals[i].cast<Complex>().dot(wave.gradient);
        if (j == i) continue;
        const Eigen::Vector3cd mirrored_gradient(-wave.gradient.x(), -wave.gradient.y(), wave.gradient.z());
        potential(j, i) += body_.areas[i] * wave.value;
        normal_velocity(j, i) += body_.areas[i] * body_.normals[j].cast<Complex>().dot(mirrored_gradient);
      }
    }
  }

  const auto assembled = std::chrono::steady_clock::now();
  const auto modes = static_cast<Eigen::Index>(body_.modes.size());
  const auto headings = finite ? static_cast<Eigen::Index>(problem.headings_rad.size()) : 0;
  Eigen::MatrixXcd rhs(n, modes + headings), incident(n, headings);
  rhs.leftCols(modes) = body_.mode_normals.cast<Complex>();
  for (Eigen::Index h = 0; h < headings; ++h) {
    const double beta = problem.headings_rad[h];
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector3d& x = body_.centroids[i];
      const Complex phi = Complex(0.0, g / omega) * std::exp(K * x.z()) *
                          std::exp(Complex(0.0, -K * (x.x() * std::cos(beta) + x.y() * std::sin(beta))));
      const Eigen::Vector3cd grad =
          phi * Eigen::Vector3cd(Complex(0.0, -K * std::cos(beta)), Complex(0.0, -K * std::sin(beta)), K);
      incident(i, h) = phi;
      rhs(i, modes + h) = -body_.normals[i].cast<Complex>().dot(grad);
    }
  }
  // Dense complex LU through LAPACK (OpenBLAS): one factorization for every mode and heading.
  Eigen::MatrixXcd strengths = rhs;
  {
    std::vector<lapack_int> pivots(static_cast<std::size_t>(n));
    const auto lapack_n = static_cast<lapack_int>(n);
    if (LAPACKE_zgetrf(LAPACK_COL_MAJOR, lapack_n, lapack_n, normal_velocity.data(), lapack_n, pivots.data()) != 0) {
      throw std::runtime_error("the influence matrix is singular");
    }
    LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', lapack_n, static_cast<lapack_int>(strengths.cols()), normal_velocity.data(),
                   lapack_n, pivots.data(), strengths.data(), lapack_n);
  }
  const Eigen::MatrixXcd phi = potential * strengths;

  // ∬ f (U_i·n) dS by the centroid rule.
  const Eigen::MatrixXcd weights = (body_.mode_normals.array().colwise() * body_.areas.array()).cast<Complex>();
  FrequencyResult result;
  result.problem = problem;
  const Eigen::MatrixXcd radiation = -rho * (weights.transpose() * phi.leftCols(modes));
  result.added_mass = radiation.real();
  result.damping = finite ? Eigen::MatrixXd(-omega * radiation.imag()) : Eigen::MatrixXd::Zero(modes, modes);
  if (headings > 0) {
    const Complex factor(0.0, omega * rho);
    result.froude_krylov = factor * (weights.transpose() * incident);
    result.scattering = factor * (weights.transpose() * phi.rightCols(headings));
    result.excitation = result.froude_krylov + result.scattering;
    // Haskind: Green's identity between φ_S and φ_i turns ∬ φ_S ∂φ_i/∂n into −∬ φ_i ∂φ_I/∂n, so
    // X_i = iωρ ∬ (φ_I ∂φ_i/∂n − φ_i ∂φ_I/∂n) dS needs no diffraction solution.
    const Eigen::MatrixXcd incident_normal_velocity = -rhs.rightCols(headings);
    const Eigen::MatrixXcd radiation_potentials =
        phi.leftCols(modes).array().colwise() * body_.areas.cast<Complex>().array();
    result.haskind =
        factor * (weights.transpose() * incident - radiation_potentials.transpose() * incident_normal_velocity);
  }
  result.assembly_seconds = std::chrono::duration<double>(assembled - started).count();
  result.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - assembled).count();
  return result;
}

}  // namespace bemgen
