// bemgen's YAML sidecar: writer and reader (SI units, see sidecar.hpp).
#include "bemgen/format/sidecar.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "meshes/config.hpp"

namespace bemgen::format {

namespace {

std::vector<double> as_list(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

void emit_matrix(YAML::Emitter& out, const Eigen::MatrixXd& m) {
  out << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    out << YAML::Flow << YAML::BeginSeq;
    for (Eigen::Index j = 0; j < m.cols(); ++j) out << m(i, j);
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq;
}

}  // namespace

void write_sidecar(std::ostream& stream, const Sidecar& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  out << YAML::Comment("bemgen hydrodynamic database sidecar (SI units)") << YAML::BeginMap;
  out << YAML::Key << "version" << YAML::Value << s.version;
  out << YAML::Key << "ulen" << YAML::Value << s.ulen;
  out << YAML::Key << "density" << YAML::Value << s.density;
  out << YAML::Key << "gravity" << YAML::Value << s.gravity;
  out << YAML::Key << "depth" << YAML::Value << (std::isinf(s.depth) ? std::string("inf") : fmt::format("{}", s.depth));
  out << YAML::Key << "reference_point" << YAML::Value << YAML::Flow << as_list(s.reference_point);
  out << YAML::Key << "modes" << YAML::Value << YAML::BeginSeq;
  for (const auto& m : s.modes) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << m.name << YAML::Key << "type"
        << YAML::Value << (m.rotation ? "rotation" : "translation") << YAML::Key << "component" << YAML::Value
        << m.component << YAML::Key << "point" << YAML::Value << as_list(m.point) << YAML::Key << "axis" << YAML::Value
        << as_list(m.axis) << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "components" << YAML::Value << YAML::BeginSeq;
  for (const auto& c : s.components) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << c.name << YAML::Key << "volume"
        << YAML::Value << c.volume << YAML::Key << "cob" << YAML::Value << as_list(c.cob) << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "static_buoyancy" << YAML::Value << YAML::Flow
      << std::vector<double>(s.static_buoyancy.data(), s.static_buoyancy.data() + s.static_buoyancy.size());
  out << YAML::Key << "hydrostatics" << YAML::Value;
  emit_matrix(out, s.hydrostatics);
  out << YAML::Key << "hydrostatics_newman" << YAML::Value;
  emit_matrix(out, s.hydrostatics_newman);
  Eigen::Index row = 0, column = 0;
  const double largest = (s.hydrostatics - s.hydrostatics_newman).cwiseAbs().maxCoeff(&row, &column);
  out << YAML::Key << "hydrostatics_vs_newman" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "max_abs_difference" << YAML::Value << largest << YAML::Key << "at" << YAML::Value << YAML::Flow
      << std::vector<int>{int(row) + 1, int(column) + 1} << YAML::Key << "relative_to_max_entry" << YAML::Value
      << largest / s.hydrostatics.cwiseAbs().maxCoeff() << YAML::EndMap;
  out << YAML::Key << "haskind_vs_direct" << YAML::Value << YAML::BeginSeq;
  for (const auto& h : s.haskind_vs_direct) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "omega" << YAML::Value << h.omega << YAML::Key
        << "max_relative_difference" << YAML::Value << h.max_relative_difference << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "condition_numbers" << YAML::Value << YAML::BeginSeq;
  for (const auto& c : s.condition_numbers) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "omega" << YAML::Value << c.omega << YAML::Key << "condition"
        << YAML::Value << c.condition << YAML::Key << "ill_conditioned" << YAML::Value << c.ill_conditioned
        << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "mesh" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "file" << YAML::Value
      << s.mesh.file << YAML::Key << "panels" << YAML::Value << s.mesh.panels << YAML::Key << "stored_panels"
      << YAML::Value << s.mesh.stored_panels << YAML::Key << "symmetry" << YAML::Value << s.mesh.symmetry
      << YAML::EndMap;
  out << YAML::Key << "solver" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "formulation"
      << YAML::Value << s.solver.formulation << YAML::Key << "green_function" << YAML::Value << s.solver.green_function
      << YAML::Key << "irregular_frequencies" << YAML::Value << s.solver.irregular_frequencies << YAML::Key
      << "symmetry_solved" << YAML::Value << s.solver.symmetry_solved << YAML::EndMap;
  out << YAML::EndMap;
  stream << out.c_str() << "\n";
}

Sidecar read_sidecar(const std::filesystem::path& path) {
  const auto node = meshes::ConfigNode::load_file(path);
  Sidecar s;
  s.density = node.number("density");
  s.where.density = node.child("density").where();
  s.gravity = node.number("gravity");
  s.where.gravity = node.child("gravity").where();
  s.ulen = node.positive("ulen");
  s.where.ulen = node.child("ulen").where();
  s.depth = node.number_or("depth", std::numeric_limits<double>::infinity());
  const auto modes = node.child("modes");
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const auto m = modes.element(k);
    const std::string type = m.string("type");
    if (type != "translation" && type != "rotation") m.child("type").fail("expected 'translation' or 'rotation'");
    Sidecar::Mode mode;
    mode.name = m.string("name");
    mode.rotation = type == "rotation";
    s.modes.push_back(std::move(mode));
  }
  if (const auto f0 = node.optional_child("static_buoyancy")) {
    const auto values = f0->as_numbers();
    if (values.size() != s.modes.size()) {
      f0->fail(fmt::format("expected {} numbers, one per mode, got {}", s.modes.size(), values.size()));
    }
    s.static_buoyancy = Eigen::Map<const Eigen::VectorXd>(values.data(), Eigen::Index(values.size()));
  }
  if (const auto components = node.optional_child("components")) {
    for (std::size_t k = 0; k < components->size(); ++k) {
      const auto c = components->element(k);
      s.components.push_back({c.string("name"), c.number("volume"), c.vector3("cob")});
    }
  }
  return s;
}

}  // namespace bemgen::format
