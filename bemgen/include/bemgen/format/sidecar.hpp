// bemgen's sidecar <prefix>.yaml beside the WAMIT files: what the .1 / .3 / .hst cannot say (ULEN,
// ρ, g, depth, the modes' names and types, per component volume and centre of buoyancy, the static
// buoyancy F0) and a record of the run (hydrostatics by both routes, Haskind check, mesh, solver).
// SI units: m, kg/m³, m/s², m³; F0 in N or N m per mode; matrices as in the .hst, dimensional.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace bemgen::format {

struct Sidecar {
  struct Mode {
    std::string name;
    bool rotation = false;  ///< the coordinate is an angle (rad)
    std::string component;  ///< the component it moves, "all" for the whole body
    Eigen::Vector3d point = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitX();
  };
  struct Component {
    std::string name;
    double volume = 0.0;                            ///< m³
    Eigen::Vector3d cob = Eigen::Vector3d::Zero();  ///< m, global
  };
  /// Per finite frequency: ω and max |X_Haskind − X_direct| / max |X_direct|.
  struct HaskindCheck {
    double omega, max_relative_difference;
  };
  /// Per problem: ω (0 and inf for the limits), the condition number κ₁ of its system and whether
  /// bemgen reported it ill-conditioned (bemgen/conditioning.hpp).
  struct Conditioning {
    double omega, condition;
    bool ill_conditioned;
  };
  struct Mesh {
    std::string file, symmetry;
    int panels = 0, stored_panels = 0;
  };
  struct SolverSettings {
    std::string formulation, green_function, irregular_frequencies, symmetry_solved;
  };

  // What a reader of the database needs (read back by read_sidecar).
  double ulen = 1.0, density = 1025.0, gravity = 9.80665;
  double depth = std::numeric_limits<double>::infinity();  ///< m; written "inf" in deep water
  std::vector<Mode> modes;                                 ///< WAMIT indices 1..n; read back: name and type
  std::vector<Component> components;                       ///< may be absent
  Eigen::VectorXd static_buoyancy;                         ///< one per mode, or empty when absent

  // The record of the run (written only).
  std::string version;
  Eigen::Vector3d reference_point = Eigen::Vector3d::Zero();
  Eigen::MatrixXd hydrostatics;         ///< what the .hst holds: exact for joint modes
  Eigen::MatrixXd hydrostatics_newman;  ///< Newman's formula for every mode
  std::vector<HaskindCheck> haskind_vs_direct;
  std::vector<Conditioning> condition_numbers;
  Mesh mesh;
  SolverSettings solver;

  /// "file:line: key" of ulen, density and gravity as read, for the messages of a reader that
  /// checks them against its own (empty when not read from a file).
  struct {
    std::string ulen, density, gravity;
  } where;
};

void write_sidecar(std::ostream& out, const Sidecar& sidecar);

/// Reads the keys of the first group above (ulen > 0, density, gravity and modes required; depth
/// defaults to inf; a mode's type 'translation' or 'rotation'; static_buoyancy one number per mode).
/// Other keys are the run's record and are not read. Errors name file, line and key
/// (meshes::InputError; a missing file is a meshes::IoError).
Sidecar read_sidecar(const std::filesystem::path& path);

}  // namespace bemgen::format
