// Scenario files: defaults, every key, and errors that name the file, the line and the key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "objects/error.hpp"
#include "pipeline/scenario.hpp"

namespace graspsim::pipeline {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() /
                       ("graspsim_pipeline_scenario_" + std::to_string(::getpid()) + "_" + info->name());
  fs::create_directories(dir);
  return dir;
}

std::string write(const std::string& text, const std::string& name = "scenario.yaml") {
  const fs::path path = scratch() / name;
  std::ofstream(path) << text;
  return path.string();
}

// The message of the InputError that loading `text` throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    load_scenario(write(text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, OnlyAnObjectGivesTheDefaults) {
  const std::string path = write("object: box.yaml\n");
  const Scenario s = load_scenario(path);
  const Scenario d;
  EXPECT_EQ(s.file, path);
  EXPECT_EQ(s.name, "scenario");  // the file stem
  EXPECT_EQ(s.object_path, (fs::path(path).parent_path() / "box.yaml").string());
  EXPECT_EQ(s.robot_path, "");
  EXPECT_EQ(s.floating_hand, d.floating_hand);
  EXPECT_EQ(s.grasps, 6);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_DOUBLE_EQ(s.rejected_fraction, 1.0 / 3.0);
  EXPECT_FALSE(s.friction);
  EXPECT_TRUE(s.types.empty());
  EXPECT_FALSE(s.grasps_per_type);
  EXPECT_EQ(s.object_xy_W, Eigen::Vector2d(0.50, 0.0));
  EXPECT_FALSE(s.table_top_z);
  EXPECT_EQ(s.physics.time_step_s, d.physics.time_step_s);
  EXPECT_EQ(s.physics.solver_iterations, d.physics.solver_iterations);
  EXPECT_EQ(s.trial.lift_m, d.trial.lift_m);
  EXPECT_EQ(s.trial.shake_cycles, d.trial.shake_cycles);
}

