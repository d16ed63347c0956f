// Force closure, J and epsilon: analytic cases with known answers, and every quantity computed two ways
// (dense-simplex ray shooting vs Qhull facets; Qhull epsilon vs brute-force facet enumeration).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "planner/contact.hpp"
#include "planner/hull.hpp"
#include "planner/quality.hpp"
#include "planner/ray_shooting.hpp"

namespace graspsim {
namespace {

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

Contact point_contact(Eigen::Vector3d position, Eigen::Vector3d normal, double mu,
                      ContactModel model = ContactModel::point) {
  Contact c;
  c.position = position;
  c.normal = normal.normalized();
  c.friction = mu;
  c.model = model;
  return c;
}

// Paper Table 1 pinch on a box with faces y = -a (thumb) and y = +a (two fingers, side by side at x = +-b), all
// at depth z = 0; the thumb sits at x = thumb_x, pushing +y; the fingers push -y.
std::vector<Contact> pinch(double a, double b, double thumb_x, double mu) {
  return {point_contact({thumb_x, -a, 0}, {0, 1, 0}, mu), point_contact({-b, a, 0}, {0, -1, 0}, mu),
          point_contact({b, a, 0}, {0, -1, 0}, mu)};
}

TEST(Quality, AntipodalPointContactsAreNeverForceClosure) {
  for (double mu : {0.1, 0.5, 1.0, 3.0}) {
    const std::vector<Contact> contacts = {point_contact({0, 0, 0.03}, {0, 0, -1}, mu),
                                           point_contact({0, 0, -0.03}, {0, 0, 1}, mu)};
    const Quality q = evaluate_quality(contacts, {8, Eigen::Vector3d::Zero(), 0.03});
    EXPECT_EQ(q.rank, 5) << "no torque about the contact axis, mu " << mu;
    EXPECT_FALSE(q.force_closure);
    EXPECT_FALSE(q.J.has_value());
    EXPECT_FALSE(q.PQ.has_value()) << "a flat hull has no PQ";
  }
}

TEST(Quality, AntipodalSoftFingersAreForceClosure) {
  for (double mu : {0.3, 0.5, 1.0}) {
    std::vector<Contact> contacts = {point_contact({0.01, 0, 0.03}, {0, 0, -1}, mu, ContactModel::soft),
                                     point_contact({0.01, 0, -0.03}, {0, 0, 1}, mu, ContactModel::soft)};
    for (Contact& c : contacts) c.torsional_friction = 0.005;
    const WrenchSettings settings{8, Eigen::Vector3d(0.01, 0, 0), 0.03};
    const Quality q = evaluate_quality(contacts, settings);
    EXPECT_EQ(q.rank, 6);
    EXPECT_EQ(q.wrench_count, 32);
    EXPECT_TRUE(q.force_closure) << "mu " << mu;
    // Symmetric: P == O, so J is unbounded and epsilon is positive.
    EXPECT_TRUE(q.J_unbounded);
    ASSERT_TRUE(q.epsilon.has_value());
    EXPECT_GT(*q.epsilon, 0.0);
    // Without torsional friction a soft finger is a point contact: rank 5 again.
    for (Contact& c : contacts) c.torsional_friction = 0.0;
    EXPECT_EQ(evaluate_quality(contacts, settings).rank, 5);
    EXPECT_FALSE(evaluate_quality(contacts, settings).force_closure);
  }
}

std::vector<Contact> sphere_tripod(double radius, double mu, double phase, double z = 0.0) {
  std::vector<Contact> contacts;
  const double r = std::sqrt(radius * radius - z * z);
  for (int k = 0; k < 3; ++k) {
    const double angle = phase + 2.0 * std::numbers::pi * k / 3.0;
    const Eigen::Vector3d p(r * std::cos(angle), r * std::sin(angle), z);
    contacts.push_back(point_contact(p, -p, mu));
  }
  return contacts;
}

TEST(Quality, ThreeFingertipsAt120DegreesOnASphereAreUnbounded) {
  for (double phase : {0.0, 0.3, 1.7}) {
    const Quality q = evaluate_quality(sphere_tripod(0.04, 0.5, phase), {8, Eigen::Vector3d::Zero(), 0.04});
    EXPECT_EQ(q.rank, 6);
    EXPECT_TRUE(q.force_closure);
    EXPECT_TRUE(q.J_unbounded);
    EXPECT_FALSE(q.J.has_value()) << "never a huge number";
    EXPECT_LT(q.PO, 1e-12);
    ASSERT_TRUE(q.epsilon.has_value());
    EXPECT_GT(*q.epsilon, 1e-3);
    ASSERT_TRUE(q.PQ.has_value());
    EXPECT_NEAR(*q.PQ, *q.epsilon, 1e-12) << "with P == O, PQ is the distance to the nearest facet";
  }
  // Off the equator the normals no longer balance: P != O; still force closure with finite J.
  const Quality tilted = evaluate_quality(sphere_tripod(0.04, 0.5, 0.0, 0.01), {8, Eigen::Vector3d::Zero(), 0.04});
  EXPECT_TRUE(tilted.force_closure);
  EXPECT_FALSE(tilted.J_unbounded);
  ASSERT_TRUE(tilted.J.has_value());
  EXPECT_GT(*tilted.J, 0.0);
}

TEST(Quality, BalancedPinchHasJEqualToThreeForAnyFriction) {
  for (double mu : {0.1, 0.3, 0.5, 0.8, 1.5}) {
    for (int edges : {4, 6, 8, 12}) {
      const Quality q = evaluate_quality(pinch(0.02, 0.015, 0.0, mu), {edges, Eigen::Vector3d::Zero(), 0.02});
      ASSERT_TRUE(q.force_closure) << "mu " << mu << " edges " << edges;
      ASSERT_TRUE(q.J.has_value());
      EXPECT_NEAR(*q.J, 3.0, 1e-9) << "mu " << mu << " edges " << edges;
      EXPECT_NEAR(q.PO, 1.0 / 3.0, 1e-12);  // the mean force is one normal force out of three, along -y
    }
  }
}

TEST(Quality, ShiftingTheThumbAlongTheFaceLowersJ) {
  for (double mu : {0.3, 0.5, 1.0}) {
    double previous = 3.0 + 1e-9;
    for (double shift : {0.002, 0.005, 0.01, 0.015}) {
      const Quality q = evaluate_quality(pinch(0.02, 0.015, shift, mu), {8, Eigen::Vector3d::Zero(), 0.02});
      ASSERT_TRUE(q.force_closure) << "mu " << mu << " shift " << shift;
      EXPECT_LT(*q.J, previous) << "mu " << mu << " shift " << shift;
      previous = *q.J;
      // Mirror symmetry: shifting the other way gives the same J.
      const Quality mirrored = evaluate_quality(pinch(0.02, 0.015, -shift, mu), {8, Eigen::Vector3d::Zero(), 0.02});
      EXPECT_NEAR(*mirrored.J, *q.J, 1e-9);
    }
  }
}

TEST(Quality, CrisscrossedPinchBeyondTheFrictionConesIsNotForceClosure) {
  // The thumb's force line meets the fingers' face within 2 a mu of the thumb (the cones' edges along x tilt by
  // exactly mu); the fingers' resultant acts between x = -b and x = b. Equilibrium needs the two to meet:
  // |thumb_x| <= b + 2 a mu.
  const double a = 0.02, b = 0.015;
  for (double mu : {0.2, 0.5, 1.0}) {
    const double limit = b + 2.0 * a * mu;
    for (double sign : {1.0, -1.0}) {
      const Quality beyond = evaluate_quality(pinch(a, b, sign * 1.05 * limit, mu), {8, Eigen::Vector3d::Zero(), a});
      EXPECT_FALSE(beyond.force_closure) << "mu " << mu;
      EXPECT_EQ(beyond.rank, 6);
      ASSERT_TRUE(beyond.PQ.has_value());
      EXPECT_LT(*beyond.PQ, beyond.PO);
      EXPECT_FALSE(beyond.J.has_value());
      EXPECT_FALSE(beyond.epsilon.has_value());
      const Quality within = evaluate_quality(pinch(a, b, sign * 0.95 * limit, mu), {8, Eigen::Vector3d::Zero(), a});
      EXPECT_TRUE(within.force_closure) << "mu " << mu;
      EXPECT_GT(*within.J, 0.0);
      EXPECT_LT(*within.J, 0.2) << "marginal";
    }
  }
}

TEST(Quality, JIsInvariantUnderScalingObjectAndTorqueScaleTogether) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> shift(-0.01, 0.01);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<Contact> contacts = pinch(0.02, 0.015, shift(rng), 0.5);
    contacts[1].position.z() += shift(rng);
    const WrenchSettings settings{8, Eigen::Vector3d(0.001, 0.002, -0.001), 0.025};
    const Quality base = evaluate_quality(contacts, settings);
    ASSERT_TRUE(base.force_closure);
    for (double k : {0.1, 3.0, 40.0}) {
      std::vector<Contact> scaled = contacts;
      for (Contact& c : scaled) c.position *= k;
      const Quality q = evaluate_quality(scaled, {8, settings.center * k, settings.torque_scale * k});
      ASSERT_TRUE(q.force_closure);
      EXPECT_NEAR(*q.J, *base.J, 1e-9 * *base.J);
      EXPECT_NEAR(*q.epsilon, *base.epsilon, 1e-9);
      // Scaling the object alone changes torques, hence J (unless torque_scale follows).
      const Quality object_only = evaluate_quality(scaled, {8, settings.center * k, settings.torque_scale});
      EXPECT_GT(std::abs(object_only.PQ.value_or(0) - *q.PQ), 1e-6);
    }
  }
}

