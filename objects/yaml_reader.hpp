#pragma once
// Reading graspsim's YAML input files (objects, taxonomies, robot descriptions, scenarios) with errors that name
// the file, the line and the key, and say what would be right.
//
// Every getter takes the node and `what`, the name the message uses for it ("mass", "'palm.normal'",
// "primitive.type"), and throws InputError(file, "<what> must be ...", line of the node) on a bad value. Unknown
// keys are errors (allow_keys): a typo must not silently change an experiment. Lines are 1-based; 0 when
// yaml-cpp does not know one. Used from .cpp files only (it includes yaml-cpp, which no public header of the
// libraries does).
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <string_view>

namespace graspsim {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  // The file's document. A file that cannot be read: InputError "<not_found>"; a syntax error:
  // "malformed YAML: ..." with its line.
  YAML::Node load(std::string_view not_found = "file not found") const;
  // The document in `text` (errors still name file()).
  YAML::Node parse(std::string_view text) const;

  static int line_of(const YAML::Node& node);
  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const;

  // "<what> must be a mapping".
  void require_map(const YAML::Node& node, const std::string& what) const;
  // Every key of `map` is one of `keys`, else "unknown key 'K' in <where> (allowed: a b c)"; no key twice.
  void allow_keys(const YAML::Node& map, std::initializer_list<std::string_view> keys, const std::string& where) const;
  // map[key], else "<where> needs '<key>'" at the map.
  YAML::Node required(const YAML::Node& map, std::string_view key, const std::string& where) const;

  std::string text(const YAML::Node& node, const std::string& what) const;        // a scalar
  double number(const YAML::Node& node, const std::string& what) const;           // finite
  double positive(const YAML::Node& node, const std::string& what) const;         // > 0
  double non_negative(const YAML::Node& node, const std::string& what) const;     // >= 0
  long long integer(const YAML::Node& node, const std::string& what) const;       // a whole number
  bool boolean(const YAML::Node& node, const std::string& what) const;            // true / false
  template <int N>
  Eigen::Matrix<double, N, 1> vector(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence() || static_cast<int>(node.size()) != N)
      fail(node, what + " must be a list of " + std::to_string(N) + " numbers");
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = number(node[i], what + "[" + std::to_string(i) + "]");
    return v;
  }
  Eigen::Vector3d unit(const YAML::Node& node, const std::string& what) const;    // non-zero, normalised
  // A path relative to the file's folder (absolute paths as they are), lexically normalised.
  std::string path(const YAML::Node& node, const std::string& what) const;

 private:
  std::string file_;
};

}  // namespace graspsim
