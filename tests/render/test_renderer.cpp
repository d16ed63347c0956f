// Pixels of known scenes: where a sphere appears, what a moved camera does, the stored reference image.
#include "sim/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <thread>

#include "objects/error.hpp"
#include "objects/mesh.hpp"
#include "sim/render/image.hpp"

namespace graspsim {
namespace {

const Eigen::Vector4d kRed(0.9, 0.1, 0.1, 1.0);

RenderScene sphere_at(const Eigen::Vector3d& center, double radius, const Eigen::Vector4d& rgba = kRed) {
  RenderScene scene;
  RenderItem item;
  item.name = "sphere";
  item.mesh = std::make_shared<const TriangleMesh>(primitive_mesh(Primitive::sphere(radius), 48));
  item.X_WM.translation() = center;
  item.rgba = rgba;
  scene.items.push_back(item);
  return scene;
}

Camera looking_down_x(const Eigen::Vector3d& target) {
  Camera camera;
  camera.eye_W = target + Eigen::Vector3d(1.0, 0.0, 0.0);
  camera.target_W = target;
  camera.near_m = 0.1;
  camera.far_m = 10.0;
  return camera;
}

bool is_background(const std::array<std::uint8_t, 4>& p, const Eigen::Vector3d& background) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(p[static_cast<std::size_t>(c)]) - int(std::lround(255 * background[c]))) > 1) return false;
  return true;
}

// Red dominates green and blue where the sphere is: lit red, whatever the shading.
bool is_red(const std::array<std::uint8_t, 4>& p) { return p[0] > 100 && p[0] > 3 * p[1] && p[0] > 3 * p[2]; }

TEST(Renderer, SphereAppearsInItsColourAtItsProjectedCentreAndBackgroundElsewhere) {
  const RenderScene scene = sphere_at(Eigen::Vector3d(0.0, 0.02, 0.0), 0.05);
  const Camera camera = looking_down_x(Eigen::Vector3d::Zero());
  const Image image = render(scene, camera, {160, 120, 4});
  ASSERT_EQ(image.width, 160);
  ASSERT_EQ(image.height, 120);
  const Projected centre = project(camera, 160, 120, Eigen::Vector3d(0.0, 0.02, 0.0));
  ASSERT_TRUE(centre.in_front);
  // The sphere is at +y, which is right in the picture for a camera on +x looking back with z up.
  EXPECT_GT(centre.pixel.x(), 82.0);
  EXPECT_TRUE(is_red(image.pixel(int(centre.pixel.x()), int(centre.pixel.y()))));
  EXPECT_TRUE(is_background(image.pixel(2, 2), scene.background));
  EXPECT_TRUE(is_background(image.pixel(157, 117), scene.background));
  EXPECT_TRUE(is_background(image.pixel(150, 60), scene.background));
}

TEST(Renderer, MovingTheCameraMovesTheSphereTheOtherWay) {
  const RenderScene scene = sphere_at(Eigen::Vector3d::Zero(), 0.03);
  Camera left = looking_down_x(Eigen::Vector3d::Zero());
  Camera right = left;
  right.eye_W.y() += 0.15;  // the camera moves right (toward +y), so the sphere moves left in the picture
  right.target_W.y() += 0.15;
  auto red_centroid_x = [](const Image& image) {
    double sum = 0;
    int count = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        if (is_red(image.pixel(x, y))) sum += x, ++count;
    return count ? sum / count : -1.0;
  };
  const double x_before = red_centroid_x(render(scene, left, {200, 100, 4}));
  const double x_after = red_centroid_x(render(scene, right, {200, 100, 4}));
  ASSERT_GT(x_before, 0);
  ASSERT_GT(x_after, 0);
  EXPECT_NEAR(x_before, 100.0, 1.0);
  const double expected = project(right, 200, 100, Eigen::Vector3d::Zero()).pixel.x();
  EXPECT_LT(x_after, x_before - 20);
  EXPECT_NEAR(x_after, expected, 1.5);
}

