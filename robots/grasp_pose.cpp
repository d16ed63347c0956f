// The grasp pose pipeline: contacts to targets, seeds, stage 1, stage 2 for the most promising seeds, the hand's
// checks, the pre-grasp and the arm. Each stage is in a file of its own (see grasp_pose.hpp).
#include "robots/grasp_pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "robots/grasp_checks.hpp"
#include "robots/grasp_seeds.hpp"
#include "robots/hand_chain.hpp"
#include "robots/kinematics.hpp"
#include "robots/pose_least_squares.hpp"

namespace graspsim {

using namespace pose_detail;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Per RobotModel link: the hand's links that plan no contact in p: all but the tip links of the fingers with a
// contact and the palm when it has one, each with the links fixed to it (a pad on a fingertip is part of it).
std::vector<bool> unplanned_links(const HandChain& hand, const PoseProblem& p) {
  const RobotModel& model = hand.desc->model;
  std::vector<bool> planned(model.links.size(), false);
  for (const FingerTarget& t : p.fingers) planned[static_cast<std::size_t>(hand.desc->fingers[t.finger].tip_link)] = true;
  if (!p.palm_contacts.empty()) planned[static_cast<std::size_t>(hand.palm)] = true;
  std::vector<bool> out(model.links.size(), false);
  for (int link : hand.links) {
    int rigid = link;  // the link this one is welded to: up through fixed joints
    while (!planned[static_cast<std::size_t>(rigid)] && model.links[rigid].parent_joint >= 0 &&
           model.joints[model.links[rigid].parent_joint].type == JointType::fixed)
      rigid = model.joints[model.links[rigid].parent_joint].parent_link;
    out[static_cast<std::size_t>(link)] = !planned[static_cast<std::size_t>(rigid)];
  }
  return out;
}

// Pre-grasp: the palm backed off along the approach (the palm normal at the grasp), the fingers opened; and the
// deepest the opened hand sinks into the object along that line (informative).
void set_pre_grasp(const CheckContext& context, GraspPose& g) {
  const HandChain& hand = *context.hand;
  const GraspPoseOptions& options = *context.options;
  const Eigen::Vector3d n_palm = hand_poses(hand, g.q, g.X_WP)[hand.palm].linear() * context.n_P;
  g.approach_W = n_palm;
  g.pre_grasp_X_WP = Eigen::Translation3d(-options.pre_grasp_distance_m * g.approach_W) * g.X_WP;
  g.pre_grasp_distance_m = options.pre_grasp_distance_m;
  g.q_pre_grasp = g.q;
  for (std::size_t i = 0; i < hand.free_q.size(); ++i)
    if (hand.closing[i] != 0)
      g.q_pre_grasp = set_free(hand, g.q_pre_grasp, static_cast<int>(i),
                               g.q[hand.free_q[i]] - hand.closing[i] * options.pre_grasp_opening_rad);
  g.q_pre_grasp = expand_mimic(hand.desc->model, g.q_pre_grasp);
  for (int k = 0; k <= 4; ++k) {
    const Eigen::Isometry3d X_line =
        Eigen::Translation3d(-options.pre_grasp_distance_m * (k / 4.0) * g.approach_W) * g.X_WP;
    g.approach_penetration_m =
        std::max(g.approach_penetration_m, deepest_sample(*context.coarse, hand_poses(hand, g.q_pre_grasp, X_line),
                                                          *context.object, hand.desc->model, nullptr));
  }
}

// Touch approach (GraspPoseOptions::touch_approach_m): each finger that reaches a contact opened, alone, so
// that its pad backs off from its grasp position along the contact normal. The direction is first order: the
// damped least-squares joint motion, every flexion joint opened or kept and within its limits; along it, the step
// that puts the pad touch_approach_m back. Opening only matters: a straight finger backs its pad off as well by
// opening its proximal joint and curling its distal one in, and then closes with its distal joint opening, its
// knuckle first onto the object. Jacobians come from forward kinematics, whose frame differs from W by the palm's
// placement: the normal is moved there through the palm.
void set_touch_approach(const CheckContext& context, const PoseProblem& problem, GraspPose& g) {
  const HandChain& hand = *context.hand;
  const RobotDescription& desc = *hand.desc;
  const double d = context.options->touch_approach_m;
  g.q_touch_approach = g.q;
  if (!(d > 0.0)) return;
  constexpr double kDamping = 1e-6;  // [m^2 / rad^2]: a millimetre per radian, below any finger's lever
  const std::vector<Eigen::Isometry3d> X_KL = forward_kinematics(desc.model, g.q);
  const Eigen::Matrix3d R_KW = X_KL[hand.palm].linear() * g.X_WP.linear().transpose();
  for (const FingerTarget& t : problem.fingers) {
    const FingerDescription& finger = desc.fingers[t.finger];
    const Eigen::MatrixXd J = geometric_jacobian(desc.model, X_KL, finger.tip_link, finger.pad_offset).topRows(3);
    std::vector<std::size_t> flexion;  // entries of hand.free_q
    for (int qi : finger_free_q_indices(desc, t.finger, true))
      for (std::size_t i = 0; i < hand.free_q.size(); ++i)
        if (hand.free_q[i] == qi && hand.closing[i] != 0) flexion.push_back(i);
    const Eigen::Vector3d n_K = R_KW * t.n_W;
    Eigen::Vector3d p_K, pad_normal_K;
    finger_pad_in_world(desc, t.finger, X_KL, p_K, pad_normal_K);
    const Eigen::Vector3d wanted = -d * n_K;
    // Active set, one joint at a time (the one furthest out): a joint the solution would close is kept, one it
    // would open past its limit is held there; the others are solved again without it.
    std::vector<double> fixed(flexion.size(), std::numeric_limits<double>::quiet_NaN());
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flexion.size()));
    for (std::size_t pass = 0; pass <= flexion.size(); ++pass) {
      Eigen::Vector3d rest = wanted;
      std::vector<std::size_t> moving;
      for (std::size_t k = 0; k < flexion.size(); ++k) {
        if (std::isnan(fixed[k])) moving.push_back(k);
        else rest -= J.col(hand.free_q[flexion[k]]) * fixed[k];
      }
      Eigen::MatrixXd A(3, static_cast<Eigen::Index>(moving.size()));
      for (std::size_t c = 0; c < moving.size(); ++c)
        A.col(static_cast<Eigen::Index>(c)) = J.col(hand.free_q[flexion[moving[c]]]);
      const Eigen::MatrixXd AtA = A.transpose() * A + kDamping * Eigen::MatrixXd::Identity(A.cols(), A.cols());
      const Eigen::VectorXd x = AtA.ldlt().solve(A.transpose() * rest);
      double worst = 0.0;
      std::size_t worst_k = flexion.size();
      double worst_value = 0.0;
      for (std::size_t c = 0; c < moving.size(); ++c) {
        const std::size_t k = moving[c];
        const int qi = hand.free_q[flexion[k]];
        const double step = x[static_cast<Eigen::Index>(c)];
        dq[static_cast<Eigen::Index>(k)] = step;
        const double closing = hand.closing[flexion[k]] * step;
        const double value = std::clamp(g.q[qi] + step, hand.lower[qi], hand.upper[qi]);
        const double past_limit = std::abs(g.q[qi] + step - value);
        if (closing > worst) worst = closing, worst_k = k, worst_value = 0.0;
        if (past_limit > worst) worst = past_limit, worst_k = k, worst_value = value - g.q[qi];
      }
      if (worst_k == flexion.size()) break;
      fixed[worst_k] = worst_value;
      dq[static_cast<Eigen::Index>(worst_k)] = worst_value;
    }
    // The motion is first order: along that joint-space line, the step at which the pad lies d back along the
    // normal (a few secant steps; the line curves, by up to half as much again over a centimetre), within limits.
    const auto stepped = [&](double step) {
      Eigen::VectorXd q = g.q;
      for (std::size_t k = 0; k < flexion.size(); ++k)
        q = set_free(hand, q, static_cast<int>(flexion[k]),
                     g.q[hand.free_q[flexion[k]]] + step * dq[static_cast<Eigen::Index>(k)]);
      return expand_mimic(desc.model, q);
    };
    const auto backed_off = [&](double step) {
      Eigen::Vector3d p, n;
      finger_pad_in_world(desc, t.finger, forward_kinematics(desc.model, stepped(step)), p, n);
      return -(p - p_K).dot(n_K);
    };
    double longest = 2.0;  // the furthest step within the limits
    for (std::size_t k = 0; k < flexion.size(); ++k) {
      const int qi = hand.free_q[flexion[k]];
      const double change = dq[static_cast<Eigen::Index>(k)];
      if (change > 0.0) longest = std::min(longest, (hand.upper[qi] - g.q[qi]) / change);
      if (change < 0.0) longest = std::min(longest, (hand.lower[qi] - g.q[qi]) / change);
    }
    double step = 1.0, previous_step = 0.0, previous_error = -d;
    for (int iteration = 0; iteration < 4 && dq.norm() > 0.0; ++iteration) {
      const double error = backed_off(step) - d;
      if (std::abs(error) < 1e-5 || error == previous_error) break;
      const double next = std::clamp(step - error * (step - previous_step) / (error - previous_error), 0.1, longest);
      previous_step = step, previous_error = error, step = next;
    }
    const Eigen::VectorXd q_finger = stepped(step);
    for (int qi : finger_free_q_indices(desc, t.finger, true)) g.q_touch_approach[qi] = q_finger[qi];
  }
  g.q_touch_approach = expand_mimic(desc.model, g.q_touch_approach);
}

