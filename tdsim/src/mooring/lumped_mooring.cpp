#include "tdsim/mooring/lumped_mooring.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "meshes/error.hpp"

namespace tdsim {

namespace {

/// Of the explicit method's stability limit, the share the lines' step uses: the drag and the
/// mixing of axial, transverse and seabed motions make the real eigenvalues somewhat larger than
/// the single-mode estimates.
constexpr double kStabilityMargin = 0.8;

/// A contact rate r with r·h below this is left to the explicit stages: it is then far inside
/// RK4's stability region (2.79 on the real axis), and the exponential weights would only cost.
constexpr double kExponentialFrom = 0.3;

/// ETDRK4's weights (Cox & Matthews 2002, J. Comput. Phys. 176, 430) for one component whose
/// linear part is L (1/s, ≤ 0) over a step h, z = L h: e = e^z, e2 = e^{z/2}, q = (e2 − 1)/L and
/// the final weights f1 (of N at the start), f2 (of N at the two midpoint stages), f3 (of N at the
/// end stage). At z = 0 they are RK4's: 1, 1, h/2, h/6, h/3, h/6.
struct EtdWeights {
  double e, e2, q, f1, f2, f3;
};

EtdWeights etd_weights(double z, double h) {
  if (z == 0.0) return {1.0, 1.0, 0.5 * h, h / 6.0, h / 3.0, h / 6.0};
  // |z| ≥ kExponentialFrom here, where the closed forms lose at most 3 of 16 digits to cancellation.
  const double e = std::exp(z), e2 = std::exp(0.5 * z), z3 = z * z * z;
  return {e,
          e2,
          h * (e2 - 1.0) / z,
          h * (-4.0 - z + e * (4.0 - 3.0 * z + z * z)) / z3,
          h * 2.0 * (2.0 + z + e * (z - 2.0)) / z3,
          h * (-4.0 - 3.0 * z - z * z + e * (4.0 - z)) / z3};
}

/// One state component treated exponentially in a step: its index, its L (1/s) and weights, and
/// its new value (held until the bulk update is done).
struct Exponential {
  Eigen::Index index;
  double rate;
  EtdWeights w;
  double next;
};

}  // namespace

/// Scratch of the lines' evaluations and steps, sized once and reused (taken from the pool).
struct LumpedMooring::Workspace {
  explicit Workspace(const LumpedMooring& m) {
    std::size_t most = 0;
    for (const auto& l : m.lines_) most = std::max(most, static_cast<std::size_t>(l.segments + 1));
    for (auto* a : {&rx, &ry, &rz, &vx, &vy, &vz, &sx, &sy, &sz, &fx, &fy, &fz, &qx, &qy, &qz}) a->resize(most);
    point_force.resize(m.system_.points.size());
    point_mass.resize(m.system_.points.size());
    contact.resize(static_cast<std::size_t>(m.slots_));
    kinematics.resize(static_cast<std::size_t>(std::max(m.kinematics_.count, 0)));
    const auto n = static_cast<Eigen::Index>(6 * m.slots_);
    for (auto* v : {&k1, &k2, &k3, &k4, &a, &b, &c}) v->resize(n);
  }
  /// The vessel points' path: cubic Hermite between (p0, v0) at t0 and (p1, v1) at t1 (held at t0
  /// when t1 = t0).
  double t0 = 0.0, t1 = 0.0;
  std::vector<Eigen::Vector3d> p0, v0, p1, v1;
  double drag_scale = 1.0;
  bool waves = false;
  double horizon = 0.0;  ///< the step being taken (s): which nodes off the seabed may reach it
  /// One line's nodes (ends included) and segment forces, structure of arrays.
  std::vector<double> rx, ry, rz, vx, vy, vz, sx, sy, sz, fx, fy, fz, qx, qy, qz;
  std::vector<Eigen::Vector3d> point_force;
  std::vector<Eigen::Matrix3d> point_mass;
  std::vector<ContactRecord> contact;  ///< per slot, from the last recording evaluation
  std::vector<double> kinematics;
  double kinematics_time = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd k1, k2, k3, k4, a, b, c;
  std::vector<Exponential> exponential;
  double weights_h = 0.0;  ///< the step of the cached weights
  std::vector<std::pair<double, EtdWeights>> weights;
  std::vector<Eigen::Vector3d> to, from, position, velocity;
  Eigen::VectorXd lumped, quasi_static;

  void path(double start, double end, const std::vector<Eigen::Vector3d>& p_start,
            const std::vector<Eigen::Vector3d>& v_start, const std::vector<Eigen::Vector3d>& p_end,
            const std::vector<Eigen::Vector3d>& v_end) {
    t0 = start;
    t1 = end;
    p0 = p_start;
    v0 = v_start;
    p1 = p_end;
    v1 = v_end;
  }

  /// Position and velocity of vessel point j at t.
  void vessel(int j, double t, Eigen::Vector3d& r, Eigen::Vector3d& v) const {
    const auto k = static_cast<std::size_t>(j);
    const double h = t1 - t0;
    if (!(h > 0.0)) {
      r = p0[k];
      v = v0[k];
      return;
    }
    const double s = std::clamp((t - t0) / h, 0.0, 1.0), s2 = s * s, s3 = s2 * s;
    r = (2 * s3 - 3 * s2 + 1) * p0[k] + (s3 - 2 * s2 + s) * h * v0[k] + (-2 * s3 + 3 * s2) * p1[k] +
        (s3 - s2) * h * v1[k];
    v = ((6 * s2 - 6 * s) * p0[k] + (-6 * s2 + 6 * s) * p1[k]) / h + (3 * s2 - 4 * s + 1) * v0[k] +
        (3 * s2 - 2 * s) * v1[k];
  }

  /// The ETDRK4 weights of z = L h (cached: in a step most contact components share a few rates).
  const EtdWeights& weights_of(double z, double h) {
    if (h != weights_h) {
      weights.clear();
      weights_h = h;
    }
    for (const auto& [key, w] : weights)
      if (key == z) return w;
    if (weights.size() >= 16) weights.erase(weights.begin());
    weights.emplace_back(z, etd_weights(z, h));
    return weights.back().second;
  }
};

LumpedMooring::Lease::Lease(const LumpedMooring& owner) : owner_(owner) {
  {
    const std::lock_guard lock(owner.pool_mutex_);
    if (!owner.pool_.empty()) {
      w_ = std::move(owner.pool_.back());
      owner.pool_.pop_back();
    }
  }
  if (!w_) w_ = std::make_unique<Workspace>(owner);
}

LumpedMooring::Lease::~Lease() {
  const std::lock_guard lock(owner_.pool_mutex_);
  owner_.pool_.push_back(std::move(w_));
}

namespace {

/// The loads on a node other than the segments' and the seabed's, added to f (N): its weight in
/// water, the drag on the water's velocity relative to it (rel = u − v), split along its unit
/// tangent q, and with `Waves` the fluid inertia of the water's acceleration acc.
template <bool Waves>
inline void hydro_load(const auto& n, double drag_scale, const double* q, const double* rel, const double* acc,
                       double* f) {
  f[2] -= n.weight;
  const double vq = rel[0] * q[0] + rel[1] * q[1] + rel[2] * q[2];
  const double px = rel[0] - vq * q[0], py = rel[1] - vq * q[1], pz = rel[2] - vq * q[2];
  const double normal = drag_scale * n.drag_n * std::sqrt(px * px + py * py + pz * pz);
  const double tangential = drag_scale * n.drag_t * std::abs(vq) * vq;
  f[0] += normal * px + tangential * q[0];
  f[1] += normal * py + tangential * q[1];
  f[2] += normal * pz + tangential * q[2];
  if constexpr (Waves) {
    const double along = n.inertia_q * (acc[0] * q[0] + acc[1] * q[1] + acc[2] * q[2]);
    f[0] += n.inertia * acc[0] + along * q[0];
    f[1] += n.inertia * acc[1] + along * q[1];
    f[2] += n.inertia * acc[2] + along * q[2];
  }
}

/// The seabed's push on a node `penetration` (m, > 0) below it moving at v, clamped at zero (the
/// seabed pushes, never pulls), and the friction as saturated damping: the contact's damping slope
/// (so no stiffer than the normal contact), capped at the Coulomb force μ·N. Added to f (N); what
/// the exponential part needs of it added to `record` when given.
inline void seabed_load(const auto& n, double friction, double penetration, const double* v, double* f, auto* record) {
  const double spring = n.contact_k * penetration;
  const double normal = std::max(0.0, spring - n.contact_c * v[2]);
  f[2] += normal;
  const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1]);
  if (speed > 0.0 && friction > 0.0) {
    const double force = std::min(n.contact_c * speed, friction * normal);
    f[0] -= force / speed * v[0];
    f[1] -= force / speed * v[1];
  }
  if (record) {
    record->c += n.contact_c;
    record->k += spring;
    record->cap += friction * normal;
  }
}

struct SegmentConstants {
  double stiffness, damping_rate, segment_length;  ///< EA/l₀ (N/m), BA/l₀ (N s/m), l₀ (m)
};

/// Segments 0 … n − 1 of a line: each one's tension (none in compression) and internal damping
/// along it (N), from the nodes r and velocities v (structure of arrays), into s: with d the chord
/// and ℓ its length, (EA/l₀) max(1 − l₀/ℓ, 0) d + (BA/l₀)(d·Δv)/ℓ² d, which is EA max(ε, 0) d̂ +
/// BA ε̇ d̂. Restrict pointers, so that it vectorizes.
void segment_forces(const SegmentConstants l, int n, const double* __restrict rx, const double* __restrict ry,
                    const double* __restrict rz, const double* __restrict vx, const double* __restrict vy,
                    const double* __restrict vz, double* __restrict sx, double* __restrict sy, double* __restrict sz) {
  const double stiffness = l.stiffness, damping_rate = l.damping_rate, segment_length = l.segment_length;
  for (int j = 0; j < n; ++j) {
    const double dx = rx[j + 1] - rx[j], dy = ry[j + 1] - ry[j], dz = rz[j + 1] - rz[j];
    const double ux = vx[j + 1] - vx[j], uy = vy[j + 1] - vy[j], uz = vz[j + 1] - vz[j];
    const double inverse = 1.0 / std::sqrt(dx * dx + dy * dy + dz * dz);
    const double strain = 1.0 - segment_length * inverse;
    const double s =
        stiffness * (strain > 0.0 ? strain : 0.0) + damping_rate * (dx * ux + dy * uy + dz * uz) * inverse * inverse;
    sx[j] = s * dx;
    sy[j] = s * dy;
    sz[j] = s * dz;
  }
}

/// Interior nodes 1 … n − 1 of a line: the net force f (N) but the seabed's, and the unit tangent q,
/// from the nodes r, v and the segment forces s (structure of arrays), with `Waves` the water's
/// velocities and accelerations u (6 components of n + 1 each).
template <bool Waves>
void interior_nodes(const auto& constants, double drag_scale, int n, const double* __restrict u,
                    const double* __restrict rx, const double* __restrict ry, const double* __restrict rz,
                    const double* __restrict vx, const double* __restrict vy, const double* __restrict vz,
                    const double* __restrict sx, const double* __restrict sy, const double* __restrict sz,
                    double* __restrict fx, double* __restrict fy, double* __restrict fz, double* __restrict qx,
                    double* __restrict qy, double* __restrict qz) {
  const auto c = constants;  // by value: no store below can touch it
  const int stride = n + 1;
  for (int i = 1; i < n; ++i) {
    const double tx = rx[i + 1] - rx[i - 1], ty = ry[i + 1] - ry[i - 1], tz = rz[i + 1] - rz[i - 1];
    const double inverse = 1.0 / std::sqrt(tx * tx + ty * ty + tz * tz);
    const double q[3] = {tx * inverse, ty * inverse, tz * inverse};
    double rel[3] = {-vx[i], -vy[i], -vz[i]}, acc[3] = {0.0, 0.0, 0.0};
    if constexpr (Waves) {
      for (int d = 0; d < 3; ++d) {
        rel[d] += u[d * stride + i];
        acc[d] = u[(d + 3) * stride + i];
      }
    }
    double f[3] = {sx[i] - sx[i - 1], sy[i] - sy[i - 1], sz[i] - sz[i - 1]};
    hydro_load<Waves>(c, drag_scale, q, rel, acc, f);
    fx[i] = f[0];
    fy[i] = f[1];
    fz[i] = f[2];
    qx[i] = q[0];
    qy[i] = q[1];
    qz[i] = q[2];
  }
}

}  // namespace

