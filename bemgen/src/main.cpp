// bemgen: added mass, damping, exciting forces and hydrostatics of a substructure's modes by our own
// low-order panel method, written as a WAMIT database (.1 .3 .hst) with a YAML sidecar. Under
// mpirun the problems are split round-robin across the ranks and rank 0 writes the files.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <malloc.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <numbers>

#include "bemgen/case.hpp"
#include "bemgen/conditioning.hpp"
#include "bemgen/distribute.hpp"
#include "bemgen/format/sidecar.hpp"
#include "bemgen/format/wamit.hpp"
#include "bemgen/hydrostatics.hpp"
#include "bemgen/solver.hpp"
#include "meshes/atomic_file.hpp"
#include "meshes/build.hpp"
#include "meshes/cli.hpp"
#include "meshes/error.hpp"
#include "meshes/json.hpp"
#include "meshes/resources.hpp"
#include "mpi_job.hpp"

namespace {

using namespace bemgen;

// The sidecar of this run: the database's metadata and the run's record.
format::Sidecar sidecar(const Case& c, const BemBody& body, const Eigen::MatrixXd& stiffness,
                        const Eigen::MatrixXd& newman, const Eigen::VectorXd& f0, const meshes::MeshSummary& mesh,
                        std::vector<format::Sidecar::HaskindCheck> haskind, const std::string& solved_symmetry) {
  format::Sidecar s;
  s.version = "bemgen 0.1.0";
  s.ulen = c.reference_length;
  s.density = c.substructure.water.density;
  s.gravity = c.substructure.water.gravity;
  s.depth = c.substructure.water.depth;
  s.reference_point = c.substructure.reference_point;
  for (const auto& m : body.modes) {
    s.modes.push_back({m.name, !m.translation,
                       m.component < 0 ? std::string("all") : c.substructure.components[m.component].name, m.point,
                       m.axis});
  }
  for (std::size_t k = 0; k < mesh.components.size(); ++k) {
    s.components.push_back({mesh.component_names[k], mesh.components[k].volume, mesh.components[k].cob});
  }
  s.static_buoyancy = f0;
  s.hydrostatics = stiffness;
  s.hydrostatics_newman = newman;
  s.haskind_vs_direct = std::move(haskind);
  s.mesh = {c.mesh_path.string(), mesh.symmetry.name(), mesh.panels, mesh.stored_panels};
  s.solver = {"source, constant panels, centroid collocation (the mean normal velocity over the panel near a source)",
              std::isinf(c.substructure.water.depth)
                  ? std::string("infinite depth")
                  : fmt::format("finite depth, h = {} m", c.substructure.water.depth),
              c.interior_lid ? "lid" : "none", solved_symmetry};
  return s;
}

std::string label(const Problem& p) {
  return p.kind == Problem::Kind::Zero       ? "omega = 0"
         : p.kind == Problem::Kind::Infinite ? "omega = inf"
                                             : fmt::format("omega = {:.4g} rad/s", p.omega);
}

// This rank's share of the problems, each with a progress line (prefixed by the rank under MPI).
std::vector<Outcome> solve_share(const Solver& solver, const std::vector<Problem>& problems, const MpiJob& job,
                                 bool quiet) {
  const auto share = problems_of_rank(problems.size(), job.rank(), job.size());
  const std::string who = job.size() > 1 ? fmt::format("rank {}/{} ", job.rank(), job.size()) : "";
  std::vector<Outcome> outcomes;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < share.size(); ++k) {
    Outcome o;
    o.index = share[k];
    const auto& p = problems[o.index];
    try {
      o.result = solver.solve(p);
      if (!o.result.added_mass.allFinite() || !o.result.damping.allFinite())
        throw std::runtime_error("non-finite result (singular system?)");
    } catch (const std::exception& e) {
      o.error = e.what();
    }
    if (!quiet) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      fmt::print(
          stderr,
          "bemgen: {}[{}/{}] {}  assembly {:.2f} s, solve {:.2f} s, condition {:.2g}; elapsed {:.1f} s, ETA {:.0f} s\n",
          who, k + 1, share.size(), label(p), o.result.assembly_seconds, o.result.solve_seconds,
          1.0 / o.result.reciprocal_condition, elapsed, elapsed / double(k + 1) * double(share.size() - k - 1));
    }
    outcomes.push_back(std::move(o));
  }
  return outcomes;
}