// "out of reach: ..." when the target frame T (X_LT on the arm's tool link L) at p_W lies farther from the arm's
// first joint than the chain can stretch (the sum of the joint offsets after it, the prismatic strokes and |X_LT|:
// an upper bound, so a target it rejects no IK could reach); empty otherwise.
std::string out_of_reach(const RobotDescription& desc, const Eigen::Isometry3d& X_LT, const Eigen::Vector3d& p_W,
                         const std::vector<Eigen::Isometry3d>& X_WL) {
  const RobotModel& model = desc.model;
  std::vector<int> chain;  // joints from the tool link up to the base link
  for (int l = desc.arm_tool_link; l != desc.arm_base_link && l >= 0 && model.links[l].parent_joint >= 0;
       l = model.joints[model.links[l].parent_joint].parent_link)
    chain.push_back(model.links[l].parent_joint);
  int first = -1;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    if (model.joints[*it].type != JointType::fixed) {
      first = *it;
      break;
    }
  if (first < 0) return "";
  double reach = X_LT.translation().norm();
  bool after_first = false;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Joint& j = model.joints[*it];
    if (after_first) reach += j.X_PJ.translation().norm();
    if (j.type == JointType::prismatic) reach += std::max(std::abs(j.lower), std::abs(j.upper));
    after_first = after_first || *it == first;
  }
  const Joint& j1 = model.joints[first];
  const Eigen::Vector3d p_J1 = (X_WL[j1.parent_link] * j1.X_PJ).translation();
  const double distance = (p_W - p_J1).norm();
  if (distance <= reach) return "";
  return "out of reach: the palm target is " + format_mm(distance) + " from the arm's first joint, which reaches " +
         format_mm(reach);
}

