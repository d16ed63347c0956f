#include "planner/preformed_grasp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace graspsim {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

// A pose that is neither identity nor axis-aligned, so frame mistakes show.
Eigen::Isometry3d tilted() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  X.translation() = Vector3d(0.1, -0.2, 0.3);
  return X;
}

Vector3d local(const Primitive& p, const Vector3d& point_O) { return p.pose.inverse() * point_O; }

const FingerPrint& part(const FingerPrints& f, const std::string& name) {
  for (const FingerPrint& p : f.prints)
    if (to_string(p.part) == name) return p;
  throw std::runtime_error("no print " + name);
}

int count(const FingerPrints& f, const std::string& name) {
  int n = 0;
  for (const FingerPrint& p : f.prints) n += to_string(p.part) == name;
  return n;
}

// Distance of a point (object frame) from the primitive's surface, by two rays along the outward direction.
bool on_surface(const Primitive& p, const Vector3d& point_O, double tol = 1e-9) {
  return contains(p, point_O, tol) && !contains(p, point_O + tol * 10 * (point_O - p.origin()).normalized(), 0.0);
}

TEST(PreformedGrasp, ParametersAndRangesPerType) {
  const Primitive can = Primitive::cylinder(0.034, 0.102);
  const auto names = [](const PreformedGrasp& g) {
    std::vector<std::string> n;
    for (const auto& r : g.parameters) n.push_back(r.name);
    return n;
  };
  EXPECT_EQ(names(make_preformed_grasp(GraspType::pinch, can)), (std::vector<std::string>{"angle", "depth", "spacing"}));
  EXPECT_EQ(names(make_preformed_grasp(GraspType::spherical, can)), (std::vector<std::string>{"angle", "depth"}));
  EXPECT_EQ(names(make_preformed_grasp(GraspType::thumb_supported_pinch, can)),
            (std::vector<std::string>{"angle", "depth"}));
  EXPECT_EQ(names(make_preformed_grasp(GraspType::palm_supported_pinch, can)),
            (std::vector<std::string>{"angle", "depth", "spacing", "wrap"}));
  EXPECT_EQ(names(make_preformed_grasp(GraspType::palm_supported_pinch, Primitive::cone(0.05, 0.14))),
            (std::vector<std::string>{"angle", "depth", "spacing", "thumb_offset"}));

  const HandGeometry hand;
  const PreformedGrasp pinch = make_preformed_grasp(GraspType::pinch, can);
  ASSERT_TRUE(pinch.fits());
  EXPECT_TRUE(pinch.parameters[0].periodic);
  EXPECT_DOUBLE_EQ(pinch.parameters[0].max, 2 * kPi);
  // Depth inside the height and within the fingers' reach; spacing between a fingertip and the F1-F2 spacing.
  EXPECT_GT(pinch.parameters[1].min, 0.0);
  EXPECT_LT(pinch.parameters[1].max, 0.102);
  EXPECT_LE(pinch.parameters[1].max, hand.finger_length);
  EXPECT_DOUBLE_EQ(pinch.parameters[2].min, hand.fingertip_width);
  EXPECT_LE(pinch.parameters[2].max, hand.finger_spacing);
  // A tall bottle: the hand from the top reaches no deeper than its fingers.
  const PreformedGrasp tall = make_preformed_grasp(GraspType::spherical, Primitive::cylinder(0.03, 0.4));
  EXPECT_DOUBLE_EQ(tall.parameters[1].max, hand.finger_length);
}

