// The one scene: an object whose collision frame is tilted or off its centre, whose mesh origin is anywhere, at
// any pose and table position, stands where the pipeline placed it (lowest point on the table top) and stays
// there when it settles; its mass properties do not depend on the frame its file is written in.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "objects/fit.hpp"
#include "objects/mesh.hpp"
#include "objects/scene.hpp"
#include "sim/shapes.hpp"
#include "sim/world.hpp"
#include "test_hand.hpp"
#include "test_meshes.hpp"

namespace graspsim {
namespace {

Eigen::Matrix3d rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// The file frame F of a scanned object: tilted and off the object's centre (X_FO: the object's upright,
// centred frame in the file's frame).
Eigen::Isometry3d file_frame() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rot(0.7, {1, 2, 0.5});
  X.translation() = Eigen::Vector3d(0.03, -0.08, 0.1);
  return X;
}

ObjectModel mesh_object(const Primitive& p, const Eigen::Isometry3d& X_FO, const std::string& name) {
  TriangleMesh m = primitive_mesh(p, 64);
  for (Eigen::Vector3d& v : m.vertices) v = X_FO * v;
  ObjectModel o;
  o.name = name;
  o.mesh = std::make_shared<const TriangleMesh>(std::move(m));
  o.mass_kg = 0.3;
  o.friction = 0.5;
  return o;
}

ObjectModel primitive_object(Primitive p, const Eigen::Isometry3d& X_FO, const std::string& name) {
  p.pose = X_FO * p.pose;
  ObjectModel o;
  o.name = name;
  o.primitive = p;
  o.mass_kg = 0.3;
  o.friction = 0.5;
  return o;
}

struct Case {
  std::string name;
  ObjectModel object;
  Eigen::Matrix3d R_WO;  // the object's orientation on the table
};

// Stable rests only (the settling check must not watch an object tip over or roll): upright and lying on a side.
// Not a 64-gon mesh lying down: its 3 mm side faces, rounded by the hull's 1 mm margin, let it roll a little.
std::vector<Case> cases() {
  const Eigen::Isometry3d X_FO = file_frame();
  const Eigen::Matrix3d upright = X_FO.linear().transpose();  // undoes the file's tilt
  const Eigen::Matrix3d lying = rot(std::numbers::pi / 2, Eigen::Vector3d::UnitX());
  const Primitive box = Primitive::box(Eigen::Vector3d(0.03, 0.04, 0.06));
  const Primitive can = Primitive::cylinder(0.034, 0.102);
  return {
      {"box primitive, tilted frame", primitive_object(box, X_FO, "box"), upright},
      {"box primitive, tilted frame, lying", primitive_object(box, X_FO, "box"), lying * upright},
      {"can primitive, lying", primitive_object(can, Eigen::Isometry3d::Identity(), "can"), lying},
      {"box mesh, tilted off-centre frame", mesh_object(box, X_FO, "box_mesh"), upright},
      {"box mesh, tilted off-centre frame, lying", mesh_object(box, X_FO, "box_mesh"), lying * upright},
      {"64-segment cylinder mesh, upright", mesh_object(can, Eigen::Isometry3d::Identity(), "cylinder_mesh"),
       Eigen::Matrix3d::Identity()},
      {"64-segment cylinder mesh, tilted off-centre frame", mesh_object(can, X_FO, "cylinder_mesh"), upright},
  };
}

const Eigen::Vector2d kTablePositions[] = {{0.0, 0.0}, {0.5, 0.0}, {0.3, -0.2}};

// Placed by the scene, built by the simulator, settled for 0.5 s: the lowest point is on the top (to the convex
// hull margin), the world starts the object where the scene put it, and it neither moves nor turns.
TEST(Placement, ObjectsRestOnTheTableForAnyFrameAndPoseAndSettleInPlace) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  for (const Case& c : cases()) {
    for (const Eigen::Vector2d& xy : kTablePositions) {
      SCOPED_TRACE(c.name + " at [" + std::to_string(xy.x()) + ", " + std::to_string(xy.y()) + "]");
      WorldModelOptions opt;
      opt.base_mode = BaseMode::floating;
      testing::place_on_test_table(opt, c.object, xy, c.R_WO);
      auto model = std::make_shared<const WorldModel>(make_world_model(robot, c.object, opt));
      EXPECT_LT(std::abs(model->object_rest_gap_m), 1e-3);
      EXPECT_LT(std::abs(object_lowest_z(*model, model->X_WO0) - 0.0), 1e-3);
      EXPECT_LT((model->X_WO0.translation().head<2>() - xy).norm(), 1e-12);
      Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
      X_WB.translation() = Eigen::Vector3d(xy.x(), xy.y(), 0.6);  // the hand well clear of the object
      World world(model, WorldStart{X_WB, {}});
      world.set_base_target(X_WB);
      const Eigen::Isometry3d start = world.object_pose();
      EXPECT_LT((start.translation() - opt.X_WO.translation()).norm(), 1e-9);
      const int steps = static_cast<int>(0.5 / model->physics.time_step_s);
      for (int i = 0; i < steps; ++i) world.step();
      const Eigen::Isometry3d end = world.object_pose();
      EXPECT_LT((end.translation() - start.translation()).norm(), 2e-3);
      EXPECT_LT(Eigen::AngleAxisd(start.linear().transpose() * end.linear()).angle() * 180 / std::numbers::pi, 1.0);
      EXPECT_LT(world.health().max_penetration_m, 2e-3);
      EXPECT_TRUE(world.object_contacts().table_touching);
      EXPECT_EQ(world.health().nan_steps, 0);
    }
  }
}

// A faceted ball put down on its lowest vertex, or a 64-gon can lying on its side, tips onto a face; on a table
// without rolling resistance it then rolls on, for centimetres, and the hand arrives where the object no longer
// is. The table's rolling resistance (1 mm x mu) lets it tip onto a face (a few millimetres) and stops it there.
TEST(Placement, FacetedRoundObjectsComeToRestWhereTheyWerePut) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const Eigen::Isometry3d X_FO = file_frame();
  const Eigen::Matrix3d upright = X_FO.linear().transpose();
  const Eigen::Matrix3d lying = rot(std::numbers::pi / 2, Eigen::Vector3d::UnitX());
  const ObjectModel ball = mesh_object(Primitive::sphere(0.035), X_FO, "ball_mesh");
  const ObjectModel can = mesh_object(Primitive::cylinder(0.034, 0.102), X_FO, "can_mesh");
  const Eigen::Vector3d centre_O = X_FO.translation();  // of both meshes, in their object frame
  struct Motion {
    double total_m = 0.0;  // centre displacement over 1.5 s
    double late_m = 0.0;   // of which in its last 0.5 s
  };
  auto settle = [&](const ObjectModel& o, const Eigen::Matrix3d& R_WO, double rolling_resistance_m) {
    WorldModelOptions opt;
    opt.base_mode = BaseMode::floating;
    opt.table_rolling_friction_m = rolling_resistance_m;
    testing::place_on_test_table(opt, o, Eigen::Vector2d(0.5, 0.0), R_WO);
    auto model = std::make_shared<const WorldModel>(make_world_model(robot, o, opt));
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.translation() = Eigen::Vector3d(0.5, 0.0, 0.6);
    World world(model, WorldStart{X_WB, {}});
    world.set_base_target(X_WB);
    const int steps = static_cast<int>(0.5 / model->physics.time_step_s);
    const Eigen::Vector3d start = world.object_pose() * centre_O;
    for (int i = 0; i < 2 * steps; ++i) world.step();
    const Eigen::Vector3d at_1s = world.object_pose() * centre_O;
    for (int i = 0; i < steps; ++i) world.step();
    const Eigen::Vector3d end = world.object_pose() * centre_O;
    return Motion{(end - start).norm(), (end - at_1s).norm()};
  };
  const double resistance = WorldModelOptions{}.table_rolling_friction_m;
  ASSERT_GT(resistance, 0.0);
  double latest_without = 0.0;
  for (int k = 0; k < 6; ++k) {
    const Eigen::Matrix3d R_WO = rot(0.4 + 0.9 * k, {std::sin(k + 1.0), std::cos(2.0 * k), 0.7}) * upright;
    SCOPED_TRACE("orientation " + std::to_string(k));
    const Motion with = settle(ball, R_WO, resistance);
    EXPECT_LT(with.total_m, 0.01);
    EXPECT_LT(with.late_m, 1e-4);
    latest_without = std::max(latest_without, settle(ball, R_WO, 0.0).late_m);
  }
  const Motion can_motion = settle(can, lying * upright, resistance);
  EXPECT_LT(can_motion.total_m, 0.01);
  EXPECT_LT(can_motion.late_m, 1e-4);
  // Without it, a ball is still rolling after a second.
  EXPECT_GT(latest_without, 2e-3);
}