// The condition number of every solved problem, with a warning for each ill-conditioned one
// (bemgen/conditioning.hpp); the limits ω = 0 and ∞ by κ > 10⁸ alone.
std::vector<format::Sidecar::Conditioning> report_conditioning(const std::vector<Problem>& problems,
                                                               const std::vector<Outcome>& outcomes, bool lid,
                                                               bool quiet) {
  std::vector<format::Sidecar::Conditioning> all;
  std::vector<double> omegas, conditions;
  std::vector<std::size_t> finite;  // into `all`
  for (const auto& o : outcomes) {
    if (!o.error.empty()) continue;
    const auto& p = problems[o.index];
    const double condition = 1.0 / o.result.reciprocal_condition;
    all.push_back({p.omega, condition, p.kind != Problem::Kind::Finite && condition > kLargeCondition});
    if (p.kind != Problem::Kind::Finite) continue;
    finite.push_back(all.size() - 1);
    omegas.push_back(p.omega);
    conditions.push_back(condition);
  }
  std::vector<double> medians(all.size(), 0.0);
  for (const auto& flagged : ill_conditioned(omegas, conditions)) {
    all[finite[flagged.index]].ill_conditioned = true;
    medians[finite[flagged.index]] = flagged.neighbour_median;
  }
  for (std::size_t k = 0; k < all.size() && !quiet; ++k) {
    if (!all[k].ill_conditioned) continue;
    const std::string at = std::isinf(all[k].omega) ? "omega = inf"
                           : all[k].omega == 0.0    ? "omega = 0"
                                                    : fmt::format("omega = {:.4g} rad/s", all[k].omega);
    const std::string why =
        medians[k] > 0.0 ? fmt::format("{:.3g}, {:.1f} times the median of the frequencies within {:.0f} %",
                                       all[k].condition, all[k].condition / medians[k], 100.0 * kSpikeWindow)
                         : fmt::format("{:.3g}: the results have lost half of their 16 digits", all[k].condition);
    const std::string remedy =
        lid ? "check the mesh there (panels much smaller than the wavelength 2πg/ω², none on top of another)"
            : "it is likely an irregular frequency of the body's interior, where the results are wrong; "
              "irregular_frequencies: lid removes them";
    fmt::print(stderr, "bemgen: warning: {}: the system is ill-conditioned (condition number {}); {}\n", at, why,
               remedy);
  }
  return all;
}

// Rank 0: every rank's outcomes in problem order; other ranks: empty. One process: its own.
std::vector<Outcome> gather_outcomes(std::vector<Outcome> mine, const MpiJob& job, bool quiet) {
  if (job.size() == 1) return mine;
  std::vector<Outcome> all;
  std::vector<double> busy;  // seconds of assembly and solve per rank
  for (const auto& bytes : job.gather(pack(mine))) {
    busy.push_back(0.0);
    for (auto& o : unpack(bytes)) {
      busy.back() += o.result.assembly_seconds + o.result.solve_seconds;
      all.push_back(std::move(o));
    }
  }
  std::sort(all.begin(), all.end(), [](const Outcome& a, const Outcome& b) { return a.index < b.index; });
  if (job.rank() == 0 && !quiet) fmt::print(stderr, "bemgen: busy per rank {:.2f} s\n", fmt::join(busy, " s, "));
  return all;
}

