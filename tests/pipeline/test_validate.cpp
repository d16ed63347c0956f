// prepare_validate: the scene keys move the object in the robot's frame, and the planner's settings reach the
// plan, before any physics.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "pipeline/validate.hpp"

namespace graspsim::pipeline {
namespace {

namespace fs = std::filesystem;

std::string write_scenario(const std::string& name, const std::string& keys) {
  const fs::path dir = fs::temp_directory_path() / ("graspsim_pipeline_validate_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << "object: " << GRASPSIM_SOURCE_DIR << "/objects/examples/ball.yaml\n"
                      << "robot: " << GRASPSIM_SOURCE_DIR << "/robots/graspsim_arm_hand/graspsim_arm_hand.yaml\n"
                      << "mode: floating_hand\ngrasps: 2\n"
                      << keys;
  return file.string();
}

ValidateRun prepared(const std::string& file) {
  ValidateRequest request;
  request.input = file;
  return prepare_validate(request, false);
}

TEST(PrepareValidate, TheSceneIsSeenFromTheRobotsBase) {
  const double radius = 0.033;  // objects/examples/ball.yaml
  const ValidateRun defaults = prepared(write_scenario("default.yaml", ""));
  EXPECT_NEAR(defaults.X_WO.translation().z(), 0.70 + radius, 1e-9);
  EXPECT_NEAR(defaults.X_WO.translation().x(), 0.50, 1e-12);
  const ValidateRun moved = prepared(write_scenario(
      "scene.yaml", "scene: {table: {height: 0.80}, object: {xy: [0.45, 0.05], yaw_deg: 90},"
                    " robot_base: {position: [0.1, 0.0, 0.1]}}\n"));
  EXPECT_NEAR(moved.X_WO.translation().x(), 0.35, 1e-12);
  EXPECT_NEAR(moved.X_WO.translation().y(), 0.05, 1e-12);
  EXPECT_NEAR(moved.X_WO.translation().z(), 0.70 + radius, 1e-9);  // 0.80 table, base raised 0.10
  EXPECT_NEAR(moved.X_WO.linear()(1, 0), 1.0, 1e-12);                // x of the object along y of the world
  EXPECT_FALSE(moved.world.has_value());
  ASSERT_TRUE(moved.build_world);
}

TEST(PrepareValidate, PlannerSettingsComeFromTheScenarioAndTheRequestWins) {
  const std::string file = write_scenario("planner.yaml", "trials: 7\nmin_j: 0.3\nfriction: 0.4\n");
  const ValidateRun from_file = prepared(file);
  EXPECT_EQ(from_file.scenario.planner_trials, 7);
  EXPECT_DOUBLE_EQ(from_file.scenario.min_J, 0.3);
  EXPECT_DOUBLE_EQ(from_file.friction, 0.4);
  for (const TrialJob& t : from_file.plan.trials)
    for (const Contact& c : t.candidate.contacts) EXPECT_DOUBLE_EQ(c.friction, 0.4);
  ValidateRequest request;
  request.input = file;
  request.trials = 3;
  request.friction = 0.7;
  request.types = "pinch";
  const ValidateRun overridden = prepare_validate(request, false);
  EXPECT_EQ(overridden.scenario.planner_trials, 3);
  EXPECT_DOUBLE_EQ(overridden.friction, 0.7);
  EXPECT_EQ(overridden.scenario.types, std::vector<GraspType>{GraspType::pinch});
  for (const TrialJob& t : overridden.plan.trials) EXPECT_EQ(t.candidate.type, GraspType::pinch);
}

}  // namespace
}  // namespace graspsim::pipeline