const double* LumpedMooring::kinematics_at(Workspace& w, double t) const {
  if (!w.waves) return nullptr;
  if (!(t == w.kinematics_time)) {
    w.kinematics.resize(static_cast<std::size_t>(kinematics_.count));  // a workspace made before the sampling
    kinematics_.at(t, w.kinematics.data());
    w.kinematics_time = t;
  }
  return w.kinematics.data();
}

void LumpedMooring::rates(Workspace& w, double t, const double* y, double* dydt, bool record) const {
  const int slots = slots_;
  std::copy(y + 3 * slots, y + 6 * slots, dydt);
  const double* kinematics = kinematics_at(w, t);
  const double rho = water_.density, bed = -water_.depth;
  if (record) std::fill(w.contact.begin(), w.contact.end(), ContactRecord{});
  for (std::size_t i = 0; i < system_.points.size(); ++i) {
    const int slot = connect_slot_[i];
    if (slot < 0) continue;
    const auto& p = system_.points[i];
    w.point_mass[i] = (p.mass + rho * p.ca_volume) * Eigen::Matrix3d::Identity();
    w.point_force[i] = Eigen::Vector3d(0.0, 0.0, water_.gravity * (rho * p.volume - p.mass));
    Eigen::Vector3d relative = -Eigen::Map<const Eigen::Vector3d>(y + 3 * (slots + slot));
    if (kinematics) {
      const double* u = kinematics + connect_sample_[i];
      relative += Eigen::Vector3d(u[0], u[1], u[2]);
      w.point_force[i] += rho * (p.volume + p.ca_volume) * Eigen::Vector3d(u[3], u[4], u[5]);
    }
    w.point_force[i] += w.drag_scale * 0.5 * rho * p.cd_area * relative.norm() * relative;
    if (record) w.contact[std::size_t(slot)].alpha += p.mass + rho * p.ca_volume;
  }
  for (const Line& l : lines_) {
    const int n = l.segments;
    load_line(w, l, t, y);
    // The hot loops on restrict pointers, so that they vectorize across segments and nodes.
    const double* __restrict rx = w.rx.data(), * __restrict ry = w.ry.data(), * __restrict rz = w.rz.data();
    const double* __restrict vx = w.vx.data(), * __restrict vy = w.vy.data(), * __restrict vz = w.vz.data();
    double* __restrict sx = w.sx.data(), * __restrict sy = w.sy.data(), * __restrict sz = w.sz.data();
    double* __restrict fx = w.fx.data(), * __restrict fy = w.fy.data(), * __restrict fz = w.fz.data();
    double* __restrict qx = w.qx.data(), * __restrict qy = w.qy.data(), * __restrict qz = w.qz.data();
    const SegmentConstants segment{l.stiffness, l.damping_rate, l.segment_length};
    segment_forces(segment, n, rx, ry, rz, vx, vy, vz, sx, sy, sz);
    const NodeConstants& c = l.interior;
    if (kinematics) {
      interior_nodes<true>(c, w.drag_scale, n, kinematics + l.kinematics, rx, ry, rz, vx, vy, vz, sx, sy, sz, fx, fy,
                           fz, qx, qy, qz);
    } else {
      interior_nodes<false>(c, w.drag_scale, n, nullptr, rx, ry, rz, vx, vy, vz, sx, sy, sz, fx, fy, fz, qx, qy, qz);
    }
    for (int i = 1; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double penetration = bed - w.rz[k];
      const auto slot = static_cast<std::size_t>(l.first_slot + i - 1);
      if (!(penetration > 0.0)) {
        // A node that may reach the seabed within the step (at twice its sinking speed) gets the
        // contact's damping as its linear part already: ETD then integrates it exactly while it
        // is off the seabed (N = f − L y holds the difference) and stably once it lands.
        if (record && w.vz[k] < 0.0 && penetration > 2.0 * w.vz[k] * w.horizon) {
          w.contact[slot] = {.c = c.contact_c, .k = 0.0, .cap = 0.0, .alpha = c.alpha, .landing = l.friction > 0.0};
        }
        continue;
      }
      double f[3] = {w.fx[k], w.fy[k], w.fz[k]};
      const double v[3] = {w.vx[k], w.vy[k], w.vz[k]};
      seabed_load(c, l.friction, penetration, v, f, record ? &w.contact[slot] : nullptr);
      if (record) w.contact[slot].alpha = c.alpha;
      w.fx[k] = f[0];
      w.fy[k] = f[1];
      w.fz[k] = f[2];
    }
    // r̈ = M⁻¹ f with M = α I + β q qᵀ: (f − β/(α + β) (q·f) q)/α.
    double* out = dydt + 3 * (slots + l.first_slot);
    const double inverse_alpha = 1.0 / c.alpha;
    for (int i = 1; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double along = c.gamma * (w.qx[k] * w.fx[k] + w.qy[k] * w.fy[k] + w.qz[k] * w.fz[k]);
      out[3 * (i - 1)] = (w.fx[k] - along * w.qx[k]) * inverse_alpha;
      out[3 * (i - 1) + 1] = (w.fy[k] - along * w.qy[k]) * inverse_alpha;
      out[3 * (i - 1) + 2] = (w.fz[k] - along * w.qz[k]) * inverse_alpha;
    }
    for (const int end : {0, n}) {
      const int point = end == 0 ? l.from : l.to;
      const int slot = connect_slot_[static_cast<std::size_t>(point)];
      if (slot < 0) continue;
      Eigen::Vector3d f, q;
      end_node_force(w, l, end, kinematics, record ? &w.contact[std::size_t(slot)] : nullptr, f, q);
      const auto p = static_cast<std::size_t>(point);
      w.point_force[p] += f;
      w.point_mass[p] += l.end.alpha * Eigen::Matrix3d::Identity() + l.end.inertia_q * q * q.transpose();
      if (record) w.contact[std::size_t(slot)].alpha += l.end.alpha;
    }
  }
  for (std::size_t i = 0; i < system_.points.size(); ++i) {
    const int slot = connect_slot_[i];
    if (slot < 0) continue;
    Eigen::Map<Eigen::Vector3d>(dydt + 3 * (slots + slot)) = w.point_mass[i].inverse() * w.point_force[i];
  }
}

