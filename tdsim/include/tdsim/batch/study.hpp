// A study (tdsim/README.md, *Batch runs*): many tdsim runs from named base models and a table of overrides
// (the `--set` keys), listed in one YAML file — groups of cases, each the cross product of its
// models and its `vary` axes. Nothing here runs anything (batch.hpp does).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tdsim::batch {

/// What a case runs: `tdsim run`, `tdsim static`, `tdsim decay --all` or `tdsim eig`.
enum class Analysis { Run, Static, Decay, Eig };
const char* analysis_name(Analysis a);

struct Case {
  std::string name;  ///< unique in the study: <group>-<model>[-<label> per vary axis]
  std::string group, model_name;
  Analysis analysis = Analysis::Run;
  std::filesystem::path model;         ///< the model file
  std::vector<std::string> overrides;  ///< key=value, later ones win: study, model, group, vary labels
  std::vector<std::string> arguments;  ///< the analysis's own options (decay: --all --duration 1000)
  std::string where;                   ///< file:line of the group, for messages
};

struct Study {
  std::string name;
  std::filesystem::path file;
  std::filesystem::path output;  ///< directory of the cases' files and the table (relative to the study file)
  std::vector<Case> cases;
};

/// Reads and validates a study file; a problem with the study itself (an unknown key, a group naming
/// an unknown model, two cases of one name) is an InputError naming file, line and key. A model
/// file that does not exist, or an override its model does not have, fails only that case (batch.hpp).
Study load_study(const std::filesystem::path& path);

}  // namespace tdsim::batch