TEST(Scenario, EveryKeyIsRead) {
  const std::string path = write(
      "name: every_key\n"
      "description: not read\n"
      "object: ../objects/ball.yaml\n"
      "robot: robots/hand.yaml\n"
      "mode: floating-hand\n"
      "grasps: 4\n"
      "seed: 7\n"
      "rejected_fraction: 0.25\n"
      "friction: 0.8\n"
      "types: [spherical, thumb-supported-pinch]\n"
      "grasps_per_type: true\n"
      "placement: {object_xy: [0.4, -0.1], table_top_z: 0.6}\n"
      "physics: {time_step: 0.001, solver_iterations: 30, gravity: 9.8, friction_anchors: false,\n"
      "          self_collision: true, lock_spread_joints: false, warm_started_gjk: false, base_tracking_gain: 0.25}\n"
      "test:\n"
      "  grip_effort_fraction: 0.4\n"
      "  touch_effort_fraction: 0.3\n"
      "  touch_hold_fraction: 0.04\n"
      "  balanced_grip: false\n"
      "  squeeze: 0.2\n"
      "  lift: 0.1\n"
      "  hold: 1.5\n"
      "  gravity_test: false\n"
      "  gravity_phase: 0.5\n"
      "  shake_test: false\n"
      "  approach: 0.7\n"
      "  home_to_pregrasp: 0.8\n"
      "  close_speed: 2.0\n"
      "  settle: 0.1\n"
      "  torque_test: false\n"
      "  torque_lever: 0.5\n"
      "  probe_phase: 0.4\n"
      "  breakaway_test: true\n"
      "  grip: {force_control: false, safety_factor: 3, friction_factor: 0.7, max_normal_force: 40}\n"
      "  shake: {peak_accel: 4.0, translation_hz: 3.0, peak_angular_accel: 8.0, rotation_hz: 0.5, cycles: 2}\n"
      "  drop: {distance: 0.03, rotation_deg: 20, min_hand_links: 3}\n");
  const Scenario s = load_scenario(path);
  const fs::path dir = fs::path(path).parent_path();
  EXPECT_EQ(s.name, "every_key");
  EXPECT_EQ(s.object_path, (dir / "../objects/ball.yaml").lexically_normal().string());
  EXPECT_EQ(s.robot_path, (dir / "robots/hand.yaml").string());
  EXPECT_TRUE(s.floating_hand);
  EXPECT_EQ(s.grasps, 4);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.rejected_fraction, 0.25);
  EXPECT_EQ(s.friction, 0.8);
  EXPECT_EQ(s.types, (std::vector<GraspType>{GraspType::spherical, GraspType::thumb_supported_pinch}));
  EXPECT_TRUE(s.grasps_per_type);
  EXPECT_EQ(s.object_xy_W, Eigen::Vector2d(0.4, -0.1));
  EXPECT_EQ(s.table_top_z, 0.6);
  EXPECT_EQ(s.physics.time_step_s, 0.001);
  EXPECT_EQ(s.physics.solver_iterations, 30);
  EXPECT_EQ(s.physics.gravity_mps2, 9.8);
  EXPECT_FALSE(s.physics.friction_anchors);
  EXPECT_TRUE(s.physics.self_collision);
  EXPECT_FALSE(s.physics.lock_spread_joints);
  EXPECT_FALSE(s.physics.warm_started_gjk);
  EXPECT_EQ(s.physics.base_tracking_gain, 0.25);
  const TrialSettings& t = s.trial;
  EXPECT_EQ(t.grip_effort_fraction, 0.4);
  EXPECT_EQ(t.touch_effort_fraction, 0.3);
  EXPECT_EQ(t.touch_hold_fraction, 0.04);
  EXPECT_FALSE(t.balanced_grip);
  EXPECT_EQ(t.squeeze_rad, 0.2);
  EXPECT_EQ(t.lift_m, 0.1);
  EXPECT_EQ(t.hold_s, 1.5);
  EXPECT_FALSE(t.gravity_test);
  EXPECT_EQ(t.gravity_phase_s, 0.5);
  EXPECT_FALSE(t.shake_test);
  EXPECT_EQ(t.approach_s, 0.7);
  EXPECT_EQ(t.home_to_pregrasp_s, 0.8);
  EXPECT_EQ(t.close_speed_rad_s, 2.0);
  EXPECT_EQ(t.settle_s, 0.1);
  EXPECT_FALSE(t.torque_test);
  EXPECT_EQ(s.grip.torque_lever_fraction, 0.5);
  EXPECT_EQ(t.probe_phase_s, 0.4);
  EXPECT_TRUE(t.breakaway_test);
  EXPECT_FALSE(s.grip.force_control);
  EXPECT_EQ(s.grip.safety_factor, 3.0);
  EXPECT_EQ(s.grip.friction_factor, 0.7);
  EXPECT_EQ(s.grip.max_normal_force_n, 40.0);
  EXPECT_EQ(t.shake_peak_accel_mps2, 4.0);
  EXPECT_EQ(t.shake_translation_hz, 3.0);
  EXPECT_EQ(t.shake_peak_angular_accel_radps2, 8.0);
  EXPECT_EQ(t.shake_rotation_hz, 0.5);
  EXPECT_EQ(t.shake_cycles, 2);
  EXPECT_EQ(t.drop_distance_m, 0.03);
  EXPECT_EQ(t.drop_rotation_deg, 20.0);
  EXPECT_EQ(t.min_hand_links, 3);
}

TEST(Scenario, ModeArm) {
  EXPECT_FALSE(load_scenario(write("object: box.yaml\nmode: arm\n")).floating_hand);
  EXPECT_TRUE(load_scenario(write("object: box.yaml\nmode: floating_hand\n")).floating_hand);
}