// Random grasps: three to four contacts on a box-ish region with inward-tilted normals.
std::vector<Contact> random_grasp(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0), mu(0.15, 1.0);
  std::vector<Contact> contacts;
  for (int k = 0; k < count; ++k) {
    Eigen::Vector3d p(unit(rng), unit(rng), unit(rng));
    p = 0.03 * p.normalized();
    const Eigen::Vector3d tilt(unit(rng), unit(rng), unit(rng));
    contacts.push_back(point_contact(p, -p.normalized() + 0.6 * tilt, mu(rng)));
  }
  return contacts;
}

// Exit distance of the ray P + t d from Qhull's facets: min over facets the ray approaches of (b - a.P) / (a.d).
double exit_distance_from_facets(const HullFacets& facets, const Wrench& P, const Wrench& d) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index f = 0; f < facets.offsets.size(); ++f) {
    const double rate = facets.normals.col(f).dot(d);
    if (rate > 1e-14) best = std::min(best, (facets.offsets[f] - facets.normals.col(f).dot(P)) / rate);
  }
  return best;
}

TEST(Quality, RayShootingLpAgreesWithQhullFacets) {
  std::mt19937 rng(2024);
  int closures = 0, others = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::vector<Contact> contacts = random_grasp(rng, 3 + trial % 2);
    const WrenchSettings settings{3 + trial % 8, Eigen::Vector3d::Zero(), 0.03};
    const Matrix6X W = primitive_wrenches(contacts, settings);
    const Wrench P = W.rowwise().mean();
    const std::optional<HullFacets> facets = hull_facets(W);
    ASSERT_TRUE(facets.has_value());
    const Wrench d = -P.normalized();
    const std::optional<RayShot> shot = ray_exit_distance(W, P, d);
    ASSERT_TRUE(shot.has_value()) << trial;
    const double reference = exit_distance_from_facets(*facets, P, d);
    EXPECT_NEAR(shot->distance, reference, 1e-9 * (1.0 + reference)) << trial;
    // The LP's facet really supports the hull and contains Q.
    EXPECT_LE((shot->facet_normal.transpose() * W).maxCoeff(), shot->facet_offset + 1e-9);
    EXPECT_NEAR(shot->facet_normal.dot(P + shot->distance * d), shot->facet_offset, 1e-9);
    // Also in random directions, not just towards O.
    std::normal_distribution<double> gauss;
    Wrench random_direction;
    for (int i = 0; i < 6; ++i) random_direction[i] = gauss(rng);
    random_direction.normalize();
    const std::optional<RayShot> other = ray_exit_distance(W, P, random_direction);
    ASSERT_TRUE(other.has_value());
    EXPECT_NEAR(other->distance, exit_distance_from_facets(*facets, P, random_direction), 1e-9);

    const Quality q = evaluate_wrenches(W);
    EXPECT_EQ(q.force_closure, reference > q.PO + 1e-7) << trial;
    (q.force_closure ? closures : others)++;
    if (q.force_closure) {
      EXPECT_NEAR(*q.J, (reference - q.PO) / q.PO, 1e-8 * (1 + *q.J));
      EXPECT_NEAR(*q.epsilon, facets->offsets.minCoeff(), 1e-12);
    }
  }
  EXPECT_GT(closures, 30);
  EXPECT_GT(others, 30);
}

