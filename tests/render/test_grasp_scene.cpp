// Grasp scenes into meshes: the robot at its link poses, the object, the overlays and their geometry.
#include "sim/render/grasp_scene.hpp"

#include <gtest/gtest.h>

#include "support/shipped_robot.hpp"

#include <algorithm>
#include <cmath>

#include "robots/hand_description.hpp"
#include "robots/kinematics.hpp"

namespace graspsim {
namespace {

const RenderItem* find_item(const RenderScene& scene, const std::string& name) {
  for (const RenderItem& item : scene.items)
    if (item.name == name) return &item;
  return nullptr;
}

GraspScene contact_scene() {
  GraspScene scene;
  scene.X_WO = Eigen::Isometry3d(Eigen::Translation3d(0.5, 0.0, 0.75));
  scene.virtual_primitive = Primitive::box(Eigen::Vector3d(0.03, 0.03, 0.05));
  ContactMark c;
  c.p_W = Eigen::Vector3d(0.47, 0.0, 0.75);
  c.n_W = Eigen::Vector3d::UnitX();
  c.friction = 0.5;
  c.part = HandPart::thumb;
  scene.planned_contacts = {c};
  c.p_W = Eigen::Vector3d(0.53, 0.0, 0.75);
  c.n_W = -Eigen::Vector3d::UnitX();
  c.part = HandPart::finger1;
  scene.planned_contacts.push_back(c);
  scene.physics_contacts = {c};
  scene.prints = {{HandPart::thumb, Eigen::Vector3d(0.47, 0, 0.75), Eigen::Vector3d(0.471, 0, 0.75)}};
  scene.table = TablePlacement{};
  return scene;
}

TEST(Compose, NamesEveryOverlayAndLeavesTheTableUnframed) {
  const ObjectModel box = make_primitive_object(Primitive::box(Eigen::Vector3d(0.03, 0.03, 0.05)));
  const RenderScene out = compose(contact_scene(), nullptr, object_surface(box));
  for (const char* name : {"object", "table", "virtual_primitive", "print/0", "ray/0", "contact/planned/0",
                           "cone/planned/0", "normal/planned/0", "contact/planned/1", "cone/planned/1",
                           "contact/physics/0", "normal/physics/0"})
    EXPECT_NE(find_item(out, name), nullptr) << name;
  EXPECT_EQ(find_item(out, "cone/physics/0"), nullptr);  // physics contacts carry no cone
  EXPECT_FALSE(find_item(out, "table")->frame);
  EXPECT_TRUE(find_item(out, "object")->frame);
  EXPECT_LT(find_item(out, "cone/planned/0")->rgba[3], 1.0);
  EXPECT_EQ(find_item(out, "contact/planned/0")->rgba, hand_part_colour(HandPart::thumb));
  EXPECT_NE(find_item(out, "contact/physics/0")->rgba, find_item(out, "contact/planned/1")->rgba);
  EXPECT_FALSE(out.border.has_value());
  // The table's top face is at the placement's height.
  double top = -1;
  for (const Eigen::Vector3d& v : find_item(out, "table")->mesh->vertices) top = std::max(top, v.z());
  EXPECT_NEAR(top, TablePlacement{}.table_top_z, 1e-12);
}

TEST(Compose, FrictionConeHasItsApexAtTheContactAndOpensOutOfTheObjectAtAtanMu) {
  const ObjectModel box = make_primitive_object(Primitive::box(Eigen::Vector3d(0.03, 0.03, 0.05)));
  const GraspScene scene = contact_scene();
  const RenderScene out = compose(scene, nullptr, object_surface(box));
  const ContactMark& c = scene.planned_contacts[0];
  const TriangleMesh& cone = *find_item(out, "cone/planned/0")->mesh;
  double widest = 0, furthest = 0;
  for (const Eigen::Vector3d& v : cone.vertices) {
    const Eigen::Vector3d d = v - c.p_W;
    const double along = -d.dot(c.n_W);  // out of the object
    EXPECT_GE(along, -1e-12);
    if (along > 1e-9) widest = std::max(widest, (d + along * c.n_W).norm() / along);
    furthest = std::max(furthest, along);
  }
  EXPECT_NEAR(widest, c.friction, 1e-9);
  EXPECT_GT(furthest, 0.0);
}

TEST(Compose, WireframeFollowsTheVirtualPrimitiveAtTheObjectPose) {
  const ObjectModel box = make_primitive_object(Primitive::box(Eigen::Vector3d(0.03, 0.03, 0.05)));
  const GraspScene scene = contact_scene();
  const RenderScene out = compose(scene, nullptr, object_surface(box));
  const TriangleMesh& wire = *find_item(out, "virtual_primitive")->mesh;
  Eigen::AlignedBox3d bounds;
  for (const Eigen::Vector3d& v : wire.vertices) bounds.extend(v);
  EXPECT_NEAR(bounds.center().x(), 0.5, 1e-9);
  EXPECT_NEAR(bounds.center().z(), 0.75, 1e-9);
  EXPECT_NEAR(bounds.sizes().z(), 0.10, 0.002);  // the edges' tubes are thin
}

TEST(Compose, OutcomeSetsTheFrameColour) {
  GraspScene scene = contact_scene();
  scene.outcome = SnapshotOutcome::dropped;
  EXPECT_EQ(compose(scene, nullptr, nullptr).border, outcome_colour(SnapshotOutcome::dropped));
  EXPECT_NE(outcome_colour(SnapshotOutcome::held), outcome_colour(SnapshotOutcome::beyond_hand_strength));
}


TEST(ShippedRobot, EveryVisualIsPlacedAtItsLinkPoseTimesItsOrigin) {
  const RobotModel& model = test::shipped_robot().model;
  const RobotAppearance appearance = robot_appearance(model);
  ASSERT_FALSE(appearance.parts.empty());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  q[test::shipped_robot().arm_q_indices()[1]] = 0.7;
  GraspScene scene;
  scene.X_WL = forward_kinematics(model, q);
  scene.touching_links = {test::shipped_robot().fingers[0].tip_link};
  const RenderScene out = compose(scene, &appearance, nullptr);
  ASSERT_EQ(out.items.size(), appearance.parts.size());
  for (std::size_t i = 0; i < out.items.size(); ++i) {
    const RobotAppearance::Part& part = appearance.parts[i];
    EXPECT_EQ(out.items[i].name, "robot/" + model.links[static_cast<std::size_t>(part.link)].name);
    EXPECT_TRUE(out.items[i].X_WM.isApprox(scene.X_WL[static_cast<std::size_t>(part.link)] * part.X_LG));
    const bool tinted = part.link == test::shipped_robot().fingers[0].tip_link;
    EXPECT_EQ(out.items[i].rgba != part.rgba, tinted) << out.items[i].name;
  }
}

TEST(ShippedRobot, CollisionShapesAreTheOtherGeometrySetAndFramingCanBeLimitedToLinks) {
  const RobotModel& model = test::shipped_robot().model;
  const RobotAppearance visual = robot_appearance(model), collision = robot_appearance(model, RobotGeometry::collision);
  std::size_t collisions = 0;
  for (const Link& link : model.links) collisions += link.collisions.size();
  EXPECT_EQ(collision.parts.size(), collisions);
  EXPECT_NE(collision.parts.front().mesh, visual.parts.front().mesh);
  GraspScene scene;
  scene.X_WL = forward_kinematics(model, Eigen::VectorXd::Zero(model.nq));
  ComposeOptions options;
  options.framed_links = {test::shipped_robot().palm.link};
  for (const RenderItem& item : compose(scene, &visual, nullptr, options).items)
    EXPECT_EQ(item.frame, item.name == "robot/" + model.links[static_cast<std::size_t>(test::shipped_robot().palm.link)].name);
}

}  // namespace
}  // namespace graspsim
