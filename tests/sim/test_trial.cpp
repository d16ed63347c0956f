// Grasp trials in physics: what is held, what drops, what slips.
#include "sim/trial.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "robots/kinematics.hpp"
#include "test_hand.hpp"


namespace graspsim {
namespace {

ObjectModel box_object(const Eigen::Vector3d& half, double mass = 0.3) {
  ObjectModel o;
  o.name = "box";
  o.primitive = Primitive::box(half);
  o.mass_kg = mass;
  return o;
}

ObjectModel sphere_object(double r, double mass = 0.2) {
  ObjectModel o;
  o.name = "sphere";
  o.primitive = Primitive::sphere(r);
  o.mass_kg = mass;
  return o;
}

// A floating-hand world and the trial's start: the hand at the pre-grasp above the object.
struct FloatingWorld {
  std::shared_ptr<const WorldModel> model;
  WorldStart start;
};

FloatingWorld floating_world(std::shared_ptr<const RobotModel> robot, const ObjectModel& object, double mu,
                             const TrialGrasp& g, double table_friction = 1.0) {
  WorldModelOptions opt;
  opt.table_friction = table_friction;
  opt.base_mode = BaseMode::floating;
  opt.object_friction = mu;
  testing::place_on_test_table(opt, object);
  FloatingWorld w;
  w.model = std::make_shared<const WorldModel>(make_world_model(robot, object, opt));
  w.start.X_WB0 = w.model->X_WO0 * g.X_OP;
  w.start.X_WB0.translation() += Eigen::Vector3d(0, 0, 0.06);
  return w;
}

void print(const char* name, const TrialResult& r) {
  std::cout << name << ": lift " << r.held_after_lift << " gravity " << r.held_after_gravity << " shake "
            << r.held_after_shake << " slip " << r.slip_m << " rot " << r.rotation_deg << " pen " << r.max_penetration_m
            << " drop " << r.drop_reason << " at " << r.drop_time_s << " lift_m " << r.object_lift_m << " sim "
            << r.sim_time_s << "\n";
  for (const auto& p : r.phases)
    std::cout << "  " << p.name << " held " << p.held << " links " << p.hand_links_touching << " pts " << p.contact_points
              << " F " << p.contact_force_n << " slip " << p.slip_m << " rot " << p.rotation_deg << "\n";
}

TEST(Trial, ForceClosurePinchOnABoxIsHeldThroughEveryPhase) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  TrialGrasp g = testing::top_grasp(*robot, 0.10);
  g.torque_lever_m = 0.01;  // torque probes of 0.03 N m about the palm axes
  const FloatingWorld w = floating_world(robot, box_object({0.025, 0.04, 0.05}), 0.5, g);
  const TrialResult r = run_trial(w.model, w.start, g, TrialSettings{});
  print("pinch", r);
  EXPECT_TRUE(r.held_after_lift);
  EXPECT_TRUE(r.held_after_gravity);
  EXPECT_TRUE(r.held_after_torque);
  EXPECT_TRUE(r.held_after_shake);
  EXPECT_TRUE(r.ended_phase.empty());
  for (const PhaseObservation& p : r.phases) EXPECT_EQ(p.ran, p.name != "weak_direction") << p.name;
  EXPECT_GT(r.object_lift_m, 0.13);
  EXPECT_LT(r.slip_m, 0.01);
}

// A trial whose simulation leaves its bounds ends there with the reason: a box started 2 cm inside the table is
// pushed out violently (penetration); a bound no resting object meets (scene distance 1 mm) fails at once. The
// phases after the failure did not run and nothing counts as held.
TEST(Trial, PhysicsOutOfBoundsEndsTheTrialWithItsReason) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const TrialGrasp g = testing::top_grasp(*robot, 0.10);
  const ObjectModel box = box_object({0.025, 0.04, 0.05});
  {
    WorldModelOptions opt;
    opt.base_mode = BaseMode::floating;
    opt.object_friction = 0.5;
    testing::place_on_test_table(opt, box);
    opt.X_WO.translation().z() -= 0.02;
    opt.rest_tolerance_m = 0.05;
    const auto model = std::make_shared<const WorldModel>(make_world_model(robot, box, opt));
    WorldStart start;
    start.X_WB0 = model->X_WO0 * g.X_OP;
    start.X_WB0.translation() += Eigen::Vector3d(0, 0, 0.06);
    const TrialResult r = run_trial(model, start, g, TrialSettings{});
    ASSERT_TRUE(r.physics_failure.has_value());
    EXPECT_EQ(r.physics_failure->reason, "penetration");
    EXPECT_EQ(r.physics_failure->phase, "settle");
    EXPECT_GT(r.physics_failure->value, 0.01);
    EXPECT_NEAR(r.physics_failure->time_s, model->physics.time_step_s, 1e-12);
    EXPECT_FALSE(r.held_after_lift || r.held_after_gravity || r.held_after_shake);
    EXPECT_EQ(r.steps, 1);
    ASSERT_EQ(r.phases.size(), 6u);
    for (const PhaseObservation& p : r.phases) EXPECT_FALSE(p.ran || p.held) << p.name;
  }
  const FloatingWorld w = floating_world(robot, box, 0.5, g);
  TrialSettings ts;
  ts.failure_scene_distance_m = 0.001;
  const TrialResult r = run_trial(w.model, w.start, g, ts);
  ASSERT_TRUE(r.physics_failure.has_value());
  EXPECT_EQ(r.physics_failure->reason, "out_of_scene");
  EXPECT_FALSE(r.held_after_shake);
  // The same grasp within the default bounds is held, with no failure.
  const TrialResult ok = run_trial(w.model, w.start, g, TrialSettings{});
  EXPECT_FALSE(ok.physics_failure.has_value());
  EXPECT_TRUE(ok.held_after_shake);
}