// A mesh that is a sphere or a cylinder (in any file frame) does not show rotations about its centre or axis, as
// the primitive would not: the trial does not count them as the object turning in the hand. A sphere with one
// vertex pushed out by 5% of its radius, a box and a mug-like U block show every rotation.
TEST(Placement, MeshesThatAreSpheresOrCylindersKeepTheirSymmetry) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const Eigen::Isometry3d X_FO = file_frame();
  const Eigen::Matrix3d upright = X_FO.linear().transpose();
  auto symmetry_of = [&](ObjectModel o) {
    o.virtual_primitive = fit_best_primitive(*o.mesh).best;
    WorldModelOptions opt;
    opt.base_mode = BaseMode::floating;
    testing::place_on_test_table(opt, o, Eigen::Vector2d(0.6, 0.0), upright);
    const WorldModel model = make_world_model(robot, o, opt);
    return std::make_pair(model.object_symmetry, model.object_axis_O);
  };
  const ObjectModel ball = mesh_object(Primitive::sphere(0.04), X_FO, "ball_mesh");
  EXPECT_EQ(symmetry_of(ball).first, WorldModel::Symmetry::full);
  const auto [can_symmetry, can_axis_O] = symmetry_of(mesh_object(Primitive::cylinder(0.034, 0.102), X_FO, "can_mesh"));
  EXPECT_EQ(can_symmetry, WorldModel::Symmetry::axial);
  EXPECT_GT(std::abs(can_axis_O.dot(X_FO.linear().col(2))), 1.0 - 1e-6);  // the file frame's z, the can's axis

  ObjectModel lumpy = ball;
  TriangleMesh bumped = *ball.mesh;
  const Eigen::Vector3d centre = X_FO.translation();
  bumped.vertices[bumped.vertices.size() / 2] = centre + 1.05 * (bumped.vertices[bumped.vertices.size() / 2] - centre);
  lumpy.mesh = std::make_shared<const TriangleMesh>(std::move(bumped));
  EXPECT_EQ(symmetry_of(lumpy).first, WorldModel::Symmetry::none);
  EXPECT_EQ(symmetry_of(mesh_object(Primitive::box(Eigen::Vector3d(0.03, 0.04, 0.06)), X_FO, "box_mesh")).first,
            WorldModel::Symmetry::none);
  ObjectModel u;
  u.name = "u_block";
  u.mesh = std::make_shared<const TriangleMesh>(testing::u_block_mesh());
  u.mass_kg = 0.3;
  EXPECT_EQ(symmetry_of(u).first, WorldModel::Symmetry::none);
}

