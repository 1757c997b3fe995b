#include "meshes/substructure.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <set>

#include "meshes/error.hpp"
#include "meshes/files.hpp"
#include "meshes/hydrodyn.hpp"

namespace meshes {

namespace {

RevolutionGeometry parse_profile(const ConfigNode& profile) {
  RevolutionGeometry g;
  if (profile.size() < 2) profile.fail("expected at least 2 points [radius, z]");
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const auto point = profile.element(i);
    const auto rz = point.as_numbers();
    if (rz.size() != 2) point.fail("expected a point [radius, z]");
    if (rz[0] < 0.0) point.fail(fmt::format("radius must be >= 0, got {}", rz[0]));
    if (i > 0 && rz[1] > g.profile.back().y()) {
      point.fail(
          fmt::format("profile is not monotonic: z = {} is above the previous point's z = {} "
                      "(points go from top to keel)",
                      rz[1], g.profile.back().y()));
    }
    g.profile.emplace_back(rz[0], rz[1]);
  }
  return g;
}

void require_top_above_bottom(const ConfigNode& node, double z_top, double z_bottom) {
  if (!(z_top > z_bottom)) node.fail(fmt::format("z_top ({}) must be above z_bottom ({})", z_top, z_bottom));
}

int panels_per_circumference(const ConfigNode& node) {
  if (!node.has("panels_per_circumference")) return MembersGeometry{}.panels_per_circumference;
  const double n = node.positive("panels_per_circumference");
  if (n < 3.0 || n != std::floor(n) || n > 1000.0) {
    node.child("panels_per_circumference").fail("expected a whole number from 3 to 1000");
  }
  return static_cast<int>(n);
}

MembersGeometry parse_members(const ConfigNode& node) {
  MembersGeometry g;
  g.panels_per_circumference = panels_per_circumference(node);
  const ConfigNode list = node.child("members");
  if (!list.is_sequence() || list.size() == 0) list.fail("expected a list of members ({from, to, diameter})");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const ConfigNode m = list.element(i);
    if (!m.is_map()) m.fail("expected a member {from: [x, y, z], to: [x, y, z], diameter: D}");
    m.allow_only({"from", "to", "diameter", "diameter_from", "diameter_to"});
    Member member;
    member.where = m.where();
    member.from = m.vector3("from");
    member.to = m.vector3("to");
    if (!((member.to - member.from).norm() > 1e-9 * (1.0 + member.from.norm()))) {
      m.fail("'from' and 'to' are the same point");
    }
    if (m.has("diameter")) {
      for (const char* key : {"diameter_from", "diameter_to"}) {
        if (m.has(key)) m.child(key).fail("give either diameter or diameter_from and diameter_to");
      }
      member.diameter_from = member.diameter_to = m.positive("diameter");
    } else {
      if (!m.has("diameter_from") && !m.has("diameter_to")) m.fail("a member needs a diameter");
      member.diameter_from = m.positive("diameter_from");
      member.diameter_to = m.positive("diameter_to");
    }
    g.members.push_back(member);
  }
  return g;
}

Geometry parse_geometry(const ConfigNode& node) {
  const auto type = node.string("type");
  if (type == "cylinder") {
    node.allow_only({"type", "radius", "z_top", "z_bottom"});
    const double r = node.positive("radius"), zt = node.number("z_top"), zb = node.number("z_bottom");
    require_top_above_bottom(node, zt, zb);
    return RevolutionGeometry{{{r, zt}, {r, zb}, {0.0, zb}}};
  }
  if (type == "frustum") {
    node.allow_only({"type", "r_top", "r_bottom", "z_top", "z_bottom"});
    const double rt = node.number("r_top"), rb = node.number("r_bottom");
    const double zt = node.number("z_top"), zb = node.number("z_bottom");
    if (rt < 0.0 || rb < 0.0 || (rt == 0.0 && rb == 0.0)) {
      node.fail(fmt::format("r_top ({}) and r_bottom ({}) must be >= 0 and not both 0", rt, rb));
    }
    require_top_above_bottom(node, zt, zb);
    return RevolutionGeometry{{{rt, zt}, {rb, zb}, {0.0, zb}}};
  }
  if (type == "revolution") {
    node.allow_only({"type", "profile"});
    return parse_profile(node.child("profile"));
  }
  if (type == "box") {
    node.allow_only({"type", "length", "width", "z_top", "z_bottom"});
    BoxGeometry box{node.positive("length"), node.positive("width"), node.number("z_top"), node.number("z_bottom")};
    require_top_above_bottom(node, box.z_top, box.z_bottom);
    return box;
  }
  if (type == "sphere") {
    node.allow_only({"type", "radius", "center"});
    return SphereGeometry{node.positive("radius"), node.vector3_or("center", Eigen::Vector3d::Zero())};
  }
  if (type == "file") {
    node.allow_only({"type", "path", "scale", "rotation_deg"});
    FileGeometry file{node.path("path"), node.has("scale") ? node.positive("scale") : 1.0,
                      node.vector3_or("rotation_deg", Eigen::Vector3d::Zero())};
    if (!meshes::is_file(file.path)) {
      node.child("path").fail(fmt::format("file '{}' does not exist", file.path.string()));
    }
    return file;
  }
  if (type == "members") {
    node.allow_only({"type", "members", "panels_per_circumference"});
    return parse_members(node);
  }
  if (type == "hydrodyn") {
    node.allow_only({"type", "path", "panels_per_circumference"});
    const auto path = node.path("path");
    if (!meshes::is_file(path)) node.child("path").fail(fmt::format("file '{}' does not exist", path.string()));
    MembersGeometry g = read_hydrodyn_members(path);
    g.panels_per_circumference = panels_per_circumference(node);
    return g;
  }
  node.child("type").fail(fmt::format(
      "unknown geometry type '{}' (expected cylinder, frustum, revolution, box, sphere, file, members or hydrodyn)",
      type));
}

