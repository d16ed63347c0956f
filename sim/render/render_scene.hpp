#pragma once
// What the renderer draws: a list of coloured triangle meshes at poses in the world, and a camera.
//
// Frames: W the world (z up, the robot's root link frame); M a mesh's own frame, placed by X_WM. The camera looks
// from eye_W at target_W with up_W roughly up; image x runs right and y down, pixel centres at (i + 0.5, j + 0.5).
// Units: m, degrees where a name says so. Pure values: building, framing and projecting never touch OpenGL.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "objects/mesh.hpp"

namespace graspsim {

// One mesh to draw. Items with alpha < 1 are drawn translucent, after the opaque ones, back to front.
struct RenderItem {
  std::string name;  // "robot/<link>", "object", "table", "contact/planned/0", ...: the glTF node name
  std::shared_ptr<const TriangleMesh> mesh;
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  Eigen::Vector4d rgba = Eigen::Vector4d(0.7, 0.7, 0.7, 1.0);  // linear colour in [0, 1]
  bool frame = true;  // the automatic camera keeps this item in view (the table is not framed)
};

struct RenderScene {
  std::vector<RenderItem> items;
  Eigen::Vector3d background = Eigen::Vector3d(0.93, 0.94, 0.96);  // rgb in [0, 1]
  std::optional<Eigen::Vector3d> border;  // rgb of a frame painted round the picture (the trial's outcome)
};

struct Camera {
  Eigen::Vector3d eye_W = Eigen::Vector3d(1.0, -1.0, 1.0);
  Eigen::Vector3d target_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();
  double fov_y_deg = 35.0;  // vertical field of view
  double near_m = 0.01, far_m = 20.0;
};

// A direction to look from: the eye lies at azimuth (about z, from +x) and elevation (above the horizontal).
struct ViewAngles {
  double azimuth_deg = -60.0;
  double elevation_deg = 30.0;
};

// A sphere enclosing every vertex of the items (all of them, or only those with frame set): centre and radius.
// nullopt when there is no vertex.
struct BoundingSphere {
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};
std::optional<BoundingSphere> bounding_sphere(const RenderScene& scene, bool framed_only);

// A camera looking from `view` at the framed items so that they fill the picture of aspect width / height with a
// margin (1 = touching the edge), near and far planes from all items. With nothing framed, it looks at the origin.
Camera frame_camera(const RenderScene& scene, const ViewAngles& view, double aspect, double fov_y_deg = 35.0,
                    double margin = 1.15);

// 4 x 4 matrices in OpenGL conventions (column vectors, clip z in [-w, w]).
Eigen::Matrix4d view_matrix(const Camera& camera);
Eigen::Matrix4d projection_matrix(const Camera& camera, double aspect);

// Where a world point appears in a width x height picture: pixel coordinates (x right, y down, from the top-left
// corner) and whether it lies in front of the camera.
struct Projected {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  bool in_front = false;
};
Projected project(const Camera& camera, int width, int height, const Eigen::Vector3d& p_W);

}  // namespace graspsim
