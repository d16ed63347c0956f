// The world built from models: bodies, mass properties, object resting, the hand holding still.
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "robots/kinematics.hpp"
#include "sim/shapes.hpp"
#include "test_hand.hpp"
#include "test_meshes.hpp"

namespace graspsim {
namespace {

ObjectModel box_object(const Eigen::Vector3d& half, double mass = 0.3, double mu = 0.5) {
  ObjectModel o;
  o.name = "box";
  o.primitive = Primitive::box(half);
  o.mass_kg = mass;
  o.friction = mu;
  return o;
}

// For the box of half extents {0.025, 0.04, 0.05} every test here uses.
WorldModelOptions floating_options() {
  WorldModelOptions opt;
  opt.base_mode = BaseMode::floating;
  testing::place_on_test_table(opt, box_object({0.025, 0.04, 0.05}));
  return opt;
}

TEST(ObjectPhysics, ConeComIsAQuarterUpFromTheBase) {
  ObjectModel o;
  o.primitive = Primitive::cone(0.04, 0.12);
  o.density_kg_m3 = 1000;
  const ObjectPhysics p = object_physics(o, 500, 0.3);
  EXPECT_NEAR(p.X_OC.translation().z(), -0.12 / 4, 1e-12);
  EXPECT_NEAR(p.mass, 1000 * M_PI * 0.04 * 0.04 * 0.12 / 3, 1e-9);
}

TEST(ObjectPhysics, ConcaveMeshIsDecomposedIntoSeveralConvexPieces) {
  const double a = 0.03, b = 0.01, h = 0.05;
  // A U-shaped block (a crude mug cross-section): three boxes joined, concave.
  const TriangleMesh u = testing::u_block_mesh(a, b, h);
  const SolidInertia mp = solid_inertia(u, 1.0);
  ASSERT_GT(mp.volume_m3, 0.0);
  const double expected = h * (4 * a * a - (2 * a - 2 * b) * (2 * a - b));
  EXPECT_NEAR(mp.volume_m3, expected, 1e-9);
  ObjectModel o;
  o.mesh = std::make_shared<TriangleMesh>(u);
  o.mass_kg = 0.2;
  const ObjectPhysics p = object_physics(o, 500, 0.3);
  EXPECT_GE(p.convex_pieces, 2);
}

TEST(World, ObjectRestsOnTheTableWithNoGrasp) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);  // hand far away
  auto model = std::make_shared<WorldModel>(make_world_model(robot, box_object({0.025, 0.04, 0.05}), floating_options()));
  EXPECT_NEAR(model->X_WO0.translation().z(), 0.05, 1e-12);
  World world(model, WorldStart{X_WB, {}});
  const Eigen::Isometry3d start = world.object_pose();
  for (int i = 0; i < 2000; ++i) world.step();
  const Eigen::Isometry3d end = world.object_pose();
  EXPECT_LT((end.translation() - start.translation()).norm(), 1e-3);
  EXPECT_TRUE(world.object_contacts().table_touching);
  EXPECT_EQ(world.object_contacts().hand_points, 0);
  EXPECT_LT(world.health().max_penetration_m, 1e-3);
  EXPECT_EQ(world.health().nan_steps, 0);
}

TEST(World, FloatingHandHoldsItsPoseAndFingersHoldTheirTargets) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.2, 0.1, 0.4);
  X_WB.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  auto model = std::make_shared<WorldModel>(make_world_model(robot, box_object({0.025, 0.04, 0.05}), floating_options()));
  World world(model, WorldStart{X_WB, {}});
  const testing::TestHandJoints j = testing::test_hand_joints(*robot);
  world.reset_joint(j.f1_proximal, 0.4);
  world.set_position_target(j.f1_proximal, 0.4);
  world.set_base_target(X_WB);
  const Eigen::Isometry3d palm0 = world.link_pose(robot->link_index("palm"));
  EXPECT_LT((palm0.translation() - X_WB.translation()).norm(), 1e-9);
  for (int i = 0; i < 5000; ++i) world.step();
  const Eigen::Isometry3d palm = world.link_pose(robot->link_index("palm"));
  EXPECT_LT((palm.translation() - X_WB.translation()).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(palm.linear().transpose() * X_WB.linear()).angle(), 0.01);
  EXPECT_NEAR(world.joint_position(j.f1_proximal), 0.4, 0.01);
  // Link frames follow the joints: the distal link sits `proximal` along the rotated proximal link.
  const Eigen::Isometry3d prox = world.link_pose(robot->link_index("f1_proximal"));
  const Eigen::Isometry3d dist = world.link_pose(robot->link_index("f1_distal"));
  EXPECT_NEAR((dist.translation() - prox * Eigen::Vector3d(0, 0, 0.06)).norm(), 0.0, 1e-3);
}

TEST(World, BaseTargetMovesTheHand) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  auto model = std::make_shared<WorldModel>(make_world_model(robot, box_object({0.025, 0.04, 0.05}), floating_options()));
  World world(model, WorldStart{X_WB, {}});
  Eigen::Isometry3d target = X_WB;
  target.translation() += Eigen::Vector3d(0.05, 0, 0);
  target.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  world.set_base_target(target);
  for (int i = 0; i < 1000; ++i) world.step();
  EXPECT_LT((world.base_pose().translation() - target.translation()).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(world.base_pose().linear().transpose() * target.linear()).angle(), 0.01);
}

