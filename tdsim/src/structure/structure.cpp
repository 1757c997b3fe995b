#include "tdsim/structure.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "meshes/error.hpp"

namespace tdsim {

int Superstructure::frame_index(const std::string& name) const {
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (frames[k].name == name) return static_cast<int>(k);
  }
  return -1;
}

namespace {

/// A local motion on the smallest block of DOFs that moves it (the dropped columns are zero): each
/// composition then costs what the frame's own DOFs do (the tower top's 4, the rotor's 2), not the
/// superstructure's 16.
void trim_to_moving_columns(LocalMotion& m) {
  Eigen::Index first = m.translation.cols(), last = -1;
  for (Eigen::Index c = 0; c < m.translation.cols(); ++c) {
    const bool moves = !m.translation.col(c).isZero(0.0) || !m.rotation.col(c).isZero(0.0) ||
                       (m.shortening.size() > 0 && !m.shortening.col(c).isZero(0.0));
    if (!moves) continue;
    first = std::min(first, c);
    last = c;
  }
  const Eigen::Index k = std::max<Eigen::Index>(last - first + 1, 0);
  if (k == 0) first = 0;
  m.first_dof += first;
  m.translation = m.translation.middleCols(first, k).eval();
  m.rotation = m.rotation.middleCols(first, k).eval();
  if (m.shortening.size() > 0) {
    if (k == 0) {
      m.shortening.resize(0, 0);
    } else {
      m.shortening = m.shortening.block(first, first, k, k).eval();
    }
  }
}

}  // namespace

Structure::Structure(const meshes::Substructure& substructure, const std::vector<Attachment>& attachments,
                     const FlexibleModes& flexible, std::optional<double> gravity, const Superstructure& carried)
    : substructure_(substructure),
      modes_(shapefn::joint_modes(substructure)),
      flexible_(flexible),
      gravity_(gravity.value_or(substructure.water.gravity)),
      carried_(carried) {
  hydro_dofs_ = 6 + static_cast<int>(modes_.size() + flexible.names.size());
  shapefn::require_body_masses(substructure);
  dof_names_.assign(rigid_dof_names.begin(), rigid_dof_names.end());
  for (const auto& m : modes_) dof_names_.push_back(m.name);
  for (const auto& name : flexible.names) {
    if (std::find(dof_names_.begin(), dof_names_.end(), name) != dof_names_.end()) {
      throw meshes::InputError(fmt::format("{}: the flexible mode '{}' has the name of a DOF of the substructure ({})",
                                           flexible.where, name, fmt::join(dof_names_, ", ")));
    }
    dof_names_.push_back(name);
  }
  for (const auto& name : carried.dofs) {
    if (std::find(dof_names_.begin(), dof_names_.end(), name) != dof_names_.end()) {
      throw meshes::InputError(fmt::format("the superstructure's DOF '{}' has the name of another DOF ({})", name,
                                           fmt::join(dof_names_, ", ")));
    }
    dof_names_.push_back(name);
  }
  n_ = static_cast<int>(dof_names_.size());
  const auto components = static_cast<int>(substructure.components.size());
  joint_axes_.resize(std::size_t(components));
  joint_points_.assign(joint_axes_.size(), Eigen::Vector3d::Zero());
  for (int k = static_cast<int>(modes_.size()) - 1; k >= 0; --k) {  // the joint point: its first mode's
    const auto& m = modes_[std::size_t(k)];
    joint_axes_[std::size_t(m.component)].insert(joint_axes_[std::size_t(m.component)].begin(),
                                                 {m.kind, m.axis, 6 + k, 1.0});
    joint_points_[std::size_t(m.component)] = m.point;
  }
  // The carried frames' motions on all DOFs: the superstructure's columns last.
  const auto nc = static_cast<Eigen::Index>(carried.dofs.size());
  const auto sized = [&](const auto& m, Eigen::Index rows) {
    return m.size() == 0 || (m.rows() == rows && m.cols() == nc);
  };
  if (carried.rotation.size() != carried.dofs.size() || !sized(carried.stiffness, nc) || !sized(carried.damping, nc)) {
    throw meshes::InputError("the superstructure's DOF kinds, stiffness and damping must cover its DOFs");
  }
  for (std::size_t k = 0; k < carried.frames.size(); ++k) {
    const auto& f = carried.frames[k];
    if (f.parent < -1 || f.parent >= static_cast<int>(k) || !sized(f.translation, 3) || !sized(f.rotation, 3) ||
        !(f.shortening.size() == 0 || (f.shortening.rows() == nc && f.shortening.cols() == nc)) || f.prescribed < -1 ||
        f.prescribed >= static_cast<int>(carried.prescribed.size())) {
      throw meshes::InputError(
          fmt::format("the carried frame '{}' needs an earlier parent, a motion on the superstructure's {} DOFs and "
                      "one of its {} prescribed inputs or none",
                      f.name, nc, carried.prescribed.size()));
    }
    LocalMotion m;  // on the superstructure's DOFs, the last nc
    m.offset = f.offset;
    m.first_dof = n_ - nc;
    m.translation = f.translation.size() > 0 ? f.translation : Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, nc);
    m.rotation = f.rotation.size() > 0 ? f.rotation : Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, nc);
    if (f.shortening.size() > 0) {
      m.shortening_axis = f.shortening_axis;
      m.shortening = f.shortening;
    }
    trim_to_moving_columns(m);
    const bool moves = m.translation.cols() > 0;
    carried_anchors_.push_back(moves          ? static_cast<int>(k)
                               : f.parent < 0 ? -1
                                              : carried_anchors_[std::size_t(f.parent)]);
    carried_motions_.push_back(std::move(m));
    carried_origins_.push_back((f.parent < 0 ? Eigen::Vector3d::Zero() : carried_origins_[std::size_t(f.parent)]) +
                               f.offset);
  }
  // The components without a joint and the attachments move with the platform: one rigid body with
  // it (fewer Jacobians per step); every WEC is a body of its own.
  Body platform{substructure.components.front().name, 0, {}};
  for (int c = 0; c < static_cast<int>(substructure.components.size()); ++c) {
    const auto& comp = substructure.components[c];
    // A massless part of the platform adds nothing (a fixed base's ground is one).
    if (!comp.mass || (!comp.joint && comp.mass->mass == 0.0)) continue;
    if (comp.joint) {
      bodies_.push_back({comp.name, c, *comp.mass});
    } else {
      platform.mass = meshes::combined(platform.mass, *comp.mass);
    }
  }
  for (const auto& a : attachments) platform.mass = meshes::combined(platform.mass, a.mass);
  bodies_.insert(bodies_.begin(), platform);
  for (const auto& b : carried.bodies) {
    if (b.frame < 0 || b.frame >= static_cast<int>(carried.frames.size()) || !(b.mass.mass >= 0.0)) {
      throw meshes::InputError(fmt::format("the carried body '{}' needs a frame and a mass of zero or more", b.name));
    }
  }
  for (const auto& m : carried.members) {
    const std::size_t points = m.masses.size();
    bool sized = m.frame >= 0 && m.frame < static_cast<int>(carried.frames.size()) && m.rest.size() == points &&
                 m.deflection.size() == points && m.shortening.size() == points;
    for (std::size_t k = 0; sized && k < points; ++k) {
      const auto block = m.deflection[k].cols();
      sized = m.masses[k] >= 0.0 && m.first_dof >= 0 && m.first_dof + block <= nc && block <= kMaxMemberDofs &&
              m.deflection[k].rows() == 3 && block == m.deflection.front().cols() && m.shortening[k].rows() == block &&
              m.shortening[k].cols() == block;
    }
    if (!sized) {
      throw meshes::InputError(fmt::format(
          "the flexible member '{}' needs a frame, and per point a mass of zero or more, a rest position, a deflection "
          "and a shortening on one block of at most {} of the superstructure's DOFs",
          m.name, kMaxMemberDofs));
    }
    member_moments_.emplace_back(m);
  }
}

