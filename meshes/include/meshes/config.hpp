// Typed, validated access to the YAML input files of every tool: unknown keys are errors, every
// error names the file, the line and the key path, paths are relative to the file that names them.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace meshes {

/// One node of a YAML input file, with where it came from.
class ConfigNode {
 public:
  /// Parses `path`; a missing file or a YAML syntax error is an IoError / InputError.
  static ConfigNode load_file(const std::filesystem::path& path);
  /// Parses `path` and then applies `key.path=value` overrides (values are YAML) before validation.
  /// An override that changes a map's `type` drops the map's other keys but those given by overrides;
  /// a key path through a scalar or a list is an InputError.
  static ConfigNode load_file_with_overrides(const std::filesystem::path& path,
                                             const std::vector<std::string>& overrides);
  /// Parses YAML text (for `--set key=value` overrides and tests); `origin` names it in errors.
  static ConfigNode load_string(const std::string& text, const std::string& origin);

  const std::string& key_path() const { return key_path_; }
  const std::filesystem::path& file() const { return source_->file; }
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }

  /// Fails unless every key of this map is in `allowed`.
  void allow_only(std::initializer_list<const char*> allowed) const;
  bool has(const std::string& key) const;
  /// The keys of this map, in file order (for maps keyed by user names, e.g. DOF names).
  std::vector<std::string> keys() const;
  /// The child `key`, which must exist.
  ConfigNode child(const std::string& key) const;
  std::optional<ConfigNode> optional_child(const std::string& key) const;
  std::size_t size() const;
  ConfigNode element(std::size_t index) const;

  double as_number() const;
  std::string as_string() const;
  Eigen::Vector3d as_vector3() const;
  std::vector<double> as_numbers() const;

  double number(const std::string& key) const { return child(key).as_number(); }
  double number_or(const std::string& key, double fallback) const;
  /// A required number > 0.
  double positive(const std::string& key) const;
  std::string string(const std::string& key) const { return child(key).as_string(); }
  std::string string_or(const std::string& key, const std::string& fallback) const;
  /// `true` or `false`.
  bool boolean_or(const std::string& key, bool fallback) const;
  Eigen::Vector3d vector3(const std::string& key) const { return child(key).as_vector3(); }
  Eigen::Vector3d vector3_or(const std::string& key, const Eigen::Vector3d& fallback) const;
  /// This node as one line of flow-style YAML (a `--set key=value` value).
  std::string as_flow_yaml() const;
  /// A path given relative to the directory of this file.
  std::filesystem::path path(const std::string& key) const;

  /// "file:line: key.path" — the prefix of every message about this node; for a node a `--set`
  /// override gave (its key or one inside it), "file, --set key=value: key.path" instead.
  std::string where() const;
  [[noreturn]] void fail(const std::string& what) const;

 private:
  struct Override {
    std::string key;         ///< dotted, as given
    std::string assignment;  ///< key=value, as given
  };
  struct Source {
    std::filesystem::path file;
    std::vector<Override> overrides;  ///< in the order applied
  };
  /// A map key's text; InputError unless it is a scalar.
  std::string key_name(const YAML::Node& key) const;
  ConfigNode(YAML::Node node, std::shared_ptr<const Source> source, std::string key_path);

  YAML::Node node_;
  std::shared_ptr<const Source> source_;
  std::string key_path_;
};

}  // namespace meshes
