// A WAMIT .1/.3/.hst set with frequency-independent coefficients (or an added mass given as a function
// of ω), written the way WAMIT writes them (ULEN = 1: Ā = A/ρ, B̄ = B/(ρω), C̄ = C/(ρg), X̄ = X/(ρg);
// PER = −1 and 0 for ω = 0 and ∞), for tests whose answer is a closed form or an independent route.
#pragma once

#include <fmt/format.h>

#include <Eigen/Core>
#include <complex>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>

namespace test {

struct SyntheticHydro {
  Eigen::MatrixXd added_mass, damping, stiffness;        ///< SI, n×n; added_mass is also A(0) and A(∞)
  std::function<Eigen::MatrixXd(double)> added_mass_of;  ///< A(ω) on the frequency table, when given
  std::function<Eigen::MatrixXd(double)> damping_of;     ///< B(ω) on the frequency table, when given
  Eigen::VectorXcd excitation;                           ///< SI per m of amplitude, heading 0
  double omega_min = 0.05, omega_max = 4.0, step = 0.05;
  double density = 1025.0, gravity = 9.80665;
};

inline void write_synthetic_database(const std::filesystem::path& prefix, const SyntheticHydro& h) {
  const auto n = h.added_mass.rows();
  std::ofstream one(prefix.string() + ".1"), three(prefix.string() + ".3"), hst(prefix.string() + ".hst");
  for (double per : {-1.0, 0.0}) {
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        if (h.added_mass(i, j) != 0.0)
          one << fmt::format("{:14.6E} {:5d} {:5d} {:14.6E}\n", per, i + 1, j + 1, h.added_mass(i, j) / h.density);
      }
    }
  }
  const int count = static_cast<int>(std::lround((h.omega_max - h.omega_min) / h.step));
  for (int k = count; k >= 0; --k) {  // WAMIT lists periods ascending: frequencies descending
    const double omega = h.omega_min + k * h.step, per = 2.0 * std::numbers::pi / omega;
    const Eigen::MatrixXd a = h.added_mass_of ? h.added_mass_of(omega) : h.added_mass;
    const Eigen::MatrixXd b = h.damping_of ? h.damping_of(omega) : h.damping;
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        if (a(i, j) != 0.0 || b(i, j) != 0.0) {
          one << fmt::format("{:14.6E} {:5d} {:5d} {:14.6E} {:14.6E}\n", per, i + 1, j + 1, a(i, j) / h.density,
                             b(i, j) / (h.density * omega));
        }
      }
      const std::complex<double> x = h.excitation[i] / (h.density * h.gravity);
      three << fmt::format("{:14.6E} {:14.6E} {:5d} {:14.6E} {:14.6E} {:14.6E} {:14.6E}\n", per, 0.0, i + 1,
                           std::abs(x), std::arg(x) * 180.0 / std::numbers::pi, x.real(), x.imag());
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      hst << fmt::format("{:5d} {:5d} {:14.6E}\n", i + 1, j + 1, h.stiffness(i, j) / (h.density * h.gravity));
    }
  }
}

}  // namespace test
