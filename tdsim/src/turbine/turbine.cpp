// The turbine component: blade-node kinematics, BEM loads, generator torque, controller
// (tdsim/src/turbine/README.md). Units: N, N m, m, rad, rad/s, W, s.
#include "tdsim/turbine/turbine.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "meshes/error.hpp"
#include "tdsim/aero/dynamic_inflow.hpp"
#include "tdsim/structure/turbine_structure.hpp"

namespace tdsim {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double rpm = 60.0 / (2.0 * pi);
constexpr double degrees = 180.0 / pi;

}  // namespace

Turbine::Turbine(const Structure& structure, const TurbineConfig& config, std::shared_ptr<const WindField> wind,
                 std::unique_ptr<Controller> controller, double step)
    : config_(config),
      bem_(config.definition->rotor, config.definition->aerodynamics),
      wind_(std::move(wind)),
      controller_(std::move(controller)),
      ratio_(config.definition->gearbox_ratio),
      efficiency_(config.definition->generator_efficiency),
      step_(step) {
  const TurbineDefinition& d = *config.definition;
  const aero::Rotor& rotor = d.rotor;
  generator_ = structure.find_dof("GenDOF");
  drivetrain_ = structure.find_dof("DrTrDOF");
  yaw_ = structure.find_dof("YawDOF");
  fore_aft_ = {structure.find_dof("TwFADOF1"), structure.find_dof("TwFADOF2")};
  side_side_ = {structure.find_dof("TwSSDOF1"), structure.find_dof("TwSSDOF2")};
  rotor_frame_ = structure.superstructure().frame_index(kRotorFrame);
  tower_base_frame_ = structure.superstructure().frame_index(kTowerBaseFrame);
  blade_root_frame_ = structure.superstructure().frame_index(blade_root_frame(0));
  const auto& members = structure.superstructure().members;
  for (std::size_t k = 0; k < members.size(); ++k) {
    if (blade_root_frame_ >= 0 && members[k].frame == blade_root_frame_) blade_member_ = static_cast<int>(k);
  }
  if (rotor_frame_ < 0) {
    throw meshes::InputError(
        fmt::format("{}: the structure carries no turbine (turbine_superstructure)", config.where));
  }
  if (rotor.blade_count > 3) {
    throw meshes::InputError(fmt::format("{}: {} blades, but the controllers' interface has 3 pitch demands",
                                         d.file.string(), rotor.blade_count));
  }
  const RotorAtRest rest = rotor_at_rest(config);
  const Eigen::Matrix3d& frame = rest.frame;
  apex_rest_ = rest.apex;
  shaft_rest_ = frame.col(0);
  hub_rest_ = apex_rest_;
  const double cone_c = std::cos(rotor.precone), cone_s = std::sin(rotor.precone);
  // As the BEM's rotor frame: ψ = 0 up, turning about the shaft.
  const auto radial_at = [&](double psi) -> Eigen::Vector3d {
    return -std::sin(psi) * frame.col(1) + std::cos(psi) * frame.col(2);
  };
  flexible_blades_ = structure.prescribed_count() > 0;
  for (int b = 0; b < rotor.blade_count; ++b) {
    Blade blade;
    blade.axes = rest.blades[std::size_t(b)];
    if (flexible_blades_) {
      const BladeModes modes(config, b);
      const Eigen::Index count = blade.modes = modes.count();
      if (count > 0) blade.first_dof = structure.find_dof(modes.dofs().front());
      for (const auto& node : rotor.nodes) {
        blade.deflection.push_back(Eigen::Matrix3d::Zero());
        blade.deflection.back().leftCols(count) = modes.deflection(node.span);
        blade.shortening.push_back(Eigen::Matrix3d::Zero());
        blade.shortening.back().topLeftCorner(count, count) = modes.shortening(node.span);
      }
      blade.tip_deflection.leftCols(count) = modes.deflection(modes.length());
    }
    blades_.push_back(std::move(blade));
  }
  if (d.dynamic_stall.enabled) {
    for (const auto& airfoil : rotor.airfoils) stall_.emplace_back(airfoil);
  }
  if (d.dynamic_inflow.enabled && config.induction_every_stage) {
    throw meshes::InputError(fmt::format(
        "{}: induction: stage solves the quasi-steady BEM at every stage, and the dynamic inflow of {} filters it "
        "once per step: choose one",
        config.where, d.file.string()));
  }
  const std::size_t n = rotor.nodes.size();
  for (const auto& node : rotor.nodes) distance_.push_back(rotor.hub_radius + node.span);
  weight_.assign(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) {  // trapezoids between the nodes, as AeroDyn integrates
    const double half = 0.5 * (distance_[k + 1] - distance_[k]);
    weight_[k] += half;
    weight_[k + 1] += half;
  }
  // A field that does not cover the rotor is refused now, not in the middle of the run: the tips at
  // rest at every 15° of azimuth.
  for (int k = 0; k < 24; ++k) {
    const Eigen::Vector3d radial = radial_at(2.0 * pi * k / 24.0);
    (void)wind_->velocity(0.0, apex_rest_ + rotor.tip_radius * (cone_c * radial + cone_s * shaft_rest_));
  }
  const Eigen::Vector3d hub_wind = wind_->velocity(0.0, apex_rest_);
  const double horizontal = std::hypot(hub_wind.x(), hub_wind.y());
  const SteadyState steady = horizontal > 0.1 ? steady_state(d, config.baseline, horizontal) : SteadyState{};
  initial_speed_ = config.initial_rotor_speed.value_or(steady.rotor_speed);
  initial_pitch_ = config.initial_pitch.value_or(horizontal > 0.1 ? steady.pitch : config.baseline.min_pitch);
  if (generator_ < 0 && initial_speed_ != 0.0) {
    throw meshes::InputError(
        fmt::format("{}: without GenDOF the generator is locked, but the rotor would start at {:.4g} rpm: give "
                    "initial_rotor_speed_rpm: 0 or add GenDOF to dofs",
                    config.where, initial_speed_ * rpm));
  }
}

