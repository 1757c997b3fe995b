// The turbine's superstructure (tdsim/structure/turbine_structure.hpp). SI units.
#include "tdsim/structure/turbine_structure.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "meshes/error.hpp"
#include "meshes/quadrature.hpp"

namespace tdsim {

namespace {

/// One bending plane of the tower: the modes enabled in it, their columns among the
/// superstructure's DOFs and their shapes.
struct TowerPlane {
  bool fore_aft;
  Eigen::Vector3d deflection, slope_axis;  ///< a unit deflection's direction; the axis its slope turns about
  std::vector<int> columns;
  std::vector<ModeShape> shapes;
};

/// ∫₀^ξ φ_i' φ_j' dξ' of two shapes (ξ-derivatives), by 4-point Gauss on 64 pieces.
double slope_product(const ModeShape& a, const ModeShape& b, double xi) {
  static const meshes::GaussRule rule(4);
  constexpr int pieces = 64;
  const double h = xi / pieces;
  double sum = 0.0;
  for (int p = 0; p < pieces; ++p) {
    for (std::size_t g = 0; g < rule.node.size(); ++g) {
      const double x = h * (p + rule.node[g]);
      sum += h * rule.weight[g] * a.slope(x) * b.slope(x);
    }
  }
  return sum;
}

/// A frame with no motion of its own (yet) on `dofs` DOFs.
CarriedFrame still_frame(const std::string& name, int parent, const Eigen::Vector3d& offset, Eigen::Index dofs) {
  CarriedFrame f;
  f.name = name;
  f.parent = parent;
  f.offset = offset;
  f.translation = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, dofs);
  f.rotation = f.translation;
  return f;
}

/// The tower station at `height` (m above its base, of `length`): its offset and local motion.
CarriedFrame tower_station(const std::string& name, double height, double length, const std::vector<TowerPlane>& planes,
                           Eigen::Index dofs) {
  CarriedFrame f = still_frame(name, 0, Eigen::Vector3d(0.0, 0.0, height), dofs);
  f.shortening_axis = Eigen::Vector3d::UnitZ();
  f.shortening = Eigen::MatrixXd::Zero(dofs, dofs);
  const double xi = height / length;
  for (const auto& p : planes) {
    for (std::size_t i = 0; i < p.columns.size(); ++i) {
      const int c = p.columns[i];
      f.translation.col(c) = p.shapes[i].value(xi) * p.deflection;
      f.rotation.col(c) = p.shapes[i].slope(xi) / length * p.slope_axis;
      for (std::size_t j = 0; j < p.columns.size(); ++j) {  // ∫ w'² dh / 2 shortens the station
        f.shortening(c, p.columns[j]) = -slope_product(p.shapes[i], p.shapes[j], xi) / length;
      }
    }
  }
  return f;
}

}  // namespace

