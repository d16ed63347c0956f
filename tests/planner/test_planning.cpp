#include "planner/planning.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>

#include "objects/error.hpp"
#include "objects/mesh.hpp"

namespace graspsim {
namespace {

using Eigen::Vector3d;

Eigen::Isometry3d tilted() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.5, Vector3d(3, -1, 2).normalized()).toRotationMatrix();
  X.translation() = Vector3d(-0.05, 0.02, 0.4);
  return X;
}

// The primitives of the taxonomy, sized like household objects (objects/examples), in a tilted pose.
Primitive test_primitive(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::box: return Primitive::box({0.035, 0.08, 0.1}, tilted());
    case PrimitiveKind::sphere: return Primitive::sphere(0.04, tilted());
    case PrimitiveKind::cylinder: return Primitive::cylinder(0.034, 0.102, tilted());
    case PrimitiveKind::cone: return Primitive::cone(0.05, 0.14, tilted());
  }
  return {};
}

PlanResult plan(const ObjectModel& object, const PlanOptions& options, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return plan_grasps(object, default_taxonomy(), options, rng);
}

bool bits_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool bits_equal(const Vector3d& a, const Vector3d& b) {
  return bits_equal(a.x(), b.x()) && bits_equal(a.y(), b.y()) && bits_equal(a.z(), b.z());
}
bool bits_equal(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || bits_equal(*a, *b));
}
bool same_candidate(const GraspCandidate& a, const GraspCandidate& b) {
  if (a.type != b.type || a.trials != b.trials || a.params.size() != b.params.size() ||
      a.contacts.size() != b.contacts.size())
    return false;
  for (std::size_t i = 0; i < a.params.size(); ++i)
    if (a.params[i].name != b.params[i].name || !bits_equal(a.params[i].value, b.params[i].value)) return false;
  for (std::size_t i = 0; i < a.contacts.size(); ++i)
    if (a.contacts[i].part != b.contacts[i].part || !bits_equal(a.contacts[i].position, b.contacts[i].position) ||
        !bits_equal(a.contacts[i].normal, b.contacts[i].normal) ||
        !bits_equal(a.contacts[i].friction, b.contacts[i].friction))
      return false;
  return true;
}
bool same_plan(const PlanResult& a, const PlanResult& b) {
  if (a.grasps.size() != b.grasps.size() || a.rejected.size() != b.rejected.size() || a.samples != b.samples)
    return false;
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    if (!same_candidate(a.grasps[i].candidate, b.grasps[i].candidate)) return false;
    if (!bits_equal(a.grasps[i].quality.J, b.grasps[i].quality.J) ||
        !bits_equal(a.grasps[i].quality.epsilon, b.grasps[i].quality.epsilon))
      return false;
  }
  for (std::size_t i = 0; i < a.rejected.size(); ++i)
    if (!same_candidate(a.rejected[i].candidate, b.rejected[i].candidate)) return false;
  return true;
}

// Every (primitive, grasp type) pair of the default taxonomy yields force-closure grasps on that primitive,
// for (almost) every seed: a seeded statistical threshold, not a single lucky run.
TEST(Planning, EveryTaxonomyEntryYieldsForceClosureGrasps) {
  for (PrimitiveKind kind : kAllPrimitiveKinds) {
    const ObjectModel object = make_primitive_object(test_primitive(kind), std::string(to_string(kind)));
    ASSERT_FALSE(default_taxonomy().grasp_types(kind).empty());
    for (GraspType type : default_taxonomy().grasp_types(kind)) {
      PlanOptions options;
      options.types = {type};
      options.grasps = 3;
      options.trials = 50;
      int found = 0;
      const int seeds = 20;
      for (int seed = 0; seed < seeds; ++seed) {
        const PlanResult r = plan(object, options, seed);
        found += r.found();
        for (const PlannedGrasp& g : r.grasps) {
          EXPECT_EQ(g.candidate.type, type);
          EXPECT_TRUE(g.quality.force_closure);
          EXPECT_TRUE(g.quality.J_unbounded || *g.quality.J >= options.min_J);
          EXPECT_TRUE(g.quality.epsilon.has_value() && *g.quality.epsilon > 0.0);
          EXPECT_GE(g.candidate.trials, 1);
        }
      }
      EXPECT_GE(found, seeds - 1) << to_string(kind) << " / " << to_string(type);
    }
  }
}

