// Fixed contact sets: judged by the planner's own functions and settings, and the checks of force closure and J
// ordering.
#include "pipeline/contact_sets.hpp"

#include <gtest/gtest.h>

#include "planner/planning.hpp"

namespace graspsim::pipeline {
namespace {

using Eigen::Vector3d;

Contact contact(const Vector3d& p, const Vector3d& n) {
  Contact c;
  c.position = p;
  c.normal = n;
  return c;
}

// On a 7 x 16 x 20 cm box: a pinch with the thumb between the fingers, one with it past a finger, and one where
// all three push the same way (never force closure: every normal force has a positive x part).
std::vector<ContactSet> pinches() {
  const Vector3d in(-1, 0, 0), out(1, 0, 0);
  return {{"between", {contact({0.035, 0, 0}, in), contact({-0.035, 0.05, 0}, out), contact({-0.035, -0.05, 0}, out)}},
          {"past", {contact({0.035, 0.07, 0}, in), contact({-0.035, 0.05, 0}, out), contact({-0.035, -0.05, 0}, out)}},
          {"one_side", {contact({-0.035, 0, 0}, out), contact({-0.035, 0.05, 0}, out), contact({-0.035, -0.05, 0}, out)}}};
}

TEST(ContactSets, QualityIsThePlannersWithItsSettingsForTheVirtualPrimitive) {
  const ObjectModel box = make_primitive_object(Primitive::box(Vector3d(0.035, 0.08, 0.1)), "box");
  const std::vector<ContactSet> sets = pinches();
  const std::vector<ContactSetQuality> q = evaluate_contact_sets(box, sets, 0.4);
  ASSERT_EQ(q.size(), 3u);
  const WrenchSettings settings = planning_wrench_settings(box.virtual_primitive.primitive, 8);
  EXPECT_NEAR(settings.torque_scale, Vector3d(0.035, 0.08, 0.1).norm(), 1e-12);
  for (std::size_t i = 0; i < sets.size(); ++i) {
    SCOPED_TRACE(sets[i].name);
    std::vector<Contact> contacts = sets[i].contacts;
    for (Contact& c : contacts) c.friction = 0.4;  // the scenario's friction on every contact
    const Quality expected = evaluate_quality(contacts, settings);
    EXPECT_EQ(q[i].name, sets[i].name);
    EXPECT_EQ(q[i].quality.force_closure, expected.force_closure);
    EXPECT_EQ(q[i].quality.J, expected.J);
  }
  EXPECT_TRUE(q[0].quality.force_closure);
  EXPECT_FALSE(q[2].quality.force_closure);
}

TEST(ContactSets, ChecksJudgeForceClosureAndJOrder) {
  const ObjectModel box = make_primitive_object(Primitive::box(Vector3d(0.035, 0.08, 0.1)), "box");
  const std::vector<ContactSetQuality> q = evaluate_contact_sets(box, pinches(), 0.5);
  ASSERT_TRUE(q[0].quality.J && q[1].quality.J);
  ASSERT_LT(*q[1].quality.J, *q[0].quality.J);  // the thumb past a finger is the weaker pinch
  Expectations e;
  e.force_closure = {{"between", true}, {"one_side", false}, {"past", false}};
  e.J_order = {"past", "between"};
  std::vector<ContactSetCheck> checks = check_contact_sets(e, q);
  ASSERT_EQ(checks.size(), 4u);
  EXPECT_TRUE(checks[0].passed);
  EXPECT_TRUE(checks[1].passed);
  EXPECT_FALSE(checks[2].passed) << checks[2].detail;  // "past" is force closure
  EXPECT_TRUE(checks[3].passed) << checks[3].detail;
  // The order the other way round fails, and so does an order through a set that is not force closure.
  e.J_order = {"between", "past"};
  EXPECT_FALSE(check_contact_sets(e, q).back().passed);
  e.J_order = {"one_side", "between"};
  EXPECT_FALSE(check_contact_sets(e, q).back().passed);
  const nlohmann::json j = contact_sets_json(q);
  EXPECT_EQ(j[2]["J"], nullptr);
  EXPECT_EQ(j[0]["name"], "between");
}

}  // namespace
}  // namespace graspsim::pipeline
