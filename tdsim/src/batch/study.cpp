// load_study (batch/study.hpp): the study file's models, sets and groups into the list of cases.
#include "tdsim/batch/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "meshes/config.hpp"

namespace tdsim::batch {

using meshes::ConfigNode;

const char* analysis_name(Analysis a) {
  switch (a) {
    case Analysis::Run:
      return "run";
    case Analysis::Static:
      return "static";
    case Analysis::Decay:
      return "decay";
    case Analysis::Eig:
      return "eig";
  }
  return "?";
}

namespace {

struct Model {
  std::filesystem::path file;
  std::vector<std::string> overrides;
};

/// A map of dotted keys to YAML values as --set assignments.
std::vector<std::string> assignments(const ConfigNode& map) {
  if (!map.is_map()) map.fail("expected a map of model keys to values (the --set keys: simulation.duration: 600)");
  std::vector<std::string> out;
  for (const auto& key : map.keys()) out.push_back(key + "=" + map.child(key).as_flow_yaml());
  return out;
}

Analysis parse_analysis(const ConfigNode& group) {
  const auto name = group.string_or("analysis", "run");
  if (name == "run") return Analysis::Run;
  if (name == "static") return Analysis::Static;
  if (name == "decay") return Analysis::Decay;
  if (name == "eig") return Analysis::Eig;
  group.child("analysis").fail(fmt::format("unknown analysis '{}' (expected run, static, decay or eig)", name));
}

/// The analysis's own command-line options from the group's `static:` or `decay:` map.
std::vector<std::string> analysis_arguments(const ConfigNode& group, Analysis analysis) {
  std::vector<std::string> args;
  for (const char* key : {"static", "decay", "eig"}) {
    if (group.has(key) && std::string(analysis_name(analysis)) != key)
      group.child(key).fail(
          fmt::format("options of the analysis '{}', but the group's analysis is '{}'", key, analysis_name(analysis)));
  }
  if (analysis == Analysis::Decay) {
    args.push_back("--all");
    if (const auto d = group.optional_child("decay")) {
      d->allow_only({"duration", "offset"});
      if (d->has("duration")) args.insert(args.end(), {"--duration", fmt::format("{}", d->positive("duration"))});
      if (d->has("offset")) args.insert(args.end(), {"--offset", fmt::format("{}", d->positive("offset"))});
    }
  }
  for (const auto& [key, kind] : {std::pair("static", Analysis::Static), std::pair("eig", Analysis::Eig)}) {
    if (analysis != kind) continue;
    if (const auto s = group.optional_child(key)) {
      s->allow_only({"wind"});
      if (s->has("wind")) args.insert(args.end(), {"--wind", fmt::format("{}", s->positive("wind"))});
    }
  }
  return args;
}

/// A case name becomes file names: letters, digits, '-', '_', '.'.
void check_label(const ConfigNode& at, const std::string& label) {
  const bool fine = !label.empty() && std::all_of(label.begin(), label.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
  if (!fine) at.fail(fmt::format("'{}' names case files: use letters, digits, '-', '_' and '.'", label));
}

}  // namespace

Study load_study(const std::filesystem::path& path) {
  const auto root = ConfigNode::load_file(path);
  root.allow_only({"name", "output", "set", "models", "groups"});
  Study study;
  study.file = path;
  study.name = root.string_or("name", path.stem().string());
  study.output = std::filesystem::absolute(root.path("output"));
  std::vector<std::string> common;
  if (const auto s = root.optional_child("set")) common = assignments(*s);
  std::map<std::string, Model> models;
  const auto model_map = root.child("models");
  if (!model_map.is_map() || model_map.keys().empty())
    model_map.fail("expected a map of model names to model files (pitching: fowt-pitching.yaml)");
  for (const auto& name : model_map.keys()) {
    const auto m = model_map.child(name);
    check_label(m, name);
    Model model;
    if (m.is_scalar()) {
      model.file = model_map.path(name);
    } else {
      m.allow_only({"file", "set"});
      model.file = m.path("file");
      if (const auto s = m.optional_child("set")) model.overrides = assignments(*s);
    }
    models[name] = model;
  }
  const auto groups = root.child("groups");
  if (!groups.is_sequence() || groups.size() == 0) groups.fail("expected a list of groups of cases");
  std::set<std::string> names;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto group = groups.element(g);
    group.allow_only({"name", "analysis", "models", "set", "vary", "static", "decay", "eig"});
    const auto group_name = group.string("name");
    check_label(group.child("name"), group_name);
    const Analysis analysis = parse_analysis(group);
    const auto arguments = analysis_arguments(group, analysis);
    std::vector<std::string> group_set;
    if (const auto s = group.optional_child("set")) group_set = assignments(*s);
    // The vary axes' labels and their assignments, crossed in the file's order (the first slowest).
    std::vector<std::vector<std::pair<std::string, std::vector<std::string>>>> axes;
    if (const auto vary = group.optional_child("vary")) {
      if (!vary->is_map()) vary->fail("expected a map of axes, each a map of labels to --set maps");
      for (const auto& axis : vary->keys()) {
        const auto labels = vary->child(axis);
        if (!labels.is_map() || labels.keys().empty())
          labels.fail("expected a map of labels to --set maps (lc1: {wind.heading_deg: 0})");
        axes.emplace_back();
        for (const auto& label : labels.keys()) {
          check_label(labels.child(label), label);
          axes.back().emplace_back(label, assignments(labels.child(label)));
        }
      }
    }
    const auto model_list = group.child("models");
    if (!model_list.is_sequence() || model_list.size() == 0) model_list.fail("expected a list of model names");
    for (std::size_t k = 0; k < model_list.size(); ++k) {
      const auto model_name = model_list.element(k).as_string();
      const auto found = models.find(model_name);
      if (found == models.end()) {
        std::vector<std::string> known;
        for (const auto& [n, m] : models) known.push_back(n);
        model_list.element(k).fail(
            fmt::format("unknown model '{}' (the study's models: {})", model_name, fmt::join(known, ", ")));
      }
      // Odometer over the axes.
      std::vector<std::size_t> at(axes.size(), 0);
      while (true) {
        Case c;
        c.group = group_name;
        c.model_name = model_name;
        c.analysis = analysis;
        c.model = found->second.file;
        c.arguments = arguments;
        c.where = group.where();
        c.name = group_name + "-" + model_name;
        c.overrides = common;
        c.overrides.insert(c.overrides.end(), found->second.overrides.begin(), found->second.overrides.end());
        c.overrides.insert(c.overrides.end(), group_set.begin(), group_set.end());
        for (std::size_t a = 0; a < axes.size(); ++a) {
          const auto& [label, set] = axes[a][at[a]];
          c.name += "-" + label;
          c.overrides.insert(c.overrides.end(), set.begin(), set.end());
        }
        if (!names.insert(c.name).second)
          group.fail(fmt::format("a second case named '{}' (group, model and labels must differ)", c.name));
        study.cases.push_back(std::move(c));
        std::size_t a = axes.size();
        while (a > 0 && ++at[a - 1] == axes[a - 1].size()) at[--a] = 0;
        if (a == 0) break;
      }
    }
  }
  return study;
}

}  // namespace tdsim::batch
