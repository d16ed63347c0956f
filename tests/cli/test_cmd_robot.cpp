// The `graspsim robot` command line (a contract): status, JSON keys, bad input -> status 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "robots/robot_test_util.hpp"
#include "support/command.hpp"

namespace graspsim {
namespace {

using CommandRun = test::CommandResult;

CommandRun run(const std::string& arguments) { return test::run_graspsim("robot " + arguments, test::temp_dir()); }

void check_common(const nlohmann::json& j) {
  for (const char* key : {"robot", "links", "joints", "arm", "fingers", "dof", "preshapes", "ik_self_test"})
    EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_EQ(j["fingers"].size(), 3u);
  for (const auto& f : j["fingers"])
    for (const char* key : {"name", "role", "joints", "pad_link", "dof"}) EXPECT_TRUE(f.contains(key)) << key;
  for (const auto& joint : j["joints"])
    for (const char* key : {"name", "type", "limits", "mimic"}) EXPECT_TRUE(joint.contains(key)) << key;
  const auto& ik = j["ik_self_test"];
  for (const char* key : {"trials", "success_rate"}) EXPECT_TRUE(ik.contains(key)) << key;
  EXPECT_TRUE(ik["position_error_m"].contains("median") && ik["position_error_m"].contains("max"));
  EXPECT_TRUE(ik["orientation_error_rad"].contains("median") && ik["orientation_error_rad"].contains("max"));
  EXPECT_TRUE(ik["solve_time_us"].contains("median") && ik["solve_time_us"].contains("p99"));
  EXPECT_GE(ik["success_rate"].get<double>(), 0.995);
  EXPECT_LE(ik["position_error_m"]["median"].get<double>(), 1e-3);
}

TEST(CmdRobot, Wam) {
  GRASPSIM_REQUIRE_WAM();
  const CommandRun r = run(test::wam_yaml() + " --ik-trials 100 --seed 3");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  check_common(j);
  EXPECT_EQ(j["links"].size(), 18u);
  EXPECT_EQ(j["joints"].size(), 17u);
  EXPECT_EQ(j["dof"]["arm"], 7);
  EXPECT_EQ(j["dof"]["hand"], 4);  // spread + three flexions; the other four hand joints are mimics
  EXPECT_EQ(j["dof"]["hand_joints"], 8);
  EXPECT_EQ(j["dof"]["total"], 11);
  EXPECT_EQ(j["arm"]["joints"][0], "/j1");
  EXPECT_EQ(j["ik_self_test"]["trials"], 100);
  bool found = false;
  for (const auto& joint : j["joints"])
    if (joint["name"] == "/j02") {
      found = true;
      EXPECT_EQ(joint["mimic"]["joint"], "/j01");
      EXPECT_EQ(joint["limits"]["effort"], 1.5);  // the description's override
    }
  EXPECT_TRUE(found);
}

TEST(CmdRobot, TestRobotSameSeedSameOutput) {
  const std::string yaml = test::robots_data("test_arm_hand.yaml");
  const CommandRun a = run(yaml + " --ik-trials 30 --seed 5");
  ASSERT_EQ(a.status, 0) << a.err;
  check_common(nlohmann::json::parse(a.out));
  nlohmann::json ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(run(yaml + " --ik-trials 30 --seed 5").out);
  ja["ik_self_test"].erase("solve_time_us");
  jb["ik_self_test"].erase("solve_time_us");
  EXPECT_EQ(ja, jb);
}

TEST(CmdRobot, IkToleranceAndRestartsAreFlagsAndTheSelfTestReportsMeansAndTheTightTolerance) {
  const std::string yaml = test::robots_data("test_arm_hand.yaml");
  const CommandRun a = run(yaml + " --ik-trials 40 --seed 3");
  ASSERT_EQ(a.status, 0) << a.err;
  const nlohmann::json ik = nlohmann::json::parse(a.out)["ik_self_test"];
  for (const char* key : {"position_error_m", "orientation_error_rad", "solve_time_us"})
    EXPECT_TRUE(ik[key].contains("mean")) << key;
  EXPECT_LE(ik["position_error_m"]["mean"].get<double>(), ik["position_error_m"]["max"].get<double>());
  EXPECT_EQ(ik["tight"]["position_tolerance_m"], 1e-5);
  // The tight tolerance is never easier than the grasping one.
  EXPECT_LE(ik["tight"]["converged"].get<int>(), ik["converged"].get<int>());
  EXPECT_EQ(ik["max_restarts"], 40);
  // No restarts and a looser tolerance: the flags reach the solver.
  const CommandRun b = run(yaml + " --ik-trials 40 --seed 3 --ik-restarts 0 --ik-tolerance 0.01");
  ASSERT_EQ(b.status == 0 || b.status == 1, true) << b.err;  // without restarts the success may fall below target
  const nlohmann::json ikb = nlohmann::json::parse(b.out)["ik_self_test"];
  EXPECT_EQ(ikb["max_restarts"], 0);
  EXPECT_EQ(ikb["tolerance"]["position_m"], 0.01);
  EXPECT_EQ(ikb["mean_restarts"], 0.0);
  EXPECT_EQ(run(yaml + " --ik-tolerance 0").status, 2);
}

TEST(CmdRobot, BadInputIsStatus2) {
  const auto dir = test::temp_dir();
  const std::string missing = (dir / "missing.yaml").string();
  CommandRun r = run(missing);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("graspsim: error: " + missing), std::string::npos) << r.err;