TEST(Quality, RayShootingAgreesWithQhullOnJitteredBoxPinches) {
  // Nearly parallel faces and low friction make many degenerate pivots with tiny pivot elements (a case like
  // these once ended at an infeasible polar point, 11% off, before the Harris ratio test).
  std::mt19937 rng(5891);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  int checked = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const double a = between(0.01, 0.04), mu = between(0.2, 1.0), spread = between(0.005, 0.03);
    std::vector<Contact> contacts = {
        point_contact({between(-0.03, 0.03), -a, between(-0.02, 0.02)},
                      {between(-0.3, 0.3), 1.0, between(-0.3, 0.3)}, mu),
        point_contact({-spread + between(-0.01, 0.01), a, between(-0.02, 0.02)},
                      {between(-0.3, 0.3), -1.0, between(-0.3, 0.3)}, mu),
        point_contact({spread + between(-0.01, 0.01), a, between(-0.02, 0.02)},
                      {between(-0.3, 0.3), -1.0, between(-0.3, 0.3)}, mu)};
    const Matrix6X W = primitive_wrenches(contacts, {8, Eigen::Vector3d::Zero(), 2 * a});
    const Wrench P = W.rowwise().mean();
    const std::optional<RayShot> shot = ray_exit_distance(W, P, -P);
    const std::optional<HullFacets> facets = hull_facets(W);
    ASSERT_TRUE(shot && facets) << trial;
    const double reference = exit_distance_from_facets(*facets, P, -P.normalized());
    EXPECT_NEAR(shot->distance, reference, 1e-9 * reference) << trial;
    EXPECT_LE((shot->facet_normal.transpose() * W).maxCoeff(), shot->facet_offset + 1e-9) << trial;
    ++checked;
  }
  EXPECT_EQ(checked, 1500);

  // The case itself (case 5891 of `quality_reference.py generate --seed 1`).
  const double mu = 0.22879692618303535;
  const std::vector<Contact> contacts = {
      point_contact({-0.016327198935357334, -0.028800320900555627, -0.00369972694967936},
                    {0.08673738856938651, 1.0, -0.046334025867709516}, mu),
      point_contact({-0.01885790452043038, 0.028800320900555627, 0.001201999581578031},
                    {-0.10470446710921552, -1.0, 0.18054411628576772}, mu),
      point_contact({0.028116377081731585, 0.028800320900555627, 0.019627507211901405},
                    {0.24634950702257935, -1.0, -0.002708883741456891}, mu)};
  const Matrix6X W = primitive_wrenches(contacts, {8, Eigen::Vector3d::Zero(), 0.057600641801111255});
  const Wrench P = W.rowwise().mean();
  const double reference = exit_distance_from_facets(*hull_facets(W), P, -P.normalized());
  EXPECT_NEAR(ray_exit_distance(W, P, -P)->distance, reference, 1e-9 * reference);
}