Eigen::Vector3d unit_axis(const ConfigNode& joint) {
  const auto node = joint.child("axis");
  const Eigen::Vector3d axis = node.as_vector3();
  if (!(axis.norm() > 1e-12)) node.fail("the joint axis must not be zero");
  return axis.normalized();
}

Joint parse_joint(const ConfigNode& node) {
  Joint j;
  j.where = node.where();
  const auto type = node.string("type");
  if (type == "hinge") {
    node.allow_only({"type", "point", "axis"});
    j.type = Joint::Type::Hinge;
    j.point = node.vector3("point");
    j.axis = unit_axis(node);
  } else if (type == "slider") {
    node.allow_only({"type", "point", "axis"});
    j.type = Joint::Type::Slider;
    j.point = node.vector3_or("point", Eigen::Vector3d::Zero());
    j.axis = unit_axis(node);
  } else if (type == "ball") {
    node.allow_only({"type", "point"});
    j.type = Joint::Type::Ball;
    j.point = node.vector3("point");
  } else if (type == "free") {
    node.allow_only({"type", "point", "dofs"});
    j.type = Joint::Type::Free;
    j.point = node.vector3("point");
    const auto dofs = node.child("dofs");
    const std::vector<std::string> order{"x", "y", "z", "rx", "ry", "rz"};
    std::set<std::string> given;
    for (std::size_t i = 0; i < dofs.size(); ++i) {
      const auto dof = dofs.element(i).as_string();
      if (std::find(order.begin(), order.end(), dof) == order.end()) {
        dofs.element(i).fail(fmt::format("unknown DOF '{}' (expected x, y, z, rx, ry or rz)", dof));
      }
      if (!given.insert(dof).second) dofs.element(i).fail(fmt::format("DOF '{}' is given twice", dof));
    }
    if (given.empty()) dofs.fail("a free joint needs at least one DOF");
    for (const auto& dof : order) {
      if (given.count(dof)) j.dofs.push_back(dof);  // translations first, then rotations
    }
  } else {
    node.child("type").fail(fmt::format("unknown joint type '{}' (expected hinge, slider, ball or free)", type));
  }
  return j;
}

MassProperties parse_mass(const ConfigNode& node) {
  for (const char* key : {"mass", "cog", "inertia"}) {
    if (!node.has(key)) node.fail(fmt::format("'mass', 'cog' and 'inertia' go together: '{}' is missing", key));
  }
  MassProperties m;
  m.mass = node.number("mass");
  if (!(m.mass >= 0.0)) node.child("mass").fail(fmt::format("expected a mass >= 0 kg, got {}", m.mass));
  m.cog = node.vector3("cog");
  const auto inertia_node = node.child("inertia");
  const auto i = inertia_node.as_numbers();
  if (i.size() != 6) inertia_node.fail("expected 6 numbers [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]");
  m.inertia << i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m.inertia);
  if (eigen.eigenvalues().minCoeff() < 0.0) {
    inertia_node.fail("the inertia tensor must be positive semi-definite");
  }
  if (m.mass == 0.0 && !m.inertia.isZero())
    inertia_node.fail("a component of mass 0 has no inertia either (give it a mass, or inertia 0)");
  return m;
}

