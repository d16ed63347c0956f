#pragma once
// The immutable description of a grasp world: robot bodies, object, table and physics settings, built once and
// shared read-only by every World (sim/world.hpp) of a run, on any number of threads.
//
// Frames: W is the world (z up, gravity -z); for a fixed-base robot W is the robot's root link frame unless
// WorldModelOptions::X_WR says otherwise. O is the object frame (ObjectModel), C a body's centre-of-mass frame
// (principal axes). Units: metres, kilograms, seconds, radians, N, N m.
// No Bullet types here.
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "objects/grasp.hpp"
#include "objects/object_model.hpp"
#include "objects/scene.hpp"
#include "robots/robot_model.hpp"
#include "sim/collider.hpp"
#include "sim/physics_settings.hpp"

namespace graspsim {

// A collision shape prepared for Bullet: a native primitive or a convex hull, posed in its owner's frame.
struct SimShape {
  enum class Kind { box, sphere, cylinder, cone, capsule, convex };
  Kind kind = Kind::box;
  Eigen::Isometry3d X_FS = Eigen::Isometry3d::Identity();  // shape frame in the owner frame F
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box [m]
  double radius = 0.0;                                     // sphere, cylinder, cone (base), capsule [m]
  double height = 0.0;  // cylinder, cone: along local z; capsule: between its sphere centres, along z [m]
  std::vector<Eigen::Vector3d> points;                     // convex: hull vertices in the shape frame [m]
};

// One link of the multibody, prepared from the RobotModel: a link and every link welded to it by fixed joints or
// locked joints. Its mass properties and shapes are in SimBodyPhysics (they depend on the locked joints' values).
struct SimBody {
  int link = -1;         // RobotModel link
  int parent_body = -1;  // index into WorldModel::bodies, -1 for the root
  int joint = -1;        // RobotModel joint from the parent (-1 for the root)
  bool hand = false;     // part of the hand (contacts with the object count for "held")
};

// A body's mass properties and collision shapes, for one WorldStart (body_layout below).
struct SimBodyPhysics {
  double mass = 0.0;                                      // [kg]
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();  // about the COM, principal axes [kg m^2]
  Eigen::Isometry3d X_LC = Eigen::Isometry3d::Identity();  // COM frame (principal axes) in the body link's frame
  std::vector<SimShape> shapes;                            // in the body link's frame, merged links' included
};

// Bullet shapes for an object, in its COM frame, plus its mass properties (object_physics below).
struct ObjectPhysics {
  std::vector<SimShape> shapes;
  Eigen::Isometry3d X_OC = Eigen::Isometry3d::Identity();
  double mass = 0.0;
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();
  int convex_pieces = 0;
  double volume = 0.0;
  ObjectCollider collider;  // how the shapes were made (its pieces are moved into `shapes`)
};
enum class BaseMode { fixed, floating };

struct WorldModelOptions {
  BaseMode base_mode = BaseMode::fixed;
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();  // fixed base: robot root link in W
  // Floating base: the link that becomes the free-floating root (the hand); -1: the RobotModel root. Only the
  // subtree below it is simulated. Its initial pose is WorldStart::X_WB0.
  int floating_root_link = -1;
  std::vector<int> hand_links;  // RobotModel links that form the hand (friction finger_friction, counted as "hand")
  // RobotModel joints simulated as fixed (welded at their WorldStart::q values; their mimic followers follow).
  std::vector<int> locked_joints;
  // Per RobotModel joint (or empty): an effort limit [N m or N] replacing the URDF's; NaN keeps the URDF's.
  std::vector<double> effort_overrides;
  double default_effort = 1.0;             // for joints whose URDF effort is 0 and that have no override
  double effort_scale = 1.0;               // multiplies every effort limit (e.g. a stronger arm)
  // The scene the pipeline placed (objects/scene.hpp), taken as it is so that planner, grasp pose solver and
  // simulator agree on where the object is: the object's pose (normally place_object_on_table's) and the table
  // as a box under its top face.
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  TablePlacement table;
  double table_friction = 1.0;  // multiplied by the object's mu (Bullet multiplies the two values)
  // Rolling resistance of the table top [m] (Bullet's rolling friction, multiplied by the object's mu: the torque
  // against rolling is at most this x mu x the normal force). A faceted ball or a lumpy scan put down on its
  // lowest vertex tips and, with none, rolls on for centimetres before the hand comes; a real table stops it. The
  // fingers have none, so grasps keep the point contacts the planner assumes.
  double table_rolling_friction_m = 0.001;
  // make_world_model checks that the object's lowest collision point lies on the table top within this [m]
  // (the convex hull margin by default) plus the collider's own deviation from the mesh
  // (ObjectCollider::max_deviation_m): a placement made from other geometry than the collider's is reported.
  double rest_tolerance_m = 0.001;
  PhysicsSettings physics;
  double object_friction = kDefaultFriction;  // the planner's mu
  double finger_friction = 1.0;   // Bullet multiplies: finger 1 x object mu = mu
  double spinning_friction = 0.0; // soft-finger model only (torsional friction) [m]
  double rolling_friction = 0.0;  // soft-finger model only
  double default_density_kg_m3 = 500.0;  // when the object has neither mass nor density
  double fallback_mass_kg = 0.3;         // when the volume cannot be computed
  // The object's collision shapes and mass properties prepared once (object_physics below) for many worlds of
  // the same object: a concave mesh's decomposition is not redone. Null: computed from the object.
  std::shared_ptr<const ObjectPhysics> object_physics;
};

struct WorldModel {
  std::shared_ptr<const RobotModel> robot;
  BaseMode base_mode = BaseMode::fixed;
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();  // fixed base: pose of the root link frame in W
  std::vector<SimBody> bodies;     // root first, parents before children
  std::vector<int> body_of_link;   // RobotModel link -> index into bodies, -1 when not simulated
  std::vector<int> links;          // the simulated RobotModel links, parents first (the root's subtree)
  std::vector<int> locked_joints;  // WorldModelOptions::locked_joints: their values come from WorldStart::q
  std::vector<bool> joint_locked;  // per RobotModel joint: welded (locked_joints and their mimic followers)
  std::vector<std::vector<SimShape>> link_shapes;  // per RobotModel link: collision shapes in the link frame
  std::vector<double> joint_effort;  // per RobotModel joint: effort limit used by the motors [N m or N]
  // Object: shapes in its COM frame C.
  std::string object_name;
  std::vector<SimShape> object_shapes;
  Eigen::Isometry3d X_OC = Eigen::Isometry3d::Identity();  // COM frame in the object frame
  double object_mass = 0.0;                                 // [kg]
  Eigen::Vector3d object_inertia = Eigen::Vector3d::Zero(); // principal, about the COM [kg m^2]
  int object_convex_pieces = 0;   // pieces of a concave mesh's decomposition (1 for convex)
  ObjectCollider object_collider;  // how the object's shapes were made (no pieces: they are object_shapes)
  // Symmetry of the object's shape: rotations it does not show are not counted as the object turning in the hand
  // (a sphere rolling between the fingers is still held). full: sphere; axial: cylinder, cone; a mesh whose
  // virtual primitive is a sphere or a cylinder and which lies on it to within 2% of its radius counts as that
  // primitive; none: boxes and every other mesh.
  enum class Symmetry { none, axial, full };
  Symmetry object_symmetry = Symmetry::none;
  Eigen::Vector3d object_axis_O = Eigen::Vector3d::UnitZ();  // unit, object frame (axial symmetry)
  // The point whose displacement in the hand counts as slip, in the object frame: the centre of a sphere, a point
  // on the axis of an axial shape (the rotations the shape does not show leave it in place), the centre of mass
  // otherwise. Never the object frame's origin, which a scan leaves anywhere.
  Eigen::Vector3d object_center_O = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_WO0 = Eigen::Isometry3d::Identity();  // initial object pose: WorldModelOptions::X_WO
  // Lowest point of the object's collision shapes at X_WO0 minus the table top [m] (|.| <= rest_tolerance_m +
  // the collider's deviation).
  double object_rest_gap_m = 0.0;
  double object_friction = kDefaultFriction, finger_friction = 1.0, spinning_friction = 0.0, rolling_friction = 0.0;
  TablePlacement table;
  double table_friction = 1.0;
  double table_rolling_friction_m = 0.0;
  PhysicsSettings physics;
};

// The state a World starts from, per trial; the WorldModel stays the same for every trial of a run.
struct WorldStart {
  // Floating base: initial pose of the root link frame in W. A fixed base stands at WorldModel::X_WR.
  Eigen::Isometry3d X_WB0 = Eigen::Isometry3d::Identity();
  // RobotModel::nq values by Joint::q_index: the locked joints are welded at theirs (mimic followers at
  // multiplier x value + offset); other entries are not read. May be empty when no joint is locked.
  Eigen::VectorXd q;
};

// Builds the world description. Throws InputError (robot or object file) when a body cannot be simulated, and
// std::invalid_argument when the object at options.X_WO does not rest on the table top (its lowest collision
// point more than rest_tolerance_m above or below it).
WorldModel make_world_model(std::shared_ptr<const RobotModel> robot, const ObjectModel& object,
                            const WorldModelOptions& options);

// The bodies as one start places them: each link's frame in its body's link frame (fixed joints and locked
// joints, at the start's values, merge links) and each body's mass properties and shapes.
struct BodyLayout {
  std::vector<Eigen::Isometry3d> X_BL;  // per RobotModel link: its frame in its body's link frame
  std::vector<SimBodyPhysics> bodies;   // per WorldModel body
};
// Throws std::invalid_argument when a joint is locked and start.q is not of size nq.
BodyLayout body_layout(const WorldModel& model, const WorldStart& start);

// Mass properties from the object's primitive or mesh (uniform density), and its collider (sim/collider.hpp:
// bounded convex pieces, looked up in and stored to `cache_dir` when given).
ObjectPhysics object_physics(const ObjectModel& object, double default_density_kg_m3, double fallback_mass_kg,
                             const ColliderSettings& collider = {},
                             const std::optional<std::filesystem::path>& cache_dir = std::nullopt);

// Lowest height (world z) of the object's collision shapes, the object at X_WO [m].
double object_lowest_z(const WorldModel& model, const Eigen::Isometry3d& X_WO);

// The part of an object's rotation R_delta (object frame to object frame, e.g. R_PO_ref^T R_PO) that its shape
// does not show: all of it for a sphere, its twist about the axis for an axial shape, none (identity) otherwise.
// Applied about object_center_O, it takes a point fixed in the hand back to where the hand put it on the shape.
Eigen::Matrix3d unseen_rotation(const WorldModel& model, const Eigen::Matrix3d& R_delta);

}  // namespace graspsim