TEST(Scenario, UnknownKeysNameFileLineAndKey) {
  const std::string file = (scratch() / "scenario.yaml").string();
  // The message goes on with the keys allowed there.
  auto starts_with = [](const std::string& text, const std::string& start) { return text.rfind(start, 0) == 0; };
  EXPECT_PRED2(starts_with, error_of("object: box.yaml\nshake_amplitude: 3\n"),
               file + ":2: unknown key 'shake_amplitude' in the scenario (allowed: name object robot");
  EXPECT_PRED2(starts_with, error_of("object: box.yaml\nphysics:\n  time_step: 0.001\n  substeps: 4\n"),
               file + ":4: unknown key 'substeps' in physics (allowed: time_step");
  EXPECT_PRED2(starts_with, error_of("object: box.yaml\nplacement: {table_height: 1}\n"),
               file + ":2: unknown key 'table_height' in placement (allowed: object_xy table_top_z)");
  EXPECT_PRED2(starts_with, error_of("object: box.yaml\ntest:\n  shake: {amplitude: 1}\n"),
               file + ":3: unknown key 'amplitude' in test.shake (allowed: peak_accel");
  EXPECT_PRED2(starts_with, error_of("object: box.yaml\ntest:\n  drop: {height: 1}\n"),
               file + ":3: unknown key 'height' in test.drop (allowed: distance rotation_deg min_hand_links)");
}

TEST(Scenario, BadValuesNameFileLineAndKey) {
  const std::string file = (scratch() / "scenario.yaml").string();
  const std::pair<const char*, const char*> cases[] = {
      {"object: box.yaml\ngrasps: 0\n", ":2: 'grasps' must be at least 1"},
      {"object: box.yaml\ngrasps: many\n", ":2: 'grasps' must be a whole number, got 'many'"},
      {"object: box.yaml\nmode: flying\n", ":2: 'mode' must be arm or floating_hand, not 'flying'"},
      {"object: box.yaml\nrejected_fraction: 1.5\n", ":2: 'rejected_fraction' must be in [0, 1]"},
      {"object: box.yaml\nfriction: -1\n", ":2: 'friction' must not be negative, got -1"},
      {"object: box.yaml\ntypes: pinch\n", ":2: 'types' must be a list"},
      {"object: box.yaml\nplacement: {object_xy: [1, 2, 3]}\n", ":2: 'object_xy' must be a list of 2 numbers"},
      {"object: box.yaml\nphysics: {base_tracking_gain: 2.0}\n", ":2: 'base_tracking_gain' must be in (0, 1]"},
      {"object: box.yaml\nphysics:\n  solver_iterations: 0\n", ":3: 'solver_iterations' must be at least 1"},
      {"object: box.yaml\nphysics: {lock_spread_joints: maybe}\n", ":2: 'lock_spread_joints' must be true or false, got 'maybe'"},
      {"object: box.yaml\ntest: {squeeze: 0}\n", ":2: 'squeeze' must be positive, got 0"},
      {"object: box.yaml\ntest:\n  shake: {cycles: 0}\n", ":3: 'cycles' must be at least 1"},
  };
  for (const auto& [text, message] : cases) EXPECT_EQ(error_of(text), file + message) << text;
}

TEST(Scenario, BadGraspTypesAreReportedAsByPlan) {
  const std::string file = (scratch() / "scenario.yaml").string();
  EXPECT_EQ(error_of("object: box.yaml\ntypes: [pinch, grip]\n"),
            file + ":2: unknown grasp type 'grip' (expected " + known_grasp_types() + ")");
  EXPECT_EQ(error_of("object: box.yaml\ntypes: [pinch, pinch]\n"), file + ": grasp type 'pinch' listed twice");
}

TEST(Scenario, NoObjectAndBrokenYaml) {
  const std::string file = (scratch() / "scenario.yaml").string();
  EXPECT_EQ(error_of("name: x\n"), file + ": the scenario names no 'object'");
  EXPECT_NE(error_of("object: [box.yaml\n").find(file + ":"), std::string::npos);
  EXPECT_NE(error_of("object: [box.yaml\n").find("malformed YAML"), std::string::npos);
}