// The arm links that stand over the table at the arm's seed posture (a pedestal below the top does not) kept
// above it by options.arm_table_clearance_m at the grasp and at the pre-grasp, so that the approach between them
// does not drag the wrist over the table. Returns the reason of a failure, empty when clear.
std::string arm_below_table(const CheckContext& context, const std::vector<LinkSample>& arm_samples,
                            const Eigen::VectorXd& q_seed, const GraspPose& g) {
  const GraspPoseOptions& options = *context.options;
  if (!std::isfinite(options.floor_z_W)) return "";
  const RobotModel& model = context.hand->desc->model;
  const std::vector<Eigen::Isometry3d> X_seed = forward_kinematics(model, q_seed);
  std::vector<double> lowest_at_seed(model.links.size(), std::numeric_limits<double>::infinity());
  for (const LinkSample& sample : arm_samples)
    lowest_at_seed[sample.link] = std::min(lowest_at_seed[sample.link], (X_seed[sample.link] * sample.p_L).z());
  std::vector<LinkSample> over_table;
  for (const LinkSample& sample : arm_samples)
    if (lowest_at_seed[sample.link] > options.floor_z_W + options.arm_table_clearance_m) over_table.push_back(sample);
  for (const auto& [q, where] : {std::pair{&g.q, "the grasp"}, std::pair{&g.q_pre_grasp, "the pre-grasp"}}) {
    int link = -1;
    const double z = lowest_sample_z(over_table, forward_kinematics(model, *q), &link);
    const double height = z - options.floor_z_W;
    if (height < options.arm_table_clearance_m)
      return "table: at " + std::string(where) + " arm link " + model.links[link].name + " is " +
             (height < 0.0 ? format_mm(-height) + " below" : "only " + format_mm(height) + " above") +
             " the table top (min " + format_mm(options.arm_table_clearance_m) + " above)";
  }
  return "";
}

