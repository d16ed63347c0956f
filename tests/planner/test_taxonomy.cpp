#include "planner/taxonomy.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "objects/error.hpp"

namespace graspsim {
namespace {

using T = GraspType;

// Runs f, expects an InputError, returns it.
template <typename F>
InputError input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", "none");
}

TEST(Taxonomy, DefaultIsPaperTable2) {
  const Taxonomy& t = default_taxonomy();
  EXPECT_EQ(t.grasp_types(PrimitiveKind::box), (std::vector<T>{T::pinch, T::thumb_supported_pinch}));
  EXPECT_EQ(t.grasp_types(PrimitiveKind::sphere), (std::vector<T>{T::spherical, T::palm_supported_pinch}));
  EXPECT_EQ(t.grasp_types(PrimitiveKind::cylinder),
            (std::vector<T>{T::pinch, T::thumb_supported_pinch, T::spherical, T::palm_supported_pinch}));
  // Table 2, not the section 4.2 text (which says thumb-supported pinch and spherical).
  EXPECT_EQ(t.grasp_types(PrimitiveKind::cone), (std::vector<T>{T::spherical, T::palm_supported_pinch}));
}

TEST(Taxonomy, ShippedFileIsTheCompiledDefault) {
  std::ifstream in(std::string(GRASPSIM_SOURCE_DIR) + "/planner/taxonomy.yaml");
  ASSERT_TRUE(in);
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), std::string(default_taxonomy_yaml()));
  const Taxonomy loaded = load_taxonomy(std::string(GRASPSIM_SOURCE_DIR) + "/planner/taxonomy.yaml");
  EXPECT_EQ(loaded.types, default_taxonomy().types);
}

TEST(Taxonomy, GraspTypeNamesRoundTripAndAcceptHyphens) {
  for (GraspType type : kAllGraspTypes) EXPECT_EQ(grasp_type_from_string(to_string(type)), type);
  EXPECT_EQ(grasp_type_from_string("thumb-supported-pinch"), T::thumb_supported_pinch);
  EXPECT_EQ(grasp_type_from_string("palm-supported_pinch"), T::palm_supported_pinch);
  EXPECT_FALSE(grasp_type_from_string("power"));
  EXPECT_FALSE(grasp_type_from_string(""));
  EXPECT_FALSE(grasp_type_from_string("Pinch"));
}

TEST(Taxonomy, ParsesCommaSeparatedTypes) {
  EXPECT_EQ(parse_grasp_types("spherical, pinch"), (std::vector<T>{T::spherical, T::pinch}));
  EXPECT_EQ(parse_grasp_types("palm-supported-pinch"), (std::vector<T>{T::palm_supported_pinch}));
  EXPECT_NE(std::string(input_error([] { parse_grasp_types("pinch,grab"); }).what()).find("unknown grasp type 'grab'"),
            std::string::npos);
  EXPECT_NE(std::string(input_error([] { parse_grasp_types("pinch,,spherical"); }).what()).find("empty"),
            std::string::npos);
  EXPECT_NE(std::string(input_error([] { parse_grasp_types("pinch,pinch"); }).what()).find("twice"),
            std::string::npos);
}

TEST(Taxonomy, UserFileReplacesTheTable) {
  const Taxonomy t = parse_taxonomy("box: [spherical]\ncylinder: [palm-supported-pinch, pinch]\ncone:\n", "mine.yaml");
  EXPECT_EQ(t.source, "mine.yaml");
  EXPECT_EQ(t.grasp_types(PrimitiveKind::box), (std::vector<T>{T::spherical}));
  EXPECT_EQ(t.grasp_types(PrimitiveKind::cylinder), (std::vector<T>{T::palm_supported_pinch, T::pinch}));
  EXPECT_TRUE(t.grasp_types(PrimitiveKind::cone).empty());
  EXPECT_TRUE(t.grasp_types(PrimitiveKind::sphere).empty());  // left out: no grasp types
}

TEST(Taxonomy, UnknownGraspTypeNamesFileAndLine) {
  const InputError e = input_error([] { parse_taxonomy("box: [pinch]\nsphere:\n  - spherical\n  - grab\n", "t.yaml"); });
  EXPECT_EQ(e.file(), "t.yaml");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.detail().find("unknown grasp type 'grab'"), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).rfind("t.yaml:4: ", 0), 0u) << e.what();
}

TEST(Taxonomy, UnknownPrimitiveNamesFileAndLine) {
  const InputError e = input_error([] { parse_taxonomy("box: [pinch]\n\ntorus: [pinch]\n", "t.yaml"); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.detail().find("unknown primitive 'torus'"), std::string::npos) << e.what();
}

TEST(Taxonomy, MalformedYamlNamesLine) {
  const InputError e = input_error([] { parse_taxonomy("box: [pinch\nsphere: [spherical]\n", "bad.yaml"); });
  EXPECT_EQ(e.file(), "bad.yaml");
  EXPECT_GE(e.line(), 1);
  EXPECT_NE(e.detail().find("malformed YAML"), std::string::npos) << e.what();
  const InputError tab = input_error([] { parse_taxonomy("box: [pinch]\nsphere: : x\n", "bad.yaml"); });
  EXPECT_EQ(tab.line(), 2) << tab.what();
}

TEST(Taxonomy, RejectsWrongShapes) {
  EXPECT_NE(input_error([] { parse_taxonomy("", "e.yaml"); }).detail().find("empty"), std::string::npos);
  EXPECT_NE(input_error([] { parse_taxonomy("- pinch\n", "e.yaml"); }).detail().find("mapping"), std::string::npos);
  EXPECT_NE(input_error([] { parse_taxonomy("box: pinch\n", "e.yaml"); }).detail().find("list"), std::string::npos);
  const InputError twice = input_error([] { parse_taxonomy("box: [pinch]\nbox: [spherical]\n", "e.yaml"); });
  EXPECT_EQ(twice.line(), 2);
  EXPECT_NE(twice.detail().find("twice"), std::string::npos);
  EXPECT_NE(input_error([] { parse_taxonomy("box: [pinch, pinch]\n", "e.yaml"); }).detail().find("twice"),
            std::string::npos);
}

TEST(Taxonomy, MissingFileIsAnInputError) {
  const InputError e = input_error([] { load_taxonomy("/nonexistent/taxonomy.yaml"); });
  EXPECT_EQ(e.file(), "/nonexistent/taxonomy.yaml");
}

}  // namespace
}  // namespace graspsim
