#include "objects/ray_caster.hpp"

#include <gtest/gtest.h>

#include <random>
#include <thread>

namespace graspsim {
namespace {

using Eigen::Vector3d;

Ray ray_from(const Vector3d& origin, const Vector3d& target) { return Ray{origin, (target - origin).normalized()}; }

// Reference: every triangle tested in double precision (Moller-Trumbore), nearest hit kept.
std::optional<RayHit> brute_force(const TriangleMesh& mesh, const Ray& ray) {
  std::optional<RayHit> best;
  for (const auto& t : mesh.triangles) {
    const Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Vector3d e1 = b - a, e2 = c - a, p = ray.direction.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-300) continue;
    const Vector3d s = ray.origin - a;
    const double u = s.dot(p) / det;
    const Vector3d q = s.cross(e1);
    const double v = ray.direction.dot(q) / det;
    const double dist = e2.dot(q) / det;
    if (u < 0 || v < 0 || u + v > 1 || dist < 0 || dist > ray.max_distance) continue;
    if (!best || dist < best->distance)
      best = RayHit{dist, ray.origin + dist * ray.direction, e1.cross(e2).normalized()};
  }
  return best;
}

std::shared_ptr<const TriangleMesh> shared(TriangleMesh mesh) {
  return std::make_shared<const TriangleMesh>(std::move(mesh));
}

TEST(MeshRayCaster, BoxMeshHitsAreExactLikeTheAnalyticBox) {
  const Primitive box = Primitive::box(Vector3d(0.1, 0.2, 0.3));
  const MeshRayCaster caster(shared(primitive_mesh(box)));
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const Vector3d origin = Vector3d(u(rng), u(rng), u(rng)).normalized() * 2;
    const Vector3d target(0.05 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
    const Ray ray = ray_from(origin, target);
    const auto analytic = intersect(box, ray);
    const auto hit = caster.intersect(ray);
    ASSERT_TRUE(analytic && hit);
    EXPECT_NEAR(hit->distance, analytic->distance, 1e-12);  // refined in double, not Embree's float
    EXPECT_TRUE(hit->point.isApprox(analytic->point, 1e-12));
    EXPECT_TRUE(hit->normal.isApprox(analytic->normal, 1e-12));
  }
}

TEST(MeshRayCaster, AgreesWithBruteForceOnASphereMesh) {
  const Primitive sphere = Primitive::sphere(0.05);
  const auto mesh = shared(primitive_mesh(sphere, 40));
  const MeshRayCaster caster(mesh);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0;
  for (int i = 0; i < 500; ++i) {
    const Ray ray = ray_from(Vector3d(u(rng), u(rng), u(rng)) * 0.2, Vector3d(u(rng), u(rng), u(rng)) * 0.06);
    const auto reference = brute_force(*mesh, ray);
    const auto hit = caster.intersect(ray);
    ASSERT_EQ(static_cast<bool>(hit), static_cast<bool>(reference)) << "ray " << i;
    if (!hit) continue;
    ++hits;
    EXPECT_NEAR(hit->distance, reference->distance, 1e-9);
    EXPECT_GT(hit->normal.dot(reference->normal), 1 - 1e-9);
    // Close to the analytic sphere: within the tessellation's sagitta.
    EXPECT_NEAR(hit->point.norm(), 0.05, 0.05 * (1 - std::cos(M_PI / 20)) + 1e-9);
    EXPECT_GT(hit->normal.dot(hit->point.normalized()), std::cos(M_PI / 10));
  }
  EXPECT_GT(hits, 100);
}

TEST(MeshRayCaster, RaysThroughVerticesAndEdgesNeverSlipThrough) {
  // Rays aimed at the centre straight through vertices and edge midpoints of a tessellated cylinder: the
  // planner's rays do exactly this on symmetric objects.
  const Primitive cylinder = Primitive::cylinder(0.04, 0.1);
  const auto mesh = shared(primitive_mesh(cylinder, 32));
  const MeshRayCaster caster(mesh);
  for (const Vector3d& v : mesh->vertices) {
    if (v.head<2>().norm() < 1e-9) continue;
    const Ray ray = ray_from(v * 3, Vector3d::Zero());
    const auto hit = caster.intersect(ray);
    ASSERT_TRUE(hit) << "slipped through the vertex " << v.transpose();
    EXPECT_NEAR(hit->distance, 2 * v.norm(), 1e-9);
  }
  for (const auto& t : mesh->triangles) {
    const Vector3d mid = (mesh->vertices[t[0]] + mesh->vertices[t[1]]) / 2;
    if (mid.norm() < 1e-9) continue;
    const auto hit = caster.intersect(ray_from(mid * 3, Vector3d::Zero()));
    ASSERT_TRUE(hit) << "slipped through the edge at " << mid.transpose();
    EXPECT_NEAR(hit->distance, 2 * mid.norm(), 1e-9);
  }
}

TEST(MeshRayCaster, InsideStartHitsTheExitWithOutwardNormal) {
  const MeshRayCaster caster(shared(primitive_mesh(Primitive::box(Vector3d(0.1, 0.1, 0.1)))));
  const auto hit = caster.intersect(Ray{Vector3d::Zero(), Vector3d::UnitX()});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 0.1, 1e-12);
  EXPECT_TRUE(hit->normal.isApprox(Vector3d::UnitX(), 1e-12));
}

