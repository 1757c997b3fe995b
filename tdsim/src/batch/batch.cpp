// The batch runner (batch/batch.hpp): each case's provenance and inputs hash, its child process,
// its record, and the study's table.
#include "tdsim/batch/batch.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "meshes/atomic_file.hpp"
#include "meshes/error.hpp"
#include "meshes/files.hpp"
#include "meshes/sha256.hpp"
#include "tdsim/model_config.hpp"
#include "tdsim/provenance.hpp"

extern char** environ;

namespace tdsim::batch {

namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The last non-empty line of `text` without the tool's "tdsim: error: " prefix.
std::string last_sentence(const std::string& text) {
  std::string line, last;
  std::istringstream in(text);
  while (std::getline(in, line))
    if (!line.empty() && line.find_first_not_of(" \r\t") != std::string::npos) last = line;
  for (const char* prefix : {"tdsim: error: ", "tdsim: internal error: "})
    if (last.starts_with(prefix)) return last.substr(std::string(prefix).size());
  return last;
}

double number(const YAML::Node& n) { return n && !n.IsNull() ? n.as<double>() : std::nan(""); }

/// The quantities of a child's JSON, by analysis.
std::vector<std::pair<std::string, double>> values_of(Analysis analysis, const YAML::Node& j) {
  std::vector<std::pair<std::string, double>> v;
  if (analysis == Analysis::Run) {
    for (const auto& channel : j["statistics"]) {
      const auto name = channel.first.as<std::string>();
      if (name == "Time") continue;
      const auto unit = channel.second["unit"].as<std::string>();
      for (const char* s : {"mean", "std", "min", "max"})
        v.emplace_back(fmt::format("{}.{}[{}]", name, s, unit), number(channel.second[s]));
    }
  } else if (analysis == Analysis::Static) {
    for (const auto& offset : j["offsets"]) {
      const auto dof = offset.first.as<std::string>();
      v.emplace_back(fmt::format("{}.offset[{}]", dof, j["units"][dof].as<std::string>()), number(offset.second));
    }
    for (const auto& line : j["lines"])
      v.emplace_back(fmt::format("{}.fairlead_tension[N]", line["name"].as<std::string>()),
                     number(line["fairlead_tension"]));
  } else if (analysis == Analysis::Eig) {
    // Per DOF the period of the first oscillating mode that eig lists with that DOF dominant.
    std::set<std::string> seen;
    for (const auto& mode : j["modes"]) {
      const auto dof = mode["dominant"].as<std::string>();
      if (mode["kind"].as<std::string>() != "oscillating" || !seen.insert(dof).second) continue;
      v.emplace_back(fmt::format("{}.eig_period[s]", dof), number(mode["period"]));
    }
  } else {
    for (const auto& dof : j) {
      const auto name = dof.first.as<std::string>();
      v.emplace_back(fmt::format("{}.period[s]", name), number(dof.second["period"]));
      v.emplace_back(fmt::format("{}.damping_ratio[-]", name), number(dof.second["damping_ratio"]));
    }
  }
  return v;
}

/// The files a finished case leaves, its record aside.
std::vector<std::filesystem::path> outputs_of(const Study& study, const Case& c) {
  std::vector<std::filesystem::path> files{case_file(study, c, ".json")};
  if (c.analysis == Analysis::Run) {
    files.push_back(case_file(study, c, ".out"));
    files.push_back(case_file(study, c, ".summary.yaml"));
  }
  return files;
}

std::vector<std::string> command_of(const Study& study, const Case& c) {
  std::vector<std::string> args{executable_path().string(), analysis_name(c.analysis), c.model.string()};
  for (const auto& o : c.overrides) args.insert(args.end(), {"--set", o});
  args.insert(args.end(), {"--set", "output.file=" + std::filesystem::absolute(case_file(study, c, ".out")).string(),
                           "--quiet", "--json"});
  args.insert(args.end(), c.arguments.begin(), c.arguments.end());
  return args;
}

/// One shell-quoted line (the case's command in its log, to rerun it by hand).
std::string shell_line(const std::vector<std::string>& args) {
  std::string line;
  for (const auto& a : args) {
    if (!line.empty()) line += ' ';
    const bool plain = a.find_first_of(" '\"{}[]$*?;&|<>()\\,#") == std::string::npos;
    if (plain) {
      line += a;
      continue;
    }
    line += '\'';
    for (const char ch : a) line += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    line += '\'';
  }
  return line;
}

/// What rank 0 knows of a case before it runs: its provenance, its inputs hash, or why it cannot run.
struct Prepared {
  std::vector<std::pair<std::string, std::string>> provenance;
  std::string inputs_sha256;
  std::optional<std::string> error;
};

Prepared prepare(const Case& c) {
  Prepared p;
  p.provenance = {{"case", c.name},
                  {"group", c.group},
                  {"analysis", analysis_name(c.analysis)},
                  {"model", c.model_name},
                  {"model_file", c.model.string()},
                  {"overrides", fmt::format("{}", fmt::join(c.overrides, "; "))}};
  try {
    if (!meshes::is_file(c.model))
      throw meshes::InputError(
          fmt::format("{}: model '{}' of model '{}' does not exist", c.where, c.model.string(), c.model_name));
    const ModelConfig config = load_model_config(c.model, c.overrides);
    p.provenance.emplace_back("wind_seed", config.wind.type == Wind::Type::Kaimal
                                               ? fmt::format("{}", config.wind.kaimal.seed)
                                               : std::string());
    p.provenance.emplace_back(
        "wave_seed", config.waves.type == Waves::Type::Jonswap || config.waves.type == Waves::Type::PiersonMoskowitz
                         ? fmt::format("{}", config.waves.seed)
                         : std::string());
    p.inputs_sha256 = tdsim::inputs_sha256(
        config, c.overrides, fmt::format("{} {}", analysis_name(c.analysis), fmt::join(c.arguments, " ")));
  } catch (const meshes::Error& e) {
    p.error = e.what();
    p.provenance.resize(6);  // the case's own, without the seeds that need its model
    p.provenance.emplace_back("wind_seed", "");
    p.provenance.emplace_back("wave_seed", "");
  }
  p.provenance.emplace_back("tdsim_version", tdsim_version);
  p.provenance.emplace_back("tdsim_sha256", executable_sha256());
  p.provenance.emplace_back("inputs_sha256", p.inputs_sha256);
  return p;
}

/// The last success of a case whose inputs and outputs are as they were then.
std::optional<CaseRecord> unchanged(const Study& study, const Case& c, const std::string& inputs_sha256) {
  const auto file = case_file(study, c, ".record.yaml");
  if (inputs_sha256.empty() || !meshes::is_file(file)) return std::nullopt;
  try {
    CaseRecord r = record_from_text(read_text(file));
    if (!r.ok || r.inputs_sha256 != inputs_sha256) return std::nullopt;
    for (const auto& [output, sha] : r.outputs)
      if (!meshes::is_file(output) || meshes::sha256_file(output) != sha) return std::nullopt;
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // an unreadable record: run the case again
  }
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string quoted = "\"";
  for (const char ch : s) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

void write_table(const std::filesystem::path& table, const std::vector<Prepared>& prepared,
                 const std::vector<CaseRecord>& records) {
  std::vector<std::string> columns;
  std::set<std::string> seen;
  for (const auto& r : records)
    for (const auto& [name, value] : r.values)
      if (seen.insert(name).second) columns.push_back(name);
  meshes::AtomicOutputs outputs;
  outputs.write(table, [&](std::ostream& o) {
    std::vector<std::string> header;
    for (const auto& [key, value] : prepared.front().provenance) header.push_back(key);
    header.insert(header.end(), {"status", "message", "wall_seconds"});
    header.insert(header.end(), columns.begin(), columns.end());
    for (std::size_t k = 0; k < header.size(); ++k) o << (k ? "," : "") << csv_field(header[k]);
    o << "\n";
    for (std::size_t i = 0; i < records.size(); ++i) {
      std::vector<std::string> row;
      for (const auto& [key, value] : prepared[i].provenance) row.push_back(value);
      row.insert(row.end(), {records[i].ok ? "ok" : "failed", records[i].message,
                             records[i].ok ? fmt::format("{:.3f}", records[i].wall_seconds) : std::string()});
      const std::map<std::string, double> values(records[i].values.begin(), records[i].values.end());
      for (const auto& column : columns) {
        const auto found = values.find(column);
        row.push_back(found == values.end() ? std::string() : fmt::format("{}", found->second));
      }
      for (std::size_t k = 0; k < row.size(); ++k) o << (k ? "," : "") << csv_field(row[k]);
      o << "\n";
    }
  });
  outputs.commit();
}

}  // namespace

std::string to_text(const CaseRecord& r) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap << YAML::Key << "status" << YAML::Value << (r.ok ? "ok" : "failed");
  out << YAML::Key << "message" << YAML::Value << r.message;
  out << YAML::Key << "wall_seconds" << YAML::Value << r.wall_seconds;
  out << YAML::Key << "inputs_sha256" << YAML::Value << r.inputs_sha256;
  out << YAML::Key << "outputs" << YAML::Value << YAML::BeginMap;
  for (const auto& [file, sha] : r.outputs) out << YAML::Key << file << YAML::Value << sha;
  out << YAML::EndMap << YAML::Key << "values" << YAML::Value << YAML::BeginMap;
  for (const auto& [name, value] : r.values) out << YAML::Key << name << YAML::Value << value;
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

CaseRecord record_from_text(const std::string& text) {
  const YAML::Node n = YAML::Load(text);
  CaseRecord r;
  r.ok = n["status"].as<std::string>() == "ok";
  r.message = n["message"].as<std::string>("");
  r.wall_seconds = n["wall_seconds"].as<double>();
  r.inputs_sha256 = n["inputs_sha256"].as<std::string>("");
  for (const auto& o : n["outputs"]) r.outputs.emplace_back(o.first.as<std::string>(), o.second.as<std::string>());
  for (const auto& v : n["values"]) r.values.emplace_back(v.first.as<std::string>(), v.second.as<double>());
  return r;
}

std::filesystem::path case_file(const Study& study, const Case& c, const std::string& extension) {
  return study.output / (c.name + extension);
}

LocalPool::LocalPool(const Study& study, int jobs) : study_(study), jobs_(std::max(jobs, 1)) {}

LocalPool::~LocalPool() {
  for (const auto& r : running_) {
    ::kill(r.pid, SIGTERM);
    ::waitpid(r.pid, nullptr, 0);
  }
}

void LocalPool::start(std::size_t index, const std::string& inputs_sha256) {
  const Case& c = study_.cases[index];
  const auto args = command_of(study_, c);
  const auto log = case_file(study_, c, ".log");
  std::ofstream(log) << shell_line(args) << "\n";  // the command first, to rerun the case by hand
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, case_file(study_, c, ".json").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_APPEND, 0644);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // One thread per case: the cases share the cores, and a case's numbers do not depend on `jobs`.
  std::vector<std::string> environment{"OMP_NUM_THREADS=1"};
  for (char** e = environ; *e; ++e)
    if (!std::string(*e).starts_with("OMP_NUM_THREADS=")) environment.emplace_back(*e);
  std::vector<char*> envp;
  for (auto& e : environment) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  const int error = ::posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    CaseRecord r;
    r.message = fmt::format("cannot start {}: {}", argv[0], std::strerror(error));
    failed_to_start_.emplace_back(index, r);
    return;
  }
  running_.push_back({index, pid, now_seconds(), inputs_sha256});
}

