// The shared YAML reader: every bad value names the file, the line of the node and what would be right.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>

#include "objects/error.hpp"
#include "objects/yaml_reader.hpp"

namespace graspsim {
namespace {

InputError error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", "");
}

const char* const kDoc =
    "name: cup\n"          // 1
    "mass: -2\n"           // 2
    "radius: .nan\n"       // 3
    "count: 2.5\n"         // 4
    "flag: maybe\n"        // 5
    "normal: [0, 0, 0]\n"  // 6
    "size: [1, 2]\n"       // 7
    "nested: {a: 1, typo: 2}\n"
    "mesh: sub/../cup.stl\n";

TEST(YamlReader, GettersReturnGoodValues) {
  const YamlReader y("dir/cup.yaml");
  const YAML::Node doc = y.parse("a: 1.5\nb: 3\nc: true\nd: [0, 0, 2]\ne: text\nf: ../x.stl\n");
  EXPECT_EQ(y.number(doc["a"], "a"), 1.5);
  EXPECT_EQ(y.positive(doc["a"], "a"), 1.5);
  EXPECT_EQ(y.integer(doc["b"], "b"), 3);
  EXPECT_TRUE(y.boolean(doc["c"], "c"));
  EXPECT_TRUE(y.unit(doc["d"], "d").isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_EQ(y.text(doc["e"], "e"), "text");
  EXPECT_EQ(y.path(doc["f"], "f"), "x.stl");
}

TEST(YamlReader, BadValuesNameTheFileTheLineAndTheKey) {
  const YamlReader y("cup.yaml");
  const YAML::Node doc = y.parse(kDoc);
  struct Case {
    std::function<void()> read;
    const char* message;
    int line;
  };
  const Case cases[] = {
      {[&] { y.positive(doc["mass"], "mass"); }, "mass must be positive, got -2", 2},
      {[&] { y.number(doc["radius"], "radius"); }, "radius must be a finite number", 3},
      {[&] { y.integer(doc["count"], "count"); }, "count must be a whole number, got '2.5'", 4},
      {[&] { y.boolean(doc["flag"], "flag"); }, "flag must be true or false", 5},
      {[&] { y.unit(doc["normal"], "normal"); }, "normal must be a non-zero vector", 6},
      {[&] { y.vector<3>(doc["size"], "size"); }, "size must be a list of 3 numbers", 7},
      {[&] { y.allow_keys(doc["nested"], {"a"}, "nested"); }, "unknown key 'typo' in nested (allowed: a)", 8},
      {[&] { y.required(doc, "height", "the cup"); }, "the cup needs 'height'", 1},
      {[&] { y.require_map(doc["mass"], "mass"); }, "mass must be a mapping", 2},
  };
  for (const Case& c : cases) {
    const InputError e = error_of(c.read);
    EXPECT_EQ(e.file(), "cup.yaml");
    EXPECT_NE(e.detail().find(c.message), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), c.line) << e.what();
  }
}

TEST(YamlReader, UnreadableAndMalformedFilesAreInputErrors) {
  const auto dir = std::filesystem::temp_directory_path() / "graspsim_test_yaml_reader";
  std::filesystem::create_directories(dir);
  const std::string bad = (dir / "bad.yaml").string();
  std::ofstream(bad) << "a: [1, 2\nb: 3\n";
  const InputError syntax = error_of([&] { YamlReader(bad).load(); });
  EXPECT_EQ(syntax.file(), bad);
  EXPECT_NE(syntax.detail().find("malformed YAML"), std::string::npos) << syntax.what();
  const InputError missing = error_of([&] { YamlReader((dir / "absent.yaml").string()).load("no such scenario"); });
  EXPECT_EQ(missing.detail(), "no such scenario");
  const InputError folder = error_of([&] { YamlReader(dir.string()).load(); });
  EXPECT_EQ(folder.file(), dir.string());
}

}  // namespace
}  // namespace graspsim
