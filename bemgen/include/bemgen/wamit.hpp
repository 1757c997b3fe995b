// WAMIT-format hydrodynamic databases (.1 added mass and damping, .3 exciting forces, .hst
// hydrostatics), written as WAMIT writes them and read back (ours or WAMIT's own).
//
// Nondimensionalisation with ρ, g and ULEN = L (WAMIT user manual, ch. 4): for modes i, j
//   Ā_ij = A_ij / (ρ L^k),  B̄_ij = B_ij / (ρ ω L^k),  C̄_ij = C_ij / (ρ g L^(k−1)),
//   X̄_i = X_i / (ρ g a L^m),
// with k = 3 + (i rotational) + (j rotational) and m = 2 + (i rotational). A mode is "rotational"
// when its coordinate is an angle: the rotations of the 6 rigid modes of each body and every
// generalized rotation mode (a hinge); generalized translations count as translations.
// PER = −1 is ω = 0, PER = 0 is ω = ∞ (added mass only); headings in degrees; phases in degrees
// with X = |X| e^{iφ} multiplying e^{iωt}.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <filesystem>
#include <ostream>
#include <vector>

namespace bemgen {

struct WamitDatabase {
  std::vector<bool> rotational;  ///< per mode
  double density = 1025.0, gravity = 9.80665, ulen = 1.0;
  struct Radiation {
    double omega;  ///< rad/s; 0 and +inf for the limits
    Eigen::MatrixXd added_mass, damping;
  };
  struct Excitation {
    double omega;
    std::vector<double> headings_deg;
    Eigen::MatrixXcd force;  ///< modes × headings, per unit amplitude
  };
  std::vector<Radiation> radiation;
  std::vector<Excitation> excitation;
  Eigen::MatrixXd stiffness;  ///< hydrostatic C, SI
};

/// WAMIT's period field: ω = 0 → −1, ω = ∞ → 0, else 2π/ω.
double wamit_period(double omega);
/// Fortran E13.6 (mantissa in [0.1, 1)), as WAMIT prints periods and headings.
std::string fortran_e(double value);

void write_wamit_1(std::ostream& out, const WamitDatabase& db);
void write_wamit_3(std::ostream& out, const WamitDatabase& db);
void write_wamit_hst(std::ostream& out, const WamitDatabase& db);

}  // namespace bemgen