bool Structure::dof_is_rotation(int dof) const {
  if (dof < 6) return dof >= 3;
  if (dof >= hydro_dofs_) return carried_.rotation[std::size_t(dof - hydro_dofs_)];
  if (dof >= first_flexible_dof()) return false;
  return modes_[static_cast<std::size_t>(dof - 6)].kind == shapefn::ModeKind::Rotation;
}

int Structure::find_dof(const std::string& name) const {
  const auto it = std::find(dof_names_.begin(), dof_names_.end(), name);
  return it == dof_names_.end() ? -1 : static_cast<int>(it - dof_names_.begin());
}

int Structure::dof_index(const std::string& name, const std::string& where) const {
  if (const int dof = find_dof(name); dof >= 0) return dof;
  throw meshes::InputError(
      fmt::format("{}: unknown DOF '{}' (expected one of: {})", where, name, fmt::join(dof_names_, ", ")));
}

std::vector<Structure::Wec> Structure::wecs() const {
  std::vector<Wec> out;
  for (int c = 1; c < static_cast<int>(substructure_.components.size()); ++c) {
    Wec w{c, substructure_.components[std::size_t(c)].name, {}};
    for (int k = 0; k < static_cast<int>(modes_.size()); ++k) {
      if (modes_[std::size_t(k)].component == c) w.dofs.push_back(6 + k);
    }
    if (!w.dofs.empty()) out.push_back(std::move(w));
  }
  return out;
}

Eigen::MatrixXd Structure::modal_stiffness() const {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n_, n_);
  const auto f = flexible_.stiffness.rows();
  k.block(first_flexible_dof(), first_flexible_dof(), f, f) = flexible_.stiffness;
  if (const auto c = carried_.stiffness.rows(); c > 0) k.block(hydro_dofs_, hydro_dofs_, c, c) = carried_.stiffness;
  return k;
}

Eigen::MatrixXd Structure::modal_damping() const {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n_, n_);
  const auto f = flexible_.damping.rows();
  d.block(first_flexible_dof(), first_flexible_dof(), f, f) = flexible_.damping;
  if (const auto c = carried_.damping.rows(); c > 0) d.block(hydro_dofs_, hydro_dofs_, c, c) = carried_.damping;
  return d;
}

FrameMotion Structure::platform_frame(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  FrameMotion root;
  platform_frame(q, v, root);
  return root;
}

void Structure::platform_frame(const Eigen::VectorXd& q, const Eigen::VectorXd& v, FrameMotion& root) const {
  // The platform's axes' origin (the point at rest at 0) as the root of the carried frames.
  const PointMotion pm = point_motion(0, q, v, Eigen::Vector3d::Zero(), true, root.jacobian);
  root.rotation = pm.rotation;
  root.origin = position(0, q, Eigen::Vector3d::Zero());
  root.bias = pm.bias;
  root.velocity.noalias() = root.jacobian * v;
}

Eigen::Vector3d Structure::prescribed_rotation(std::size_t frame, const Eigen::VectorXd& u) const {
  const CarriedFrame& f = carried_.frames[frame];
  if (f.prescribed < 0 || u.size() == 0) return Eigen::Vector3d::Zero();
  return u[f.prescribed] * f.prescribed_axis;
}

void Structure::carried_motions(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& u,
                                CarriedFrames& out) const {
  out.frames.resize(carried_motions_.size());
  if (out.frames.empty()) return;
  platform_frame(q, v, out.root);
  for (std::size_t k = 0; k < out.frames.size(); ++k) {
    const int parent = carried_.frames[k].parent;
    compose_into(parent < 0 ? out.root : out.frames[std::size_t(parent)], carried_motions_[k], q, v,
                 prescribed_rotation(k, u), out.frames[k]);
  }
}

FrameMotion Structure::carried_motion(int frame, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                      const Eigen::VectorXd& u) const {
  std::vector<int> chain;  // the frame and its ancestors, root last
  for (int f = frame; f >= 0; f = carried_.frames[std::size_t(f)].parent) chain.push_back(f);
  FrameMotion m = platform_frame(q, v);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    m = compose(m, carried_motions_[std::size_t(*it)], q, v, prescribed_rotation(std::size_t(*it), u));
  }
  return m;
}

