#include "sim/render/render_scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace graspsim {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace

std::optional<BoundingSphere> bounding_sphere(const RenderScene& scene, bool framed_only) {
  // The box of the transformed mesh boxes: cheap for 200,000-triangle meshes and enclosing all the same.
  Eigen::AlignedBox3d box;
  for (const RenderItem& item : scene.items) {
    if ((framed_only && !item.frame) || !item.mesh || item.mesh->vertices.empty()) continue;
    Eigen::AlignedBox3d local;
    for (const Eigen::Vector3d& v : item.mesh->vertices) local.extend(v);
    for (int corner = 0; corner < 8; ++corner)
      box.extend(item.X_WM * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
  }
  if (box.isEmpty()) return std::nullopt;
  return BoundingSphere{box.center(), 0.5 * box.diagonal().norm()};
}

Camera frame_camera(const RenderScene& scene, const ViewAngles& view, double aspect, double fov_y_deg, double margin) {
  Camera camera;
  camera.fov_y_deg = fov_y_deg;
  const BoundingSphere framed = bounding_sphere(scene, true).value_or(BoundingSphere{Eigen::Vector3d::Zero(), 0.1});
  const double radius = std::max(framed.radius_m, 1e-3);
  const double half_y = radians(fov_y_deg) / 2.0;
  const double half_x = std::atan(aspect * std::tan(half_y));
  const double distance = margin * radius / std::sin(std::min(half_x, half_y));
  const double az = radians(view.azimuth_deg), el = radians(view.elevation_deg);
  const Eigen::Vector3d direction(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  camera.target_W = framed.center_W;
  camera.eye_W = framed.center_W + distance * direction;
  // Looking straight down or up: z cannot be the up direction; take the azimuth's horizontal instead.
  camera.up_W = std::abs(direction.z()) > 0.999 ? Eigen::Vector3d(-std::cos(az), -std::sin(az), 0.0)
                                                : Eigen::Vector3d::UnitZ();
  const BoundingSphere all = bounding_sphere(scene, false).value_or(framed);
  const double reach = (all.center_W - camera.eye_W).norm() + all.radius_m;
  camera.far_m = std::max(reach * 1.01, distance + radius);
  camera.near_m = std::max((all.center_W - camera.eye_W).norm() - all.radius_m, camera.far_m * 1e-3);
  return camera;
}

Eigen::Matrix4d view_matrix(const Camera& camera) {
  const Eigen::Vector3d forward = (camera.target_W - camera.eye_W).normalized();
  const Eigen::Vector3d right = forward.cross(camera.up_W).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = up.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -right.dot(camera.eye_W);
  view(1, 3) = -up.dot(camera.eye_W);
  view(2, 3) = forward.dot(camera.eye_W);
  return view;
}

Eigen::Matrix4d projection_matrix(const Camera& camera, double aspect) {
  const double f = 1.0 / std::tan(radians(camera.fov_y_deg) / 2.0);
  const double n = camera.near_m, fa = camera.far_m;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (fa + n) / (n - fa);
  p(2, 3) = 2.0 * fa * n / (n - fa);
  p(3, 2) = -1.0;
  return p;
}

Projected project(const Camera& camera, int width, int height, const Eigen::Vector3d& p_W) {
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const Eigen::Vector4d clip = projection_matrix(camera, aspect) * view_matrix(camera) * p_W.homogeneous();
  Projected out;
  out.in_front = clip.w() > 0.0;
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  out.pixel = Eigen::Vector2d((ndc.x() + 1.0) / 2.0 * width, (1.0 - ndc.y()) / 2.0 * height);
  return out;
}

}  // namespace graspsim