void LumpedMooring::load_line(Workspace& w, const Line& l, double t, const double* y) const {
  const int n = l.segments;
  for (const auto& [node, point] : {std::pair{0, l.from}, std::pair{n, l.to}}) {
    const auto i = static_cast<std::size_t>(point), k = static_cast<std::size_t>(node);
    Eigen::Vector3d r, v;
    if (vessel_index_[i] >= 0) {
      w.vessel(vessel_index_[i], t, r, v);
    } else if (connect_slot_[i] >= 0) {
      r = Eigen::Map<const Eigen::Vector3d>(y + 3 * connect_slot_[i]);
      v = Eigen::Map<const Eigen::Vector3d>(y + 3 * (slots_ + connect_slot_[i]));
    } else {
      r = system_.points[i].position;
      v.setZero();
    }
    w.rx[k] = r.x();
    w.ry[k] = r.y();
    w.rz[k] = r.z();
    w.vx[k] = v.x();
    w.vy[k] = v.y();
    w.vz[k] = v.z();
  }
  const double* position = y + 3 * l.first_slot;
  const double* velocity = y + 3 * (slots_ + l.first_slot);
  for (int i = 1; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const int j = 3 * (i - 1);
    w.rx[k] = position[j];
    w.ry[k] = position[j + 1];
    w.rz[k] = position[j + 2];
    w.vx[k] = velocity[j];
    w.vy[k] = velocity[j + 1];
    w.vz[k] = velocity[j + 2];
  }
}

void LumpedMooring::end_node_force(Workspace& w, const Line& l, int end, const double* kinematics,
                                   ContactRecord* record, Eigen::Vector3d& force, Eigen::Vector3d& tangent) const {
  const int n = l.segments;
  const auto k = static_cast<std::size_t>(end);
  const auto segment = static_cast<std::size_t>(end == 0 ? 0 : n - 1);
  const double dx = w.rx[segment + 1] - w.rx[segment], dy = w.ry[segment + 1] - w.ry[segment],
               dz = w.rz[segment + 1] - w.rz[segment];
  const double inverse = 1.0 / std::sqrt(dx * dx + dy * dy + dz * dz);
  const double q[3] = {dx * inverse, dy * inverse, dz * inverse};
  double rel[3] = {-w.vx[k], -w.vy[k], -w.vz[k]}, acc[3] = {0.0, 0.0, 0.0};
  if (kinematics) {
    const auto stride = static_cast<std::size_t>(n + 1);
    const double* u = kinematics + l.kinematics;
    for (std::size_t d = 0; d < 3; ++d) {
      rel[d] += u[d * stride + k];
      acc[d] = u[(d + 3) * stride + k];
    }
  }
  const double sign = end == 0 ? 1.0 : -1.0;
  double f[3] = {sign * w.sx[segment], sign * w.sy[segment], sign * w.sz[segment]};
  if (kinematics) {
    hydro_load<true>(l.end, w.drag_scale, q, rel, acc, f);
  } else {
    hydro_load<false>(l.end, w.drag_scale, q, rel, acc, f);
  }
  const double penetration = -water_.depth - w.rz[k];
  if (penetration > 0.0) {
    const double v[3] = {w.vx[k], w.vy[k], w.vz[k]};
    seabed_load(l.end, l.friction, penetration, v, f, record);
  }
  force = Eigen::Vector3d(f[0], f[1], f[2]);
  tangent = Eigen::Vector3d(q[0], q[1], q[2]);
}

void LumpedMooring::end_forces(Workspace& w, double t, const double* y, std::vector<Eigen::Vector3d>& to,
                               std::vector<Eigen::Vector3d>& from) const {
  const double* kinematics = kinematics_at(w, t);
  to.resize(lines_.size());
  from.resize(lines_.size());
  Eigen::Vector3d tangent;
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    const Line& l = lines_[k];
    load_line(w, l, t, y);
    for (const int j : {0, l.segments - 1}) {
      segment_forces({l.stiffness, l.damping_rate, l.segment_length}, 1, w.rx.data() + j, w.ry.data() + j,
                     w.rz.data() + j, w.vx.data() + j, w.vy.data() + j, w.vz.data() + j, w.sx.data() + j,
                     w.sy.data() + j, w.sz.data() + j);
    }
    end_node_force(w, l, 0, kinematics, nullptr, from[k], tangent);
    end_node_force(w, l, l.segments, kinematics, nullptr, to[k], tangent);
  }
}

void LumpedMooring::advance(Workspace& w, double t, Eigen::VectorXd& y, double h) const {
  const bool imex = system_.lumped.scheme == LumpedOptions::Scheme::Imex;
  const Eigen::Index n = y.size();
  double *u = y.data(), *k1 = w.k1.data(), *k2 = w.k2.data(), *k3 = w.k3.data(), *k4 = w.k4.data();
  double *a = w.a.data(), *b = w.b.data(), *c = w.c.data();
  w.horizon = h;
  rates(w, t, u, k1, imex);
  // The exponential part: the seabed contact's normal damping −min(c v_z, k) and friction
  // −min(c s, μN) ŝ (s the horizontal speed) are, at the step's start, −c_eff v with the secant
  // rates c_eff = min(c, k/v_z) (c when v_z ≤ 0) and min(c, μN/s); L = −c_eff/α on the velocity
  // components (α the isotropic part of the mass: the rest of M⁻¹, ≤ |β/(α+β)| ≈ 8 % of it for
  // OC3, stays in the explicit part with everything else).
  w.exponential.clear();
  if (imex) {
    for (int slot = 0; slot < slots_; ++slot) {
      const ContactRecord& r = w.contact[std::size_t(slot)];
      if (!(r.c > 0.0)) continue;
      const Eigen::Index velocity = 3 * (slots_ + slot);
      const double vz = u[velocity + 2],
                   speed = std::sqrt(u[velocity] * u[velocity] + u[velocity + 1] * u[velocity + 1]);
      const double normal = vz > 0.0 ? std::min(r.c, r.k / vz) : r.c;
      const double friction = r.landing ? r.c : !(r.cap > 0.0) ? 0.0 : (speed * r.c <= r.cap ? r.c : r.cap / speed);
      const std::array<double, 3> damping = {friction, friction, normal};
      for (Eigen::Index d = 0; d < 3; ++d) {
        const double z = -damping[std::size_t(d)] / r.alpha * h;
        if (!(-z >= kExponentialFrom)) continue;
        w.exponential.push_back({velocity + d, z / h, w.weights_of(z, h), 0.0});
      }
    }
  }
  const double half = 0.5 * h;
  for (Eigen::Index i = 0; i < n; ++i) a[i] = u[i] + half * k1[i];
  for (const auto& e : w.exponential) {
    const auto i = e.index;
    a[i] = e.w.e2 * u[i] + e.w.q * (k1[i] - e.rate * u[i]);
  }
  rates(w, t + half, a, k2, false);
  for (Eigen::Index i = 0; i < n; ++i) b[i] = u[i] + half * k2[i];
  for (const auto& e : w.exponential) {
    const auto i = e.index;
    b[i] = e.w.e2 * u[i] + e.w.q * (k2[i] - e.rate * a[i]);
  }
  rates(w, t + half, b, k3, false);
  for (Eigen::Index i = 0; i < n; ++i) c[i] = u[i] + h * k3[i];
  for (const auto& e : w.exponential) {
    const auto i = e.index;
    c[i] = e.w.e2 * a[i] + e.w.q * (2.0 * (k3[i] - e.rate * b[i]) - (k1[i] - e.rate * u[i]));
  }
  rates(w, t + h, c, k4, false);
  for (auto& e : w.exponential) {
    const auto i = e.index;
    e.next = e.w.e * u[i] + e.w.f1 * (k1[i] - e.rate * u[i]) +
             e.w.f2 * (k2[i] - e.rate * a[i] + k3[i] - e.rate * b[i]) + e.w.f3 * (k4[i] - e.rate * c[i]);
  }
  const double sixth = h / 6.0;
  for (Eigen::Index i = 0; i < n; ++i) u[i] += sixth * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
  for (const auto& e : w.exponential) u[e.index] = e.next;
}

/// The lines with the platform held, for the benchmark: rates() on a workspace of its own.
class LumpedMooring::HeldOde final : public Ode {
 public:
  HeldOde(const LumpedMooring& owner, const Lines& at) : m_(owner), w_(owner) {
    w_.path(0.0, 0.0, at.vessel_position, at.vessel_velocity, at.vessel_position, at.vessel_velocity);
  }
  void rates(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) override {
    dydt.resize(y.size());
    m_.rates(w_, t, y.data(), dydt.data(), false);
  }

 private:
  const LumpedMooring& m_;
  Workspace w_;
};
int LumpedMooring::wave_sampling_count(const MooringSystem& system) {
  int points = 0;
  for (const auto& l : system.lines) points += l.segments + 1;
  for (const auto& p : system.points) points += p.kind == MooringPoint::Kind::Connect ? 1 : 0;
  return 6 * points;
}

LumpedMooring::LumpedMooring(const Structure& structure, const MooringSystem& system, const meshes::Water& water,
                             const WaveField& waves, const Eigen::VectorXd& initial, std::vector<std::string>& notes)
    : structure_(structure),
      system_(system),
      water_(water),
      catenary_(structure, system, water),
      initial_(initial),
      bias_(Eigen::VectorXd::Zero(structure.dof_count())) {
  const double rho = water.density, g = water.gravity;
  int slots = 0, vessels = 0, sampled = 0;
  for (const auto& l : system.lines) {
    const auto& t = system.types[static_cast<std::size_t>(l.type)];
    Line line{};
    line.name = l.name;
    line.from = l.from;
    line.to = l.to;
    line.segments = l.segments;
    line.segment_length = l.length / l.segments;
    line.ea = t.ea;
    // A negative input is a fraction of the critical damping of the segments' highest axial mode
    // (README §3.2): BA = ζ l₀ √(EA μ).
    line.damping = t.internal_damping >= 0.0
                       ? t.internal_damping
                       : -t.internal_damping * line.segment_length * std::sqrt(t.ea * t.mass_per_length);
    line.diameter = t.diameter;
    line.area = std::numbers::pi * t.diameter * t.diameter / 4.0;
    line.mass_per_length = t.mass_per_length;
    line.weight_per_length = g * (t.mass_per_length - rho * line.area);
    line.cdn = t.cdn;
    line.cdt = t.cdt;
    line.can = t.can;
    line.cat = t.cat;
    line.friction = t.seabed_friction;
    line.first_slot = slots;
    line.stiffness = line.ea / line.segment_length;
    line.damping_rate = line.damping / line.segment_length;
    for (const auto& [node, length] :
         {std::pair{&line.interior, line.segment_length}, std::pair{&line.end, 0.5 * line.segment_length}}) {
      const double volume = line.area * length;
      node->length = length;
      node->weight = line.weight_per_length * length;
      node->drag_n = 0.5 * rho * line.cdn * line.diameter * length;
      node->drag_t = 0.5 * rho * line.cdt * std::numbers::pi * line.diameter * length;
      node->inertia = rho * volume * (1.0 + line.can);
      node->inertia_q = rho * volume * (line.cat - line.can);
      node->alpha = line.mass_per_length * length + rho * volume * line.can;
      node->gamma = node->inertia_q / (node->alpha + node->inertia_q);
      node->contact_k = system.lumped.seabed_stiffness * line.diameter * length;
      node->contact_c = system.lumped.seabed_damping * line.diameter * length;
    }
    slots += l.segments - 1;
    line.kinematics = 6 * sampled;
    sampled += l.segments + 1;
    lines_.push_back(line);
  }
  for (const auto& t : system.types) {
    const bool used = std::any_of(system.lines.begin(), system.lines.end(),
                                  [&](const MooringLine& l) { return &system.types[std::size_t(l.type)] == &t; });
    if (used && t.cdn == 0.0 && t.cdt == 0.0) {
      notes.push_back(
          fmt::format("{}: line type '{}' has no drag coefficients (cdn, cdt): its lumped-mass lines have "
                      "no hydrodynamic damping",
                      t.where.empty() ? system.source : t.where, t.name));
    }
  }
  for (const auto& p : system.points) {
    const bool connect = p.kind == MooringPoint::Kind::Connect;
    connect_slot_.push_back(connect ? slots++ : -1);
    connect_sample_.push_back(connect ? 6 * sampled++ : -1);
    vessel_index_.push_back(p.kind == MooringPoint::Kind::Vessel ? vessels++ : -1);
  }
  slots_ = slots;

  // The stiffest rate of the lines (rad/s or 1/s) the explicit stages see, mode by mode: the
  // segments' highest axial mode (node mass μ l₀ against 4EA/l₀ and 4BA/l₀), the seabed's
  // spring-damper per unit length — with IMEX its spring alone, the damping and the friction being
  // the exponential part —, and a connect point against the axial stiffness of its segments.
  const bool imex = system.lumped.scheme == LumpedOptions::Scheme::Imex;
  const auto fastest = [](double mass, double damping, double stiffness) {
    const double omega = std::sqrt(stiffness / mass), zeta = damping / (2.0 * std::sqrt(stiffness * mass));
    return zeta > 1.0 ? omega * (zeta + std::sqrt(zeta * zeta - 1.0)) : omega;
  };
  double rate = 0.0;
  std::vector<double> point_stiffness(system.points.size(), 0.0), point_mass(system.points.size(), 0.0);
  for (const auto& l : lines_) {
    const double l0 = l.segment_length;
    rate =
        std::max(rate, fastest((l.mass_per_length + rho * l.area * l.cat) * l0, 4.0 * l.damping / l0, 4.0 * l.ea / l0));
    const double normal_mass = l.mass_per_length + rho * l.area * l.can;
    if (imex) {
      rate = std::max(rate, std::sqrt(system.lumped.seabed_stiffness * l.diameter / normal_mass));
    } else if (system.lumped.seabed_stiffness > 0.0) {
      rate = std::max(rate, fastest(normal_mass, system.lumped.seabed_damping * l.diameter,
                                    system.lumped.seabed_stiffness * l.diameter));
    } else {
      rate = std::max(rate, system.lumped.seabed_damping * l.diameter / normal_mass);
    }
    for (const int p : {l.from, l.to}) {
      point_stiffness[std::size_t(p)] += l.ea / l0;
      point_mass[std::size_t(p)] += 0.5 * normal_mass * l0;
    }
  }
  for (std::size_t i = 0; i < system.points.size(); ++i) {
    const auto& p = system.points[i];
    if (connect_slot_[i] < 0) continue;
    rate = std::max(rate, 2.0 * std::sqrt(point_stiffness[i] / (point_mass[i] + p.mass + rho * p.ca_volume)));
  }
  const double limit = make_integrator("rk4", system.source)->stability_limit();
  const double bound = rate > 0.0 ? kStabilityMargin * limit / rate : std::numeric_limits<double>::infinity();
  step_ = system.lumped.dt > 0.0 ? std::min(system.lumped.dt, bound) : bound;

  // The undisturbed velocity and acceleration at every node's quasi-static position at rest.
  const Lines rest = quasi_static_lines(Eigen::VectorXd::Zero(structure.dof_count()));
  // Per line, u_x, u_y, u_z, a_x, a_y, a_z of its N + 1 nodes, each component contiguous; then each
  // connect point's six.
  if (!waves.still() && system.lumped.wave_kinematics) {
    std::vector<std::vector<Eigen::Vector3d>> shapes;
    for (std::size_t k = 0; k < lines_.size(); ++k) shapes.push_back(nodes(rest, k));
    std::vector<Eigen::Vector3d> connects;
    for (std::size_t i = 0; i < system.points.size(); ++i) {
      if (connect_slot_[i] >= 0) connects.push_back(rest.state.segment<3>(3 * connect_slot_[i]));
    }
    kinematics_ = waves.sample(6 * sampled, [&](double omega, Eigen::Ref<Eigen::VectorXcd> out) {
      const std::complex<double> derivative(0.0, omega);
      const auto below = [](const Eigen::Vector3d& p) { return Eigen::Vector3d(p.x(), p.y(), std::min(p.z(), 0.0)); };
      for (std::size_t k = 0; k < lines_.size(); ++k) {
        const auto stride = static_cast<Eigen::Index>(shapes[k].size());
        for (std::size_t i = 0; i < shapes[k].size(); ++i) {
          const Eigen::Vector3cd u = waves.velocity_transfer(omega, below(shapes[k][i]));
          for (Eigen::Index d = 0; d < 3; ++d) {
            out[lines_[k].kinematics + d * stride + Eigen::Index(i)] = u[d];
            out[lines_[k].kinematics + (d + 3) * stride + Eigen::Index(i)] = derivative * u[d];
          }
        }
      }
      Eigen::Index at = 6 * static_cast<Eigen::Index>(sampled - static_cast<int>(connects.size()));
      for (const auto& p : connects) {
        const Eigen::Vector3cd u = waves.velocity_transfer(omega, below(p));
        out.segment<3>(at) = u;
        out.segment<3>(at + 3) = derivative * u;
        at += 6;
      }
    });
  }

  settled_ = quasi_static_lines(initial);
  const double seconds = settle(settled_, initial);
  // What the settled lines' force differs from the catenary's by (discretisation, seabed penetration)
  // is left out, so that at rest the platform sees the catenary's equilibrium.
  bias_ = settled_.excess;
  settled_.excess.setZero();
  if (seconds < 0.0) {
    notes.push_back(
        fmt::format("{}: the lumped-mass lines did not settle within {} s (settle_duration): their fairlead "
                    "tensions still changed by more than {} between checks",
                    system.source, system.lumped.settle_duration, system.lumped.settle_threshold));
  } else {
    notes.push_back(
        fmt::format("lumped-mass lines: own step {:.3g} s, settled in {:.4g} s; their force at rest differs "
                    "from the catenary's by {:.3g} N (left out: at rest the platform sees the catenary's)",
                    step_, seconds, bias_.head(std::min<Eigen::Index>(3, bias_.size())).norm()));
  }
}

