#include "objects/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "objects/error.hpp"

namespace graspsim {

YAML::Node YamlReader::load(std::string_view not_found) const {
  reject_folder(file_);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file_, ec)) throw InputError(file_, std::string(not_found));
  try {
    return YAML::LoadFile(file_);
  } catch (const YAML::ParserException& e) {
    throw InputError(file_, "malformed YAML: " + e.msg, e.mark.line >= 0 ? e.mark.line + 1 : 0);
  } catch (const YAML::Exception& e) {
    throw InputError(file_, std::string("cannot read: ") + e.what());
  }
}

YAML::Node YamlReader::parse(std::string_view text) const {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::ParserException& e) {
    throw InputError(file_, "malformed YAML: " + e.msg, e.mark.line >= 0 ? e.mark.line + 1 : 0);
  }
}

int YamlReader::line_of(const YAML::Node& node) {
  return node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
}

void YamlReader::fail(const YAML::Node& at, const std::string& what) const { throw InputError(file_, what, line_of(at)); }

void YamlReader::require_map(const YAML::Node& node, const std::string& what) const {
  if (!node.IsMap()) fail(node, what + " must be a mapping");
}

void YamlReader::allow_keys(const YAML::Node& map, std::initializer_list<std::string_view> keys,
                            const std::string& where) const {
  require_map(map, where);
  std::vector<std::string> seen;
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    // yaml-cpp keeps both entries of a repeated key and lookups see the first: the second would be ignored.
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      fail(entry.first, "key '" + key + "' appears twice in " + where);
    seen.push_back(key);
    bool known = false;
    for (std::string_view k : keys) known = known || key == k;
    if (known) continue;
    std::string message = "unknown key '" + key + "' in " + where + " (allowed:";
    for (std::string_view k : keys) message.append(" ").append(k);
    fail(entry.first, message + ")");
  }
}

YAML::Node YamlReader::required(const YAML::Node& map, std::string_view key, const std::string& where) const {
  const YAML::Node node = map[std::string(key)];
  if (!node) fail(map, where + " needs '" + std::string(key) + "'");
  return node;
}

std::string YamlReader::text(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a string");
  return node.Scalar();
}

double YamlReader::number(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a number");
  double value;
  if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value))
    fail(node, what + " must be a finite number, got '" + node.Scalar() + "'");
  return value;
}

double YamlReader::positive(const YAML::Node& node, const std::string& what) const {
  const double value = number(node, what);
  if (!(value > 0)) fail(node, what + " must be positive, got " + node.Scalar());
  return value;
}

double YamlReader::non_negative(const YAML::Node& node, const std::string& what) const {
  const double value = number(node, what);
  if (!(value >= 0)) fail(node, what + " must not be negative, got " + node.Scalar());
  return value;
}

long long YamlReader::integer(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a whole number");
  long long value;
  if (!YAML::convert<long long>::decode(node, value))
    fail(node, what + " must be a whole number, got '" + node.Scalar() + "'");
  return value;
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be true or false");
  bool value;
  if (!YAML::convert<bool>::decode(node, value)) fail(node, what + " must be true or false, got '" + node.Scalar() + "'");
  return value;
}

Eigen::Vector3d YamlReader::unit(const YAML::Node& node, const std::string& what) const {
  const Eigen::Vector3d v = vector<3>(node, what);
  if (!(v.norm() > 1e-9)) fail(node, what + " must be a non-zero vector");
  return v.normalized();
}

std::string YamlReader::path(const YAML::Node& node, const std::string& what) const {
  std::filesystem::path p(text(node, what));
  if (p.is_relative()) p = std::filesystem::path(file_).parent_path() / p;
  return p.lexically_normal().string();
}

}  // namespace graspsim