Eigen::Vector3d Structure::carried_position(int frame, const Eigen::VectorXd& q, const Eigen::Vector3d& rest,
                                            const Eigen::VectorXd& u) const {
  const FrameMotion m = carried_motion(frame, q, Eigen::VectorXd::Zero(n_), u);
  return m.origin + m.rotation * (rest - carried_origins_[std::size_t(frame)]);
}

Structure::JointMotion Structure::joint_motion(int component, const Eigen::VectorXd& q) const {
  JointMotion m;
  for (const auto& a : joint_axes_[std::size_t(component)]) {
    (a.kind == shapefn::ModeKind::Translation ? m.translation : m.rotation) += a.ratio * q[a.dof] * a.axis;
  }
  m.point = joint_points_[std::size_t(component)];
  return m;
}

Eigen::Vector3d Structure::position(int component, const Eigen::VectorXd& q, const Eigen::Vector3d& x) const {
  // shapefn's moved_point: the joint moves the point in platform axes, then the platform moves it.
  const JointMotion jm = joint_motion(component, q);
  const Eigen::Vector3d r = substructure_.reference_point;
  const Eigen::Vector3d in_platform = jm.point + jm.translation + rotation_matrix(jm.rotation) * (x - jm.point);
  return r + q.head<3>() + rotation_matrix(q.segment<3>(3)) * (in_platform - r);
}

Structure::PointMotion Structure::point_motion(int component, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                               const Eigen::Vector3d& x, bool with_bias, Jacobian& j) const {
  // The joint moves the point (translation t, then the rotation vector θ about the joint point p, in
  // platform axes), then the platform moves everything — moved_point's order.
  const JointMotion jm = joint_motion(component, q);
  const Eigen::Vector3d r = substructure_.reference_point;
  const Eigen::Vector3d phi = q.segment<3>(3);
  const Eigen::Matrix3d rp = rotation_matrix(phi), rj = rotation_matrix(jm.rotation);
  const Eigen::Vector3d arm_joint = rj * (x - jm.point);                                  // platform axes
  const Eigen::Vector3d arm_platform = rp * (jm.point + jm.translation + arm_joint - r);  // world axes
  const Eigen::Matrix3d jl_platform = left_jacobian(phi);
  const Eigen::Matrix3d jl_joint = left_jacobian(jm.rotation);
  PointMotion m;
  m.rotation = rp * rj;
  j.setZero(6, n_);
  j.block<3, 3>(0, 0).setIdentity();
  j.block<3, 3>(0, 3) = -shapefn::cross_matrix(arm_platform) * jl_platform;
  j.block<3, 3>(3, 3) = jl_platform;
  Eigen::Vector3d joint_velocity = Eigen::Vector3d::Zero(), joint_rotation_rate = Eigen::Vector3d::Zero();
  for (const auto& a : joint_axes_[std::size_t(component)]) {
    if (a.kind == shapefn::ModeKind::Translation) {
      j.block<3, 1>(0, a.dof) += a.ratio * (rp * a.axis);
      joint_velocity += a.ratio * v[a.dof] * a.axis;
    } else {
      const Eigen::Vector3d w = a.ratio * (jl_joint * a.axis);
      j.block<3, 1>(0, a.dof) += rp * w.cross(arm_joint);
      j.block<3, 1>(3, a.dof) += rp * w;
      joint_rotation_rate += a.ratio * v[a.dof] * a.axis;
    }
  }
  m.bias.setZero();
  if (!with_bias) return m;
  // J̇ q̇ in closed form: the acceleration of the point and of the body's rotation at q̈ = 0. With ω_p
  // = J_l(φ) φ̇ (world) and ω_j = J_l(θ) θ̇ (platform axes), α = D J_l[φ̇] φ̇ is what is left of ω̇.
  const Eigen::Vector3d phi_rate = v.segment<3>(3);
  const Eigen::Vector3d omega_p = jl_platform * phi_rate;
  const Eigen::Vector3d alpha_p = left_jacobian_derivative(phi, phi_rate) * phi_rate;
  const Eigen::Vector3d omega_j = jl_joint * joint_rotation_rate;
  const Eigen::Vector3d alpha_j = left_jacobian_derivative(jm.rotation, joint_rotation_rate) * joint_rotation_rate;
  const Eigen::Vector3d arm_rate = rp * (joint_velocity + omega_j.cross(arm_joint));  // ȧ in world axes
  const Eigen::Vector3d arm_acceleration = rp * (alpha_j.cross(arm_joint) + omega_j.cross(omega_j.cross(arm_joint)));
  m.bias.head<3>() = alpha_p.cross(arm_platform) + omega_p.cross(omega_p.cross(arm_platform)) +
                     2.0 * omega_p.cross(arm_rate) + arm_acceleration;
  m.bias.tail<3>() = alpha_p + omega_p.cross(rp * omega_j) + rp * alpha_j;
  return m;
}

Jacobian Structure::jacobian(int component, const Eigen::VectorXd& q, const Eigen::Vector3d& x) const {
  Jacobian j;
  point_motion(component, q, Eigen::VectorXd::Zero(n_), x, false, j);
  return j;
}

Eigen::Matrix<double, 6, 1> Structure::bias_acceleration(int component, const Eigen::VectorXd& q,
                                                         const Eigen::VectorXd& v, const Eigen::Vector3d& x) const {
  Jacobian j;
  return point_motion(component, q, v, x, true, j).bias;
}

void Structure::dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::MatrixXd& mass,
                         Eigen::VectorXd& force) const {
  Jacobian buffer;
  dynamics(q, v, mass, force, buffer);
}

