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
// no rigid-body kinematics (zero columns in every J_b), so M = [tree 0; 0 M_f]. The superstructure
// (the turbine: its flexible tower, nacelle yaw, shaft and drivetrain) is a chain of frames carried
// by the platform (frame_chain.hpp), its bodies in the same sums, its DOFs last: it has no
// hydrodynamics. SI units.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "meshes/substructure.hpp"
#include "shapefn/kinematics.hpp"
#include "tdsim/model_config.hpp"
#include "tdsim/structure/frame_chain.hpp"

namespace tdsim {

using shapefn::rigid_dof_names;

/// A frame of the superstructure the platform carries (the turbine's tower stations, tower top,
/// nacelle, shaft): its parent's moved by a local motion linear in the superstructure's DOFs
/// (frame_chain.hpp's LocalMotion). Everything at rest is in platform axes, where every carried
/// frame's axes are the platform's, so an axis or a mode's direction is a vector there.
struct CarriedFrame {
  std::string name;
  int parent = -1;                                       ///< an earlier frame, or −1: the platform
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();      ///< from the parent's origin (the platform's axes' origin), m
  Eigen::Matrix<double, 3, Eigen::Dynamic> translation;  ///< 3 × the superstructure's DOFs, m per unit
  Eigen::Matrix<double, 3, Eigen::Dynamic> rotation;     ///< rotation vector, rad per unit
  Eigen::Vector3d shortening_axis = Eigen::Vector3d::Zero();
  Eigen::MatrixXd shortening;  ///< empty, or DOFs × DOFs: ½ qᵀ S q along the axis (an elastic member's foreshortening)
  /// −1, or the prescribed input (Superstructure::prescribed) that turns the frame further about
  /// `prescribed_axis` (unit, platform axes at rest) by its value in rad: a blade's pitch.
  int prescribed = -1;
  Eigen::Vector3d prescribed_axis = Eigen::Vector3d::Zero();
};

/// A rigid body (a point mass when its inertia is zero) moving with a carried frame.
struct CarriedBody {
  std::string name;
  int frame = 0;
  meshes::MassProperties mass;  ///< cog in platform axes at rest; inertia about it, platform axes
};

/// The most DOFs one flexible member moves with (its sums use fixed-size storage).
inline constexpr int kMaxMemberDofs = 8;

/// A flexible member's distributed mass (the tower; ElastoDyn's floating frame of reference): point
/// masses that move with its base frame and by their own deflection, linear in a block of the
/// superstructure's DOFs with a quadratic shortening along one axis. Its inertia terms are summed
/// into the invariants of the member (mass, first and second moments, their couplings with the
/// deflection) once per evaluation, not through a frame per point.
struct FlexibleMember {
  std::string name;
  int frame = 0;                      ///< the base frame
  Eigen::Index first_dof = 0;         ///< the block (at most kMaxMemberDofs), among the superstructure's DOFs
  std::vector<double> masses;         ///< kg, per point
  std::vector<Eigen::Vector3d> rest;  ///< m, from the base frame's origin, platform axes at rest
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> deflection;  ///< per point, 3 × the block, m per unit
  Eigen::Vector3d shortening_axis = Eigen::Vector3d::UnitZ();
  std::vector<Eigen::MatrixXd> shortening;  ///< per point, the block × the block: ½ qᵀ S q along the axis
};

/// What the platform carries beyond the substructure (no hydrodynamics): its DOFs, after the
/// substructure's, with their own springs and dampers, its frames, its bodies and its flexible
/// members.
struct Superstructure {
  std::vector<std::string> dofs;
  /// Angles the frames turn by that are inputs, not DOFs (the blades' pitch: the controller's, held
  /// during a step, their rates not in the motion), rad. Every function of the structure takes their
  /// values; an empty vector holds them at 0.
  std::vector<std::string> prescribed;
  std::vector<bool> rotation;          ///< per DOF: an angle (rad) or a length (m)
  Eigen::MatrixXd stiffness, damping;  ///< DOFs × DOFs (N/m, N m/rad; N s/m, N m s/rad), or empty
  std::vector<CarriedFrame> frames;
  std::vector<CarriedBody> bodies;
  std::vector<FlexibleMember> members;
  /// The index of the frame named `name`, or −1.
  int frame_index(const std::string& name) const;
};

/// The carried frames' motions at one evaluation: Structure::dynamics fills it when given (keeping
/// its storage from call to call), and the components read it through their Context.
struct CarriedFrames {
  FrameMotion root;                 ///< the platform's axes' origin
  std::vector<FrameMotion> frames;  ///< per carried frame
};

class Structure {
 public:
  /// InputError unless every WEC and the platform's body have mass (shapefn::require_body_masses)
  /// and every DOF name is unique. `gravity` (m/s²) is the environment's (default: the water's).
  Structure(const meshes::Substructure& substructure, const std::vector<Attachment>& attachments,
            const FlexibleModes& flexible = {}, std::optional<double> gravity = {}, const Superstructure& carried = {});
  double gravity() const { return gravity_; }

