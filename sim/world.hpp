#pragma once
// A physics world for one grasp trial: an immutable WorldModel (robot bodies, object, table, physics settings;
// shared read-only between trials on any number of threads) and a World, the mutable Bullet state of one trial.
//
// Frames: W is the world (z up, gravity -z); for a fixed-base robot W is the robot's root link frame unless
// WorldModelOptions::X_WR says otherwise. O is the object frame (ObjectModel), C a body's centre-of-mass frame
// (principal axes). Units: metres, kilograms, seconds, radians, N, N m.
// Bullet stays inside sim/*.cpp: nothing here includes a Bullet header.
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "objects/object_model.hpp"
#include "robots/robot_model.hpp"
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

// One link of the multibody, prepared from the RobotModel: a link and every link welded to it by fixed joints.
struct SimBody {
  int link = -1;         // RobotModel link
  int parent_body = -1;  // index into WorldModel::bodies, -1 for the root
  int joint = -1;        // RobotModel joint from the parent (-1 for the root)
  double mass = 0.0;                                      // [kg]
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();  // about the COM, principal axes [kg m^2]
  Eigen::Isometry3d X_LC = Eigen::Isometry3d::Identity();  // COM frame (principal axes) in the body link's frame
  std::vector<SimShape> shapes;                            // in the body link's frame, merged links' included
  bool hand = false;     // part of the hand (contacts with the object count for "held")
};

struct TableModel {
  Eigen::Vector3d top_center_W = Eigen::Vector3d(0.6, 0.0, 0.0);  // centre of the top face [m]
  Eigen::Vector3d half_extents = Eigen::Vector3d(0.3, 0.3, 0.02);  // [m]
  double friction = 1.0;  // multiplied by the object's mu (Bullet multiplies the two values)
};

// Bullet shapes for an object, in its COM frame, plus its mass properties (object_physics below).
struct ObjectPhysics {
  std::vector<SimShape> shapes;
  Eigen::Isometry3d X_OC = Eigen::Isometry3d::Identity();
  double mass = 0.0;
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();
  int convex_pieces = 0;
  double volume = 0.0;
};
enum class BaseMode { fixed, floating };

struct WorldModelOptions {
  BaseMode base_mode = BaseMode::fixed;
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();  // fixed base: robot root link in W
  // Floating base: the link that becomes the free-floating root (the hand); -1: the RobotModel root. Only the
  // subtree below it is simulated. Its initial pose is X_WB_floating.
  int floating_root_link = -1;
  Eigen::Isometry3d X_WB_floating = Eigen::Isometry3d::Identity();
  std::vector<int> hand_links;  // RobotModel links that form the hand (friction finger_friction, counted as "hand")
  // Joints simulated as fixed at these values (RobotModel joint -> value; their mimic followers follow).
  std::map<int, double> locked_joints;
  std::map<int, double> effort_overrides;  // RobotModel joint -> effort limit [N m or N] replacing the URDF's
  double default_effort = 1.0;             // for joints whose URDF effort is 0 and that have no override
  double effort_scale = 1.0;               // multiplies every effort limit (e.g. a stronger arm)
  // Object placement: its frame's orientation in W, and the xy of its origin; z is chosen so it rests on the
  // table top (lowest point of its geometry on the top face).
  Eigen::Matrix3d R_WO = Eigen::Matrix3d::Identity();
  Eigen::Vector2d object_xy_W = Eigen::Vector2d(0.6, 0.0);
  TableModel table;
  PhysicsSettings physics;
  double object_friction = 0.5;   // the planner's mu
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
  Eigen::Isometry3d X_WB0 = Eigen::Isometry3d::Identity();  // initial pose of the root link frame in W
  std::vector<SimBody> bodies;     // root first, parents before children
  std::vector<int> body_of_link;   // RobotModel link -> index into bodies, -1 when not simulated
  std::vector<Eigen::Isometry3d> X_BL;  // RobotModel link frame in its body's link frame (fixed joints merged)
  std::vector<double> joint_effort;  // per RobotModel joint: effort limit used by the motors [N m or N]
  // Object: shapes in its COM frame C.
  std::string object_name;
  std::vector<SimShape> object_shapes;
  Eigen::Isometry3d X_OC = Eigen::Isometry3d::Identity();  // COM frame in the object frame
  double object_mass = 0.0;                                 // [kg]
  Eigen::Vector3d object_inertia = Eigen::Vector3d::Zero(); // principal, about the COM [kg m^2]
  int object_convex_pieces = 0;   // pieces of a concave mesh's decomposition (1 for convex)
  // Symmetry of the object's shape: rotations it does not show are not counted as the object turning in the hand
  // (a sphere rolling between the fingers is still held). none: meshes and boxes; axial: cylinder, cone.
  enum class Symmetry { none, axial, full };
  Symmetry object_symmetry = Symmetry::none;
  Eigen::Vector3d object_axis_O = Eigen::Vector3d::UnitZ();  // unit, object frame (axial symmetry)
  Eigen::Isometry3d X_WO0 = Eigen::Isometry3d::Identity();  // initial object pose, resting on the table
  double object_friction = 0.5, finger_friction = 1.0, spinning_friction = 0.0, rolling_friction = 0.0;
  TableModel table;
  PhysicsSettings physics;
};

