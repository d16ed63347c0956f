// graspsim validate --report --animate: every picture, scene and animation the report references exists and
// decodes, the animations last as long as their trials, trials beyond the hand's strength show their planned
// grasp framed orange, the records do not change with pictures, the page's tags balance, and headless Chromium
// draws it, the 3-D view included; an unwritable output is refused before any work.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "report_checks.hpp"
#include "sim/render/animation.hpp"
#include "sim/render/image.hpp"
#include "support/command.hpp"

namespace {

namespace fs = std::filesystem;
using graspsim::test::read_file;
using nlohmann::json;

std::vector<json> records_of(const fs::path& file) {
  std::vector<json> records;
  std::istringstream in(read_file(file));
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) records.push_back(json::parse(line));
  return records;
}

class ValidateReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(fs::temp_directory_path() / ("graspsim_validate_report_" + std::to_string(::getpid())));
    fs::remove_all(*root_);
    const std::string scenario = std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/regression/box_floating.yaml";
    status_ = graspsim::test::run_graspsim("validate " + scenario + " --jobs 2 --report --animate --out " + dir().string(),
                                           *root_ / "streams").status;
    plain_status_ = graspsim::test::run_graspsim("validate " + scenario + " --jobs 2 --out " + (*root_ / "plain").string(),
                                                 *root_ / "streams").status;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }
  static fs::path dir() { return *root_ / "report"; }
  static fs::path* root_;
  static int status_, plain_status_;
};
fs::path* ValidateReport::root_ = nullptr;
int ValidateReport::status_ = -1;
int ValidateReport::plain_status_ = -1;

TEST_F(ValidateReport, EveryReferencedPictureSceneAndAnimationExistsAndDecodes) {
  ASSERT_EQ(status_, 0);
  const json d = graspsim::test::report_data(dir());
  ASSERT_EQ(d["sections"].size(), 1u);
  EXPECT_EQ(d["sections"][0]["summary"], json::parse(read_file(dir() / "summary.json")));  // summary.json's figures
  const graspsim::test::ReportCounts n = graspsim::test::check_report_files(dir());
  int simulated = 0;
  for (const auto& t : d["sections"][0]["trials"]) simulated += t["outcome"] != "beyond_hand_strength";
  EXPECT_EQ(n.trials, 3);
  // Key frames of each simulated trial (pre-grasp, closed and at least the end or drop); one planner view each
  // for the others.
  EXPECT_GE(n.pictures, 3 * simulated + (n.trials - simulated));
  EXPECT_EQ(n.scenes, n.trials);
  EXPECT_EQ(n.animations, simulated);
}

TEST_F(ValidateReport, AnimationsLastAsLongAsTheirTrialsAtTwentyFramesPerSecond) {
  ASSERT_EQ(status_, 0);
  const std::vector<json> records = records_of(dir() / "results.jsonl");
  int checked = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const fs::path file = dir() / "trials" / std::to_string(i) / "animation.webp";
    if (records[i]["outcome"] == "beyond_hand_strength") {
      EXPECT_FALSE(fs::exists(file)) << "a trial that was not simulated has no animation";
      continue;
    }
    const graspsim::DecodedAnimation a = graspsim::read_webp_animation(file.string());
    EXPECT_EQ(a.width, 320);
    EXPECT_EQ(a.height, 240);
    const double sim_ms = 1e3 * records[i]["sim_time_s"].get<double>();
    ASSERT_GT(sim_ms, 500.0);
    // One frame per 50 ms of simulated time (the encoder merges frames that do not change, as after a drop).
    EXPECT_LE(a.frames.size(), std::size_t(sim_ms / 50.0) + 1);
    EXPECT_GE(a.frames.size(), std::size_t(sim_ms / 50.0 / 3.0));
    EXPECT_NEAR(a.end_times_ms.back(), sim_ms, 60.0);
    EXPECT_GT(graspsim::differing_pixel_fraction(a.frames.front(), a.frames.back(), 30), 0.01) << "nothing moved";
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST_F(ValidateReport, RecordsAreTheSameWithAndWithoutPicturesWallTimesAside) {
  ASSERT_EQ(status_, 0);
  ASSERT_EQ(plain_status_, 0);
  EXPECT_FALSE(fs::exists(*root_ / "plain" / "trials"));
  std::vector<json> drawn = records_of(dir() / "results.jsonl"), plain = records_of(*root_ / "plain" / "results.jsonl");
  ASSERT_EQ(drawn.size(), plain.size());
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    drawn[i].erase("wall_time_s");
    plain[i].erase("wall_time_s");
    EXPECT_EQ(drawn[i].dump(), plain[i].dump()) << "trial " << i;
  }
}

TEST_F(ValidateReport, PicturesAreFramedInTheOutcomeColourAndBeyondStrengthShowsThePlannedGrasp) {
  ASSERT_EQ(status_, 0);
  const std::vector<json> records = records_of(dir() / "results.jsonl");
  // held green, dropped red, beyond the hand's strength orange (sim/render/README.md)
  const std::map<std::string, std::array<int, 3>> colour{
      {"held", {26, 179, 51}}, {"dropped", {217, 26, 26}}, {"beyond_hand_strength", {242, 140, 13}}};
  int beyond = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const std::string outcome = records[i]["outcome"];
    const fs::path folder = dir() / "trials" / std::to_string(i);
    const fs::path first = outcome == "beyond_hand_strength" ? folder / "1_planned.png" : folder / "1_pre_grasp.png";
    ASSERT_TRUE(fs::exists(first)) << first;
    if (outcome == "beyond_hand_strength") {
      ++beyond;
      EXPECT_TRUE(fs::exists(folder / "planned.glb"));
    }
    if (!colour.count(outcome)) continue;
    const graspsim::Image image = graspsim::read_png(first.string());
    for (const auto& [x, y] : {std::pair{0, 0}, std::pair{image.width - 1, image.height / 2}}) {
      const auto p = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], colour.at(outcome)[c], 3) << first << " channel " << c;
    }
  }
  EXPECT_GT(beyond, 0) << "the fixture should have a trial beyond the hand's strength";
}

TEST_F(ValidateReport, PageIsHtmlWhoseTagsBalance) {
  ASSERT_EQ(status_, 0);
  graspsim::test::check_page_parses(dir());
}

TEST_F(ValidateReport, HeadlessChromiumDrawsThePageAndTheThreeDimensionalView) {
  ASSERT_EQ(status_, 0);
#ifndef GRASPSIM_CHROMIUM
  GTEST_SKIP() << "chromium not found when configuring (tools/scripts/install-deps.sh installs it)";
#else
  graspsim::test::check_chromium_draws(GRASPSIM_CHROMIUM, dir());
#endif
}

TEST(ValidateAnimate, AnUnwritableOutputIsRefusedBeforeAnyWork) {
  const fs::path scratch = fs::temp_directory_path() / ("graspsim_validate_animate_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  std::ofstream(scratch / "a_file") << "not a folder";
  const std::string scenario = std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/regression/box_floating.yaml";
  const auto started = std::chrono::steady_clock::now();
  const auto r = graspsim::test::run_graspsim(
      "validate " + scenario + " --animate --out " + (scratch / "a_file" / "out").string(), scratch / "streams");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find((scratch / "a_file" / "out").string()), std::string::npos) << r.err;
  EXPECT_LT(seconds, 5.0) << "the output should be checked before planning";
  EXPECT_EQ(read_file(scratch / "a_file"), "not a folder");
  fs::remove_all(scratch);
}

}  // namespace
