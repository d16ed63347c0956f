#pragma once
// The grip a trial commands and what the force-limited analysis predicts of it: the physics tests' loads as
// wrenches, finger normal forces chosen from the planned contacts, the resisted scale of every load with those
// forces, the weak direction of a grasp that is not force closure, and whether the hand is strong enough.
//
// The targets: forces that cancel on the object (planner/force_limited.hpp internal_squeeze, every finger
// pressing, the palm a passive support) and, with friction taken as friction_factor x mu, resist every test load
// at safety_factor x its size; so they scale with the object's weight. The prediction is then the resisted
// scale at the real mu with exactly those normal forces as limits (the palm's limit: what a rigid support gives,
// taken as kPassiveSupportFactor x the largest finger force). s >= 1 predicts a held grasp. Targets beyond the
// hand's strength are scaled down to it (GripPrediction::scaled_to_strength); a force-closure grasp that needs
// them is beyond the hand's strength, and so is one for which no targets exist: a test load that the contacts
// cannot resist at all with friction_factor x mu (force closure only with more of its friction). Where no forces
// cancel, the ones that push the object least (least_push_squeeze), scaled down to what the object bears on the
// table (GripPolicy::unbalanced_push_fraction).
//
// Test loads (object frame O, newtons and newton-metres about the centre of mass, physical units):
//   gravity_+x_palm ... gravity_-z_palm: the weight m g along each palm axis (the gravity phase);
//   torque_+x_palm ... torque_-z_palm:   m g x lever about each palm axis (the torque probes);
//   weak_direction: for a grasp that is not force closure, the unresisted wrench u scaled so that its force is
//   at most m g and its torque at most m g x lever, the larger of the two reaching it (the weak-direction probe).
// lever = torque_lever_fraction x the mean distance of the planned contacts from the centre of mass.
// Pure functions; deterministic.
#include <Eigen/Geometry>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "objects/grasp.hpp"
#include "planner/contact.hpp"
#include "robots/grasp_pose.hpp"
#include "robots/hand_description.hpp"

namespace graspsim::pipeline {

struct GripPolicy {
  // true: the fingers are force-controlled to the targets (sim/README.md). false (default): each closing joint a
  // spring preloaded to its share of the targets, which on line and face contacts holds more than force control
  // does today (measured on the five shipped objects and three paper scenarios: 30 of 48 force-closure grasps
  // held against 11 of 48); the execution comparison uses the forces measured.
  bool force_control = false;
  double safety_factor = 2.0;        // the targets resist every test load at this multiple...
  double friction_factor = 0.8;      // ...with friction taken as this fraction of mu
  double torque_lever_fraction = 0.25;  // of the contacts' mean distance from the centre of mass
  double max_normal_force_n = 60.0;  // a sane bound per finger: targets above it are beyond the hand's strength
  // A squeeze that cannot cancel pushes the object before the lift. Its targets are scaled down so that the net
  // force they leave lifts the object by at most this fraction of its weight and slides it by at most this
  // fraction of what the table's friction holds (table_friction x its weight and the push's downward part): the
  // object stays where the fingers were planned while they squeeze, and the lift tests what they hold.
  // table_friction is the product mu of table and object; 0 (default): no table, no such limit.
  double unbalanced_push_fraction = 0.5;
  double table_friction = 0.0;
  // A squeeze in which some finger presses more than this multiple of the least each finger must (1) does not
  // count as one that cancels: the forces that push least are used instead.
  double max_squeeze_ratio = 100.0;
  int cone_edges = 8;
};

// The palm, a passive rigid support, may press up to this multiple of the largest finger target.
inline constexpr double kPassiveSupportFactor = 5.0;

struct TestLoad {
  std::string name;
  Wrench w_O = Wrench::Zero();  // object frame, about the centre of mass [N, N m]
};

// The twelve gravity and torque loads for the palm at X_OP, mass m [kg], gravity g [m/s^2], lever [m].
std::vector<TestLoad> default_test_loads(const Eigen::Isometry3d& X_OP, double mass_kg, double gravity_mps2,
                                         double lever_m);

// lever_m for the policy: torque_lever_fraction x the mean distance of the contacts from p_OC.
double torque_lever(std::span<const Contact> contacts, const Eigen::Vector3d& p_OC, const GripPolicy& policy);

// The weak-direction load of a contact set that is not force closure (see the contract above); nullopt for
// force closure.
std::optional<Wrench> weak_direction_load(std::span<const Contact> contacts, const Eigen::Vector3d& p_OC,
                                          double weight_n, double lever_m, int cone_edges);

struct GripPrediction {
  std::vector<double> contact_normal_force_n;  // per planned contact: the target (palm: its balancing share)
  std::vector<double> finger_normal_force_n;   // per robot finger (RobotDescription::fingers): its target
  std::vector<TestLoad> loads;                 // the default loads, then weak_direction when there is one
  std::vector<double> resisted_scale;          // per load: at mu with the targets as limits
  double min_resisted_scale = 0.0;
  bool squeeze_cancels = false;  // the targets cancel on the object (false: no squeeze within max_squeeze_ratio
                                 // exists; the targets are the forces that push least)
  double strength_ratio = 0.0;   // largest (|J^T f| + mu N |J_t|) / effort limit over the closing joints at the
                                 // grasp (J_t: the pad's motion along the surface), for the targets with the
                                 // safety margin
  // Targets the hand cannot give (strength_ratio > 1, or a finger above max_normal_force_n) are scaled down to
  // its limits, and the prediction above is made for them. Such a force-closure grasp is beyond the hand's
  // strength (its grip has no margin): not simulated, and not compared. One that is not force closure is
  // simulated with the scaled targets. A force-closure grasp with a load no forces resist at the reduced
  // friction is beyond the hand's strength too (no grip, however strong, has the margin), its targets unscaled.
  bool scaled_to_strength = false;
  bool beyond_hand_strength = false;
  std::string strength_reason;   // which joint or bound, when scaled or beyond
};

// contacts: the planned contacts (object frame); pose: their solved grasp pose (its residuals say which finger
// reaches which contact); X_WO: the object pose the pose was solved for; p_OC: centre of mass in O; joint_effort:
// per RobotModel joint, the simulator's effort limits. mu_scale: the planner's friction is in the contacts.
GripPrediction predict_grip(std::span<const Contact> contacts, const GraspPose& pose, const RobotDescription& robot,
                            const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& p_OC, double mass_kg,
                            double gravity_mps2, std::span<const double> joint_effort, const GripPolicy& policy);

}  // namespace graspsim::pipeline