// The arm for the grasp and the pre-grasp (backed off the full distance, or, where the arm cannot get there, 60% or
// 30% of it), then the arm links against the object; appends the arm joints' margins. Returns the reason of a
// failure, empty when the arm reaches both.
std::string solve_arm(const CheckContext& context, const Eigen::Isometry3d& X_LT, const Eigen::VectorXd& q_arm_seed,
                      std::mt19937_64& rng, GraspPose& g) {
  const HandChain& hand = *context.hand;
  const RobotDescription& desc = *hand.desc;
  const RobotModel& model = desc.model;
  const GraspPoseOptions& options = *context.options;
  const auto mm = format_mm;
  std::string reason;
  ArmIkOptions ik = options.arm_ik;
  ik.X_LT = X_LT;
  if (ik.q_posture.size() != model.nq) ik.q_posture = q_arm_seed;
  Eigen::VectorXd seed = q_arm_seed;
  for (int qi : hand.free_q) seed[qi] = g.q[qi];
  seed = expand_mimic(model, seed);
  if (std::string far = out_of_reach(desc, X_LT, g.X_WP.translation(), forward_kinematics(model, seed));
      !far.empty())
    return far;  // no IK could: said apart from an IK that did not converge
  const IkResult arm = solve_arm_ik(desc, g.X_WP, seed, ik, rng);
  g.arm_position_error_m = arm.position_error_m;
  g.arm_orientation_error_rad = arm.orientation_error_rad;
  if (!arm.converged) {
    reason = "arm IK failed: palm pose out of reach (position error " + mm(arm.position_error_m) +
             ", orientation error " + std::to_string(arm.orientation_error_rad * 180.0 / kPi).substr(0, 5) + " deg)";
  } else {
    for (int qi : desc.arm_q_indices()) g.q[qi] = g.q_touch_approach[qi] = arm.q[qi];
    g.q = expand_mimic(model, g.q);
    Eigen::VectorXd pre_seed = g.q_pre_grasp;
    for (int qi : desc.arm_q_indices()) pre_seed[qi] = arm.q[qi];
    IkResult pre;
    for (double fraction : {1.0, 0.6, 0.3}) {
      const Eigen::Isometry3d X_pre =
          Eigen::Translation3d(-fraction * options.pre_grasp_distance_m * g.approach_W) * g.X_WP;
      pre = solve_arm_ik(desc, X_pre, expand_mimic(model, pre_seed), ik, rng);
      if (pre.converged) {
        g.pre_grasp_X_WP = X_pre;
        g.pre_grasp_distance_m = fraction * options.pre_grasp_distance_m;
        break;
      }
    }
    if (!pre.converged) {
      reason = "arm IK failed for the pre-grasp pose, even backed off only " + mm(0.3 * options.pre_grasp_distance_m) +
               " (position error " + mm(pre.position_error_m) + ")";
    } else {
      for (int qi : desc.arm_q_indices()) g.q_pre_grasp[qi] = pre.q[qi];
      g.q_pre_grasp = expand_mimic(model, g.q_pre_grasp);
      g.arm_solved = true;
      // arm links against the object
      const std::vector<Eigen::Isometry3d> X_arm = forward_kinematics(model, g.q);
      std::vector<int> arm_links;
      for (int l = 0; l < static_cast<int>(model.links.size()); ++l)
        if (std::find(hand.links.begin(), hand.links.end(), l) == hand.links.end()) arm_links.push_back(l);
      const std::vector<LinkSample> arm_samples = sample_links(model, arm_links, 2 * options.sample_spacing_m);
      std::string link;
      const double d = deepest_sample(arm_samples, X_arm, *context.object, model, &link);
      if (d > g.penetration_m) {
        g.penetration_m = d;
        g.deepest_link = link;
      }
      if (d > options.max_penetration_m)
        reason = "penetration: " + link + " " + mm(d) + " inside the object (max " + mm(options.max_penetration_m) + ")";
      if (reason.empty()) reason = arm_below_table(context, arm_samples, seed, g);
    }
  }
  for (int qi : desc.arm_q_indices()) {
    int joint = -1;
    for (int j = 0; j < static_cast<int>(model.joints.size()); ++j)
      if (model.joints[j].q_index == qi) joint = j;
    const double m = std::min(g.q[qi] - hand.lower[qi], hand.upper[qi] - g.q[qi]);
    g.margins.push_back({model.joints[joint].name, g.q[qi], m});
    g.min_margin = std::min(g.min_margin, m);
  }
  return reason;
}

}  // namespace