CaseRecord LocalPool::finish(const Running& run, int status) const {
  const Case& c = study_.cases[run.index];
  CaseRecord r;
  r.wall_seconds = now_seconds() - run.started;
  r.inputs_sha256 = run.inputs_sha256;
  const auto log = case_file(study_, c, ".log");
  if (WIFSIGNALED(status)) {
    r.message = fmt::format("tdsim {} was killed by signal {} ({}); its log: {}", analysis_name(c.analysis),
                            WTERMSIG(status), strsignal(WTERMSIG(status)), log.string());
    return r;
  }
  if (WEXITSTATUS(status) != 0) {
    r.message = last_sentence(read_text(log));
    if (r.message.empty())
      r.message = fmt::format("tdsim exited with {}; its log: {}", WEXITSTATUS(status), log.string());
    return r;
  }
  try {
    r.values = values_of(c.analysis, YAML::Load(read_text(case_file(study_, c, ".json"))));
    for (const auto& file : outputs_of(study_, c)) r.outputs.emplace_back(file.string(), meshes::sha256_file(file));
    r.ok = true;
    meshes::AtomicOutputs outputs;
    outputs.write(case_file(study_, c, ".record.yaml"), [&](std::ostream& o) { o << to_text(r); });
    outputs.commit();
  } catch (const std::exception& e) {
    r = CaseRecord{};
    r.message =
        fmt::format("cannot read the results of the case ({}): {}", case_file(study_, c, ".json").string(), e.what());
  }
  return r;
}