/// A flexible member's sums over its points in its base frame's axes (Structure::member_sums).
struct Structure::MemberSums {
  using Map = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxMemberDofs>;
  using Small = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxMemberDofs, 1>;
  double total = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero(), net_force = Eigen::Vector3d::Zero(),
                  net_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  ///< Σ m r rᵀ
  Map top, bottom;                                   ///< Σ m B̃, Σ m [r]× B̃
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMemberDofs, kMaxMemberDofs> block_mass;
  Small block_force;
};

Structure::MemberMoments::MemberMoments(const FlexibleMember& member)
    : k(member.deflection.front().cols()), axis(member.shortening_axis) {
  b.setZero(3, k);
  s.setZero(k, k);
  rb.assign(std::size_t(k), Eigen::Matrix3d::Zero());
  bb.assign(std::size_t(k * k), Eigen::Matrix3d::Zero());
  btb.setZero(k, k);
  sr.setZero(3, k * k);
  sb.setZero(3, k * k * k);
  ss.assign(std::size_t(k * k * k * k), 0.0);
  for (std::size_t p = 0; p < member.masses.size(); ++p) {
    const double m = member.masses[p];
    const Eigen::Vector3d& r0 = member.rest[p];
    const auto& bp = member.deflection[p];
    const auto& sp = member.shortening[p];
    mass += m;
    r += m * r0;
    b += m * bp;
    s += m * sp;
    rr += m * r0 * r0.transpose();
    btb.noalias() += m * bp.transpose() * bp;
    for (Eigen::Index i = 0; i < k; ++i) {
      rb[std::size_t(i)] += m * r0 * bp.col(i).transpose();
      for (Eigen::Index j = 0; j < k; ++j) {
        bb[std::size_t(i * k + j)] += m * bp.col(i) * bp.col(j).transpose();
        sr.col(i * k + j) += m * sp(i, j) * r0;
        for (Eigen::Index l = 0; l < k; ++l) {
          sb.col((i * k + j) * k + l) += m * sp(i, j) * bp.col(l);
          for (Eigen::Index n = 0; n < k; ++n)
            ss[std::size_t(((i * k + j) * k + l) * k + n)] += m * sp(i, j) * sp(l, n);
        }
      }
    }
  }
}