// The grip holds the box where it was closed on when the table goes away (the fingers close along their opening
// path, then push as springs whose preloads balance on the object); without balancing every closing joint pushes
// with the same share of its effort limit.
TEST(Trial, GripKeepsTheObjectInPlaceWhenLifted) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const TrialGrasp g = testing::top_grasp(*robot, 0.10);
  const FloatingWorld w = floating_world(robot, box_object({0.025, 0.04, 0.05}), 0.5, g);
  const testing::TestHandJoints j = testing::test_hand_joints(*robot);
  TrialSettings settings;
  settings.gravity_test = settings.shake_test = false;
  const TrialResult balanced = run_trial(w.model, w.start, g, settings);
  print("balanced", balanced);
  ASSERT_TRUE(balanced.held_after_lift);
  EXPECT_LT(balanced.phases.at(1).slip_m, 0.001);
  EXPECT_LT(balanced.phases.at(1).rotation_deg, 1.0);
  // The most loaded closing joint pushes with exactly the grip effort, no joint with more.
  double most = 0.0;
  for (std::size_t joint = 0; joint < balanced.grip_torque.size(); ++joint) {
    if (g.closing_sign[joint] == 0) continue;  // not a gripping joint
    const double torque = balanced.grip_torque[joint];
    const double share = std::abs(torque) / (settings.grip_effort_fraction * w.model->joint_effort[joint]);
    EXPECT_LE(share, 1.0 + 1e-9);
    most = std::max(most, share);
  }
  EXPECT_NEAR(most, 1.0, 1e-9);
  settings.balanced_grip = false;
  const TrialResult plain = run_trial(w.model, w.start, g, settings);
  for (int joint : {j.f1_proximal, j.f1_distal, j.thumb_proximal, j.thumb_distal})
    EXPECT_NEAR(plain.grip_torque.at(joint), settings.grip_effort_fraction * w.model->joint_effort[joint], 1e-12);
  EXPECT_TRUE(plain.held_after_lift);
}

TEST(Trial, SphericalGraspOnASphereIsHeldThroughLiftGravityAndShake) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand(0.045, 0.035));
  const TrialGrasp g = testing::top_grasp(*robot, 0.07, 0.51, 0.0, 0.5);
  const FloatingWorld w = floating_world(robot, sphere_object(0.04), 0.5, g);
  const TrialResult r = run_trial(w.model, w.start, g, TrialSettings{});
  print("spherical", r);
  EXPECT_TRUE(r.held_after_lift);
  EXPECT_TRUE(r.held_after_gravity);
  EXPECT_TRUE(r.held_after_shake);
  EXPECT_GT(r.object_lift_m, 0.13);
}

TEST(Trial, CrisscrossedPinchDropsOrTwistsOut) {
  // The palm turned about the vertical over a long box: the thumb meets one face and the fingers the opposite
  // face further along it, the line between them outside the friction cones (paper Table 1, first case).
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const TrialGrasp g = testing::top_grasp(*robot, 0.10, 0.0, 0.0, 0.0, 0.7);
  // A grippy table keeps the box from turning into line with the fingers while they close on it.
  const FloatingWorld w = floating_world(robot, box_object({0.025, 0.08, 0.05}), 0.5, g, 6.0);
  const TrialResult r = run_trial(w.model, w.start, g, TrialSettings{});
  print("crisscross", r);
  EXPECT_FALSE(r.held_after_shake);
  EXPECT_TRUE(r.drop_reason == "rotation" || r.drop_reason == "slip" || r.drop_reason == "table" ||
              r.drop_reason == "contacts") << r.drop_reason;
}

