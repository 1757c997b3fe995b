#include "bemgen/case.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "meshes/config.hpp"
#include "meshes/error.hpp"
#include "meshes/files.hpp"
#include "meshes/hydrostatics.hpp"
#include "meshes/mesh_io.hpp"
#include "shapefn/kinematics.hpp"
#include "shapefn/modes_file.hpp"
#include "shapefn/shape_functions.hpp"

namespace bemgen {

namespace {

std::vector<double> parse_frequencies(const meshes::ConfigNode& node) {
  node.allow_only({"omega", "period"});
  if (node.has("omega") == node.has("period")) node.fail("give exactly one of 'omega' or 'period'");
  std::vector<double> omegas;
  if (node.has("period")) {
    const auto periods = node.child("period");
    for (double t : periods.as_numbers()) {
      if (!(t > 0.0) || !std::isfinite(t)) periods.fail(fmt::format("periods must be positive, got {}", t));
      omegas.push_back(2.0 * std::numbers::pi / t);
    }
  } else {
    const auto omega = node.child("omega");
    if (omega.is_map()) {
      omega.allow_only({"start", "stop", "step"});
      const double start = omega.positive("start"), stop = omega.positive("stop"), step = omega.positive("step");
      if (stop < start) omega.fail(fmt::format("stop ({}) is below start ({})", stop, start));
      for (int k = 0; start + k * step <= stop * (1 + 1e-12); ++k) omegas.push_back(start + k * step);
    } else {
      for (double w : omega.as_numbers()) {
        if (!(w > 0.0) || !std::isfinite(w)) omega.fail(fmt::format("frequencies must be positive, got {}", w));
        omegas.push_back(w);
      }
    }
  }
  if (omegas.empty()) node.fail("the frequency list is empty");
  return omegas;
}

}  // namespace

Case load_case(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  const auto root = meshes::ConfigNode::load_file_with_overrides(path, overrides);
  root.allow_only({"substructure", "water", "mesh", "modes", "frequencies", "include_limits", "headings_deg",
                   "irregular_frequencies", "reference_length", "output"});
  Case c;
  c.file = path;
  c.substructure = meshes::load_substructure(root.path("substructure"));
  // One substructure file, several cases: the case's depth replaces the substructure's.
  if (const auto water = root.optional_child("water")) {
    water->allow_only({"depth"});
    c.substructure.water.depth = meshes::parse_water_depth(water->child("depth"));
  }
  c.mesh_path = root.path("mesh");
  if (!meshes::path_exists(meshes::tags_path(c.mesh_path))) {
    root.child("mesh").fail(
        fmt::format("mesh '{}' has no .tags sidecar; 'meshes build' writes one", c.mesh_path.string()));
  }
  c.mesh = shapefn::match_components(meshes::read_gdf(c.mesh_path), c.substructure, c.mesh_path.string());
  for (std::size_t p = 0; p < c.mesh.panel_count(); ++p) {
    for (int k = 0; k < c.mesh.panels[p].vertex_count(); ++k) {
      if (c.mesh.vertex(p, k).z() > 1e-6) {
        root.child("mesh").fail(fmt::format("panel {} of '{}' reaches above the waterline (z = {:.4g} m)", p + 1,
                                            c.mesh_path.string(), c.mesh.vertex(p, k).z()));
      }
      if (c.mesh.vertex(p, k).z() < -c.substructure.water.depth * (1.0 + 1e-9)) {
        root.child("mesh").fail(
            fmt::format("panel {} of '{}' reaches below the seabed (z = {:.4g} m, water.depth {} m)", p + 1,
                        c.mesh_path.string(), c.mesh.vertex(p, k).z(), c.substructure.water.depth));
      }
    }
  }
  const auto summary = meshes::compute_hydrostatics(c.mesh, c.substructure.reference_point);
  if (!(summary.volume > 0.0)) {
    root.child("mesh").fail(
        fmt::format("the mesh encloses a volume of {:.4g} m³: its normals point into the body "
                    "(they must point out of the body, into the water)",
                    summary.volume));
  }

  c.modes_source = root.string_or("modes", "rigid");
  c.modes = rigid_modes(c.substructure.reference_point);
  if (c.modes_source == "per-component-rigid") {
    c.modes.clear();
    for (int k = 0; k < static_cast<int>(c.substructure.components.size()); ++k) {
      const auto more =
          rigid_modes(shapefn::component_reference(c.substructure, k), k, c.substructure.components[k].name + "_");
      c.modes.insert(c.modes.end(), more.begin(), more.end());
    }
  } else if (c.modes_source != "rigid") {
    const auto file = shapefn::read_modes(root.path("modes"), static_cast<long>(c.mesh.panel_count()));
    for (const auto& r : file.modes) {
      const int component = c.substructure.find(r.component_name);
      if (component < 0) {
        root.child("modes").fail(
            fmt::format("mode '{}' belongs to component '{}', which the substructure does not have", r.mode.name,
                        r.component_name));
      }
      c.modes.push_back(
          {r.mode.name, r.mode.kind == shapefn::ModeKind::Translation, component, r.mode.point, r.mode.axis});
    }
    // The file's shapes must be those of this mesh: compare at the stored centroids.
    for (std::size_t p = 0; p < c.mesh.panel_count(); ++p) {
      if ((file.centroids[p] - c.mesh.geometry(p).centroid).norm() > 1e-6 * (1 + file.centroids[p].norm())) {
        root.child("modes").fail(
            fmt::format("the modes file was made for another mesh (panel {} is elsewhere)", p + 1));
      }
    }
  }

  c.omegas = parse_frequencies(root.child("frequencies"));
  c.include_limits = root.boolean_or("include_limits", true);
  c.headings_deg = root.has("headings_deg") ? root.child("headings_deg").as_numbers() : std::vector<double>{0.0};
  for (double h : c.headings_deg) {
    if (std::abs(h) > 360.0) root.child("headings_deg").fail(fmt::format("heading {} deg is outside ±360", h));
  }
  const auto irregular = root.string_or("irregular_frequencies", "none");
  c.interior_lid = irregular == "lid";
  if (irregular != "lid" && irregular != "none") {
    root.child("irregular_frequencies").fail(fmt::format("expected lid or none, got '{}'", irregular));
  }
  c.reference_length = root.has("reference_length") ? root.positive("reference_length") : 1.0;
  c.output = root.path("output");
  return c;
}

}  // namespace bemgen
