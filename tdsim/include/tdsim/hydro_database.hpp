// The hydrodynamic database of tdsim: a WAMIT .1 / .3 / .hst set (bemgen's or WAMIT's own, with
// bemgen's YAML sidecar when present), redimensionalised to SI and interpolated in ω and heading.
//
// Units: ω in rad/s, headings in degrees; A in kg, kg m, kg m² (translation/rotation pairs), B in
// N s/m, N s, N m s; C in N/m, N, N m; X in N or N m per metre of wave amplitude. Phase convention
// e^{iωt}: the exciting force is Re(X a e^{iωt}).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "bemgen/format/wamit_out.hpp"
#include "meshes/substructure.hpp"

namespace tdsim {

// The .out's record, as the models built on the database use it.
using bemgen::format::body_to_global;
using bemgen::format::WamitOut;
using bemgen::format::WamitOutBody;

struct HydroModeInfo {
  std::string name;
  bool rotation;  ///< the coordinate is an angle (rad)
};

struct HydroDatabase {
  std::filesystem::path prefix;
  double density = 1025.0, gravity = 9.80665, ulen = 1.0;
  double depth = std::numeric_limits<double>::infinity();  ///< m; +inf when deep or unknown
  bool has_sidecar = false;
  std::vector<HydroModeInfo> modes;                  ///< WAMIT indices 1..n
  Eigen::VectorXd omega;                             ///< finite frequencies, rad/s, ascending, unique
  std::vector<Eigen::MatrixXd> added_mass, damping;  ///< per omega, n×n
  std::optional<Eigen::MatrixXd> added_mass_zero;    ///< PER = −1 when present
  Eigen::MatrixXd added_mass_infinite;               ///< PER = 0, else extrapolated
  bool added_mass_infinite_extrapolated = false;
  Eigen::VectorXd headings_deg;              ///< ascending
  std::vector<Eigen::MatrixXcd> excitation;  ///< per omega: n × headings
  Eigen::MatrixXd hydrostatic_stiffness;     ///< n×n
  Eigen::VectorXd static_buoyancy;           ///< F0 (n) from the sidecar, else empty
  struct ComponentBuoyancy {
    std::string name;
    double volume;        ///< m³
    Eigen::Vector3d cob;  ///< m
  };
  std::vector<ComponentBuoyancy> components;  ///< from the sidecar, else empty
  std::optional<WamitOut> out;                ///< <prefix>.out, when present beside the numeric files
  std::vector<std::string> notes;             ///< what the reader reconciled (a .out that disagrees)

  int mode_count() const { return static_cast<int>(modes.size()); }
  /// False without a .3 file: the database serves still water only.
  bool has_excitation() const { return !excitation.empty(); }

  /// Mode k of every coefficient matrix and exciting force becomes the old mode order(k) (the caller
  /// orders `modes`, `static_buoyancy` and `components` to match).
  void reorder_coefficients(const Eigen::VectorXi& order);
  /// Appends modes without hydrodynamics (the turbine's: out of the water): zero rows and columns
  /// in every coefficient, zero exciting force and static buoyancy.
  void append_dry_modes(const std::vector<HydroModeInfo>& dry);

  /// Linear in ω. Below the first frequency: towards A(0) when known, else held; above the last:
  /// A∞ + (A(ω_max) − A∞)(ω_max/ω)², which tends to A∞ as A(ω) does.
  Eigen::MatrixXd added_mass_at(double omega) const;
  /// Linear in ω, from B(0) = 0 below the first frequency; above the last, the power-law tail of
  /// damping_tail_exponents() — the same B(ω) the retardation functions transform.
  Eigen::MatrixXd damping_at(double omega) const;
  /// Linear in ω and heading (periodic in heading when the headings span 360°). Held below the
  /// first frequency, zero above the last. A heading outside a span under 360°, or a database without
  /// exciting forces, is an InputError.
  Eigen::VectorXcd excitation_at(double omega, double heading_deg) const;

  /// Per entry, p of the tail B(ω) = B(ω_max) (ω_max/ω)^p beyond ω_max: on the diagonal the log-log
  /// slope between ω_max and the frequency nearest 0.8 ω_max, clamped to [2, 8] (3 when the two
  /// differ in sign); off it the mean of the two diagonals' (so the tail stays positive semidefinite).
  Eigen::MatrixXd damping_tail_exponents() const;

  /// The least eigenvalue over the frequencies of S sym B(ω) S, S = diag(1/√max_ω B_ii) (a DOF whose
  /// peak is below 1e-9 of the largest is left out), the ω where it is, and the DOF that dominates its
  /// eigenvector: radiation damping is positive semidefinite, so a clearly negative value marks an
  /// inaccurate database (irregular frequencies, a coarse mesh at short waves).
  struct DampingDefiniteness {
    double lowest = 0.0, omega = 0.0;
    int dof = 0;
  };
  DampingDefiniteness damping_definiteness() const;
};

/// Reads <prefix>.1, .hst and, when present, .3 (+ <prefix>.yaml, bemgen's sidecar) through
/// bemgen/format and redimensionalises with the water's density and gravity (WAMIT rule: bemgen/README.md,
/// "Outputs"; ULEN `ulen` when given, else the sidecar's, else the .out's, else 1). A
/// <prefix>.out beside them is read (bemgen/format/wamit_out.hpp); where it disagrees with `water` or
/// `ulen` those win, with a note. Errors (meshes::InputError / IoError): those of the format's readers
/// (bemgen/format/wamit.hpp: a missing .1 or .hst, an unparsable line, NaN/Inf, a mode index beyond
/// the others, inconsistent frequencies between .1 and .3), sidecar ρ/g (or ULEN, when given) that
/// disagree, a sidecar whose modes are not those of the files.
HydroDatabase read_wamit(const std::filesystem::path& prefix, const meshes::Water& water,
                         std::optional<double> ulen = std::nullopt);

/// WAMIT's <prefix>.out beside the database, when there is one: not a tdsim time series that a
/// model's `output.file` put there (its first line says "generated by tdsim").
std::optional<std::filesystem::path> wamit_out_beside(const std::filesystem::path& prefix);

}  // namespace tdsim
