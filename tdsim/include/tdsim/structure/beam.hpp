// The bending modes of the turbine's flexible members (tdsim/src/structure/README.md, "Beams"): a
// cantilever bending in one plane — the tower fore-aft or side-side, a blade flapwise or edgewise —
// with distributed mass and bending stiffness, a rigid body beyond its tip (the nacelle and rotor on
// the tower) and the axial load of gravity or of the rotor's centrifugal field. Two routes to its
// modes: a finite-element eigen-solution (Euler–Bernoulli, Hermite cubics, the properties linear
// between stations), and assumed modes on given shapes — ElastoDyn's polynomials φ(ξ) = Σ c_k ξ^k,
// k ≥ 2, ξ = x/L, φ(1) = Σ c_k = 1, or the finite-element modes themselves — with the generalized
// mass and stiffness integrated from the same properties.
// x runs from the root (clamped) to the tip. SI units: m, kg, N m², N; frequencies in rad/s.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace tdsim {

/// One station of a beam's distributed properties.
struct BeamStation {
  double fraction = 0.0;         ///< of the flexible length, 0 at the root, 1 at the tip
  double mass_per_length = 0.0;  ///< kg/m
  double stiffness = 0.0;        ///< EI in the bending plane, N m²
};

/// A rigid body carried by the tip: its cog `offset` beyond the tip along the beam's axis.
struct TipBody {
  double mass = 0.0;     ///< kg
  double offset = 0.0;   ///< m
  double inertia = 0.0;  ///< kg m², about its cog, for rotation in the bending plane
};

struct Beam {
  std::string name;     ///< for messages: the file and key it came from
  double length = 0.0;  ///< flexible length, m
  std::vector<BeamStation> stations;
  TipBody tip;
  /// Acceleration of a field along the axis from the tip towards the root, m/s² (gravity on a
  /// tower: g): it compresses the beam and softens it.
  double axial_gravity = 0.0;
  /// The beam spinning at `rotor_speed` (rad/s) about an axis normal to it, `root_radius` (m) before
  /// its root (a blade on its hub): the centrifugal tension stiffens it.
  double rotor_speed = 0.0, root_radius = 0.0;
  /// Bending in the plane of rotation (edgewise): the centrifugal field's lateral part, Ω² μ w,
  /// softens it as well.
  bool in_plane_of_rotation = false;

  /// InputError naming `name` unless the length is positive and the stations run from 0 to 1,
  /// increasing, with positive mass and stiffness.
  void validate() const;
  double mass_per_length(double x) const;  ///< linear between stations, kg/m
  double stiffness(double x) const;        ///< N m²
  /// The axial tension at x (N, negative in compression) of the field on the beam beyond x and on
  /// the tip body.
  double axial_force(double x) const;
  /// The tip body's axial pull (N): a lateral slope θ at the tip moves its cog by offset θ²/2 along
  /// the axis against it.
  double tip_axial_force() const;
};

/// The finite-element modes: frequencies ascending, shapes at the nodes normalised to a tip
/// deflection of 1.
struct BeamModes {
  Eigen::VectorXd x;            ///< node positions from the root, m
  Eigen::VectorXd frequencies;  ///< rad/s
  Eigen::MatrixXd deflection;   ///< node × mode, −
  Eigen::MatrixXd slope;        ///< node × mode, 1/m
};

/// The lowest `count` modes on at least `elements` elements (every station a node). InputError if the
/// axial load buckles the beam.
BeamModes beam_modes(const Beam& beam, int count, int elements = 100);
/// The finite-element tip deflection (m) under a lateral force (N) at the tip and a uniform lateral
/// load (N/m) along the beam, the axial load included.
double beam_tip_deflection(const Beam& beam, double force, double load_per_length = 0.0, int elements = 100);

/// A mode shape φ(ξ), ξ = x/L, φ(1) = 1, with its ξ-derivatives: ElastoDyn's polynomial
/// Σ_k c_k ξ^k (k = 2 … 1 + count, the file's coefficients of x² … x⁶), or a finite-element mode
/// (the Hermite cubics between its nodes).
class ModeShape {
 public:
  static ModeShape polynomial(std::vector<double> coefficients);
  /// Mode `mode` of `modes` on a beam of `length` (m).
  static ModeShape finite_element(const BeamModes& modes, int mode, double length);
  double value(double xi) const;
  double slope(double xi) const;      ///< dφ/dξ
  double curvature(double xi) const;  ///< d²φ/dξ²
  /// Where the shape is only piecewise smooth (its nodes; none for a polynomial), in ξ.
  const std::vector<double>& breakpoints() const { return nodes_; }
  const std::vector<double>& coefficients() const { return coefficients_; }

 private:
  std::vector<double> coefficients_;
  std::vector<double> nodes_, values_, slopes_;  ///< ξ, φ, dφ/dξ at the nodes
};

/// The assumed-modes model of `beam` on `shapes`: w(x, t) = Σ_i φ_i(x/L) q_i(t).
struct AssumedModes {
  Eigen::MatrixXd mass;         ///< ∫ μ φ_i φ_j dx + the tip body's, kg
  Eigen::MatrixXd stiffness;    ///< ∫ EI φ_i'' φ_j'' dx, the axial load's and the tip body's, N/m
  Eigen::VectorXd frequencies;  ///< of mass and stiffness, rad/s ascending
  /// The tip deflection (m) under a lateral force (N) at the tip and a uniform load (N/m).
  double tip_deflection(double force, double load_per_length = 0.0) const;
  Eigen::VectorXd tip_values;  ///< φ_i(1)
  Eigen::VectorXd integrals;   ///< ∫ φ_i dx, m
};
AssumedModes assumed_modes(const Beam& beam, const std::vector<ModeShape>& shapes);

}  // namespace tdsim
