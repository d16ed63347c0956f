#pragma once
// The Bullet world of one grasp trial: the mutable state (robot, object and table bodies, contacts, time) of a
// WorldModel (sim/world_model.hpp), which it shares read-only with any number of other worlds on other threads.
//
// Frames: W is the world (z up, gravity -z); O the object frame; L a robot link frame. Units: metres, kilograms,
// seconds, radians, N, N m.
// Bullet stays inside sim/*.cpp: nothing here includes a Bullet header.
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "sim/world_model.hpp"

namespace graspsim {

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
  double penetration_m = 0.0;      // deepest contact after the last step, any pair [m]
};

// The Bullet state of one trial, built from the shared model and the trial's start. Not copyable; one per thread.
class World {
 public:
  World(std::shared_ptr<const WorldModel> model, const WorldStart& start);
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
  Eigen::Vector3d object_angular_velocity() const;  // in W [rad/s]
  Eigen::Vector3d object_com() const;           // p_W of the object's centre of mass [m]

  // An external load on the object about its centre of mass, applied at every step until changed (zero: none).
  // The torque is given to the object as the angular velocity increment I^-1 tau dt before each step: Bullet's
  // friction rows leave an applied torque out (it would be resisted one step late and creep), and with the
  // increment a friction couple holds up to its analytic limit.
  void set_object_load(const Eigen::Vector3d& force_W, const Eigen::Vector3d& torque_W);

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
    Eigen::Vector3d friction_force_W = Eigen::Vector3d::Zero();  // last step's friction force on the object [N]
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
  const BodyLayout& layout() const;  // the bodies as this world's start placed them

 private:
  struct Impl;
  std::shared_ptr<const WorldModel> model_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspsim
