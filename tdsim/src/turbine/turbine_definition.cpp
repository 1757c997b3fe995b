// The turbine file and the fixed-base steady state (tdsim/src/turbine/README.md). SI units.
#include "tdsim/turbine/turbine_definition.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "meshes/config.hpp"
#include "meshes/error.hpp"

namespace tdsim {

namespace {

constexpr double deg = std::numbers::pi / 180.0;

aero::BemOptions read_bem_options(const meshes::ConfigNode& node) {
  node.allow_only({"tip_loss", "hub_loss", "tangential_induction", "drag_in_induction", "skewed_wake", "tolerance",
                   "tower_potential", "dynamic_stall", "stall_time_constant", "dynamic_inflow"});
  aero::BemOptions o;
  o.tip_loss = node.boolean_or("tip_loss", o.tip_loss);
  o.hub_loss = node.boolean_or("hub_loss", o.hub_loss);
  o.tangential_induction = node.boolean_or("tangential_induction", o.tangential_induction);
  o.drag_in_induction = node.boolean_or("drag_in_induction", o.drag_in_induction);
  o.skewed_wake = node.boolean_or("skewed_wake", o.skewed_wake);
  if (node.has("tolerance")) o.tolerance = node.positive("tolerance");
  return o;
}

double non_negative(const meshes::ConfigNode& node, const std::string& key) {
  const double value = node.number(key);
  if (!(value >= 0.0)) node.child(key).fail(fmt::format("expected zero or more, got {}", value));
  return value;
}

/// `sections:` rows of `columns` numbers, fractions from 0 to 1 increasing; `positive` the columns
/// that must be > 0 (masses, stiffnesses).
std::vector<std::vector<double>> read_sections(const meshes::ConfigNode& node, std::size_t columns,
                                               const std::string& layout, const std::vector<std::size_t>& positive) {
  const meshes::ConfigNode sections = node.child("sections");
  if (!sections.is_sequence() || sections.size() < 2) sections.fail("expected at least two sections");
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < sections.size(); ++k) {
    const auto row = sections.element(k);
    auto v = row.as_numbers();
    if (v.size() != columns) row.fail(fmt::format("expected [{}]", layout));
    if (k == 0 && v[0] != 0.0)
      row.fail(fmt::format("expected the first section at fraction 0 (the root), got {}", v[0]));
    if (k > 0 && !(v[0] > rows.back()[0])) {
      row.fail(fmt::format("expected fractions increasing, got {} after {}", v[0], rows.back()[0]));
    }
    if (k + 1 == sections.size() && v[0] != 1.0) {
      row.fail(fmt::format("expected the last section at fraction 1 (the tip), got {}", v[0]));
    }
    for (const std::size_t c : positive) {
      if (!(v[c] > 0.0)) row.fail(fmt::format("expected a positive mass per length and stiffness ([{}])", layout));
    }
    rows.push_back(std::move(v));
  }
  return rows;
}

/// A bending plane: `mass_column` and `stiffness_column` of the sections, and `plane:` with
/// damping_ratios and mode_shapes (ElastoDyn's coefficients of ξ² … ξ⁶, Σ = 1 within ElastoDyn's 0.001).
BendingPlane read_plane(const meshes::ConfigNode& node, const std::string& name,
                        const std::vector<std::vector<double>>& sections, std::size_t mass_column,
                        std::size_t stiffness_column, std::size_t modes) {
  BendingPlane p;
  for (const auto& row : sections) p.stations.push_back({row[0], row[mass_column], row[stiffness_column]});
  const meshes::ConfigNode plane = node.child(name);
  plane.allow_only({"damping_ratios", "mode_shapes"});
  const meshes::ConfigNode shapes = plane.child("mode_shapes"), damping = plane.child("damping_ratios");
  if (!shapes.is_sequence() || shapes.size() != modes) shapes.fail(fmt::format("expected {} mode shapes", modes));
  p.damping_ratios = damping.as_numbers();
  if (p.damping_ratios.size() != modes) damping.fail(fmt::format("expected {} damping ratios", modes));
  for (const double ratio : p.damping_ratios) {
    if (!(ratio >= 0.0 && ratio < 1.0)) damping.fail("expected damping ratios of critical in [0, 1)");
  }
  for (std::size_t k = 0; k < modes; ++k) {
    const auto row = shapes.element(k);
    ModeShape shape = ModeShape::polynomial(row.as_numbers());
    if (shape.coefficients().size() != 5) row.fail("expected the 5 coefficients of x^2 ... x^6");
    const double sum = shape.value(1.0);
    if (std::abs(sum - 1.0) > 1e-3) {
      row.fail(
          fmt::format("the mode shape's coefficients sum to {:.6g}; they must sum to 1 (a unit tip deflection)", sum));
    }
    p.mode_shapes.push_back(std::move(shape));
  }
  return p;
}

TowerStructure read_tower_structure(const meshes::ConfigNode& node) {
  node.allow_only({"base_height", "sections", "fore_aft", "side_side"});
  const std::string layout = "fraction, mass per length, EI fore-aft, EI side-side";
  const auto sections = read_sections(node, 4, layout, {1, 2, 3});
  TowerStructure t;
  t.base_height = node.number("base_height");
  t.fore_aft = read_plane(node, "fore_aft", sections, 1, 2, 2);
  t.side_side = read_plane(node, "side_side", sections, 1, 3, 2);
  return t;
}

/// `tower:`: the aerodynamic stations and the structure.
void read_tower(const meshes::ConfigNode& tower, TurbineDefinition& t) {
  tower.allow_only({"stations", "structure"});
  if (const auto structure = tower.optional_child("structure")) t.tower_structure = read_tower_structure(*structure);
  if (const auto stations = tower.optional_child("stations")) {
    if (!stations->is_sequence() || stations->size() < 2) stations->fail("expected at least two tower stations");
    for (std::size_t k = 0; k < stations->size(); ++k) {
      const auto row = stations->element(k);
      const auto v = row.as_numbers();
      if (v.size() != 3) row.fail("expected [elevation, diameter, drag coefficient]");
      if (!(v[1] > 0.0)) row.fail(fmt::format("expected a diameter > 0 m, got {}", v[1]));
      if (k > 0 && !(v[0] > t.tower.back().elevation)) row.fail("expected elevations increasing");
      t.tower.push_back({.elevation = v[0], .diameter = v[1], .drag = v[2]});
    }
  }
}

BladeStructure read_blade_structure(const meshes::ConfigNode& node) {
  node.allow_only({"sections", "flap", "edge"});
  const std::string layout = "fraction, pitch axis, structural twist (deg), mass per length, EI flapwise, EI edgewise";
  const auto sections = read_sections(node, 6, layout, {3, 4, 5});
  BladeStructure b;
  for (const auto& row : sections) {
    b.pitch_axis.push_back(row[1]);
    b.structural_twist.push_back(row[2] * deg);
  }
  b.flap = read_plane(node, "flap", sections, 3, 4, 2);
  b.edge = read_plane(node, "edge", sections, 3, 5, 1);
  return b;
}

}  // namespace