namespace {

/// The vector of a skew-symmetric matrix: vee([x]×) = x.
Eigen::Vector3d vee(const Eigen::Matrix3d& skew) { return {skew(2, 1), skew(0, 2), skew(1, 0)}; }

/// The sums of a member on a block of K DOFs from its moments (fixed for the common sizes: the small
/// loops unrolled). With a = a_o + α × r + ω × (ω × r) + 2 ω × B̃ q̇ + (q̇ᵀ S q̇) e (B̃ = B + e (S q)ᵀ),
/// each sum is expanded in q and q̇: Y_c = Σ m B̃_c rᵀ gives the bottom couplings (its skew part), the
/// Coriolis moment (X = Σ_c q̇_c Y_c) and the centripetal block force.
template <int K>
void sum_member(const Structure::MemberMoments& t, const Eigen::Ref<const Eigen::VectorXd>& qin,
                const Eigen::Ref<const Eigen::VectorXd>& vin, const Eigen::Vector3d& omega,
                const Eigen::Vector3d& alpha, const Eigen::Vector3d& a0, bool gravity_only,
                Structure::MemberSums& sums) {
  constexpr int Max = K == Eigen::Dynamic ? kMaxMemberDofs : K;
  using Vector = Eigen::Matrix<double, K, 1, 0, Max, 1>;
  using Square = Eigen::Matrix<double, K, K, 0, Max, Max>;
  using Columns = Eigen::Matrix<double, 3, K, 0, 3, Max>;
  const Eigen::Index k = K == Eigen::Dynamic ? t.k : K;
  const Vector q = qin;
  const Eigen::Vector3d& e = t.axis;
  const Vector sq = t.s * q;  // Σ m S q
  const Columns b = t.b;
  sums.total = t.mass;
  sums.first_moment = t.r + b * q + 0.5 * q.dot(sq) * e;
  const Columns top = b + e * sq.transpose();
  if (gravity_only) {
    sums.net_force = t.mass * a0;
    sums.net_moment = sums.first_moment.cross(a0);
    sums.block_force = top.transpose() * a0;
    return;
  }
  const Vector v = vin;
  // H[c d] = Σ m (S q)_c B_d, G_c = Σ m (S q)_c ρ (ρ = r₀ + B q), L = Σ m (S q)(S q)ᵀ.
  std::array<Eigen::Vector3d, Max * Max> h;
  std::array<Eigen::Vector3d, Max> g;
  Square l(k, k);
  for (Eigen::Index c = 0; c < k; ++c) {
    for (Eigen::Index d = 0; d < k; ++d) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (Eigen::Index j = 0; j < k; ++j) sum += q[j] * t.sb.col((c * k + j) * k + d);
      h[std::size_t(c * k + d)] = sum;
      double lcd = 0.0;
      for (Eigen::Index j = 0; j < k; ++j) {
        for (Eigen::Index n = 0; n < k; ++n) lcd += q[j] * q[n] * t.ss[std::size_t(((c * k + j) * k + d) * k + n)];
      }
      l(c, d) = lcd;
    }
    Eigen::Vector3d gc = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < k; ++i) gc += q[i] * t.sr.col(c * k + i) + q[i] * h[std::size_t(c * k + i)];
    g[std::size_t(c)] = gc;
  }
  const Vector lq = l * q;                      // Σ m (S q) s, s = qᵀ S q per point
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // Σ m s ρ
  for (Eigen::Index c = 0; c < k; ++c) p += q[c] * g[std::size_t(c)];
  const double s2 = q.dot(lq);  // Σ m s²
  Eigen::Matrix3d second = t.rr;
  for (Eigen::Index i = 0; i < k; ++i) {
    second += q[i] * (t.rb[std::size_t(i)] + t.rb[std::size_t(i)].transpose());
    for (Eigen::Index j = 0; j < k; ++j) second += q[i] * q[j] * t.bb[std::size_t(i * k + j)];
  }
  second += 0.5 * (p * e.transpose() + e * p.transpose()) + 0.25 * s2 * e * e.transpose();
  sums.second = second;
  sums.top = top;
  // Y_c = Σ m B̃_c rᵀ.
  std::array<Eigen::Matrix3d, Max> y;
  Eigen::Matrix3d x = Eigen::Matrix3d::Zero();  // Σ m (B̃ q̇) rᵀ
  Columns bottom(3, k);
  for (Eigen::Index c = 0; c < k; ++c) {
    Eigen::Matrix3d yc =
        t.rb[std::size_t(c)].transpose() + e * g[std::size_t(c)].transpose() + 0.5 * lq[c] * e * e.transpose();
    Eigen::Vector3d sb = Eigen::Vector3d::Zero();  // Σ m s B_c
    for (Eigen::Index j = 0; j < k; ++j) {
      yc += q[j] * t.bb[std::size_t(c * k + j)];
      sb += q[j] * h[std::size_t(j * k + c)];
    }
    yc += 0.5 * sb * e.transpose();
    y[std::size_t(c)] = yc;
    x += v[c] * yc;
    bottom.col(c) = vee(yc - yc.transpose());
  }
  sums.bottom = bottom;
  Square block_mass(k, k);
  const double ee = e.squaredNorm();
  for (Eigen::Index c = 0; c < k; ++c) {
    for (Eigen::Index d = 0; d < k; ++d) {
      block_mass(c, d) = t.btb(c, d) + e.dot(h[std::size_t(d * k + c)] + h[std::size_t(c * k + d)]) + ee * l(c, d);
    }
  }
  sums.block_mass = block_mass;
  // The rates' terms: Hv[j l] = Σ m (S q̇)_j B_l, V_j = Σ m (S q̇)_j ρ, Mvq = Σ m (S q̇)(S q)ᵀ.
  const Vector sv = t.s * v;
  const Eigen::Vector3d u = top * v;  // Σ m B̃ q̇
  std::array<Eigen::Vector3d, Max * Max> hv;
  Eigen::Vector3d wr = Eigen::Vector3d::Zero();  // Σ m (q̇ᵀ S q̇) ρ
  Square mvq(k, k);
  for (Eigen::Index j = 0; j < k; ++j) {
    Eigen::Vector3d vj = Eigen::Vector3d::Zero();
    for (Eigen::Index n = 0; n < k; ++n) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (Eigen::Index i = 0; i < k; ++i) sum += v[i] * t.sb.col((j * k + i) * k + n);
      hv[std::size_t(j * k + n)] = sum;
      vj += v[n] * t.sr.col(j * k + n) + q[n] * sum;
      double m = 0.0;
      for (Eigen::Index i = 0; i < k; ++i) {
        for (Eigen::Index o = 0; o < k; ++o) m += v[i] * q[o] * t.ss[std::size_t(((j * k + i) * k + n) * k + o)];
      }
      mvq(j, n) = m;
    }
    wr += v[j] * vj;
  }
  wr += 0.5 * v.dot(mvq * q) * e;  // + ½ Σ m (q̇ᵀ S q̇) s e
  const Eigen::Vector3d& f = sums.first_moment;
  sums.net_force = t.mass * a0 + alpha.cross(f) + omega.cross(omega.cross(f)) + 2.0 * omega.cross(u) + v.dot(sv) * e;
  const Eigen::Matrix3d inertia = second.trace() * Eigen::Matrix3d::Identity() - second;
  sums.net_moment = f.cross(a0) + inertia * alpha + omega.cross(inertia * omega) +
                    2.0 * (x.trace() * omega - x * omega) + wr.cross(e);
  const Vector wsq = mvq.transpose() * v;  // Σ m (q̇ᵀ S q̇) (S q)
  sums.block_force.resize(k);
  const double w2 = omega.squaredNorm();
  for (Eigen::Index c = 0; c < k; ++c) {
    const Eigen::Matrix3d& yc = y[std::size_t(c)];
    Eigen::Matrix3d skew = Eigen::Matrix3d::Zero();  // Σ_d q̇_d (Σ m B_c B_dᵀ − Σ m B_d B_cᵀ)
    Eigen::Vector3d hc = Eigen::Vector3d::Zero(), hd = Eigen::Vector3d::Zero(), wb = Eigen::Vector3d::Zero();
    for (Eigen::Index d = 0; d < k; ++d) {
      skew += v[d] * (t.bb[std::size_t(c * k + d)] - t.bb[std::size_t(d * k + c)]);
      hc += v[d] * h[std::size_t(c * k + d)];
      hd += v[d] * h[std::size_t(d * k + c)];
      wb += v[d] * hv[std::size_t(d * k + c)];
    }
    const Eigen::Vector3d coriolis = vee(skew) + hc.cross(e) + e.cross(hd);  // Σ m (B̃ q̇) × B̃_c
    sums.block_force[c] = top.col(c).dot(a0) + alpha.dot(bottom.col(c)) + omega.dot(yc * omega) - w2 * yc.trace() +
                          2.0 * omega.dot(coriolis) + e.dot(wb) + wsq[c];
  }
}

/// sum_member on the block's size (fixed sizes for 2–4 DOFs).
void sum_member(const Structure::MemberMoments& t, const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Vector3d& omega, const Eigen::Vector3d& alpha,
                const Eigen::Vector3d& a0, bool gravity_only, Structure::MemberSums& sums) {
  switch (t.k) {
    case 2:
      return sum_member<2>(t, q, v, omega, alpha, a0, gravity_only, sums);
    case 3:
      return sum_member<3>(t, q, v, omega, alpha, a0, gravity_only, sums);
    case 4:
      return sum_member<4>(t, q, v, omega, alpha, a0, gravity_only, sums);
    default:
      return sum_member<Eigen::Dynamic>(t, q, v, omega, alpha, a0, gravity_only, sums);
  }
}

}  // namespace

