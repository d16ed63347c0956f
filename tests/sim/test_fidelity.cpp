// Physics that can confirm force closure: the force-controlled grip delivers its targets, the simulator's
// friction holds up to its analytic limit and no further, the torque probes and the shake are what they say.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sim/trial.hpp"
#include "sim/world.hpp"
#include "test_hand.hpp"

namespace graspsim {
namespace {

ObjectModel box_object(const Eigen::Vector3d& half, double mass) {
  ObjectModel o;
  o.name = "box";
  o.primitive = Primitive::box(half);
  o.mass_kg = mass;
  return o;
}

// The test hand's top pinch on a box (thumb against two fingers), gripped by balanced springs. Its box-shaped
// links meet the box face to face, so the normal forces they make are measured, not assumed.
TrialGrasp pinch(const RobotModel& robot) { return testing::top_grasp(robot, 0.10); }

struct FloatingScene {
  std::shared_ptr<const WorldModel> model;
  WorldStart start;
};

FloatingScene floating(std::shared_ptr<const RobotModel> robot, const ObjectModel& object, double mu, const TrialGrasp& g) {
  WorldModelOptions opt;
  opt.base_mode = BaseMode::floating;
  opt.object_friction = mu;
  opt.locked_joints = spread_joints(g, *robot);
  testing::place_on_test_table(opt, object);
  FloatingScene s;
  s.model = std::make_shared<const WorldModel>(make_world_model(robot, object, opt));
  s.start.X_WB0 = s.model->X_WO0 * g.X_OP;
  s.start.X_WB0.translation() += Eigen::Vector3d(0, 0, 0.06);
  s.start.q = g.q;
  return s;
}

// Short phases: what these tests measure does not need the full protocol.
TrialSettings quick() {
  TrialSettings ts;
  ts.hold_s = 0.3;
  ts.gravity_test = false;
  ts.torque_test = false;
  ts.shake_test = false;
  return ts;
}

// Along the finger row (the palm's y axis, in the plane of both gripped faces) the load through the centre of
// mass is held by friction alone, up to mu times the sum of the normal forces the fingers make (measured at the
// end of the grip). A ramped load along that axis breaks the grasp at that limit: held at 0.9x, gone at 1.1x.
TEST(Fidelity, SqueezedBoxHoldsBelowTheAnalyticFrictionLimitAndSlipsAbove) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const double mu = 0.5, mass = 0.3;
  const TrialGrasp g = pinch(*robot);
  const FloatingScene s = floating(robot, box_object({0.025, 0.04, 0.05}, mass), mu, g);
  TrialSettings ts = quick();
  ts.breakaway_test = true;
  ts.breakaway_rate_weights_per_s = 1.0;
  const TrialResult r = run_trial(s.model, s.start, g, ts);
  ASSERT_TRUE(r.held_after_shake);
  double squeeze = 0.0;
  for (const MadeContact& c : r.contacts_made) squeeze += c.normal_force_n;
  const double limit_weights = mu * squeeze / (mass * s.model->physics.gravity_mps2);
  ASSERT_FALSE(r.breakaway.empty());
  int found = 0;
  for (const BreakawayProbe& b : r.breakaway) {
    std::cout << "breakaway along " << b.direction_P.transpose() << ": " << b.breakaway_weights << " weights (limit "
              << limit_weights << ")\n";
    if (std::abs(b.direction_P.y()) < 0.5) continue;
    EXPECT_TRUE(b.gave_way);
    EXPECT_GT(b.breakaway_weights, 0.9 * limit_weights);
    EXPECT_LT(b.breakaway_weights, 1.1 * limit_weights);
    ++found;
  }
  EXPECT_EQ(found, 2) << "both directions along the finger row";
}

// A box on the table has four corner contacts, each a distance a / sqrt(2) from the vertical through its centre
// (a the side of its square base): a torque about that vertical is held up to mu m g a / sqrt(2). Bullet's
// friction rows leave an applied torque out, so World::set_object_load gives it as a velocity increment; with
// it, 0.9x the limit is held and 1.1x turns the box.
TEST(Fidelity, TorqueOnABoxOnTheTableIsHeldBelowItsFrictionCoupleAndTurnsItAbove) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const double a = 0.06, mass = 0.5, mu = 0.5;
  const ObjectModel box = box_object({a / 2, a / 2, 0.03}, mass);
  WorldModelOptions opt;
  opt.base_mode = BaseMode::floating;
  opt.object_friction = mu;
  opt.table_friction = 1.0;  // Bullet combines frictions by product: mu x 1
  testing::place_on_test_table(opt, box);
  const auto model = std::make_shared<const WorldModel>(make_world_model(robot, box, opt));
  WorldStart start;
  start.X_WB0 = model->X_WO0;
  start.X_WB0.translation() += Eigen::Vector3d(0.4, 0, 0.3);  // the hand far away
  const double limit = mu * mass * model->physics.gravity_mps2 * a / std::sqrt(2.0);
  auto turned_deg = [&](double fraction) {
    World w(model, start);
    w.set_robot_object_collision(false);
    w.set_base_target(start.X_WB0);
    for (int i = 0; i < 100; ++i) w.step();  // settle
    const Eigen::Matrix3d R0 = w.object_pose().linear();
    w.set_object_load(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, fraction * limit));
    for (int i = 0; i < 250; ++i) w.step();
    return Eigen::AngleAxisd(R0.transpose() * w.object_pose().linear()).angle() * 180.0 / 3.141592653589793;
  };
  const double held = turned_deg(0.9), turned = turned_deg(1.1);
  std::cout << "0.9x: " << held << " deg, 1.1x: " << turned << " deg\n";
  EXPECT_LT(held, 0.5);
  EXPECT_GT(turned, 5.0);
}