TEST(Scenario, PlannerSceneAndExpectationKeysAreRead) {
  const Scenario defaults = load_scenario(write("object: box.yaml\n"));
  EXPECT_EQ(defaults.planner_trials, 60);
  EXPECT_DOUBLE_EQ(defaults.min_J, 0.1);
  EXPECT_TRUE(defaults.taxonomy_path.empty());
  EXPECT_TRUE(defaults.expect.empty());
  EXPECT_FALSE(defaults.table_size.has_value());
  EXPECT_EQ(defaults.robot_base_S, Eigen::Vector3d::Zero());
  const Scenario s = load_scenario(write(
      "object: box.yaml\ntrials: 12\nmin_j: 0.4\ntaxonomy: tax.yaml\n"
      "scene: {table: {height: 0.8, size: [0.5, 0.6], center: [0.4, 0.1]}, object: {xy: [0.45, 0.05], yaw_deg: 90},"
      " robot_base: {position: [0.1, 0.0, 0.2]}}\n"
      "expect: {found: [pinch, thumb-supported-pinch], min_j: 0.5, held: {pinch: true, spherical: false},"
      " agreement: 0.75}\n"));
  EXPECT_EQ(s.planner_trials, 12);
  EXPECT_DOUBLE_EQ(s.min_J, 0.4);
  EXPECT_EQ(s.taxonomy_path, (scratch() / "tax.yaml").string());
  ASSERT_TRUE(s.table_top_z && s.table_size && s.table_center_xy);
  EXPECT_DOUBLE_EQ(*s.table_top_z, 0.8);
  EXPECT_EQ(*s.table_size, Eigen::Vector2d(0.5, 0.6));
  EXPECT_EQ(*s.table_center_xy, Eigen::Vector2d(0.4, 0.1));
  EXPECT_EQ(s.object_xy_W, Eigen::Vector2d(0.45, 0.05));
  EXPECT_NEAR(s.object_yaw_rad, M_PI / 2, 1e-15);
  EXPECT_EQ(s.robot_base_S, Eigen::Vector3d(0.1, 0.0, 0.2));
  EXPECT_EQ(s.expect.found, (std::vector<GraspType>{GraspType::pinch, GraspType::thumb_supported_pinch}));
  ASSERT_TRUE(s.expect.min_J && s.expect.agreement);
  EXPECT_DOUBLE_EQ(*s.expect.min_J, 0.5);
  EXPECT_DOUBLE_EQ(*s.expect.agreement, 0.75);
  ASSERT_EQ(s.expect.held.size(), 2u);
  EXPECT_EQ(s.expect.held[0], std::make_pair(GraspType::pinch, true));
  EXPECT_EQ(s.expect.held[1], std::make_pair(GraspType::spherical, false));
}

TEST(Scenario, BadNewKeysNameFileLineAndKey) {
  const std::string file = (scratch() / "scenario.yaml").string();
  EXPECT_EQ(error_of("object: box.yaml\ntrials: 0\n"), file + ":2: 'trials' must be at least 1");
  EXPECT_EQ(error_of("object: box.yaml\nscene:\n  table: {width: 1}\n"),
            file + ":3: unknown key 'width' in scene.table (allowed: height size center)");
  EXPECT_EQ(error_of("object: box.yaml\nexpect:\n  found: [pinch, grab]\n"),
            file + ":3: unknown grasp type 'grab' in 'expect.found'");
  EXPECT_EQ(error_of("object: box.yaml\nexpect:\n  agreement: 1.5\n"),
            file + ":3: 'expect.agreement' must be in [0, 1]");
  EXPECT_EQ(error_of("object: box.yaml\nexpect: {held: {pinch: maybe}}\n"),
            file + ":2: 'expect.held' must be true or false, got 'maybe'");
  EXPECT_EQ(error_of("object: box.yaml\nmin_j: .nan\n").substr(0, file.size() + 3), file + ":2:");
}

