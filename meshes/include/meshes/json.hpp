// A minimal JSON writer for the machine-readable summaries the CLIs print with --json.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace meshes {

/// Builds a JSON document by appending; `key()` inside objects, values anywhere.
class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(const std::string& name);
  JsonWriter& value(double number);
  JsonWriter& value(int number);
  JsonWriter& value(bool flag);
  JsonWriter& value(const std::string& text);
  JsonWriter& value(const char* text) { return value(std::string(text)); }
  JsonWriter& value(const Eigen::Vector3d& vector);
  JsonWriter& value(const std::vector<double>& numbers);
  template <typename T>
  JsonWriter& field(const std::string& name, const T& v) {
    key(name);
    return value(v);
  }
  const std::string& str() const { return text_; }

 private:
  void separate();
  std::string text_;
  std::vector<bool> first_in_scope_;
  bool after_key_ = false;
};

}  // namespace meshes