// A can standing on the table rests on its rim (sim/flat_patch.hpp gives four points of it; GJK alone gives one
// point a step, and the manifold gathers others only as the can rocks): a torque about its axis is held up to
// mu m g r, r the rim's radius less the 1 mm collision margin that rounds its edge. 0.9x is held, 1.1x turns it.
TEST(Fidelity, TorqueOnACanStandingOnTheTableIsHeldBelowItsRimsFrictionCoupleAndTurnsItAbove) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const double radius = 0.034, mass = 0.35, mu = 0.5;
  ObjectModel can;
  can.name = "can";
  can.primitive = Primitive::cylinder(radius, 0.102);
  can.mass_kg = mass;
  WorldModelOptions opt;
  opt.base_mode = BaseMode::floating;
  opt.object_friction = mu;
  opt.table_friction = 1.0;
  testing::place_on_test_table(opt, can);
  const auto model = std::make_shared<const WorldModel>(make_world_model(robot, can, opt));
  WorldStart start;
  start.X_WB0 = model->X_WO0;
  start.X_WB0.translation() += Eigen::Vector3d(0.4, 0, 0.3);
  const double limit = mu * mass * model->physics.gravity_mps2 * (radius - 0.001);
  auto turned_deg = [&](double fraction) {
    World w(model, start);
    w.set_robot_object_collision(false);
    w.set_base_target(start.X_WB0);
    for (int i = 0; i < 100; ++i) w.step();
    const Eigen::Vector3d x0 = w.object_pose().linear().col(0);
    w.set_object_load(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, fraction * limit));
    for (int i = 0; i < 250; ++i) w.step();
    const Eigen::Vector3d x1 = w.object_pose().linear().col(0);
    return std::atan2(x0.cross(x1).norm(), x0.dot(x1)) * 180.0 / 3.141592653589793;
  };
  const double held = turned_deg(0.9), turned = turned_deg(1.1);
  std::cout << "0.9x: " << held << " deg, 1.1x: " << turned << " deg\n";
  EXPECT_LT(held, 0.5);
  EXPECT_GT(turned, 5.0);
}

// The shake is specified by its peak accelerations; the palm's measured peaks are within 10% of them, and the
// held pinch survives it.
TEST(Fidelity, SmoothShakeReachesItsNominalPeakAccelerationsWithinTenPercent) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const TrialGrasp g = pinch(*robot);
  const FloatingScene s = floating(robot, box_object({0.025, 0.04, 0.05}, 0.3), 0.8, g);
  TrialSettings ts = quick();
  ts.shake_test = true;
  const TrialResult r = run_trial(s.model, s.start, g, ts);
  std::cout << "peaks: " << r.shake_peak_accel_mps2 << " m/s^2, " << r.shake_peak_angular_accel_radps2 << " rad/s^2\n";
  EXPECT_TRUE(r.held_after_shake);
  EXPECT_NEAR(r.shake_peak_accel_mps2, ts.shake_peak_accel_mps2, 0.1 * ts.shake_peak_accel_mps2);
  EXPECT_NEAR(r.shake_peak_angular_accel_radps2, ts.shake_peak_angular_accel_radps2,
              0.1 * ts.shake_peak_angular_accel_radps2);
}

// Torque probes about the palm axes at a small lever are held by a balanced squeeze; at a lever the friction
// couple cannot give, the grasp turns, and the record says it was the torque phase.
TEST(Fidelity, TorqueProbeBeyondTheFrictionCoupleEndsTheGraspInTheTorquePhase) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  TrialGrasp g = pinch(*robot);
  const FloatingScene s = floating(robot, box_object({0.025, 0.04, 0.05}, 0.3), 0.5, g);
  TrialSettings ts = quick();
  ts.torque_test = true;
  g.torque_lever_m = 0.002;
  const TrialResult small = run_trial(s.model, s.start, g, ts);
  EXPECT_TRUE(small.held_after_torque);
  g.torque_lever_m = 0.5;
  const TrialResult large = run_trial(s.model, s.start, g, ts);
  EXPECT_TRUE(large.held_after_lift);
  EXPECT_FALSE(large.held_after_torque);
  EXPECT_EQ(large.ended_phase, "torque");
}

// A load along a direction the grasp cannot resist drops it in its own phase.
TEST(Fidelity, WeakDirectionProbeDropsTheGraspInItsPhase) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  TrialGrasp g = pinch(*robot);
  const ObjectModel box = box_object({0.025, 0.04, 0.05}, 0.3);
  const FloatingScene s = floating(robot, box, 0.5, g);
  const double weight = 0.3 * s.model->physics.gravity_mps2;
  // Twenty weights along the approach axis pull the box out of the hand (the grip's friction limit is a few).
  g.weak_probe_O.head<3>() = 20.0 * weight * Eigen::Vector3d::UnitZ();
  const TrialResult r = run_trial(s.model, s.start, g, quick());
  EXPECT_TRUE(r.held_after_lift);
  EXPECT_FALSE(r.held_after_weak_probe);
  EXPECT_EQ(r.ended_phase, "weak_direction");
}

}  // namespace
}  // namespace graspsim
