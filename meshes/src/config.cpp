#include "meshes/config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include "meshes/error.hpp"

namespace meshes {

namespace {

std::string describe(const YAML::Node& node) {
  if (node.IsScalar()) return fmt::format("'{}'", node.Scalar());
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

std::string join_key(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::shared_ptr<const Source> source, std::string key_path)
    : node_(std::move(node)), source_(std::move(source)), key_path_(std::move(key_path)) {}

ConfigNode ConfigNode::load_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw IoError(fmt::format("cannot open '{}'", path.string()));
  std::stringstream text;
  text << in.rdbuf();
  try {
    auto source = std::make_shared<const Source>(Source{path, {}});
    ConfigNode root(YAML::Load(text.str()), source, "");
    if (!root.is_map()) root.fail("expected a YAML map at the top of the file");
    return root;
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}: invalid YAML: {}", path.string(), e.mark.line + 1, e.msg));
  }
}

std::string ConfigNode::as_flow_yaml() const {
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out.SetDoublePrecision(17);
  out << node_;
  return out.c_str();
}

ConfigNode ConfigNode::load_file_with_overrides(const std::filesystem::path& path,
                                                const std::vector<std::string>& overrides) {
  ConfigNode loaded = load_file(path);
  Source source{path, {}};
  for (const auto& assignment : overrides) {
    const auto equals = assignment.find('=');
    if (equals != std::string::npos) source.overrides.push_back({assignment.substr(0, equals), assignment});
  }
  ConfigNode root(loaded.node_, std::make_shared<const Source>(std::move(source)), "");
  std::vector<std::pair<std::string, YAML::Node>> assignments;  // dotted key, value
  for (const auto& assignment : overrides) {
    const auto equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw InputError(fmt::format("--set expects key=value (e.g. reference_length=2), got '{}'", assignment));
    }
    try {
      assignments.emplace_back(assignment.substr(0, equals), YAML::Load(assignment.substr(equals + 1)));
    } catch (const YAML::Exception& e) {
      throw InputError(fmt::format("--set {}: invalid YAML value: {}", assignment, e.msg));
    }
  }
  // The keys given by --set inside the map at `prefix` (a dotted key ending in '.').
  const auto set_inside = [&](const std::string& prefix) {
    std::vector<std::string> keys;
    for (const auto& [key, value] : assignments) {
      if (key.size() > prefix.size() && key.compare(0, prefix.size(), prefix) == 0) {
        keys.push_back(key.substr(prefix.size(), key.find('.', prefix.size()) - prefix.size()));
      }
    }
    return keys;
  };
  for (std::size_t i = 0; i < assignments.size(); ++i) {
    const auto& [key, value] = assignments[i];
    // Walk (and create) the nested maps of the dotted key.
    YAML::Node map = root.node_;
    std::string walked;
    std::size_t start = 0;
    while (true) {
      const auto dot = key.find('.', start);
      const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (map.IsScalar() || map.IsSequence()) {
        const ConfigNode at(map, root.source_, walked);
        throw InputError(fmt::format("--set {}: {} is {}, not a map, so it has no key '{}'{}", overrides[i], at.where(),
                                     describe(map), part,
                                     map.IsScalar() ? fmt::format("; --set changes the keys of {}, not those of "
                                                                  "the files it names",
                                                                  path.filename().string())
                                                    : ""));
      }
      if (dot == std::string::npos) {
        // A new `type` makes the map another kind: its other keys belong to the old one.
        const YAML::Node old_type = std::as_const(map)["type"];
        const bool retyped = part == "type" && old_type &&
                             !(old_type.IsScalar() && value.IsScalar() && old_type.Scalar() == value.Scalar());
        if (retyped) {
          const auto kept = set_inside(walked.empty() ? "" : walked + ".");
          std::vector<std::string> dropped;
          for (const auto& entry : map) {
            if (!entry.first.IsScalar()) continue;  // not a name: no key --set could keep
            const auto name = entry.first.Scalar();
            if (std::find(kept.begin(), kept.end(), name) == kept.end()) dropped.push_back(name);
          }
          for (const auto& name : dropped) map.remove(name);
        }
        map[part] = value;
        break;
      }
      map.reset(map[part]);
      walked = join_key(walked, part);
      start = dot + 1;
    }
  }
  return root;
}

ConfigNode ConfigNode::load_string(const std::string& text, const std::string& origin) {
  try {
    return ConfigNode(YAML::Load(text), std::make_shared<const Source>(Source{origin, {}}), "");
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}: invalid YAML: {}", origin, e.msg));
  }
}

std::string ConfigNode::where() const {
  const auto& overrides = source_->overrides;
  for (auto o = overrides.rbegin(); o != overrides.rend(); ++o) {  // the last one given wins
    const std::string& key = o->key;
    const bool inside = key_path_.size() > key.size() && key_path_.compare(0, key.size(), key) == 0 &&
                        (key_path_[key.size()] == '.' || key_path_[key.size()] == '[');
    if (key_path_ == key || inside)
      return fmt::format("{}, --set {}: {}", source_->file.string(), o->assignment, key_path_);
  }
  const auto mark = node_.Mark();
  std::string location = source_->file.string();
  if (mark.line >= 0) location += fmt::format(":{}", mark.line + 1);
  return key_path_.empty() ? location : fmt::format("{}: {}", location, key_path_);
}

void ConfigNode::fail(const std::string& what) const { throw InputError(fmt::format("{}: {}", where(), what)); }

std::string ConfigNode::key_name(const YAML::Node& key) const {
  if (!key.IsScalar())
    ConfigNode(key, source_, key_path_).fail(fmt::format("a key must be a name, got {}", describe(key)));
  return key.Scalar();
}

void ConfigNode::allow_only(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail(fmt::format("expected a map, got {}", describe(node_)));
  for (const auto& entry : node_) {
    const auto key = key_name(entry.first);
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
      ConfigNode at(entry.first, source_, key_path_);
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      at.fail(fmt::format("unknown key '{}' (expected one of: {})", key, list));
    }
  }
}

bool ConfigNode::has(const std::string& key) const { return node_.IsMap() && node_[key]; }

std::vector<std::string> ConfigNode::keys() const {
  if (!node_.IsMap()) fail(fmt::format("expected a map, got {}", describe(node_)));
  std::vector<std::string> keys;
  for (const auto& entry : node_) keys.push_back(key_name(entry.first));
  return keys;
}

ConfigNode ConfigNode::child(const std::string& key) const {
  if (!node_.IsMap()) fail(fmt::format("expected a map, got {}", describe(node_)));
  const YAML::Node value = node_[key];
  if (!value) fail(fmt::format("missing key '{}'", key));
  return ConfigNode(value, source_, join_key(key_path_, key));
}

std::optional<ConfigNode> ConfigNode::optional_child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

std::size_t ConfigNode::size() const {
  if (!node_.IsSequence()) fail(fmt::format("expected a list, got {}", describe(node_)));
  return node_.size();
}

ConfigNode ConfigNode::element(std::size_t index) const {
  if (index >= size()) fail(fmt::format("has no element {}", index));
  return ConfigNode(node_[index], source_, fmt::format("{}[{}]", key_path_, index));
}

double ConfigNode::as_number() const {
  if (!node_.IsScalar()) fail(fmt::format("expected a number, got {}", describe(node_)));
  std::string text = node_.Scalar();
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  if (text == "inf" || text == ".inf" || text == "infinity" || text == "+inf") {
    return std::numeric_limits<double>::infinity();
  }
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used != text.size() || std::isnan(value)) throw std::invalid_argument(text);
    return value;
  } catch (const std::exception&) {
    fail(fmt::format("expected a number, got '{}'", node_.Scalar()));
  }
}

std::string ConfigNode::as_string() const {
  if (!node_.IsScalar()) fail(fmt::format("expected a text value, got {}", describe(node_)));
  return node_.Scalar();
}

std::vector<double> ConfigNode::as_numbers() const {
  std::vector<double> numbers;
  for (std::size_t i = 0; i < size(); ++i) numbers.push_back(element(i).as_number());
  return numbers;
}

Eigen::Vector3d ConfigNode::as_vector3() const {
  if (!node_.IsSequence() || node_.size() != 3) {
    fail(fmt::format("expected a list of 3 numbers [x, y, z], got {}", describe(node_)));
  }
  const auto n = as_numbers();
  return {n[0], n[1], n[2]};
}

double ConfigNode::number_or(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double ConfigNode::positive(const std::string& key) const {
  const auto node = child(key);
  const double value = node.as_number();
  if (!(value > 0.0) || !std::isfinite(value)) {
    node.fail(fmt::format("expected a positive number, got {}", value));
  }
  return value;
}

std::string ConfigNode::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

bool ConfigNode::boolean_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const auto node = child(key);
  const auto text = node.as_string();
  if (text == "true") return true;
  if (text == "false") return false;
  node.fail(fmt::format("expected true or false, got '{}'", text));
}

Eigen::Vector3d ConfigNode::vector3_or(const std::string& key, const Eigen::Vector3d& fallback) const {
  return has(key) ? vector3(key) : fallback;
}

std::filesystem::path ConfigNode::path(const std::string& key) const {
  const std::filesystem::path given = string(key);
  if (given.is_absolute()) return given;
  return (source_->file.parent_path() / given).lexically_normal();
}

}  // namespace meshes
