// WAMIT-format hydrodynamic databases (.1 added mass and damping, .3 exciting forces, .hst
// hydrostatics), written as WAMIT writes them and read back (ours or WAMIT's own): the file contract
// bemgen writes and tdsim reads. Units: SI in WamitDatabase, WAMIT's nondimensional numbers in the files.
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
#include <string>
#include <vector>

namespace bemgen::format {

struct WamitDatabase {
  std::vector<bool> rotational;  ///< per mode
  double density = 1025.0, gravity = 9.80665, ulen = 1.0;
  struct Radiation {
    double omega;                         ///< rad/s; 0 and +inf for the limits
    Eigen::MatrixXd added_mass, damping;  ///< damping is zero at the limits (not written)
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

/// The numbers of a <prefix>.1 / .3 / .hst set as they stand in the files (nondimensional), one
/// record per line, with its line number for messages. Mode indices are 0-based.
struct WamitTables {
  std::filesystem::path dot1, dot3, hst;
  struct Radiation {
    int line;
    double period;  ///< s; −1 for ω = 0, 0 for ω = ∞
    int i, j;
    double added_mass;  ///< Ā
    double damping;     ///< B̄; 0 at the limits, which carry Ā only
  };
  struct Excitation {
    int line;
    double period, heading_deg;
    int i;
    std::complex<double> force;  ///< X̄ from its Re and Im columns
  };
  struct Stiffness {
    int line;
    int i, j;
    double value;  ///< C̄
  };
  std::vector<Radiation> radiation;
  std::vector<Excitation> excitation;  ///< empty without a .3 file
  std::vector<Stiffness> stiffness;
  bool has_excitation_file = false;
  /// The highest mode index of .1 and .hst: WAMIT leaves vanishing entries out of .1 but writes
  /// every pair into .hst (.3 may not go beyond it).
  int mode_count = 0;
};

/// Reads <prefix>.1 and .hst and, when present, .3. Text lines before a file's first numbers (WAMIT's
/// NUMHDR header) are skipped; Fortran D exponents are read. Errors: a missing .1 or .hst
/// (meshes::IoError), and as meshes::InputError naming file:line and the expected layout: an
/// unparsable line, NaN/Inf, a mode index that is not an integer from 1 to 1,000, a period below −1 or
/// between −1 and 0, a finite period without B̄, a .1 without entries.
WamitTables read_wamit_tables(const std::filesystem::path& prefix);

/// The tables in SI units, WAMIT's rule above with the modes' `rotational` flags (one per mode, at
/// least tables.mode_count): radiation at ω = 0, then ω = ∞ (those present), then the finite
/// frequencies ascending; excitation at the same finite frequencies, headings ascending; absent
/// entries zero. InputError (file:line) when .3 names a mode beyond them, a period not in .1 or
/// headings that differ from those of its first period, or misses a period of .1; when .1 has no
/// finite period.
WamitDatabase dimensional(const WamitTables& tables, const std::vector<bool>& rotational, double density,
                          double gravity, double ulen);

}  // namespace bemgen::format