RotorAtRest rotor_at_rest(const TurbineConfig& t) {
  const TurbineDefinition& d = *t.definition;
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(t.nacelle_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d x = yaw * d.shaft_axis(), z = yaw * d.rotor_up();
  RotorAtRest r;
  r.frame << x, z.cross(x), z;
  r.apex = Eigen::Vector3d(0.0, 0.0, d.tower_top_height()) + yaw * d.apex();
  return r;
}

Superstructure turbine_superstructure(const TurbineConfig& t, double gravity) {
  const TurbineDefinition& d = *t.definition;
  Superstructure s;
  for (const auto name : kTurbineDofs) {
    if (std::find(t.dofs.begin(), t.dofs.end(), name) == t.dofs.end()) continue;
    s.dofs.emplace_back(name);
    s.rotation.push_back(!name.starts_with("Tw"));
  }
  const auto n = static_cast<Eigen::Index>(s.dofs.size());
  const auto column = [&](std::string_view name) {
    const auto it = std::find(s.dofs.begin(), s.dofs.end(), name);
    return it == s.dofs.end() ? -1 : static_cast<int>(it - s.dofs.begin());
  };
  s.stiffness = Eigen::MatrixXd::Zero(n, n);
  s.damping = Eigen::MatrixXd::Zero(n, n);
  const Eigen::Vector3d top(0.0, 0.0, d.tower_top_height());
  std::vector<TowerPlane> planes;
  for (const bool fore_aft : {true, false}) {
    TowerPlane p{.fore_aft = fore_aft,
                 .deflection = fore_aft ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY(),
                 .slope_axis = fore_aft ? Eigen::Vector3d::UnitY() : Eigen::Vector3d(-Eigen::Vector3d::UnitX()),
                 .columns = {},
                 .shapes = {}};
    std::vector<int> modes;
    for (int mode = 1; mode <= 2; ++mode) {
      const int c = column(fmt::format("Tw{}DOF{}", fore_aft ? "FA" : "SS", mode));
      if (c < 0) continue;
      p.columns.push_back(c);
      modes.push_back(mode - 1);
    }
    if (!modes.empty()) planes.push_back(std::move(p));
    if (modes.empty()) continue;
    auto& plane = planes.back();
    const Beam beam = d.tower_beam(fore_aft, gravity);  // InputError without tower.structure
    const auto& file = fore_aft ? d.tower_structure->fore_aft : d.tower_structure->side_side;
    const BeamModes fe = beam_modes(beam, 2);
    for (const int mode : modes) {
      if (!t.elastodyn_tower_shapes) {
        plane.shapes.push_back(ModeShape::finite_element(fe, mode, beam.length));
      } else if (mode < static_cast<int>(file.mode_shapes.size())) {
        plane.shapes.push_back(file.mode_shapes[std::size_t(mode)]);
      } else {
        throw meshes::InputError(fmt::format("{}: tower_mode_shapes: elastodyn needs {} {} mode shapes in {}", t.where,
                                             mode + 1, fore_aft ? "fore-aft" : "side-side", d.file.string()));
      }
    }
    // The bending stiffness alone (the tree's gravity softens it), damped as ElastoDyn does: the
    // ratio ζ of mode i at its frequency ω_i with the tower-top body and gravity, c_ij = (ζ_i/ω_i +
    // ζ_j/ω_j) k_ij (ElastoDyn's 2 ζ k / ω on the diagonal).
    const AssumedModes loaded = assumed_modes(beam, plane.shapes);
    Beam unloaded = beam;
    unloaded.axial_gravity = 0.0;
    const Eigen::MatrixXd k = assumed_modes(unloaded, plane.shapes).stiffness;
    for (std::size_t i = 0; i < modes.size(); ++i) {
      for (std::size_t j = 0; j < modes.size(); ++j) {
        const auto ratio = [&](std::size_t m) {
          const double zeta = std::size_t(modes[m]) < file.damping_ratios.size() ? file.damping_ratios[modes[m]] : 0.0;
          return zeta / std::sqrt(loaded.stiffness(m, m) / loaded.mass(m, m));
        };
        s.stiffness(plane.columns[i], plane.columns[j]) = k(i, j);
        s.damping(plane.columns[i], plane.columns[j]) = (ratio(i) + ratio(j)) * k(i, j);
      }
    }
  }
  int top_frame = 0;
  if (planes.empty()) {
    s.frames.push_back(still_frame(kTowerTopFrame, -1, top, n));
  } else {
    // The tower's distributed mass at 3 Gauss points in every interval between its stations: a
    // flexible member on the tower base, on the tower's DOFs (the first of ElastoDyn's order).
    const TowerStructure& tower = *d.tower_structure;
    const Beam beam = d.tower_beam(true, gravity);
    const double length = beam.length;
    s.frames.push_back(still_frame("tower base", -1, Eigen::Vector3d(0.0, 0.0, tower.base_height), n));
    Eigen::Index tower_dofs = 0;
    for (const auto& p : planes) tower_dofs += static_cast<Eigen::Index>(p.columns.size());
    FlexibleMember member;
    member.name = "tower";
    const meshes::GaussRule rule(3);
    const auto& stations = beam.stations;
    for (std::size_t k = 0; k + 1 < stations.size(); ++k) {
      const double from = stations[k].fraction * length,
                   span = (stations[k + 1].fraction - stations[k].fraction) * length;
      for (std::size_t g = 0; g < rule.node.size(); ++g) {
        const double h = from + span * rule.node[g];
        const CarriedFrame station = tower_station("", h, length, planes, n);
        member.masses.push_back(beam.mass_per_length(h) * span * rule.weight[g]);
        member.rest.push_back(station.offset);
        member.deflection.push_back(station.translation.leftCols(tower_dofs));
        member.shortening.push_back(station.shortening.topLeftCorner(tower_dofs, tower_dofs));
      }
    }
    s.members.push_back(std::move(member));
    s.frames.push_back(tower_station(kTowerTopFrame, length, length, planes, n));
    top_frame = static_cast<int>(s.frames.size()) - 1;
  }
  const auto spring = [&](const char* dof, double stiffness, double damping, const char* what) {
    const int c = column(dof);
    if (c < 0) return;
    if (!(stiffness > 0.0)) {
      throw meshes::InputError(fmt::format("{}: {} needs the {} stiffness in {}", t.where, dof, what, d.file.string()));
    }
    s.stiffness(c, c) += stiffness;
    s.damping(c, c) += damping;
  };
  spring("YawDOF", d.yaw_stiffness, d.yaw_damping, "nacelle's yaw_stiffness (and yaw_damping)");
  spring("DrTrDOF", d.drivetrain_stiffness, d.drivetrain_damping, "drivetrain's torsional_stiffness (and damping)");
  // The nacelle yaws about the tower top's z; the rotor turns about the shaft by the generator's
  // azimuth and the drivetrain's twist, the generator by the gearbox ratio times its own azimuth.
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(t.nacelle_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  CarriedFrame nacelle = still_frame(kNacelleFrame, top_frame, Eigen::Vector3d::Zero(), n);
  if (const int c = column("YawDOF"); c >= 0) nacelle.rotation.col(c) = Eigen::Vector3d::UnitZ();
  s.frames.push_back(nacelle);
  const int nacelle_frame = static_cast<int>(s.frames.size()) - 1;
  const RotorAtRest rest = rotor_at_rest(t);
  const Eigen::Vector3d apex = rest.apex - top, axis = rest.frame.col(0);  // from the tower top
  CarriedFrame rotor = still_frame(kRotorFrame, nacelle_frame, apex, n);
  CarriedFrame generator = still_frame("generator", nacelle_frame, apex, n);
  if (const int c = column("GenDOF"); c >= 0) {
    rotor.rotation.col(c) = axis;
    generator.rotation.col(c) = d.gearbox_ratio * axis;
  }
  if (const int c = column("DrTrDOF"); c >= 0) rotor.rotation.col(c) = axis;
  s.frames.push_back(rotor);
  s.frames.push_back(generator);
  meshes::MassProperties nacelle_mass = d.nacelle;
  nacelle_mass.cog = top + yaw * nacelle_mass.cog;
  nacelle_mass.inertia = yaw * nacelle_mass.inertia * yaw.transpose();
  s.bodies.push_back({.name = "nacelle", .frame = nacelle_frame, .mass = nacelle_mass});
  meshes::MassProperties rotor_mass = d.rotor_mass_in_rotor_frame();
  rotor_mass.cog = rest.apex + rest.frame * rotor_mass.cog;
  rotor_mass.inertia = rest.frame * rotor_mass.inertia * rest.frame.transpose();
  s.bodies.push_back({.name = "rotor", .frame = nacelle_frame + 1, .mass = rotor_mass});
  meshes::MassProperties generator_mass;
  generator_mass.mass = 0.0;
  generator_mass.cog = rest.apex;
  generator_mass.inertia = d.generator_inertia * axis * axis.transpose();
  s.bodies.push_back({.name = "generator", .frame = nacelle_frame + 2, .mass = generator_mass});
  return s;
}

}  // namespace tdsim
