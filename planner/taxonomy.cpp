#include "planner/taxonomy.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "objects/error.hpp"
#include "objects/yaml_reader.hpp"

namespace graspsim {

// Defined in the generated taxonomy_default.cpp (planner/taxonomy.yaml embedded at configure time).
extern const char* const kDefaultTaxonomyYaml;

namespace {

int line_of(const YAML::Node& node) { return YamlReader::line_of(node); }

}  // namespace

std::vector<GraspType> parse_grasp_types(std::string_view comma_separated, const std::string& file) {
  std::vector<GraspType> types;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = std::min(comma_separated.find(',', begin), comma_separated.size());
    std::string_view item = comma_separated.substr(begin, end - begin);
    while (!item.empty() && std::isspace(static_cast<unsigned char>(item.front()))) item.remove_prefix(1);
    while (!item.empty() && std::isspace(static_cast<unsigned char>(item.back()))) item.remove_suffix(1);
    if (item.empty()) throw InputError(file, "empty grasp type in list '" + std::string(comma_separated) + "'");
    const auto type = grasp_type_from_string(item);
    if (!type)
      throw InputError(file, "unknown grasp type '" + std::string(item) + "' (expected " + known_grasp_types() + ")");
    if (std::find(types.begin(), types.end(), *type) != types.end())
      throw InputError(file, "grasp type '" + std::string(item) + "' listed twice");
    types.push_back(*type);
    if (end == comma_separated.size()) break;
    begin = end + 1;
  }
  return types;
}

std::string_view default_taxonomy_yaml() { return kDefaultTaxonomyYaml; }

const Taxonomy& default_taxonomy() {
  static const Taxonomy taxonomy = [] {
    Taxonomy t = parse_taxonomy(default_taxonomy_yaml(), "<default taxonomy>");
    t.source = "<default>";
    return t;
  }();
  return taxonomy;
}

Taxonomy parse_taxonomy(std::string_view yaml_text, const std::string& file) {
  const YamlReader reader(file);
  const YAML::Node root = reader.parse(yaml_text);
  if (!root.IsDefined() || root.IsNull()) throw InputError(file, "taxonomy is empty (expected a mapping such as "
                                                                 "'box: [pinch, thumb_supported_pinch]')");
  if (!root.IsMap())
    throw InputError(file, "taxonomy must be a mapping from primitive to a list of grasp types", line_of(root));

  Taxonomy taxonomy;
  taxonomy.source = file;
  std::array<bool, 4> seen{};
  for (const auto& entry : root) {
    const YAML::Node& key = entry.first;
    const YAML::Node& value = entry.second;
    if (!key.IsScalar()) throw InputError(file, "taxonomy keys must be primitive names", line_of(key));
    const auto kind = primitive_kind_from_string(key.Scalar());
    if (!kind)
      throw InputError(file, "unknown primitive '" + key.Scalar() + "' (expected box, sphere, cylinder or cone)",
                       line_of(key));
    const int index = static_cast<int>(*kind);
    if (seen[index]) throw InputError(file, "primitive '" + key.Scalar() + "' listed twice", line_of(key));
    seen[index] = true;
    if (value.IsNull()) continue;  // "cone:" with nothing: no grasp types
    if (!value.IsSequence())
      throw InputError(file, "grasp types of '" + key.Scalar() + "' must be a list such as [pinch, spherical]",
                       line_of(value.IsDefined() ? value : key));
    for (const YAML::Node& item : value) {
      if (!item.IsScalar())
        throw InputError(file, "grasp types of '" + key.Scalar() + "' must be names", line_of(item));
      const auto type = grasp_type_from_string(item.Scalar());
      if (!type)
        throw InputError(file, "unknown grasp type '" + item.Scalar() + "' for " + key.Scalar() + " (expected " +
                                   known_grasp_types() + ")",
                         line_of(item));
      auto& list = taxonomy.types[index];
      if (std::find(list.begin(), list.end(), *type) != list.end())
        throw InputError(file, "grasp type '" + item.Scalar() + "' listed twice for " + key.Scalar(), line_of(item));
      list.push_back(*type);
    }
  }
  return taxonomy;
}

Taxonomy load_taxonomy(const std::string& path) {
  reject_folder(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read taxonomy file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "cannot read taxonomy file");
  return parse_taxonomy(text.str(), path);
}

}  // namespace graspsim