  int dof_count() const { return n_; }
  /// surge … yaw, the joints' modes (shapefn's names), the flexible modes, the superstructure's DOFs.
  const std::vector<std::string>& dof_names() const { return dof_names_; }
  bool dof_is_rotation(int dof) const;
  /// Index of a DOF by name, or −1 when there is none.
  int find_dof(const std::string& name) const;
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
  /// The DOFs the hydrodynamic database covers: the rigid, joint and flexible ones; the
  /// superstructure's follow.
  int hydro_dof_count() const { return hydro_dofs_; }
  const Superstructure& superstructure() const { return carried_; }
  int prescribed_count() const { return static_cast<int>(carried_.prescribed.size()); }
  /// The motion of the carried frame `frame` at (q, v) and the prescribed inputs `u` (rad, empty: 0):
  /// pose, Jacobian and J̇ q̇ of its origin.
  FrameMotion carried_motion(int frame, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                             const Eigen::VectorXd& u = {}) const;
  /// Gravity's and the inertia's wrench on the carried bodies and members — or on member `member`
  /// alone — at (q, q̇, q̈) and the prescribed inputs u: Σ m (g − a) (N) and its moment about `point`
  /// with the bodies' −(I α + ω × I ω) (N m), world axes: what they load a cut inboard of them with.
  Eigen::Matrix<double, 6, 1> carried_weight_and_inertia(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                                         const Eigen::VectorXd& acceleration, const Eigen::VectorXd& u,
                                                         const Eigen::Vector3d& point, int member = -1) const;
  /// Where the point at `rest` (platform axes) of the carried frame `frame` is at q.
  Eigen::Vector3d carried_position(int frame, const Eigen::VectorXd& q, const Eigen::Vector3d& rest,
                                   const Eigen::VectorXd& u = {}) const;
  const std::vector<shapefn::GeneralizedMode>& modes() const { return modes_; }
  const meshes::Substructure& substructure() const { return substructure_; }

  /// Position of the point x (at rest) of `component` at q, and its 6×n Jacobian.
  Eigen::Vector3d position(int component, const Eigen::VectorXd& q, const Eigen::Vector3d& x) const;
  Jacobian jacobian(int component, const Eigen::VectorXd& q, const Eigen::Vector3d& x) const;
  /// J̇ q̇ of that point (closed form): its acceleration and the body's angular acceleration at q̈ = 0.
  Eigen::Matrix<double, 6, 1> bias_acceleration(int component, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                                const Eigen::Vector3d& x) const;