TEST(MeshRayCaster, MissAndMaxDistance) {
  const MeshRayCaster caster(shared(primitive_mesh(Primitive::sphere(0.1), 24)));
  EXPECT_FALSE(caster.intersect(Ray{Vector3d(1, 1, 0), Vector3d::UnitX()}));
  EXPECT_FALSE(caster.intersect(Ray{Vector3d(1, 0, 0), -Vector3d::UnitX(), 0.5}));
  EXPECT_TRUE(caster.intersect(Ray{Vector3d(1, 0, 0), -Vector3d::UnitX(), 0.95}));
  EXPECT_FALSE(caster.intersect(Ray{Vector3d(1, 0, 0), Vector3d::UnitX()}));  // pointing away
}

TEST(MeshRayCaster, ConcurrentQueriesMatchSerialOnes) {
  const MeshRayCaster caster(shared(primitive_mesh(Primitive::cone(0.05, 0.1), 64)));
  std::vector<Ray> rays;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 2000; ++i)
    rays.push_back(ray_from(Vector3d(u(rng), u(rng), u(rng)) * 0.3, Vector3d(u(rng), u(rng), u(rng)) * 0.03));
  std::vector<double> serial(rays.size()), parallel(rays.size());
  for (size_t i = 0; i < rays.size(); ++i) {
    const auto hit = caster.intersect(rays[i]);
    serial[i] = hit ? hit->distance : -1;
  }
  auto work = [&](size_t begin) {
    for (size_t i = begin; i < rays.size(); i += 4) {
      const auto hit = caster.intersect(rays[i]);
      parallel[i] = hit ? hit->distance : -1;
    }
  };
  std::vector<std::thread> threads;
  for (size_t t = 0; t < 4; ++t) threads.emplace_back(work, t);
  for (auto& t : threads) t.join();
  EXPECT_EQ(serial, parallel);
}

TEST(MeshRayCaster, ConcurrentBuildsGiveIdenticalCasters) {
  // Casters built on several threads at once (parallel trials each loading an object) must work and agree.
  const auto mesh = shared(primitive_mesh(Primitive::sphere(0.05), 96));
  const Ray ray = ray_from(Vector3d(0.3, 0.1, -0.2), Vector3d(0.001, 0.002, 0.003));
  const MeshRayCaster reference(mesh);
  const auto expected = reference.intersect(ray);
  ASSERT_TRUE(expected);
  std::vector<double> distances(8, -1);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < distances.size(); ++t)
    threads.emplace_back([&, t] {
      for (int round = 0; round < 5; ++round) {
        const MeshRayCaster caster(mesh);
        const auto hit = caster.intersect(ray);
        distances[t] = hit ? hit->distance : -2;
      }
    });
  for (auto& t : threads) t.join();
  for (double d : distances) EXPECT_EQ(d, expected->distance);
}

}  // namespace
}  // namespace graspsim
