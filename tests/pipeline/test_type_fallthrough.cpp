// Grasp types fall through for a robot: which types are planned alone, and the per-type report's reasons.
#include "pipeline/type_fallthrough.hpp"

#include <gtest/gtest.h>

namespace graspsim::pipeline {
namespace {

// A first plan over four types: pinch gave grasps, thumb-supported none, spherical was skipped, palm-supported
// was never reached.
PlanResult first_plan() {
  PlanResult p;
  p.types = {GraspType::pinch, GraspType::thumb_supported_pinch, GraspType::spherical, GraspType::palm_supported_pinch};
  TypeReport pinch, thumb, spherical;
  pinch.type = GraspType::pinch, pinch.accepted = 6;
  thumb.type = GraspType::thumb_supported_pinch, thumb.trials = 50, thumb.rejected = 50;
  spherical.type = GraspType::spherical, spherical.skipped = "the spread range cannot make it";
  p.reports = {pinch, thumb, spherical};
  return p;
}

TEST(TypeFallthrough, TypesWithoutGraspsAndTypesNeverReachedArePlannedAlone) {
  const std::vector<GraspType> next = fall_through_types(first_plan());
  const std::vector<GraspType> expected = {GraspType::thumb_supported_pinch, GraspType::palm_supported_pinch};
  EXPECT_EQ(next, expected);
}

TEST(TypeFallthrough, EachTypeSaysWhyTheNextWasTried) {
  // Pinch: three planned grasps, all out of reach; palm-supported (planned alone): one feasible.
  const std::vector<std::pair<GraspType, std::string>> tried = {
      {GraspType::pinch, "out of reach: the palm target is 1200.0 mm from the arm's first joint"},
      {GraspType::pinch, "arm IK failed"},
      {GraspType::pinch, "arm IK failed"},
      {GraspType::palm_supported_pinch, ""}};
  const std::vector<RobotTypeReport> r =
      robot_type_reports(first_plan(), {GraspType::thumb_supported_pinch, GraspType::palm_supported_pinch}, tried);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].planned, 3);
  EXPECT_EQ(r[0].feasible, 0);
  EXPECT_NE(r[0].left.find("all 3 planned grasps infeasible"), std::string::npos) << r[0].left;
  EXPECT_NE(r[0].left.find("out of reach"), std::string::npos) << r[0].left;  // the first reason
  EXPECT_EQ(r[1].left, "no force-closure grasp");
  EXPECT_NE(r[2].left.find("skipped by the planner: the spread range"), std::string::npos) << r[2].left;
  EXPECT_EQ(r[3].feasible, 1);
  EXPECT_TRUE(r[3].left.empty());
  // Had pinch sufficed, the later types would not have been needed.
  const std::vector<RobotTypeReport> enough = robot_type_reports(first_plan(), {}, {{GraspType::pinch, ""}});
  EXPECT_TRUE(enough[0].left.empty());
  EXPECT_EQ(enough[3].left, "not needed: enough feasible grasps from earlier types");
  EXPECT_EQ(robot_types_json(enough)[3]["left"], "not needed: enough feasible grasps from earlier types");
  EXPECT_TRUE(robot_types_json(enough)[0]["left"].is_null());
}

}  // namespace
}  // namespace graspsim::pipeline

#include <filesystem>

#include "pipeline/robot_grasp.hpp"
#include "planner/preformed_grasp.hpp"

namespace graspsim::pipeline {
namespace {

std::vector<GraspType> unmakeable(const std::string& description) {
  std::vector<GraspType> out;
  for (const auto& [type, why] : unmakeable_grasp_types(load_robot_description(description))) {
    EXPECT_FALSE(why.empty());
    out.push_back(type);
  }
  return out;
}

TEST(UnmakeableTypes, HandsWhoseSpreadReachesEveryPatternMakeEveryType) {
  const std::string ours = std::string(GRASPSIM_SOURCE_DIR) + "/robots/graspsim_arm_hand/graspsim_arm_hand.yaml";
  EXPECT_TRUE(unmakeable(ours).empty());
  EXPECT_TRUE(unmakeable(std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/robots/arm6_graspsim_hand.yaml").empty());
  const std::string wam = std::string(GRASPSIM_TESTDATA_DIR) + "/robots/barrett_wam_bh282/wam_bh282.urdf";
  if (std::filesystem::exists(wam)) {
    EXPECT_TRUE(unmakeable(std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/robots/wam_bh282.yaml").empty());
  }
}

TEST(UnmakeableTypes, ANarrowScissorSpreadCannotMakeSphericalOrThumbSupportedPinches) {
  const RobotDescription hand =
      load_robot_description(std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/robots/wild_hand.yaml");
  const std::vector<GraspType> expected = {GraspType::spherical, GraspType::thumb_supported_pinch};
  EXPECT_EQ(unmakeable(hand.file), expected);
  // The planner skips them on every primitive, with the reason.
  const HandGeometry geometry = hand_geometry(hand);
  const PreformedGrasp spherical =
      make_preformed_grasp(GraspType::spherical, Primitive::sphere(0.04), geometry);
  EXPECT_FALSE(spherical.fits());
  EXPECT_NE(spherical.unfit_reason.find("the hand cannot make it"), std::string::npos) << spherical.unfit_reason;
  EXPECT_NE(spherical.unfit_reason.find("f1_spread"), std::string::npos) << spherical.unfit_reason;
  EXPECT_TRUE(make_preformed_grasp(GraspType::pinch, Primitive::box(Eigen::Vector3d(0.035, 0.08, 0.1)), geometry).fits());
}

}  // namespace
}  // namespace graspsim::pipeline