TEST(Quality, DegenerateSymmetricConesDoNotCycle) {
  // Many wrenches on one facet (the thumb's cone edges all have f_y = 1) and many ties: exact answers survive.
  for (int edges : {3, 4, 8, 16, 32}) {
    const Matrix6X W = primitive_wrenches(pinch(0.02, 0.015, 0.0, 0.5), {edges, Eigen::Vector3d::Zero(), 0.02});
    const Wrench P = W.rowwise().mean();
    const std::optional<RayShot> shot = ray_exit_distance(W, P, -P);
    ASSERT_TRUE(shot.has_value());
    EXPECT_NEAR(shot->distance, 4.0 / 3.0, 1e-12);
  }
}

// Brute force: every 6-subset of points spanning a hyperplane with all points on one side is a facet hyperplane.
double brute_force_epsilon(const Matrix6X& W) {
  const int n = static_cast<int>(W.cols());
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> pick = {0, 1, 2, 3, 4, 5};
  while (true) {
    Eigen::Matrix<double, 6, 6> differences = Eigen::Matrix<double, 6, 6>::Zero();  // last row zero
    for (int r = 0; r < 5; ++r) differences.row(r) = (W.col(pick[r + 1]) - W.col(pick[0])).transpose();
    Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(differences, Eigen::ComputeFullV);
    if (svd.singularValues()[4] > 1e-9 * svd.singularValues()[0]) {
      const Wrench a = svd.matrixV().col(5);
      const double b = a.dot(W.col(pick[0]));
      const Eigen::RowVectorXd side = a.transpose() * W;
      if ((side.array() <= b + 1e-10).all()) best = std::min(best, b);
      if ((side.array() >= b - 1e-10).all()) best = std::min(best, -b);
    }
    int i = 5;
    while (i >= 0 && pick[i] == n - 6 + i) --i;
    if (i < 0) break;
    ++pick[i];
    for (int j = i + 1; j < 6; ++j) pick[j] = pick[j - 1] + 1;
  }
  return best;
}

