// Robots unlike ours through the command line, as a user would run them: an arm alone (its IK self-test), hands
// mounted on a second arm by composition (tests/data/robots/arm6_*.yaml, no combined URDF), an 11-joint
// under-actuated hand whose couplings only its description declares (wild_hand), and the shared WAM +
// BarrettHand (skipped when ../shared/testdata is absent). `graspsim robot`, `plan --robot` and `validate` end
// to end, each giving a held grasp or a stated reason.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "robots/robot_test_util.hpp"
#include "support/command.hpp"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("graspsim_wild_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string object(const std::string& name) { return std::string(GRASPSIM_SOURCE_DIR) + "/objects/examples/" + name; }

// The JSON of a command that must exit 0 (or, with may_find_nothing, 1: it ran but found nothing, and says why).
nlohmann::json run_json(const std::string& args, const fs::path& dir, bool may_find_nothing = false) {
  const test::CommandResult r = test::run_graspsim(args, dir);
  const bool ok = r.status == 0 || (may_find_nothing && r.status == 1 && !r.err.empty());
  EXPECT_TRUE(ok) << args << "\nstatus " << r.status << "\n" << r.err;
  if (!ok || r.out.empty()) return nlohmann::json::object();
  return nlohmann::json::parse(r.out);
}

// `plan --robot`: the feasible grasps, or (none) every one planned has a reason.
int feasible_grasps_or_reasons(const nlohmann::json& plan) {
  int feasible = 0;
  for (const auto& g : plan["grasps"]) feasible += g["robot"]["feasible"].get<bool>();
  if (feasible == 0) {
    EXPECT_FALSE(plan["robot"]["infeasible"].empty()) << "no feasible grasp and no reason";
    for (const auto& g : plan["robot"]["infeasible"]) EXPECT_FALSE(g["reason"].get<std::string>().empty());
  }
  return feasible;
}

// `validate`: the number of trials held after the shake; every other trial says why it was not held.
int held_or_reasons(const fs::path& out) {
  std::istringstream lines(test::read_file(out / "results.jsonl"));
  int held = 0, n = 0;
  for (std::string line; std::getline(lines, line); ++n) {
    const nlohmann::json t = nlohmann::json::parse(line);
    if (t["outcome"] == "held") {
      ++held;
      continue;
    }
    const bool reason = !t["observed"]["drop_reason"].is_null() || t.contains("physics_failure") ||
                        t["outcome"] == "beyond_hand_strength";
    EXPECT_TRUE(reason) << "trial " << n << " neither held nor says why: " << t["observed"].dump();
  }
  EXPECT_GT(n, 0) << "no trial";
  return held;
}

// `validate` gave at least one held grasp, or says why not: every trial not held has its reason, and a run with
// no trial (status 1) lists each infeasible grasp with its reason.
void held_or_stated_reason(const test::CommandResult& r, const fs::path& out) {
  if (r.status == 1) {
    EXPECT_NE(r.err.find("no trial ran"), std::string::npos) << r.err;
    const nlohmann::json summary = nlohmann::json::parse(test::read_file(out / "summary.json"));
    ASSERT_FALSE(summary["infeasible"].empty());
    for (const auto& g : summary["infeasible"]) EXPECT_FALSE(g["reason"].get<std::string>().empty());
    return;
  }
  ASSERT_EQ(r.status, 0) << r.err;
  held_or_reasons(out);
}

// Every finger force measured while gripping is at most the grip policy's max_normal_force_n (summary.json).
void expect_finger_forces_within_the_policy_bound(const fs::path& out) {
  const nlohmann::json summary = nlohmann::json::parse(test::read_file(out / "summary.json"));
  const double bound = summary["grip"]["max_normal_force_n"].get<double>();
  std::istringstream lines(test::read_file(out / "results.jsonl"));
  int measured = 0;
  for (std::string line; std::getline(lines, line);) {
    const nlohmann::json record = nlohmann::json::parse(line);
    for (const auto& f : record["observed"]["grip_finger_normal_force_n"])
      if (f.is_number()) {
        EXPECT_LE(f.get<double>(), bound);
        ++measured;
      }
  }
  EXPECT_GT(measured, 0) << "no finger force measured";
}