TEST(PreformedGrasp, SphericalFingertipsAre120DegreesApartAtOneDepth) {
  for (const Primitive& p : {Primitive::cylinder(0.04, 0.12, tilted()), Primitive::sphere(0.05, tilted()),
                             Primitive::cone(0.05, 0.14, tilted()), Primitive::box({0.04, 0.04, 0.06}, tilted())}) {
    const PreformedGrasp g = make_preformed_grasp(GraspType::spherical, p);
    ASSERT_TRUE(g.fits()) << g.unfit_reason;
    std::mt19937_64 rng(7);
    for (int i = 0; i < 20; ++i) {
      const std::vector<double> params = sample_parameters(g, rng);
      const FingerPrints f = lay_finger_prints(g, params);
      ASSERT_TRUE(f.valid()) << f.invalid_reason;
      ASSERT_EQ(f.prints.size(), 3u);
      EXPECT_EQ(f.prints[0].part, HandPart::thumb);
      EXPECT_EQ(f.prints[1].part, HandPart::finger1);
      EXPECT_EQ(f.prints[2].part, HandPart::finger2);
      const double top = p.kind == PrimitiveKind::box ? 0.06 : p.kind == PrimitiveKind::sphere ? 0.05 : p.height / 2;
      for (int k = 0; k < 3; ++k) {
        const Vector3d a = local(p, f.prints[k].point);
        const Vector3d b = local(p, f.prints[(k + 1) % 3].point);
        EXPECT_NEAR(a.z(), top - params[1], 1e-12);  // depth from the top
        const double angle = std::acos(a.head<2>().normalized().dot(b.head<2>().normalized()));
        EXPECT_NEAR(angle, 2 * kPi / 3, 1e-9);
        EXPECT_TRUE(on_surface(p, f.prints[k].point)) << to_string(p.kind);
      }
      // The thumb at the sampled angle.
      const Vector3d thumb = local(p, f.prints[0].point);
      EXPECT_NEAR(std::remainder(std::atan2(thumb.y(), thumb.x()) - params[0], 2 * kPi), 0.0, 1e-9);
    }
  }
}

TEST(PreformedGrasp, PinchThumbOpposesTwoFingersSideBySide) {
  const Primitive box = Primitive::box({0.035, 0.08, 0.1}, tilted());
  const PreformedGrasp g = make_preformed_grasp(GraspType::pinch, box);
  ASSERT_TRUE(g.fits()) << g.unfit_reason;
  // angle 0: the thumb on the +x face, F1 and F2 on the -x face.
  const FingerPrints f = lay_finger_prints(g, std::vector<double>{0.0, 0.05, 0.04});
  ASSERT_TRUE(f.valid()) << f.invalid_reason;
  const Vector3d thumb = local(box, part(f, "thumb").point);
  const Vector3d f1 = local(box, part(f, "F1").point);
  const Vector3d f2 = local(box, part(f, "F2").point);
  EXPECT_TRUE(thumb.isApprox(Vector3d(0.035, 0, 0.05), 1e-12));
  EXPECT_NEAR(f1.x(), -0.035, 1e-12);
  EXPECT_NEAR(f2.x(), -0.035, 1e-12);
  EXPECT_NEAR((f1 - f2).norm(), 0.04, 1e-12);                       // the spacing
  EXPECT_NEAR(f1.z(), 0.05, 1e-12);                                  // one depth: 0.1 - 0.05
  EXPECT_NEAR(f2.z(), 0.05, 1e-12);
  EXPECT_TRUE((0.5 * (f1 + f2)).isApprox(Vector3d(-0.035, 0, 0.05), 1e-12));  // thumb opposite their midpoint
  // Round objects: thumb and finger midpoint on opposite sides of the axis, at one depth.
  const Primitive can = Primitive::cylinder(0.034, 0.102, tilted());
  const PreformedGrasp gc = make_preformed_grasp(GraspType::pinch, can);
  std::mt19937_64 rng(3);
  for (int i = 0; i < 20; ++i) {
    const FingerPrints fc = lay_finger_prints(gc, sample_parameters(gc, rng));
    ASSERT_TRUE(fc.valid()) << fc.invalid_reason;
    const Vector3d t = local(can, part(fc, "thumb").point), a = local(can, part(fc, "F1").point),
                   b = local(can, part(fc, "F2").point);
    EXPECT_LT(t.head<2>().dot((0.5 * (a + b)).head<2>()), 0.0);
    EXPECT_NEAR(a.z(), t.z(), 1e-12);
    EXPECT_NEAR(b.z(), t.z(), 1e-12);
  }
}

