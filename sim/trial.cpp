// One grasp trial (TrialRunner): its phases in order, and the motion commands, grip springs and drop monitoring
// they share. Over 500 lines for a reason: the phases and helpers are one class over one trial's state, and splitting
// them across files would hide the order of the phases from the helpers they depend on.
#include "sim/trial.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

#include "robots/kinematics.hpp"
#include "sim/grip.hpp"

namespace graspsim {
namespace {

// Bounds on a target spring grip's calibration: a finger presses with half to twice its J^T f preload (and never
// past its first joint's effort limit).
constexpr double kMinSpringGripScale = 0.5, kMaxSpringGripScale = 2.0;

double smooth_step(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);  // quintic: zero velocity and acceleration at both ends
}

Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = (1.0 - s) * a.translation() + s * b.translation();
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  X.linear() = qa.slerp(s, qb).toRotationMatrix();
  return X;
}

double angle_deg(const Eigen::Matrix3d& R) {
  return Eigen::AngleAxisd(R).angle() * 180.0 / std::numbers::pi;
}

// A shake segment: x(t) = A sin(w t) sin^2(pi t / T), T = cycles / frequency. It starts and ends at rest with
// zero acceleration (no velocity step: a step is an impulse), and A is chosen so that max |x''| is the nominal
// peak acceleration (found on a fine grid: x'' is A times a fixed function of w t).
struct ShakeProfile {
  double omega = 0.0, duration_s = 0.0, amplitude = 0.0;
  ShakeProfile(double frequency_hz, int cycles, double peak_acceleration) {
    omega = 2.0 * std::numbers::pi * frequency_hz;
    duration_s = cycles / frequency_hz;
    double peak = 0.0;
    constexpr int kSamples = 4000;
    for (int i = 0; i <= kSamples; ++i) peak = std::max(peak, std::abs(unit_acceleration(duration_s * i / kSamples)));
    amplitude = peak > 0.0 ? peak_acceleration / peak : 0.0;
  }
  double position(double t) const {
    if (t <= 0.0 || t >= duration_s) return 0.0;
    const double w = std::sin(std::numbers::pi * t / duration_s);
    return amplitude * std::sin(omega * t) * w * w;
  }
  // d^2/dt^2 of sin(w t) sin^2(pi t / T).
  double unit_acceleration(double t) const {
    const double k = std::numbers::pi / duration_s;
    const double s = std::sin(omega * t), c = std::cos(omega * t);
    const double window = std::sin(k * t) * std::sin(k * t);
    const double window_d = k * std::sin(2.0 * k * t), window_dd = 2.0 * k * k * std::cos(2.0 * k * t);
    return -omega * omega * s * window + 2.0 * omega * c * window_d + s * window_dd;
  }
};

// Per RobotModel joint: whether it is a joint of one of the grasp's fingers.
std::vector<bool> finger_joints(const TrialGrasp& grasp, const RobotModel& robot) {
  std::vector<bool> out(robot.joints.size(), false);
  for (const std::vector<int>& finger : grasp.fingers)
    for (int j : finger) out.at(j) = true;
  return out;
}

class TrialRunner {
 public:
  TrialRunner(std::shared_ptr<const WorldModel> model, const WorldStart& start, const TrialGrasp& grasp,
              const TrialSettings& ts)
      : model_(model), world_(model, start), g_(grasp), ts_(ts), robot_(*model->robot),
        floating_(model->base_mode == BaseMode::floating), dt_(model->physics.time_step_s) {
    if (g_.palm_link < 0 || model->body_of_link.at(g_.palm_link) < 0)
      throw std::invalid_argument("run_trial: the palm link is not simulated");
    if (!floating_) {
      if (g_.q_arm_home.size() != static_cast<long>(g_.arm_joints.size()) ||
          g_.q_arm_pregrasp.size() != static_cast<long>(g_.arm_joints.size()))
        throw std::invalid_argument("run_trial: arm mode needs home and pre-grasp arm joints");
      q_cmd_ = Eigen::VectorXd::Zero(robot_.nq);
    }
    if (g_.q.size() != robot_.nq) throw std::invalid_argument("run_trial: the grasp configuration q needs nq values");
    if (!g_.closing_sign.empty() && g_.closing_sign.size() != robot_.joints.size())
      throw std::invalid_argument("run_trial: closing_sign needs one sign per joint");
    finger_joint_ = finger_joints(g_, robot_);
    finger_of_body_ = finger_of_bodies();
    result_.grip_torque.assign(robot_.joints.size(), 0.0);
  }

  // The phases, in order; each reads and leaves the state the next one needs (the grasp, pre-grasp and lift
  // poses, the closing reference).
  TrialResult run() {
    start();
    settle();
    // After a physics failure nothing more runs: the state is out of bounds.
    if (!failed_ && !floating_) to_pregrasp();
    if (!failed_) approach();
    if (!failed_) close();
    if (!failed_) grip();
    if (!failed_) lift();
    if (!failed_) gravity();
    if (!failed_) torque_probes();
    if (!failed_) weak_probe();
    if (!failed_) shake();
    if (!failed_) breakaway();
    return finish();
  }

 private:
  // The palm's grasp and pre-grasp poses for the object at X_WO.
  void place_grasp(const Eigen::Isometry3d& X_WO) {
    X_WP_grasp_ = X_WO * g_.X_OP;
    const Eigen::Vector3d approach_W = X_WP_grasp_.linear() * g_.approach_P.normalized();
    X_WP_pre_ = X_WP_grasp_;
    X_WP_pre_.translation() -= g_.pre_grasp_distance_m * approach_W;
  }

  // Initial configuration: fingers open, arm at home or the hand at the pre-grasp.
  void start() {
    place_grasp(model_->X_WO0);
    for (int j = 0; j < static_cast<int>(robot_.joints.size()); ++j) {
      if (!finger_joint_[j] || !world_.simulated(j) || robot_.joints[j].mimic) continue;
      const double q = grasp_value(j);
      const double open = open_value(j, q);
      world_.reset_joint(j, open);
      world_.set_position_target(j, open, 0.0, ts_.hand_position_gain_per_s * dt_);
    }
    if (floating_) {
      X_PB_ = world_.link_pose(g_.palm_link).inverse() * world_.base_pose();
      command_palm(X_WP_pre_);
    } else {
      for (std::size_t i = 0; i < g_.arm_joints.size(); ++i) {
        world_.reset_joint(g_.arm_joints[i], g_.q_arm_home[i]);
        q_cmd_[robot_.joints[g_.arm_joints[i]].q_index] = g_.q_arm_home[i];
      }
      command_arm(g_.q_arm_home, Eigen::VectorXd::Zero(g_.arm_joints.size()));
    }
  }

  // Settle the object on the table, the robot not touching it until the approach; the grasp follows the object.
  void settle() {
    world_.set_robot_object_collision(false);
    run_for(ts_.settle_s, [](double) {});
    place_grasp(world_.object_pose());
  }

  // Arm: home to pre-grasp on a smooth joint-space trajectory, then a moment at the pre-grasp, tracking the
  // Cartesian pre-grasp pose from there on.
  void to_pregrasp() {
    phase_name_ = "to_pregrasp";
    const Eigen::VectorXd q0 = g_.q_arm_home, q1 = g_.q_arm_pregrasp;
    const double T = std::max(ts_.home_to_pregrasp_s, dt_);
    run_for(T, [&](double t) {
      const double s = smooth_step(t / T);
      const double ds = (smooth_step((t + dt_) / T) - s) / dt_;
      command_arm(q0 + s * (q1 - q0), ds * (q1 - q0));
    });
    for (std::size_t i = 0; i < g_.arm_joints.size(); ++i) q_cmd_[robot_.joints[g_.arm_joints[i]].q_index] = q1[i];
    run_for(ts_.pregrasp_hold_s, [&](double) { command_palm(X_WP_pre_); });
  }

