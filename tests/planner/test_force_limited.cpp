// Force-limited quality: analytic cases (two opposed fingertips on a box), scaling, the weak direction, the
// balancing forces, and threads. Random cases are compared with scipy's linprog by tools/scripts (ctest
// force_limited_reference).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

#include "planner/contact.hpp"
#include "planner/force_limited.hpp"
#include "planner/quality.hpp"

namespace graspsim {
namespace {

constexpr double kG = 9.81;

Contact point_contact(Eigen::Vector3d position, Eigen::Vector3d normal, double mu,
                      ContactModel model = ContactModel::point) {
  Contact c;
  c.position = position;
  c.normal = normal.normalized();
  c.friction = mu;
  c.model = model;
  return c;
}

// Fingertips on the faces x = -a and x = +a of a box, through its centre, pushing inward.
std::vector<Contact> opposed_pair(double a, double mu) {
  return {point_contact({-a, 0, 0}, {1, 0, 0}, mu), point_contact({a, 0, 0}, {-1, 0, 0}, mu)};
}

Wrench wrench(double fx, double fy, double fz, double tx = 0, double ty = 0, double tz = 0) {
  Wrench w;
  w << fx, fy, fz, tx, ty, tz;
  return w;
}

TEST(ForceLimited, ConeEdgesOfTheXNormalsLieAlongZ) {
  // The analytic values below rely on it: for n = +-x the least aligned axis is y (tie with z, lowest index),
  // so t1 = normalize(y x n) = -+z and t2 = y: edges 0 and m/2 point along z, m/4 and 3m/4 along y.
  Eigen::Vector3d t1, t2;
  tangent_basis({1, 0, 0}, t1, t2);
  EXPECT_TRUE(t1.isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_TRUE(t2.isApprox(Eigen::Vector3d(0, 1, 0)));
  tangent_basis({-1, 0, 0}, t1, t2);
  EXPECT_TRUE(t1.isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(t2.isApprox(Eigen::Vector3d(0, 1, 0)));
}

TEST(ForceLimited, WeightAlongAFaceIsHeldUpToTwoMuF) {
  for (double mu : {0.2, 0.5, 1.0}) {
    for (double F : {1.0, 10.0}) {
      const double m = 0.3;
      const std::vector<Contact> contacts = opposed_pair(0.03, mu);
      const std::vector<double> limits = {F, F};
      // The weight pulls along -z; each finger's friction reaches exactly mu F along its edge on +z.
      const double s = resisted_scale(contacts, limits, wrench(0, 0, -m * kG));
      EXPECT_NEAR(s, 2 * mu * F / (m * kG), 1e-9 * s) << "mu " << mu << " F " << F;
      // Along y the 8 edges also have one each (j = m/4): the same value.
      EXPECT_NEAR(resisted_scale(contacts, limits, wrench(0, m * kG, 0)), 2 * mu * F / (m * kG), 1e-9 * s);
    }
  }
}

TEST(ForceLimited, BetweenTwoEdgesThePolyhedralConeReachesMuCosPiOverM) {
  // With 6 edges at 0, 60, ..., 300 degrees from t1 (along z), the direction y (90 degrees) lies mid-way between
  // two edges: the inscribed hexagon reaches mu cos(30 degrees) there, mu along z.
  const double mu = 0.5, F = 10, m = 0.3;
  const std::vector<double> limits = {F, F};
  const double s_y = resisted_scale(opposed_pair(0.03, mu), limits, wrench(0, m * kG, 0), 6);
  EXPECT_NEAR(s_y, 2 * mu * F * std::cos(std::numbers::pi / 6) / (m * kG), 1e-9 * s_y);
  const double s_z = resisted_scale(opposed_pair(0.03, mu), limits, wrench(0, 0, m * kG), 6);
  EXPECT_NEAR(s_z, 2 * mu * F / (m * kG), 1e-9 * s_z);
}

TEST(ForceLimited, AlongTheNormalThePairResistsOnlyUpToF) {
  // A push along +x must be met by the +a finger's normal force alone (the other one can only push +x): F.
  const double F = 7.5, m = 0.3;
  for (double sign : {1.0, -1.0}) {
    const double s = resisted_scale(opposed_pair(0.03, 0.5), std::vector<double>{F, F}, wrench(sign * m * kG, 0, 0));
    EXPECT_NEAR(s, F / (m * kG), 1e-9 * s);
  }
  // Unequal limits: a push along +x meets the finger at +a (limit 4), along -x the one at -a (limit 9).
  const std::vector<double> unequal = {9.0, 4.0};
  EXPECT_NEAR(resisted_scale(opposed_pair(0.03, 0.5), unequal, wrench(1, 0, 0)), 4.0, 1e-9);
  EXPECT_NEAR(resisted_scale(opposed_pair(0.03, 0.5), unequal, wrench(-1, 0, 0)), 9.0, 1e-9);
}

TEST(ForceLimited, ScalingEveryLimitByKScalesS) {
  const std::vector<Contact> contacts = {point_contact({0.02, -0.03, 0.01}, {0.1, 1, 0}, 0.6),
                                         point_contact({-0.015, 0.03, 0}, {0, -1, 0.1}, 0.6),
                                         point_contact({0.015, 0.03, -0.005}, {0.05, -1, 0}, 0.6)};
  const std::vector<Wrench> tests = {wrench(0, 0, -3), wrench(1, 0.5, 0), wrench(0, 0, 0, 0.02, 0, 0),
                                     wrench(0.3, -2, 1, 0, 0.01, -0.01)};
  const std::vector<double> limits = {5, 8, 6};
  const std::vector<double> base = resisted_scales(contacts, limits, tests);
  for (double k : {0.5, 3.0, 40.0}) {
    const std::vector<double> scaled_limits = {5 * k, 8 * k, 6 * k};
    const std::vector<double> scaled = resisted_scales(contacts, scaled_limits, tests);
    for (std::size_t i = 0; i < tests.size(); ++i) EXPECT_NEAR(scaled[i], k * base[i], 1e-9 * k * base[i]) << i;
  }
  EXPECT_EQ(min_resisted_scale(base), *std::min_element(base.begin(), base.end()));
  for (double s : base) EXPECT_GT(s, 0.0);
}

TEST(ForceLimited, ZeroWrenchIsUnboundedAndEmptySetHasInfiniteMinimum) {
  const std::vector<double> limits = {1, 1};
  EXPECT_EQ(resisted_scale(opposed_pair(0.03, 0.5), limits, Wrench::Zero()), std::numeric_limits<double>::infinity());
  EXPECT_EQ(min_resisted_scale({}), std::numeric_limits<double>::infinity());
}

TEST(ForceLimited, ZeroLimitsResistNothing) {
  const std::vector<double> limits = {0, 0};
  EXPECT_EQ(resisted_scale(opposed_pair(0.03, 0.5), limits, wrench(0, 0, 1)), 0.0);
}

TEST(ForceLimited, BadInputThrows) {
  const std::vector<Contact> contacts = opposed_pair(0.03, 0.5);
  EXPECT_THROW(resisted_scale(contacts, std::vector<double>{1}, wrench(1, 0, 0)), std::invalid_argument);
  EXPECT_THROW(resisted_scale(contacts, std::vector<double>{1, -1}, wrench(1, 0, 0)), std::invalid_argument);
  EXPECT_THROW(resisted_scale(contacts, std::vector<double>{1, NAN}, wrench(1, 0, 0)), std::invalid_argument);
  EXPECT_THROW(resisted_scale(contacts, std::vector<double>{1, 1}, wrench(NAN, 0, 0)), std::invalid_argument);
}

TEST(ForceLimited, TorqueAboutTheFingerAxisIsTheWeakDirectionOfAnOpposedPair) {
  const std::vector<Contact> contacts = opposed_pair(0.03, 0.5);
  const WrenchSettings settings{8, Eigen::Vector3d::Zero(), 0.03};
  const std::optional<Wrench> u = weak_direction(primitive_wrenches(contacts, settings));
  ASSERT_TRUE(u.has_value());
  EXPECT_NEAR(u->norm(), 1.0, 1e-12);
  EXPECT_TRUE(u->isApprox(wrench(0, 0, 0, 1, 0, 0), 1e-9)) << u->transpose();  // rank 5: the sign is fixed +
  const std::vector<double> limits = {10, 10};
  for (double sign : {1.0, -1.0}) {
    const Wrench physical = sign * wrench(0, 0, 0, settings.torque_scale * (*u)[3], 0, 0);
    EXPECT_LE(resisted_scale(contacts, limits, physical), 1e-9);
  }
}

TEST(ForceLimited, NonForceClosureSetsHaveAWeakDirectionWithZeroScale) {
  const double sigma = 0.04;
  const WrenchSettings settings{8, Eigen::Vector3d::Zero(), sigma};
  const std::vector<std::vector<Contact>> sets = {
      // a single fingertip
      {point_contact({0, 0, 0.02}, {0, 0, -1}, 0.5)},
      // two fingers not opposed (on adjacent faces)
      {point_contact({-0.02, 0, 0}, {1, 0, 0}, 0.5), point_contact({0, -0.02, 0.01}, {0, 1, 0}, 0.5)},
      // three fingers all on one side: everything pushes +y
      {point_contact({0, -0.02, 0}, {0, 1, 0}, 0.8), point_contact({0.01, -0.02, 0.01}, {0.2, 1, 0}, 0.8),
       point_contact({-0.01, -0.02, -0.01}, {0, 1, 0.2}, 0.8)},
      // a pinch with the thumb outside the fingers and too little friction to stop it turning
      {point_contact({0.03, -0.02, 0}, {0, 1, 0}, 0.1), point_contact({-0.015, 0.02, 0}, {0, -1, 0}, 0.1),
       point_contact({0.015, 0.02, 0}, {0, -1, 0}, 0.1)}};
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const auto W = primitive_wrenches(sets[k], settings);
    ASSERT_FALSE(evaluate_wrenches(W).force_closure) << k;
    const std::optional<Wrench> u = weak_direction(W);
    ASSERT_TRUE(u.has_value()) << k;
    EXPECT_NEAR(u->norm(), 1.0, 1e-12);
    // The separating hyperplane: no primitive wrench has a positive component along -u.
    EXPECT_LE((W.transpose() * (-*u)).maxCoeff(), 1e-9) << k;
    Wrench physical = *u;
    physical.tail<3>() *= sigma;
    const std::vector<double> limits(sets[k].size(), 20.0);
    EXPECT_LE(resisted_scale(sets[k], limits, physical), 1e-9) << k << ": " << u->transpose();
  }
}

TEST(ForceLimited, ForceClosureHasNoWeakDirection) {
  const std::vector<Contact> pinch = {point_contact({0, -0.02, 0}, {0, 1, 0}, 0.5),
                                      point_contact({-0.015, 0.02, 0}, {0, -1, 0}, 0.5),
                                      point_contact({0.015, 0.02, 0}, {0, -1, 0}, 0.5)};
  const auto W = primitive_wrenches(pinch, {8, Eigen::Vector3d::Zero(), 0.02});
  ASSERT_TRUE(evaluate_wrenches(W).force_closure);
  EXPECT_FALSE(weak_direction(W).has_value());
}

TEST(ForceLimited, BalancingForcesHoldTheWeightWithTheSmallestLargestNormalForce) {
  // Weight 2 N along -z, limits 10 N, mu 0.5: holding it needs 2 N of friction, 1 N each at best, so a normal
  // force of 2 N on each finger (the minimised largest normal force).
  const std::vector<Contact> contacts = opposed_pair(0.03, 0.5);
  const std::vector<double> limits = {10, 10};
  const Wrench weight = wrench(0, 0, -2);
  const std::optional<BalancingForces> b = balancing_forces(contacts, limits, weight, 1.0);
  ASSERT_TRUE(b.has_value());
  EXPECT_NEAR(b->max_normal_force, 2.0, 1e-9);
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(b->normal_forces[i], 2.0, 1e-9);
    EXPECT_NEAR(b->forces[i].dot(contacts[i].normal), b->normal_forces[i], 1e-9);
    total += b->forces[i];
  }
  EXPECT_TRUE(total.isApprox(Eigen::Vector3d(0, 0, 2), 1e-9));
  // The resisted scale is 2 mu F / 2 N = 5: beyond it there are no such forces.
  EXPECT_TRUE(balancing_forces(contacts, limits, weight, 4.999).has_value());
  EXPECT_FALSE(balancing_forces(contacts, limits, weight, 5.001).has_value());
}

// Two fingertips on a box's top, both pushing down: no squeeze cancels, and the least push is each finger at its
// minimum (any more only pushes harder); an opposed pair's least push is its squeeze, with nothing left over.
TEST(ForceLimited, TheLeastPushSqueezePressesNoHarderThanItsMinimumsWhereNothingCancels) {
  const std::vector<Contact> top = {point_contact({-0.01, 0, 0.03}, {0, 0, -1}, 0.5),
                                    point_contact({0.01, 0, 0.03}, {0, 0, -1}, 0.5)};
  const std::vector<double> minimum = {1.0, 2.0};
  EXPECT_FALSE(internal_squeeze(top, minimum, 8).has_value());
  const BalancingForces push = least_push_squeeze(top, minimum, 8);
  ASSERT_EQ(push.normal_forces.size(), 2u);
  EXPECT_NEAR(push.normal_forces[0], 1.0, 1e-9);
  EXPECT_NEAR(push.normal_forces[1], 2.0, 1e-9);
  EXPECT_NEAR((push.forces[0] + push.forces[1]).z(), -3.0, 1e-9);
  // Scaling the minimums scales the forces.
  const BalancingForces tripled = least_push_squeeze(top, std::vector<double>{3.0, 6.0}, 8);
  EXPECT_NEAR(tripled.normal_forces[0], 3.0, 1e-9);
  EXPECT_NEAR(tripled.normal_forces[1], 6.0, 1e-9);

  const std::vector<Contact> pair = opposed_pair(0.03, 0.5);
  const std::vector<double> one = {1.0, 1.0};
  const auto squeeze = internal_squeeze(pair, one, 8);
  ASSERT_TRUE(squeeze.has_value());
  const BalancingForces least = least_push_squeeze(pair, one, 8);
  EXPECT_NEAR(least.normal_forces[0], squeeze->normal_forces[0], 1e-9);
  EXPECT_NEAR(least.normal_forces[1], squeeze->normal_forces[1], 1e-9);
  EXPECT_LT((least.forces[0] + least.forces[1]).norm(), 1e-9);
}

TEST(ForceLimited, SoftFingersResistTorsionUpToTheirLimit) {
  // Two soft fingers: torque about the x axis is held by torsion alone, 2 x torsional_friction x F.
  std::vector<Contact> contacts = opposed_pair(0.03, 0.5);
  for (Contact& c : contacts) {
    c.model = ContactModel::soft;
    c.torsional_friction = 0.004;
  }
  const double s = resisted_scale(contacts, std::vector<double>{10, 10}, wrench(0, 0, 0, 0.01, 0, 0));
  EXPECT_NEAR(s, 2 * 0.004 * 10 / 0.01, 1e-9 * s);
  // Frictionless contacts hold nothing sideways.
  for (Contact& c : contacts) c.model = ContactModel::frictionless;
  EXPECT_EQ(resisted_scale(contacts, std::vector<double>{10, 10}, wrench(0, 0, 1)), 0.0);
}

TEST(ForceLimited, ThreadsGiveIdenticalResults) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::vector<Contact> contacts = {point_contact({0.02, -0.03, 0.01}, {0.1, 1, 0}, 0.6),
                                         point_contact({-0.015, 0.03, 0}, {0, -1, 0.1}, 0.6),
                                         point_contact({0.015, 0.03, -0.005}, {0.05, -1, 0}, 0.6)};
  std::vector<Wrench> tests(200);
  for (Wrench& w : tests)
    w << u(rng), u(rng), u(rng), 0.02 * u(rng), 0.02 * u(rng), 0.02 * u(rng);
  const std::vector<double> limits = {5, 8, 6};
  const std::vector<double> expected = resisted_scales(contacts, limits, tests);
  std::vector<std::vector<double>> got(4);
  std::vector<std::thread> threads;
  for (auto& g : got) threads.emplace_back([&] { g = resisted_scales(contacts, limits, tests); });
  for (auto& t : threads) t.join();
  for (const auto& g : got) EXPECT_EQ(g, expected);
}

}  // namespace
}  // namespace graspsim