// What a turn of the object shows: nothing of a sphere's, the tilt (not the twist about the axis) of a can's, all
// of a box's; the centre that slip is measured at is the sphere's centre, a point on the can's axis, the box's
// centre of mass, wherever the file put the object frame's origin.
TEST(Placement, ASpheresTurnIsUnseenACansTwistIsUnseenABoxsTurnIsSeen) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const Eigen::Isometry3d X_FO = file_frame();
  auto model_of = [&](ObjectModel o) {
    if (o.mesh) o.virtual_primitive = fit_best_primitive(*o.mesh).best;
    WorldModelOptions opt;
    opt.base_mode = BaseMode::floating;
    testing::place_on_test_table(opt, o, Eigen::Vector2d(0.6, 0.0), X_FO.linear().transpose());
    return make_world_model(robot, o, opt);
  };
  const Eigen::Vector3d centre_O = X_FO.translation();
  const Eigen::Vector3d axis_O = X_FO.linear().col(2);
  const Eigen::Vector3d across_O = X_FO.linear().col(0);
  const Eigen::Matrix3d twist = rot(0.6, axis_O), tilt = rot(0.25, across_O);

  const WorldModel ball = model_of(mesh_object(Primitive::sphere(0.04), X_FO, "ball_mesh"));
  EXPECT_LT((ball.object_center_O - centre_O).norm(), 1e-4);
  EXPECT_LT((unseen_rotation(ball, tilt * twist) - tilt * twist).norm(), 1e-12);

  const WorldModel can = model_of(mesh_object(Primitive::cylinder(0.034, 0.102), X_FO, "can_mesh"));
  const Eigen::Vector3d off_axis = can.object_center_O - centre_O;
  EXPECT_LT((off_axis - off_axis.dot(axis_O) * axis_O).norm(), 1e-4);
  EXPECT_LT((unseen_rotation(can, tilt * twist) - twist).norm(), 1e-9);
  EXPECT_LT((unseen_rotation(can, tilt) - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  // A half turn across the axis has no twist in it.
  EXPECT_LT((unseen_rotation(can, rot(std::numbers::pi, across_O)) - Eigen::Matrix3d::Identity()).norm(), 1e-9);

  const WorldModel box = model_of(primitive_object(Primitive::box(Eigen::Vector3d(0.03, 0.04, 0.06)), X_FO, "box"));
  EXPECT_LT((box.object_center_O - box.X_OC.translation()).norm(), 1e-12);
  EXPECT_LT((box.object_center_O - centre_O).norm(), 1e-9);
  EXPECT_LT((unseen_rotation(box, tilt * twist) - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

// A pose that leaves the object floating or sunk is reported, not silently corrected.
TEST(Placement, AnObjectNotOnTheTableTopIsReported) {
  auto robot = std::make_shared<RobotModel>(testing::make_test_hand());
  const ObjectModel box = primitive_object(Primitive::box(Eigen::Vector3d(0.03, 0.04, 0.06)), file_frame(), "box");
  WorldModelOptions opt;
  testing::place_on_test_table(opt, box, Eigen::Vector2d(0.5, 0.0), file_frame().linear().transpose());
  opt.base_mode = BaseMode::floating;
  for (double dz : {0.01, -0.01}) {
    WorldModelOptions off = opt;
    off.X_WO.translation().z() += dz;
    EXPECT_THROW(make_world_model(robot, box, off), std::invalid_argument) << dz;
  }
}

// The support of a posed shape: a box tilted about x by 90 degrees and standing off the origin has its lowest
// point at its centre's height minus its y half extent.
TEST(Placement, MinAlongUsesTheWorldDirectionForTheShapeOrigin) {
  SimShape box;
  box.kind = SimShape::Kind::box;
  box.half_extents = Eigen::Vector3d(0.01, 0.02, 0.03);
  box.X_FS.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
  box.X_FS.linear() = rot(std::numbers::pi / 2, Eigen::Vector3d::UnitX());
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();
  X_WF.translation() = Eigen::Vector3d(0.5, 0.0, 0.7);
  X_WF.linear() = rot(std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
  // The box centre in W: X_WF * (0.1, 0.2, 0.3) = (0.5 - 0.2, 0.1, 1.0); its z extent in W is its y half extent.
  EXPECT_NEAR(min_along(box, X_WF, Eigen::Vector3d::UnitZ()), 1.0 - 0.02, 1e-12);
  EXPECT_NEAR(min_along(box, X_WF, Eigen::Vector3d::UnitX()), 0.3 - 0.03, 1e-12);
}

// Mass properties do not depend on the frame a mesh file is written in: the centre of mass is the centre moved
// by the file frame, the principal moments are the solid's, and the collider sits where the mesh is.
TEST(Placement, MassPropertiesFollowTheMeshFrame) {
  const Primitive box = Primitive::box(Eigen::Vector3d(0.03, 0.04, 0.06));
  const ObjectPhysics centred = object_physics(mesh_object(box, Eigen::Isometry3d::Identity(), "a"), 500, 0.3);
  const ObjectPhysics moved = object_physics(mesh_object(box, file_frame(), "b"), 500, 0.3);
  EXPECT_NEAR(moved.mass, 0.3, 1e-12);
  EXPECT_LT((moved.X_OC.translation() - file_frame().translation()).norm(), 1e-9);
  Eigen::Vector3d a = centred.inertia, b = moved.inertia;
  std::sort(a.data(), a.data() + 3);
  std::sort(b.data(), b.data() + 3);
  EXPECT_LT((a - b).norm(), 1e-9 * a.norm());
  const double m = 0.3;
  EXPECT_NEAR(a[0], m / 3 * (0.03 * 0.03 + 0.04 * 0.04), 1e-9);  // (m/12)(w^2 + d^2), full widths
  // The collider's extent along the file's tilted z axis is the box's height.
  const Eigen::Vector3d z_O = file_frame().linear().col(2);
  double lo = 1e9, hi = -1e9;
  for (const SimShape& s : moved.shapes)
    for (const Eigen::Vector3d& p : s.points) {
      const double h = z_O.dot(moved.X_OC * p);
      lo = std::min(lo, h), hi = std::max(hi, h);
    }
  EXPECT_NEAR(hi - lo, 0.12, 1e-6);  // the hull computer rounds to a fraction of a micrometre
}

}  // namespace
}  // namespace graspsim