Eigen::Matrix<double, 6, 1> Structure::carried_weight_and_inertia(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                                                  const Eigen::VectorXd& acceleration,
                                                                  const Eigen::VectorXd& u,
                                                                  const Eigen::Vector3d& point, int member) const {
  CarriedFrames motions;
  carried_motions(q, v, u, motions);
  const auto& frames = motions.frames;
  Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
  const Eigen::Vector3d g(0.0, 0.0, -gravity_);
  if (member < 0) {
    for (const auto& b : carried_.bodies) {
      const FrameMotion& f = frames[std::size_t(b.frame)];
      const FrameMotion p = point_of(f, b.mass.cog - carried_origins_[std::size_t(b.frame)]);
      const Eigen::Vector3d force = b.mass.mass * (g - (p.jacobian.topRows<3>() * acceleration + p.bias.head<3>()));
      w.head<3>() += force;
      w.tail<3>() += (p.origin - point).cross(force);
      const Eigen::Matrix3d inertia = f.rotation * b.mass.inertia * f.rotation.transpose();
      const Eigen::Vector3d omega = p.velocity.tail<3>();
      const Eigen::Vector3d alpha = p.jacobian.bottomRows<3>() * acceleration + p.bias.tail<3>();
      w.tail<3>() -= inertia * alpha + omega.cross(inertia * omega);
    }
  }
  for (std::size_t index = 0; index < carried_.members.size(); ++index) {
    if (member >= 0 && static_cast<int>(index) != member) continue;
    // The member's sums with the base's whole acceleration (J q̈ + J̇ q̇) for its bias, and its own
    // block's q̈ through Σ m B̃ and Σ m r × B̃: Σ m a and Σ m r × a in the base's axes.
    const FlexibleMember& m = carried_.members[index];
    const FrameMotion& base = frames[std::size_t(m.frame)];
    const Eigen::Index k = m.deflection.front().cols(), first = hydro_dofs_ + m.first_dof;
    const Eigen::Matrix3d& r = base.rotation;
    const Eigen::Vector3d omega = r.transpose() * base.velocity.tail<3>();
    const Eigen::Vector3d alpha = r.transpose() * (base.jacobian.bottomRows<3>() * acceleration + base.bias.tail<3>());
    const Eigen::Vector3d origin = r.transpose() * (base.jacobian.topRows<3>() * acceleration + base.bias.head<3>());
    MemberSums sums;
    sum_member(member_moments_[index], q.segment(first, k), v.segment(first, k), omega, alpha, origin, false, sums);
    const auto ab = acceleration.segment(first, k);
    const Eigen::Vector3d inertial = r * (sums.net_force + sums.top * ab);
    const Eigen::Vector3d inertial_moment = r * (sums.net_moment + sums.bottom * ab);
    const Eigen::Vector3d first_moment = r * sums.first_moment;
    const Eigen::Vector3d force = sums.total * g - inertial;
    w.head<3>() += force;
    w.tail<3>() += first_moment.cross(g) - inertial_moment + (base.origin - point).cross(force);
  }
  return w;
}

namespace {

/// mass += Jᵀ F J for a symmetric 6 × 6 form F, on the columns of J that are not zero (the DOFs the
/// frame moves with: the rotor's 13 of the WindWEC's 23), each entry a 6-long dot product — for an
/// inner dimension of 6 a blocked product's packing costs more than the product.
void add_projected(const Jacobian& j, const Eigen::Matrix<double, 6, 6>& form, Eigen::MatrixXd& mass) {
  std::array<Eigen::Index, 64> active;
  std::size_t count = 0;
  for (Eigen::Index c = 0; c < j.cols(); ++c) {
    if (j.col(c).isZero(0.0)) continue;
    if (count == active.size()) {  // more DOFs than the small path holds: the whole product
      mass.noalias() += j.transpose() * (form * j);
      return;
    }
    active[count++] = c;
  }
  std::array<Eigen::Matrix<double, 6, 1>, 64> fj;
  for (std::size_t a = 0; a < count; ++a) fj[a].noalias() = form * j.col(active[a]);
  for (std::size_t a = 0; a < count; ++a) {
    for (std::size_t b = 0; b <= a; ++b) {
      const double value = j.col(active[a]).dot(fj[b]);
      mass(active[a], active[b]) += value;
      if (b != a) mass(active[b], active[a]) += value;
    }
  }
}

/// T = [I −[r]×; 0 I]: a point's velocity and angular velocity from those of a frame's origin `r`
/// away (world axes), both moving rigidly together.
Eigen::Matrix<double, 6, 6> rigid_shift(const Eigen::Vector3d& r) {
  Eigen::Matrix<double, 6, 6> t = Eigen::Matrix<double, 6, 6>::Identity();
  t.topRightCorner<3, 3>() = -shapefn::cross_matrix(r);
  return t;
}

}  // namespace

void Structure::RigidForm::add(const Eigen::Vector3d& offset, const Eigen::Matrix<double, 6, 6>& form,
                               const Eigen::Matrix<double, 6, 1>& at_point) {
  const Eigen::Matrix<double, 6, 6> t = rigid_shift(offset);
  mass.noalias() += t.transpose() * form * t;
  wrench.noalias() += t.transpose() * at_point;
  used = true;
}