Eigen::VectorXd default_arm_posture(const RobotDescription& desc) {
  if (desc.arm_joints.empty()) return Eigen::VectorXd();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(desc.model.nq);
  const std::vector<int> arm = desc.arm_q_indices();
  if (desc.name == "graspsim_arm_hand" && arm.size() == 7) {
    const double posture[7] = {0.0, 0.6, 0.0, 1.6, 0.0, 0.9, 0.0};
    for (int i = 0; i < 7; ++i) q[arm[i]] = posture[i];
  } else {
    const Eigen::VectorXd lo = lower_limits(desc.model), hi = upper_limits(desc.model);
    for (int qi : arm) q[qi] = std::isfinite(lo[qi]) && std::isfinite(hi[qi]) ? 0.5 * (lo[qi] + hi[qi]) : 0.0;
  }
  return q;
}

GraspPose solve_grasp_pose(const RobotDescription& desc, GraspType grasp_type, std::span<const Contact> contacts_O,
                           const ObjectModel& object, const Eigen::Isometry3d& X_WO, const GraspPoseOptions& options) {
  const RobotModel& model = desc.model;
  const HandChain hand = make_hand_chain(desc);
  const Eigen::VectorXd q_preshape = desc.apply_preshape(grasp_type, Eigen::VectorXd::Zero(model.nq));  // throws for
                                                                                                          // bad types

  // ---- contacts to targets
  std::vector<WorldContact> contacts;
  contacts.reserve(contacts_O.size());
  for (const Contact& c : contacts_O) contacts.push_back({c.part, X_WO * c.position, X_WO.linear() * c.normal});
  int thumb_contact = -1;
  PoseProblem problem = make_pose_problem(hand, contacts, &thumb_contact);
  problem.weights = {options.normal_weight_m, options.posture_weight_m, options.penetration_weight,
                     options.max_penetration_m, options.unplanned_clearance_m, options.flat_palm_weight};
  problem.floor_z = options.floor_z_W;
  const PosedObjectDistance geo(object, X_WO);
  problem.object = &geo;

  GraspPose result;
  result.grasp_type = grasp_type;

  // ---- seeds: palm orientations x finger starts, each with its finger assignment
  const PalmLayout layout = palm_layout(hand, q_preshape);
  const std::vector<PalmOrientation> orientations =
      palm_orientations(problem, thumb_contact, grasp_type, options.floor_z_W);
  const std::vector<PoseState> seeds = seed_states(problem, orientations, layout, q_preshape, options.max_seeds);
  std::vector<PoseProblem> problems = assign_fingers(problem, seeds, layout);
  for (PoseProblem& p : problems) p.keep_clear = unplanned_links(hand, p);

  // ---- stage 1: contacts only
  std::vector<PoseState> solved(seeds.size());
  for (std::size_t s = 0; s < seeds.size(); ++s)
    solved[s] = levenberg_marquardt(problems[s], seeds[s], options.max_iterations);
  std::vector<std::size_t> order(seeds.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return solved[a].cost < solved[b].cost; });
  result.seeds_tried = static_cast<int>(seeds.size());

  // ---- stage 2: with the penetration (and floor) penalty, for the best few
  const std::vector<LinkSample> coarse = sample_links(model, hand.links, options.sample_spacing_m);
  const std::vector<SampleGroup> coarse_groups = group_samples(coarse);
  const std::vector<LinkSample> fine = sample_links(model, hand.links, 0.5 * options.sample_spacing_m);
  const std::vector<SampleGroup> fine_groups = group_samples(fine);
  auto refine = [&](std::size_t seed) {
    PoseProblem p = problems[seed];
    p.samples = &coarse;
    p.groups = &coarse_groups;
    PoseState st = levenberg_marquardt(p, solved[seed], std::max(10, options.max_iterations / 3));
    // polish: the pads onto their contacts, normals and posture only as tie-breakers
    p.weights.normal_weight_m *= 0.1;
    p.weights.posture_weight_m *= 0.1;
    st = levenberg_marquardt(p, st, std::max(10, options.max_iterations / 5));
    return st;
  };
  // A seed whose pads stay far from their contacts without any penetration penalty cannot pass: not refined
  // (unless no seed is better, so that the result still says why).
  auto pad_error = [&](std::size_t seed) {
    const Eigen::VectorXd r = problems[seed].residual(solved[seed].X_WP, solved[seed].q);
    double worst = 0.0;
    for (std::size_t i = 0; i < problems[seed].fingers.size(); ++i) worst = std::max(worst, r.segment<3>(6 * i).norm());
    return worst;
  };
  // Ranked by the stage-2 cost at the stage-1 solution (penetration and floor included).
  std::vector<double> stage2_cost(seeds.size());
  for (std::size_t seed = 0; seed < seeds.size(); ++seed) {
    PoseProblem p = problems[seed];
    p.samples = &coarse;
    p.groups = &coarse_groups;
    stage2_cost[seed] = p.residual(solved[seed].X_WP, solved[seed].q).squaredNorm();
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return stage2_cost[a] < stage2_cost[b]; });
  std::vector<std::size_t> promising;
  for (std::size_t seed : order)
    if (pad_error(seed) <= 2.0 * options.max_residual_m) promising.push_back(seed);
  if (promising.empty()) promising.push_back(order.front());
  if (static_cast<int>(promising.size()) > std::max(1, options.max_refined)) promising.resize(std::max(1, options.max_refined));

  // ---- checks, pre-grasp, arm IK; the first candidate passing everything wins, otherwise the first one is reported
  std::mt19937_64 rng(options.seed);
  const bool with_arm = options.solve_arm && !desc.arm_joints.empty();
  Eigen::Isometry3d X_LT = Eigen::Isometry3d::Identity();
  const Eigen::VectorXd q_arm_seed =
      options.q_arm_seed.size() == model.nq ? options.q_arm_seed : default_arm_posture(desc);
  if (with_arm) {
    const auto Xz = forward_kinematics(model, q_arm_seed);
    X_LT = Xz[desc.arm_tool_link].inverse() * Xz[hand.palm];
  }
  CheckContext context;
  context.hand = &hand;
  context.contacts = contacts;
  context.object = &geo;
  context.coarse = &coarse;
  context.fine = &fine;
  context.fine_groups = &fine_groups;
  context.options = &options;
  context.n_P = layout.n_P;
  bool have_result = false;
  for (std::size_t seed : promising) {
    const PoseState state = refine(seed);
    GraspPose g;
    g.grasp_type = grasp_type;
    g.seeds_tried = result.seeds_tried;
    g.cost = state.cost;
    g.X_WP = state.X_WP;
    g.q = state.q;
    std::string reason = check_hand(context, problems[seed], solved[seed], g);
    set_pre_grasp(context, g);
    set_touch_approach(context, problems[seed], g);
    if (reason.empty() && with_arm) reason = solve_arm(context, X_LT, q_arm_seed, rng, g);
    g.feasible = reason.empty();
    g.reason = reason;
    if (!have_result || g.feasible) {
      result = g;
      have_result = true;
    }
    if (g.feasible) break;
  }
  return result;
}

}  // namespace graspsim