TEST(Planning, SameSeedSamePlanDifferentSeedDifferentPlan) {
  const ObjectModel box = make_primitive_object(test_primitive(PrimitiveKind::box));
  PlanOptions options;
  options.types = {GraspType::pinch, GraspType::thumb_supported_pinch};
  options.grasps = 8;
  const PlanResult a = plan(box, options, 123), b = plan(box, options, 123), c = plan(box, options, 124);
  ASSERT_TRUE(a.found());
  EXPECT_TRUE(same_plan(a, b));
  EXPECT_FALSE(same_plan(a, c));
}

TEST(Planning, ContactsLieOnTheRealSurfaceWithInwardNormals) {
  for (PrimitiveKind kind : kAllPrimitiveKinds) {
    const Primitive p = test_primitive(kind);
    const ObjectModel object = make_primitive_object(p);
    PlanOptions options;
    options.types = std::vector<GraspType>(std::begin(kAllGraspTypes), std::end(kAllGraspTypes));
    options.grasps = 20;
    const PlanResult r = plan(object, options, 5);
    ASSERT_TRUE(r.found()) << to_string(kind);
    auto check = [&](const GraspCandidate& c) {
      for (const Contact& k : c.contacts) {
        EXPECT_NEAR(k.normal.norm(), 1.0, 1e-12);
        // Coming from outside against the inward normal, the ray meets the surface right at the contact, and
        // the analytic outward normal there is minus the contact normal.
        const auto hit = intersect(p, Ray{k.position - 0.01 * k.normal, k.normal, 1.0});
        ASSERT_TRUE(hit) << to_string(kind) << " " << to_string(k.part);
        EXPECT_NEAR(hit->distance, 0.01, 1e-9) << to_string(kind) << " " << to_string(k.part);
        EXPECT_LT((hit->normal + k.normal).norm(), 1e-9) << to_string(kind) << " " << to_string(k.part);
        EXPECT_DOUBLE_EQ(k.friction, 0.5);
        EXPECT_EQ(k.model, ContactModel::point);
      }
    };
    for (const PlannedGrasp& g : r.grasps) check(g.candidate);
    for (const RejectedSample& s : r.rejected) check(s.candidate);
  }
}

TEST(Planning, MeshObjectGraspsTouchTheMesh) {
  // A can as a mesh: the fitted virtual primitive is a cylinder; contacts are on the triangles.
  auto mesh = std::make_shared<TriangleMesh>(primitive_mesh(Primitive::cylinder(0.034, 0.102, tilted()), 48));
  const ObjectModel object = make_mesh_object(mesh, "can_mesh");
  PlanOptions options;
  options.grasps = 5;
  for (RayTarget rays : {RayTarget::origin, RayTarget::axis}) {
    options.rays = rays;
    const PlanResult r = plan(object, options, 2);
    ASSERT_TRUE(r.found()) << to_string(rays);
    for (const PlannedGrasp& g : r.grasps) {
      EXPECT_TRUE(g.quality.force_closure);
      for (const Contact& k : g.candidate.contacts) {
        const auto hit = cast_ray(object, Ray{k.position - 0.01 * k.normal, k.normal, 1.0});
        ASSERT_TRUE(hit);
        EXPECT_NEAR(hit->distance, 0.01, 1e-7);
        EXPECT_LT((hit->normal + k.normal).norm(), 1e-9);
        // The contact is inside the virtual primitive (which encloses the mesh).
        EXPECT_TRUE(contains(object.virtual_primitive.primitive, k.position, 1e-7));
      }
    }
  }
}