  // Approach along a straight line.
  void approach() {
    phase_name_ = "approach";
    world_.set_robot_object_collision(true);
    const double T = std::max(ts_.approach_s, dt_);
    run_for(T, [&](double t) {
      command_palm(interpolate(X_WP_pre_, X_WP_grasp_, smooth_step((t + dt_) / T)));
      result_.palm_tracking_error_m = std::max(
          result_.palm_tracking_error_m,
          (world_.link_pose(g_.palm_link).translation() - interpolate(X_WP_pre_, X_WP_grasp_, smooth_step(t / T)).translation()).norm());
    });
  }

  // Close until contact.
  void close() {
    phase_name_ = "close";
    const ClosingPlan plan = closing_plan();
    for (const auto& [j, motion] : plan) world_.set_velocity_target(j, motion.first_velocity, touch_effort(j));
    // A closing joint stops once a link it moves touches the object: it becomes a spring pressing lightly
    // (touch_hold_fraction) where it touched, so the finger neither keeps curling (which squeezes objects out) nor
    // pushes the object across the table before the other fingers arrive.
    // A proximal link touching first stops only the joints up to it: the distal joint closes on until its own
    // link touches, as a hand wraps rather than levering the object on one edge.
    std::map<int, std::vector<int>> moved_bodies;  // closing joint -> bodies of its finger from its child on
    for (const std::vector<int>& finger : g_.fingers)
      for (std::size_t k = 0; k < finger.size(); ++k) {
        if (sign(finger[k]) == 0 || !world_.simulated(finger[k]) || robot_.joints[finger[k]].mimic) continue;
        for (std::size_t m = k; m < finger.size(); ++m)
          if (world_.simulated(finger[m]))
            moved_bodies[finger[k]].push_back(model_->body_of_link[robot_.joints[finger[m]].child_link]);
      }
    double still_since = -1.0;
    const double t0 = world_.time();
    while (world_.time() - t0 < ts_.close_max_s && !failed_) {
      command_palm(X_WP_grasp_);
      step();
      const double t = world_.time() - t0;
      for (const auto& [j, motion] : plan) {
        if (springs_.count(j)) continue;
        const double previous = world_.time() - dt_ - t0;
        for (double at : {motion.approach_end_s, motion.final_start_s})
          if (previous < at && t >= at)
            world_.set_velocity_target(j, t >= motion.final_start_s ? motion.final_velocity : 0.0, touch_effort(j));
      }
      const std::vector<int> touching = world_.object_contact_bodies();
      for (auto& [j, bodies] : moved_bodies) {
        if (springs_.count(j)) continue;
        const bool touch = std::any_of(bodies.begin(), bodies.end(), [&](int b) {
          return std::find(touching.begin(), touching.end(), b) != touching.end();
        });
        if (touch) hold_spring(j, ts_.touch_hold_fraction / ts_.grip_effort_fraction);
      }
      bool still = true;
      for (int j = 0; j < static_cast<int>(robot_.joints.size()); ++j)
        if (world_.simulated(j) && sign(j) != 0 && std::abs(world_.joint_velocity(j)) > ts_.close_still_speed_rad_s)
          still = false;
      if (!still) still_since = -1.0;
      else if (still_since < 0.0) still_since = t;
      if (t >= ts_.close_min_s && still_since >= 0.0 && t - still_since >= ts_.close_still_s) break;
    }
  }

  // Grip, the object still on the table; the reference for slip and rotation is taken at its end.
  void grip() {
    if (g_.grip_normal_force_n.empty()) {
      apply_grip();
    } else if (g_.grip_control == GripControl::spring) {
      apply_target_spring_grip();
    } else {
      apply_force_grip();
      const double T = std::max(ts_.grip_ramp_s, dt_);
      run_for(T, [&](double t) {
        grip_level_ = smooth_step((t + dt_) / T);
        command_palm(X_WP_grasp_);
      });
      grip_level_ = 1.0;
    }
    run_for(ts_.grip_settle_s, [&](double) { command_palm(X_WP_grasp_); });
    result_.contacts_made = contacts_now();
    X_PO_ref_ = world_.link_pose(g_.palm_link).inverse() * world_.object_pose();
    result_.X_PO_grip = X_PO_ref_;
    PhaseObservation close{"close"};
    fill(close, world_.object_contacts());
    close.held = !failed_ && close.hand_links_touching >= ts_.min_hand_links;
    close.ran = true;
    result_.phases.push_back(close);
  }

  // Lift, then hold.
  void lift() {
    const double z_before_lift = world_.object_pose().translation().z();
    monitoring_ = true;
    begin_phase("lift");
    X_WP_lift_ = X_WP_grasp_;
    X_WP_lift_.translation().z() += ts_.lift_m;
    const double T = std::max(ts_.lift_s, dt_);
    run_for(T, [&](double t) { command_palm(interpolate(X_WP_grasp_, X_WP_lift_, smooth_step((t + dt_) / T))); });
    table_check_ = true;
    run_for(ts_.hold_s, [&](double) { command_palm(X_WP_lift_); });
    result_.object_lift_m = world_.object_pose().translation().z() - z_before_lift;
    // The grip as the tests will load it: its strength kept from here on, its contacts recorded.
    if (calibrating_ && force_joints_.empty()) freeze_spring_grip();
    else if (calibrating_) freeze_force_grip();
    if (holding()) result_.contacts_lifted = contacts_now();
    result_.grip_finger_normal_force_n.assign(g_.fingers.size(), 0.0);
    for (const MadeContact& c : result_.contacts_lifted.empty() ? result_.contacts_made : result_.contacts_lifted)
      if (c.finger >= 0) result_.grip_finger_normal_force_n[c.finger] += c.normal_force_n;
    for (std::size_t f = 0; f < g_.grip_normal_force_n.size(); ++f)
      if ((force_joints_.empty() ? spring_finger_at_limit(f) : result_.grip_strength_ratio > 1.0) &&
          g_.grip_normal_force_n[f] > 0.0 &&
          result_.grip_finger_normal_force_n[f] < (1.0 - kGripForceTolerance) * g_.grip_normal_force_n[f])
        result_.grip_short_of_strength = true;
    end_phase();
    result_.held_after_lift = holding();
  }

  // Gravity along the six palm axes.
  void gravity() {
    begin_phase("gravity", ts_.gravity_test);
    if (ts_.gravity_test && !stopped()) {
      const Eigen::Matrix3d R_WP = world_.link_pose(g_.palm_link).linear();
      const double gmag = model_->physics.gravity_mps2;
      for (int axis = 0; axis < 3 && !stopped(); ++axis) {
        for (double sign : {1.0, -1.0}) {
          if (stopped()) break;
          world_.set_gravity(gmag * sign * R_WP.col(axis));
          run_for(ts_.gravity_phase_s, [&](double) { command_palm(X_WP_lift_); });
        }
      }
      world_.set_gravity(Eigen::Vector3d(0, 0, -gmag));
      run_for(ts_.gravity_restore_s, [&](double) { command_palm(X_WP_lift_); });
    }
    end_phase();
    result_.held_after_gravity = holding() && result_.held_after_lift;
  }

