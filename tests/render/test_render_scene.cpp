// Cameras: framing, view and projection matrices, projected points.
#include "sim/render/render_scene.hpp"

#include <gtest/gtest.h>

namespace graspsim {
namespace {

RenderScene two_boxes() {
  RenderScene scene;
  auto box = std::make_shared<const TriangleMesh>(primitive_mesh(Primitive::box(Eigen::Vector3d(0.05, 0.05, 0.05))));
  RenderItem a{"a", box, Eigen::Isometry3d::Identity(), {1, 0, 0, 1}, true};
  RenderItem b{"b", box, Eigen::Isometry3d(Eigen::Translation3d(0.4, 0, 0)), {1, 0, 0, 1}, true};
  RenderItem floor{"floor", std::make_shared<const TriangleMesh>(primitive_mesh(Primitive::box(Eigen::Vector3d(3, 3, 0.01)))),
                   Eigen::Isometry3d::Identity(), {0.5, 0.5, 0.5, 1}, false};
  floor.X_WM.translation() = Eigen::Vector3d(0, 0, -0.06);
  scene.items = {a, b, floor};
  return scene;
}

TEST(BoundingSphere, EnclosesFramedItemsOnlyWhenAsked) {
  const RenderScene scene = two_boxes();
  const BoundingSphere framed = *bounding_sphere(scene, true);
  EXPECT_NEAR(framed.center_W.x(), 0.2, 1e-12);
  EXPECT_NEAR(framed.radius_m, 0.5 * Eigen::Vector3d(0.5, 0.1, 0.1).norm(), 1e-12);
  EXPECT_GT(bounding_sphere(scene, false)->radius_m, 3.0);
  EXPECT_FALSE(bounding_sphere(RenderScene{}, false).has_value());
}

TEST(FrameCamera, EveryFramedCornerProjectsInsideThePictureAndTheCentreInTheMiddle) {
  const RenderScene scene = two_boxes();
  for (const ViewAngles view : {ViewAngles{-60, 30}, ViewAngles{0, 0}, ViewAngles{90, 89.99}, ViewAngles{10, 90}}) {
    const Camera camera = frame_camera(scene, view, 4.0 / 3.0);
    const Projected centre = project(camera, 640, 480, Eigen::Vector3d(0.2, 0, 0));
    EXPECT_NEAR(centre.pixel.x(), 320.0, 1e-6);
    EXPECT_NEAR(centre.pixel.y(), 240.0, 1e-6);
    for (const RenderItem& item : {scene.items[0], scene.items[1]})
      for (const Eigen::Vector3d& v : item.mesh->vertices) {
        const Projected p = project(camera, 640, 480, item.X_WM * v);
        EXPECT_TRUE(p.in_front);
        EXPECT_GT(p.pixel.x(), 0.0);
        EXPECT_LT(p.pixel.x(), 640.0);
        EXPECT_GT(p.pixel.y(), 0.0);
        EXPECT_LT(p.pixel.y(), 480.0);
      }
    // Everything, the unframed floor included, lies between the clip planes.
    const double distance = (camera.eye_W - camera.target_W).norm();
    EXPECT_LT(camera.near_m, distance - 0.3);
    EXPECT_GT(camera.far_m, distance + 3.0);
  }
}

TEST(FrameCamera, ElevationPutsTheEyeAboveAndAzimuthTurnsItAboutZ) {
  const RenderScene scene = two_boxes();
  const Camera side = frame_camera(scene, ViewAngles{90, 0}, 1.0);
  EXPECT_NEAR(side.eye_W.x(), 0.2, 1e-9);
  EXPECT_GT(side.eye_W.y(), 0.3);
  EXPECT_NEAR(side.eye_W.z(), 0.0, 1e-9);
  const Camera high = frame_camera(scene, ViewAngles{90, 60}, 1.0);
  EXPECT_GT(high.eye_W.z(), 0.3);
}

TEST(Projection, AbovePointsAppearHigherAndBehindPointsAreFlagged) {
  Camera camera;
  camera.eye_W = Eigen::Vector3d(1, 0, 0);
  camera.target_W = Eigen::Vector3d::Zero();
  const Projected centre = project(camera, 100, 100, Eigen::Vector3d::Zero());
  EXPECT_NEAR(centre.pixel.x(), 50, 1e-9);
  EXPECT_NEAR(centre.pixel.y(), 50, 1e-9);
  EXPECT_LT(project(camera, 100, 100, Eigen::Vector3d(0, 0, 0.1)).pixel.y(), 50);
  EXPECT_FALSE(project(camera, 100, 100, Eigen::Vector3d(2, 0, 0)).in_front);
  // The pinhole model: 0.1 m at 1 m distance is 0.1 / tan(fov/2) half-heights.
  const double expected = 50 - 50 * 0.1 / std::tan(35.0 / 2 * M_PI / 180);
  EXPECT_NEAR(project(camera, 100, 100, Eigen::Vector3d(0, 0, 0.1)).pixel.y(), expected, 1e-9);
}

}  // namespace
}  // namespace graspsim