  const std::string bad = test::write_file(dir / "bad.yaml", "name: x\nurdf: bad.urdf\n");
  test::write_file(dir / "bad.urdf", "<robot name='x'><link name='a'>");
  r = run(bad);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.urdf: malformed URDF"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());

  // A description naming a joint the URDF lacks: the message names the YAML (with the line) and the joint.
  std::ifstream yaml_in(test::robots_data("test_arm_hand.yaml"));
  std::string yaml((std::istreambuf_iterator<char>(yaml_in)), std::istreambuf_iterator<char>());
  yaml.replace(yaml.find("t_distal_joint]"), 15, "t_tip_joint]");
  yaml.replace(yaml.find("urdf: test_arm_hand.urdf"), 24, "urdf: " + test::robots_data("test_arm_hand.urdf"));
  yaml.replace(yaml.find("=meshes"), 7, "=" + test::robots_data("meshes"));
  const std::string lacking = test::write_file(dir / "lacking.yaml", yaml);
  r = run(lacking);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("graspsim: error: " + lacking + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'t_tip_joint'"), std::string::npos) << r.err;

  r = run(test::robots_data("test_arm_hand.yaml") + " --ik-trials -1");
  EXPECT_EQ(r.status, 2);
  r = run(test::robots_data("test_arm_hand.yaml") + " --no-such-flag");
  EXPECT_EQ(r.status, 2);
}

}  // namespace
}  // namespace graspsim

namespace graspsim {
namespace {

// The planner's hand geometry is measured on the robot: graspsim's hand (13.6 cm fingers from a knuckle 9 cm
// from the thumb, pads 4.2 cm up the 4.6 cm distal) pinches about 10-11 cm below its palm patch and opens wider
// than its finger bases are apart; the BarrettHand's shorter reach shows too.
TEST(CmdRobot, PlannerHandGeometryIsMeasuredOnTheRobot) {
  std::string arguments = GRASPSIM_SOURCE_DIR;
  arguments += "/robots/graspsim_arm_hand/graspsim_arm_hand.yaml --ik-trials 10";
  const CommandRun r = run(arguments);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json hand = nlohmann::json::parse(r.out)["planner_hand"];
  EXPECT_GT(hand["finger_length_m"].get<double>(), 0.09);
  EXPECT_LT(hand["finger_length_m"].get<double>(), 0.125);  // less than a finger: the pads must face inward
  EXPECT_GT(hand["max_aperture_m"].get<double>(), 0.09);    // wider than the thumb-to-finger base distance
  EXPECT_LT(hand["max_aperture_m"].get<double>(), 0.35);
  EXPECT_NEAR(hand["finger_spacing_m"].get<double>(), 0.05, 0.01);  // F1 and F2 bases 5 cm apart, straight
  // A spread turns a finger about its own axis, swinging its pad (9 mm off the axis) toward the other's.
  EXPECT_NEAR(hand["fingertip_width_m"].get<double>(), 0.05 - 2 * 0.009, 0.003);
  EXPECT_NEAR(hand["palm_width_m"].get<double>(), 0.09, 0.01);
  // Straight, the proximal phalanges (10 mm capsules on knuckles 38 mm out) stand 28 mm from the palm's axis.
  EXPECT_NEAR(hand["straight_half_width_m"].get<double>(), 0.038 - 0.010, 0.0005);
  // Past an edge the pad (42 mm up its distal link) reaches below the knuckle's 10 mm capsule and a 2 mm margin,
  // less as the face lies farther out.
  const nlohmann::json& reach = hand["edge_reach"];
  ASSERT_GE(reach.size(), 10u);
  EXPECT_GT(reach[0][1].get<double>(), 0.042 - 0.010 - 0.002);
  EXPECT_LT(reach[0][1].get<double>(), 0.042);
  for (std::size_t i = 1; i < reach.size(); ++i) {
    EXPECT_GT(reach[i][0].get<double>(), reach[i - 1][0].get<double>());
    EXPECT_LE(reach[i][1].get<double>(), reach[i - 1][1].get<double>());
  }
}

// The BarrettHand: shorter reach, and a spread that only parts F1 and F2 (never closer than 5 cm).
TEST(CmdRobot, PlannerHandGeometryOfTheBarrettHand) {
  GRASPSIM_REQUIRE_WAM();
  const CommandRun r = run(test::wam_yaml() + " --ik-trials 10");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json hand = nlohmann::json::parse(r.out)["planner_hand"];
  EXPECT_GT(hand["finger_length_m"].get<double>(), 0.06);
  EXPECT_LT(hand["finger_length_m"].get<double>(), 0.10);
  EXPECT_NEAR(hand["fingertip_width_m"].get<double>(), 0.05, 0.003);
}

}  // namespace
}  // namespace graspsim