double TurbineDefinition::tower_top_height() const {
  return rotor.hub_height - shaft_height - rotor.overhang * std::sin(rotor.shaft_tilt);
}

Eigen::Vector3d TurbineDefinition::shaft_axis() const {
  return {std::cos(rotor.shaft_tilt), 0.0, std::sin(rotor.shaft_tilt)};
}

Eigen::Vector3d TurbineDefinition::rotor_up() const {
  return {-std::sin(rotor.shaft_tilt), 0.0, std::cos(rotor.shaft_tilt)};
}

Eigen::Vector3d TurbineDefinition::apex() const {
  // ElastoDyn: the apex lies OverHang along the shaft from where the shaft crosses the yaw axis.
  return Eigen::Vector3d(0.0, 0.0, shaft_height) + rotor.overhang * shaft_axis();
}

double TurbineDefinition::rotor_inertia() const {
  const double cone = std::cos(rotor.precone);
  const double about_apex = blade_second_moment + 2.0 * rotor.hub_radius * blade_first_moment +
                            rotor.hub_radius * rotor.hub_radius * blade_mass;
  return hub_inertia + rotor.blade_count * about_apex * cone * cone;
}

meshes::MassProperties TurbineDefinition::rotor_mass_in_rotor_frame() const {
  // Each blade a line of mass along its coned pitch axis: J = ∫ m ρ² about the apex, ρ = hub radius + span.
  const double b = rotor.blade_count, cone_c = std::cos(rotor.precone), cone_s = std::sin(rotor.precone);
  const double about_apex = blade_second_moment + 2.0 * rotor.hub_radius * blade_first_moment +
                            rotor.hub_radius * rotor.hub_radius * blade_mass;
  const double blade_cog = blade_mass > 0.0 ? rotor.hub_radius + blade_first_moment / blade_mass : 0.0;
  meshes::MassProperties m;
  m.mass = hub_mass + b * blade_mass;
  const double axial = m.mass > 0.0 ? (hub_mass * hub_cm + b * blade_mass * blade_cog * cone_s) / m.mass : 0.0;
  m.cog = Eigen::Vector3d(axial, 0.0, 0.0);
  // About the apex: the polar moment, and (three or more blades being axisymmetric) the transverse one.
  const double polar = hub_inertia + b * about_apex * cone_c * cone_c;
  const double transverse = 0.5 * hub_inertia + 0.5 * b * about_apex * cone_c * cone_c +
                            b * about_apex * cone_s * cone_s + hub_mass * hub_cm * hub_cm;
  m.inertia =
      Eigen::Vector3d(polar, transverse - m.mass * axial * axial, transverse - m.mass * axial * axial).asDiagonal();
  return m;
}