TEST(Quality, EpsilonAgreesWithBruteForceFacets) {
  std::mt19937 rng(99);
  int checked = 0;
  for (int trial = 0; trial < 200 && checked < 12; ++trial) {
    const std::vector<Contact> contacts = random_grasp(rng, 3);
    const Matrix6X W = primitive_wrenches(contacts, {4 + trial % 2, Eigen::Vector3d::Zero(), 0.03});
    const Quality q = evaluate_wrenches(W);
    if (!q.force_closure) continue;
    ++checked;
    EXPECT_NEAR(*q.epsilon, brute_force_epsilon(W), 1e-9) << trial;
  }
  EXPECT_EQ(checked, 12);
  // And on the balanced pinch (degenerate: coplanar cone edges), with its pinch-axis symmetry.
  const Matrix6X W = primitive_wrenches(pinch(0.02, 0.015, 0.0, 0.5), {4, Eigen::Vector3d::Zero(), 0.02});
  EXPECT_NEAR(*evaluate_wrenches(W).epsilon, brute_force_epsilon(W), 1e-9);
}

TEST(Quality, EpsilonAboveSixtyFourWrenchesSurvivesANearDuplicateContact) {
  // Five contacts x 16 edges (80 wrenches: Qhull's range), the fifth within 1e-9 m of the first: found by a random
  // search over such grasps, where merged-facet Qhull ("Qt") fails with a precision error. The fifth contact's
  // wrenches lie within ~1e-9 of the first's, so the hull and its epsilon are those of the first four contacts (64
  // wrenches, computed by the fast hull), to about that much.
  std::vector<Contact> contacts(5);
  const double data[5][7] = {
      {0.03651371073431034, -0.0026093991612167805, -0.02275115498012683, -0.9807892215646381, 0.10053269624545985,
       0.16716961400999067, 0.50686264114538115},
      {-0.0049494357221140511, -0.011999812091044325, -0.012667853416669895, 0.39380500503686822, 0.63248146541942052,
       0.66699686199322894, 0.60419620567915611},
      {0.013779160473366549, -0.020068052293229988, 0.0082068482089222294, -0.70143190595161176, 0.6731426730240978,
       -0.23424820824728185, 0.81829661136196896},
      {-0.023483159571919415, -0.0029732098105460809, 0.019901615973079313, 0.40988243699539106, -0.25430380059337332,
       -0.87597144065687726, 0.70335872828096924},
      {0.036513710734978048, -0.0026093991623723058, -0.02275115497986183, -0.98078922156486281, 0.1005326962435088,
       0.16716961400984592, 0.50686264114538115}};
  for (int k = 0; k < 5; ++k) {
    contacts[k].position = Eigen::Vector3d(data[k][0], data[k][1], data[k][2]);
    contacts[k].normal = Eigen::Vector3d(data[k][3], data[k][4], data[k][5]);
    contacts[k].friction = data[k][6];
  }
  WrenchSettings settings;
  settings.cone_edges = 16;
  const Matrix6X W = primitive_wrenches(contacts, settings);
  ASSERT_EQ(W.cols(), 80);
  // The case this test is about: Qhull alone, with its default and merged-facet options, gives up.
  EXPECT_FALSE(hull_min_facet_distance(W, Wrench::Zero(), "Q0 Qt").has_value() &&
               hull_min_facet_distance(W, Wrench::Zero(), "Qt").has_value());
  const Quality q = evaluate_quality(contacts, settings);
  ASSERT_TRUE(q.force_closure);
  ASSERT_TRUE(q.epsilon.has_value()) << "every force-closure result has an epsilon";
  const Quality four = evaluate_quality(std::span<const Contact>(contacts).first(4), settings);
  ASSERT_TRUE(four.epsilon.has_value());
  EXPECT_NEAR(*q.epsilon, *four.epsilon, 1e-6 * *four.epsilon);
  EXPECT_GT(*q.epsilon, 0.0);
}

