#include "objects/ray_caster.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace graspsim {
namespace {

void embree_error(void*, RTCError code, const char* message) {
  // Embree reports through this callback; the calls that follow check rtcGetDeviceError and throw.
  (void)code;
  (void)message;
}

// One device for the process: creating a device spawns its thread pool, which is far too slow per object.
RTCDevice shared_device() {
  static const RTCDevice device = [] {
    // threads=1: BVH builds then run on the calling thread, in a fixed order, so the tree (and the triangle that
    // wins a tie on a shared edge) is the same on every run, whatever else the machine runs.
    RTCDevice d = rtcNewDevice("threads=1");
    if (d == nullptr) throw std::runtime_error("embree: cannot create a device");
    rtcSetDeviceErrorFunction(d, embree_error, nullptr);
    return d;
  }();
  return device;
}

void check(RTCDevice device, const char* what) {
  const RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE) throw std::runtime_error(std::string("embree: ") + what + " failed (code " +
                                                         std::to_string(static_cast<int>(code)) + ")");
}

}  // namespace

struct MeshRayCaster::Impl {
  RTCScene scene = nullptr;
  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
  }
};

MeshRayCaster::MeshRayCaster(std::shared_ptr<const TriangleMesh> mesh) : mesh_(std::move(mesh)), impl_(new Impl) {
  if (!mesh_) throw std::invalid_argument("MeshRayCaster: null mesh");
  const RTCDevice device = shared_device();
  impl_->scene = rtcNewScene(device);
  // ROBUST: watertight traversal, so a ray through a shared edge or vertex never slips between two triangles
  // (the planner aims rays at the object origin, and tessellations put vertices right on those lines).
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh_->vertices.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0,
                                                                 RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                                 mesh_->triangles.size()));
  check(device, "allocating mesh buffers");
  for (size_t i = 0; i < mesh_->vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vertices[3 * i + k] = static_cast<float>(mesh_->vertices[i][k]);
  for (size_t i = 0; i < mesh_->triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) indices[3 * i + k] = static_cast<unsigned>(mesh_->triangles[i][k]);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl_->scene);
  check(device, "building the ray-casting scene");
}

MeshRayCaster::~MeshRayCaster() = default;

std::optional<RayHit> MeshRayCaster::intersect(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(ray.origin.x());
  rh.ray.org_y = static_cast<float>(ray.origin.y());
  rh.ray.org_z = static_cast<float>(ray.origin.z());
  rh.ray.dir_x = static_cast<float>(ray.direction.x());
  rh.ray.dir_y = static_cast<float>(ray.direction.y());
  rh.ray.dir_z = static_cast<float>(ray.direction.z());
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::isfinite(ray.max_distance) ? static_cast<float>(ray.max_distance)
                                                : std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.flags = 0;
  rh.ray.time = 0.0f;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;

  // Embree works in single precision; recompute the distance in double against the triangle it found, so hit
  // points are as exact as for the analytic primitives (the plane of the triangle, not its float bounds).
  const Eigen::Vector3i& tri = mesh_->triangles[rh.hit.primID];
  const Eigen::Vector3d& a = mesh_->vertices[tri[0]];
  const Eigen::Vector3d& b = mesh_->vertices[tri[1]];
  const Eigen::Vector3d& c = mesh_->vertices[tri[2]];
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double n_norm = n.norm();
  RayHit hit;
  hit.distance = rh.ray.tfar;
  if (n_norm > 0.0) {
    hit.normal = n / n_norm;
    const double denom = hit.normal.dot(ray.direction);
    if (std::abs(denom) > 1e-12) {
      const double t = hit.normal.dot(a - ray.origin) / denom;
      // Keep the refined value only when it agrees with Embree's to float accuracy (grazing rays are ill-posed).
      if (std::isfinite(t) && std::abs(t - hit.distance) <= 1e-5 * (1.0 + std::abs(t)) && t >= 0.0) hit.distance = t;
    }
  } else {
    hit.normal = -ray.direction;  // a zero-area triangle has no normal (Embree does not report such hits anyway)
  }
  hit.point = ray.origin + hit.distance * ray.direction;
  return hit;
}

}  // namespace graspsim