Structure::MemberWrench Structure::member_sums(std::size_t index, const FrameMotion& base, const Eigen::VectorXd& q,
                                               const Eigen::VectorXd& v, bool gravity_only, Eigen::VectorXd& force,
                                               MemberSums& sums) const {
  const FlexibleMember& member = carried_.members[index];
  const MemberMoments& moments = member_moments_[index];
  // A point at ρ = R r(q) from the base's origin moves with J = J_v − [ρ]× J_ω + R B̃ on the block
  // (B̃ = B + e (S q)ᵀ) and accelerates at q̈ = 0 by a = a_o + α × ρ + ω × (ω × ρ) + 2 ω × R ṙ + R e
  // (q̇ᵀ S q̇). Σ m Jᵀ J and Σ m Jᵀ (a + g) are then the base's 6 × 6 rigid-body form with the
  // member's mass, first moment and inertia, its couplings with the block, and the block's own —
  // each summed in the base's axes (no rotation per point) and turned into world axes once.
  const Eigen::Index k = member.deflection.front().cols(), first = hydro_dofs_ + member.first_dof;
  const auto qb = q.segment(first, k), vb = v.segment(first, k);
  const Eigen::Matrix3d& rotation = base.rotation;
  const Eigen::Vector3d omega = rotation.transpose() * base.velocity.tail<3>(),
                        alpha = rotation.transpose() * base.bias.tail<3>();
  const Eigen::Vector3d origin_acceleration =
      rotation.transpose() * ((gravity_only ? Eigen::Vector3d::Zero() : Eigen::Vector3d(base.bias.head<3>())) +
                              Eigen::Vector3d(0.0, 0.0, gravity_));
  sum_member(moments, qb, vb, omega, alpha, origin_acceleration, gravity_only, sums);
  force.segment(first, k) -= sums.block_force;
  MemberWrench wrench;
  wrench << rotation * sums.net_force, rotation * sums.net_moment;
  return wrench;
}

void Structure::add_member(std::size_t index, const FrameMotion& base, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& v, const FrameMotion& anchor, RigidForm& form, Eigen::MatrixXd& mass,
                           Eigen::VectorXd& force) const {
  const FlexibleMember& member = carried_.members[index];
  const Eigen::Index k = member.deflection.front().cols(), first = hydro_dofs_ + member.first_dof;
  const Eigen::Matrix3d& rotation = base.rotation;
  MemberSums sums;
  const MemberWrench wrench = member_sums(index, base, q, v, false, force, sums);
  Eigen::Matrix<double, 6, 6> rigid;
  const Eigen::Matrix3d s = shapefn::cross_matrix(rotation * sums.first_moment);
  const Eigen::Matrix3d inertia =
      rotation * (sums.second.trace() * Eigen::Matrix3d::Identity() - sums.second) * rotation.transpose();
  rigid << sums.total * Eigen::Matrix3d::Identity(), -s, s, inertia;
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxMemberDofs> coupling(6, k);
  coupling.topRows<3>().noalias() = rotation * sums.top;
  coupling.bottomRows<3>().noalias() = rotation * sums.bottom;
  // The base moves rigidly with the anchor (its Jacobian is T times the anchor's): the form and
  // wrench go into the anchor's sum, the couplings through the anchor's Jacobian.
  const Eigen::Vector3d offset = base.origin - anchor.origin;
  form.add(offset, rigid, wrench);
  coupling = (rigid_shift(offset).transpose() * coupling).eval();
  // Jᵀ coupling (n × k) on the rows of the DOFs the anchor moves with.
  for (Eigen::Index i = 0; i < n_; ++i) {
    if (anchor.jacobian.col(i).isZero(0.0)) continue;
    for (Eigen::Index c = 0; c < k; ++c) {
      const double value = anchor.jacobian.col(i).dot(coupling.col(c));
      mass(i, first + c) += value;
      mass(first + c, i) += value;
    }
  }
  mass.block(first, first, k, k) += sums.block_mass;
}

void Structure::dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::MatrixXd& mass,
                         Eigen::VectorXd& force, Jacobian& j, const Eigen::VectorXd& u, CarriedFrames* given) const {
  mass.setZero(n_, n_);
  force.setZero(n_);
  const double g = gravity_;
  // One body's Newton–Euler terms: its cog's Jacobian, rotation and J̇ q̇.
  const auto add_body = [&](const meshes::MassProperties& body, const Eigen::Matrix3d& rotation, const Jacobian& jb,
                            const Eigen::Matrix<double, 6, 1>& bias) {
    Eigen::Matrix<double, 6, 1> inertial;  // what the body's momentum balance needs besides J q̈, gravity included
    inertial.head<3>() = body.mass * (bias.head<3>() + Eigen::Vector3d(0.0, 0.0, g));
    const Eigen::Matrix3d inertia = rotation * body.inertia * rotation.transpose();
    const Eigen::Vector3d omega = jb.bottomRows<3>() * v;
    inertial.tail<3>() = inertia * bias.tail<3>() + omega.cross(inertia * omega);
    force.noalias() -= jb.transpose() * inertial;
    Eigen::Matrix<double, 6, 6> form = Eigen::Matrix<double, 6, 6>::Zero();
    form.topLeftCorner<3, 3>().diagonal().setConstant(body.mass);
    form.bottomRightCorner<3, 3>() = inertia;
    add_projected(jb, form, mass);
  };
  for (const auto& b : bodies_) {
    const PointMotion pm = point_motion(b.component, q, v, b.mass.cog, true, j);
    add_body(b.mass, pm.rotation, j, pm.bias);
  }
  if (!carried_.frames.empty()) {
    // The carried bodies and members sum into the rigid-body forms of the frames they move rigidly
    // with (the platform's root, the nacelle, the rotor, …): one projection through a Jacobian each.
    CarriedFrames local;
    CarriedFrames& motions = given ? *given : local;
    carried_motions(q, v, u, motions);
    const auto& frames = motions.frames;
    const FrameMotion& root = motions.root;
    std::vector<RigidForm> forms(frames.size() + 1);  // [0]: the root, [k + 1]: frame k
    const auto anchor_of = [&](int frame) -> std::pair<const FrameMotion*, RigidForm*> {
      const int a = carried_anchors_[std::size_t(frame)];
      return {a < 0 ? &root : &frames[std::size_t(a)], &forms[std::size_t(a + 1)]};
    };
    for (const auto& b : carried_.bodies) {
      const FrameMotion& f = frames[std::size_t(b.frame)];
      const FrameMotion p = point_of(f, b.mass.cog - carried_origins_[std::size_t(b.frame)]);
      const Eigen::Matrix3d inertia = f.rotation * b.mass.inertia * f.rotation.transpose();
      const Eigen::Vector3d omega = p.velocity.tail<3>();
      Eigen::Matrix<double, 6, 6> form = Eigen::Matrix<double, 6, 6>::Zero();
      form.topLeftCorner<3, 3>().diagonal().setConstant(b.mass.mass);
      form.bottomRightCorner<3, 3>() = inertia;
      Eigen::Matrix<double, 6, 1> wrench;
      wrench << b.mass.mass * (p.bias.head<3>() + Eigen::Vector3d(0.0, 0.0, g)),
          inertia * p.bias.tail<3>() + omega.cross(inertia * omega);
      const auto [anchor, sum] = anchor_of(b.frame);
      sum->add(p.origin - anchor->origin, form, wrench);
    }
    for (std::size_t m = 0; m < carried_.members.size(); ++m) {
      const int frame = carried_.members[m].frame;
      const auto [anchor, sum] = anchor_of(frame);
      add_member(m, frames[std::size_t(frame)], q, v, *anchor, *sum, mass, force);
    }
    for (std::size_t k = 0; k < forms.size(); ++k) {
      if (!forms[k].used) continue;
      const Jacobian& jacobian = k == 0 ? root.jacobian : frames[k - 1].jacobian;
      add_projected(jacobian, forms[k].mass, mass);
      force.noalias() -= jacobian.transpose() * forms[k].wrench;
    }
  }
  if (const auto f = flexible_.mass.rows(); f > 0) {
    const int first = first_flexible_dof();
    mass.block(first, first, f, f) += flexible_.mass;
    force.segment(first, f).noalias() -= flexible_.stiffness * q.segment(first, f);
    force.segment(first, f).noalias() -= flexible_.damping * v.segment(first, f);
  }
  if (const auto c = carried_.stiffness.rows(); c > 0) {
    force.tail(c).noalias() -= carried_.stiffness * q.tail(c);
  }
  if (const auto c = carried_.damping.rows(); c > 0) {
    force.tail(c).noalias() -= carried_.damping * v.tail(c);
  }
}