Component parse_component(const ConfigNode& node, bool is_platform) {
  node.allow_only({"name", "geometry", "position", "panel_size", "waterline_panel_size", "edge_panel_size",
                   "discretization", "mass", "cog", "inertia", "joint"});
  Component c;
  c.where = node.where();
  c.name = node.string("name");
  if (c.name.empty() || c.name.find_first_of(" \t") != std::string::npos) {
    node.child("name").fail("a component name must be one word");
  }
  c.geometry = parse_geometry(node.child("geometry"));
  c.position = node.vector3_or("position", Eigen::Vector3d::Zero());
  // A WAMIT mesh keeps its own panels (cad_import.cpp): it needs no panel_size, 0 meaning "its own".
  const auto* file = std::get_if<FileGeometry>(&c.geometry);
  if (file != nullptr && extension_of(file->path) == ".gdf" && !node.has("panel_size")) {
    for (const char* key : {"waterline_panel_size", "edge_panel_size"}) {
      if (node.has(key)) node.child(key).fail("a .gdf component keeps its own panels; it takes no panel sizes");
    }
  } else {
    c.panel_size = node.positive("panel_size");
  }
  c.waterline_panel_size =
      node.has("waterline_panel_size") ? node.positive("waterline_panel_size") : 0.5 * c.panel_size;
  if (c.waterline_panel_size > c.panel_size) {
    node.child("waterline_panel_size").fail("must not exceed panel_size");
  }
  c.edge_panel_size = node.has("edge_panel_size") ? node.positive("edge_panel_size") : 0.5 * c.panel_size;
  if (c.edge_panel_size > c.panel_size) node.child("edge_panel_size").fail("must not exceed panel_size");
  const auto discretization = node.string_or("discretization", "equal-area");
  if (discretization == "equal-area") {
    c.discretization = Discretization::EqualArea;
  } else if (discretization == "inscribed") {
    c.discretization = Discretization::Inscribed;
  } else {
    node.child("discretization").fail(fmt::format("expected equal-area or inscribed, got '{}'", discretization));
  }
  // mass: 0 is a component without mass (its rigid body's mass is given on another component).
  if (node.has("mass") || node.has("cog") || node.has("inertia")) {
    const MassProperties m = parse_mass(node);
    if (m.mass > 0.0) c.mass = m;
  }
  if (node.has("joint")) {
    if (is_platform) {
      node.child("joint").fail(
          fmt::format("the first component ('{}') is the platform and cannot have a joint", c.name));
    }
    c.joint = parse_joint(node.child("joint"));
  }
  return c;
}

}  // namespace

int Substructure::find(const std::string& component_name) const {
  for (std::size_t i = 0; i < components.size(); ++i) {
    if (components[i].name == component_name) return static_cast<int>(i);
  }
  return -1;
}

Substructure parse_substructure(const ConfigNode& root) {
  root.allow_only({"name", "water", "reference_point", "symmetry", "components"});
  Substructure s;
  s.file = root.file();
  s.name = root.string("name");
  const auto water = root.child("water");
  water.allow_only({"depth", "density", "gravity"});
  s.water.depth = parse_water_depth(water.child("depth"));
  s.water.density = water.has("density") ? water.positive("density") : s.water.density;
  s.water.gravity = water.has("gravity") ? water.positive("gravity") : s.water.gravity;
  s.reference_point = root.vector3_or("reference_point", Eigen::Vector3d::Zero());
  const auto symmetry = root.string_or("symmetry", "auto");
  if (symmetry == "auto") {
    s.symmetry = SymmetryRequest::Auto;
  } else if (symmetry == "none") {
    s.symmetry = SymmetryRequest::None;
  } else if (symmetry == "xz") {
    s.symmetry = SymmetryRequest::XZ;
  } else if (symmetry == "yz") {
    s.symmetry = SymmetryRequest::YZ;
  } else if (symmetry == "xz+yz") {
    s.symmetry = SymmetryRequest::Both;
  } else {
    root.child("symmetry").fail(fmt::format("expected auto, none, xz, yz or xz+yz, got '{}'", symmetry));
  }
  const auto components = root.child("components");
  if (components.size() == 0) components.fail("expected at least one component (the platform)");
  std::set<std::string> names;
  for (std::size_t i = 0; i < components.size(); ++i) {
    auto c = parse_component(components.element(i), i == 0);
    if (!names.insert(c.name).second) {
      components.element(i).child("name").fail(fmt::format("component name '{}' is used twice", c.name));
    }
    s.components.push_back(std::move(c));
  }
  return s;
}

double parse_water_depth(const ConfigNode& node) {
  const double depth = node.as_number();
  if (!(depth > 0.0)) node.fail(fmt::format("expected a positive depth or inf, got {}", depth));
  return depth;
}

Substructure load_substructure(const std::filesystem::path& path) {
  return parse_substructure(ConfigNode::load_file(path));
}

}  // namespace meshes