TEST(Renderer, TranslucentItemsShowWhatIsBehindThem) {
  RenderScene scene = sphere_at(Eigen::Vector3d::Zero(), 0.03);
  RenderItem veil = sphere_at(Eigen::Vector3d(0.3, 0.0, 0.0), 0.06, Eigen::Vector4d(0.1, 0.1, 0.9, 0.4)).items[0];
  scene.items.push_back(veil);
  const Image image = render(scene, looking_down_x(Eigen::Vector3d::Zero()), {100, 100, 4});
  const auto centre = image.pixel(50, 50);
  EXPECT_GT(centre[0], 60);  // red shows through the blue veil
  EXPECT_GT(centre[2], 60);  // and the veil is there
}

TEST(Renderer, EdgesAreAntiAliased) {
  const RenderScene scene = sphere_at(Eigen::Vector3d::Zero(), 0.05);
  const Image image = render(scene, looking_down_x(Eigen::Vector3d::Zero()), {120, 120, 4});
  int partial = 0;  // pixels between the background and the sphere's colour on a row across the silhouette
  for (int x = 0; x < 120; ++x) {
    const auto p = image.pixel(x, 60);
    if (!is_background(p, scene.background) && !is_red(p)) ++partial;
  }
  EXPECT_GE(partial, 2);
}

TEST(Renderer, MatchesTheStoredReferenceImage) {
  RenderScene scene = sphere_at(Eigen::Vector3d(0.0, 0.0, 0.03), 0.03);
  RenderItem box;
  box.name = "box";
  box.mesh = std::make_shared<const TriangleMesh>(primitive_mesh(Primitive::box(Eigen::Vector3d(0.08, 0.06, 0.01))));
  box.X_WM.translation() = Eigen::Vector3d(0, 0, -0.01);
  box.rgba = Eigen::Vector4d(0.3, 0.6, 0.9, 1.0);
  scene.items.push_back(box);
  RenderItem cone = sphere_at(Eigen::Vector3d(0.0, 0.05, 0.03), 0.02, Eigen::Vector4d(0.1, 0.8, 0.2, 0.4)).items[0];
  scene.items.push_back(cone);
  scene.border = Eigen::Vector3d(0.1, 0.7, 0.2);
  const Camera camera = frame_camera(scene, ViewAngles{-50.0, 35.0}, 96.0 / 72.0);
  const Image image = render(scene, camera, {96, 72, 4});
  const std::string reference = std::string(GRASPSIM_SOURCE_DIR) + "/tests/render/data/reference_scene.png";
  if (std::getenv("GRASPSIM_UPDATE_REFERENCE")) write_png(reference, image);
  const Image stored = read_png(reference);
  // llvmpipe is deterministic on one machine; allow for another Mesa's rounding on a few edge pixels.
  EXPECT_LE(differing_pixel_fraction(image, stored, 8), 0.01);
  EXPECT_LE(differing_pixel_fraction(image, stored, 40), 0.002);
}

TEST(Renderer, SameSceneGivesTheSamePixelsOnAnotherThreadsContext) {
  const RenderScene scene = sphere_at(Eigen::Vector3d::Zero(), 0.04);
  const Camera camera = looking_down_x(Eigen::Vector3d::Zero());
  const Image here = render(scene, camera, {64, 48, 4});
  Image there;
  std::thread([&] { there = render(scene, camera, {64, 48, 4}); }).join();
  EXPECT_EQ(differing_pixel_fraction(here, there, 0), 0.0);
  // A different size on the same thread's context afterwards still works.
  EXPECT_EQ(render(scene, camera, {32, 32, 1}).width, 32);
}

TEST(Renderer, ImpossibleSizesAreRejectedBeforeDrawing) {
  const RenderScene scene = sphere_at(Eigen::Vector3d::Zero(), 0.04);
  const Camera camera = looking_down_x(Eigen::Vector3d::Zero());
  for (auto [w, h] : {std::pair{0, 10}, std::pair{10, -1}, std::pair{8193, 10}}) {
    try {
      render(scene, camera, {w, h, 4});
      ADD_FAILURE() << w << " x " << h << " rendered";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("must be 1 to 8192 pixels"), std::string::npos) << e.what();
    }
  }
}

TEST(Renderer, ContextIsCoreProfileOfLlvmpipeOrAnotherMesaDriver) {
  const std::string info = renderer_info();
  EXPECT_NE(info.find("Core Profile"), std::string::npos) << info;
}

}  // namespace
}  // namespace graspsim
