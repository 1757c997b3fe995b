// A WAMIT .1, .3, .hst set read back as written (ours or WAMIT's own, ULEN = 1 or not: the values
// stay nondimensional): per period (and heading) the matrix of Ā, B̄, the vector of X̄ (Re, Im), and C̄.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>

namespace test {

struct WamitFiles {
  std::map<double, Eigen::MatrixXd> added_mass, damping;             ///< by PER (−1: ω = 0, 0: ω = ∞)
  std::map<std::pair<double, double>, Eigen::VectorXcd> excitation;  ///< by (PER, heading in degrees)
  Eigen::MatrixXd stiffness;                                         ///< .hst
};

inline WamitFiles read_wamit_files(const std::filesystem::path& prefix, int modes) {
  WamitFiles f;
  std::ifstream one(prefix.string() + ".1");
  for (std::string line; std::getline(one, line);) {
    std::istringstream in(line);
    double period, a, b = 0.0;
    int i, j;
    in >> period >> i >> j >> a;
    if (!(in >> b)) b = 0.0;  // PER = −1 and 0 carry Ā only
    for (auto* m : {&f.added_mass, &f.damping}) m->try_emplace(period, Eigen::MatrixXd::Zero(modes, modes));
    f.added_mass[period](i - 1, j - 1) = a;
    f.damping[period](i - 1, j - 1) = b;
  }
  std::ifstream three(prefix.string() + ".3");
  for (std::string line; std::getline(three, line);) {
    std::istringstream in(line);
    double period, heading, modulus, phase, re, im;
    int i;
    in >> period >> heading >> i >> modulus >> phase >> re >> im;
    auto& x = f.excitation.try_emplace({period, heading}, Eigen::VectorXcd::Zero(modes)).first->second;
    x[i - 1] = {re, im};
  }
  f.stiffness = Eigen::MatrixXd::Zero(modes, modes);
  std::ifstream hst(prefix.string() + ".hst");
  for (int i, j; hst >> i >> j;) hst >> f.stiffness(i - 1, j - 1);
  return f;
}

}  // namespace test
