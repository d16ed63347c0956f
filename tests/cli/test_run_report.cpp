// The batch report (graspsim run / merge): DIR/index.html grouped per scenario from summary.json, results.jsonl
// and the trials' pictures; every picture, scene and animation it references exists and decodes, the key frames
// cover the trial's phases and its drop, the records are byte-identical with and without pictures or animations,
// a merge of shards gives the single-machine report, and replay --animate draws its rerun (refusing an
// unwritable folder before any work).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "report_checks.hpp"
#include "sim/render/animation.hpp"
#include "support/command.hpp"
#include "support/run_json.hpp"

namespace {

namespace fs = std::filesystem;
using graspsim::test::read_file;
using graspsim::test::without_timing;
using nlohmann::json;

fs::path scratch_root() {
  static const fs::path root = fs::temp_directory_path() / ("graspsim_run_report_" + std::to_string(::getpid()));
  return root;
}

graspsim::test::CommandResult graspsim_cmd(const std::string& args) {
  return graspsim::test::run_graspsim(args, scratch_root() / "streams");
}

std::set<std::string> files_under(const fs::path& dir) {
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.insert(fs::relative(e.path(), dir).string());
  return files;
}

// A small hand-only suite (2 + 3 trials, shortened tests), run with its pictures (the default), without, in two
// shards merged, and its box scenario with animations.
class RunReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(scratch_root());
    const fs::path suite = scratch_root() / "suite";
    fs::create_directories(suite);
    const std::string examples = std::string(GRASPSIM_SOURCE_DIR) + "/objects/examples/";
    std::ofstream(suite / "ball.yaml") << "name: ball\nobject: " << examples << "ball.yaml\nmode: floating_hand\n"
                                       << "grasps: 2\nseed: 4\nrejected_fraction: 0.5\n"
                                       << "test: {hold: 0.3, gravity_phase: 0.2}\n";
    std::ofstream(suite / "box.yaml") << "name: box\nobject: " << examples << "box.yaml\nmode: floating_hand\n"
                                      << "grasps: 3\nseed: 2\ntest: {hold: 0.3, gravity_phase: 0.2}\n";
    const std::string s = suite.string();
    // The ball's trials are long (14 s simulated): only the box's (one of 2 s) are animated, to keep this short.
    statuses_ = {graspsim_cmd("run " + s + " --jobs 2 --out " + dir("pictures")).status,
                 graspsim_cmd("run " + (suite / "box.yaml").string() + " --jobs 2 --animate --out " + dir("animated")).status,
                 graspsim_cmd("run " + s + " --jobs 2 --no-snapshots --out " + dir("plain")).status,
                 graspsim_cmd("run " + s + " --jobs 2 --shard 1/2 --out " + dir("shard1")).status,
                 graspsim_cmd("run " + s + " --jobs 2 --shard 2/2 --out " + dir("shard2")).status,
                 graspsim_cmd("merge " + dir("shard1") + " " + dir("shard2") + " --out " + dir("merged")).status};
  }
  static void TearDownTestSuite() { fs::remove_all(scratch_root()); }
  static std::string dir(const std::string& name) { return (scratch_root() / name).string(); }
  void SetUp() override {
    for (int status : statuses_) ASSERT_EQ(status, 0) << "a run of the fixture failed";
  }
  static std::vector<int> statuses_;
};
std::vector<int> RunReport::statuses_;

TEST_F(RunReport, RecordsAreByteIdenticalWithAndWithoutPicturesAndAnimations) {
  const std::string plain = read_file(fs::path(dir("plain")) / "results.jsonl");
  EXPECT_EQ(read_file(fs::path(dir("pictures")) / "results.jsonl"), plain);
  // The box's records are the same in a run of the box alone (a trial depends on its scenario only).
  std::string box;
  std::istringstream lines(plain);
  for (std::string line; std::getline(lines, line);)
    if (json::parse(line)["scenario"] == "box") box += line + "\n";
  EXPECT_EQ(read_file(fs::path(dir("animated")) / "results.jsonl"), box);
  EXPECT_FALSE(fs::exists(fs::path(dir("plain")) / "trials"));
  EXPECT_TRUE(fs::exists(fs::path(dir("plain")) / "index.html")) << "the report is written without pictures too";
}