TEST(Scenario, ContactSetsAndTheirExpectationsAreRead) {
  const Scenario s = load_scenario(write(
      "object: box.yaml\ncontact_sets:\n"
      "  - name: a\n    contacts: [{position: [0.1, 0, 0], normal: [-2, 0, 0]}, {position: [-0.1, 0, 0], normal: [1, 0, 0]}]\n"
      "  - name: b\n    contacts: [{position: [0, 0.1, 0], normal: [0, -1, 0]}]\n"
      "expect: {force_closure: {a: true, b: false}, j_order: [b, a]}\n"));
  ASSERT_EQ(s.contact_sets.size(), 2u);
  EXPECT_EQ(s.contact_sets[0].name, "a");
  ASSERT_EQ(s.contact_sets[0].contacts.size(), 2u);
  EXPECT_EQ(s.contact_sets[0].contacts[0].position, Eigen::Vector3d(0.1, 0, 0));
  EXPECT_EQ(s.contact_sets[0].contacts[0].normal, Eigen::Vector3d(-1, 0, 0));  // normalised
  ASSERT_EQ(s.expect.force_closure.size(), 2u);
  EXPECT_EQ(s.expect.force_closure[1], std::make_pair(std::string("b"), false));
  EXPECT_EQ(s.expect.J_order, (std::vector<std::string>{"b", "a"}));
  EXPECT_FALSE(s.expect.empty());
}

TEST(Scenario, BadContactSetsNameFileLineAndKey) {
  const std::string file = (scratch() / "scenario.yaml").string();
  const std::string one = "contact_sets:\n  - name: a\n    contacts: [{position: [0, 0, 0], normal: [1, 0, 0]}]\n";
  EXPECT_EQ(error_of("object: box.yaml\ncontact_sets: []\n"), file + ":2: 'contact_sets' must be a non-empty list");
  EXPECT_EQ(error_of("object: box.yaml\n" + one + "  - name: a\n    contacts: [{position: [0, 0, 0], normal: [1, 0, 0]}]\n"),
            file + ":5: contact set 'a' is named twice");
  EXPECT_EQ(error_of("object: box.yaml\ncontact_sets:\n  - name: a\n    contacts: [{position: [0, 0, 0], normal: [0, 0, 0]}]\n"),
            file + ":4: 'normal' must not be zero");
  EXPECT_EQ(error_of("object: box.yaml\ncontact_sets:\n  - name: a\n    contacts: [{position: [0, 0, 0], nrm: [1, 0, 0]}]\n"),
            file + ":4: unknown key 'nrm' in a contact (allowed: position normal)");
  EXPECT_EQ(error_of("object: box.yaml\n" + one + "expect: {force_closure: {z: true}}\n"),
            file + ":5: 'expect.force_closure' names no contact set 'z'");
  EXPECT_EQ(error_of("object: box.yaml\n" + one + "expect: {j_order: [a]}\n"),
            file + ":5: 'expect.j_order' must list at least two contact-set names");
  EXPECT_EQ(error_of("object: box.yaml\nsimulate_contact_sets: true\n"),
            file + ":2: 'simulate_contact_sets' needs 'contact_sets'");
  EXPECT_EQ(error_of("object: box.yaml\n" + one + "simulate_contact_sets: true\n"),
            file + ":5: contact set 'a' has 1 contacts; a simulated set is a pinch of three (thumb, F1, F2)");
}

TEST(Scenario, IsScenarioFile) {
  EXPECT_TRUE(is_scenario_file(write("object: box.yaml\n")));
  EXPECT_FALSE(is_scenario_file(write("primitive: {type: sphere, radius: 0.03}\n", "ball.yaml")));
  EXPECT_FALSE(is_scenario_file(write("object: box.yaml\n", "not_yaml.obj")));
  EXPECT_FALSE(is_scenario_file("/nonexistent/scenario.yaml"));
}

}  // namespace
}  // namespace graspsim::pipeline