meshes::MassProperties TurbineDefinition::rotor_nacelle_mass() const {
  meshes::MassProperties rotor = rotor_mass_in_rotor_frame();
  Eigen::Matrix3d frame;  // rotor frame → nacelle axes: x the shaft, z up in its vertical plane
  frame << shaft_axis(), rotor_up().cross(shaft_axis()), rotor_up();
  rotor.cog = apex() + frame * rotor.cog;
  rotor.inertia = frame * rotor.inertia * frame.transpose();
  return meshes::combined(nacelle, rotor);
}

Beam TurbineDefinition::tower_beam(bool fore_aft, double gravity) const {
  if (!tower_structure) {
    throw meshes::InputError(fmt::format("{}: the tower has no structure (tower.structure)", file.string()));
  }
  const meshes::MassProperties top = rotor_nacelle_mass();
  Beam b;
  b.name = fmt::format("{}: tower.structure ({})", file.string(), fore_aft ? "fore-aft" : "side-side");
  b.length = tower_top_height() - tower_structure->base_height;
  b.stations = (fore_aft ? tower_structure->fore_aft : tower_structure->side_side).stations;
  // Fore-aft the top turns about the nacelle's y axis, side-side about its x axis.
  b.tip = {top.mass, top.cog.z(), fore_aft ? top.inertia(1, 1) : top.inertia(0, 0)};
  b.axial_gravity = gravity;
  return b;
}

Beam TurbineDefinition::blade_beam(bool flap, double rotor_speed) const {
  if (!blade_structure) {
    throw meshes::InputError(fmt::format("{}: the blades have no structure (blades.structure)", file.string()));
  }
  Beam b;
  b.name = fmt::format("{}: blades.structure ({})", file.string(), flap ? "flap" : "edge");
  b.length = rotor.tip_radius - rotor.hub_radius;
  b.stations = (flap ? blade_structure->flap : blade_structure->edge).stations;
  b.rotor_speed = rotor_speed;
  b.root_radius = rotor.hub_radius;
  b.in_plane_of_rotation = !flap;
  return b;
}

TurbineDefinition read_turbine_file(const std::filesystem::path& path,
                                    const std::optional<std::filesystem::path>& tower_file) {
  const meshes::ConfigNode root = meshes::ConfigNode::load_file(path);
  root.allow_only({"rotor", "aerodynamics", "tower", "nacelle", "hub", "blades", "drivetrain", "controller"});
  TurbineDefinition t;
  t.file = path;
  t.rotor = aero::read_rotor(root.child("rotor"));
  if (const auto a = root.optional_child("aerodynamics")) {
    t.aerodynamics = read_bem_options(*a);
    t.tower_potential = a->boolean_or("tower_potential", false);
    t.dynamic_stall.enabled = a->boolean_or("dynamic_stall", false);
    if (a->has("stall_time_constant")) t.dynamic_stall.time_constant_factor = a->positive("stall_time_constant");
    t.dynamic_inflow.enabled = a->boolean_or("dynamic_inflow", false);
  }
  if (tower_file) {
    const meshes::ConfigNode replacement = meshes::ConfigNode::load_file(*tower_file);
    replacement.allow_only({"tower"});
    read_tower(replacement.child("tower"), t);
  } else if (const auto tower = root.optional_child("tower")) {
    read_tower(*tower, t);
  }
  if (t.tower_potential && t.tower.empty())
    root.child("aerodynamics").child("tower_potential").fail("the tower's influence needs its stations (tower:)");

  const meshes::ConfigNode nacelle = root.child("nacelle");
  nacelle.allow_only({"shaft_height", "mass", "cog", "inertia", "yaw_stiffness", "yaw_damping"});
  t.shaft_height = nacelle.number("shaft_height");
  t.nacelle.mass = non_negative(nacelle, "mass");
  t.nacelle.cog = nacelle.vector3_or("cog", Eigen::Vector3d::Zero());
  const Eigen::Vector3d inertia = nacelle.vector3_or("inertia", Eigen::Vector3d::Zero());
  if (!(inertia.minCoeff() >= 0.0)) nacelle.child("inertia").fail("expected principal inertias of zero or more");
  t.nacelle.inertia = inertia.asDiagonal();
  t.yaw_stiffness = nacelle.has("yaw_stiffness") ? non_negative(nacelle, "yaw_stiffness") : 0.0;
  t.yaw_damping = nacelle.has("yaw_damping") ? non_negative(nacelle, "yaw_damping") : 0.0;

  const meshes::ConfigNode hub = root.child("hub");
  hub.allow_only({"mass", "inertia", "cm"});
  t.hub_mass = non_negative(hub, "mass");
  t.hub_inertia = non_negative(hub, "inertia");
  t.hub_cm = hub.number_or("cm", 0.0);

  const meshes::ConfigNode blades = root.child("blades");
  blades.allow_only({"mass", "first_moment", "second_moment", "structure"});
  t.blade_mass = non_negative(blades, "mass");
  t.blade_first_moment = non_negative(blades, "first_moment");
  t.blade_second_moment = non_negative(blades, "second_moment");
  const double span = t.rotor.tip_radius - t.rotor.hub_radius;
  if (t.blade_first_moment > t.blade_mass * span * (1.0 + 1e-9) ||
      t.blade_second_moment > t.blade_first_moment * span * (1.0 + 1e-9)) {
    blades.fail(fmt::format("the first and second mass moments put the blade's mass beyond its {:g} m span", span));
  }
  if (const auto structure = blades.optional_child("structure")) t.blade_structure = read_blade_structure(*structure);

  const meshes::ConfigNode drivetrain = root.child("drivetrain");
  drivetrain.allow_only(
      {"gearbox_ratio", "generator_inertia", "generator_efficiency", "torsional_stiffness", "torsional_damping"});
  t.gearbox_ratio = drivetrain.positive("gearbox_ratio");
  t.generator_inertia = non_negative(drivetrain, "generator_inertia");
  t.generator_efficiency = drivetrain.positive("generator_efficiency");
  if (t.generator_efficiency > 1.0)
    drivetrain.child("generator_efficiency").fail("expected an efficiency of at most 1");
  t.drivetrain_stiffness =
      drivetrain.has("torsional_stiffness") ? non_negative(drivetrain, "torsional_stiffness") : 0.0;
  t.drivetrain_damping = drivetrain.has("torsional_damping") ? non_negative(drivetrain, "torsional_damping") : 0.0;

  if (const auto c = root.optional_child("controller")) t.controller = parse_baseline_parameters(*c);
  return t;
}

namespace {

/// Aerodynamic minus generator torque on the low-speed shaft at (Ω, θ), N m.
struct TorqueBalance {
  const TurbineDefinition& turbine;
  const BaselineParameters& controller;
  aero::BladeElementMomentum bem;
  aero::OperatingPoint point;
  std::vector<aero::WarmStart> warm;

  aero::RotorLoads loads(double rotor_speed, double pitch) {
    point.rotor_speed = rotor_speed;
    point.pitch = pitch;
    return bem.evaluate(point, warm);
  }
  double generator_torque(double rotor_speed, double pitch) const {
    return controller.steady_torque(turbine.gearbox_ratio * rotor_speed, pitch);
  }
  double residual(double rotor_speed, double pitch) {
    return loads(rotor_speed, pitch).torque - turbine.gearbox_ratio * generator_torque(rotor_speed, pitch);
  }
};

/// The root of f in [lo, hi] (f(lo) > 0 ≥ f(hi)) by bisection to `tolerance`.
template <class F>
double bisect(F&& f, double lo, double hi, double tolerance) {
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

SteadyState steady_state(const TurbineDefinition& turbine, const BaselineParameters& controller, double wind_speed) {
  if (!(wind_speed > 0.0)) throw meshes::InputError(fmt::format("expected a wind speed > 0 m/s, got {}", wind_speed));
  TorqueBalance balance{turbine, controller, aero::BladeElementMomentum(turbine.rotor, turbine.aerodynamics), {}, {}};
  balance.point.wind = wind_speed * Eigen::Vector3d(turbine.shaft_axis().x(), 0.0, turbine.rotor_up().x());
  const double reference = controller.reference_speed / turbine.gearbox_ratio;
  double speed = reference, pitch = controller.min_pitch;
  if (balance.residual(reference, pitch) <= 0.0) {
    // Below rated: the fastest balance below the reference speed (the stable one), found by a scan down.
    const int steps = 60;
    double hi = reference, lo = reference;
    for (int k = 1; k <= steps; ++k) {
      lo = reference * (1.0 - double(k) / steps);
      if (balance.residual(lo, pitch) > 0.0) break;
      hi = lo;
    }
    speed = bisect([&](double w) { return balance.residual(w, pitch); }, lo, hi, 1e-9 * reference);
  } else {
    // Region 3: the pitch loop holds the reference speed; feathering lowers the aerodynamic torque.
    double lo = pitch, hi = pitch;
    while (hi < controller.max_pitch && balance.residual(reference, hi) > 0.0) {
      lo = hi;
      hi = std::min(hi + 0.5 * deg, controller.max_pitch);
    }
    pitch = bisect([&](double p) { return balance.residual(reference, p); }, lo, hi, 1e-9);
  }
  const aero::RotorLoads loads = balance.loads(speed, pitch);
  SteadyState s;
  s.wind_speed = wind_speed;
  s.rotor_speed = speed;
  s.pitch = pitch;
  s.generator_torque = balance.generator_torque(speed, pitch);
  s.electrical_power = turbine.generator_efficiency * s.generator_torque * turbine.gearbox_ratio * speed;
  s.thrust = loads.thrust;
  s.power_coefficient = loads.power_coefficient;
  s.thrust_coefficient = loads.thrust_coefficient;
  s.tip_speed_ratio = speed * turbine.rotor.tip_radius * std::cos(turbine.rotor.precone) / wind_speed;
  return s;
}

}  // namespace tdsim
