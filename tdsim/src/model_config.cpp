#include "tdsim/model_config.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "meshes/config.hpp"
#include "meshes/error.hpp"
#include "meshes/files.hpp"
#include "tdsim/hydro_database.hpp"
#include "tdsim/integrators.hpp"
#include "tdsim/mooring/mooring_file.hpp"

namespace tdsim {

namespace {

using meshes::ConfigNode;

double non_negative_or(const ConfigNode& node, const std::string& key, double fallback) {
  const double v = node.number_or(key, fallback);
  if (!(v >= 0.0)) node.child(key).fail(fmt::format("expected a number >= 0, got {}", v));
  return v;
}

/// `{surge: 1e5, surge-pitch: -2.8e6}` (a pair sets both (i, j) and (j, i)) or `{matrix: [[..], ..]}`.
NamedMatrix parse_named_matrix(const ConfigNode& node) {
  NamedMatrix m;
  m.where = node.where();
  if (!node.is_map())
    node.fail("expected a map of DOF names (e.g. {surge: 1.0e5, surge-pitch: -2.8e6}) or {matrix: [[..]]}");
  if (node.has("matrix")) {
    node.allow_only({"matrix"});
    const auto rows = node.child("matrix");
    const auto n = rows.size();
    Eigen::MatrixXd full(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) {
      const auto row = rows.element(i).as_numbers();
      if (row.size() != n) rows.element(i).fail(fmt::format("expected {} numbers (a square matrix)", n));
      for (std::size_t j = 0; j < n; ++j) full(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = row[j];
    }
    m.full = full;
    return m;
  }
  for (const auto& key : node.keys()) {
    const auto value = node.child(key);
    const auto dash = key.find('-');
    NamedEntry e{key.substr(0, dash), dash == std::string::npos ? key.substr(0, dash) : key.substr(dash + 1),
                 value.as_number(), value.where()};
    m.entries.push_back(e);
  }
  return m;
}

NamedVector parse_named_vector(const ConfigNode& node) {
  NamedVector v;
  if (!node.is_map()) node.fail("expected a map of DOF names to numbers (e.g. {heave: -1.6e6})");
  for (const auto& key : node.keys()) {
    const auto value = node.child(key);
    v.entries.push_back({key, key, value.as_number(), value.where()});
  }
  return v;
}

Attachment parse_attachment(const ConfigNode& node) {
  node.allow_only({"name", "mass", "cog", "inertia"});
  Attachment a;
  a.name = node.string("name");
  a.mass.mass = node.positive("mass");
  a.mass.cog = node.vector3("cog");
  const auto inertia = node.child("inertia");
  const auto i = inertia.as_numbers();
  if (i.size() != 6) inertia.fail("expected [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about the cog, kg m²");
  a.mass.inertia << i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2];
  return a;
}

/// `structure: {flexible_modes: [{name, mass, stiffness, damping}, …]}`: each value a number (the
/// diagonal) or a list with one number per flexible mode (its row of the modal matrix).
FlexibleModes parse_flexible_modes(const ConfigNode& structure) {
  structure.allow_only({"flexible_modes"});
  const auto list = structure.child("flexible_modes");
  FlexibleModes f;
  f.where = list.where();
  const auto n = static_cast<Eigen::Index>(list.size());
  f.mass = f.stiffness = f.damping = Eigen::MatrixXd::Zero(n, n);
  const std::array<std::pair<const char*, Eigen::MatrixXd*>, 3> matrices{
      {{"mass", &f.mass}, {"stiffness", &f.stiffness}, {"damping", &f.damping}}};
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto entry = list.element(static_cast<std::size_t>(i));
    entry.allow_only({"name", "mass", "stiffness", "damping"});
    f.names.push_back(entry.string("name"));
    for (const auto& name : std::vector<std::string>(f.names.begin(), f.names.end() - 1)) {
      if (name == f.names.back()) entry.child("name").fail(fmt::format("the flexible mode '{}' is named twice", name));
    }
    for (auto [key, matrix] : matrices) {
      if (!entry.has(key)) {
        if (std::string(key) != "damping") entry.fail(fmt::format("missing key '{}'", key));
        continue;
      }
      const auto value = entry.child(key);
      if (value.is_scalar()) {
        (*matrix)(i, i) = value.as_number();
        continue;
      }
      const auto row = value.as_numbers();
      if (static_cast<Eigen::Index>(row.size()) != n) {
        value.fail(fmt::format("expected a number or a row of {} numbers (one per flexible mode)", n));
      }
      for (Eigen::Index j = 0; j < n; ++j) (*matrix)(i, j) = row[static_cast<std::size_t>(j)];
    }
  }
  for (auto [key, matrix] : matrices) {
    const double scale = matrix->cwiseAbs().maxCoeff();
    if ((*matrix - matrix->transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
      list.fail(
          fmt::format("the flexible modes' {} matrix is not symmetric (row i, column j must equal row j, "
                      "column i)",
                      key));
    }
  }
  if (Eigen::LLT<Eigen::MatrixXd>(f.mass).info() != Eigen::Success) {
    list.fail("the flexible modes' mass matrix must be positive definite (every modal mass > 0)");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> damping(f.damping);
  if (n > 0 && damping.eigenvalues().minCoeff() < -1e-9 * f.damping.cwiseAbs().maxCoeff()) {
    list.fail("the flexible modes' damping matrix must be positive semidefinite (it may only dissipate)");
  }
  return f;
}

DragMember parse_drag_member(const ConfigNode& node) {
  node.allow_only({"top", "bottom", "diameter", "cd", "strips"});
  DragMember d;
  d.top = node.vector3("top");
  d.bottom = node.vector3("bottom");
  d.diameter = node.positive("diameter");
  d.cd = node.number("cd");
  if (d.cd < 0.0) node.child("cd").fail("expected a drag coefficient >= 0");
  if (node.has("strips")) d.strips = static_cast<int>(node.positive("strips"));
  if ((d.top - d.bottom).norm() == 0.0) node.fail("top and bottom are the same point");
  return d;
}

Hydro parse_hydro(const ConfigNode& node) {
  node.allow_only({"database", "approach", "radiation", "coupling", "constant_omega", "memory_duration",
                   "state_space_tolerance", "additional_damping", "additional_stiffness", "drag_members",
                   "displaced_volume", "cob", "ulen", "allow_not_dissipative", "passivity_seconds", "bodies", "modes"});
  Hydro h;
  h.where = node.where();
  h.database = node.path("database");
  const auto approach = node.string_or("approach", "generalized");
  if (approach == "generalized") {
    h.approach = Hydro::Approach::Generalized;
  } else if (approach == "multibody") {
    h.approach = Hydro::Approach::Multibody;
  } else {
    node.child("approach").fail(fmt::format("unknown approach '{}' (expected generalized or multibody)", approach));
  }
  const auto radiation = node.string_or("radiation", "state-space");
  if (radiation == "state-space") {
    h.radiation = Hydro::Radiation::StateSpace;
  } else if (radiation == "convolution") {
    h.radiation = Hydro::Radiation::Convolution;
  } else if (radiation == "constant") {
    h.radiation = Hydro::Radiation::Constant;
  } else {
    node.child("radiation")
        .fail(fmt::format("unknown radiation model '{}' (expected state-space, convolution or constant)", radiation));
  }
  const auto coupling = node.string_or("coupling", "full");
  if (coupling != "full" && coupling != "neglect") {
    node.child("coupling").fail(fmt::format("unknown coupling '{}' (expected full or neglect)", coupling));
  }
  h.coupling = coupling == "full";
  h.constant_omega = non_negative_or(node, "constant_omega", 0.0);
  if (h.radiation == Hydro::Radiation::Constant && !node.has("constant_omega")) {
    node.fail("radiation: constant needs constant_omega (rad/s), the frequency of the constant A and B");
  }
  if (node.has("memory_duration")) h.memory_duration = node.positive("memory_duration");
  if (node.has("state_space_tolerance")) h.state_space_tolerance = node.positive("state_space_tolerance");
  if (const auto d = node.optional_child("additional_damping")) h.additional_damping = parse_named_matrix(*d);
  if (const auto k = node.optional_child("additional_stiffness")) h.additional_stiffness = parse_named_matrix(*k);
  if (const auto members = node.optional_child("drag_members")) {
    for (std::size_t i = 0; i < members->size(); ++i) h.drag_members.push_back(parse_drag_member(members->element(i)));
  }
  if (node.has("displaced_volume")) h.displaced_volume = node.positive("displaced_volume");
  if (node.has("cob")) h.cob = node.vector3("cob");
  if (node.has("ulen")) h.ulen = node.positive("ulen");
  h.allow_not_dissipative = node.boolean_or("allow_not_dissipative", false);
  h.passivity_seconds = non_negative_or(node, "passivity_seconds", h.passivity_seconds);
  for (const char* key : {"bodies", "modes"}) {
    const auto list = node.optional_child(key);
    if (!list) continue;
    auto& names = std::string(key) == "bodies" ? h.bodies : h.modes;
    for (std::size_t i = 0; i < list->size(); ++i) names.push_back(list->element(i).as_string());
  }
  if (!h.bodies.empty() && h.approach != Hydro::Approach::Multibody)
    node.child("bodies").fail("hydro.bodies names WAMIT's bodies for approach: multibody");
  if (!h.modes.empty() && h.approach != Hydro::Approach::Generalized)
    node.child("modes").fail("hydro.modes names a generalized database's modes 7… for approach: generalized");
  return h;
}

Pto parse_pto(const ConfigNode& node) {
  node.allow_only({"dof", "damping", "stiffness", "quadratic_damping", "coulomb", "coulomb_velocity", "force_limit"});
  Pto p;
  p.where = node.where();
  p.dof = node.string("dof");
  p.damping = non_negative_or(node, "damping", 0.0);
  p.stiffness = node.number_or("stiffness", 0.0);
  p.quadratic_damping = non_negative_or(node, "quadratic_damping", 0.0);
  p.coulomb = non_negative_or(node, "coulomb", 0.0);
  if (node.has("coulomb_velocity")) p.coulomb_velocity = node.positive("coulomb_velocity");
  if (node.has("force_limit")) p.force_limit = node.positive("force_limit");
  return p;
}

/// `solver:` over `l`: each key given replaces its value.
void parse_lumped_options(const ConfigNode& node, LumpedOptions& l) {
  node.allow_only({"scheme", "dt", "seabed_stiffness", "seabed_damping", "settle_duration", "settle_check",
                   "settle_drag_scale", "settle_threshold", "wave_kinematics"});
  if (node.has("scheme")) {
    const auto scheme = node.string("scheme");
    if (scheme == "rk4") {
      l.scheme = LumpedOptions::Scheme::Rk4;
    } else if (scheme == "imex") {
      l.scheme = LumpedOptions::Scheme::Imex;
    } else {
      node.child("scheme").fail(fmt::format("unknown scheme '{}' (expected imex or rk4)", scheme));
    }
  }
  if (node.has("dt")) l.dt = node.positive("dt");
  l.seabed_stiffness = non_negative_or(node, "seabed_stiffness", l.seabed_stiffness);
  l.seabed_damping = non_negative_or(node, "seabed_damping", l.seabed_damping);
  l.settle_duration = non_negative_or(node, "settle_duration", l.settle_duration);
  if (node.has("settle_check")) l.settle_check = node.positive("settle_check");
  if (node.has("settle_drag_scale")) l.settle_drag_scale = node.positive("settle_drag_scale");
  if (node.has("settle_threshold")) l.settle_threshold = node.positive("settle_threshold");
  l.wave_kinematics = node.boolean_or("wave_kinematics", l.wave_kinematics);
}

/// `type: catenary | lumped`: line types, points (fixed, vessel, connect) and lines between them,
/// copied `repeat.count` times about the platform's z axis by `repeat.angle_deg` (copy k > 1 of a
/// point or line named n is named "n/k"); or a MAP++ or MoorDyn `file` (relative to the model file)
/// instead, read for water `depth` (m). `solver` overrides the file's options key by key.
MooringSystem parse_mooring_system(const ConfigNode& node, double depth) {
  if (node.has("file")) {
    for (const char* key : {"line_types", "points", "lines", "repeat"}) {
      if (node.has(key))
        node.child(key).fail(fmt::format("'{}' is given by mooring.file already; give the lines in one place", key));
    }
    node.allow_only({"type", "file", "solver"});
    const auto file = node.path("file");
    if (!meshes::is_file(file)) node.child("file").fail(fmt::format("file '{}' does not exist", file.string()));
    auto m = read_mooring_file(file, depth);
    if (const auto o = node.optional_child("solver")) parse_lumped_options(*o, m.lumped);
    return m;
  }
  node.allow_only({"type", "line_types", "points", "lines", "repeat", "solver"});
  MooringSystem base;
  base.source = node.where();
  if (const auto o = node.optional_child("solver")) parse_lumped_options(*o, base.lumped);
  std::map<std::string, int> types, points;
  const auto line_types = node.child("line_types");
  for (const auto& name : line_types.keys()) {
    const auto t = line_types.child(name);
    t.allow_only(
        {"diameter", "mass_per_length", "ea", "seabed_friction", "cdn", "cdt", "can", "cat", "internal_damping"});
    MooringLineType type{name,
                         t.positive("diameter"),
                         t.positive("mass_per_length"),
                         t.positive("ea"),
                         non_negative_or(t, "seabed_friction", 0.0),
                         non_negative_or(t, "cdn", 0.0),
                         non_negative_or(t, "cdt", 0.0),
                         non_negative_or(t, "can", 0.0),
                         non_negative_or(t, "cat", 0.0),
                         t.number_or("internal_damping", 0.0),
                         t.where()};
    types[name] = static_cast<int>(base.types.size());
    base.types.push_back(type);
  }
  const auto point_list = node.child("points");
  for (std::size_t i = 0; i < point_list.size(); ++i) {
    const auto p = point_list.element(i);
    p.allow_only({"name", "type", "position", "mass", "volume", "cd_area", "ca_volume"});
    const auto type = p.string("type");
    MooringPoint point;
    if (type == "fixed") {
      point.kind = MooringPoint::Kind::Fixed;
    } else if (type == "vessel") {
      point.kind = MooringPoint::Kind::Vessel;
    } else if (type == "connect") {
      point.kind = MooringPoint::Kind::Connect;
    } else {
      p.child("type").fail(fmt::format("unknown point type '{}' (expected fixed, vessel or connect)", type));
    }
    if (point.kind != MooringPoint::Kind::Connect) p.allow_only({"name", "type", "position"});
    point.name = p.string("name");
    point.position = p.vector3("position");
    point.mass = non_negative_or(p, "mass", 0.0);
    point.volume = non_negative_or(p, "volume", 0.0);
    point.cd_area = non_negative_or(p, "cd_area", 0.0);
    point.ca_volume = non_negative_or(p, "ca_volume", 0.0);
    point.where = p.where();
    if (!points.emplace(point.name, static_cast<int>(base.points.size())).second)
      p.child("name").fail("a point of this name is given already");
    base.points.push_back(point);
  }
  const auto lines = node.child("lines");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto l = lines.element(i);
    l.allow_only({"name", "type", "from", "to", "length", "segments"});
    const auto find = [&](const std::map<std::string, int>& names, const char* key, const char* what) {
      const auto it = names.find(l.string(key));
      if (it == names.end()) l.child(key).fail(fmt::format("unknown {} '{}'", what, l.string(key)));
      return it->second;
    };
    MooringLine line;
    line.name = l.string_or("name", fmt::format("line {}", i + 1));
    line.type = find(types, "type", "line type");
    line.from = find(points, "from", "point");
    line.to = find(points, "to", "point");
    line.length = l.positive("length");
    if (l.has("segments")) {
      const double segments = l.number("segments");
      if (!(segments >= 1.0) || segments != std::floor(segments) || segments > 1000.0)
        l.child("segments").fail("expected a whole number of segments from 1 to 1000");
      line.segments = static_cast<int>(segments);
    }
    line.where = l.where();
    base.lines.push_back(line);
  }
  int count = 1;
  double angle_deg = 0.0;
  if (const auto r = node.optional_child("repeat")) {
    r->allow_only({"count", "angle_deg"});
    const double c = r->positive("count");
    if (c != std::floor(c) || c > 100.0) r->child("count").fail("expected a whole number of copies from 1 to 100");
    count = static_cast<int>(c);
    angle_deg = r->number("angle_deg");
  }
  MooringSystem m = base;
  for (int k = 1; k < count; ++k) m.add_copy(base, k * angle_deg * std::numbers::pi / 180.0, k + 1);
  return m;
}

Mooring parse_mooring(const ConfigNode& node, double depth) {
  const auto type = node.string("type");
  Mooring m;
  if (type == "catenary" || type == "lumped") {
    m.type = type == "catenary" ? Mooring::Type::Catenary : Mooring::Type::Lumped;
    m.system = parse_mooring_system(node, depth);
    return m;
  }
  node.allow_only({"type", "stiffness", "force"});
  if (type != "linear") {
    node.child("type").fail(fmt::format("unknown mooring type '{}' (expected linear, catenary or lumped)", type));
  }
  if (const auto k = node.optional_child("stiffness")) m.stiffness = parse_named_matrix(*k);
  if (const auto f = node.optional_child("force")) m.force = parse_named_vector(*f);
  return m;
}

Waves parse_waves(const ConfigNode& node) {
  Waves w;
  const auto type = node.string("type");
  const auto common = [&](std::initializer_list<const char*> keys) {
    node.allow_only(keys);
    w.heading_deg = node.number_or("heading_deg", 0.0);
    if (std::abs(w.heading_deg) > 360.0) node.child("heading_deg").fail("expected a heading within ±360°");
    if (node.has("memory_limit_mb")) w.memory_limit_mb = node.positive("memory_limit_mb");
  };
  if (type == "still") {
    node.allow_only({"type"});
    w.type = Waves::Type::Still;
  } else if (type == "regular") {
    common({"type", "height", "period", "heading_deg", "memory_limit_mb"});
    w.type = Waves::Type::Regular;
    w.height = node.positive("height");
    w.period = node.positive("period");
  } else if (type == "jonswap" || type == "pierson-moskowitz") {
    common({"type", "hs", "tp", "gamma", "heading_deg", "seed", "omega_min", "omega_max", "memory_limit_mb"});
    w.type = type == "jonswap" ? Waves::Type::Jonswap : Waves::Type::PiersonMoskowitz;
    w.hs = node.positive("hs");
    w.tp = node.positive("tp");
    if (type == "jonswap") {
      w.gamma = node.number_or("gamma", w.gamma);
      if (!(w.gamma >= 1.0)) node.child("gamma").fail("expected a peak enhancement factor >= 1");
    } else if (node.has("gamma")) {
      node.child("gamma").fail("gamma is for jonswap only (Pierson-Moskowitz has gamma = 1)");
    }
    w.seed = static_cast<unsigned>(non_negative_or(node, "seed", 1.0));
    w.omega_min = non_negative_or(node, "omega_min", 0.0);
    w.omega_max = non_negative_or(node, "omega_max", 0.0);
    if (w.omega_max > 0.0 && w.omega_max <= w.omega_min) node.child("omega_max").fail("expected omega_max > omega_min");
  } else if (type == "elevation") {
    common({"type", "file", "heading_deg", "omega_max", "memory_limit_mb"});
    w.type = Waves::Type::Elevation;
    w.omega_max = non_negative_or(node, "omega_max", 0.0);
    w.file = node.path("file");
    if (!meshes::is_file(w.file)) {
      node.child("file").fail(fmt::format("file '{}' does not exist", w.file.string()));
    }
  } else {
    node.child("type").fail(
        fmt::format("unknown wave type '{}' (expected still, regular, jonswap, pierson-moskowitz or elevation)", type));
  }
  return w;
}

Simulation parse_simulation(const ConfigNode& node) {
  node.allow_only({"duration", "dt", "integrator", "ramp", "discard", "start"});
  Simulation s;
  s.duration = node.positive("duration");
  s.dt = node.positive("dt");
  s.integrator = node.string_or("integrator", s.integrator);
  const auto& known = integrator_names();
  if (std::find(known.begin(), known.end(), s.integrator) == known.end()) {
    node.child("integrator")
        .fail(fmt::format("unknown integrator '{}' (expected one of: {})", s.integrator, fmt::join(known, ", ")));
  }
  s.ramp = non_negative_or(node, "ramp", 0.0);
  s.discard = non_negative_or(node, "discard", 0.0);
  if (s.discard >= s.duration) node.child("discard").fail("discard must be shorter than the duration");
  if (const auto start = node.string_or("start", "rest"); start == "equilibrium") {
    s.start_at_equilibrium = true;
  } else if (start != "rest") {
    node.child("start").fail(fmt::format("unknown start '{}' (expected rest or equilibrium)", start));
  }
  return s;
}

Wind parse_wind(const ConfigNode& node) {
  Wind w;
  w.where = node.where();
  const auto type = node.string("type");
  const auto heading = [&] {
    w.heading_deg = node.number_or("heading_deg", 0.0);
    if (std::abs(w.heading_deg) > 360.0) node.child("heading_deg").fail("expected a heading within ±360°");
  };
  if (type == "still") {
    node.allow_only({"type"});
  } else if (type == "steady") {
    node.allow_only({"type", "speed", "heading_deg"});
    w.type = Wind::Type::Steady;
    w.speed = non_negative_or(node, "speed", 0.0);
    heading();
  } else if (type == "power-law") {
    node.allow_only({"type", "speed", "reference_height", "exponent", "heading_deg"});
    w.type = Wind::Type::PowerLaw;
    w.speed = node.positive("speed");
    w.reference_height = node.has("reference_height") ? node.positive("reference_height") : 0.0;
    w.exponent = node.number_or("exponent", w.exponent);
    if (!(w.exponent >= 0.0 && w.exponent < 1.0)) node.child("exponent").fail("expected a shear exponent in [0, 1)");
    heading();
  } else if (type == "turbsim") {
    node.allow_only({"type", "file", "heading_deg"});
    w.type = Wind::Type::TurbSim;
    w.file = node.path("file");
    heading();
  } else if (type == "kaimal") {
    node.allow_only({"type", "speed", "class", "shear_exponent", "grid", "width", "height", "time_step", "duration",
                     "seed", "hub_height", "heading_deg", "save"});
    w.type = Wind::Type::Kaimal;
    auto& k = w.kaimal;
    k.hub_speed = node.positive("speed");
    const auto turbulence = node.string_or("class", "B");
    if (turbulence == "A") {
      k.turbulence_class = TurbulenceClass::A;
    } else if (turbulence == "B") {
      k.turbulence_class = TurbulenceClass::B;
    } else if (turbulence == "C") {
      k.turbulence_class = TurbulenceClass::C;
    } else {
      node.child("class").fail(fmt::format("unknown turbulence class '{}' (expected A, B or C)", turbulence));
    }
    k.shear_exponent = node.number_or("shear_exponent", k.shear_exponent);
    if (const auto g = node.optional_child("grid")) {
      const auto n = g->as_numbers();
      if (n.size() != 2 || n[0] < 2 || n[1] < 2 || n[0] != std::floor(n[0]) || n[1] != std::floor(n[1]))
        g->fail("expected [ny, nz], whole numbers of at least 2");
      k.ny = static_cast<int>(n[0]);
      k.nz = static_cast<int>(n[1]);
    }
    if (node.has("width")) k.width = node.positive("width");
    if (node.has("height")) k.height = node.positive("height");
    if (node.has("time_step")) k.time_step = node.positive("time_step");
    k.duration = node.has("duration") ? node.positive("duration") : 0.0;        // 0: the simulation's
    k.hub_height = node.has("hub_height") ? node.positive("hub_height") : 0.0;  // 0: the turbine's
    k.seed = static_cast<std::uint64_t>(non_negative_or(node, "seed", 1.0));
    if (node.has("save")) w.save = node.path("save");
    heading();
  } else {
    node.child("type").fail(
        fmt::format("unknown wind type '{}' (expected still, steady, power-law, turbsim or kaimal)", type));
  }
  return w;
}

TurbineConfig parse_turbine(const ConfigNode& node) {
  node.allow_only({"file", "tower", "controller", "nacelle_yaw_deg", "initial_rotor_speed_rpm", "initial_pitch_deg",
                   "induction", "dofs", "tower_mode_shapes", "blade_mode_shapes"});
  TurbineConfig t;
  t.where = node.where();
  t.definition = std::make_shared<const TurbineDefinition>(
      read_turbine_file(node.path("file"), node.has("tower") ? std::optional(node.path("tower")) : std::nullopt));
  if (const auto dofs = node.optional_child("dofs")) {
    t.dofs.clear();
    for (std::size_t i = 0; i < dofs->size(); ++i) {
      const auto name = dofs->element(i).as_string();
      if (std::find(kTurbineDofs.begin(), kTurbineDofs.end(), name) == kTurbineDofs.end()) {
        dofs->element(i).fail(
            fmt::format("unknown turbine DOF '{}' (expected some of: {})", name, fmt::join(kTurbineDofs, ", ")));
      }
      const int blades = t.definition->rotor.blade_count;
      if (name.back() - '0' > blades && (name.starts_with("FlapDOF") || name.starts_with("EdgeDOF"))) {
        dofs->element(i).fail(fmt::format("'{}' is a DOF of blade {}, but the rotor of {} has {} blades", name,
                                          name.back(), t.definition->file.string(), blades));
      }
      if (std::find(t.dofs.begin(), t.dofs.end(), name) != t.dofs.end()) {
        dofs->element(i).fail(fmt::format("the DOF '{}' is listed twice", name));
      }
      t.dofs.push_back(name);
    }
  }
  const auto elastodyn_shapes = [&](const char* key) {
    const auto shapes = node.string_or(key, "beam");
    if (shapes != "beam" && shapes != "elastodyn") {
      node.child(key).fail(fmt::format("unknown mode shapes '{}' (expected beam or elastodyn)", shapes));
    }
    return shapes == "elastodyn";
  };
  t.elastodyn_tower_shapes = elastodyn_shapes("tower_mode_shapes");
  t.elastodyn_blade_shapes = elastodyn_shapes("blade_mode_shapes");
  t.baseline = t.definition->controller;
  if (const auto c = node.optional_child("controller")) {
    if (c->is_map()) {
      c->allow_only({"discon", "infile"});
      t.control = TurbineConfig::Control::Discon;
      t.discon = c->path("discon");
      if (c->has("infile")) t.discon_infile = c->path("infile");
    } else if (const auto kind = c->as_string(); kind == "oc3") {
      t.control = TurbineConfig::Control::Oc3Hywind;
      t.baseline = BaselineParameters::oc3_hywind();
    } else if (kind != "baseline") {
      c->fail(fmt::format("unknown controller '{}' (expected baseline, oc3 or {{discon: path, infile: path}})", kind));
    }
  }
  constexpr double deg = std::numbers::pi / 180.0;
  t.nacelle_yaw = node.number_or("nacelle_yaw_deg", 0.0) * deg;
  if (node.has("initial_rotor_speed_rpm")) {
    t.initial_rotor_speed = non_negative_or(node, "initial_rotor_speed_rpm", 0.0) * 2.0 * std::numbers::pi / 60.0;
  }
  if (node.has("initial_pitch_deg")) t.initial_pitch = node.number("initial_pitch_deg") * deg;
  const auto induction = node.string_or("induction", "step");
  if (induction != "step" && induction != "stage")
    node.child("induction").fail(fmt::format("unknown induction update '{}' (expected step or stage)", induction));
  t.induction_every_stage = induction == "stage";
  return t;
}

/// What a fixed base stands on: one component at the origin, massless (its DOFs are held), in air.
meshes::Substructure ground(const std::filesystem::path& model) {
  meshes::Substructure g;
  g.name = "ground";
  g.file = model;
  g.water.depth = std::numeric_limits<double>::infinity();
  meshes::Component c;
  c.name = "ground";
  c.mass = meshes::MassProperties{};
  c.where = model.string();
  g.components.push_back(std::move(c));
  return g;
}

/// The files `m` reads: the model, its substructure, the database's files, the mooring file, the
/// turbine's files and the wind and wave files.
std::vector<std::filesystem::path> input_files(const ConfigNode& root, const ModelConfig& m) {
  std::vector<std::filesystem::path> files{m.file};
  const auto add = [&](const std::filesystem::path& p) {
    if (!p.empty() && meshes::is_file(p)) files.push_back(p);
  };
  if (root.has("substructure")) add(root.path("substructure"));
  if (m.base == Base::Floating) {
    for (const char* extension : {".1", ".3", ".hst", ".yaml"}) {
      auto file = m.hydro.database;
      file += extension;
      add(file);
    }
    if (const auto out = wamit_out_beside(m.hydro.database)) add(*out);
  }
  if (const auto moor = root.optional_child("mooring"); moor && moor->has("file")) add(moor->path("file"));
  if (const auto t = root.optional_child("turbine")) {
    add(t->path("file"));
    if (t->has("tower")) add(t->path("tower"));
    add(m.turbine.discon);
    add(m.turbine.discon_infile);
  }
  if (m.wind.type == Wind::Type::TurbSim) add(m.wind.file);
  add(m.waves.file);
  return files;
}

}  // namespace

ModelConfig load_model_config(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  const auto root = ConfigNode::load_file_with_overrides(path, overrides);
  root.allow_only({"name", "base", "substructure", "water", "attachments", "structure", "hydro", "pto", "mooring",
                   "waves", "wind", "turbine", "simulation", "initial", "output"});
  ModelConfig m;
  m.file = path;
  m.name = root.string_or("name", path.stem().string());
  if (const auto base = root.string_or("base", "floating"); base == "fixed") {
    m.base = Base::Fixed;
  } else if (base != "floating") {
    root.child("base").fail(fmt::format("unknown base '{}' (expected floating or fixed)", base));
  }
  if (m.base == Base::Fixed) {
    for (const char* key : {"substructure", "water", "attachments", "structure", "hydro", "pto", "mooring", "waves"}) {
      if (root.has(key)) {
        root.child(key).fail(fmt::format(
            "a fixed base (base: fixed) stands on the ground, without a substructure or a sea: remove '{}'", key));
      }
    }
    if (!root.has("turbine")) root.child("base").fail("a fixed base carries a turbine: give turbine: {file: ...}");
    m.substructure = ground(path);
  } else {
    m.substructure = meshes::load_substructure(root.path("substructure"));
  }
  m.gravity = m.substructure.water.gravity;               // given once, in the substructure file
  if (const auto water = root.optional_child("water")) {  // as bemgen's case: one substructure file, any depth
    water->allow_only({"depth"});
    m.substructure.water.depth = meshes::parse_water_depth(water->child("depth"));
  }
  if (const auto a = root.optional_child("attachments")) {
    for (std::size_t i = 0; i < a->size(); ++i) m.attachments.push_back(parse_attachment(a->element(i)));
  }
  if (const auto s = root.optional_child("structure")) m.flexible_modes = parse_flexible_modes(*s);
  if (m.base == Base::Floating) m.hydro = parse_hydro(root.child("hydro"));
  if (const auto p = root.optional_child("pto")) {
    for (std::size_t i = 0; i < p->size(); ++i) m.ptos.push_back(parse_pto(p->element(i)));
  }
  if (const auto moor = root.optional_child("mooring")) {
    m.mooring = parse_mooring(*moor, m.substructure.water.depth);
    if (m.mooring.type != Mooring::Type::Linear) m.mooring.system.validate(m.substructure.water.depth);
  }
  if (const auto w = root.optional_child("waves")) m.waves = parse_waves(*w);
  if (const auto w = root.optional_child("wind")) m.wind = parse_wind(*w);
  if (const auto t = root.optional_child("turbine")) {
    m.turbine = parse_turbine(*t);
    const bool flexible_tower = std::any_of(m.turbine.dofs.begin(), m.turbine.dofs.end(),
                                            [](const std::string& d) { return d.starts_with("Tw"); });
    const auto tower =
        std::find_if(m.attachments.begin(), m.attachments.end(), [](const Attachment& a) { return a.name == "tower"; });
    if (flexible_tower && tower != m.attachments.end()) {
      t->child("dofs").fail(
          "the flexible tower carries its own distributed mass (the turbine file's tower.structure): remove the "
          "attachment 'tower'");
    }
  }
  if (m.wind.type != Wind::Type::Still && !m.turbine.definition)
    root.child("wind").fail("wind needs a turbine to act on (turbine: {file: ...})");
  m.simulation = parse_simulation(root.child("simulation"));
  if (m.wind.type == Wind::Type::Kaimal) {
    auto& k = m.wind.kaimal;
    if (k.duration == 0.0) k.duration = m.simulation.duration;
    if (k.hub_height == 0.0) k.hub_height = m.turbine.definition->rotor.hub_height;
  }
  if (m.wind.type == Wind::Type::PowerLaw && m.wind.reference_height == 0.0)
    m.wind.reference_height = m.turbine.definition->rotor.hub_height;
  if (const auto i = root.optional_child("initial")) m.initial = parse_named_vector(*i);
  const auto out = root.child("output");
  out.allow_only({"file", "dt", "velocities", "accelerations", "line_shapes", "line_shapes_dt"});
  m.output.file = out.path("file");
  m.output.dt = non_negative_or(out, "dt", 0.0);
  if (const double steps = m.output.dt / m.simulation.dt;
      m.output.dt > 0.0 && std::abs(steps - std::round(steps)) > 1e-9 * steps) {
    out.child("dt").fail(
        fmt::format("expected a multiple of simulation.dt ({} s), got {} s", m.simulation.dt, m.output.dt));
  }
  m.output.velocities = out.boolean_or("velocities", false);
  m.output.accelerations = out.boolean_or("accelerations", false);
  m.output.line_shapes = out.boolean_or("line_shapes", false);
  m.output.line_shapes_dt = non_negative_or(out, "line_shapes_dt", 0.0);
  const double step = m.output.dt > 0.0 ? m.output.dt : m.simulation.dt;
  if (const double outputs = m.output.line_shapes_dt / step;
      m.output.line_shapes_dt > 0.0 && std::abs(outputs - std::round(outputs)) > 1e-9 * outputs) {
    out.child("line_shapes_dt")
        .fail(fmt::format("expected a multiple of output.dt ({} s), got {} s", step, m.output.line_shapes_dt));
  }
  if (m.output.line_shapes && m.mooring.type == Mooring::Type::Linear)
    out.child("line_shapes").fail("a linear mooring has no lines to draw (mooring.type: catenary or lumped has)");
  m.inputs = input_files(root, m);
  return m;
}

}  // namespace tdsim
