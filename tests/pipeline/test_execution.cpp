// The execution report compares the contacts a trial made with the planned ones: distances from plan, the links
// that touched without being planned and their share of the normal force, and each finger's delivered normal force
// against its target. On an arm the palm is welded to the wrist (one simulated body), so a palm contact names the
// wrist's link; it still reaches the planned palm contact.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <memory>
#include <string>

#include "objects/scene.hpp"
#include "pipeline/execution.hpp"

namespace graspsim::pipeline {
namespace {

struct PlannedGrasp {
  RobotDescription robot;
  std::shared_ptr<const WorldModel> world;
  TrialJob job;
};

// A palm-supported pinch planned on a box: the thumb, F1, F2 and the palm each plan one contact.
PlannedGrasp palm_supported_pinch() {
  PlannedGrasp s;
  s.robot = load_robot_description(std::string(GRASPSIM_SOURCE_DIR) +
                                   "/robots/graspsim_arm_hand/graspsim_arm_hand.yaml");
  const ObjectModel box = make_primitive_object(Primitive::box({0.03, 0.04, 0.05}), "box");
  WorldModelOptions options;
  options.X_WO = place_object_on_table(box, options.table);
  s.world = std::make_shared<WorldModel>(make_world_model(std::make_shared<RobotModel>(s.robot.model), box, options));
  const HandPart parts[] = {HandPart::thumb, HandPart::finger1, HandPart::finger2, HandPart::palm};
  const Eigen::Vector3d positions[] = {{-0.03, 0.0, 0.01}, {0.03, 0.01, 0.01}, {0.03, -0.01, 0.01}, {0.0, 0.0, 0.05}};
  for (int i = 0; i < 4; ++i) {
    Contact c;
    c.part = parts[i];
    c.position = positions[i];
    s.job.candidate.contacts.push_back(c);
    ContactResidual r;
    r.part = parts[i];
    s.job.pose.residuals.push_back(r);
  }
  return s;
}

MadeContact made(int link, int finger, const Eigen::Vector3d& p_O, double normal_force_n) {
  MadeContact c;
  c.link = link;
  c.finger = finger;
  c.p_O = p_O;
  c.normal_force_n = normal_force_n;
  return c;
}

TrialResult closed_with(std::vector<MadeContact> contacts) {
  TrialResult r;
  PhaseObservation close;
  close.name = "close";
  close.ran = true;
  r.phases.push_back(close);
  r.contacts_made = std::move(contacts);
  return r;
}

int link_named(const RobotModel& model, const std::string& name) {
  for (std::size_t i = 0; i < model.links.size(); ++i)
    if (model.links[i].name == name) return static_cast<int>(i);
  return -1;
}

TEST(ExecutionReport, APalmContactOnTheWristsBodyReachesThePlannedPalmContact) {
  const PlannedGrasp s = palm_supported_pinch();
  const int palm = s.robot.palm.link;
  const int palm_body = s.world->body_of_link[palm];
  ASSERT_GE(palm_body, 0);
  const int body_link = s.world->bodies[palm_body].link;
  ASSERT_NE(body_link, palm) << "the palm should be merged into its arm's wrist body for this test to mean anything";
  const auto& tips = s.robot.fingers;
  // Each contact 2 mm from its plan; the palm's as the simulator names it, by its body's link.
  const TrialResult r = closed_with({made(tips[2].tip_link, 2, {-0.03, 0.002, 0.01}, 5.0),
                                     made(tips[0].tip_link, 0, {0.03, 0.012, 0.01}, 5.0),
                                     made(tips[1].tip_link, 1, {0.03, -0.008, 0.01}, 5.0),
                                     made(body_link, -1, {0.002, 0.0, 0.05}, 5.0)});
  const ExecutionReport e = execution_report(s.job, r, s.robot, *s.world);
  ASSERT_TRUE(e.measured);
  ASSERT_EQ(e.planned_distance_m.size(), 4u);
  for (double d : e.planned_distance_m) EXPECT_NEAR(d, 0.002, 1e-12);
  EXPECT_TRUE(e.contacts_within_tolerance);
  EXPECT_TRUE(e.unplanned_links.empty());
  EXPECT_EQ(e.unplanned_force_share, 0.0);
  EXPECT_EQ(e.total_normal_force_n, 20.0);
}

// A palm pressed flat on the box's top touches it all over; Bullet reports the patch by a few of its points. A
// planned palm contact inside that patch is reached however far it is from each of them, one beside the patch by
// its distance from the patch's edge. A fingertip is still measured from the nearest point it made.
TEST(ExecutionReport, APalmContactIsMeasuredFromThePatchThePalmTouched) {
  const PlannedGrasp s = palm_supported_pinch();
  const int palm_body_link = s.world->bodies[s.world->body_of_link[s.robot.palm.link]].link;
  const auto& tips = s.robot.fingers;
  std::vector<MadeContact> contacts = {made(tips[2].tip_link, 2, {-0.03, 0.0, 0.01}, 5.0),
                                       made(tips[0].tip_link, 0, {0.03, 0.01, 0.01}, 5.0),
                                       made(tips[1].tip_link, 1, {0.03, -0.01, 0.01}, 5.0),
                                       made(palm_body_link, -1, {-0.02, -0.03, 0.05}, 2.0),
                                       made(palm_body_link, -1, {0.02, -0.03, 0.05}, 2.0),
                                       made(palm_body_link, -1, {0.0, 0.03, 0.05}, 2.0)};
  // The planned palm contact (0, 0, 0.05) lies inside the triangle, 30 mm or more from each corner.
  ExecutionReport e = execution_report(s.job, closed_with(contacts), s.robot, *s.world);
  ASSERT_EQ(e.planned_distance_m.size(), 4u);
  EXPECT_NEAR(e.planned_distance_m[3], 0.0, 1e-9);
  EXPECT_TRUE(e.contacts_within_tolerance);
  // The same palm touching only along the triangle's lower edge (y = -0.03): 30 mm away.
  contacts.pop_back();
  e = execution_report(s.job, closed_with(contacts), s.robot, *s.world);
  EXPECT_NEAR(e.planned_distance_m[3], 0.03, 1e-9);
  EXPECT_FALSE(e.contacts_within_tolerance);
  // A fingertip with two points either side of its planned contact: the nearest, not the segment between.
  contacts.push_back(made(tips[0].tip_link, 0, {0.03, 0.01, 0.03}, 1.0));
  contacts[1].p_O = Eigen::Vector3d(0.03, 0.01, -0.01);
  e = execution_report(s.job, closed_with(contacts), s.robot, *s.world);
  EXPECT_NEAR(e.planned_distance_m[1], 0.02, 1e-12);
}

TEST(ExecutionReport, AProximalLinkThatTouchesIsUnplannedWithItsShareOfTheForce) {
  const PlannedGrasp s = palm_supported_pinch();
  const int proximal = link_named(s.robot.model, "f1_proximal_link");
  ASSERT_GE(proximal, 0);
  const auto& tips = s.robot.fingers;
  const TrialResult r = closed_with({made(tips[2].tip_link, 2, {-0.03, 0.0, 0.01}, 6.0),
                                     made(tips[0].tip_link, 0, {0.03, 0.01, 0.01}, 3.0),
                                     made(proximal, 0, {0.03, 0.01, 0.04}, 3.0)});
  const ExecutionReport e = execution_report(s.job, r, s.robot, *s.world);
  ASSERT_EQ(e.planned_distance_m.size(), 4u);
  EXPECT_NEAR(e.planned_distance_m[0], 0.0, 1e-12);
  EXPECT_NEAR(e.planned_distance_m[1], 0.0, 1e-12);  // F1's tip is where planned, its proximal link elsewhere
  EXPECT_TRUE(std::isinf(e.planned_distance_m[2]));   // F2 touched nothing
  EXPECT_TRUE(std::isinf(e.planned_distance_m[3]));   // nor did the palm
  EXPECT_FALSE(e.contacts_within_tolerance);
  ASSERT_EQ(e.unplanned_links, std::vector<std::string>{"f1_proximal_link"});
  EXPECT_NEAR(e.unplanned_force_share, 0.25, 1e-12);
}

TEST(ExecutionReport, EachFingersDeliveredForceIsComparedWithItsTarget) {
  PlannedGrasp s = palm_supported_pinch();
  const auto& tips = s.robot.fingers;
  s.job.grip.finger_normal_force_n = {10.0, 10.0, 0.0};  // the third finger has no target
  TrialResult r = closed_with({made(tips[0].tip_link, 0, {0.03, 0.01, 0.01}, 9.5)});
  r.grip_finger_normal_force_n = {9.5, 10.8, 3.0};
  ExecutionReport e = execution_report(s.job, r, s.robot, *s.world);
  ASSERT_EQ(e.grip_delivered_ratio.size(), 2u);
  EXPECT_NEAR(e.grip_delivered_ratio[0], 0.95, 1e-12);
  EXPECT_NEAR(e.grip_delivered_ratio[1], 1.08, 1e-12);
  EXPECT_NEAR(e.min_grip_delivered_ratio, 0.95, 1e-12);
  EXPECT_TRUE(e.grip_within_tolerance);  // both within 10%

  r.grip_finger_normal_force_n = {9.5, 5.0, 3.0};  // the second finger gives half its target
  e = execution_report(s.job, r, s.robot, *s.world);
  EXPECT_NEAR(e.min_grip_delivered_ratio, 0.5, 1e-12);
  EXPECT_FALSE(e.grip_within_tolerance);

  r.grip_finger_normal_force_n = {9.5, 11.5, 3.0};  // pressing 15% harder than asked is outside it too
  EXPECT_FALSE(execution_report(s.job, r, s.robot, *s.world).grip_within_tolerance);

  s.job.grip.finger_normal_force_n = {10.0, 10.0, 1e-9};  // a negligible target is none
  r.grip_finger_normal_force_n = {9.5, 10.8, 3.0};
  e = execution_report(s.job, r, s.robot, *s.world);
  EXPECT_EQ(e.grip_delivered_ratio.size(), 2u);
  EXPECT_TRUE(e.grip_within_tolerance);

  s.job.grip.finger_normal_force_n.clear();  // no targets: nothing to compare
  e = execution_report(s.job, r, s.robot, *s.world);
  EXPECT_TRUE(e.grip_delivered_ratio.empty());
  EXPECT_FALSE(e.grip_within_tolerance);
}

// A spherical grasp on a ball whose centre is off its frame's origin (as a scan's is): the ball rolls 40 degrees
// about its centre between the fingers while they close, so each finger touches it elsewhere in its own frame, at
// the place on the shape it was planned to touch. Pushed 6 mm instead, every contact is 6 mm off its plan; the
// same roll of a box is a real change of where it is touched.
TEST(ExecutionReport, ABallThatRolledBetweenTheFingersStillHasThemOnTheirPlannedPlaces) {
  PlannedGrasp s;
  s.robot = load_robot_description(std::string(GRASPSIM_SOURCE_DIR) +
                                   "/robots/graspsim_arm_hand/graspsim_arm_hand.yaml");
  const Eigen::Vector3d centre_O(0.02, -0.015, 0.03);
  Primitive sphere = Primitive::sphere(0.035);
  sphere.pose.translation() = centre_O;
  const auto world_for = [&](const ObjectModel& object) {
    WorldModelOptions options;
    options.X_WO = place_object_on_table(object, options.table);
    return std::make_shared<WorldModel>(make_world_model(std::make_shared<RobotModel>(s.robot.model), object, options));
  };
  s.world = world_for(make_primitive_object(sphere, "ball"));
  ASSERT_EQ(s.world->object_symmetry, WorldModel::Symmetry::full);
  // The palm above the ball, turned; three fingers 120 degrees apart round it.
  Eigen::Isometry3d X_OP = Eigen::Isometry3d::Identity();
  X_OP.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  X_OP.translation() = centre_O + Eigen::Vector3d(0.0, 0.0, 0.09);
  s.job.start.grasp.X_OP = X_OP;
  const HandPart parts[] = {HandPart::thumb, HandPart::finger1, HandPart::finger2};
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 3.0;
    Contact c;
    c.part = parts[i];
    c.position = centre_O + 0.035 * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    s.job.candidate.contacts.push_back(c);
    ContactResidual r;
    r.part = parts[i];
    s.job.pose.residuals.push_back(r);
  }
  const int finger_of_part[] = {2, 0, 1};
  // The object moved relative to the palm by X_PlanGrip (in the planned object frame): the fingers, fixed in the
  // palm, touch it at X_PlanGrip^-1 p.
  const auto moved = [&](const Eigen::Isometry3d& X_PlanGrip) {
    std::vector<MadeContact> contacts;
    for (int i = 0; i < 3; ++i) {
      const int f = finger_of_part[i];
      contacts.push_back(made(s.robot.fingers[f].tip_link, f, X_PlanGrip.inverse() * s.job.candidate.contacts[i].position, 4.0));
    }
    TrialResult r = closed_with(contacts);
    r.X_PO_grip = X_OP.inverse() * X_PlanGrip;
    return r;
  };
  Eigen::Isometry3d roll = Eigen::Isometry3d::Identity();
  roll.linear() = Eigen::AngleAxisd(40.0 * std::numbers::pi / 180.0, Eigen::Vector3d(0.2, 1.0, 0.4).normalized()).toRotationMatrix();
  roll.translation() = centre_O - roll.linear() * centre_O;  // about the centre
  const TrialResult rolled = moved(roll);
  ExecutionReport e = execution_report(s.job, rolled, s.robot, *s.world);
  ASSERT_EQ(e.planned_distance_m.size(), 3u);
  for (double d : e.planned_distance_m) EXPECT_LT(d, 1e-12);
  EXPECT_TRUE(e.contacts_within_tolerance);
  EXPECT_LT(e.object_offset_m, 1e-12);
  // The contacts did move in the ball's frame: by more than 5 mm each.
  for (int i = 0; i < 3; ++i)
    EXPECT_GT((rolled.contacts_made[i].p_O - s.job.candidate.contacts[i].position).norm(), 0.005);

  Eigen::Isometry3d push = Eigen::Isometry3d::Identity();
  push.translation() = Eigen::Vector3d(0.006, 0.0, 0.0);
  e = execution_report(s.job, moved(push), s.robot, *s.world);
  for (double d : e.planned_distance_m) EXPECT_NEAR(d, 0.006, 1e-12);
  EXPECT_NEAR(e.object_offset_m, 0.006, 1e-12);
  EXPECT_FALSE(e.contacts_within_tolerance);

  Primitive cube = Primitive::box(Eigen::Vector3d(0.035, 0.035, 0.035));
  cube.pose.translation() = centre_O;
  s.world = world_for(make_primitive_object(cube, "box"));
  e = execution_report(s.job, rolled, s.robot, *s.world);
  for (double d : e.planned_distance_m) EXPECT_GT(d, 0.005);
}

}  // namespace
}  // namespace graspsim::pipeline