TEST(Quality, OrderingPutsUnboundedFirstThenJ) {
  const Quality unbounded = evaluate_quality(sphere_tripod(0.04, 0.5, 0.0), {8, Eigen::Vector3d::Zero(), 0.04});
  const Quality balanced = evaluate_quality(pinch(0.02, 0.015, 0.0, 0.5), {8, Eigen::Vector3d::Zero(), 0.02});
  const Quality shifted = evaluate_quality(pinch(0.02, 0.015, 0.01, 0.5), {8, Eigen::Vector3d::Zero(), 0.02});
  const Quality none = evaluate_quality(pinch(0.02, 0.015, 0.05, 0.5), {8, Eigen::Vector3d::Zero(), 0.02});
  const Quality flat = evaluate_quality(
      std::vector<Contact>{point_contact({0, 0, 1}, {0, 0, -1}, 0.5), point_contact({0, 0, -1}, {0, 0, 1}, 0.5)},
      {});
  std::vector<Quality> all = {flat, shifted, none, unbounded, balanced};
  std::sort(all.begin(), all.end(), better_quality);
  EXPECT_TRUE(all[0].J_unbounded);
  EXPECT_NEAR(*all[1].J, 3.0, 1e-9);
  EXPECT_NEAR(*all[2].J, *shifted.J, 0.0);
  EXPECT_FALSE(all[3].force_closure);
  EXPECT_TRUE(all[3].PQ.has_value());
  EXPECT_FALSE(all[4].PQ.has_value());
  EXPECT_FALSE(better_quality(balanced, balanced));
}

TEST(Quality, WithoutEpsilonOptionSkipsIt) {
  const Quality q = evaluate_quality(pinch(0.02, 0.015, 0.004, 0.5), {8, Eigen::Vector3d::Zero(), 0.02},
                                     QualityOptions{.compute_epsilon = false});
  EXPECT_TRUE(q.force_closure);
  EXPECT_TRUE(q.J.has_value());
  EXPECT_FALSE(q.epsilon.has_value());
}

TEST(Quality, EmptyAndFrictionlessInputs) {
  const Quality empty = evaluate_quality(std::vector<Contact>{}, {});
  EXPECT_EQ(empty.wrench_count, 0);
  EXPECT_FALSE(empty.force_closure);
  // Frictionless contacts need at least seven for 3-D force closure; three never suffice.
  std::vector<Contact> contacts = sphere_tripod(0.04, 0.0, 0.0);
  for (Contact& c : contacts) c.model = ContactModel::frictionless;
  const Quality q = evaluate_quality(contacts, {8, Eigen::Vector3d::Zero(), 0.04});
  EXPECT_EQ(q.wrench_count, 3);
  EXPECT_FALSE(q.force_closure);
}

}  // namespace
}  // namespace graspsim
