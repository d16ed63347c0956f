#pragma once
// One grasp trial in physics: approach, close, a force-controlled squeeze, a smooth lift and hold, gravity along
// the six palm axes, torque probes about the three palm axes, a probe along a weak direction, a smooth shake, and
// optionally ramped breakaway probes; held or dropped after every phase, with the phase that ended the grasp.
//
// The trial knows nothing of the planner: it takes a grasp as a palm pose in the object frame plus finger and
// arm joint values (what the robot's grasp pose solver returns) and reports observations as plain values. The
// caller carries the prediction (force closure, J, epsilon) alongside.
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/world.hpp"

namespace graspsim {

// How the fingers hold their grip torques (TrialGrasp::grip_normal_force_n).
enum class GripControl {
  // Each closing joint is a spring preloaded to its torque that pushes harder when pushed back (up to its
  // effort limit) and less when it advances: the finger does not give way. Each finger's springs are rescaled
  // until its measured normal force is its target, up to the end of the hold.
  spring,
  // Each finger is force-controlled: its torques ramp in, are rescaled until its measured normal force is its
  // target, and are kept (the spring's anchor follows an advancing joint) wherever the finger goes.
  force,
};

// What to execute. Joint indices are RobotModel joints; configurations are RobotModel::nq vectors by
// Joint::q_index, as in robots/.
struct TrialGrasp {
  int palm_link = -1;
  Eigen::Isometry3d X_OP = Eigen::Isometry3d::Identity();  // palm link frame at the grasp, in the object frame
  Eigen::Vector3d approach_P = Eigen::Vector3d::UnitZ();   // unit: the palm moves along it to the object (palm frame)
  Eigen::VectorXd q;  // the grasp configuration (nq); its finger joints' entries are used (spread joints held there)
  // Per RobotModel joint: +1 / -1, the direction that closes; 0 for a joint that does not close (spread joints,
  // joints outside the fingers). Empty: none closes.
  std::vector<int> closing_sign;
  // The joints of each finger, base to tip: the finger joints. A closing joint stops closing once a link of its
  // finger from its own on touches the object.
  std::vector<std::vector<int>> fingers;
  // The pre-grasp (robots/ GraspPose): the palm backed off from the grasp along -approach by this distance, the
  // closing joints opened by this angle (within their limits).
  double pre_grasp_distance_m = 0.06;
  double pre_grasp_opening_rad = 0.35;
  // The posture (nq, as q) the fingers close through from the pre-grasp, after which each closes straight on to
  // q and past it until it touches (robots/ GraspPose::q_touch_approach: every pad a little back from its contact
  // along the contact normal, so that it meets the object where planned). Empty: straight from the pre-grasp.
  Eigen::VectorXd q_touch_approach;
  // Per finger (as `fingers`): how far its pad lies from where it is at q at the touch approach [m]; 0 for a
  // finger that closes straight from the pre-grasp.
  std::vector<double> touch_approach_distance_m;
  // Fixed base (arm) only: the arm joints, base to tool, and their values at home and at the pre-grasp.
  std::vector<int> arm_joints;
  Eigen::VectorXd q_arm_home, q_arm_pregrasp;
  // Per finger (as `fingers`), the normal force [N] it is to press its contacts with; each closing joint's grip
  // torque is then J^T f of its finger's contacts (f: the target along the contact normals made), as grip_control
  // says. Empty: the spring grip of TrialSettings::balanced_grip at grip_effort_fraction of the joints' limits.
  std::vector<double> grip_normal_force_n;
  GripControl grip_control = GripControl::spring;
  // A load [N, N m; object frame O, torque about the centre of mass] the grasp is predicted not to resist at all
  // (the weak direction of a grasp that is not force closure, scaled to the object's weight): applied, gravity
  // off, in its own phase. Zero: no such phase.
  Eigen::Matrix<double, 6, 1> weak_probe_O = Eigen::Matrix<double, 6, 1>::Zero();
  double torque_lever_m = 0.0;  // the torque probes' lever [m]; 0: no torque probe
};

struct TrialSettings {
  double settle_s = 0.3;            // object settles on the table (hand held at the pre-grasp / arm at home)
  double home_to_pregrasp_s = 0.5;  // arm: joint-space move (kept short so trials are cheap)
  double pregrasp_hold_s = 0.1;     // arm: held at the pre-grasp before the approach
  double approach_s = 0.5;
  double close_speed_rad_s = 1.5;   // of the joints opened widest; the others in proportion to their opening,
  double min_close_speed_ratio = 0.25;  // but at least this fraction (not through a touch approach: there each
                                        // finger's joints keep their proportions, the pad on its line)
  double close_min_s = 0.3, close_max_s = 1.5;
  // Closing ends (after close_min_s) once every closing joint has been slower than this for close_still_s.
  double close_still_speed_rad_s = 0.02, close_still_s = 0.1;
  double touch_effort_fraction = 0.2;  // of each closing joint's effort limit, while closing until contact
  // Of each closing joint's effort limit: how hard a finger that has touched presses until the grip. Held with
  // the touch effort, the first finger to arrive pushed the object 3-7 mm before the others did (on the suite,
  // seed 1: 50 of 66 trials within 5 mm of plan; with 0.1, 53). Lighter reads better on the suite (0.05: 55 of
  // 62 against 51) but squeezes worse where the grip is not rescaled: a box squeezed with known forces then gives
  // way at 0.63 of its friction limit, and a balanced spring grip turns 4 degrees in the lift.
  double touch_hold_fraction = 0.1;
  // Close through the grasp's touch approach (TrialGrasp::q_touch_approach) where it has one; false: every
  // finger straight from the pre-grasp, as it opened. Straight, a pad often swept across the surface and touched it
  // early (the paper's cup, its spherical grasps: 5.1-5.6 mm from plan; through the approach 1.5-2.1 mm).
  bool touch_approach = true;
  double squeeze_rad = 0.1;         // gripping joints are springs: this far from their target they push with
                                    // their grip torque
  double grip_time_constant_s = 0.02;  // how fast a gripping joint follows its spring when nothing resists
  // The grip without targets (TrialGrasp::grip_normal_force_n empty), from the end of closing on: the most loaded
  // closing joint pushes with this fraction of its effort limit, the others with their share of a squeeze that
  // cancels on the object (balanced_grip; see sim/grip.hpp), or every closing joint with this fraction
  // (balanced_grip false). With targets, the springs' stiffness when pushed back is this fraction of the effort
  // limit per squeeze_rad.
  double grip_effort_fraction = 0.5;
  bool balanced_grip = true;
  double min_grip_share = 0.1;      // of the grip effort: the least any closing joint pushes
  double grip_settle_s = 0.2;       // the grip settles, the object still on the table
  // Force-controlled grip (TrialGrasp::grip_normal_force_n): the torques ramp in from the touch effort over
  // grip_ramp_s (smoothly); each joint's motor may reach grip_speed_rad_s where nothing resists it.
  double grip_ramp_s = 0.25, grip_speed_rad_s = 0.5;
  // Each force-controlled joint is a spring of stiffness effort limit / grip_stiffness_travel_rad, preloaded to
  // its torque past its anchor; the anchor follows an advancing joint with grip_reanchor_s, so the squeeze is
  // kept when the object moves.
  double grip_stiffness_travel_rad = 0.1, grip_reanchor_s = 0.3;
  // From the squeeze to the end of the hold, each finger's torques (or target springs) are rescaled until its
  // normal force is its target, with this time constant, none more than 10% above the share of its target the
  // weakest finger makes (the targets cancel only in their proportions); the scales are then kept for the tests.
  double grip_force_time_constant_s = 0.04;
  double lift_m = 0.15, lift_s = 1.0, hold_s = 2.0;  // the lift follows a quintic profile
  bool gravity_test = true;
  double gravity_phase_s = 1.0;     // per direction: +x, -x, +y, -y, +z, -z of the palm frame
  double gravity_restore_s = 0.2;   // gravity back to -z, the palm held still, before the next phase
  // Torque probes: gravity off, +-(weight x TrialGrasp::torque_lever_m) about the three palm axes through the
  // centre of mass, each ramped in over probe_ramp_s and held for the rest of probe_phase_s.
  bool torque_test = true;
  double probe_phase_s = 0.6, probe_ramp_s = 0.2;
  // The weak-direction probe (TrialGrasp::weak_probe_O) takes probe_phase_s too.
  // Smooth shake along, then about, the three palm axes: each segment is a sin(w t) sin^2(pi t / T) profile
  // (T = shake_cycles / frequency) scaled so that its peak acceleration is the nominal one; it starts and ends
  // at rest with zero acceleration.
  bool shake_test = true;
  double shake_peak_accel_mps2 = 5.0, shake_translation_hz = 2.0;
  double shake_peak_angular_accel_radps2 = 10.0, shake_rotation_hz = 1.0;
  int shake_cycles = 1;
  double shake_settle_s = 0.2;      // the palm held still after shaking
  // Breakaway probes (off by default: each runs until the object moves): gravity off, a load along each palm
  // axis ramped at breakaway_rate_weights_per_s weights per second up to breakaway_max_weights, recording the
  // load at which the object has moved breakaway_slip_m relative to the palm since the probe began. After the
  // shake; a grasp that gives way is not counted as dropped.
  bool breakaway_test = false;
  double breakaway_rate_weights_per_s = 2.0, breakaway_max_weights = 10.0, breakaway_slip_m = 0.002;
  // A phase ends the grasp when the object moves more than this relative to the palm since the phase began
  // (lift: since the grip), or fewer than min_hand_links touch it for longer than contact_loss_grace_s.
  double drop_distance_m = 0.01, drop_rotation_deg = 10.0;
  int min_hand_links = 2;
  double contact_loss_grace_s = 0.1;  // fewer hand links than min for longer than this = dropped
  // Motor position gains [1/s]: a joint off its target by e is driven back at gain * e (plus the feed-forward
  // velocity), within its effort limit. Independent of the time step.
  double arm_position_gain_per_s = 100.0, hand_position_gain_per_s = 50.0;
  bool stop_after_drop = true;      // skip the remaining phases once dropped
  // Physics failure: the simulation left its bounds, so the trial says nothing about the grasp. It ends at once,
  // its reason recorded (TrialResult::physics_failure). Checked after every step until a drop is decided (a
  // dropped object may fall off the table); a non-finite state always.
  double failure_penetration_m = 0.01;    // a contact (any pair) deeper than this
  double failure_object_speed_mps = 4.0;  // object COM speed (the shake moves it at < 0.5 m/s, a drop from the
                                          // lift lands at 1.7 m/s)
  double failure_below_table_m = 0.05;    // object COM below the table top by more than this
  double failure_scene_distance_m = 1.0;  // object COM farther than this from both the palm and the table top centre
  // Diagnostics: called after every step with the phase name and the palm's commanded pose (not serialised).
  std::function<void(const World&, const std::string& phase, const Eigen::Isometry3d& X_WP_commanded)> on_step;
};

struct PhaseObservation {
  std::string name;  // "close", "lift", "gravity", "torque", "weak_direction", "shake", "breakaway"
  bool held = false;
  // Displacement of the object's centre (WorldModel::object_center_O) relative to the palm since closing, at
  // the phase's end.
  double slip_m = 0.0;
  double rotation_deg = 0.0;  // object rotation relative to the palm since closing (shape symmetry ignored)
  double phase_slip_m = 0.0, phase_rotation_deg = 0.0;  // largest since the phase began
  int contact_points = 0;
  int hand_links_touching = 0;
  double contact_force_n = 0.0;
  double max_penetration_m = 0.0;  // deepest contact during the phase
  double end_time_s = 0.0;
  bool ran = false;  // false when skipped after a drop
};

// Why and when a trial left the simulation's bounds (TrialSettings::failure_*).
struct PhysicsFailure {
  std::string reason;  // "nan", "penetration", "object_speed", "below_table", "out_of_scene"
  std::string phase;   // "settle", "to_pregrasp", "approach", "close", "lift", "gravity", "shake"
  double time_s = 0.0;   // simulated time of the step that failed
  double value = 0.0;    // the measured quantity (m, m/s; NaN for "nan")
  double limit = 0.0;    // its bound
};

// A contact the hand made with the object.
struct MadeContact {
  int link = -1;                  // RobotModel link
  int finger = -1;                // index into TrialGrasp::fingers; -1: not a finger link (the palm)
  Eigen::Vector3d p_O = Eigen::Vector3d::Zero();       // object frame [m]
  Eigen::Vector3d normal_O = Eigen::Vector3d::UnitZ(); // unit, into the object
  double normal_force_n = 0.0;
  Eigen::Vector3d friction_force_O = Eigen::Vector3d::Zero();  // on the object [N]
};

// A ramped breakaway probe: the load (in weights) at which the object gave way along one palm axis.
struct BreakawayProbe {
  Eigen::Vector3d direction_P = Eigen::Vector3d::UnitX();  // unit, palm frame
  double breakaway_weights = 0.0;  // load / weight when the object had moved breakaway_slip_m
  bool gave_way = false;           // false: held up to breakaway_max_weights
};

struct TrialResult {
  std::vector<PhaseObservation> phases;
  bool held_after_torque = false, held_after_weak_probe = false;
  std::string ended_phase;  // the phase that ended the grasp (empty when held to the end)
  bool held_after_lift = false, held_after_gravity = false, held_after_shake = false;
  double slip_m = 0.0, rotation_deg = 0.0;   // at the end (or at the drop)
  double max_penetration_m = 0.0;            // whole trial
  double drop_time_s = -1.0;                 // simulated time of the drop, -1 if held
  std::string drop_reason;                   // "table", "contacts", "slip", "rotation", or empty
  // Set when the trial ended in a physics failure: it held nothing (held_* false), the phases after it did not
  // run, and it is neither a hold nor a drop.
  std::optional<PhysicsFailure> physics_failure;
  double sim_time_s = 0.0;
  long steps = 0;
  PhysicsHealth health;
  double palm_tracking_error_m = 0.0;        // largest palm position error during approach (arm mode)
  double object_lift_m = 0.0;                // object height gain at the end of the lift
  // Per RobotModel joint: the grip torque [N m or N] of a gripping (closing) joint, closing direction positive; 0
  // for the others.
  std::vector<double> grip_torque;
  // The largest |torque| / effort limit the grip asked of a joint (force control: > 1 clamped to the limit, the
  // hand too weak for the targets; target springs: their rescaled torques), and the measured normal force per
  // finger at the end of the grip, lifted and held (as TrialGrasp::fingers) [N].
  double grip_strength_ratio = 0.0;
  std::vector<double> grip_finger_normal_force_n;
  // The grip to targets (either control) reached a joint's effort limit before every finger made its target
  // (within kGripForceTolerance): at the contacts it made, the hand could not give the planned forces.
  bool grip_short_of_strength = false;
  std::vector<MadeContact> contacts_made;    // at the end of the grip (the object on the table), in contact order
  Eigen::Isometry3d X_PO_grip = Eigen::Isometry3d::Identity();  // the object in the palm frame then
  std::vector<MadeContact> contacts_lifted;  // at the end of the hold, before the tests (empty if dropped by then)
  std::vector<BreakawayProbe> breakaway;   // when breakaway_test ran
  // The shake's measured peak accelerations of the palm (second differences of its pose) [m/s^2, rad/s^2].
  double shake_peak_accel_mps2 = 0.0, shake_peak_angular_accel_radps2 = 0.0;
};

// How close to its target a force-controlled finger's normal force must come (relative).
inline constexpr double kGripForceTolerance = 0.1;

// The grasp's finger joints that do not close (spread joints), ascending: what WorldModelOptions::locked_joints
// takes when PhysicsSettings::lock_spread_joints is set (the WorldStart then gives their grasp values).
std::vector<int> spread_joints(const TrialGrasp& grasp, const RobotModel& robot);

// Runs the trial in a fresh World of the model from `start`. Thread-safe (shares only the read-only model). With
// locked joints, start.q holds their values (those of the grasp, for spread joints).
TrialResult run_trial(std::shared_ptr<const WorldModel> model, const WorldStart& start, const TrialGrasp& grasp,
                      const TrialSettings& settings);

}  // namespace graspsim
