// Real robot descriptions in Bullet: the Barrett WAM + BarrettHand from ../shared/testdata and graspsim's own arm
// and hand load and stand still under their own motors; mimic joints follow their leaders.
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <random>

#include "robots/hand_description.hpp"
#include "robots/kinematics.hpp"
#include "sim/shapes.hpp"
#include "sim/world.hpp"
#include "test_hand.hpp"

namespace graspsim {
namespace {

const std::string kWam = std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/robots/wam_bh282.yaml";
const std::string kOurs = std::string(GRASPSIM_SOURCE_DIR) + "/robots/graspsim_arm_hand/graspsim_arm_hand.yaml";

ObjectModel small_box() {
  ObjectModel o;
  o.name = "box";
  o.primitive = Primitive::box(Eigen::Vector3d(0.03, 0.03, 0.05));
  o.mass_kg = 0.3;
  return o;
}

// Holds the arm at q for `seconds`; returns the largest displacement of the palm from its start [m].
double palm_drift(const RobotDescription& d, const std::map<int, double>& q, double seconds, double effort_scale,
                  double* max_follower_error = nullptr) {
  WorldModelOptions opt;
  testing::place_on_test_table(opt, small_box(), Eigen::Vector2d(1.5, 0.0));  // out of reach
  opt.effort_scale = effort_scale;
  opt.hand_links = subtree_links(d.model, d.palm.link);
  auto model = std::make_shared<WorldModel>(make_world_model(std::make_shared<RobotModel>(d.model), small_box(), opt));
  World world(model, WorldStart{});
  for (const auto& [j, v] : q) {
    world.reset_joint(j, v);
    world.set_position_target(j, v, 0.0, 0.1);
  }
  const Eigen::Vector3d p0 = world.link_pose(d.palm.link).translation();
  double drift = 0.0, follower = 0.0;
  const int steps = static_cast<int>(seconds / model->physics.time_step_s);
  for (int i = 0; i < steps; ++i) {
    world.step();
    if (i % 50 == 0) drift = std::max(drift, (world.link_pose(d.palm.link).translation() - p0).norm());
    for (std::size_t j = 0; j < d.model.joints.size(); ++j) {
      const Joint& joint = d.model.joints[j];
      if (!joint.mimic || !world.simulated(static_cast<int>(j))) continue;
      const double expect = joint.mimic->multiplier * world.joint_position(joint.mimic->joint) + joint.mimic->offset;
      follower = std::max(follower, std::abs(world.joint_position(static_cast<int>(j)) - expect));
    }
  }
  EXPECT_EQ(world.health().nan_steps, 0);
  if (max_follower_error) *max_follower_error = follower;
  return drift;
}

// Bullet's link frames after reset_joint equal forward kinematics of the same q (every link, random q).
double max_fk_mismatch(const RobotDescription& d) {
  WorldModelOptions opt;
  testing::place_on_test_table(opt, small_box(), Eigen::Vector2d(1.5, 0.0));
  auto robot = std::make_shared<RobotModel>(d.model);
  auto model = std::make_shared<WorldModel>(make_world_model(robot, small_box(), opt));
  World world(model, WorldStart{});
  std::mt19937_64 rng(7);
  const Eigen::VectorXd q = random_configuration(d.model, rng);
  for (std::size_t j = 0; j < d.model.joints.size(); ++j)
    if (world.simulated(static_cast<int>(j)) && !d.model.joints[j].mimic) world.reset_joint(static_cast<int>(j), q[d.model.joints[j].q_index]);
  const std::vector<Eigen::Isometry3d> X = forward_kinematics(d.model, expand_mimic(d.model, q));
  double worst = 0.0;
  for (std::size_t l = 0; l < d.model.links.size(); ++l) {
    const Eigen::Isometry3d Xb = world.link_pose(static_cast<int>(l));
    worst = std::max(worst, (Xb.translation() - X[l].translation()).norm());
    worst = std::max(worst, Eigen::AngleAxisd(Xb.linear().transpose() * X[l].linear()).angle() * 0.1);
  }
  return worst;
}

TEST(Robots, BulletLinkFramesMatchForwardKinematics) {
  EXPECT_LT(max_fk_mismatch(load_robot_description(kOurs)), 1e-9);
  if (std::filesystem::exists(std::string(GRASPSIM_TESTDATA_DIR) + "/robots/barrett_wam_bh282/wam_bh282.urdf")) {
    EXPECT_LT(max_fk_mismatch(load_robot_description(kWam)), 1e-9);
  }
}

TEST(Robots, WamAndBarrettHandStandStillUnderTheirOwnMotors) {
  if (!std::filesystem::exists(std::string(GRASPSIM_TESTDATA_DIR) + "/robots/barrett_wam_bh282/wam_bh282.urdf"))
    GTEST_SKIP() << "testdata absent";
  const RobotDescription d = load_robot_description(kWam);
  std::map<int, double> q;
  // A reaching posture (shoulder and elbow bent, so gravity loads the motors), the hand half closed.
  const double arm[7] = {std::numbers::pi, 0.6, 0.0, 1.6, 0.0, 0.6, 0.0};
  for (int i = 0; i < 7; ++i) q[d.arm_joints[i]] = arm[i];
  q[d.model.joint_index("/j01")] = 0.8;
  q[d.model.joint_index("/j11")] = 0.8;
  q[d.model.joint_index("/j21")] = 0.8;
  q[d.model.joint_index("/j00")] = 0.5;
  double follower = 0.0;
  // The URDF's arm efforts (1.8 N m and less) cannot carry the arm bent; the real WAM's are tens of N m.
  const double drift = palm_drift(d, q, 5.0, 40.0, &follower);
  EXPECT_LT(drift, 1e-3);
  EXPECT_LT(follower, 0.01);  // spread /j10 and the distal joints follow their leaders through the gears
  RecordProperty("drift_m", std::to_string(drift));
  RecordProperty("follower_error_rad", std::to_string(follower));
  RecordProperty("drift_with_urdf_efforts_m", std::to_string(palm_drift(d, q, 1.0, 1.0)));
}

// The 11-joint test hand mounted on the 6-DOF test arm by composition: the couplings only its description declares
// (a mirrored scissor spread, middle phalanges at 0.6 x their proximal ones) hold in Bullet as URDF mimics do.
TEST(Robots, CoupledFollowersOfAComposedRobotFollowTheirLeaders) {
  const RobotDescription d =
      load_robot_description(std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/robots/arm6_wild_hand.yaml");
  EXPECT_LT(max_fk_mismatch(d), 1e-9);
  std::map<int, double> q;
  const double arm[6] = {0.0, 0.5, 1.2, 0.0, 0.8, 0.0};
  for (int i = 0; i < 6; ++i) q[d.arm_joints[i]] = arm[i];
  q[d.model.joint_index("f1_spread")] = 0.15;
  q[d.model.joint_index("f1_proximal")] = 0.8;
  q[d.model.joint_index("f2_proximal")] = 0.6;
  q[d.model.joint_index("t_proximal")] = 0.4;
  double follower = 0.0;
  const double drift = palm_drift(d, q, 2.0, 1.0, &follower);
  EXPECT_LT(drift, 2e-3);
  EXPECT_LT(follower, 0.02);  // over every step, the arm settling under gravity included (about 1 degree)
  RecordProperty("follower_error_rad", std::to_string(follower));
}

TEST(Robots, GraspsimArmAndHandStandStillUnderTheirOwnMotors) {
  const RobotDescription d = load_robot_description(kOurs);
  std::map<int, double> q;
  const double arm[7] = {0.0, 0.6, 0.0, 1.6, 0.0, 0.9, 0.0};
  for (std::size_t i = 0; i < d.arm_joints.size() && i < 7; ++i) q[d.arm_joints[i]] = arm[i];
  const double drift = palm_drift(d, q, 5.0, 1.0);
  EXPECT_LT(drift, 1e-3);
}

}  // namespace
}  // namespace graspsim

namespace graspsim {
namespace {

// graspsim's phalanges are written to URDF as a cylinder between two spheres; in Bullet each is one capsule, and
// the pads' token colliders (inside the distal phalanx) are gone. The distal phalanx also carries its pad: a
// convex cap whose pole lies on the pad point's normal just proud of the capsule, so that a finger lying along a
// face touches it there rather than at whichever end of the capsule is lower.
TEST(Robots, GraspsimPhalangesAreCapsulesInBulletWithAPadProudOfTheDistalOne) {
  const RobotDescription d = load_robot_description(kOurs);
  WorldModelOptions opt;
  opt.hand_links = subtree_links(d.model, d.palm.link);
  testing::place_on_test_table(opt, small_box(), Eigen::Vector2d(1.5, 0.0));
  const WorldModel w = make_world_model(std::make_shared<RobotModel>(d.model), small_box(), opt);
  const BodyLayout layout = body_layout(w, WorldStart{});
  for (const FingerDescription& f : d.fingers) {
    const int tip_body = w.body_of_link[f.tip_link];
    ASSERT_GE(tip_body, 0);
    const std::vector<SimShape>& tip = layout.bodies[tip_body].shapes;
    ASSERT_EQ(tip.size(), 2u) << f.name;
    EXPECT_EQ(tip[0].kind, SimShape::Kind::capsule) << f.name;
    ASSERT_EQ(tip[1].kind, SimShape::Kind::convex) << f.name;
    // The body's frame is the tip link's (the pad link is welded to it).
    const Eigen::Isometry3d X_LB = layout.X_BL[f.tip_link].inverse();
    const Eigen::Vector3d n = f.pad_normal.normalized();
    // Farthest along the pad normal: the capsule's side, then the cap's pole.
    const double capsule_side = -min_along(tip[0], X_LB, -n);
    const double cap_pole = -min_along(tip[1], X_LB, -n);
    EXPECT_NEAR(capsule_side, n.dot(f.pad_offset), 1e-9) << f.name;
    EXPECT_GT(cap_pole - capsule_side, 0.0003) << f.name;
    EXPECT_LT(cap_pole - capsule_side, 0.0015) << f.name;
    // The pole sits on the pad: along the finger, the cap spans the pad point and no more than its radius.
    const Eigen::Vector3d along = (Eigen::Vector3d::UnitZ() - n.z() * n).normalized();
    const double cap_low = min_along(tip[1], X_LB, along), cap_high = -min_along(tip[1], X_LB, -along);
    EXPECT_LT(cap_low, along.dot(f.pad_offset)) << f.name;
    EXPECT_GT(cap_high, along.dot(f.pad_offset)) << f.name;
    EXPECT_NEAR(0.5 * (cap_low + cap_high), along.dot(f.pad_offset), 0.0005) << f.name;
    const int proximal_body = w.bodies[tip_body].parent_body;
    ASSERT_EQ(layout.bodies[proximal_body].shapes.size(), 1u) << f.name;
    EXPECT_EQ(layout.bodies[proximal_body].shapes[0].kind, SimShape::Kind::capsule) << f.name;
  }
}

}  // namespace
}  // namespace graspsim