TEST(PreformedGrasp, ThumbSupportedPinchThumbPerpendicularToPinchAxis) {
  for (const Primitive& p : {Primitive::box({0.035, 0.08, 0.1}, tilted()), Primitive::cylinder(0.034, 0.102, tilted())}) {
    const PreformedGrasp g = make_preformed_grasp(GraspType::thumb_supported_pinch, p);
    std::mt19937_64 rng(11);
    for (int i = 0; i < 20; ++i) {
      const std::vector<double> params = sample_parameters(g, rng);
      const FingerPrints f = lay_finger_prints(g, params);
      ASSERT_TRUE(f.valid()) << f.invalid_reason;
      const Vector3d a = local(p, part(f, "F1").point), b = local(p, part(f, "F2").point),
                     t = local(p, part(f, "thumb").point);
      // F1 and F2 oppose each other across the axis...
      EXPECT_NEAR(a.head<2>().normalized().dot(b.head<2>().normalized()), -1.0, 1e-9);
      // ...and the thumb's direction from the axis is perpendicular to the pinch axis.
      EXPECT_NEAR(t.head<2>().normalized().dot((a - b).head<2>().normalized()), 0.0, 1e-9);
    }
  }
}

TEST(PreformedGrasp, PalmSupportedPinchHasPalmContacts) {
  for (const Primitive& p : {Primitive::sphere(0.05, tilted()), Primitive::cylinder(0.034, 0.102, tilted()),
                             Primitive::box({0.035, 0.05, 0.08}, tilted()), Primitive::cone(0.05, 0.14, tilted())}) {
    const PreformedGrasp g = make_preformed_grasp(GraspType::palm_supported_pinch, p);
    ASSERT_TRUE(g.fits()) << to_string(p.kind) << ": " << g.unfit_reason;
    std::mt19937_64 rng(5);
    int valid = 0;
    std::string reasons;
    for (int i = 0; i < 20; ++i) {
      const FingerPrints f = lay_finger_prints(g, sample_parameters(g, rng));
      if (!f.valid()) {
        reasons += f.invalid_reason + "; ";
        continue;
      }
      ++valid;
      // Where a flat palm touches: a box face's patch (4 corners), the line along a cylinder's or a cone's side
      // (2 points on one line, pushing the same way), a sphere's one point (on its equator: the palm faces it
      // horizontally).
      const int palm_prints = p.kind == PrimitiveKind::box ? 4 : p.kind == PrimitiveKind::sphere ? 1 : 2;
      ASSERT_EQ(f.prints.size(), 3u + palm_prints) << to_string(p.kind);
      EXPECT_EQ(count(f, "thumb"), 1);
      EXPECT_EQ(count(f, "F1"), 1);
      EXPECT_EQ(count(f, "F2"), 1);
      EXPECT_EQ(count(f, "palm"), palm_prints);
      for (const FingerPrint& print : f.prints) EXPECT_TRUE(contains(p, print.point, 1e-9)) << to_string(print.part);
      for (std::size_t k = 3; k < f.prints.size() && p.kind != PrimitiveKind::box; ++k)
        EXPECT_TRUE(f.prints[k].axis_direction.isApprox(f.prints[3].axis_direction, 1e-12)) << to_string(p.kind);
      if (p.kind == PrimitiveKind::sphere) {
        EXPECT_NEAR(local(p, f.prints[3].point).z(), 0.0, 1e-12);
      }
      if (p.kind == PrimitiveKind::cylinder) {
        const Eigen::Vector3d a = local(p, f.prints[3].point), b = local(p, f.prints[4].point);
        EXPECT_NEAR((a - b).head<2>().norm(), 0.0, 1e-12);  // one line along the side
        EXPECT_GT(std::abs(a.z() - b.z()), 0.005);
      }
      if (p.kind == PrimitiveKind::cone) {
        // The thumb supports the base, pushing along the axis.
        EXPECT_NEAR(local(p, part(f, "thumb").point).z(), -0.07, 1e-12);
        EXPECT_TRUE(part(f, "thumb").axis_direction.isApprox(p.axis(), 1e-12));
      }
    }
    EXPECT_GE(valid, 15) << to_string(p.kind) << ": " << reasons;
  }
}