TEST_F(RunReport, EveryReferencedPictureSceneAndAnimationExistsAndDecodes) {
  const fs::path animated = dir("animated");
  const graspsim::test::ReportCounts a = graspsim::test::check_report_files(animated);
  EXPECT_EQ(a.trials, 3);
  int simulated_boxes = 0;
  const json boxes = graspsim::test::report_data(animated);
  for (const auto& t : boxes["sections"][0]["trials"])
    simulated_boxes += t["outcome"] != "beyond_hand_strength";
  EXPECT_EQ(a.animations, simulated_boxes);
  graspsim::test::check_page_parses(animated);

  const fs::path out = dir("pictures");
  const graspsim::test::ReportCounts n = graspsim::test::check_report_files(out);
  EXPECT_EQ(n.trials, 5);
  EXPECT_EQ(n.scenes, 5);
  EXPECT_EQ(n.animations, 0);
  const json d = graspsim::test::report_data(out), summary = json::parse(read_file(out / "summary.json"));
  ASSERT_EQ(d["sections"].size(), 2u);
  int simulated = 0, pictures_wanted = 0;
  for (std::size_t s = 0; s < 2; ++s) {
    // Grouped per scenario, with summary.json's figures.
    EXPECT_EQ(d["sections"][s]["summary"], summary["scenarios"][s]["summary"]);
    EXPECT_EQ(d["sections"][s]["status"]["status"], summary["scenarios"][s]["status"]);
    for (const auto& t : d["sections"][s]["trials"]) {
      EXPECT_EQ(t["scenario"], summary["scenarios"][s]["scenario"]);
      simulated += t["outcome"] != "beyond_hand_strength";
    }
  }
  pictures_wanted = 3 * simulated + (n.trials - simulated);  // pre-grasp, closed, end or drop; else the planned view
  EXPECT_GE(n.pictures, pictures_wanted);
  EXPECT_EQ(d["run"]["trials_recorded"], summary["trials_recorded"]);
  graspsim::test::check_page_parses(out);
}

TEST_F(RunReport, KeyFramesCoverTheTrialsPhasesAndTheDrop) {
  const json d = graspsim::test::report_data(dir("pictures"));
  int held = 0, dropped = 0;
  for (const auto& section : d["sections"])
    for (std::size_t i = 0; i < section["trials"].size(); ++i) {
      const json& t = section["trials"][i];
      std::string names;
      for (const std::string f : section["media"][i]["pictures"]) names += fs::path(f).filename().string() + " ";
      if (t["outcome"] == "held") {
        ++held;
        for (const char* frame : {"1_pre_grasp", "2_closed", "3_lifted", "4_after_gravity", "5_end"})
          EXPECT_NE(names.find(frame), std::string::npos) << t["id"] << ": " << names;
      } else if (t["outcome"] == "dropped") {
        ++dropped;
        EXPECT_NE(names.find("1_pre_grasp"), std::string::npos) << t["id"] << ": " << names;
        EXPECT_NE(names.find("_drop.png"), std::string::npos) << t["id"] << ": " << names;
      } else if (t["outcome"] == "beyond_hand_strength") {
        EXPECT_EQ(names, "1_planned.png ") << t["id"];
      }
    }
  EXPECT_GT(held, 0);
  EXPECT_GT(dropped, 0);
}

TEST_F(RunReport, MergedShardsGiveTheSingleMachineReport) {
  const fs::path single = dir("pictures"), merged = dir("merged");
  const json a = graspsim::test::report_data(single), b = graspsim::test::report_data(merged);
  EXPECT_EQ(without_timing(a), without_timing(b));
  EXPECT_EQ(read_file(single / "index.html"), read_file(merged / "index.html"));
  // The same pictures and animations, byte for byte (drawing is deterministic), and the same scenes.
  const std::set<std::string> files = files_under(single / "trials");
  EXPECT_EQ(files, files_under(merged / "trials"));
  for (const std::string& f : files) {
    EXPECT_EQ(read_file(single / "trials" / f), read_file(merged / "trials" / f)) << f;
  }
  for (const auto& section : b["sections"])
    for (const auto& m : section["media"]) {
      if (m["scene"].is_null()) continue;
      EXPECT_EQ(read_file(single / m["scene"].get<std::string>()), read_file(merged / m["scene"].get<std::string>()));
    }
}

TEST_F(RunReport, HeadlessChromiumDrawsTheBatchReport) {
#ifndef GRASPSIM_CHROMIUM
  GTEST_SKIP() << "chromium not found when configuring (tools/scripts/install-deps.sh installs it)";
#else
  graspsim::test::check_chromium_draws(GRASPSIM_CHROMIUM, dir("pictures"));
#endif
}

TEST_F(RunReport, ReplayAnimateDrawsTheRerunAndRefusesAnUnwritableFolderFirst) {
  const fs::path plain = dir("plain");
  // DIR/trials is a file: the animation's folder cannot be made, and the replay says so before running.
  std::ofstream(plain / "trials") << "in the way";
  const auto refused = graspsim_cmd("replay " + plain.string() + " --trial box/2 --animate");
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find((plain / "trials" / "box" / "2").string()), std::string::npos) << refused.err;
  fs::remove(plain / "trials");
  const auto r = graspsim_cmd("replay " + plain.string() + " --trial box/2 --animate");
  ASSERT_EQ(r.status, 0) << r.err;
  const json out = json::parse(r.out);
  EXPECT_TRUE(out["identical"].get<bool>());
  const fs::path animation = out["animation"].get<std::string>();
  EXPECT_EQ(animation, plain / "trials" / "box" / "2" / "animation.webp");
  const graspsim::DecodedAnimation a = graspsim::read_webp_animation(animation.string());
  EXPECT_EQ(a.width, 320);
  const double sim_ms = 1e3 * out["record"]["sim_time_s"].get<double>();
  EXPECT_NEAR(a.end_times_ms.back(), sim_ms, 60.0);
  EXPECT_LE(a.frames.size(), std::size_t(sim_ms / 50.0) + 1);
}

}  // namespace
