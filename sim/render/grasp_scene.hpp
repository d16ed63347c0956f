#pragma once
// A grasp to picture, as a plain value: link poses, the object's pose and the overlays. The pipeline (or the
// simulator's step callback) fills it from a plan or a trial's state, so the renderer never sees Bullet; compose()
// turns it into the meshes of a RenderScene.
//
// Frames: W the world (the robot's root link frame, z up), O the object frame, L a link frame. Every position and
// normal here is in W; the virtual primitive is in O and drawn at X_WO. Contact normals point INTO the object (the
// push direction, as in objects/grasp.hpp); a friction cone is drawn with its apex at the contact, opening out of
// the object round -n with half-angle atan(mu), so that it stays visible outside the surface. Units: m.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "objects/grasp.hpp"
#include "objects/mesh.hpp"
#include "objects/object_model.hpp"
#include "objects/primitive.hpp"
#include "objects/scene.hpp"
#include "robots/robot_model.hpp"
#include "sim/render/render_scene.hpp"

namespace graspsim {

// How a trial ended, as the colour of the picture's frame: green held, red dropped, orange beyond the hand's
// strength (the load exceeded what the grip could resist); none: no frame (a plan).
enum class SnapshotOutcome { none, held, dropped, beyond_hand_strength };

struct ContactMark {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();  // unit, into the object
  double friction = kDefaultFriction;              // mu: the cone's half-angle is atan(mu)
  HandPart part = HandPart::none;                  // its colour (planned contacts)
};

// A finger-print of the preformed grasp on the virtual primitive and the ray shot from it to the real surface.
struct PrintMark {
  HandPart part = HandPart::none;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();        // the print
  std::optional<Eigen::Vector3d> ray_end_W;             // where its ray hit the object (the contact), if drawn
};

struct GraspScene {
  std::vector<Eigen::Isometry3d> X_WL;                  // robot link poses, indexed like RobotModel::links; empty: no robot
  std::vector<int> drawn_links;                         // the links drawn; empty: every link
  std::optional<Eigen::Isometry3d> X_WO;                // object pose; nullopt: no object
  std::optional<TablePlacement> table;                  // the table, drawn as its box
  std::optional<Primitive> virtual_primitive;           // wireframe, pose in O (drawn only with X_WO)
  std::vector<PrintMark> prints;
  std::vector<ContactMark> planned_contacts;            // with friction cones and normals
  std::vector<ContactMark> physics_contacts;            // the contacts physics made (another colour, no cones)
  std::vector<int> touching_links;                      // links that touched the object without being planned
  SnapshotOutcome outcome = SnapshotOutcome::none;
};

// Which of a URDF link's geometries to draw.
enum class RobotGeometry { visual, collision };

// The robot's geometries as meshes, made once and shared by every snapshot (primitive shapes tessellated).
struct RobotAppearance {
  struct Part {
    int link = -1;
    std::shared_ptr<const TriangleMesh> mesh;
    Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();
    Eigen::Vector4d rgba = Eigen::Vector4d(0.7, 0.7, 0.7, 1.0);
  };
  std::vector<Part> parts;
  std::vector<std::string> link_names;  // indexed like RobotModel::links
};
RobotAppearance robot_appearance(const RobotModel& model, RobotGeometry geometry = RobotGeometry::visual);

// The object's surface as a mesh (a primitive tessellated with 64 segments), made once.
std::shared_ptr<const TriangleMesh> object_surface(const ObjectModel& object);

// Colours (rgb in [0, 1]) shared by the pictures and the glTF scenes.
Eigen::Vector4d object_colour();
Eigen::Vector4d hand_part_colour(HandPart part);  // thumb red, F1 green, F2 blue, palm yellow, none grey
Eigen::Vector3d outcome_colour(SnapshotOutcome outcome);

struct ComposeOptions {
  // Size of contact markers, cones and normals [m]; 0: from the object's size (its virtual primitive or surface).
  double marker_scale_m = 0.0;
  bool frame_robot = true;  // the automatic camera frames the robot's links too (false: object and overlays only)
  std::vector<int> framed_links;  // when frame_robot: only these links are framed (empty: every link)
};

// The meshes of a grasp scene: robot parts (touching links tinted), object, table and overlays, each named for
// glTF ("robot/<link>", "object", "table", "virtual_primitive", "print/<i>", "ray/<i>", "contact/planned/<i>",
// "cone/planned/<i>", "normal/planned/<i>", "contact/physics/<i>", "normal/physics/<i>"). `robot` may be null
// when scene.X_WL is empty; `object` may be null when scene.X_WO is unset.
RenderScene compose(const GraspScene& scene, const RobotAppearance* robot, std::shared_ptr<const TriangleMesh> object,
                    const ComposeOptions& options = {});

}  // namespace graspsim