void Turbine::initial_rates(Eigen::Ref<Eigen::VectorXd> v) const {
  if (generator_ >= 0) v[generator_] = initial_speed_;
}

double Turbine::rotor_azimuth(const Eigen::VectorXd& q) const {
  return (generator_ < 0 ? 0.0 : q[generator_]) + (drivetrain_ < 0 ? 0.0 : q[drivetrain_]);
}

double Turbine::nacelle_yaw(const Eigen::VectorXd& q) const { return config_.nacelle_yaw + (yaw_ < 0 ? 0.0 : q[yaw_]); }

double Turbine::rotor_speed(const Eigen::VectorXd& v) const {
  return generator_speed(v) + (drivetrain_ < 0 ? 0.0 : v[drivetrain_]);
}

ControllerInputs Turbine::measure(const Context& c, const Held& held) const {
  const double generator = ratio_ * generator_speed(c.v);
  const Eigen::Vector3d hub_wind = wind_->velocity(c.t, c.structure.carried_position(rotor_frame_, c.q, apex_rest_));
  ControllerInputs in;
  in.time = c.t;
  in.step = step_;
  in.generator_speed = generator;
  in.rotor_speed = rotor_speed(c.v);
  in.blade_pitch = held.demand.blade_pitch;
  in.generator_torque = held.demand.generator_torque;
  in.electrical_power = efficiency_ * held.demand.generator_torque * generator;
  in.hub_wind_speed = std::hypot(hub_wind.x(), hub_wind.y());
  in.azimuth = std::fmod(std::fmod(rotor_azimuth(c.q), 2.0 * pi) + 2.0 * pi, 2.0 * pi);
  in.nacelle_yaw = nacelle_yaw(c.q);
  return in;
}

std::any Turbine::initial_discrete_state(const Context& c) const {
  Held h;
  h.controller = controller_->initial_state();
  h.demand.blade_pitch.fill(initial_pitch_);
  const std::size_t elements = blades_.size() * distance_.size();
  h.axial.assign(elements, 0.0);
  h.tangential.assign(elements, 0.0);
  h.warm.assign(elements, aero::WarmStart{});
  h.inflow.assign(elements, aero::DynamicInflowState{});
  h.separation.assign(elements, std::nan(""));  // set from the first solve
  h.alpha.assign(elements, 0.0);
  h.time = c.t;
  const ControllerInputs in = measure(c, h);
  h.demand = controller_->step(in, h.controller);
  aerodynamics(c, h, Solve::FullUpdate, &h);
  return h;
}

void Turbine::update(const Context& c, std::any& discrete) const {
  auto& h = std::any_cast<Held&>(discrete);
  const ControllerInputs in = measure(c, h);
  h.demand = controller_->step(in, h.controller);
  aerodynamics(c, h, Solve::FullUpdate, &h);
}

void Turbine::save_discrete(const std::any& discrete, CheckpointWriter& out) const {
  const auto& h = std::any_cast<const Held&>(discrete);
  out(h);
  controller_->save_state(h.controller, out);
}

void Turbine::load_discrete(CheckpointReader& in, std::any& discrete) const {
  auto& h = std::any_cast<Held&>(discrete);
  in(h);
  controller_->load_state(in, h.controller);
}

Eigen::Vector3d Turbine::Blade::of(const Eigen::VectorXd& x) const {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  if (modes > 0) out.head(modes) = x.segment(first_dof, modes);
  return out;
}

void Turbine::prescribed_inputs(const std::any& discrete, Eigen::Ref<Eigen::VectorXd> u) const {
  if (!flexible_blades_) return;  // no allocation: this is every evaluation's
  const auto& h = std::any_cast<const Held&>(discrete);
  for (std::size_t b = 0; b < blades_.size(); ++b) u[Eigen::Index(b)] = h.demand.blade_pitch[b];
}

Eigen::VectorXd Turbine::prescribed(const Held& held) const {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(flexible_blades_ ? static_cast<Eigen::Index>(blades_.size()) : 0);
  for (Eigen::Index b = 0; b < u.size(); ++b) u[b] = held.demand.blade_pitch[std::size_t(b)];
  return u;
}

Turbine::Aero Turbine::aerodynamics(const Context& c, const Held& held, Solve solve, Held* update) const {
  const auto& p = c.platform();
  FrameMotion computed;
  if (!c.frames) computed = c.structure.carried_motion(rotor_frame_, c.q, c.v);
  const FrameMotion& rotor_motion = c.frames ? c.frames->frames[std::size_t(rotor_frame_)] : computed;
  const Eigen::Matrix3d& body = rotor_motion.rotation;  // platform axes at rest to world
  Aero a;
  a.axis = body * shaft_rest_;
  a.apex = rotor_motion.origin;
  // J v, not the frame's composed velocity: at rest it is exactly zero (the composed one can carry
  // round-off, which in still air would give the wake an arbitrary skew).
  const Eigen::Vector3d apex_velocity = rotor_motion.jacobian.topRows<3>() * c.v;
  const Eigen::Vector3d omega = rotor_motion.jacobian.bottomRows<3>() * c.v;
  a.apex_jacobian = rotor_motion.jacobian;
  // The skew of the wake: the wind at the apex relative to it, against the shaft.
  const Eigen::Vector3d relative = wind_->velocity(c.t, a.apex) - apex_velocity;
  const double axial = relative.dot(a.axis);
  const Eigen::Vector3d in_plane = relative - axial * a.axis;
  a.skew = std::atan2(in_plane.norm(), axial);
  const Eigen::Vector3d skew_direction = in_plane.norm() > 0.0 ? Eigen::Vector3d(in_plane.normalized()) : in_plane;
  const auto& tower = config_.definition->tower;
  const bool tower_potential = config_.definition->tower_potential;
  const Eigen::Vector3d tower_axis = p.rotation.col(2), tower_origin = p.position(Eigen::Vector3d::Zero());
  const std::size_t nodes = distance_.size();
  const aero::Rotor& rotor = bem_.rotor();
  const bool dynamic_stall = !stall_.empty(), dynamic_inflow = config_.definition->dynamic_inflow.enabled;
  const double stall_factor = config_.definition->dynamic_stall.time_constant_factor;
  const double elapsed = c.t - held.time;  // since the last update (FullUpdate)
  double disc_induction = 0.0, disc_weight = 0.0;
  for (std::size_t b = 0; b < blades_.size(); ++b) {
    const Blade& blade = blades_[b];
    const Eigen::Vector3d normal = body * blade.axes.normal, motion = body * blade.axes.motion;
    const Eigen::Vector3d along = body * blade.axes.along, radial = body * blade.axes.radial;
    const double pitch = held.demand.blade_pitch[b];
    const double cos_skew_azimuth = radial.dot(skew_direction);
    // A flexible blade's root axes turn with the pitch: its modes' deflections R_b B q_b, and their
    // generalized force (R_b B̃)ᵀ F, B̃ = B + e (S q_b)ᵀ.
    const bool flexible = blade.modes > 0;
    const Eigen::Vector3d qb = blade.of(c.q), vb = blade.of(c.v);
    const Eigen::Matrix3d root =
        flexible ? Eigen::Matrix3d(body * Eigen::AngleAxisd(-pitch, blade.axes.along)) : Eigen::Matrix3d(body);
    Eigen::Vector3d modal = Eigen::Vector3d::Zero(), blade_force = Eigen::Vector3d::Zero(),
                    blade_moment = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < nodes; ++k) {
      const std::size_t i = b * nodes + k;
      Eigen::Vector3d arm = distance_[k] * along, arm_rate = Eigen::Vector3d::Zero();
      Eigen::Matrix3d map;  // R_b B̃ at the node
      if (flexible) {
        const Eigen::Vector3d sq = blade.shortening[k] * qb;
        map.noalias() = root * blade.deflection[k];
        map.noalias() += along * sq.transpose();
        arm += root * (blade.deflection[k] * qb) + 0.5 * qb.dot(sq) * along;
        arm_rate.noalias() = map * vb;
      }
      const Eigen::Vector3d velocity = apex_velocity + omega.cross(arm) + arm_rate;
      Eigen::Vector3d wind = wind_->velocity(c.t, a.apex + arm);
      if (tower_potential) wind = aero::tower_potential_flow(tower, tower_axis, a.apex + arm - tower_origin, wind);
      const aero::ElementInflow inflow{
          .wind = {wind.dot(normal), wind.dot(motion), wind.dot(along)},
          .element_velocity = {velocity.dot(normal), velocity.dot(motion), velocity.dot(along)},
          .pitch = pitch,
          .skew_angle = a.skew,
          .cos_skew_azimuth = cos_skew_azimuth};
      aero::ElementSolution e;
      if (solve == Solve::Held && dynamic_inflow) {
        // The wake's induced velocity W is what the filter holds between updates, not a = −W/V_x: a
        // stage whose V_x differs from the update's (a flapping tip) sees V_x + W, not V_x (1 − a).
        const auto factors = aero::induction_factors(inflow, held.inflow[i].induced);
        e = bem_.solve_with_induction(k, inflow, factors.axial, factors.tangential, held.warm[i]);
      } else if (solve == Solve::Held) {
        e = bem_.solve_with_induction(k, inflow, held.axial[i], held.tangential[i], held.warm[i]);
      } else if (solve == Solve::Full) {
        aero::WarmStart warm = held.warm[i];
        e = bem_.solve(k, inflow, warm);
      } else {
        e = bem_.solve(k, inflow, update->warm[i]);
        disc_induction += e.axial_induction * distance_[k] * weight_[k];
        disc_weight += distance_[k] * weight_[k];
        double axial_induction = e.axial_induction, tangential_induction = e.tangential_induction;
        if (dynamic_inflow) {
          // Øye's filter on the induced velocity, over the time since the last update.
          const auto times = aero::oye_time_constants(held.disc_induction, rotor.tip_radius, held.disc_speed,
                                                      distance_[k] * std::cos(rotor.precone));
          aero::advance(update->inflow[i], aero::induced_velocity(inflow, axial_induction, tangential_induction), times,
                        elapsed);
          const auto filtered = aero::induction_factors(inflow, update->inflow[i].induced);
          axial_induction = filtered.axial;
          tangential_induction = filtered.tangential;
          e = bem_.solve_with_induction(k, inflow, axial_induction, tangential_induction, update->warm[i]);
        }
        update->axial[i] = axial_induction;
        update->tangential[i] = tangential_induction;
        if (dynamic_stall) {
          const double f0 = update->separation[i];
          const double alpha0 = update->alpha[i];
          std::size_t hint = update->warm[i].polar_hint;
          const auto& model = stall_[rotor.nodes[k].airfoil];
          update->separation[i] =
              std::isnan(f0) ? model.steady_separation(e.angle_of_attack, reynolds(k, inflow), hint)
                             : model.advance(f0, alpha0, e.angle_of_attack, reynolds(k, inflow), e.relative_speed,
                                             rotor.nodes[k].chord, elapsed, hint, stall_factor);
          update->alpha[i] = e.angle_of_attack;
        }
      }
      if (dynamic_stall) {
        const Held& source = update ? *update : held;
        std::size_t hint = source.warm[i].polar_hint;
        const auto& model = stall_[rotor.nodes[k].airfoil];
        e = aero::with_coefficients(
            e, model.coefficients(e.angle_of_attack, reynolds(k, inflow), source.separation[i], hint),
            rotor.air_density, rotor.nodes[k].chord);
      }
      const Eigen::Vector3d load = weight_[k] * (e.normal_force * normal + e.tangential_force * motion);
      blade_force += load;
      blade_moment += arm.cross(load);
      if (flexible) modal.noalias() += map.transpose() * load;
      a.disc_wind += wind - velocity;
    }
    a.modal[b] = modal;
    a.blade_force[b] = blade_force;
    a.blade_moment[b] = blade_moment;
    a.force += blade_force;
    a.moment += blade_moment;
  }
  a.disc_wind /= static_cast<double>(blades_.size() * nodes);
  if (update) {
    update->q = c.q;
    update->v = c.v;
    update->aero = a;
    update->time = c.t;
    update->disc_induction = disc_weight > 0.0 ? disc_induction / disc_weight : 0.0;
    update->disc_speed = std::max(a.disc_wind.dot(a.axis), 0.1);
  }
  return a;
}