LumpedMooring::~LumpedMooring() = default;

LumpedMooring::Lines LumpedMooring::quasi_static_lines(const Eigen::VectorXd& q) const {
  Lines out;
  out.state = Eigen::VectorXd::Zero(6 * slots_);
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    const auto& l = lines_[k];
    const auto shape = catenary_.report(q, l.segments)[k].shape;
    for (int i = 1; i < l.segments; ++i) out.state.segment<3>(3 * (l.first_slot + i - 1)) = shape[std::size_t(i)];
    for (const auto& [point, at] : {std::pair{l.from, shape.front()}, std::pair{l.to, shape.back()}}) {
      const int slot = connect_slot_[std::size_t(point)];
      if (slot >= 0) out.state.segment<3>(3 * slot) = at;
    }
  }
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(q.size());
  const Lease lease(*this);
  (*lease).waves = false;
  (*lease).drag_scale = 1.0;
  finish(Context(0.0, q, v, structure_), out, *lease);
  return out;
}

void LumpedMooring::vessel_motion(const PlatformMotion& platform, std::vector<Eigen::Vector3d>& position,
                                  std::vector<Eigen::Vector3d>& velocity) const {
  position.clear();
  velocity.clear();
  for (const auto& p : system_.points) {
    if (p.kind != MooringPoint::Kind::Vessel) continue;
    position.push_back(platform.position(p.position));
    velocity.push_back(platform.velocity_at(p.position));
  }
}

void LumpedMooring::finish(const Context& c, Lines& lines, Workspace& w) const {
  const auto& platform = c.platform();
  lines.t = c.t;
  vessel_motion(platform, lines.vessel_position, lines.vessel_velocity);
  w.path(c.t, c.t, lines.vessel_position, lines.vessel_velocity, lines.vessel_position, lines.vessel_velocity);
  auto &to = w.to, &from = w.from;
  end_forces(w, c.t, lines.state.data(), to, from);
  const Eigen::Index n = c.q.size();
  Eigen::VectorXd &lumped = w.lumped, &quasi_static = w.quasi_static;
  lumped.setZero(n);
  quasi_static.setZero(n);
  Loads on_platform(lumped, c);
  lines.to_tension.clear();
  lines.from_tension.clear();
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    lines.to_tension.push_back(to[k].norm());
    lines.from_tension.push_back(from[k].norm());
    for (const auto& [point, force] : {std::pair{lines_[k].to, to[k]}, std::pair{lines_[k].from, from[k]}}) {
      const auto& p = system_.points[std::size_t(point)];
      if (p.kind != MooringPoint::Kind::Vessel) continue;
      on_platform.add_platform_wrench(force, platform.arm(p.position).cross(force));
    }
  }
  if (lines.quasi_static.has_value()) {
    catenary_.update(c, lines.quasi_static);
  } else {
    lines.quasi_static = catenary_.initial_discrete_state(c);
  }
  Loads catenary_loads(quasi_static, c);
  Eigen::VectorXd none;
  std::vector<double> scratch;
  catenary_.add_loads(c, none, lines.quasi_static, catenary_loads, none, scratch);
  lines.excess = lumped - quasi_static - bias_;
}

double LumpedMooring::settle(Lines& lines, const Eigen::VectorXd& q) const {
  const auto& o = system_.lumped;
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(q.size());
  const Context c(lines.t, q, v, structure_);
  const Lease lease(*this);
  Workspace& w = *lease;
  w.waves = false;
  w.drag_scale = 1.0;
  finish(c, lines, w);
  if (!(o.settle_duration > 0.0)) return 0.0;
  w.drag_scale = o.settle_drag_scale;
  const int steps = std::max(1, static_cast<int>(std::ceil(o.settle_check / step_ - 1e-9)));
  const double h = o.settle_check / steps;
  std::vector<Eigen::Vector3d> to, from;
  end_forces(w, 0.0, lines.state.data(), to, from);
  double elapsed = 0.0;
  bool converged = false;
  std::vector<double> before;
  while (!converged && elapsed < o.settle_duration * (1.0 - 1e-12)) {
    before.clear();
    for (const auto& f : to) before.push_back(f.norm());
    for (int s = 0; s < steps; ++s) advance(w, 0.0, lines.state, h);
    elapsed += o.settle_check;
    end_forces(w, 0.0, lines.state.data(), to, from);
    converged = true;
    for (std::size_t k = 0; k < to.size(); ++k)
      converged = converged && std::abs(to[k].norm() - before[k]) <= o.settle_threshold * before[k];
  }
  w.drag_scale = 1.0;
  finish(c, lines, w);
  return converged ? elapsed : -1.0;
}

