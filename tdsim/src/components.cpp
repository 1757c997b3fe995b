#include "tdsim/components.hpp"

#include <fmt/format.h>

#include "meshes/error.hpp"
#include "tdsim/control/discon_controller.hpp"
#include "tdsim/hydro/hydrostatics.hpp"
#include "tdsim/hydro/morison_drag.hpp"
#include "tdsim/hydro/radiation/memory.hpp"
#include "tdsim/hydro/wave_excitation.hpp"
#include "tdsim/linear_terms.hpp"
#include "tdsim/mooring/catenary_mooring.hpp"
#include "tdsim/mooring/lumped_mooring.hpp"
#include "tdsim/pto/power_take_off.hpp"
#include "tdsim/turbine/turbine.hpp"
#include "tdsim/wind/bts_file.hpp"
#include "tdsim/wind/kaimal.hpp"

namespace tdsim {

std::vector<int> wave_samplings(const ModelConfig& config, int dofs) {
  const bool lumped = config.mooring.type == Mooring::Type::Lumped && config.mooring.system.lumped.wave_kinematics;
  return {1, dofs, lumped ? LumpedMooring::wave_sampling_count(config.mooring.system) : 0,
          MorisonDrag::wave_sampling_count(config.hydro.drag_members)};
}

Eigen::MatrixXd resolve_matrix(const Structure& structure, const NamedMatrix& m) {
  const int n = structure.dof_count();
  if (m.full) {
    if (m.full->rows() != n) {
      throw meshes::InputError(fmt::format("{}: expected a {}×{} matrix (the DOFs: {}), got {}×{}", m.where, n, n,
                                           fmt::join(structure.dof_names(), ", "), m.full->rows(), m.full->cols()));
    }
    return *m.full;
  }
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXi given = Eigen::MatrixXi::Zero(n, n);
  for (const auto& e : m.entries) {
    const int i = structure.dof_index(e.row, e.where), j = structure.dof_index(e.column, e.where);
    if (given(i, j)++) {
      throw meshes::InputError(fmt::format("{}: the pair {}-{} is given twice (a pair sets both (i, j) and (j, i))",
                                           e.where, e.row, e.column));
    }
    given(j, i) = given(i, j);
    out(i, j) = e.value;
    out(j, i) = e.value;
  }
  return out;
}

namespace {

std::shared_ptr<const WindField> build_wind(const Wind& w, std::vector<std::string>& notes) {
  switch (w.type) {
    case Wind::Type::Still:
      return std::make_shared<SteadyWind>(0.0, 0.0);
    case Wind::Type::Steady:
      return std::make_shared<SteadyWind>(w.speed, w.heading_deg);
    case Wind::Type::PowerLaw:
      return std::make_shared<PowerLawWind>(w.speed, w.reference_height, w.exponent, w.heading_deg);
    case Wind::Type::TurbSim:
      return std::make_shared<FullFieldWind>(read_bts(w.file), w.heading_deg, w.file.string());
    case Wind::Type::Kaimal: {
      WindGrid grid = generate_kaimal(w.kaimal);
      if (!w.save.empty()) {
        write_bts(w.save, grid);
        notes.push_back(fmt::format("the Kaimal wind field is written to {}", w.save.string()));
      }
      return std::make_shared<FullFieldWind>(std::move(grid), w.heading_deg,
                                             fmt::format("{} (the Kaimal field of seed {})", w.where, w.kaimal.seed));
    }
  }
  return nullptr;
}

std::unique_ptr<Controller> build_controller(const TurbineConfig& t) {
  switch (t.control) {
    case TurbineConfig::Control::Baseline:
      return std::make_unique<BaselineTurbineController>(t.baseline, "baseline");
    case TurbineConfig::Control::Oc3Hywind:
      return std::make_unique<BaselineTurbineController>(t.baseline, "oc3");
    case TurbineConfig::Control::Discon:
      break;
  }
  DisconSettings settings;
  settings.library = t.discon.string();
  settings.input_file = t.discon_infile.string();
  settings.output_name = t.discon.stem().string();
  settings.min_pitch = t.baseline.min_pitch;
  settings.max_pitch = t.baseline.max_pitch;
  return std::make_unique<DisconController>(settings);
}

}  // namespace

Components build_components(const ModelConfig& config, const Structure& structure, const HydroDatabase& database,
                            const WaveField& waves, const Eigen::VectorXd& static_buoyancy,
                            std::vector<std::string>& notes) {
  const int n = structure.dof_count();
  Components list;
  if (config.base == Base::Floating) {
    list.push_back(std::make_unique<WaveExcitation>(waves, database));
    list.push_back(std::make_unique<Hydrostatics>(static_buoyancy, database.hydrostatic_stiffness));
    list.push_back(build_radiation(config, database, notes));
  }

  const Eigen::MatrixXd stiffness = resolve_matrix(structure, config.hydro.additional_stiffness);
  const Eigen::MatrixXd damping = resolve_matrix(structure, config.hydro.additional_damping);
  if (!stiffness.isZero(0.0) || !damping.isZero(0.0)) {
    list.push_back(
        std::make_unique<LinearTerms>("additional linear terms", Eigen::VectorXd::Zero(n), stiffness, damping));
  }
  if (config.mooring.type == Mooring::Type::Catenary) {
    list.push_back(std::make_unique<CatenaryMooring>(structure, config.mooring.system, config.substructure.water));
  } else if (config.mooring.type == Mooring::Type::Lumped) {
    Eigen::VectorXd initial = Eigen::VectorXd::Zero(n);  // the lines settle at the run's initial offsets
    for (const auto& e : config.initial.entries) initial[structure.dof_index(e.row, e.where)] = e.value;
    list.push_back(std::make_unique<LumpedMooring>(structure, config.mooring.system, config.substructure.water, waves,
                                                   initial, notes));
  }
  Eigen::VectorXd mooring_force = Eigen::VectorXd::Zero(n);
  for (const auto& e : config.mooring.force.entries) mooring_force[structure.dof_index(e.row, e.where)] += e.value;
  const Eigen::MatrixXd mooring_stiffness = resolve_matrix(structure, config.mooring.stiffness);
  if (!mooring_stiffness.isZero(0.0) || !mooring_force.isZero(0.0)) {
    list.push_back(
        std::make_unique<LinearTerms>("linear mooring", mooring_force, mooring_stiffness, Eigen::MatrixXd::Zero(n, n)));
  }
  if (!config.ptos.empty()) {
    std::vector<PowerTakeOffs::Unit> units;
    for (const auto& p : config.ptos) units.push_back({structure.dof_index(p.dof, p.where), p});
    list.push_back(std::make_unique<PowerTakeOffs>(structure, units));
  }
  if (!config.hydro.drag_members.empty()) {
    list.push_back(
        std::make_unique<MorisonDrag>(structure, waves, config.hydro.drag_members, config.substructure.water.density));
  }
  if (config.turbine.definition) {
    list.push_back(std::make_unique<Turbine>(structure, config.turbine, build_wind(config.wind, notes),
                                             build_controller(config.turbine), config.simulation.dt));
  }
  return list;
}

}  // namespace tdsim
