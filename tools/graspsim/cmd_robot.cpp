// graspsim robot ROBOT.yaml [--ik-trials N] [--seed S] [--package-path P]... [--out FILE]
// Loads a robot description and its URDF, prints its structure and an arm IK self-test as JSON.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "cli_common.hpp"
#include "grasp_feasibility.hpp"
#include "objects/error.hpp"
#include "robots/hand_description.hpp"
#include "robots/ik.hpp"
#include "robots/kinematics.hpp"

namespace graspsim::cli {
namespace {

const char* type_name(JointType type) {
  switch (type) {
    case JointType::revolute: return "revolute";
    case JointType::continuous: return "continuous";
    case JointType::prismatic: return "prismatic";
    case JointType::fixed: return "fixed";
  }
  return "?";
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json vec(const Eigen::VectorXd& v) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(values.size() - 1, lo + 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

struct RobotArgs {
  std::string file;
  int ik_trials = 200;
  std::uint64_t seed = 1;
  std::vector<std::string> package_paths;
  std::string out;
};

int run_robot(const RobotArgs& args) {
  if (args.ik_trials < 0) throw InputError("", "--ik-trials must not be negative");
  const RobotDescription d = load_robot_description(args.file, args.package_paths);
  const RobotModel& m = d.model;
  nlohmann::json out;
  out["robot"] = d.name;
  out["file"] = d.file;
  out["urdf"] = m.urdf_path;
  out["nq"] = m.nq;

  nlohmann::json links = nlohmann::json::array();
  for (const Link& link : m.links) {
    nlohmann::json l;
    l["name"] = link.name;
    l["parent_joint"] = link.parent_joint >= 0 ? nlohmann::json(m.joints[link.parent_joint].name) : nlohmann::json(nullptr);
    l["mass"] = link.inertial ? link.inertial->mass : 0.0;
    l["collisions"] = link.collisions.size();
    l["visuals"] = link.visuals.size();
    links.push_back(l);
  }
  out["links"] = links;

  nlohmann::json joints = nlohmann::json::array();
  for (const Joint& joint : m.joints) {
    nlohmann::json j;
    j["name"] = joint.name;
    j["type"] = type_name(joint.type);
    j["parent"] = m.links[joint.parent_link].name;
    j["child"] = m.links[joint.child_link].name;
    j["q_index"] = joint.q_index >= 0 ? nlohmann::json(joint.q_index) : nlohmann::json(nullptr);
    j["axis"] = vec(joint.axis);
    if (joint.type == JointType::fixed) {
      j["limits"] = nullptr;
    } else {
      j["limits"] = {{"lower", number_or_null(joint.lower)}, {"upper", number_or_null(joint.upper)},
                     {"effort", joint.effort}, {"velocity", joint.velocity}};
    }
    j["mimic"] = joint.mimic ? nlohmann::json{{"joint", m.joints[joint.mimic->joint].name},
                                              {"multiplier", joint.mimic->multiplier},
                                              {"offset", joint.mimic->offset}}
                             : nlohmann::json(nullptr);
    joints.push_back(j);
  }
  out["joints"] = joints;

  nlohmann::json arm_joints = nlohmann::json::array();
  for (int j : d.arm_joints) arm_joints.push_back(m.joints[j].name);
  out["arm"] = {{"base_link", m.links[d.arm_base_link].name},
                {"tool_link", m.links[d.arm_tool_link].name},
                {"joints", arm_joints},
                {"dof", d.arm_joints.size()}};
  out["palm"] = {{"link", m.links[d.palm.link].name},
                 {"normal", vec(d.palm.normal)},
                 {"approach_offset", d.palm.approach_offset},
                 {"patch", {{"center", vec(d.palm.patch_center)}, {"half_size", vec(d.palm.patch_half_size)}}}};

  const HandGeometry hand = hand_geometry(d);
  out["planner_hand"] = {{"finger_length_m", hand.finger_length}, {"max_aperture_m", hand.max_aperture},
                         {"finger_spacing_m", hand.finger_spacing}, {"palm_width_m", hand.palm_width},
                         {"fingertip_width_m", hand.fingertip_width}};

  nlohmann::json fingers = nlohmann::json::array();
  int hand_dof = 0, hand_joint_count = 0;
  for (const FingerDescription& f : d.fingers) {
    nlohmann::json names = nlohmann::json::array(), mimics = nlohmann::json::array();
    int dof = 0;
    for (int j : f.joints) {
      names.push_back(m.joints[j].name);
      if (m.joints[j].mimic)
        mimics.push_back(m.joints[j].name);
      else
        ++dof;
    }
    hand_dof += dof;
    hand_joint_count += static_cast<int>(f.joints.size());
    fingers.push_back({{"name", f.name},
                       {"role", f.role == FingerRole::thumb ? "thumb" : "finger"},
                       {"joints", names},
                       {"closing", f.closing_sign},
                       {"mimic_joints", mimics},
                       {"dof", dof},
                       {"pad_link", m.links[f.tip_link].name},
                       {"pad", {{"offset", vec(f.pad_offset)}, {"normal", vec(f.pad_normal)}}}});
  }
  out["fingers"] = fingers;
  // DOF: independent coordinates (mimic followers not counted); *_joints: moving joints, followers included.
  out["dof"] = {{"arm", d.arm_joints.size()},
                {"hand", hand_dof},
                {"total", static_cast<int>(d.arm_joints.size()) + hand_dof},
                {"hand_joints", hand_joint_count}};
  nlohmann::json preshapes = nlohmann::json::object();
  for (const auto& [type, angles] : d.preshapes) {
    nlohmann::json a = nlohmann::json::object();
    for (const auto& [joint, angle] : angles) a[m.joints[joint].name] = angle;
    preshapes[std::string(to_string(type))] = a;
  }
  out["preshapes"] = preshapes;

  // IK self-test: targets are FK of random arm configurations within limits (the hand at zero), each solved from
  // another random configuration. Trial t uses a generator seeded from (seed, t), so results do not depend on
  // the trial count.
  // A hand without an arm (arm base link = tool link) has nothing to test: 0 trials, marked as skipped.
  std::vector<double> position_errors, orientation_errors, times_us;
  int converged = 0;
  long restarts = 0;
  const std::vector<int> arm = d.arm_q_indices();
  const int trials = arm.empty() ? 0 : args.ik_trials;
  for (int t = 0; t < trials; ++t) {
    std::seed_seq seq{args.seed, static_cast<std::uint64_t>(t)};
    std::mt19937_64 rng(seq);
    const Eigen::VectorXd q_goal = random_configuration(m, rng, arm);
    const Eigen::Isometry3d X_target = forward_kinematics(m, q_goal)[d.arm_tool_link];
    const Eigen::VectorXd q_seed = random_configuration(m, rng, arm);
    const auto start = std::chrono::steady_clock::now();
    const IkResult r = solve_arm_ik(d, X_target, q_seed, ArmIkOptions{}, rng);
    times_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    converged += r.converged;
    restarts += r.restarts;
    position_errors.push_back(r.position_error_m);
    orientation_errors.push_back(r.orientation_error_rad);
  }
  const double n = std::max(1, trials);
  const double success = trials > 0 ? converged / n : 0.0;
  const ArmIkOptions defaults;
  out["ik_self_test"] = {
      {"trials", trials},
      {"skipped", arm.empty() ? nlohmann::json("the description has no arm") : nlohmann::json(nullptr)},
      {"seed", args.seed},
      {"converged", converged},
      {"success_rate", success},
      {"required_success_rate", 0.995},
      {"tolerance", {{"position_m", defaults.position_tolerance_m}, {"orientation_rad", defaults.orientation_tolerance_rad}}},
      {"position_error_m",
       {{"median", quantile(position_errors, 0.5)},
        {"max", position_errors.empty() ? 0.0 : *std::max_element(position_errors.begin(), position_errors.end())}}},
      {"orientation_error_rad",
       {{"median", quantile(orientation_errors, 0.5)},
        {"max", orientation_errors.empty() ? 0.0
                                           : *std::max_element(orientation_errors.begin(), orientation_errors.end())}}},
      {"solve_time_us", {{"median", quantile(times_us, 0.5)}, {"p99", quantile(times_us, 0.99)}}},
      {"mean_restarts", restarts / n}};
  write_json(out, args.out);
  // A self-test below the required success rate is a run whose checks fail.
  return trials > 0 && success < 0.995 ? 1 : 0;
}

}  // namespace

void add_robot_command(CLI::App& app, CommandRunner& runner) {
  auto args = std::make_shared<RobotArgs>();
  CLI::App* cmd = app.add_subcommand(
      "robot", "Load a robot description (YAML + URDF) and print its structure and an arm IK self-test as JSON");
  cmd->add_option("ROBOT", args->file, "robot description YAML")->required();
  cmd->add_option("--ik-trials", args->ik_trials, "random reachable poses in the IK self-test (default 200)");
  cmd->add_option("--seed", args->seed, "seed of the IK self-test (default 1)");
  cmd->add_option("--package-path", args->package_paths,
                  "package:// root (a folder holding packages, a package folder, or NAME=DIR); repeatable; "
                  "searched before GRASPSIM_PACKAGE_PATH");
  cmd->add_option("--out", args->out, "write the JSON here instead of standard output");
  cmd->callback([&runner, args] { runner = [args] { return run_robot(*args); }; });
}

}  // namespace graspsim::cli