  // Torque probes: gravity off, +-(weight x lever) about the three palm axes through the centre of mass.
  void torque_probes() {
    const bool run = ts_.torque_test && g_.torque_lever_m > 0.0;
    begin_phase("torque", run);
    if (run && !stopped()) {
      const Eigen::Matrix3d R_WP = world_.link_pose(g_.palm_link).linear();
      const double torque = weight() * g_.torque_lever_m;
      for (int axis = 0; axis < 3 && !stopped(); ++axis)
        for (double sign : {1.0, -1.0}) {
          if (stopped()) break;
          probe(Eigen::Vector3d::Zero(), sign * torque * R_WP.col(axis));
        }
      restore_gravity();
    }
    end_phase();
    result_.held_after_torque = holding() && result_.held_after_gravity;
  }

  // The weak-direction probe: the load the grasp is predicted not to resist, gravity off.
  void weak_probe() {
    begin_phase("weak_direction", !g_.weak_probe_O.isZero());
    if (!g_.weak_probe_O.isZero() && !stopped()) {
      const Eigen::Matrix3d R_WO = world_.object_pose().linear();
      probe(R_WO * g_.weak_probe_O.head<3>(), R_WO * g_.weak_probe_O.tail<3>());
      restore_gravity();
    }
    end_phase();
    result_.held_after_weak_probe = holding() && result_.held_after_torque;
  }