// Without constraint rows the floating base still follows a moving target closely: a ramp of 0.15 m/s lags by
// about v dt / base_tracking_gain, and stops on the target.
TEST(World, FloatingBaseTracksAMovingTarget) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  auto model = std::make_shared<WorldModel>(make_world_model(robot, box_object({0.025, 0.04, 0.05}), floating_options()));
  World world(model, WorldStart{X_WB, {}});
  const double dt = model->physics.time_step_s, speed = 0.15;
  double worst = 0.0;
  Eigen::Isometry3d target = X_WB;
  for (int i = 0; i < 500; ++i) {
    target.translation().z() = 0.5 + speed * dt * (i + 1);
    world.set_base_target(target);
    world.step();
    if (i > 20) worst = std::max(worst, (world.base_pose().translation() - target.translation()).norm());
  }
  const double lag = speed * dt / model->physics.base_tracking_gain;
  EXPECT_LT(worst, 1.5 * lag);
  for (int i = 0; i < 100; ++i) world.step();
  EXPECT_LT((world.base_pose().translation() - target.translation()).norm(), 1e-4);
}

// A locked joint is welded at its value: not simulated, one body fewer, its links where forward kinematics of
// that value puts them.
TEST(World, LockedJointsAreWeldedAtTheirValues) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const testing::TestHandJoints j = testing::test_hand_joints(*robot);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  WorldModelOptions options = floating_options();
  const auto free_model = make_world_model(robot, box_object({0.025, 0.04, 0.05}), options);
  options.locked_joints = {j.f1_spread, j.f2_spread};
  auto model = std::make_shared<WorldModel>(make_world_model(robot, box_object({0.025, 0.04, 0.05}), options));
  EXPECT_EQ(model->bodies.size() + 2, free_model.bodies.size());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot->nq);
  q[robot->joints[j.f1_spread].q_index] = 0.4;
  q[robot->joints[j.f2_spread].q_index] = -0.3;
  World world(model, WorldStart{X_WB, q});
  EXPECT_FALSE(world.simulated(j.f1_spread));
  EXPECT_TRUE(world.simulated(j.f1_proximal));
  world.set_base_target(X_WB);
  for (int i = 0; i < 200; ++i) world.step();
  const std::vector<Eigen::Isometry3d> X = forward_kinematics(*robot, q);
  const Eigen::Isometry3d X_WP = world.link_pose(robot->link_index("palm"));
  for (const char* name : {"f1_proximal", "f2_proximal"}) {
    const int link = robot->link_index(name);
    const Eigen::Isometry3d expected = X_WP * X[robot->link_index("palm")].inverse() * X[link];
    EXPECT_LT((world.link_pose(link).translation() - expected.translation()).norm(), 2e-3) << name;
  }
  EXPECT_THROW(make_world_model(robot, box_object({0.025, 0.04, 0.05}), [&] {
                 WorldModelOptions bad = options;
                 bad.locked_joints = {static_cast<int>(robot->joints.size())};
                 return bad;
               }()),
               std::invalid_argument);
  // Locked joints need their values.
  EXPECT_THROW(World(model, WorldStart{X_WB, {}}), std::invalid_argument);
}

// One model serves trials that start differently: each World shows its own start, the floating base where the
// start puts it and the locked spread joints' links at the start's values, exactly as forward kinematics of them.
TEST(World, OneModelServesWorldsWithDifferentStarts) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const testing::TestHandJoints j = testing::test_hand_joints(*robot);
  WorldModelOptions options = floating_options();
  options.locked_joints = {j.f1_spread, j.f2_spread};
  const auto model = std::make_shared<const WorldModel>(make_world_model(robot, box_object({0.025, 0.04, 0.05}), options));
  const int palm = robot->link_index("palm");
  struct Case {
    Eigen::Vector3d p_WB;
    double yaw, f1_spread, f2_spread;
  };
  for (const Case& c : {Case{{0.0, 0.0, 0.5}, 0.0, 0.4, -0.3}, Case{{0.2, -0.1, 0.4}, 0.7, -0.2, 0.5}}) {
    WorldStart start;
    start.X_WB0.translation() = c.p_WB;
    start.X_WB0.linear() = Eigen::AngleAxisd(c.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    start.q = Eigen::VectorXd::Zero(robot->nq);
    start.q[robot->joints[j.f1_spread].q_index] = c.f1_spread;
    start.q[robot->joints[j.f2_spread].q_index] = c.f2_spread;
    World world(model, start);
    EXPECT_LT((world.base_pose().translation() - c.p_WB).norm(), 1e-12);
    EXPECT_LT(Eigen::AngleAxisd(world.base_pose().linear().transpose() * start.X_WB0.linear()).angle(), 1e-9);
    const std::vector<Eigen::Isometry3d> X = forward_kinematics(*robot, start.q);
    for (const char* name : {"f1_base", "f1_proximal", "f2_base", "f2_distal"}) {
      const int link = robot->link_index(name);
      const Eigen::Isometry3d expected = start.X_WB0 * X[palm].inverse() * X[link];
      EXPECT_LT((world.link_pose(link).translation() - expected.translation()).norm(), 1e-12) << name;
      EXPECT_LT(Eigen::AngleAxisd(world.link_pose(link).linear().transpose() * expected.linear()).angle(), 1e-9) << name;
    }
    // The locked spread's link frame in its body is the joint's motion at the start's value.
    const Joint& spread = robot->joints[j.f1_spread];
    const Eigen::Isometry3d X_PB = spread.X_PJ * joint_motion(spread, c.f1_spread);
    EXPECT_LT((world.layout().X_BL[spread.child_link].matrix() - X_PB.matrix()).norm(), 1e-15);
  }
}

}  // namespace
}  // namespace graspsim
