#include "objects/fit.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

Eigen::Isometry3d random_pose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(0.2 * Vector3d(u(rng), u(rng), u(rng)));
  pose.rotate(Eigen::AngleAxisd(3.0 * u(rng), Vector3d(u(rng), u(rng), u(rng)).normalized()));
  return pose;
}

// Relative size error of each dimension the kind has.
double dimension_error(const Primitive& fit, const Primitive& truth) {
  switch (truth.kind) {
    case PrimitiveKind::box: {
      // Axes may be permuted: compare sorted extents.
      Vector3d a = fit.half_extents, b = truth.half_extents;
      std::sort(a.data(), a.data() + 3);
      std::sort(b.data(), b.data() + 3);
      return ((a - b).cwiseQuotient(b)).cwiseAbs().maxCoeff();
    }
    case PrimitiveKind::sphere: return std::abs(fit.radius / truth.radius - 1);
    case PrimitiveKind::cylinder:
    case PrimitiveKind::cone:
      return std::max(std::abs(fit.radius / truth.radius - 1), std::abs(fit.height / truth.height - 1));
  }
  return 1.0;
}

TEST(Fit, RecoversKindAndDimensionsOfPrimitiveMeshesWithin2Percent) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> size(0.02, 0.12);
  for (int trial = 0; trial < 6; ++trial) {
    const Eigen::Isometry3d pose = random_pose(rng);
    const Primitive truths[] = {Primitive::box(Vector3d(size(rng), size(rng), size(rng)), pose),
                                Primitive::sphere(size(rng), pose),
                                Primitive::cylinder(size(rng), 2 * size(rng), pose),
                                Primitive::cone(size(rng), 2 * size(rng), pose)};
    for (const Primitive& truth : truths) {
      SCOPED_TRACE(std::string(to_string(truth.kind)) + " trial " + std::to_string(trial));
      const TriangleMesh mesh = primitive_mesh(truth, 64);
      const BestFit fit = fit_best_primitive(mesh);
      ASSERT_EQ(fit.all.size(), 4u);
      EXPECT_EQ(fit.best.primitive.kind, truth.kind) << "scores: box " << fit.all[0].score << " sphere "
                                                      << fit.all[1].score << " cylinder " << fit.all[2].score
                                                      << " cone " << fit.all[3].score;
      const Primitive& p = fit.all[static_cast<int>(truth.kind)].primitive;
      EXPECT_LT(dimension_error(p, truth), 0.02);
      // Same place (cone origin: half height on the axis) and, for axial kinds, the same axis direction.
      EXPECT_LT((p.origin() - truth.origin()).norm(), 0.02 * truth.pose.translation().norm() + 1e-3);
      if (truth.kind == PrimitiveKind::cone) {
        EXPECT_GT(p.axis().dot(truth.axis()), 0.999);
      }
      if (truth.kind == PrimitiveKind::cylinder) {
        EXPECT_GT(std::abs(p.axis().dot(truth.axis())), 0.999);
      }
      EXPECT_GT(fit.best.score, 0.95);
      EXPECT_LE(fit.best.score, 1.0);
    }
  }
}

TEST(Fit, EveryKindEnclosesTheMeshAndScoresBelowOne) {
  // An irregular convex-ish blob: a sphere mesh squashed and sheared.
  TriangleMesh mesh = primitive_mesh(Primitive::sphere(0.05), 48);
  Eigen::Matrix3d A;
  A << 1.2, 0.3, 0.0, 0.0, 0.7, 0.2, 0.1, 0.0, 1.5;
  for (Vector3d& v : mesh.vertices) v = A * v + Vector3d(0.01, 0.02, 0.03);
  const BestFit fit = fit_best_primitive(mesh);
  double best = 0;
  for (const PrimitiveFit& f : fit.all) {
    SCOPED_TRACE(std::string(to_string(f.primitive.kind)));
    for (const Vector3d& v : mesh.vertices) ASSERT_TRUE(contains(f.primitive, v, 1e-9)) << v.transpose();
    EXPECT_GT(f.score, 0.0);
    EXPECT_LE(f.score, 1.0);
    // Both sides sum the same signed tetrahedra, in a different order and frame: agree to rounding.
    EXPECT_NEAR(f.volume_ratio, mesh_volume(mesh) / volume(f.primitive), 1e-9 * f.volume_ratio);
    // The blob is convex, so its hull is itself: both ratios agree (to Qhull's joggle).
    EXPECT_NEAR(f.score, f.volume_ratio, 1e-6);
    best = std::max(best, f.score);
  }
  EXPECT_EQ(fit.best.score, best);
}

