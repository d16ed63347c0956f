#include "planner/edge_reach.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "objects/mesh.hpp"
#include "objects/object_model.hpp"
#include "planner/planning.hpp"

namespace graspsim {
namespace {

using Eigen::Vector3d;

// graspsim's hand, simplified: the straight fingers' inner surfaces 28 mm from the palm's axis, the pads reaching
// 33 mm below an edge on faces up to 60 mm beyond them.
HandGeometry measured_hand() {
  HandGeometry hand;
  hand.straight_half_width = 0.028;
  hand.edge_reach_overhang = {0.06};
  hand.edge_reach = {0.033};
  return hand;
}

Contact side_contact(HandPart part, const Vector3d& position, const Vector3d& normal) {
  Contact c;
  c.part = part;
  c.position = position;
  c.normal = normal.normalized();
  return c;
}

// A bottle of two boxes: a body 70 mm square and 100 mm tall, a neck 20 mm square and 40 mm tall on it.
ObjectModel stepped_bottle() {
  auto at_height = [](double z) { return Eigen::Isometry3d(Eigen::Translation3d(0, 0, z)); };
  TriangleMesh mesh = primitive_mesh(Primitive::box({0.035, 0.035, 0.05}, at_height(0.05)));
  const TriangleMesh neck = primitive_mesh(Primitive::box({0.01, 0.01, 0.02}, at_height(0.12)));
  const int base = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), neck.vertices.begin(), neck.vertices.end());
  for (const Eigen::Vector3i& t : neck.triangles) mesh.triangles.push_back(t + Eigen::Vector3i::Constant(base));
  return make_mesh_object(std::make_shared<const TriangleMesh>(std::move(mesh)), "stepped_bottle", PrimitiveKind::box);
}

// The box of the paper's experiments (70 x 160 x 200 mm): its faces 35 and 80 mm from the axis lie beyond the
// straight fingers, so a contact may lie as deep below the top as the pads reach past the knuckles, and no deeper.
TEST(EdgeReach, ABoxFaceBeyondTheStraightFingersIsReachedNoDeeperThanThePadsBelowTheTopEdge) {
  const Primitive box = Primitive::box({0.035, 0.08, 0.1});
  const ObjectModel object = make_primitive_object(box, "box");
  const HandGeometry hand = measured_hand();
  EXPECT_NEAR(deepest_reachable_depth(object, box, hand, 0.2), 0.033, 0.002);
  EXPECT_EQ(deepest_reachable_depth(object, box, HandGeometry{}, 0.2), std::numeric_limits<double>::infinity());
  const Vector3d in(-1, 0, 0);
  const Contact shallow = side_contact(HandPart::thumb, Vector3d(0.035, 0.0, 0.1 - 0.032), in);
  const Contact deep = side_contact(HandPart::finger1, Vector3d(0.035, 0.0, 0.1 - 0.034), in);
  EXPECT_EQ(beyond_edge_reach(object, box, std::vector<Contact>{shallow}, hand), "");
  const std::string why = beyond_edge_reach(object, box, std::vector<Contact>{shallow, deep}, hand);
  EXPECT_NE(why.find("F1 lies 34.0 mm below the surface"), std::string::npos) << why;
  // The palm's contacts (a hand from the side) and caps are not the fingers' to reach over.
  Contact palm = deep;
  palm.part = HandPart::palm;
  EXPECT_EQ(beyond_edge_reach(object, box, std::vector<Contact>{palm}, hand), "");
  const Contact cap = side_contact(HandPart::thumb, Vector3d(0.0, 0.0, -0.1), Vector3d(0, 0, 1));
  EXPECT_EQ(beyond_edge_reach(object, box, std::vector<Contact>{cap}, hand), "");
}

// A face nearer the axis than the straight fingers stand lets them pass beside the top: any depth. A hand with no
// measured reach (the planner's default) has no limit either.
TEST(EdgeReach, AFaceTheStraightFingersPassBesideIsReachedAtAnyDepth) {
  const Primitive slim = Primitive::box({0.025, 0.08, 0.1});
  const ObjectModel object = make_primitive_object(slim, "slim box");
  const Contact deep = side_contact(HandPart::finger2, Vector3d(-0.025, 0.0, -0.05), Vector3d(1, 0, 0));
  EXPECT_EQ(beyond_edge_reach(object, slim, std::vector<Contact>{deep}, measured_hand()), "");
  const Primitive box = Primitive::box({0.035, 0.08, 0.1});
  const Contact wide = side_contact(HandPart::finger2, Vector3d(-0.035, 0.0, -0.05), Vector3d(1, 0, 0));
  EXPECT_EQ(beyond_edge_reach(make_primitive_object(box, "box"), box, std::vector<Contact>{wide}, HandGeometry{}), "");
}