Turbine::Aero Turbine::loads_at(const Context& c, const Held& held) const {
  // At the last update's own state (a step's first stage, the outputs) its sums are these loads.
  if (c.t == held.time && c.q == held.q && c.v == held.v) return held.aero;
  return aerodynamics(c, held, config_.induction_every_stage ? Solve::Full : Solve::Held, nullptr);
}

double Turbine::reynolds(std::size_t node, const aero::ElementInflow& inflow) const {
  const Eigen::Vector3d relative = inflow.wind - inflow.element_velocity;
  return std::hypot(relative.x(), relative.y()) * bem_.rotor().nodes[node].chord / bem_.rotor().kinematic_viscosity;
}

void Turbine::add_loads(const Context& c, Eigen::Ref<const Eigen::VectorXd>, const std::any& discrete, Loads& loads,
                        Eigen::Ref<Eigen::VectorXd>, std::vector<double>&) const {
  const auto& h = std::any_cast<const Held&>(discrete);
  const Aero a = loads_at(c, h);
  // The rotor's wrench at the apex through its Jacobian (the platform, the tower's modes, the yaw,
  // the shaft); the generator's torque pair acts between the generator and the nacelle, on its DOF only.
  Eigen::Matrix<double, 6, 1> wrench;
  wrench << a.force, a.moment;
  loads.generalized().noalias() += a.apex_jacobian.transpose() * wrench;
  for (std::size_t b = 0; b < blades_.size(); ++b) {
    const Blade& blade = blades_[b];
    if (blade.modes > 0) loads.generalized().segment(blade.first_dof, blade.modes) += a.modal[b].head(blade.modes);
  }
  if (generator_ >= 0) loads.generalized()[generator_] -= ratio_ * h.demand.generator_torque;
}