// Builds the world description. Throws InputError (robot or object file) when a body cannot be simulated.
WorldModel make_world_model(std::shared_ptr<const RobotModel> robot, const ObjectModel& object,
                            const WorldModelOptions& options);

ObjectPhysics object_physics(const ObjectModel& object, double default_density_kg_m3, double fallback_mass_kg);

// Contacts between the object and everything else, at the current step.
struct ObjectContacts {
  int hand_points = 0;            // manifold points hand-object (distance <= 0.5 mm)
  int hand_links_touching = 0;    // distinct hand links in contact
  bool table_touching = false;
  double hand_force_n = 0.0;      // sum of |contact force| over hand points [N]
  double max_penetration_m = 0.0; // deepest object contact now [m]
};

// Physics trouble, counted (never printed).
struct PhysicsHealth {
  int nan_steps = 0;               // steps after which some state was not finite
  int deep_penetration_steps = 0;  // steps with a contact deeper than PhysicsSettings::deep_penetration_m
  double max_penetration_m = 0.0;  // deepest contact seen, any pair [m]
};

// The Bullet state of one trial. Not copyable; one per thread.
class World {
 public:
  explicit World(std::shared_ptr<const WorldModel> model);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldModel& model() const { return *model_; }
  double time() const;  // simulated seconds since construction
  long steps() const;
  void step();          // one fixed step of PhysicsSettings::time_step_s

  // Joints, by RobotModel joint index (non-fixed joints of the simulated subtree).
  bool simulated(int joint) const;
  double joint_position(int joint) const;
  double joint_velocity(int joint) const;
  // Teleports a joint (and its mimic followers) with zero velocity; only before motion starts.
  void reset_joint(int joint, double position);
  // Motor target: position (and feed-forward velocity) with gain kp, the fraction of the position error the motor
  // asks to remove in one step (a gain in 1/s times the time step), or pure velocity. max_effort < 0 uses the joint's effort limit. Mimic followers cannot be driven (their gear does).
  void set_position_target(int joint, double position, double velocity = 0.0, double kp = 0.05,
                           double max_effort = -1.0);
  void set_velocity_target(int joint, double velocity, double max_effort = -1.0);

  Eigen::Isometry3d link_pose(int link) const;  // X_WL
  Eigen::Isometry3d object_pose() const;        // X_WO
  Eigen::Vector3d object_velocity() const;      // of the COM, in W [m/s]

  // Floating base: the pose the base is driven to from the next step on (PhysicsSettings::base_tracking_gain).
  void set_base_target(const Eigen::Isometry3d& X_WB);
  Eigen::Isometry3d base_pose() const;  // X_WB of the root link

  void set_gravity(const Eigen::Vector3d& g_W);
  // Whether the robot collides with the object (off while the object settles and the arm moves in from home).
  void set_robot_object_collision(bool enabled);
  ObjectContacts object_contacts() const;
  std::vector<int> object_contact_bodies() const;  // indices into WorldModel::bodies touching the object now
  // Every touching hand-object manifold point now (in manifold order, so deterministic).
  struct ContactPoint {
    int body = -1;                  // index into WorldModel::bodies
    Eigen::Vector3d point_W;        // on the hand link's surface [m]
    Eigen::Vector3d normal_W;       // unit, from the hand link into the object
    double distance_m = 0.0;        // < 0: overlap
    double normal_force_n = 0.0;    // last step's normal force [N]
  };
  std::vector<ContactPoint> object_contact_points() const;
  // Every touching pair now, deepest first: names are link names, "object" or "table" (diagnostics).
  struct ContactPair {
    std::string a, b;
    double penetration_m = 0.0;  // > 0: overlap
    int points = 0;
  };
  std::vector<ContactPair> contact_pairs() const;
  const PhysicsHealth& health() const;

 private:
  struct Impl;
  std::shared_ptr<const WorldModel> model_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspsim
