// graspsim render end to end: a shipped object's pictures, scenes and index page; bad input is status 2 before any
// work, with nothing already in the folder lost.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/command.hpp"

namespace {

using graspsim::test::read_file;

const std::string kBox = std::string(GRASPSIM_SOURCE_DIR) + "/objects/examples/box.yaml";

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("graspsim_cli_render_" + std::to_string(::getpid())) / name;
}

graspsim::test::CommandResult render(const std::string& args) {
  return graspsim::test::run_graspsim("render " + args, scratch("streams"));
}

// PNG files start with their 8-byte signature and hold the size in the IHDR chunk.
std::pair<int, int> png_size(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return {0, 0};
  auto be32 = [&](std::size_t at) {
    return (int(static_cast<unsigned char>(bytes[at])) << 24) | (int(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (int(static_cast<unsigned char>(bytes[at + 2])) << 8) | int(static_cast<unsigned char>(bytes[at + 3]));
  };
  return {be32(16), be32(20)};
}

TEST(CliRender, ShippedBoxGivesPicturesScenesAndAnIndexListingThem) {
  const auto dir = scratch("box");
  std::filesystem::remove_all(dir);
  const auto r = render(kBox + " --grasps 2 --width 320 --height 240 --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  ASSERT_EQ(out["grasps"].size(), 2u);
  EXPECT_EQ(out["index"], "index.html");
  const std::string index = read_file(dir / "index.html");
  EXPECT_EQ(index.rfind("<!DOCTYPE html>", 0), 0u);
  for (const auto& g : out["grasps"]) {
    for (const char* key : {"plan_image", "hand_image"}) {
      const std::string name = g[key];
      EXPECT_EQ(png_size(dir / name), (std::pair{320, 240})) << name;
      EXPECT_NE(index.find("src=\"" + name + "\""), std::string::npos) << name;
    }
    const std::string scene = g["scene"];
    EXPECT_EQ(read_file(dir / scene).compare(0, 4, "glTF"), 0) << scene;
    EXPECT_NE(index.find("href=\"" + scene + "\""), std::string::npos);
    EXPECT_EQ(g["type"], "pinch");  // a box's first type in the taxonomy
  }
  // Same input, same pictures.
  const auto again = scratch("box_again");
  std::filesystem::remove_all(again);
  ASSERT_EQ(render(kBox + " --grasps 2 --width 320 --height 240 --out " + again.string()).status, 0);
  EXPECT_EQ(read_file(dir / "grasp_1_hand.png"), read_file(again / "grasp_1_hand.png"));
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(again);
}

TEST(CliRender, ImpossibleResolutionIsStatus2BeforeAnyWork) {
  const auto dir = scratch("never_made");
  std::filesystem::remove_all(dir);
  for (const std::string size : {"--width 0", "--height -3", "--width 9000"}) {
    const auto r = render(kBox + " " + size + " --out " + dir.string());
    EXPECT_EQ(r.status, 2) << size;
    EXPECT_NE(r.err.find("graspsim: error: --width/--height"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("1 to 8192 pixels"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(CliRender, UnwritableOutputFolderIsStatus2AndKeepsWhatIsThere) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  const auto dir = scratch("read_only");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "grasp_1_plan.png") << "earlier";
  ::chmod(dir.c_str(), 0555);
  const auto r = render(kBox + " --out " + dir.string());
  ::chmod(dir.c_str(), 0755);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(dir / "grasp_1_plan.png"), "earlier");
  std::filesystem::remove_all(dir);
}

TEST(CliRender, FileWhereTheFolderShouldBeIsStatus2AndLeftAlone) {
  const auto file = scratch("a_file");
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << "x";
  for (const auto& out : {file, file / "below"}) {
    const auto r = render(kBox + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << out;
    EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  }
  EXPECT_EQ(read_file(file), "x");
}

TEST(CliRender, MissingObjectIsStatus2NamingTheFile) {
  const auto r = render("no_such_object.yaml --out " + scratch("missing").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no_such_object.yaml"), std::string::npos) << r.err;
}

}  // namespace

namespace {

std::string without_wall_times(const std::string& text) {
  std::string out;
  std::size_t at = 0;
  for (std::size_t hit; (hit = text.find("\"wall_time_s\":", at)) != std::string::npos;) {
    out.append(text, at, hit - at);
    at = text.find_first_of(",}", hit);
  }
  return out.append(text, at, std::string::npos);
}

TEST(CliValidateSnapshots, KeyFramesAreDrawnAndTheResultsDoNotChange) {
  const std::string scenario = std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/regression/box_floating.yaml";
  const auto with = scratch("snapshots"), without = scratch("no_snapshots");
  std::filesystem::remove_all(with);
  std::filesystem::remove_all(without);
  auto validate = [](const std::string& args) { return graspsim::test::run_graspsim("validate " + args, scratch("streams")); };
  ASSERT_EQ(validate(scenario + " --jobs 2 --snapshots --out " + with.string()).status, 0);
  ASSERT_EQ(validate(scenario + " --jobs 1 --out " + without.string()).status, 0);
  const std::string results = read_file(with / "results.jsonl");
  ASSERT_FALSE(results.empty());
  EXPECT_EQ(without_wall_times(results), without_wall_times(read_file(without / "results.jsonl")));
  EXPECT_FALSE(std::filesystem::exists(without / "trials"));
  std::istringstream lines(results);
  int i = -1;
  for (std::string line; std::getline(lines, line);) {
    ++i;
    // Trials beyond the hand's strength are not simulated: they have no key frames.
    if (nlohmann::json::parse(line)["outcome"] == "beyond_hand_strength") continue;
    const auto folder = with / "trials" / std::to_string(i);
    EXPECT_EQ(png_size(folder / "1_pre_grasp.png"), (std::pair{480, 360})) << folder;
    EXPECT_EQ(png_size(folder / "2_closed.png"), (std::pair{480, 360})) << folder;
    EXPECT_EQ(read_file(folder / "end.glb").compare(0, 4, "glTF"), 0) << folder;
    // A held trial ends with its end frame, a dropped one with its drop frame.
    int drops = 0, ends = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      const std::string name = entry.path().filename().string();
      drops += name.find("_drop.png") != std::string::npos;
      ends += name.find("_end.png") != std::string::npos;
    }
    EXPECT_EQ(drops + ends, 1) << folder;
  }
  std::filesystem::remove_all(with);
  std::filesystem::remove_all(without);
}

}  // namespace

namespace {

TEST(CliRender, ObjectNoGraspFitsIsStatus1AndTheIndexSaysSo) {
  const auto dir = scratch("too_big");
  std::filesystem::remove_all(dir);
  const auto object = scratch("too_big.yaml");
  std::filesystem::create_directories(object.parent_path());
  std::ofstream(object) << "primitive: {type: box, half_extents: [0.4, 0.4, 0.4]}\nmass: 1.0\n";
  const auto r = render(object.string() + " --grasps 1 --width 64 --height 48 --out " + dir.string());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("no force-closure grasp the robot reaches"), std::string::npos) << r.err;
  EXPECT_NE(read_file(dir / "index.html").find("No force-closure grasp the robot reaches was found"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "grasp_1_plan.png"));
}

}  // namespace