std::vector<ChannelInfo> Turbine::channels() const {
  std::vector<ChannelInfo> c = {
      {"Wind1VelX", "m/s", "wind velocity at the hub's rest position, global x"},
      {"Wind1VelY", "m/s", "wind velocity at the hub's rest position, global y"},
      {"Wind1VelZ", "m/s", "wind velocity at the hub's rest position, global z"},
      {"Azimuth", "deg", "rotor azimuth, blade 1 from up"},
      {"RotSpeed", "rpm", "rotor speed"},
      {"GenSpeed", "rpm", "generator speed"},
      {"GenTq", "kN-m", "generator torque, high-speed shaft"},
      {"GenPwr", "kW", "electrical power"},
      {"NacYaw", "deg", "nacelle yaw, fixed angle plus YawDOF"},
      {"TTDspFA", "m", "tower-top fore-aft deflection (tower-base x), TwFADOF1 + TwFADOF2"},
      {"TTDspSS", "m", "tower-top side-side deflection (tower-base y), TwSSDOF1 + TwSSDOF2"},
  };
  if (drivetrain_ >= 0)
    c.push_back({"LSShftTq", "kN-m", "low-speed shaft torque of the drivetrain's spring and damper"});
  if (!blades_.empty() && blades_.front().modes > 0) {
    c.push_back({"OoPDefl1", "m", "blade 1 tip's deflection out of the plane of rotation (coned axes, downwind)"});
    c.push_back(
        {"IPDefl1", "m", "blade 1 tip's deflection in the plane of rotation (coned axes, to the trailing edge)"});
  }
  if (blade_member_ >= 0) {
    c.push_back(
        {"RootMxc1", "kN-m", "blade 1 root's in-plane bending moment about the coned x (aero, gravity, inertia)"});
    c.push_back({"RootMyc1", "kN-m", "blade 1 root's out-of-plane bending moment about the coned y"});
  }
  if (tower_base_frame_ >= 0) {
    c.push_back(
        {"TwrBsMxt", "kN-m", "tower base's side-side moment about its x (everything above: aero, gravity, inertia)"});
    c.push_back({"TwrBsMyt", "kN-m", "tower base's fore-aft moment about its y"});
  }
  for (std::size_t b = 1; b <= blades_.size(); ++b) {
    c.push_back({fmt::format("BldPitch{}", b), "deg", fmt::format("pitch of blade {}", b)});
  }
  c.insert(c.end(), {
                        {"RtAeroFxh", "N", "rotor aerodynamic force along the shaft"},
                        {"RtAeroMxh", "N-m", "rotor aerodynamic torque about the shaft"},
                        {"RtAeroPwr", "W", "rotor aerodynamic power"},
                        {"RtAeroCp", "-", "rotor power coefficient (on RtVAvgxh)"},
                        {"RtAeroCt", "-", "rotor thrust coefficient (on RtVAvgxh)"},
                        {"RtTSR", "-", "tip-speed ratio (on RtVAvgxh)"},
                        {"RtVAvgxh", "m/s", "disc-averaged relative wind along the shaft"},
                        {"RtSkew", "deg", "skew angle of the inflow at the hub"},
                    });
  return c;
}