TEST(Planning, RayTargetsAimAtOriginOrAxis) {
  // A sphere object whose virtual primitive is a larger cylinder around it: with rays to the origin every
  // contact normal points at the sphere's centre; with rays to the axis the prints keep their depth.
  ObjectModel object = make_primitive_object(Primitive::sphere(0.04));
  object.virtual_primitive.primitive = Primitive::cylinder(0.05, 0.1);
  PlanOptions options;
  options.types = {GraspType::spherical};
  options.grasps = 3;
  options.rays = RayTarget::origin;
  const PlanResult to_origin = plan(object, options, 8);
  ASSERT_TRUE(to_origin.found());
  for (const PlannedGrasp& g : to_origin.grasps)
    for (const Contact& k : g.candidate.contacts)
      EXPECT_LT((k.normal + k.position.normalized()).norm(), 1e-9);  // inward normal = towards the centre
  options.rays = RayTarget::axis;
  const PlanResult to_axis = plan(object, options, 8);
  ASSERT_TRUE(to_axis.found());
  for (const PlannedGrasp& g : to_axis.grasps) {
    const double depth = g.candidate.params[1].value;
    for (const Contact& k : g.candidate.contacts) EXPECT_NEAR(k.position.z(), 0.05 - depth, 1e-12);
  }
}

TEST(Planning, WrenchSettingsUseOriginAndCharacteristicSize) {
  const Primitive cone = test_primitive(PrimitiveKind::cone);
  const WrenchSettings s = planning_wrench_settings(cone, 6);
  EXPECT_EQ(s.cone_edges, 6);
  EXPECT_TRUE(s.center.isApprox(cone.origin()));
  EXPECT_DOUBLE_EQ(s.torque_scale, std::hypot(0.05, 0.07));
  EXPECT_DOUBLE_EQ(characteristic_size(Primitive::box({1, 2, 2})), 3.0);
  EXPECT_DOUBLE_EQ(characteristic_size(Primitive::sphere(0.3)), 0.3);
  const PlanResult r = plan(make_primitive_object(cone), PlanOptions{}, 1);
  ASSERT_TRUE(r.found());
  EXPECT_TRUE(r.grasps[0].candidate.settings.center.isApprox(cone.origin()));
  EXPECT_EQ(r.grasps[0].candidate.settings.cone_edges, 8);
}

TEST(Planning, RankedBestFirstAndRejectedSamplesKept) {
  // Low friction: many samples are not force closure, and they are kept with their contacts.
  const ObjectModel box = make_primitive_object(test_primitive(PrimitiveKind::box));
  PlanOptions options;
  options.friction = 0.3;
  options.grasps = 6;
  options.trials = 200;
  const PlanResult r = plan(box, options, 17);
  ASSERT_GE(r.grasps.size(), 2u);
  for (std::size_t i = 1; i < r.grasps.size(); ++i)
    EXPECT_FALSE(better_quality(r.grasps[i].quality, r.grasps[i - 1].quality));
  ASSERT_FALSE(r.rejected.empty());
  EXPECT_EQ(r.rejected_total, static_cast<int>(r.rejected.size()));
  int not_fc = 0;
  for (const RejectedSample& s : r.rejected) {
    EXPECT_EQ(s.candidate.contacts.size(), 3u);
    EXPECT_DOUBLE_EQ(s.candidate.contacts[0].friction, 0.3);
    if (s.reason == RejectReason::not_force_closure) {
      EXPECT_FALSE(s.quality.force_closure);
      ++not_fc;
    } else {
      EXPECT_TRUE(s.quality.force_closure);
      EXPECT_LT(*s.quality.J, options.min_J);
    }
  }
  EXPECT_GT(not_fc, 0);
  int reported = 0;
  for (const TypeReport& t : r.reports) reported += t.rejected;
  EXPECT_EQ(reported, r.rejected_total);
}

TEST(Planning, CollectsRejectedSamplesWhenAsked) {
  // Physics tests both sides: K force-closure grasps and R samples that are not force closure.
  const ObjectModel box = make_primitive_object(test_primitive(PrimitiveKind::box));
  PlanOptions options;
  options.grasps = 2;
  options.rejected_wanted = 6;
  options.trials = 200;
  const PlanResult r = plan(box, options, 21);
  EXPECT_EQ(r.grasps.size(), 2u);
  EXPECT_GE(r.rejected_not_force_closure, 6);
  int not_fc = 0;
  for (const RejectedSample& s : r.rejected)
    if (s.reason == RejectReason::not_force_closure) {
      EXPECT_FALSE(s.quality.force_closure);
      ++not_fc;
    }
  EXPECT_EQ(not_fc, r.rejected_not_force_closure);
  // Without the request the loop stops at K: fewer samples drawn.
  options.rejected_wanted = 0;
  EXPECT_LE(plan(box, options, 21).samples, r.samples);
}