TEST(Trial, LowFrictionPinchSlipsAndHighFrictionPinchHolds) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const TrialGrasp g = testing::top_grasp(*robot, 0.10);
  const FloatingWorld w_slippery = floating_world(robot, box_object({0.025, 0.04, 0.05}), 0.05, g);
  const TrialResult slippery = run_trial(w_slippery.model, w_slippery.start, g, TrialSettings{});
  print("mu 0.05", slippery);
  EXPECT_FALSE(slippery.held_after_shake);
  const FloatingWorld w_grippy = floating_world(robot, box_object({0.025, 0.04, 0.05}), 1.0, g);
  const TrialResult grippy = run_trial(w_grippy.model, w_grippy.start, g, TrialSettings{});
  print("mu 1", grippy);
  EXPECT_TRUE(grippy.held_after_shake);
  EXPECT_LT(grippy.slip_m, 0.01);
}

TEST(Trial, LiftingTheEmptyHandLiftsNothing) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  TrialGrasp g = testing::top_grasp(*robot, 0.10);
  g.X_OP.translation().x() += 0.25;  // beside the object
  const FloatingWorld w = floating_world(robot, box_object({0.025, 0.04, 0.05}), 0.5, g);
  const TrialResult r = run_trial(w.model, w.start, g, TrialSettings{});
  print("empty", r);
  EXPECT_FALSE(r.held_after_lift);
  EXPECT_EQ(r.drop_reason, "contacts");
  EXPECT_LT(std::abs(r.object_lift_m), 0.002);
}

TEST(Trial, SameInputsGiveBitIdenticalResults) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const TrialGrasp g = testing::top_grasp(*robot, 0.10);
  const FloatingWorld w = floating_world(robot, box_object({0.025, 0.04, 0.05}), 0.5, g);
  TrialSettings ts;
  ts.gravity_test = false;
  ts.hold_s = 0.5;
  const TrialResult a = run_trial(w.model, w.start, g, ts);
  const TrialResult b = run_trial(w.model, w.start, g, ts);
  EXPECT_EQ(a.slip_m, b.slip_m);
  EXPECT_EQ(a.rotation_deg, b.rotation_deg);
  EXPECT_EQ(a.max_penetration_m, b.max_penetration_m);
  EXPECT_EQ(a.steps, b.steps);
}

// One model, locked spreads, serves trials that start differently: each trial's World shows its own start (the
// floating hand where the start put it, the spread links welded at the start's values).
TEST(Trial, TrialsFromOneModelStartFromTheirOwnStarts) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const testing::TestHandJoints j = testing::test_hand_joints(*robot);
  WorldModelOptions opt;
  opt.base_mode = BaseMode::floating;
  testing::place_on_test_table(opt, box_object({0.025, 0.04, 0.05}));
  opt.locked_joints = spread_joints(testing::top_grasp(*robot, 0.10), *robot);
  ASSERT_EQ(opt.locked_joints, (std::vector<int>{j.f1_spread, j.f2_spread}));
  const auto model = std::make_shared<const WorldModel>(make_world_model(robot, box_object({0.025, 0.04, 0.05}), opt));
  const int palm = robot->link_index("palm"), f1_base = robot->link_index("f1_base");
  for (const auto& [spread, rise] : {std::pair{0.0, 0.06}, std::pair{0.15, 0.09}}) {
    const TrialGrasp g = testing::top_grasp(*robot, 0.10, spread);
    WorldStart start;
    start.X_WB0 = model->X_WO0 * g.X_OP;
    start.X_WB0.translation().z() += rise;
    start.q = g.q;
    TrialSettings ts;
    ts.gravity_test = ts.shake_test = false;
    ts.hold_s = 0.2;
    bool checked = false;
    ts.on_step = [&](const World& w, const std::string&, const Eigen::Isometry3d&) {
      if (checked) return;
      checked = true;
      EXPECT_FALSE(w.simulated(j.f1_spread));
      const std::vector<Eigen::Isometry3d> X = forward_kinematics(*robot, start.q);
      const Eigen::Isometry3d expected = X[palm].inverse() * X[f1_base];
      const Eigen::Isometry3d shown = w.link_pose(palm).inverse() * w.link_pose(f1_base);
      EXPECT_LT((shown.translation() - expected.translation()).norm(), 1e-9) << spread;
      EXPECT_LT(Eigen::AngleAxisd(shown.linear().transpose() * expected.linear()).angle(), 1e-9) << spread;
      // One step from its start the base has removed base_tracking_gain of its distance to the pre-grasp
      // (0.06 m above the grasp), as its start set it.
      const double moved = (w.base_pose().translation() - start.X_WB0.translation()).norm();
      EXPECT_NEAR(moved, model->physics.base_tracking_gain * std::abs(rise - g.pre_grasp_distance_m), 1e-3) << spread;
    };
    const TrialResult r = run_trial(model, start, g, ts);
    EXPECT_TRUE(checked);
    EXPECT_GT(r.steps, 0);
  }
}

}  // namespace
}  // namespace graspsim