// On the stepped bottle the virtual primitive's top is the neck's: the edge the fingers pass over on the way to
// the body is its shoulder, 40 mm lower, and the body's contacts count their depth from there. So far below the
// top, the fingertips reach 73 mm below the neck's top on the body, and only down to the shoulder on the neck.
TEST(EdgeReach, TheEdgeIsTheRealSurfaceAboveTheContactNotTheVirtualPrimitivesTop) {
  const ObjectModel bottle = stepped_bottle();
  const Primitive& vp = bottle.virtual_primitive.primitive;
  ASSERT_EQ(vp.kind, PrimitiveKind::box);
  ASSERT_NEAR(vp.origin().z() + vp.half_extents.z(), 0.14, 0.002);
  EXPECT_NEAR(deepest_reachable_depth(bottle, vp, measured_hand(), 0.14), 0.073, 0.0025);
  auto why = [&](const Vector3d& p_O) {
    return beyond_edge_reach(bottle, vp, std::vector<Contact>{side_contact(HandPart::thumb, p_O, {-1, 0, 0})},
                             measured_hand());
  };
  EXPECT_EQ(why({0.035, 0, 0.08}), "");
  EXPECT_NE(why({0.035, 0, 0.06}), "");
  // The neck is narrower than the straight fingers stand: pinched anywhere along it.
  EXPECT_EQ(why({0.01, 0, 0.105}), "");
}

// The side contact on the real surface in direction u (virtual primitive frame) at `depth` below the primitive's top.
Contact side_contact_at(const ObjectModel& object, double depth, const Vector3d& u_P) {
  const Primitive& vp = object.virtual_primitive.primitive;
  const Vector3d u = vp.pose.linear() * u_P;
  const Vector3d axis_point = vp.origin() + (top_height(vp) - depth) * vp.axis();
  const std::optional<RayHit> hit = cast_ray(object, Ray{axis_point + 0.2 * u, -u, 0.2});
  EXPECT_TRUE(hit.has_value());
  if (!hit) return side_contact(HandPart::finger1, Vector3d::Zero(), Vector3d::UnitX());
  return side_contact(HandPart::finger1, hit->point, -hit->normal);
}

// Our cup (a 3.5 mm shell 84 mm across at the rim, 64 at the foot) widens upward: its rim leans out over the
// contacts on its side, and inward of them is the open inside. Reached over the rim, a contact 20 mm below it
// passes; 45 mm below, the rim just outward of it is farther above than the fingertips reach.
TEST(EdgeReach, ARimThatLeansOutOverTheContactIsAnEdgeToo) {
  const ObjectModel cup = load_object(std::string(GRASPSIM_SOURCE_DIR) + "/objects/examples/set/cup.yaml");
  ASSERT_EQ(cup.virtual_primitive.primitive.kind, PrimitiveKind::cylinder);
  const HandGeometry hand = measured_hand();
  const Primitive& vp = cup.virtual_primitive.primitive;
  for (const Vector3d& u : {Vector3d(1, 0, 0), Vector3d(0, -1, 0)}) {
    EXPECT_EQ(beyond_edge_reach(cup, vp, std::vector<Contact>{side_contact_at(cup, 0.02, u)}, hand), "");
    const std::string why = beyond_edge_reach(cup, vp, std::vector<Contact>{side_contact_at(cup, 0.045, u)}, hand);
    EXPECT_NE(why.find("outward of it"), std::string::npos) << why;
  }
}

// Planned with the measured hand, every pinch of the box keeps its contacts within the pads' reach below the top,
// and the depth range ends there: the edge check rejects none of the samples.
TEST(EdgeReach, PlannedPinchesOfTheBoxStayWithinReachOfItsTopEdge) {
  const Primitive box = Primitive::box({0.035, 0.08, 0.1});
  const ObjectModel object = make_primitive_object(box, "box");
  PlanOptions options;
  options.hand = measured_hand();
  options.types = {GraspType::pinch};
  options.grasps = 5;
  std::mt19937_64 rng(3);
  const PlanResult result = plan_grasps(object, default_taxonomy(), options, rng);
  ASSERT_FALSE(result.grasps.empty());
  for (const PlannedGrasp& g : result.grasps)
    for (const Contact& c : g.candidate.contacts) EXPECT_GE(c.position.z(), 0.1 - 0.033 - 1e-9);
  ASSERT_EQ(result.reports.size(), 1u);
  EXPECT_EQ(result.reports[0].invalid, 0);
  // The depth range ends at the deepest reachable depth, and starts within half of it on the tall box.
  const PreformedGrasp pinch = make_preformed_grasp(GraspType::pinch, box, options.hand, 0.033);
  EXPECT_DOUBLE_EQ(pinch.parameters[1].max, 0.033);
  EXPECT_DOUBLE_EQ(pinch.parameters[1].min, 0.0165);
}

}  // namespace
}  // namespace graspsim
