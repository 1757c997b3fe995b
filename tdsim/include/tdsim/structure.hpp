// The structure: one tree of rigid bodies (tdsim/README.md *Structure*; paper eq. 17) — the platform as a free-floating
// base with large rotations, every WEC on its joint (hinge, slider, ball, free; shapefn's modes), and
// the components without a joint and the attachments fixed to the platform. Coordinates are shapefn's
// (`moved_point`): q = [translation of the platform reference point (m), its rotation vector (rad),
// the joint coordinates (m, rad)], so at q = 0 the mass matrix is shapefn's M_sub (plus the
// attachments) and the linearised gravity is its K_g.
// Newton–Euler for every body projected on the DOFs through its velocity Jacobian J_b(q):
//   M(q) q̈ = Q − Σ_b J_bᵀ [m_b J̇_b,v q̇ ; I_b J̇_b,ω q̇ + ω_b × I_b ω_b] + Q_gravity,  M = Σ J_bᵀ diag(m, I) J_b,
// which holds the gyroscopic and centripetal terms. Flexible modes (structure.flexible_modes: a hull's
// deformations, not joints) follow the joints as DOFs of their own: modal mass, stiffness and damping,
// no rigid-body kinematics (zero columns in every J_b), so M = [tree 0; 0 M_f]. The turbine's bodies
// on hinges of their own (the rotor on its shaft, the generator geared to it) are bodies of the same
// tree, carried by the platform, with their DOFs last: they have no hydrodynamics. SI units.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "meshes/substructure.hpp"
#include "shapefn/kinematics.hpp"
#include "tdsim/model_config.hpp"

namespace tdsim {

using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;  ///< rows: velocity of a point (3), angular velocity (3)

using shapefn::rigid_dof_names;

/// A rigid body carried by the platform on a hinge of its own: it turns by ratio × q[dof] about `axis`
/// through `point` (platform axes, at rest). Bodies may share a DOF (a rotor and the generator geared
/// to it, ratio the gearbox's).
struct HingedBody {
  std::string name;
  std::string dof;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< m
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit
  double ratio = 1.0;
  meshes::MassProperties mass;  ///< at q[dof] = 0; inertia about its cog, global axes
};

class Structure {
 public:
  /// InputError unless every WEC and the platform's body have mass (shapefn::require_body_masses)
  /// and every DOF name is unique. `gravity` (m/s²) is the environment's (default: the water's).
  Structure(const meshes::Substructure& substructure, const std::vector<Attachment>& attachments,
            const FlexibleModes& flexible = {}, std::optional<double> gravity = {},
            const std::vector<HingedBody>& hinged = {});
  double gravity() const { return gravity_; }

  int dof_count() const { return n_; }
  /// surge … yaw, the joints' modes (shapefn's names), the flexible modes, the hinged bodies' DOFs.
  const std::vector<std::string>& dof_names() const { return dof_names_; }
  bool dof_is_rotation(int dof) const;
  /// Index of a DOF by name; an unknown one is an InputError at `where`.
  int dof_index(const std::string& name, const std::string& where) const;
  /// The WECs: the components on joints of their own, in component order (WEC1, WEC2, …), with their DOFs.
  struct Wec {
    int component;
    std::string name;
    std::vector<int> dofs;
  };
  std::vector<Wec> wecs() const;
  /// The first flexible mode's DOF index (hydro_dof_count() when there are none).
  int first_flexible_dof() const { return hydro_dofs_ - static_cast<int>(flexible_.names.size()); }
  /// The DOFs the hydrodynamic database covers: the rigid, joint and flexible ones; the hinged
  /// bodies' follow.
  int hydro_dof_count() const { return hydro_dofs_; }
  /// The hinged bodies, in input order; body k is the component substructure().components.size() + k
  /// for position, jacobian and Loads::add_point_force.
  const std::vector<HingedBody>& hinged_bodies() const { return hinged_; }
  int hinged_component(int k) const { return static_cast<int>(substructure_.components.size()) + k; }
  const std::vector<shapefn::GeneralizedMode>& modes() const { return modes_; }
  const meshes::Substructure& substructure() const { return substructure_; }

