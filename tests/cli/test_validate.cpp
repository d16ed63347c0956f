// graspsim validate end to end: outputs, and byte-identical results (wall times aside) across runs and --jobs.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/command.hpp"

namespace {

using graspsim::test::read_file;

std::string without_wall_times(const std::string& text) {
  return std::regex_replace(text, std::regex("\"wall_time_s\":[-0-9.eE+]+"), "\"wall_time_s\":0");
}

int run(const std::string& args) {
  const auto scratch = std::filesystem::temp_directory_path() / ("graspsim_validate_run_" + std::to_string(::getpid()));
  return graspsim::test::run_graspsim("validate " + args, scratch).status;
}

TEST(Validate, ResultsAreIdenticalAcrossRunsAndJobs) {
  const std::string scenario = std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/regression/box_floating.yaml";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("graspsim_validate_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  ASSERT_EQ(run(scenario + " --jobs 1 --out " + (dir / "a").string()), 0);
  ASSERT_EQ(run(scenario + " --jobs 2 --out " + (dir / "b").string()), 0);
  ASSERT_EQ(run(scenario + " --jobs 2 --out " + (dir / "c").string()), 0);
  const std::string a = read_file(dir / "a" / "results.jsonl");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(without_wall_times(a), without_wall_times(read_file(dir / "b" / "results.jsonl")));
  EXPECT_EQ(without_wall_times(a), without_wall_times(read_file(dir / "c" / "results.jsonl")));
  // One line per trial, in trial order, with the contract's keys.
  std::istringstream lines(a);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    EXPECT_NE(line.find("\"trial\":" + std::to_string(n)), std::string::npos);
    for (const char* key : {"\"scenario\"", "\"object\"", "\"grasp_type\"", "\"predicted\"", "\"force_closure\"", "\"J\"",
                            "\"epsilon\"", "\"observed\"", "\"held_after_lift\"", "\"held_after_gravity\"",
                            "\"held_after_shake\"", "\"slip_m\"", "\"rotation_deg\"", "\"max_penetration_m\"",
                            "\"agrees\"", "\"sim_time_s\"", "\"wall_time_s\"", "\"seed\""})
      EXPECT_NE(line.find(key), std::string::npos) << key;
    ++n;
  }
  EXPECT_GE(n, 1);
  const std::string summary = read_file(dir / "a" / "summary.json");
  for (const char* key : {"\"confusion\"", "\"agreement_rate\"", "\"timing\"", "\"physics\"", "\"infeasible\"",
                          "\"success_rate_by_J\"", "\"solver_iterations\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  std::filesystem::remove_all(dir);
}

TEST(Validate, BadInputIsStatusTwo) {
  EXPECT_EQ(run("/nonexistent/object.yaml --out /tmp/graspsim_never"), 2);
  const std::filesystem::path bad = std::filesystem::temp_directory_path() / "graspsim_bad_scenario.yaml";
  std::ofstream(bad) << "object: box.yaml\ngrasps: 0\n";
  EXPECT_EQ(run(bad.string() + " --out /tmp/graspsim_never"), 2);
  std::ofstream(bad) << "object: box.yaml\nshake_amplitude: 3\n";
  EXPECT_EQ(run(bad.string() + " --out /tmp/graspsim_never"), 2);
  std::filesystem::remove(bad);
}

// grasps_per_type: K trials planned for each listed type in turn, tallied per type in the summary.
TEST(Validate, GraspsPerTypeRunsEveryType) {
  const auto dir = std::filesystem::temp_directory_path() / ("graspsim_validate_types_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "types.yaml";
  std::ofstream(file) << "object: " << GRASPSIM_SOURCE_DIR << "/objects/examples/ball.yaml\n"
                      << "mode: floating_hand\ngrasps: 1\nrejected_fraction: 0\ngrasps_per_type: true\n"
                      << "types: [spherical, pinch]\n"
                      << "test: {hold: 0.2, gravity_test: false, shake_test: false}\n";
  ASSERT_EQ(run(file.string() + " --out " + (dir / "out").string()), 0);
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["requested"]["grasps"], 2);
  EXPECT_EQ(summary["trials"], 2);
  std::vector<std::string> types;
  std::istringstream lines(read_file(dir / "out" / "results.jsonl"));
  for (std::string line; std::getline(lines, line);) types.push_back(nlohmann::json::parse(line)["grasp_type"]);
  EXPECT_EQ(types, (std::vector<std::string>{"spherical", "pinch"}));
  for (const char* type : {"spherical", "pinch"}) {
    ASSERT_TRUE(summary["confusion_by_type"].contains(type)) << type;
    int trials = 0;
    for (const auto& [cell, count] : summary["confusion_by_type"][type].items()) trials += count.get<int>();
    EXPECT_EQ(trials, 1) << type;
  }
  std::filesystem::remove_all(dir);
}

// A scenario whose object exists but whose physics or grip setting is out of range: status 2, and the message
// names the file and the key, before any trial runs.
TEST(Validate, BadPhysicsAndGripSettingsNameTheKey) {
  const auto dir = std::filesystem::temp_directory_path() / ("graspsim_validate_keys_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string object = std::string(GRASPSIM_SOURCE_DIR) + "/objects/examples/box.yaml";
  const std::pair<const char*, const char*> cases[] = {
      {"physics: {base_tracking_gain: 2.0}", "base_tracking_gain"},
      {"physics: {lock_spread_joints: maybe}", "lock_spread_joints"},
      {"test: {touch_effort_fraction: -0.1}", "touch_effort_fraction"},
      {"test: {touch_hold_fraction: 0}", "touch_hold_fraction"},
      {"test: {squeeze: 0}", "squeeze"},
      {"test: {balanced_grip: 3}", "balanced_grip"}};
  for (const auto& [line, key] : cases) {
    const auto file = dir / "bad.yaml";
    std::ofstream(file) << "object: " << object << "\n" << line << "\n";
    const graspsim::test::CommandResult r =
        graspsim::test::run_graspsim("validate " + file.string() + " --out " + (dir / "out").string(), dir);
    EXPECT_EQ(r.status, 2) << line;
    EXPECT_NE(r.err.find("bad.yaml"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "results.jsonl")) << line;
  }
  std::filesystem::remove_all(dir);
}

// A trial that leaves the simulation's bounds is recorded as a physics failure (reason, phase, time), counted in
// the summary apart from the comparison, and announced on standard error; the outputs are still written.
TEST(Validate, PhysicsFailuresAreRecordedCountedAndAnnounced) {
  const auto dir = std::filesystem::temp_directory_path() / ("graspsim_validate_failure_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "fail.yaml";
  // No resting object is within 1 mm of both the palm and the table top's centre: every trial fails at once.
  std::ofstream(file) << "object: " << GRASPSIM_SOURCE_DIR << "/objects/examples/ball.yaml\n"
                      << "mode: floating_hand\ngrasps: 2\nrejected_fraction: 0\n"
                      << "test: {physics_failure: {scene_distance: 0.001}}\n";
  const graspsim::test::CommandResult r =
      graspsim::test::run_graspsim("validate " + file.string() + " --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("graspsim: warning: 2 of 2 trials ended in a physics failure (out_of_scene 2)"),
            std::string::npos)
      << r.err;
  std::istringstream lines(read_file(dir / "out" / "results.jsonl"));
  int n = 0;
  for (std::string line; std::getline(lines, line); ++n) {
    const nlohmann::json t = nlohmann::json::parse(line);
    EXPECT_EQ(t["outcome"], "physics_failure");
    EXPECT_EQ(t["physics_failure"]["reason"], "out_of_scene");
    EXPECT_EQ(t["physics_failure"]["phase"], "settle");
    EXPECT_GT(t["physics_failure"]["time_s"].get<double>(), 0.0);
    EXPECT_TRUE(t["agrees"].is_null());
    EXPECT_FALSE(t["observed"]["held_after_shake"].get<bool>());
  }
  EXPECT_EQ(n, 2);
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["physics_failures"], 2);
  EXPECT_EQ(summary["trials_compared"], 0);
  ASSERT_EQ(summary["physics_failure_trials"].size(), 2u);
  EXPECT_EQ(summary["physics_failure_trials"][1]["trial"], 1);
  EXPECT_TRUE(summary["agreement_rate"].is_null());
  EXPECT_EQ(summary["test"]["physics_failure"]["scene_distance_m"], 0.001);
  EXPECT_EQ(summary["test"]["physics_failure"]["penetration_m"], 0.01);
  std::filesystem::remove_all(dir);
}

}  // namespace

// Off a terminal, progress is plain lines on standard error: counts, agreement so far, ETA.
TEST(Validate, ProgressIsPlainLinesOffATerminal) {
  const auto dir = std::filesystem::temp_directory_path() / ("graspsim_validate_progress_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "ball.yaml";
  std::ofstream(file) << "object: " << GRASPSIM_SOURCE_DIR << "/objects/examples/ball.yaml\n"
                      << "mode: floating_hand\ngrasps: 2\ntest: {hold: 0.2, gravity_test: false, shake_test: false}\n";
  const graspsim::test::CommandResult r =
      graspsim::test::run_graspsim("validate " + file.string() + " --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  // One line per trial (the plan may find fewer than 2 the hand can make), the last with nothing left.
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  const std::string n = std::to_string(summary["trials"].get<int>());
  EXPECT_NE(r.err.find("graspsim: validate: 1/" + n + " trials, agreement "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("graspsim: validate: " + n + "/" + n + " trials, agreement "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ETA 0s\n"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  std::filesystem::remove_all(dir);
}