void Turbine::outputs(const Context& c, Eigen::Ref<const Eigen::VectorXd>, const std::any& discrete,
                      Eigen::Ref<Eigen::VectorXd> values) const {
  const auto& h = std::any_cast<const Held&>(discrete);
  const Aero a = loads_at(c, h);
  const aero::Rotor& rotor = bem_.rotor();
  const double speed = rotor_speed(c.v), generator = ratio_ * generator_speed(c.v);
  const double radius = rotor.tip_radius * std::cos(rotor.precone);
  const double area_q = 0.5 * rotor.air_density * pi * radius * radius;
  const Eigen::Vector3d hub_wind = wind_->velocity(c.t, hub_rest_);
  const double thrust = a.force.dot(a.axis), torque = a.moment.dot(a.axis), power = torque * speed;
  const double v = a.disc_wind.dot(a.axis);
  Eigen::Index k = 0;
  for (double x : {hub_wind.x(), hub_wind.y(), hub_wind.z()}) values[k++] = x;
  values[k++] = std::fmod(std::fmod(rotor_azimuth(c.q), 2.0 * pi) + 2.0 * pi, 2.0 * pi) * degrees;
  values[k++] = speed * rpm;
  values[k++] = generator * rpm;
  values[k++] = h.demand.generator_torque / 1000.0;
  values[k++] = efficiency_ * h.demand.generator_torque * generator / 1000.0;
  values[k++] = nacelle_yaw(c.q) * degrees;
  const auto sum = [&](const std::array<int, 2>& dofs) {
    return (dofs[0] < 0 ? 0.0 : c.q[dofs[0]]) + (dofs[1] < 0 ? 0.0 : c.q[dofs[1]]);
  };
  values[k++] = sum(fore_aft_);
  values[k++] = sum(side_side_);
  if (drivetrain_ >= 0) {
    const auto& d = *config_.definition;
    values[k++] = (d.drivetrain_stiffness * c.q[drivetrain_] + d.drivetrain_damping * c.v[drivetrain_]) / 1000.0;
  }
  if (!blades_.empty() && blades_.front().modes > 0) {
    // The tip's deflection in the blade's root axes, pitched, seen in its coned (unpitched) axes.
    const Blade& blade = blades_.front();
    const Eigen::Vector3d tip =
        Eigen::AngleAxisd(-h.demand.blade_pitch[0], blade.axes.along) * (blade.tip_deflection * blade.of(c.q));
    values[k++] = tip.dot(blade.axes.normal);
    values[k++] = tip.dot(blade.axes.trailing);
  }
  // The load channels: at a cut, the moment of what is outboard of it — its aerodynamic loads, its
  // weight and its inertia at q̈ (NaN where q̈ is not known).
  const Eigen::VectorXd u = prescribed(h);
  const auto moment_at = [&](const FrameMotion& cut, int member, const Eigen::Vector3d& force,
                             const Eigen::Vector3d& about_apex) -> Eigen::Vector3d {
    if (!c.a) return Eigen::Vector3d::Constant(std::nan(""));
    const auto w = c.structure.carried_weight_and_inertia(c.q, c.v, *c.a, u, cut.origin, member);
    return w.tail<3>() + about_apex + (a.apex - cut.origin).cross(force);
  };
  if (blade_member_ >= 0) {
    const FrameMotion root = c.structure.carried_motion(blade_root_frame_, c.q, c.v, u);
    const Eigen::Vector3d m = moment_at(root, blade_member_, a.blade_force[0], a.blade_moment[0]);
    // In the blade's coned axes: its root frame's with the pitch turned back.
    const Blade& blade = blades_.front();
    const Eigen::Matrix3d coned = root.rotation * Eigen::AngleAxisd(h.demand.blade_pitch[0], blade.axes.along);
    values[k++] = m.dot(coned * blade.axes.normal) / 1000.0;
    values[k++] = m.dot(coned * blade.axes.trailing) / 1000.0;
  }
  if (tower_base_frame_ >= 0) {
    const FrameMotion base = c.structure.carried_motion(tower_base_frame_, c.q, c.v, u);
    const Eigen::Vector3d m = base.rotation.transpose() * moment_at(base, -1, a.force, a.moment);
    values[k++] = m.x() / 1000.0;
    values[k++] = m.y() / 1000.0;
  }
  for (std::size_t b = 0; b < blades_.size(); ++b) values[k++] = h.demand.blade_pitch[b] * degrees;
  values[k++] = thrust;
  values[k++] = torque;
  values[k++] = power;
  // On the disc's relative wind: below 0.1 m/s (still air, a parked rotor swaying) they mean nothing: 0.
  const bool wind = v > 0.1;
  values[k++] = wind ? power / (area_q * v * v * v) : 0.0;
  values[k++] = wind ? thrust / (area_q * v * v) : 0.0;
  values[k++] = wind ? speed * radius / v : 0.0;
  values[k++] = v;
  values[k++] = a.skew * degrees;
}

}  // namespace tdsim