  /// Position of the point x (at rest) of `component` at q, and its 6×n Jacobian.
  Eigen::Vector3d position(int component, const Eigen::VectorXd& q, const Eigen::Vector3d& x) const;
  Jacobian jacobian(int component, const Eigen::VectorXd& q, const Eigen::Vector3d& x) const;
  /// J̇ q̇ of that point (closed form): its acceleration and the body's angular acceleration at q̈ = 0.
  Eigen::Matrix<double, 6, 1> bias_acceleration(int component, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                                const Eigen::Vector3d& x) const;

  /// M(q), and the generalized force of gravity and of the velocity-dependent inertia terms.
  void dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& velocity, Eigen::MatrixXd& mass,
                Eigen::VectorXd& force) const;
  /// The same with the caller's Jacobian buffer (no allocation once it is sized).
  void dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& velocity, Eigen::MatrixXd& mass,
                Eigen::VectorXd& force, Jacobian& buffer) const;
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const;
  /// Gravity's generalized force and its linearisation −∂Q/∂q at q (N, N m; N/m, N m/rad).
  Eigen::VectorXd gravity_force(const Eigen::VectorXd& q) const;
  Eigen::MatrixXd gravity_stiffness(const Eigen::VectorXd& q) const;
  double kinetic_energy(const Eigen::VectorXd& q, const Eigen::VectorXd& velocity) const;
  /// The flexible modes' stiffness and damping on all DOFs (zero outside their block).
  Eigen::MatrixXd modal_stiffness() const;
  Eigen::MatrixXd modal_damping() const;
  double potential_energy(const Eigen::VectorXd& q) const;  ///< of gravity and the modal stiffness, J
  double total_mass() const;

 private:
  /// One axis of a body's joint: q[dof] × ratio along or about `axis` (platform axes).
  struct JointAxis {
    shapefn::ModeKind kind;
    Eigen::Vector3d axis;
    int dof;
    double ratio;
  };
  struct JointMotion {
    Eigen::Vector3d translation = Eigen::Vector3d::Zero(), rotation = Eigen::Vector3d::Zero();
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
  };
  JointMotion joint_motion(int component, const Eigen::VectorXd& q) const;
  struct PointMotion {
    Eigen::Matrix3d rotation;          ///< of the body, world axes
    Eigen::Matrix<double, 6, 1> bias;  ///< J̇ q̇ (zero unless asked for)
  };
  /// Writes the Jacobian into `j` (6 × n).
  PointMotion point_motion(int component, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::Vector3d& x,
                           bool with_bias, Jacobian& j) const;
  struct Body {
    std::string name;
    int component;  ///< the component whose motion it follows (0: platform)
    meshes::MassProperties mass;
  };
  meshes::Substructure substructure_;
  std::vector<shapefn::GeneralizedMode> modes_;
  std::vector<Body> bodies_;
  FlexibleModes flexible_;
  double gravity_;
  std::vector<HingedBody> hinged_;
  std::vector<std::vector<JointAxis>> joint_axes_;  ///< per component (the substructure's, then the hinged bodies)
  std::vector<Eigen::Vector3d> joint_points_;       ///< per component, platform axes at rest
  std::vector<std::string> dof_names_;
  int n_ = 0, hydro_dofs_ = 0;
};

using shapefn::rotation_matrix;
/// The left Jacobian J_l of a rotation vector: ω = J_l(φ) φ̇ in world axes.
Eigen::Matrix3d left_jacobian(const Eigen::Vector3d& rotation_vector);
/// D J_l(φ)[u], its derivative along u (so that ω̇ = J_l φ̈ + D J_l(φ)[φ̇] φ̇).
Eigen::Matrix3d left_jacobian_derivative(const Eigen::Vector3d& rotation_vector, const Eigen::Vector3d& u);

}  // namespace tdsim
