#pragma once
// The grasp taxonomy (paper section 3.1, Table 2): for each object primitive, the grasp types to try, in order.
//
// The database is a YAML mapping from primitive name to a list of grasp type names:
//   box: [pinch, thumb_supported_pinch]
//   cylinder: [pinch, thumb_supported_pinch, spherical, palm_supported_pinch]
// The default (planner/taxonomy.yaml, compiled into the library) is paper Table 2.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "objects/grasp.hpp"
#include "objects/primitive.hpp"

namespace graspsim {

// Parses a comma-separated list ("pinch,spherical"); throws InputError(file, ...) naming an unknown type, an
// empty entry or a repeated one.
std::vector<GraspType> parse_grasp_types(std::string_view comma_separated, const std::string& file = "");

struct Taxonomy {
  // Grasp types per primitive kind, indexed by static_cast<int>(PrimitiveKind), in the order to try them.
  std::array<std::vector<GraspType>, 4> types;
  std::string source;  // file it was read from ("<default>" for the built-in table)

  const std::vector<GraspType>& grasp_types(PrimitiveKind kind) const { return types[static_cast<int>(kind)]; }
};

// The built-in database text (planner/taxonomy.yaml) and its parse: paper Table 2.
std::string_view default_taxonomy_yaml();
const Taxonomy& default_taxonomy();

// Parses taxonomy YAML. Throws InputError(file, what, line) on malformed YAML, an unknown primitive or grasp
// type, a repeated primitive or type, or a value that is not a list.
Taxonomy parse_taxonomy(std::string_view yaml_text, const std::string& file);
// Reads and parses a taxonomy file; a missing file is an InputError too.
Taxonomy load_taxonomy(const std::string& path);

}  // namespace graspsim