  // One probe: gravity off, the load ramped in smoothly over probe_ramp_s and held to probe_phase_s, then off.
  void probe(const Eigen::Vector3d& force_W, const Eigen::Vector3d& torque_W) {
    world_.set_gravity(Eigen::Vector3d::Zero());
    const double ramp = std::max(ts_.probe_ramp_s, dt_);
    run_for(ts_.probe_phase_s, [&](double t) {
      const double s = smooth_step((t + dt_) / ramp);
      world_.set_object_load(s * force_W, s * torque_W);
      command_palm(X_WP_lift_);
    });
    world_.set_object_load(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }

  void restore_gravity() {
    world_.set_gravity(Eigen::Vector3d(0, 0, -model_->physics.gravity_mps2));
    run_for(ts_.gravity_restore_s, [&](double) { command_palm(X_WP_lift_); });
  }

  // Shake: translations along, then rotations about, the three palm axes, each a windowed sine whose peak
  // acceleration is the nominal one (shake_profile). The palm's measured peak accelerations are recorded.
  void shake() {
    begin_phase("shake", ts_.shake_test);
    if (ts_.shake_test && !stopped()) {
      const ShakeProfile linear(ts_.shake_translation_hz, ts_.shake_cycles, ts_.shake_peak_accel_mps2);
      const ShakeProfile angular(ts_.shake_rotation_hz, ts_.shake_cycles, ts_.shake_peak_angular_accel_radps2);
      std::vector<Eigen::Isometry3d> track;
      auto record = [&] { track.push_back(world_.link_pose(g_.palm_link)); };
      for (int axis = 0; axis < 3 && !stopped(); ++axis) {
        track.clear();
        run_for(linear.duration_s, [&](double t) {
          record();
          Eigen::Isometry3d X = X_WP_lift_;
          X.translation() += X_WP_lift_.linear().col(axis) * linear.position(t + dt_);
          command_palm(X);
        });
        result_.shake_peak_accel_mps2 = std::max(result_.shake_peak_accel_mps2, peak_acceleration(track, false));
      }
      for (int axis = 0; axis < 3 && !stopped(); ++axis) {
        track.clear();
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
        run_for(angular.duration_s, [&](double t) {
          record();
          Eigen::Isometry3d X = X_WP_lift_;
          X.linear() = X_WP_lift_.linear() * Eigen::AngleAxisd(angular.position(t + dt_), e).toRotationMatrix();
          command_palm(X);
        });
        result_.shake_peak_angular_accel_radps2 =
            std::max(result_.shake_peak_angular_accel_radps2, peak_acceleration(track, true));
      }
      run_for(ts_.shake_settle_s, [&](double) { command_palm(X_WP_lift_); });
    }
    end_phase();
    result_.held_after_shake = holding() && result_.held_after_weak_probe;
  }

  // Peak acceleration of a pose track sampled every step: second differences over a few steps (the motion is
  // smooth over that span, the step-to-step jitter of the contact solver is not), linear or angular.
  double peak_acceleration(const std::vector<Eigen::Isometry3d>& track, bool angular) const {
    constexpr int kStride = 5;
    const double h = kStride * dt_;
    double peak = 0.0;
    for (std::size_t i = kStride; i + kStride < track.size(); ++i) {
      Eigen::Vector3d a;
      if (!angular) {
        a = (track[i + kStride].translation() - 2.0 * track[i].translation() + track[i - kStride].translation()) / (h * h);
      } else {
        const Eigen::AngleAxisd before(Eigen::Matrix3d(track[i].linear() * track[i - kStride].linear().transpose()));
        const Eigen::AngleAxisd after(Eigen::Matrix3d(track[i + kStride].linear() * track[i].linear().transpose()));
        a = (after.angle() * after.axis() - before.angle() * before.axis()) / (h * h);
      }
      peak = std::max(peak, a.norm());
    }
    return peak;
  }

  // Breakaway probes: gravity off, a load along each palm axis through the centre of mass, ramped until the
  // object has moved breakaway_slip_m relative to the palm (or the ramp's top is reached). The grasp may give
  // way: that is what is measured, so it is not a drop; each probe starts where the last one left the object.
  void breakaway() {
    if (!ts_.breakaway_test || stopped()) return;
    phase_name_ = "breakaway";
    monitoring_ = false;
    const Eigen::Matrix3d R_WP = world_.link_pose(g_.palm_link).linear();
    for (int axis = 0; axis < 3 && !failed_; ++axis)
      for (double sign : {1.0, -1.0}) {
        if (failed_) break;
        BreakawayProbe b;
        b.direction_P = sign * Eigen::Vector3d::Unit(axis);
        const Eigen::Isometry3d X_PO0 = world_.link_pose(g_.palm_link).inverse() * world_.object_pose();
        world_.set_gravity(Eigen::Vector3d::Zero());
        const double T = ts_.breakaway_max_weights / ts_.breakaway_rate_weights_per_s;
        const long n = std::lround(T / dt_);
        for (long i = 0; i < n && !failed_; ++i) {
          const double weights = ts_.breakaway_rate_weights_per_s * static_cast<double>(i + 1) * dt_;
          world_.set_object_load(weights * weight() * (R_WP * b.direction_P), Eigen::Vector3d::Zero());
          command_palm(X_WP_lift_);
          step();
          const Eigen::Isometry3d X_PO = world_.link_pose(g_.palm_link).inverse() * world_.object_pose();
          if ((X_PO * model_->object_center_O - X_PO0 * model_->object_center_O).norm() > ts_.breakaway_slip_m) {
            b.breakaway_weights = weights;
            b.gave_way = true;
            break;
          }
        }
        if (!b.gave_way) b.breakaway_weights = ts_.breakaway_max_weights;
        world_.set_object_load(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
        result_.breakaway.push_back(b);
        // A probe that gave way moved the object by breakaway_slip_m: the next probe starts from there.
        restore_gravity();
      }
  }

  TrialResult finish() {
    if (failed_) {
      // The phases that did not start are listed as not run, so every trial lists the same phases.
      for (const char* name : {"close", "lift", "gravity", "torque", "weak_direction", "shake"}) {
        const bool listed = std::any_of(result_.phases.begin(), result_.phases.end(),
                                        [&](const PhaseObservation& p) { return p.name == name; });
        if (!listed) result_.phases.push_back(PhaseObservation{name});
      }
    }
    if (!dropped_) {
      const auto [slip, rot] = relative_motion();
      result_.slip_m = slip;
      result_.rotation_deg = rot;
    }
    result_.health = world_.health();
    result_.max_penetration_m = world_.health().max_penetration_m;
    result_.sim_time_s = world_.time();
    result_.steps = world_.steps();
    return std::move(result_);
  }

  int sign(int j) const { return g_.closing_sign.empty() ? 0 : g_.closing_sign[j]; }
  // How each closing joint (not a mimic) moves while the hand closes: first_velocity from the start; through a
  // touch approach, held still from approach_end_s and final_velocity from final_start_s on [s from the start].
  struct ClosingMotion {
    double first_velocity = 0.0;
    double approach_end_s = std::numeric_limits<double>::infinity();
    double final_start_s = std::numeric_limits<double>::infinity();
    double final_velocity = 0.0;
  };
  using ClosingPlan = std::map<int, ClosingMotion>;

  // Each finger's joints close at speeds in proportion to how far they were opened (a joint opened less because
  // of its limit moves slower), so the finger comes back along its opening path and reaches the planned contact
  // with every joint at its grasp value, rather than sweeping its tip past the contact. Through a touch approach
  // (TrialGrasp::q_touch_approach), in two legs: every joint to its approach value, all arriving together; then
  // each finger on towards and past its grasp value, its joints in proportion, so that its pad moves along the
  // contact normal. The pads move at one speed and reach their contacts together: a finger that backs off less
  // (a joint at its limit) starts later. Were the legs timed by the joints, a pad that moved slower would come
  // within touching distance of the object first, and push it before the others arrived.
  ClosingPlan closing_plan() const {
    ClosingPlan plan;
    const std::size_t n_fingers = g_.fingers.size();
    const bool via_approach = ts_.touch_approach && g_.q_touch_approach.size() == g_.q.size() &&
                              g_.touch_approach_distance_m.size() == n_fingers;
    const auto approached = [&](int j) {
      const int f = finger_joint_[j] ? finger_of_joint(j) : -1;
      return via_approach && f >= 0 && g_.touch_approach_distance_m[static_cast<std::size_t>(f)] > 0.0;
    };
    // How far a joint closing straight from the pre-grasp was opened.
    const auto opened = [&](int j) {
      return std::abs(finger_joint_[j] ? grasp_value(j) - open_value(j, grasp_value(j)) : g_.pre_grasp_opening_rad);
    };
    double widest = 0.0, widest_approach = 0.0;
    std::vector<double> widest_final(n_fingers, 0.0);
    for (int j = 0; j < static_cast<int>(robot_.joints.size()); ++j) {
      if (!world_.simulated(j) || robot_.joints[j].mimic || sign(j) == 0) continue;
      plan[j] = ClosingMotion{};
      if (approached(j)) {
        const double approach = g_.q_touch_approach[robot_.joints[j].q_index];
        widest_approach = std::max(widest_approach, std::abs(approach - open_value(j, grasp_value(j))));
        double& w = widest_final[static_cast<std::size_t>(finger_of_joint(j))];
        w = std::max(w, std::abs(grasp_value(j) - approach));
        continue;
      }
      widest = std::max(widest, opened(j));
    }
    // The pads' common speed on the final leg: the fastest at which no joint passes the closing speed.
    double pad_speed = std::numeric_limits<double>::infinity(), final_leg_s = 0.0;
    for (std::size_t f = 0; f < n_fingers && via_approach; ++f)
      if (g_.touch_approach_distance_m[f] > 0.0 && widest_final[f] > 0.0)
        pad_speed = std::min(pad_speed, g_.touch_approach_distance_m[f] * ts_.close_speed_rad_s / widest_final[f]);
    for (std::size_t f = 0; f < n_fingers && std::isfinite(pad_speed); ++f)
      final_leg_s = std::max(final_leg_s, g_.touch_approach_distance_m[f] / pad_speed);
    const double approach_s = widest_approach / ts_.close_speed_rad_s;
    for (auto& [j, motion] : plan) {
      if (!approached(j)) {
        const double ratio = widest > 0.0 ? std::max(opened(j) / widest, ts_.min_close_speed_ratio) : 1.0;
        motion.first_velocity = sign(j) * ts_.close_speed_rad_s * ratio;
        continue;
      }
      const double approach = g_.q_touch_approach[robot_.joints[j].q_index];
      const double leg_s = g_.touch_approach_distance_m[static_cast<std::size_t>(finger_of_joint(j))] / pad_speed;
      motion.first_velocity = approach_s > 0.0 ? (approach - open_value(j, grasp_value(j))) / approach_s : 0.0;
      motion.approach_end_s = approach_s;
      motion.final_start_s = approach_s + final_leg_s - leg_s;
      motion.final_velocity = leg_s > 0.0 ? (grasp_value(j) - approach) / leg_s : 0.0;
    }
    return plan;
  }

  double grasp_value(int j) const { return g_.q[robot_.joints[j].q_index]; }

  double open_value(int j, double q) const {
    if (sign(j) == 0) return q;
    const Joint& joint = robot_.joints[j];
    double open = q - sign(j) * g_.pre_grasp_opening_rad;
    if (joint.lower < joint.upper) open = std::clamp(open, joint.lower, joint.upper);
    return open;
  }

  double grip_effort(int j) const { return ts_.grip_effort_fraction * model_->joint_effort[j]; }
  double touch_effort(int j) const { return ts_.touch_effort_fraction * model_->joint_effort[j]; }

  // A gripping joint is a torsion spring about a target past its current value: it pushes with `share` of its
  // grip effort now, more if the object pushes it back, less if it advances (stiffness: grip effort per
  // squeeze_rad). Unlike a saturated motor (a pure torque source), a finger of such joints cannot buckle, its
  // proximal joint curling in while the object pushes the distal one open, and roll its tip off the contact.
  void hold_spring(int j, double share) {
    const double stiffness = grip_effort(j) / ts_.squeeze_rad;
    const double q = world_.joint_position(j);
    springs_[j] = {q + sign(j) * share * ts_.squeeze_rad, stiffness, q, stiffness};
  }
  void update_springs() {
    for (const auto& [j, spring] : springs_) {
      const double q = world_.joint_position(j);
      const double dq = spring.target - q;
      // Short of the anchor or past it toward the target: stiffness x the distance to the target. Pushed back past
      // the anchor: the preload there plus back_stiffness per radian further.
      const double pushed_back = std::max(0.0, sign(j) * (spring.anchor - q));
      const double force =
          pushed_back > 0.0
              ? spring.stiffness * std::abs(spring.target - spring.anchor) + spring.back_stiffness * pushed_back
              : spring.stiffness * std::abs(dq);
      // An implicit spring: the motor asks for the speed that closes the gap in grip_time_constant_s and may
      // spend at most the spring's force doing so (it stalls at exactly that force against the object).
      const double speed = std::clamp(dq / ts_.grip_time_constant_s, -ts_.close_speed_rad_s, ts_.close_speed_rad_s);
      world_.set_velocity_target(j, speed, std::min(force, model_->joint_effort[j]));
    }
  }

  // The grip, once every finger has touched (or closing timed out): each closing joint becomes a spring that
  // pushes with J^T f of its finger's share f of a squeeze that cancels on the object (balanced_squeeze over the
  // contacts now), scaled so that the most loaded joint uses grip_effort_fraction of its limit. Without balancing,
  // every closing joint pushes with the plain grip effort.
  void apply_grip() {
    std::map<int, double> torque;  // closing joint -> torque, closing direction positive
    for (int j = 0; j < static_cast<int>(robot_.joints.size()); ++j)
      if (world_.simulated(j) && !robot_.joints[j].mimic && sign(j) != 0) torque[j] = 0.0;
    if (ts_.balanced_grip) {
      // A touching body's finger is the root-most closing joint above it; its chain, every closing joint above it.
      std::map<int, std::vector<int>> chain_of_body;
      auto chain = [&](int body) -> const std::vector<int>& {
        auto it = chain_of_body.find(body);
        if (it != chain_of_body.end()) return it->second;
        std::vector<int> joints;  // tip first
        for (int link = model_->bodies[body].link; link != robot_.root_link;) {
          const int j = robot_.links[link].parent_joint;
          if (j < 0) break;
          if (torque.count(j)) joints.push_back(j);
          link = robot_.joints[j].parent_link;
        }
        return chain_of_body[body] = joints;
      };
      struct Touch {
        Eigen::Vector3d point = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
        std::vector<World::ContactPoint> points;
      };
      std::map<int, Touch> by_finger;  // root-most closing joint -> its contacts; -1: passive (palm)
      for (const World::ContactPoint& c : world_.object_contact_points()) {
        const std::vector<int>& joints = chain(c.body);
        Touch& t = by_finger[joints.empty() ? -1 : joints.back()];
        t.point += c.point_W;
        t.normal += c.normal_W;
        t.points.push_back(c);
      }
      std::vector<GripContact> contacts;
      std::vector<const Touch*> touch_of_contact;
      for (const auto& [finger, t] : by_finger) {
        if (t.normal.norm() < 1e-9) continue;
        contacts.push_back({t.point / static_cast<double>(t.points.size()), t.normal.normalized(), finger < 0});
        touch_of_contact.push_back(&t);
      }
      const std::vector<double> lambda = balanced_squeeze(contacts);
      for (std::size_t i = 0; i < contacts.size(); ++i) {
        if (contacts[i].passive) continue;
        const Touch& t = *touch_of_contact[i];
        for (const World::ContactPoint& c : t.points) {
          const Eigen::Vector3d force = lambda[i] / static_cast<double>(t.points.size()) * c.normal_W;
          for (int j : chain(c.body)) {
            const Joint& joint = robot_.joints[j];
            const Eigen::Isometry3d X_WJ = world_.link_pose(joint.child_link);  // the joint frame at q
            const Eigen::Vector3d axis = X_WJ.linear() * joint.axis;
            const Eigen::Vector3d column =
                joint.type == JointType::prismatic ? axis : Eigen::Vector3d(axis.cross(c.point_W - X_WJ.translation()));
            torque[j] += sign(j) * column.dot(force);
          }
        }
      }
    }
    double scale = std::numeric_limits<double>::infinity();
    for (const auto& [j, tau] : torque)
      if (std::abs(tau) > 1e-12) scale = std::min(scale, grip_effort(j) / std::abs(tau));
    for (const auto& [j, tau] : torque) {
      // A joint the squeeze does not load (a finger not touching, a link behind the contact) still closes gently.
      double closing = std::isfinite(scale) ? tau * scale : grip_effort(j);
      if (std::abs(closing) < ts_.min_grip_share * grip_effort(j)) closing = ts_.min_grip_share * grip_effort(j);
      hold_spring(j, closing / grip_effort(j));
      result_.grip_torque[j] = closing;
    }
  }

  double weight() const { return model_->object_mass * model_->physics.gravity_mps2; }

  // Per simulated body: the finger (index into g_.fingers) whose joints move it, -1 for none (palm, arm).
  std::vector<int> finger_of_bodies() const {
    std::vector<int> out(model_->bodies.size(), -1);
    for (std::size_t b = 0; b < model_->bodies.size(); ++b)
      for (int link = model_->bodies[b].link; link >= 0 && link != robot_.root_link && out[b] < 0;) {
        const int j = robot_.links[link].parent_joint;
        if (j < 0) break;
        for (std::size_t f = 0; f < g_.fingers.size() && out[b] < 0; ++f)
          if (std::find(g_.fingers[f].begin(), g_.fingers[f].end(), j) != g_.fingers[f].end()) out[b] = static_cast<int>(f);
        link = robot_.joints[j].parent_link;
      }
    return out;
  }

  struct ForceJoint {
    double base_torque = 0.0;  // J^T f of the targets, closing direction positive
    double anchor = 0.0;       // the spring's zero-travel position [rad or m]
    int finger = -1;           // index into g_.fingers
  };

  // J^T f of each finger's target normal force, spread over the contact points it made and along their normals,
  // per driven closing joint (closing direction positive; a mimic follower's share goes to its leader through the
  // gear). Fingers that touch nothing or have no target are left out.
  std::map<int, double> target_torques() const {
    if (g_.grip_normal_force_n.size() != g_.fingers.size())
      throw std::invalid_argument("run_trial: grip_normal_force_n needs one force per finger");
    std::vector<std::vector<World::ContactPoint>> points(g_.fingers.size());
    for (const World::ContactPoint& c : world_.object_contact_points())
      if (finger_of_body_[c.body] >= 0) points[finger_of_body_[c.body]].push_back(c);
    std::map<int, double> torque;
    for (std::size_t f = 0; f < g_.fingers.size(); ++f) {
      if (points[f].empty() || !(g_.grip_normal_force_n[f] > 0.0)) continue;
      for (int j : g_.fingers[f])
        if (world_.simulated(j) && sign(j) != 0 && !robot_.joints[j].mimic) torque[j] = 0.0;
      for (const World::ContactPoint& c : points[f]) {
        const Eigen::Vector3d force = g_.grip_normal_force_n[f] / static_cast<double>(points[f].size()) * c.normal_W;
        for (int link = model_->bodies[c.body].link; link != robot_.root_link;) {
          const int j = robot_.links[link].parent_joint;
          if (j < 0) break;
          link = robot_.joints[j].parent_link;
          if (!world_.simulated(j)) continue;
          const Joint& joint = robot_.joints[j];
          const Eigen::Isometry3d X_WJ = world_.link_pose(joint.child_link);  // the joint frame at q
          const Eigen::Vector3d axis = X_WJ.linear() * joint.axis;
          const Eigen::Vector3d column =
              joint.type == JointType::prismatic ? axis : Eigen::Vector3d(axis.cross(c.point_W - X_WJ.translation()));
          const int driven = joint.mimic ? joint.mimic->joint : j;
          const double gear = joint.mimic ? joint.mimic->multiplier : 1.0;
          if (torque.count(driven)) torque[driven] += sign(driven) * gear * column.dot(force);
        }
      }
    }
    return torque;
  }

  int finger_of_joint(int j) const {
    for (std::size_t f = 0; f < g_.fingers.size(); ++f)
      if (std::find(g_.fingers[f].begin(), g_.fingers[f].end(), j) != g_.fingers[f].end()) return static_cast<int>(f);
    return -1;
  }

  // The spring grip sized to the targets: each closing joint of a touching finger becomes a spring preloaded to
  // the finger's J^T f (target_torques), the finger's torques scaled down together where a joint would pass its
  // effort limit. Pushed back past where it gripped, the spring stiffens to the hand's own stiffness (up to the
  // limit), so the finger does not give way. A joint the targets do not load closes with the least grip share.
  void apply_target_spring_grip() {
    const std::map<int, double> torque = target_torques();
    std::vector<double> finger_scale(g_.fingers.size(), 1.0);
    for (const auto& [j, tau] : torque) {
      const int f = finger_of_joint(j);
      if (f >= 0 && std::abs(tau) > 0.0)
        finger_scale[f] = std::min(finger_scale[f], model_->joint_effort[j] / std::abs(tau));
    }
    for (int j = 0; j < static_cast<int>(robot_.joints.size()); ++j) {
      if (!world_.simulated(j) || robot_.joints[j].mimic || sign(j) == 0) continue;
      const auto it = torque.find(j);
      const int f = finger_of_joint(j);
      double closing = it == torque.end() ? 0.0 : it->second * (f >= 0 ? finger_scale[f] : 1.0);
      if (std::abs(closing) < ts_.min_grip_share * grip_effort(j)) closing = ts_.min_grip_share * grip_effort(j);
      // The spring reaches its torque squeeze_rad past the joint: a light squeeze keeps its force when the
      // object moves a few millimetres, instead of a stiff spring's fraction of a millimetre.
      const double q = world_.joint_position(j);
      Spring spring{q + sign(j) * ts_.squeeze_rad, std::abs(closing) / ts_.squeeze_rad, q,
                    std::max(std::abs(closing), grip_effort(j)) / ts_.squeeze_rad};
      if (it != torque.end() && f >= 0) {
        spring.sensed_finger = f;
        spring.unit_stiffness = spring.stiffness;
        spring.unit_back_stiffness = spring.back_stiffness;
        spring.unit_torque = std::abs(closing);
      }
      springs_[j] = spring;
      result_.grip_torque[j] = closing;
      result_.grip_strength_ratio = std::max(result_.grip_strength_ratio,
                                             std::abs(it == torque.end() ? 0.0 : it->second) / model_->joint_effort[j]);
    }
    finger_force_scale_.assign(g_.fingers.size(), 1.0);
    spring_scale_upper_.assign(g_.fingers.size(), kMaxSpringGripScale);
    for (const auto& [j, spring] : springs_)
      if (spring.sensed_finger >= 0 && spring.unit_torque > 0.0)
        spring_scale_upper_[spring.sensed_finger] = std::max(
            kMinSpringGripScale,
            std::min(spring_scale_upper_[spring.sensed_finger], model_->joint_effort[j] / spring.unit_torque));
    calibrating_ = true;
  }

  // The target spring grip, from the grip to the end of the hold: each finger's springs are rescaled until the
  // normal force it makes is its target, as the force grip's torques are (a preload set once from J^T f gave
  // 0.9 of the targets, median of the weakest finger, and under 0.8 on most grasps that then slipped: the
  // spring loses preload as the joint advances, and the table and friction take part of J^T f), up to the
  // first joint's effort limit; the scales are then kept for the tests.
  void calibrate_spring_grip() {
    const std::vector<double> measured = finger_normal_forces();
    // Held to the weakest finger's share (sim/README.md, "Grip": two non-force-closure grasps that held with each
    // finger driven to its own target drop as predicted, no force-closure grasp is lost).
    const std::vector<double> target = balanced_grip_targets(g_.grip_normal_force_n, measured);
    for (std::size_t f = 0; f < g_.fingers.size(); ++f)
      rescale_toward_target(finger_force_scale_[f], target[f], measured[f], kMinSpringGripScale,
                            spring_scale_upper_[f]);
    for (auto& [j, spring] : springs_) {
      if (spring.sensed_finger < 0) continue;
      const double scale = finger_force_scale_[spring.sensed_finger];
      spring.stiffness = scale * spring.unit_stiffness;
      spring.back_stiffness = std::max(spring.unit_back_stiffness, spring.stiffness);
    }
  }

  // The force-controlled grip: each finger's targets as J^T f (target_torques). Each such joint becomes a stiff
  // spring that reaches its torque after grip_preload_travel_rad and cannot push harder (so a finger gives way, as
  // the force-limited analysis assumes, rather than squeeze beyond its target), and whose anchor follows the
  // joint when it advances (so the squeeze is kept when the object moves, instead of running out of travel). The
  // torques ramp in from the touch effort. A finger that touches nothing keeps its touch spring. Torques above a
  // joint's effort limit are clamped, and the ratio recorded.
  void apply_force_grip() {
    const std::map<int, double> torque = target_torques();
    for (const auto& [j, tau] : torque) {
      springs_.erase(j);
      ForceJoint fj;
      fj.base_torque = tau;
      fj.anchor = world_.joint_position(j);
      fj.finger = finger_of_joint(j);
      force_joints_[j] = fj;
    }
    finger_force_scale_.assign(g_.fingers.size(), 1.0);
    grip_level_ = 0.0;
    calibrating_ = true;
  }

  // From the squeeze to the end of the hold: each finger's torques are scaled until the normal force it makes is
  // its target (a multiplicative integrator, as a hand with fingertip force sensors does). J^T f alone does not
  // fix the normal force: a pad pressing on a face can turn part of the torque into friction and a moment, and
  // on the table the table takes some of it. The scales are kept from the tests on, so they load a grip of
  // fixed strength.
  void calibrate_force_grip() {
    const std::vector<double> measured = finger_normal_forces();
    std::vector<double> ramped = g_.grip_normal_force_n;
    for (double& t : ramped) t *= grip_level_;
    const std::vector<double> target = balanced_grip_targets(ramped, measured);
    for (std::size_t f = 0; f < g_.fingers.size(); ++f) {
      // No wind-up past the scale at which the finger's first joint reaches its limit (a little above it, so
      // that the strength ratio shows the hand was short).
      double limit = 4.0;
      for (const auto& [k, fj] : force_joints_)
        if (fj.finger == static_cast<int>(f) && std::abs(fj.base_torque) > 0.0)
          limit = std::min(limit, 1.05 * model_->joint_effort[k] / std::abs(fj.base_torque));
      rescale_toward_target(finger_force_scale_[f], target[f], measured[f], 0.25, std::max(0.25, limit));
    }
  }

  // Per finger (as TrialGrasp::fingers): the normal force its links make on the object now [N].
  std::vector<double> finger_normal_forces() const {
    std::vector<double> measured(g_.fingers.size(), 0.0);
    for (const World::ContactPoint& c : world_.object_contact_points())
      if (finger_of_body_[c.body] >= 0) measured[finger_of_body_[c.body]] += c.normal_force_n;
    return measured;
  }

  // One step of a multiplicative integrator that moves a finger's scale toward the one at which its measured
  // normal force is its target (as a hand with fingertip force sensors does), within [lower, upper]. A finger
  // without a target or without contact keeps its scale.
  void rescale_toward_target(double& scale, double target, double measured, double lower, double upper) const {
    if (!(target > 0.0) || !(measured > 0.0)) return;
    const double error = (target - measured) / target;
    scale *= 1.0 + std::clamp(error, -0.5, 0.5) * std::min(1.0, dt_ / ts_.grip_force_time_constant_s);
    scale = std::clamp(scale, lower, upper);
  }

  // A finger's torques keep their J^T f proportions up to the first joint's effort limit: clamping joints one by
  // one would turn the force away from the normal (into friction, or buckling the finger).
  double force_joint_torque(int j, const ForceJoint& fj) const {
    if (fj.finger < 0) return std::clamp(fj.base_torque, -model_->joint_effort[j], model_->joint_effort[j]);
    double scale = finger_force_scale_[static_cast<std::size_t>(fj.finger)];
    for (const auto& [k, other] : force_joints_)
      if (other.finger == fj.finger && std::abs(other.base_torque) > 0.0)
        scale = std::min(scale, model_->joint_effort[k] / std::abs(other.base_torque));
    return scale * fj.base_torque;
  }

  // The spring grip's calibrated torques, as the tests will load them: recorded, and the strength asked of the hand.
  void freeze_spring_grip() {
    calibrating_ = false;
    for (const auto& [j, spring] : springs_) {
      if (spring.sensed_finger < 0) continue;
      const double torque = finger_force_scale_[spring.sensed_finger] * spring.unit_torque;
      result_.grip_torque[j] = torque;
      result_.grip_strength_ratio = std::max(result_.grip_strength_ratio, torque / model_->joint_effort[j]);
    }
  }

  // A spring-gripping finger whose first joint is at its effort limit: it cannot press harder.
  bool spring_finger_at_limit(std::size_t f) const {
    for (const auto& [j, spring] : springs_)
      if (spring.sensed_finger == static_cast<int>(f) &&
          finger_force_scale_[f] * spring.unit_torque >= (1.0 - 1e-9) * model_->joint_effort[j])
        return true;
    return false;
  }

  // The grip's torques as the tests will load them: recorded, and the strength asked of the hand.
  void freeze_force_grip() {
    calibrating_ = false;
    for (const auto& [j, fj] : force_joints_) {
      const double scale = fj.finger >= 0 ? finger_force_scale_[static_cast<std::size_t>(fj.finger)] : 1.0;
      result_.grip_strength_ratio =
          std::max(result_.grip_strength_ratio, std::abs(scale * fj.base_torque) / model_->joint_effort[j]);
      result_.grip_torque[j] = force_joint_torque(j, fj);
    }
  }

  // Each step: the force-controlled joints' springs. The torque now (ramped from the touch effort) is reached at
  // the preload travel past the anchor; the motor asks for the speed that closes the gap in grip_time_constant_s
  // and may spend at most the spring's force, capped at the torque (implicit, so stiff springs stay stable).
  void update_force_grip() {
    for (auto& [j, fj] : force_joints_) {
      const double torque = (1.0 - grip_level_) * touch_effort(j) + grip_level_ * force_joint_torque(j, fj);
      const double direction = torque >= 0.0 ? 1.0 : -1.0;
      // The joint's stiffness is a property of the hand (effort limit over grip_stiffness_travel_rad), not of the
      // target: a light squeeze is as stiff as a hard one.
      const double stiffness = model_->joint_effort[j] / ts_.grip_stiffness_travel_rad;
      const double travel = std::abs(torque) / stiffness;
      // Closing-direction coordinate of the joint past its anchor; the anchor follows an advancing joint.
      const double advanced = direction * sign(j) * (world_.joint_position(j) - fj.anchor);
      if (advanced > 0.0) fj.anchor += direction * sign(j) * advanced * std::min(1.0, dt_ / ts_.grip_reanchor_s);
      const double gap = travel - direction * sign(j) * (world_.joint_position(j) - fj.anchor);
      const double speed = std::clamp(gap / ts_.grip_time_constant_s, -ts_.grip_speed_rad_s, ts_.grip_speed_rad_s);
      // Pushed back past its preload, the spring stiffens on (up to the joint's limit): a finger whose distal
      // joint gave way at its share would buckle, its proximal joint curling in.
      world_.set_velocity_target(j, direction * sign(j) * speed, std::min(stiffness * std::abs(gap), model_->joint_effort[j]));
    }
  }

  // The hand's contacts with the object now, in the object frame.
  std::vector<MadeContact> contacts_now() const {
    const Eigen::Isometry3d X_OW = world_.object_pose().inverse();
    std::vector<MadeContact> out;
    for (const World::ContactPoint& c : world_.object_contact_points()) {
      MadeContact m;
      m.link = model_->bodies[c.body].link;
      m.finger = finger_of_body_[c.body];
      m.p_O = X_OW * c.point_W;
      m.normal_O = X_OW.linear() * c.normal_W;
      m.normal_force_n = c.normal_force_n;
      m.friction_force_O = X_OW.linear() * c.friction_force_W;
      out.push_back(m);
    }
    return out;
  }

  void command_arm(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    for (std::size_t i = 0; i < g_.arm_joints.size(); ++i)
      world_.set_position_target(g_.arm_joints[i], q[i], qd[i], ts_.arm_position_gain_per_s * dt_);
  }

  // Drives the palm toward X_WP (reached at the next step): the floating base directly, or the arm by
  // resolved-rate damped least squares on the commanded joint vector.
  void command_palm(const Eigen::Isometry3d& X_WP) {
    X_cmd_ = X_WP;
    if (floating_) {
      world_.set_base_target(X_WP * X_PB_);
      return;
    }
    const Eigen::VectorXd q_before = q_cmd_;
    const int n = static_cast<int>(g_.arm_joints.size());
    for (int iter = 0; iter < 2; ++iter) {
      const std::vector<Eigen::Isometry3d> X = forward_kinematics(robot_, q_cmd_, model_->X_WR);
      const Eigen::Isometry3d& X_now = X[g_.palm_link];
      Eigen::Matrix<double, 6, 1> err;
      err.head<3>() = X_WP.translation() - X_now.translation();
      err.tail<3>() = rotation_error(X_WP.linear(), X_now.linear());
      if (err.head<3>().norm() < 1e-6 && err.tail<3>().norm() < 1e-5) break;
      const Eigen::MatrixXd J = geometric_jacobian(robot_, X, g_.palm_link);
      Eigen::MatrixXd Ja(6, n);
      for (int i = 0; i < n; ++i) Ja.col(i) = J.col(robot_.joints[g_.arm_joints[i]].q_index);
      const double lambda2 = 1e-4;
      const Eigen::Matrix<double, 6, 6> A = Ja * Ja.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
      const Eigen::VectorXd dq = Ja.transpose() * A.ldlt().solve(err);
      for (int i = 0; i < n; ++i) {
        const Joint& joint = robot_.joints[g_.arm_joints[i]];
        double& q = q_cmd_[joint.q_index];
        q += dq[i];
        if (joint.type != JointType::continuous && joint.lower < joint.upper) q = std::clamp(q, joint.lower, joint.upper);
      }
    }
    Eigen::VectorXd q(n), qd(n);
    for (int i = 0; i < n; ++i) {
      const int qi = robot_.joints[g_.arm_joints[i]].q_index;
      q[i] = q_cmd_[qi];
      qd[i] = (q_cmd_[qi] - q_before[qi]) / dt_;
    }
    command_arm(q, qd);
  }

  // Displacement of the object's centre (WorldModel::object_center_O) relative to the palm since closing, and its
  // rotation (only the part its shape shows: none for a sphere, the tilt of the axis for a cylinder or cone).
  std::pair<double, double> relative_motion() const { return relative_motion(X_PO_ref_); }
  std::pair<double, double> relative_motion(const Eigen::Isometry3d& X_PO_ref) const {
    const Eigen::Isometry3d X_PO = world_.link_pose(g_.palm_link).inverse() * world_.object_pose();
    const double slip = (X_PO * model_->object_center_O - X_PO_ref * model_->object_center_O).norm();
    switch (model_->object_symmetry) {
      case WorldModel::Symmetry::full:
        return {slip, 0.0};
      case WorldModel::Symmetry::axial: {
        const Eigen::Vector3d a0 = X_PO_ref.linear() * model_->object_axis_O, a1 = X_PO.linear() * model_->object_axis_O;
        return {slip, std::atan2(a0.cross(a1).norm(), a0.dot(a1)) * 180.0 / std::numbers::pi};
      }
      case WorldModel::Symmetry::none:
        break;
    }
    return {slip, angle_deg(X_PO_ref.linear().transpose() * X_PO.linear())};
  }

  void step() {
    update_springs();
    update_force_grip();
    world_.step();
    if (calibrating_ && force_joints_.empty()) calibrate_spring_grip();
    else if (calibrating_) calibrate_force_grip();
    if (ts_.on_step) ts_.on_step(world_, phase_name_, X_cmd_);
    check_physics();
    if (failed_ || !monitoring_) return;
    const ObjectContacts c = world_.object_contacts();
    phase_.max_penetration_m = std::max(phase_.max_penetration_m, c.max_penetration_m);
    if (dropped_) return;
    const auto [slip, rot] = relative_motion();
    const auto [phase_slip, phase_rot] = relative_motion(phase_ref_);
    phase_.phase_slip_m = std::max(phase_.phase_slip_m, phase_slip);
    phase_.phase_rotation_deg = std::max(phase_.phase_rotation_deg, phase_rot);
    std::string reason;
    if (table_check_ && c.table_touching) reason = "table";
    if (c.hand_links_touching < ts_.min_hand_links) {
      if (lost_since_ < 0.0) lost_since_ = world_.time();
      if (world_.time() - lost_since_ > ts_.contact_loss_grace_s && reason.empty()) reason = "contacts";
    } else {
      lost_since_ = -1.0;
    }
    if (reason.empty() && phase_slip > ts_.drop_distance_m) reason = "slip";
    if (reason.empty() && phase_rot > ts_.drop_rotation_deg) reason = "rotation";
    if (!reason.empty()) {
      dropped_ = true;
      result_.drop_reason = reason;
      result_.ended_phase = phase_name_;
      result_.drop_time_s = world_.time();
      result_.slip_m = slip;
      result_.rotation_deg = rot;
    }
  }

  // Ends the trial when the simulation leaves its bounds (TrialSettings::failure_*): the first bound crossed is
  // the reason. Bounds on the object's motion apply until a drop is decided; a non-finite state always fails.
  void check_physics() {
    if (failed_) return;
    auto fail = [&](const char* reason, double value, double limit) {
      failed_ = true;
      result_.physics_failure = PhysicsFailure{reason, phase_name_, world_.time(), value, limit};
    };
    const PhysicsHealth& h = world_.health();
    if (h.nan_steps > 0) return fail("nan", std::numeric_limits<double>::quiet_NaN(), 0.0);
    if (dropped_) return;
    if (h.penetration_m > ts_.failure_penetration_m) return fail("penetration", h.penetration_m, ts_.failure_penetration_m);
    const double speed = world_.object_velocity().norm();
    if (!(speed <= ts_.failure_object_speed_mps)) return fail("object_speed", speed, ts_.failure_object_speed_mps);
    const Eigen::Vector3d p_WC = (world_.object_pose() * model_->X_OC).translation();
    const TablePlacement& table = model_->table;
    const double below = table.table_top_z - p_WC.z();
    if (below > ts_.failure_below_table_m) return fail("below_table", below, ts_.failure_below_table_m);
    const Eigen::Vector3d top_W(table.table_center_xy_W.x(), table.table_center_xy_W.y(), table.table_top_z);
    const double away = std::min((p_WC - world_.link_pose(g_.palm_link).translation()).norm(), (p_WC - top_W).norm());
    if (away > ts_.failure_scene_distance_m) fail("out_of_scene", away, ts_.failure_scene_distance_m);
  }

  bool stopped() const { return failed_ || (dropped_ && ts_.stop_after_drop); }
  bool holding() const { return !dropped_ && !failed_; }

  void run_for(double duration, const std::function<void(double)>& command) {
    const long n = std::lround(duration / dt_);
    for (long i = 0; i < n; ++i) {
      if (stopped()) return;
      command(static_cast<double>(i) * dt_);
      step();
    }
  }

  void fill(PhaseObservation& p, const ObjectContacts& c) const {
    p.contact_points = c.hand_points;
    p.hand_links_touching = c.hand_links_touching;
    p.contact_force_n = c.hand_force_n;
    p.end_time_s = world_.time();
    const auto [slip, rot] = relative_motion();
    p.slip_m = slip;
    p.rotation_deg = rot;
  }

  // active: the phase has something to do (a test switched off or a probe without a load does not run).
  void begin_phase(const std::string& name, bool active = true) {
    phase_name_ = name;
    phase_ = PhaseObservation{};
    phase_.name = name;
    phase_.ran = active && !stopped();
    phase_ref_ = world_.link_pose(g_.palm_link).inverse() * world_.object_pose();
  }
  void end_phase() {
    fill(phase_, world_.object_contacts());
    phase_.held = holding();
    result_.phases.push_back(phase_);
  }

  std::shared_ptr<const WorldModel> model_;
  World world_;
  const TrialGrasp& g_;
  const TrialSettings& ts_;
  const RobotModel& robot_;
  bool floating_;
  double dt_;
  std::vector<bool> finger_joint_;  // per RobotModel joint: in one of the grasp's fingers
  Eigen::Isometry3d X_PB_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q_cmd_;
  // A torsion spring about `target`; pushed back past `anchor` (toward opening) it stiffens to back_stiffness.
  struct Spring {
    double target = 0.0, stiffness = 0.0;
    double anchor = 0.0, back_stiffness = 0.0;
    // A target spring grip's: the finger whose measured normal force rescales it (-1: none), its stiffnesses at
    // scale 1 and its preload torque there.
    int sensed_finger = -1;
    double unit_stiffness = 0.0, unit_back_stiffness = 0.0, unit_torque = 0.0;
  };
  std::map<int, Spring> springs_;  // gripping joints
  std::map<int, ForceJoint> force_joints_;  // force-controlled joints
  std::vector<double> finger_force_scale_;  // per finger: the calibration of its torques
  std::vector<double> spring_scale_upper_;  // per finger: its target springs' largest scale (effort limits)
  std::vector<int> finger_of_body_;         // finger_of_bodies()
  bool calibrating_ = false;
  double grip_level_ = 1.0;            // of the force grip's ramp, 0 to 1
  Eigen::Isometry3d phase_ref_ = Eigen::Isometry3d::Identity();  // X_PO at the current phase's start
  Eigen::Isometry3d X_PO_ref_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WP_grasp_ = Eigen::Isometry3d::Identity(), X_WP_pre_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WP_lift_ = Eigen::Isometry3d::Identity();
  bool monitoring_ = false, table_check_ = false, dropped_ = false, failed_ = false;
  double lost_since_ = -1.0;
  PhaseObservation phase_;
  TrialResult result_;
  std::string phase_name_ = "settle";
  Eigen::Isometry3d X_cmd_ = Eigen::Isometry3d::Identity();
};

}  // namespace

std::vector<int> spread_joints(const TrialGrasp& grasp, const RobotModel& robot) {
  const std::vector<bool> finger = finger_joints(grasp, robot);
  std::vector<int> out;
  for (int j = 0; j < static_cast<int>(robot.joints.size()); ++j) {
    const int sign = j < static_cast<int>(grasp.closing_sign.size()) ? grasp.closing_sign[j] : 0;
    if (finger[j] && sign == 0 && !robot.joints.at(j).mimic &&
        robot.joints.at(j).type != JointType::fixed)
      out.push_back(j);
  }
  return out;
}

TrialResult run_trial(std::shared_ptr<const WorldModel> model, const WorldStart& start, const TrialGrasp& grasp,
                      const TrialSettings& settings) {
  TrialRunner runner(std::move(model), start, grasp, settings);
  return runner.run();
}

}  // namespace graspsim