std::string validate_scenario(const fs::path& dir, const std::string& object_file, const std::string& robot,
                              const std::string& extra = "", const std::string& grip = "") {
  std::ofstream(dir / "scenario.yaml") << "object: " << object_file << "\nrobot: " << robot
                                       << "\nmode: arm\ngrasps: 2\nrejected_fraction: 0\nseed: 1\n"
                                       << "test: {hold: 0.3, gravity_test: false" << grip << "}\n"
                                       << extra;
  return (dir / "scenario.yaml").string();
}

TEST(WildRobots, AnArmAloneRunsTheIkSelfTestAndCannotGrasp) {
  const fs::path dir = scratch("arm6");
  const nlohmann::json j = run_json("robot " + test::robots_data("arm6.yaml") + " --ik-trials 200 --seed 2", dir);
  EXPECT_EQ(j["dof"]["arm"], 6);
  EXPECT_EQ(j["dof"]["hand"], 0);
  EXPECT_TRUE(j["fingers"].empty());
  EXPECT_TRUE(j["planner_hand"].is_null());
  EXPECT_GE(j["ik_self_test"]["success_rate"].get<double>(), 0.995);
  const test::CommandResult r =
      test::run_graspsim("plan " + object("box.yaml") + " --robot " + test::robots_data("arm6.yaml"), dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("arm6.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("arm without a hand"), std::string::npos) << r.err;
}

TEST(WildRobots, OurHandMountedOnAnotherArmByCompositionReachesTableGrasps) {
  const fs::path dir = scratch("arm6_graspsim_hand");
  const std::string robot = test::robots_data("arm6_graspsim_hand.yaml");
  const nlohmann::json j = run_json("robot " + robot + " --ik-trials 100", dir);
  EXPECT_EQ(j["dof"]["arm"], 6);
  EXPECT_EQ(j["dof"]["hand"], 8);
  for (const char* name : {"box.yaml", "can.yaml"}) {
    SCOPED_TRACE(name);
    const nlohmann::json plan = run_json("plan " + object(name) + " --robot " + robot + " --grasps 2 --seed 1", dir);
    EXPECT_GE(feasible_grasps_or_reasons(plan), 1);
  }
}

TEST(WildRobots, TheWildHandDescribesItsCouplings) {
  const fs::path dir = scratch("wild_robot");
  const nlohmann::json j = run_json("robot " + test::robots_data("arm6_wild_hand.yaml") + " --ik-trials 100", dir);
  EXPECT_EQ(j["dof"]["hand_joints"], 11);
  EXPECT_EQ(j["dof"]["hand"], 7);  // 11 joints, 4 of them coupled followers
  EXPECT_EQ(j["dof"]["arm"], 6);
  for (const auto& joint : j["joints"])
    if (joint["name"] == "f2_spread") {
      EXPECT_EQ(joint["mimic"]["joint"], "f1_spread");
      EXPECT_EQ(joint["mimic"]["multiplier"], -1.0);
      EXPECT_EQ(joint["mimic"]["from"], "description");
    }
  EXPECT_GE(j["ik_self_test"]["success_rate"].get<double>(), 0.995);
}

TEST(WildRobots, PatternsTheSpreadCannotMakeAreSkippedWithTheReason) {
  const fs::path dir = scratch("wild_types");
  // A can: the taxonomy tries all four types on a cylinder. Pinch does not fit the can's height and the
  // palm-supported wraps the coupled fingers cannot close: the run finds nothing, and says why for every type.
  const nlohmann::json plan = run_json(
      "plan " + object("can.yaml") + " --robot " + test::robots_data("arm6_wild_hand.yaml") + " --grasps 2", dir, true);
  feasible_grasps_or_reasons(plan);
  ASSERT_EQ(plan["robot"]["types"].size(), 4u);
  for (const auto& t : plan["robot"]["types"]) EXPECT_TRUE(t["feasible"] > 0 || t["left"].is_string()) << t.dump();
  int skipped = 0;
  for (const auto& t : plan["robot"]["types"]) {
    SCOPED_TRACE(t.dump());
    if (t["type"] == "spherical" || t["type"] == "thumb_supported_pinch") {
      ASSERT_TRUE(t["left"].is_string());
      EXPECT_NE(t["left"].get<std::string>().find("the hand cannot make it"), std::string::npos);
      EXPECT_EQ(t["planned"], 0);
      ++skipped;
    }
  }
  EXPECT_EQ(skipped, 2);
  for (const auto& g : plan["grasps"]) EXPECT_TRUE(g["type"] == "pinch" || g["type"] == "palm_supported_pinch");
}

// Its three-link fingers make no pinch of the box within their reach below its top edge (every one is out of the
// arm's reach or puts a link inside the box), so plan and validate both plan past that reach, and say so.
TEST(WildRobots, TheWildHandOnAnotherArmPlansAndValidates) {
  const fs::path dir = scratch("wild_validate");
  const std::string robot = test::robots_data("arm6_wild_hand.yaml");
  const nlohmann::json plan = run_json("plan " + object("box.yaml") + " --robot " + robot + " --grasps 2", dir);
  EXPECT_GE(feasible_grasps_or_reasons(plan), 1);
  EXPECT_EQ(plan["robot"]["planned_past_edge_reach"], true);
  const test::CommandResult r = test::run_graspsim(
      "validate " + validate_scenario(dir, object("box.yaml"), robot) + " --jobs 2 --out " + (dir / "out").string(),
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GE(held_or_reasons(dir / "out"), 1);
  expect_finger_forces_within_the_policy_bound(dir / "out");  // the spring grip
  const nlohmann::json summary = nlohmann::json::parse(test::read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["planner"]["planned_past_edge_reach"], true);
}

// A hand with 100 N m joints (0.5 x its limit would be 50 N m, hundreds of newtons at the pads) grips a 0.4 kg box
// below the grip policy's sane bound per finger, force-controlled to the targets as with the spring grip above.
TEST(WildRobots, ForceControlledGripOfAHandWithStrongJointsStaysBounded) {
  const fs::path dir = scratch("wild_force_control");
  const std::string scenario = validate_scenario(dir, object("box.yaml"), test::robots_data("arm6_wild_hand.yaml"),
                                                 "", ", grip: {force_control: true}");
  const test::CommandResult r =
      test::run_graspsim("validate " + scenario + " --jobs 2 --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  expect_finger_forces_within_the_policy_bound(dir / "out");
}

TEST(WildRobots, TheWamWithBarrettHandPlansAndValidates) {
  GRASPSIM_REQUIRE_WAM();
  const fs::path dir = scratch("wam");
  const std::string robot = test::wam_yaml();
  const nlohmann::json j = run_json("robot " + robot + " --ik-trials 100", dir);
  EXPECT_GE(j["ik_self_test"]["success_rate"].get<double>(), 0.995);
  // The WAM stands on the floor: its hand alone plans at the default table.
  const nlohmann::json plan =
      run_json("plan " + object("bottle.yaml") + " --robot " + robot + " --grasps 2 --floating-hand", dir, true);
  feasible_grasps_or_reasons(plan);
  // With the arm, its base raised so that the table is within reach.
  const test::CommandResult r = test::run_graspsim(
      "validate " +
          validate_scenario(dir, object("bottle.yaml"), robot, "scene: {robot_base: {position: [0, 0, 0.55]}}\n") +
          " --jobs 2 --out " + (dir / "out").string(),
      dir);
  held_or_stated_reason(r, dir / "out");
}

}  // namespace
}  // namespace graspsim