TEST(PreformedGrasp, PatternsThatDoNotFitSayWhy) {
  // Wider than the hand opens.
  const PreformedGrasp wide = make_preformed_grasp(GraspType::pinch, Primitive::box({0.3, 0.3, 0.1}));
  EXPECT_FALSE(wide.fits());
  EXPECT_NE(wide.unfit_reason.find("aperture"), std::string::npos) << wide.unfit_reason;
  EXPECT_TRUE(wide.parameters.empty());
  EXPECT_FALSE(lay_finger_prints(wide, std::vector<double>{}).valid());
  // A pencil: no room for F1 and F2 side by side.
  const PreformedGrasp thin = make_preformed_grasp(GraspType::pinch, Primitive::cylinder(0.004, 0.15));
  EXPECT_FALSE(thin.fits());
  EXPECT_NE(thin.unfit_reason.find("side by side"), std::string::npos) << thin.unfit_reason;
  // Too thin for three fingertips 120 degrees apart.
  const PreformedGrasp needle = make_preformed_grasp(GraspType::spherical, Primitive::cylinder(0.003, 0.15));
  EXPECT_FALSE(needle.fits());
  // A beach ball is too large to wrap or span.
  EXPECT_FALSE(make_preformed_grasp(GraspType::palm_supported_pinch, Primitive::sphere(0.2)).fits());
  EXPECT_FALSE(make_preformed_grasp(GraspType::spherical, Primitive::sphere(0.2)).fits());
  // A flat coin is too short along its axis for F1 and F2 side by side in a palm-supported pinch.
  const PreformedGrasp coin = make_preformed_grasp(GraspType::palm_supported_pinch, Primitive::cylinder(0.03, 0.02));
  EXPECT_FALSE(coin.fits());
  EXPECT_NE(coin.unfit_reason.find("too short"), std::string::npos) << coin.unfit_reason;
}

TEST(PreformedGrasp, SamplesStayInRangeAndPerturbationsAreSmall) {
  const PreformedGrasp g = make_preformed_grasp(GraspType::palm_supported_pinch, Primitive::cylinder(0.034, 0.102));
  std::mt19937_64 rng(1);
  std::vector<double> x = sample_parameters(g, rng);
  double sum_step_depth = 0.0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const std::vector<double> y = perturb_parameters(g, x, rng);
    for (std::size_t k = 0; k < y.size(); ++k) {
      EXPECT_GE(y[k], g.parameters[k].min);
      EXPECT_LE(y[k], g.parameters[k].max);
    }
    sum_step_depth += std::abs(y[1] - x[1]);
    x = y;
  }
  // Mean |step| of a Gaussian (reflected) is about 0.8 sigma: far below the range.
  const double mean_step = sum_step_depth / n;
  EXPECT_LT(mean_step, 1.2 * g.parameters[1].step);
  EXPECT_GT(mean_step, 0.3 * g.parameters[1].step);
  EXPECT_LT(g.parameters[1].step, 0.2 * (g.parameters[1].max - g.parameters[1].min));
}

TEST(PreformedGrasp, SamplingIsDeterministicAndPlatformIndependent) {
  std::mt19937_64 a(42), b(42);
  for (int i = 0; i < 100; ++i) {
    const double u = uniform01(a);
    EXPECT_EQ(u, uniform01(b));
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
  // The standard normal has mean 0 and variance 1 (seeded statistical check).
  std::mt19937_64 rng(9);
  double s = 0, s2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double z = standard_normal(rng);
    s += z;
    s2 += z * z;
  }
  EXPECT_NEAR(s / n, 0.0, 0.03);
  EXPECT_NEAR(s2 / n, 1.0, 0.04);
}

}  // namespace
}  // namespace graspsim