TEST(Planning, ProbesForRejectedSamplesWhereEveryPreformCloses) {
  // On an exact cylinder every pinch and spherical preform is force closure: the rejected samples physics needs
  // come from probes, one finger turned round the axis away from the others.
  const ObjectModel can = make_primitive_object(test_primitive(PrimitiveKind::cylinder));
  PlanOptions options;
  options.grasps = 2;
  options.rejected_wanted = 6;
  options.probe_rejected = false;
  const PlanResult without = plan(can, options, 5);
  EXPECT_EQ(without.rejected_not_force_closure, 0);
  options.probe_rejected = true;
  const PlanResult r = plan(can, options, 5);
  EXPECT_EQ(r.grasps.size(), 2u);
  EXPECT_EQ(r.rejected_not_force_closure, 6);
  EXPECT_EQ(r.probes, 6);
  int closing_below = 0;
  for (const RejectedSample& s : r.rejected) {
    EXPECT_FALSE(s.quality.force_closure);
    ASSERT_FALSE(s.candidate.params.empty());
    const GraspParameter& turn = s.candidate.params.back();
    EXPECT_TRUE(turn.name == "thumb_displacement" || turn.name == "F1_displacement" || turn.name == "F2_displacement")
        << turn.name;
    // Every other probe: the least turn in 5-degree steps that breaks force closure, and a margin of 10-25
    // degrees past it; at the step below (the turn less the largest margin, rounded down) the fingers still
    // close. The others: 30-150 degrees.
    constexpr double kDegree = std::numbers::pi / 180.0;
    const double turned = std::abs(turn.value) / kDegree;
    EXPECT_GE(turned, 15.0 - 1e-9);
    EXPECT_LE(turned, 175.0 + 1e-9);
    const double below = 5.0 * std::floor((turned - 25.0) / 5.0);
    const bool wide = turned >= 30.0 && turned <= 150.0;
    if (below >= 5.0) {
      const PreformedGrasp pattern = make_preformed_grasp(s.candidate.type, can.virtual_primitive.primitive);
      std::vector<double> params;
      for (std::size_t i = 0; i + 1 < s.candidate.params.size(); ++i) params.push_back(s.candidate.params[i].value);
      FingerPrints prints = lay_finger_prints(pattern, params);
      ASSERT_TRUE(prints.valid());
      const HandPart part = turn.name == "thumb_displacement" ? HandPart::thumb
                            : turn.name == "F1_displacement"  ? HandPart::finger1
                                                              : HandPart::finger2;
      ASSERT_TRUE(turn_finger_print(prints.prints, can.virtual_primitive.primitive, part,
                                    std::copysign(below * kDegree, turn.value)));
      Contact like = s.candidate.contacts.front();
      const auto closer = shoot_finger_prints(can, can.virtual_primitive.primitive, prints.prints, RayTarget::origin,
                                              like, nullptr);
      const bool closes =
          closer && evaluate_quality(*closer, r.settings, QualityOptions{.compute_epsilon = false}).force_closure;
      EXPECT_TRUE(closes || wide || !closer) << turn.name << " turned " << below << " of " << turned << " degrees";
      closing_below += closes;
    }
    // The contacts are still on the real surface (normals point inward).
    for (const Contact& c : s.candidate.contacts) {
      EXPECT_TRUE(contains(*can.primitive, c.position, 1e-9));
      EXPECT_FALSE(contains(*can.primitive, c.position - 1e-6 * c.normal, 0.0));
    }
  }
  EXPECT_GT(closing_below, 0);
  // Deterministic.
  const PlanResult again = plan(can, options, 5);
  ASSERT_EQ(again.rejected.size(), r.rejected.size());
  for (std::size_t i = 0; i < r.rejected.size(); ++i)
    EXPECT_EQ(again.rejected[i].candidate.contacts[0].position, r.rejected[i].candidate.contacts[0].position);
}

