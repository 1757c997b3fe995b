// The radiation–diffraction solver: a source distribution of constant strength on every flat panel,
// collocation at the panel centroids (bemgen/README.md, *Panel method*). Time dependence e^{iωt}; SI units.
//
// Potential of a unit-velocity motion of mode j: φ_j(x) = Σ_p σ_p ∫_{S_p} G(x, ξ) dS, with the body
// condition ∂φ_j/∂n = U_j·n (n out of the body, into the water). Then, per unit amplitude,
//   A_ij − i B_ij/ω = −ρ ∬ φ_j (U_i·n) dS,           (radiation: added mass, damping)
//   X_i = iωρ ∬ (φ_I + φ_S) (U_i·n) dS,                (exciting force, unit wave amplitude)
// with the incident wave φ_I = (ig/ω) e^{Kz} e^{−iK(x cos β + y sin β)} (elevation e^{i(ωt − K x·β)});
// in water of depth h, φ_I = (ig/ω) cosh k₀(z+h)/cosh k₀h e^{−ik₀(x cos β + y sin β)}, k₀ tanh k₀h = K,
// and G is the finite-depth function (finite_depth_green.hpp; ω = 0 is then refused).
// With an interior lid (lid.hpp) the lid panels carry sources too, with ∂φ/∂z = 0 (from below),
// collocated like the body's, at every finite frequency (ω = 0 and ∞ have no irregular
// frequencies and are solved without it); the forces integrate over the body panels only.
#pragma once

#include <Eigen/Core>
#include <array>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "bemgen/green_function.hpp"
#include "bemgen/panel_integrals.hpp"
#include "meshes/mesh.hpp"
#include "meshes/substructure.hpp"

namespace bemgen {

/// One mode of motion: a translation along `axis` or a rotation about `axis` through `point`,
/// of one component (`component` ≥ 0) or of the whole body (`component` < 0).
struct Mode {
  std::string name;
  bool translation = true;
  int component = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  bool rigid = false;  ///< one of the 6 rigid modes of a body (rigid_modes), not a generalized mode
  Eigen::Vector3d displacement(int panel_component, const Eigen::Vector3d& x) const;
};

/// The 6 rigid modes of the whole body about `reference` (surge sway heave roll pitch yaw).
std::vector<Mode> rigid_modes(const Eigen::Vector3d& reference, int component = -1, const std::string& prefix = "");

/// The body as the solver sees it: the stored panels (half or quarter when the mesh has symmetry
/// planes that every mode respects), and every mode's normal velocity U·n at their centroids.
struct BemBody {
  meshes::SymmetryPlanes symmetry;  ///< planes the stored panels are reduced by
  /// Per mode, +1 (symmetric) or −1 (antisymmetric) about the xz- and yz-planes in use.
  std::vector<std::array<int, 2>> mode_signs;
  std::vector<FlatPanel> panels;
  std::vector<Eigen::Vector3d> centroids, normals;
  Eigen::VectorXd areas;
  std::vector<int> components;   ///< component of every panel
  Eigen::MatrixXd mode_normals;  ///< panels × modes
  std::vector<Mode> modes;
  /// The interior lid on z = 0 (stored part, like the panels), empty without one.
  std::vector<FlatPanel> lid_panels;
  std::vector<Eigen::Vector3d> lid_centroids;
  Eigen::VectorXd lid_areas;
};
/// From a mesh as stored: keeps each symmetry plane that every mode respects (symmetric or
/// antisymmetric about it) and expands the mesh about the others. With `interior_lid`, also the
/// lid inside every waterline (interior_lid in lid.hpp).
BemBody make_body(const meshes::PanelMesh& mesh, const std::vector<Mode>& modes, bool interior_lid = false);

/// ω = 0 and ω = ∞ are limits (free surface φ_z = 0, resp. φ = 0; in finite depth ω = 0 without the
/// Green function's divergent constant, as WAMIT); otherwise a finite frequency.
struct Problem {
  enum class Kind { Finite, Zero, Infinite };
  Kind kind = Kind::Finite;
  double omega = 0.0;                ///< rad/s
  std::vector<double> headings_rad;  ///< wave headings (finite frequencies only)
};

struct FrequencyResult {
  Problem problem;
  Eigen::MatrixXd added_mass, damping;                 ///< modes × modes, SI
  Eigen::MatrixXcd excitation;                         ///< modes × headings, per unit wave amplitude
  Eigen::MatrixXcd froude_krylov, scattering;          ///< its two parts
  Eigen::MatrixXcd haskind;                            ///< the exciting force by the Haskind relation (a check)
  double assembly_seconds = 0.0, solve_seconds = 0.0;  ///< influence matrices; LU, back-substitution, forces
  /// 1/κ₁ of the worst-conditioned symmetry class's system (LAPACK's estimate from its LU): near 0 at
  /// an irregular frequency without the lid, where the results lose their digits.
  double reciprocal_condition = 1.0;
};

class Solver {
 public:
  Solver(BemBody body, meshes::Water water);
  FrequencyResult solve(const Problem& problem) const;
  const BemBody& body() const { return body_; }
  /// Bytes the dense matrices of one frequency take, with the Rankine part kept between frequencies.
  double memory_bytes() const;

 private:
  /// The Rankine part 1/r ± 1/r₁ of the influence of every symmetry image of every stored panel
  /// on every stored collocation point: real and independent of the frequency.
  struct RankineInfluence {
    std::vector<Eigen::MatrixXd> potential, normal_velocity;
  };
  /// Over the first `count` of all panels (body, then lid).
  RankineInfluence rankine_influence(double image_sign, std::size_t count) const;
  /// The one with + (every finite frequency and ω = 0), built by the first solve that needs it.
  const RankineInfluence& rankine_with_positive_image() const;

  // One frequency in named steps, on a Green function strategy `Water` (deep or finite depth,
  // solver.cpp): the influence matrices, the incident wave, then per symmetry class the LU, the
  // radiation and diffraction solutions and the forces on them.
  /// Per symmetry image, stored panels × stored collocation points (body, then lid at finite ω).
  struct Influence {
    std::vector<Eigen::MatrixXcd> potential, normal_velocity;
  };
  /// φ_I and ∂φ_I/∂n per symmetry image at the stored body centroids (body panels × headings).
  struct IncidentWave {
    std::vector<Eigen::MatrixXcd> potential, normal_velocity;
  };
  /// −ρ ∬ φ_j (U_i·n) dS (modes × modes) and the parts of the exciting force (modes × headings).
  struct Forces {
    Eigen::MatrixXcd radiation, scattering, froude_krylov, haskind;
    double reciprocal_condition = 1.0;  ///< the smallest of the symmetry classes' systems'
  };
  template <typename Water>
  FrequencyResult solve_in(const Problem& problem, const Water& water,
                           std::chrono::steady_clock::time_point started) const;
  template <typename Water>
  Influence assemble(const Problem& problem, const Water& water) const;
  template <typename Water>
  IncidentWave incident_wave(const Problem& problem, const Water& water) const;
  /// Consumes `influence` (the LU works in place).
  Forces solve_symmetry_classes(const Problem& problem, Influence& influence, const IncidentWave& incident) const;

  BemBody body_;
  meshes::Water water_;
  /// Body panels then lid panels: the sources of the extended system.
  std::vector<FlatPanel> panels_;
  std::vector<Eigen::Vector3d> centroids_, normals_;
  Eigen::VectorXd areas_;
  mutable std::mutex rankine_mutex_;
  mutable std::unique_ptr<const RankineInfluence> rankine_positive_;
};

}  // namespace bemgen