std::vector<std::pair<std::size_t, CaseRecord>> LocalPool::poll() {
  auto finished = std::move(failed_to_start_);
  failed_to_start_.clear();
  for (auto it = running_.begin(); it != running_.end();) {
    int status = 0;
    if (::waitpid(it->pid, &status, WNOHANG) == it->pid) {
      finished.emplace_back(it->index, finish(*it, status));
      it = running_.erase(it);
    } else {
      ++it;
    }
  }
  return finished;
}

BatchSummary run_batch(const Study& study, const BatchOptions& options) {
  const double started = now_seconds();
  std::filesystem::create_directories(study.output);
  const std::size_t n = study.cases.size();
  std::vector<Prepared> prepared;
  std::vector<CaseRecord> records(n);
  std::deque<std::size_t> queue;
  BatchSummary summary;
  summary.cases = static_cast<int>(n);
  int finished_count = 0;
  const auto report = [&](std::size_t i, const CaseRecord& r, const char* how) {
    records[i] = r;
    ++finished_count;
    if (!r.ok) ++summary.failed;
    if (options.quiet) return;
    const auto& name = study.cases[i].name;
    if (!r.ok) {
      fmt::print(stderr, "batch: [{}/{}] {} FAILED: {}\n", finished_count, n, name, r.message);
    } else {
      fmt::print(stderr, "batch: [{}/{}] {} {} ({:.1f} s)\n", finished_count, n, name, how, r.wall_seconds);
    }
  };
  for (std::size_t i = 0; i < n; ++i) {
    prepared.push_back(prepare(study.cases[i]));
    if (prepared[i].error) continue;
    if (auto r = unchanged(study, study.cases[i], prepared[i].inputs_sha256)) {
      ++summary.reused;
      records[i] = *r;
      continue;
    }
    queue.push_back(i);
  }
  if (!options.quiet) {
    fmt::print(stderr, "batch: {}: {} cases, {} unchanged since their last run, {} to run, {} at a time{}\n",
               study.name, n, summary.reused, queue.size(), options.jobs, options.workers);
  }
  finished_count = summary.reused;
  for (std::size_t i = 0; i < n; ++i) {
    if (!prepared[i].error) continue;
    CaseRecord r;
    r.message = *prepared[i].error;
    report(i, r, "");
  }
  LocalPool pool(study, options.jobs);
  const auto next = [&]() -> std::optional<std::pair<std::size_t, std::string>> {
    if (queue.empty()) return std::nullopt;
    const std::size_t i = queue.front();
    queue.pop_front();
    return std::pair(i, prepared[i].inputs_sha256);
  };
  while (true) {
    while (pool.has_free_slot() && !queue.empty()) {
      const auto [i, sha] = *next();
      pool.start(i, sha);
    }
    bool progressed = false;
    for (const auto& [i, r] : pool.poll()) {
      report(i, r, "done");
      progressed = true;
    }
    if (options.exchange) {
      for (const auto& [i, text] : options.exchange->poll(next)) {
        report(i, record_from_text(text), "done");
        progressed = true;
      }
    }
    if (queue.empty() && pool.running() == 0 && (!options.exchange || options.exchange->done())) break;
    if (!progressed) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  summary.table = study.output / (study.name + ".csv");
  write_table(summary.table, prepared, records);
  summary.wall_seconds = now_seconds() - started;
  return summary;
}

void serve_cases(const Study& study, int jobs, CaseSource& source) {
  std::filesystem::create_directories(study.output);  // another machine's file system, maybe
  LocalPool pool(study, jobs);
  bool stopped = false;
  while (!stopped || pool.running() > 0) {
    while (!stopped && pool.has_free_slot()) {
      const auto next = source.request();
      if (!next) {
        stopped = true;
        break;
      }
      pool.start(next->first, next->second);
    }
    const auto finished = pool.poll();
    for (const auto& [i, r] : finished) source.report(i, to_text(r));
    if (finished.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace tdsim::batch