int run(const MpiJob& job, const std::string& input, const std::vector<std::string>& overrides, bool json, bool quiet) {
  const Case c = load_case(input, overrides);
  if (job.rank() == 0) {  // before the solve, not after it
    for (const char* extension : {".1", ".3", ".hst", ".yaml"})
      meshes::AtomicOutputs::check_writable(c.output.string() + extension);
  }
  const meshes::PanelMesh whole = c.mesh.symmetry.any() ? c.mesh.expanded() : c.mesh;
  const BemBody full = make_body(whole, c.modes);  // hydrostatics integrate over every panel
  const Solver solver(make_body(c.mesh, c.modes, c.interior_lid), c.substructure.water);
  const double memory = solver.memory_bytes();
  const double available = meshes::available_memory_bytes();
  if (memory > 0.8 * available) {
    throw meshes::InputError(
        fmt::format("{}: {} panels need {:.1f} GB per frequency, more than 80 % of the {:.1f} GB "
                    "available on this machine; use a coarser mesh",
                    input, whole.panel_count(), memory / 1e9, available / 1e9));
  }
  std::vector<Problem> problems;
  if (c.include_limits) {
    problems.push_back({Problem::Kind::Zero, 0.0, {}});
    problems.push_back({Problem::Kind::Infinite, std::numeric_limits<double>::infinity(), {}});
  }
  std::vector<double> headings_rad;
  for (double h : c.headings_deg) headings_rad.push_back(h * std::numbers::pi / 180.0);
  for (double w : c.omegas) problems.push_back({Problem::Kind::Finite, w, headings_rad});
  if (!quiet && job.rank() == 0) {
    fmt::print(stderr,
               "bemgen: {} panels ({} solved{}, symmetry {}), {} modes, {} headings, {} problems{}; {:.2f} GB per "
               "frequency{}\n",
               whole.panel_count(), solver.body().panels.size(),
               c.interior_lid ? fmt::format(" + {} lid", solver.body().lid_panels.size()) : "",
               solver.body().symmetry.name(), c.modes.size(), c.headings_deg.size(), problems.size(),
               job.size() > 1 ? fmt::format(" over {} MPI ranks", job.size()) : "", memory / 1e9,
               job.size() > 1 ? " and rank" : "");
  }
  const auto outcomes = gather_outcomes(solve_share(solver, problems, job, quiet), job, quiet);
  if (job.rank() != 0) return 0;  // rank 0 reports failures and writes the files

  format::WamitDatabase db;
  db.density = c.substructure.water.density;
  db.gravity = c.substructure.water.gravity;
  db.ulen = c.reference_length;
  for (const auto& m : c.modes) db.rotational.push_back(!m.translation);
  std::vector<std::string> failures;
  std::vector<format::Sidecar::HaskindCheck> haskind;
  for (const auto& o : outcomes) {
    const auto& p = problems[o.index];
    if (!o.error.empty()) {
      failures.push_back(fmt::format("{} ({})", label(p), o.error));
      continue;
    }
    const auto& r = o.result;
    db.radiation.push_back({p.omega, r.added_mass, r.damping});
    if (p.kind == Problem::Kind::Finite) {
      db.excitation.push_back({p.omega, c.headings_deg, r.excitation});
      haskind.push_back(
          {p.omega, (r.haskind - r.excitation).cwiseAbs().maxCoeff() / r.excitation.cwiseAbs().maxCoeff()});
    }
  }
  const auto conditioning = report_conditioning(problems, outcomes, c.interior_lid, quiet);
  const Eigen::MatrixXd newman = newman_hydrostatics(full, db.density, db.gravity);
  db.stiffness = database_hydrostatics(full, whole, c.substructure);
  const Eigen::VectorXd f0 = static_buoyancy(full, whole, c.substructure);
  const auto mesh_summary = meshes::summarize(c.mesh, c.substructure.reference_point);

  meshes::AtomicOutputs outputs;
  auto with = [&](const char* extension) { return std::filesystem::path(c.output.string() + extension); };
  outputs.write(with(".1"), [&](std::ostream& out) { format::write_wamit_1(out, db); });
  outputs.write(with(".3"), [&](std::ostream& out) { format::write_wamit_3(out, db); });
  outputs.write(with(".hst"), [&](std::ostream& out) { format::write_wamit_hst(out, db); });
  format::Sidecar record =
      sidecar(c, full, db.stiffness, newman, f0, mesh_summary, std::move(haskind), solver.body().symmetry.name());
  record.condition_numbers = conditioning;
  outputs.write(with(".yaml"), [&](std::ostream& out) { format::write_sidecar(out, record); });
  outputs.commit();

  if (json) {
    meshes::JsonWriter j;
    j.begin_object().key("modes").begin_array();
    for (const auto& m : c.modes) j.value(m.name);
    j.end_array()
        .field("panels", static_cast<int>(whole.panel_count()))
        .field("problems", static_cast<int>(problems.size()));
    j.key("failed").begin_array();
    for (const auto& f : failures) j.value(f);
    j.end_array().key("ill_conditioned").begin_array();
    for (const auto& k : conditioning) {
      if (k.ill_conditioned) j.begin_object().field("omega", k.omega).field("condition", k.condition).end_object();
    }
    j.end_array().field("output", c.output.string()).end_object();
    fmt::print("{}\n", j.str());
  } else if (!quiet) {
    fmt::print("wrote {}.1 .3 .hst .yaml\n", c.output.string());
  }
  for (const auto& f : failures) fmt::print(stderr, "bemgen: error: the problem at {} failed\n", f);
  return failures.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const bemgen::MpiJob job(&argc, &argv);
  // Every frequency allocates the same dense matrices (tens of MB each): keep them in the heap
  // instead of fresh mmaps, so later frequencies reuse the pages rather than fault them in again.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App app{"bemgen: added mass, damping, exciting forces and hydrostatics in WAMIT format"};
  std::string input;
  std::vector<std::string> overrides;
  bool json = false, quiet = false;
  app.add_option("case", input, "case YAML file")->required();
  app.add_option("--set", overrides, "override a case key: key=value (YAML value), e.g. headings_deg=[0,90]");
  app.add_flag("--json", json, "print a JSON summary");
  app.add_flag("--quiet", quiet, "no progress lines");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return job.rank() == 0 ? app.exit(e) : e.get_exit_code();
  }
  const auto body = [&] { return run(job, input, overrides, json, quiet); };
  if (job.size() == 1) return meshes::run_guarded("bemgen", body);
  // Under MPI every rank reads the same input, so an input error is everyone's and rank 0 says it
  // once; anything else may have struck some ranks only, and the others would wait at the gather.
  try {
    return body();
  } catch (const meshes::Error& e) {
    if (job.rank() == 0) fmt::print(stderr, "bemgen: error: {}\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "bemgen: rank {}: internal error: {}\n", job.rank(), e.what());
    job.abort(2);
  }
}