TEST(Planning, ReSamplingPerturbsThePreviousSample) {
  // Frictionless, three contacts are never force closure: consecutive rejected samples are small steps apart in depth,
  // much closer than independent uniform samples (mean |difference| = range / 3).
  const ObjectModel box = make_primitive_object(test_primitive(PrimitiveKind::box));
  PlanOptions options;
  options.friction = 0.0;
  options.types = {GraspType::pinch};
  options.trials = 100;
  const PlanResult r = plan(box, options, 4);
  ASSERT_EQ(r.rejected.size(), 100u);
  const PreformedGrasp pattern = make_preformed_grasp(GraspType::pinch, test_primitive(PrimitiveKind::box));
  const double range = pattern.parameters[1].max - pattern.parameters[1].min;
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 1; i < r.rejected.size(); ++i)
    if (r.rejected[i].candidate.trials == r.rejected[i - 1].candidate.trials + 1) {
      sum += std::abs(r.rejected[i].candidate.params[1].value - r.rejected[i - 1].candidate.params[1].value);
      ++n;
    }
  ASSERT_GT(n, 30);
  EXPECT_LT(sum / n, range / 6);
}

TEST(Planning, NextTypeOnlyWhenNeededAndUnfitTypesSkipped) {
  // K = 1: the first type of the taxonomy finds it, later types are not tried (paper step 6).
  const ObjectModel can = make_primitive_object(test_primitive(PrimitiveKind::cylinder));
  PlanOptions options;
  options.grasps = 1;
  const PlanResult r = plan(can, options, 1);
  ASSERT_EQ(r.reports.size(), 1u);
  EXPECT_EQ(r.reports[0].type, GraspType::pinch);
  EXPECT_TRUE(r.timing.first_grasp_s.has_value());
  // A pencil: the pinch does not fit (reported why), the next type is tried.
  const ObjectModel pencil = make_primitive_object(Primitive::cylinder(0.004, 0.15));
  const PlanResult p = plan(pencil, options, 1);
  ASSERT_GE(p.reports.size(), 2u);
  EXPECT_FALSE(p.reports[0].skipped.empty());
  EXPECT_EQ(p.reports[0].trials, 0);
  // Far too large for the hand: nothing fits, nothing found, no error.
  const PlanResult big = plan(make_primitive_object(Primitive::box({0.5, 0.5, 0.5})), PlanOptions{}, 1);
  EXPECT_FALSE(big.found());
  for (const TypeReport& t : big.reports) EXPECT_FALSE(t.skipped.empty());
}

TEST(Planning, ObjectFrictionUnlessOverridden) {
  ObjectModel can = make_primitive_object(test_primitive(PrimitiveKind::cylinder));
  can.friction = 0.8;
  PlanOptions options;
  options.grasps = 1;
  EXPECT_DOUBLE_EQ(plan(can, options, 1).grasps.at(0).candidate.contacts.at(0).friction, 0.8);
  options.friction = 0.6;
  EXPECT_DOUBLE_EQ(plan(can, options, 1).grasps.at(0).candidate.contacts.at(0).friction, 0.6);
}

TEST(Planning, BadOptionsAreInputErrors) {
  const ObjectModel can = make_primitive_object(test_primitive(PrimitiveKind::cylinder));
  auto message = [&](PlanOptions o) -> std::string {
    try {
      plan(can, o, 1);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  PlanOptions o;
  o.friction = -0.5;
  EXPECT_NE(message(o).find("friction must be"), std::string::npos);
  o = {};
  o.grasps = 0;
  EXPECT_NE(message(o).find("grasps must be"), std::string::npos);
  o = {};
  o.trials = 0;
  EXPECT_NE(message(o).find("trials must be"), std::string::npos);
  o = {};
  o.cone_edges = 2;
  EXPECT_NE(message(o).find("cone edges"), std::string::npos);
  o = {};
  o.types = {GraspType::pinch, GraspType::pinch};
  EXPECT_NE(message(o).find("twice"), std::string::npos);
  o = {};
  o.rejected_wanted = -1;
  EXPECT_NE(message(o).find("rejected_wanted"), std::string::npos);
}

}  // namespace
}  // namespace graspsim