std::vector<std::vector<Eigen::Vector3d>> LumpedMooring::shapes(const Context&, const std::any& discrete) const {
  const auto& lines = std::any_cast<const Lines&>(discrete);
  std::vector<std::vector<Eigen::Vector3d>> out;
  for (std::size_t k = 0; k < lines_.size(); ++k) out.push_back(nodes(lines, k));
  return out;
}

std::vector<Eigen::Vector3d> LumpedMooring::nodes(const Lines& lines, std::size_t k) const {
  const auto& l = lines_[k];
  const auto end = [&](int point) -> Eigen::Vector3d {
    const auto i = static_cast<std::size_t>(point);
    if (vessel_index_[i] >= 0) return lines.vessel_position[std::size_t(vessel_index_[i])];
    if (connect_slot_[i] >= 0) return lines.state.segment<3>(3 * connect_slot_[i]);
    return system_.points[i].position;
  };
  std::vector<Eigen::Vector3d> out{end(l.from)};
  for (int i = 1; i < l.segments; ++i) out.emplace_back(lines.state.segment<3>(3 * (l.first_slot + i - 1)));
  out.push_back(end(l.to));
  return out;
}

void LumpedMooring::place(Lines& lines, std::size_t k, const std::vector<Eigen::Vector3d>& positions) const {
  const auto& l = lines_[k];
  if (positions.size() != static_cast<std::size_t>(l.segments + 1)) {
    throw meshes::Error(
        fmt::format("{}: expected {} node positions, got {}", l.name, l.segments + 1, positions.size()));
  }
  for (int i = 1; i < l.segments; ++i) {
    lines.state.segment<3>(3 * (l.first_slot + i - 1)) = positions[std::size_t(i)];
    lines.state.segment<3>(3 * (slots_ + l.first_slot + i - 1)).setZero();
  }
}

std::unique_ptr<Ode> LumpedMooring::held_platform_ode(const Eigen::VectorXd& q) const {
  return std::make_unique<HeldOde>(*this, quasi_static_lines(q));
}

void LumpedMooring::held_step(Lines& lines, double h) const {
  const Lease lease(*this);
  Workspace& w = *lease;
  w.waves = false;
  w.drag_scale = 1.0;
  w.path(0.0, 0.0, lines.vessel_position, lines.vessel_velocity, lines.vessel_position, lines.vessel_velocity);
  advance(w, 0.0, lines.state, h);
}

void LumpedMooring::save_discrete(const std::any& discrete, CheckpointWriter& out) const {
  const auto& lines = std::any_cast<const Lines&>(discrete);
  out(lines, lines.quasi_static.has_value());
  if (lines.quasi_static.has_value()) catenary_.save_discrete(lines.quasi_static, out);
}

void LumpedMooring::load_discrete(CheckpointReader& in, std::any& discrete) const {
  auto& lines = std::any_cast<Lines&>(discrete);
  bool quasi_static = false;
  in(lines, quasi_static);
  if (quasi_static != lines.quasi_static.has_value()) in.corrupt();
  if (quasi_static) catenary_.load_discrete(in, lines.quasi_static);
}

std::any LumpedMooring::initial_discrete_state(const Context& c) const {
  Lines lines = settled_;
  if (c.q.size() != initial_.size() || c.q != initial_) {
    lines = quasi_static_lines(c.q);
    settle(lines, c.q);
  }
  const Lease lease(*this);
  (*lease).waves = false;
  (*lease).drag_scale = 1.0;
  finish(c, lines, *lease);
  return lines;
}

void LumpedMooring::update(const Context& c, std::any& discrete) const {
  auto& lines = std::any_cast<Lines&>(discrete);
  const double span = c.t - lines.t;
  if (!(span > 0.0)) return;
  const Lease lease(*this);
  Workspace& w = *lease;
  w.waves = system_.lumped.wave_kinematics && !kinematics_.values.empty();
  w.drag_scale = 1.0;
  vessel_motion(c.platform(), w.position, w.velocity);
  w.path(lines.t, c.t, lines.vessel_position, lines.vessel_velocity, w.position, w.velocity);
  const int steps = std::max(1, static_cast<int>(std::ceil(span / step_ - 1e-9)));
  const double h = span / steps;
  for (int s = 0; s < steps; ++s) advance(w, lines.t + s * h, lines.state, h);
  finish(c, lines, w);
}

void LumpedMooring::add_loads(const Context& c, Eigen::Ref<const Eigen::VectorXd> x, const std::any& discrete,
                              Loads& loads, Eigen::Ref<Eigen::VectorXd> rates, std::vector<double>& scratch) const {
  const auto& lines = std::any_cast<const Lines&>(discrete);
  catenary_.add_loads(c, x, lines.quasi_static, loads, rates, scratch);
  loads.generalized() += lines.excess;
}

void LumpedMooring::add_linear(double omega, LinearModel& model) const { catenary_.add_linear(omega, model); }

std::vector<ChannelInfo> LumpedMooring::channels() const {
  std::vector<ChannelInfo> out;
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    out.push_back({fmt::format("FAIRTEN{}", k + 1), "N",
                   fmt::format("net force on the end node of {} at its end 'to'", lines_[k].name)});
    out.push_back({fmt::format("ANCHTEN{}", k + 1), "N",
                   fmt::format("net force on the end node of {} at its end 'from'", lines_[k].name)});
  }
  return out;
}

void LumpedMooring::outputs(const Context&, Eigen::Ref<const Eigen::VectorXd>, const std::any& discrete,
                            Eigen::Ref<Eigen::VectorXd> values) const {
  const auto& lines = std::any_cast<const Lines&>(discrete);
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    values[Eigen::Index(2 * k)] = lines.to_tension[k];
    values[Eigen::Index(2 * k + 1)] = lines.from_tension[k];
  }
}

}  // namespace tdsim