  /// M(q), and the generalized force of gravity and of the velocity-dependent inertia terms, at the
  /// prescribed inputs `u` (rad; empty: 0).
  void dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& velocity, Eigen::MatrixXd& mass,
                Eigen::VectorXd& force) const;
  /// The same with the caller's Jacobian buffer (no allocation once it is sized).
  /// With `frames`, the carried frames' motions are left there (and their storage reused).
  void dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& velocity, Eigen::MatrixXd& mass,
                Eigen::VectorXd& force, Jacobian& buffer, const Eigen::VectorXd& u = {},
                CarriedFrames* frames = nullptr) const;
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q, const Eigen::VectorXd& u = {}) const;
  /// Gravity's generalized force and its linearisation −∂Q/∂q at q (N, N m; N/m, N m/rad).
  Eigen::VectorXd gravity_force(const Eigen::VectorXd& q, const Eigen::VectorXd& u = {}) const;
  Eigen::MatrixXd gravity_stiffness(const Eigen::VectorXd& q, const Eigen::VectorXd& u = {}) const;
  double kinetic_energy(const Eigen::VectorXd& q, const Eigen::VectorXd& velocity, const Eigen::VectorXd& u = {}) const;
  /// The flexible modes' and the superstructure's stiffness and damping on all DOFs (zero outside
  /// their blocks).
  Eigen::MatrixXd modal_stiffness() const;
  Eigen::MatrixXd modal_damping() const;
  double potential_energy(const Eigen::VectorXd& q, const Eigen::VectorXd& u = {})
      const;  ///< of gravity and the modal and superstructure springs, J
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
  /// A rigid-body form (6 × 6, on the velocity and angular velocity of a frame's origin) and the
  /// wrench of gravity and the velocity terms there, world axes: what the bodies and members that
  /// move rigidly with one frame sum before one projection through its Jacobian.
  struct RigidForm {
    Eigen::Matrix<double, 6, 6> mass = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();
    bool used = false;
    /// Adds a form and wrench about a point `offset` (world axes) from the frame's origin.
    void add(const Eigen::Vector3d& offset, const Eigen::Matrix<double, 6, 6>& form,
             const Eigen::Matrix<double, 6, 1>& at_point);
  };

 public:
  struct MemberSums;  ///< a flexible member's sums over its points (structure.cpp)
  /// A flexible member's point sums as constant tensors, made once: its evaluation's sums are
  /// polynomials in the block's q (degree ≤ 4) and q̇ (≤ 2) with these coefficients, so their cost does
  /// not grow with the points. Per point: mass m, rest r₀, deflection B (3 × k, columns B_j) and
  /// shortening S (k × k, symmetric); r = r₀ + B q + ½ (qᵀ S q) e along the shortening axis e.
  struct MemberMoments {
    Eigen::Index k = 0;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< e
    double mass = 0.0;                                ///< Σ m
    Eigen::Vector3d r = Eigen::Vector3d::Zero();      ///< Σ m r₀
    Eigen::Matrix<double, 3, Eigen::Dynamic> b;       ///< Σ m B
    Eigen::MatrixXd s;                                ///< Σ m S
    Eigen::Matrix3d rr = Eigen::Matrix3d::Zero();     ///< Σ m r₀ r₀ᵀ
    std::vector<Eigen::Matrix3d> rb;                  ///< [j]: Σ m r₀ B_jᵀ
    std::vector<Eigen::Matrix3d> bb;                  ///< [i k + j]: Σ m B_i B_jᵀ
    Eigen::MatrixXd btb;                              ///< Σ m B_i · B_j
    Eigen::Matrix<double, 3, Eigen::Dynamic> sr;      ///< column i k + j: Σ m S_ij r₀
    Eigen::Matrix<double, 3, Eigen::Dynamic> sb;      ///< column (i k + j) k + l: Σ m S_ij B_l
    std::vector<double> ss;                           ///< [((i k + j) k + l) k + n]: Σ m S_ij S_ln
    explicit MemberMoments(const FlexibleMember& member);
  };

 private:
  using MemberWrench = Eigen::Matrix<double, 6, 1>;
  /// A flexible member's sums at (q, v) (with `gravity_only`, gravity's alone); its block's force
  /// goes into `force`, and the wrench on its base's origin (world axes) is returned.
  MemberWrench member_sums(std::size_t member, const FrameMotion& base, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& v, bool gravity_only, Eigen::VectorXd& force, MemberSums& sums) const;
  /// A flexible member's generalized mass (into `mass`) and the force of gravity and its velocity
  /// terms (into `force`): its base's rigid-body form and wrench into `form`, the sum of `anchor`,
  /// the frame its base moves rigidly with.
  void add_member(std::size_t member, const FrameMotion& base, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                  const FrameMotion& anchor, RigidForm& form, Eigen::MatrixXd& mass, Eigen::VectorXd& force) const;
  /// Every carried frame's motion at (q, v, u) and the platform's root frame into `out`.
  void carried_motions(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& u,
                       CarriedFrames& out) const;
  /// The prescribed rotation vector of carried frame `frame` at the inputs `u`.
  Eigen::Vector3d prescribed_rotation(std::size_t frame, const Eigen::VectorXd& u) const;
  FrameMotion platform_frame(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  void platform_frame(const Eigen::VectorXd& q, const Eigen::VectorXd& v, FrameMotion& root) const;
  meshes::Substructure substructure_;
  std::vector<shapefn::GeneralizedMode> modes_;
  std::vector<Body> bodies_;
  FlexibleModes flexible_;
  double gravity_;
  Superstructure carried_;
  std::vector<LocalMotion> carried_motions_;      ///< per carried frame, on the superstructure's DOFs
  std::vector<Eigen::Vector3d> carried_origins_;  ///< per carried frame, at rest, platform axes
  /// Per carried frame, the frame it moves rigidly with (itself when it has a motion of its own on
  /// the DOFs; −1: the platform), whose Jacobian its bodies and members are projected through.
  std::vector<int> carried_anchors_;
  std::vector<MemberMoments> member_moments_;       ///< per carried member
  std::vector<std::vector<JointAxis>> joint_axes_;  ///< per component
  std::vector<Eigen::Vector3d> joint_points_;       ///< per component, platform axes at rest
  std::vector<std::string> dof_names_;
  int n_ = 0, hydro_dofs_ = 0;
};

using shapefn::rotation_matrix;

}  // namespace tdsim