Eigen::MatrixXd Structure::mass_matrix(const Eigen::VectorXd& q, const Eigen::VectorXd& u) const {
  Eigen::MatrixXd m;
  Eigen::VectorXd f;
  Jacobian buffer;
  dynamics(q, Eigen::VectorXd::Zero(n_), m, f, buffer, u);
  return m;
}

Eigen::VectorXd Structure::gravity_force(const Eigen::VectorXd& q, const Eigen::VectorXd& u) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n_);
  for (const auto& b : bodies_) {
    f -= b.mass.mass * gravity_ * jacobian(b.component, q, b.mass.cog).row(2).transpose();
  }
  if (carried_.frames.empty()) return f;
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(n_);
  CarriedFrames motions;
  carried_motions(q, rest, u, motions);
  const auto& frames = motions.frames;
  for (const auto& b : carried_.bodies) {
    const FrameMotion& frame = frames[std::size_t(b.frame)];
    const FrameMotion p = point_of(frame, b.mass.cog - carried_origins_[std::size_t(b.frame)]);
    f -= b.mass.mass * gravity_ * p.jacobian.row(2).transpose();
  }
  for (std::size_t m = 0; m < carried_.members.size(); ++m) {  // gravity alone, through the base's Jacobian
    const FrameMotion& base = frames[std::size_t(carried_.members[m].frame)];
    MemberSums sums;
    f.noalias() -= base.jacobian.transpose() * member_sums(m, base, q, rest, true, f, sums);
  }
  return f;
}

Eigen::MatrixXd Structure::gravity_stiffness(const Eigen::VectorXd& q, const Eigen::VectorXd& u) const {
  Eigen::MatrixXd k(n_, n_);
  const double h = 1e-6;
  for (int i = 0; i < n_; ++i) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(n_, i) * h;
    k.col(i) = -(gravity_force(q + e, u) - gravity_force(q - e, u)) / (2.0 * h);
  }
  return k;
}

double Structure::kinetic_energy(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& u) const {
  return 0.5 * v.dot(mass_matrix(q, u) * v);
}

double Structure::potential_energy(const Eigen::VectorXd& q, const Eigen::VectorXd& u) const {
  double e = 0.0;
  for (const auto& b : bodies_) e += b.mass.mass * gravity_ * position(b.component, q, b.mass.cog).z();
  const auto f = flexible_.stiffness.rows();
  const auto flexible = q.segment(first_flexible_dof(), f);
  e += 0.5 * flexible.dot(flexible_.stiffness * flexible);
  if (carried_.frames.empty()) return e;
  CarriedFrames motions;
  carried_motions(q, Eigen::VectorXd::Zero(n_), u, motions);
  const auto& frames = motions.frames;
  for (const auto& b : carried_.bodies) {
    const FrameMotion& frame = frames[std::size_t(b.frame)];
    e += b.mass.mass * gravity_ *
         (frame.origin + frame.rotation * (b.mass.cog - carried_origins_[std::size_t(b.frame)])).z();
  }
  for (const auto& m : carried_.members) {
    const FrameMotion& base = frames[std::size_t(m.frame)];
    const Eigen::Index k = m.deflection.front().cols();
    const auto qb = q.segment(hydro_dofs_ + m.first_dof, k);
    for (std::size_t p = 0; p < m.masses.size(); ++p) {
      const Eigen::Vector3d local =
          m.rest[p] + m.deflection[p] * qb + 0.5 * qb.dot(m.shortening[p] * qb) * m.shortening_axis;
      e += m.masses[p] * gravity_ * (base.origin + base.rotation * local).z();
    }
  }
  if (const auto c = carried_.stiffness.rows(); c > 0) e += 0.5 * q.tail(c).dot(carried_.stiffness * q.tail(c));
  return e;
}

double Structure::total_mass() const {
  double m = 0.0;
  for (const auto& b : bodies_) m += b.mass.mass;
  for (const auto& b : carried_.bodies) m += b.mass.mass;
  for (const auto& member : carried_.members) {
    for (const double point : member.masses) m += point;
  }
  return m;
}

}  // namespace tdsim