TEST(Fit, BoxFitIsTighterThanTheMeshFrameBoundingBox) {
  // A rotated box: the axis-aligned bounding box in the mesh frame is much larger than the oriented fit.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(0.6, Vector3d(1, 1, 0).normalized()));
  const Primitive truth = Primitive::box(Vector3d(0.02, 0.05, 0.1), pose);
  const TriangleMesh mesh = primitive_mesh(truth);
  Vector3d lo = mesh.vertices[0], hi = lo;
  for (const Vector3d& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const PrimitiveFit fit = fit_primitive(mesh, PrimitiveKind::box);
  EXPECT_LT(volume(fit.primitive), 0.5 * (hi - lo).prod());
  EXPECT_NEAR(volume(fit.primitive), volume(truth), 1e-9 * volume(truth) + 1e-15);
}

TEST(Fit, ConeAroundACylinderIsTheClassicOptimum) {
  // The smallest cone about a cylinder (r, h) on the same axis has height 3h and base radius 1.5 r.
  const TriangleMesh mesh = primitive_mesh(Primitive::cylinder(0.03, 0.1), 256);
  const PrimitiveFit fit = fit_primitive(mesh, PrimitiveKind::cone);
  EXPECT_NEAR(fit.primitive.height, 0.3, 0.3 * 0.01);
  EXPECT_NEAR(fit.primitive.radius, 0.045, 0.045 * 0.01);
  EXPECT_NEAR(fit.score, 1.0 / 2.25, 0.01);
}

TEST(Fit, FrameConventionsAreUprightAndRepeatable) {
  const Primitive truth = Primitive::cylinder(0.03, 0.1);  // axis along mesh z
  const TriangleMesh mesh = primitive_mesh(truth, 48);
  const PrimitiveFit a = fit_primitive(mesh, PrimitiveKind::cylinder);
  const PrimitiveFit b = fit_primitive(mesh, PrimitiveKind::cylinder);
  EXPECT_TRUE(a.primitive.axis().isApprox(Vector3d::UnitZ(), 1e-6));
  EXPECT_EQ(a.primitive.pose.matrix(), b.primitive.pose.matrix());  // bit-identical
  EXPECT_EQ(a.primitive.radius, b.primitive.radius);
  // A box standing on the table keeps z up, x along the mesh's x.
  const PrimitiveFit box = fit_primitive(primitive_mesh(Primitive::box(Vector3d(0.05, 0.02, 0.1))),
                                         PrimitiveKind::box);
  EXPECT_TRUE(box.primitive.pose.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-9));
  EXPECT_TRUE(box.primitive.half_extents.isApprox(Vector3d(0.05, 0.02, 0.1), 1e-9));
}

TEST(Fit, MeshVolumeIsExactForPolyhedraAndTranslationInvariant) {
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translate(Vector3d(100, -50, 20));
  EXPECT_NEAR(mesh_volume(primitive_mesh(Primitive::box(Vector3d(0.1, 0.2, 0.3), far))), 0.048, 1e-12);
  const TriangleMesh tet{{Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1)},
                         {Eigen::Vector3i(0, 2, 1), Eigen::Vector3i(0, 1, 3), Eigen::Vector3i(0, 3, 2),
                          Eigen::Vector3i(1, 2, 3)},
                         "tet"};
  EXPECT_NEAR(mesh_volume(tet), 1.0 / 6, 1e-15);
}

TEST(Fit, FlatMeshStillGivesValidPrimitives) {
  const TriangleMesh square{{Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(1, 1, 0), Vector3d(0, 1, 0)},
                            {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(0, 2, 3)},
                            "square"};
  const BestFit fit = fit_best_primitive(square);
  for (const PrimitiveFit& f : fit.all) {
    EXPECT_NO_THROW(validate(f.primitive, "square"));
    EXPECT_EQ(f.score, 0.0);  // no volume
  }
}

TEST(Fit, OpenMeshesAreScoredByTheirHull) {
  // A tube without caps encloses no volume of its own, but its envelope is a perfect cylinder.
  TriangleMesh tube = primitive_mesh(Primitive::cylinder(0.03, 0.1), 64);
  std::erase_if(tube.triangles, [&](const Eigen::Vector3i& t) {
    return std::abs(tube.vertices[t[0]].z() - tube.vertices[t[1]].z()) < 1e-12 &&
           std::abs(tube.vertices[t[1]].z() - tube.vertices[t[2]].z()) < 1e-12;
  });
  ASSERT_EQ(tube.triangles.size(), 128u);
  const BestFit fit = fit_best_primitive(tube);
  EXPECT_EQ(fit.best.primitive.kind, PrimitiveKind::cylinder);
  EXPECT_GT(fit.best.score, 0.99);
  EXPECT_LT(fit.best.volume_ratio, 0.9);  // a number, but not a measure of fit for an open mesh
}

struct YcbCase {
  const char* id;
  const char* name;
  PrimitiveKind expected;
};

TEST(Fit, ChoosesTheExpectedKindForYcbObjects) {
  const fs::path root = fs::path(GRASPSIM_TESTDATA_DIR) / "objects/ycb";
  if (!fs::exists(root)) GTEST_SKIP() << "third-party test data not found at " << root;
  for (const YcbCase& c : {YcbCase{"003_cracker_box", "cracker box", PrimitiveKind::box},
                           YcbCase{"009_gelatin_box", "gelatin box", PrimitiveKind::box},
                           YcbCase{"005_tomato_soup_can", "soup can", PrimitiveKind::cylinder},
                           YcbCase{"056_tennis_ball", "tennis ball", PrimitiveKind::sphere}}) {
    const fs::path obj = root / c.id / "google_16k/textured.obj";
    if (!fs::exists(obj)) GTEST_SKIP() << obj << " missing";
    const BestFit fit = fit_best_primitive(load_mesh(obj.string()));
    EXPECT_EQ(fit.best.primitive.kind, c.expected)
        << c.name << ": box " << fit.all[0].score << " sphere " << fit.all[1].score << " cylinder "
        << fit.all[2].score << " cone " << fit.all[3].score;
    EXPECT_GT(fit.best.score, 0.9) << c.name;
  }
}

}  // namespace
}  // namespace graspsim
