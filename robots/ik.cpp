#include "robots/ik.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "robots/kinematics.hpp"

namespace graspsim {
namespace {

constexpr int kMaxArmDof = 12;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using ArmVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxArmDof, 1>;
using ArmJac = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxArmDof>;

// The arm as a flat chain of moving joints, fixed joints folded into the transforms between them.
struct ArmChain {
  int n = 0;
  std::array<Eigen::Isometry3d, kMaxArmDof> X_prev;  // joint k's frame in the previous moving child (or base)
  std::array<Eigen::Vector3d, kMaxArmDof> axis;     // in the joint frame
  std::array<bool, kMaxArmDof> prismatic{};
  std::array<int, kMaxArmDof> q_index{};
  ArmVec lo, hi, posture;
  Eigen::Isometry3d X_last = Eigen::Isometry3d::Identity();  // tool frame T in the last moving child
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();    // arm base in W
};

ArmChain make_chain(const RobotDescription& desc, const Eigen::VectorXd& q_seed, const ArmIkOptions& options) {
  const RobotModel& model = desc.model;
  if (q_seed.size() != model.nq)
    throw std::invalid_argument("solve_arm_ik: q_seed has " + std::to_string(q_seed.size()) + " entries, nq = " +
                                std::to_string(model.nq));
  ArmChain chain;
  const std::vector<int> path = joint_path(model, desc.arm_base_link, desc.arm_tool_link);
  int moving = 0;
  for (int j : path) moving += model.joints[j].type != JointType::fixed;
  if (moving > kMaxArmDof)
    throw std::invalid_argument("solve_arm_ik: the arm chain has " + std::to_string(moving) +
                                " moving joints (at most " + std::to_string(kMaxArmDof) + " supported)");
  chain.lo.resize(moving);
  chain.hi.resize(moving);
  chain.posture.resize(moving);
  Eigen::Isometry3d X_acc = Eigen::Isometry3d::Identity();
  for (int j : path) {
    const Joint& joint = model.joints[j];
    if (joint.type == JointType::fixed) {
      X_acc = X_acc * joint.X_PJ;
      continue;
    }
    const int k = chain.n++;
    chain.X_prev[k] = X_acc * joint.X_PJ;
    X_acc = Eigen::Isometry3d::Identity();
    chain.axis[k] = joint.axis;
    chain.prismatic[k] = joint.type == JointType::prismatic;
    chain.q_index[k] = joint.q_index;
    chain.lo[k] = joint.lower;
    chain.hi[k] = joint.upper;
    if (options.q_posture.size() == model.nq)
      chain.posture[k] = options.q_posture[joint.q_index];
    else
      chain.posture[k] = std::isfinite(joint.lower) && std::isfinite(joint.upper) ? 0.5 * (joint.lower + joint.upper)
                                                                                  : 0.0;
  }
  chain.X_last = X_acc * options.X_LT;
  chain.X_WB = forward_kinematics(model, q_seed)[desc.arm_base_link];
  return chain;
}

// Tool pose and Jacobian (rows: translational velocity of the tool point, angular velocity; in W).
void chain_fk(const ArmChain& chain, const ArmVec& q, Eigen::Isometry3d& X_WT, ArmJac* J) {
  std::array<Eigen::Vector3d, kMaxArmDof> a_W, o_W;
  Eigen::Isometry3d X = chain.X_WB;
  for (int k = 0; k < chain.n; ++k) {
    X = X * chain.X_prev[k];
    a_W[k] = X.linear() * chain.axis[k];
    o_W[k] = X.translation();
    if (chain.prismatic[k]) {
      X.translation() += q[k] * a_W[k];
    } else {
      X.linear() = X.linear() * Eigen::AngleAxisd(q[k], chain.axis[k]).toRotationMatrix();
    }
  }
  X_WT = X * chain.X_last;
  if (!J) return;
  const Eigen::Vector3d p = X_WT.translation();
  for (int k = 0; k < chain.n; ++k) {
    if (chain.prismatic[k]) {
      J->col(k) << a_W[k], Eigen::Vector3d::Zero();
    } else {
      J->col(k) << a_W[k].cross(p - o_W[k]), a_W[k];
    }
  }
}

Vec6 pose_error(const Eigen::Isometry3d& X_target, const Eigen::Isometry3d& X) {
  Vec6 e;
  e.head<3>() = X_target.translation() - X.translation();
  e.tail<3>() = rotation_error(X_target.linear(), X.linear());
  return e;
}

struct Attempt {
  ArmVec q;
  double position_error = std::numeric_limits<double>::infinity();
  double orientation_error = std::numeric_limits<double>::infinity();
  int iterations = 0;
  bool converged = false;
  double score() const { return position_error + orientation_error * 0.1; }  // 1 deg ~ 1.7 mm
};

Attempt run_attempt(const ArmChain& chain, const Eigen::Isometry3d& X_target, ArmVec q, const ArmIkOptions& o) {
  const int n = chain.n;
  Attempt best;
  best.q = q;
  ArmJac J(6, n);
  Eigen::Isometry3d X;
  int since_improvement = 0;
  int polish_steps = 0;
  double best_seen = std::numeric_limits<double>::infinity();
  // Records q if it beats the best so far (a converged q only by a converged one); true when within tolerance.
  auto consider = [&](const Vec6& e) {
    const double ep = e.head<3>().norm(), eo = e.tail<3>().norm();
    Attempt current;
    current.position_error = ep;
    current.orientation_error = eo;
    current.converged = ep <= o.position_tolerance_m && eo <= o.orientation_tolerance_rad;
    if ((current.converged && (!best.converged || current.score() < best.score())) ||
        (!best.converged && current.score() < best.score())) {
      best.q = q;
      best.position_error = ep;
      best.orientation_error = eo;
      best.converged = current.converged;
    }
    if (current.score() < best_seen * 0.99) {
      since_improvement = 0;
    } else {
      ++since_improvement;
    }
    best_seen = std::min(best_seen, current.score());
    return current.converged;
  };
  int it = 0;
  for (; it < o.max_iterations; ++it) {
    chain_fk(chain, q, X, &J);
    const Vec6 e = pose_error(X_target, X);
    if (consider(e)) {
      // Within tolerance: polish for up to three more steps toward a tenth of it (quadratic convergence
      // makes that nearly free), keeping the best converged q.
      const bool tight = e.head<3>().norm() <= 0.1 * o.position_tolerance_m &&
                         e.tail<3>().norm() <= 0.1 * o.orientation_tolerance_rad;
      if (tight || polish_steps >= 3) break;
      ++polish_steps;
    } else if (since_improvement > 8) {
      break;  // stalled (a joint limit or a singularity): let a restart try elsewhere
    }
    // Levenberg-Marquardt (Sugihara-style damping: lambda = c |e|^2 + bias) in the task-space form
    // dq = J^T (J J^T + lambda I)^-1 e, plus a posture pull projected into the (damped) null space.
    const double lambda = o.error_damping * e.squaredNorm() + o.damping;
    Mat6 A = J * J.transpose();
    A.diagonal().array() += lambda;
    const Eigen::LLT<Mat6> llt(A);
    ArmVec dq = J.transpose() * llt.solve(e);
    if (o.posture_gain > 0 && polish_steps == 0) {  // the damped projection leaks into the task: not when polishing
      const ArmVec z = o.posture_gain * (chain.posture - q);
      dq += z - J.transpose() * llt.solve(J * z);
    }
    const double max_step = dq.cwiseAbs().maxCoeff();
    if (max_step > 0.5) dq *= 0.5 / max_step;
    q = (q + dq).cwiseMax(chain.lo).cwiseMin(chain.hi);
  }
  if (it == o.max_iterations) {  // the last step was not evaluated yet
    chain_fk(chain, q, X, nullptr);
    consider(pose_error(X_target, X));
  }
  best.iterations = std::min(it + 1, o.max_iterations);
  return best;
}

}  // namespace

IkResult solve_arm_ik(const RobotDescription& desc, const Eigen::Isometry3d& X_W_target, const Eigen::VectorXd& q_seed,
                      const ArmIkOptions& options, std::mt19937_64& rng) {
  const auto start = std::chrono::steady_clock::now();
  const ArmChain chain = make_chain(desc, q_seed, options);
  ArmVec q0(chain.n);
  for (int k = 0; k < chain.n; ++k) q0[k] = std::clamp(q_seed[chain.q_index[k]], chain.lo[k], chain.hi[k]);

  IkResult result;
  if (chain.n == 0) {  // a hand without an arm: nothing to move, report how far the tool is
    Eigen::Isometry3d X;
    chain_fk(chain, q0, X, nullptr);
    const Vec6 e = pose_error(X_W_target, X);
    result.q = q_seed;
    result.position_error_m = e.head<3>().norm();
    result.orientation_error_rad = e.tail<3>().norm();
    result.converged = result.position_error_m <= options.position_tolerance_m &&
                       result.orientation_error_rad <= options.orientation_tolerance_rad;
    return result;
  }
  Attempt best = run_attempt(chain, X_W_target, q0, options);
  result.iterations = best.iterations;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int r = 0; r < options.max_restarts && !best.converged; ++r) {
    if (options.time_budget_s > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > options.time_budget_s) {
      result.time_budget_hit = true;
      break;
    }
    ArmVec q(chain.n);
    for (int k = 0; k < chain.n; ++k) {
      const double a = std::isfinite(chain.lo[k]) ? chain.lo[k] : -M_PI;
      const double b = std::isfinite(chain.hi[k]) ? chain.hi[k] : M_PI;
      q[k] = a + (b - a) * unit(rng);
    }
    Attempt attempt = run_attempt(chain, X_W_target, q, options);
    result.iterations += attempt.iterations;
    result.restarts = r + 1;
    if (attempt.converged || attempt.score() < best.score()) best = attempt;
  }
  result.q = q_seed;
  for (int k = 0; k < chain.n; ++k) result.q[chain.q_index[k]] = best.q[k];
  result.converged = best.converged;
  result.position_error_m = best.position_error;
  result.orientation_error_rad = best.orientation_error;
  return result;
}

std::vector<int> finger_free_q_indices(const RobotDescription& desc, int finger, bool lock_spread) {
  const RobotModel& model = desc.model;
  const FingerDescription& f = desc.fingers.at(finger);
  std::vector<int> out;
  for (std::size_t k = 0; k < f.joints.size(); ++k) {
    if (lock_spread && f.closing_sign[k] == 0) continue;
    int j = f.joints[k];
    while (model.joints[j].mimic) j = model.joints[j].mimic->joint;
    const int qi = model.joints[j].q_index;
    if (qi >= 0 && std::find(out.begin(), out.end(), qi) == out.end()) out.push_back(qi);
  }
  return out;
}

void finger_pad_in_world(const RobotDescription& desc, int finger, const std::vector<Eigen::Isometry3d>& X_WL,
                         Eigen::Vector3d& p_W_pad, Eigen::Vector3d& n_W_pad) {
  const FingerDescription& f = desc.fingers.at(finger);
  const Eigen::Isometry3d& X_WT = X_WL.at(f.tip_link);
  p_W_pad = X_WT * f.pad_offset;
  n_W_pad = X_WT.linear() * f.pad_normal;
}

FingerIkResult solve_finger_ik(const RobotDescription& desc, int finger, const Eigen::VectorXd& q,
                               const Eigen::Vector3d& p_W_target, const Eigen::Vector3d& n_W_target,
                               const FingerIkOptions& options) {
  const RobotModel& model = desc.model;
  if (q.size() != model.nq) throw std::invalid_argument("solve_finger_ik: q has the wrong size");
  if (finger < 0 || finger >= static_cast<int>(desc.fingers.size()))
    throw std::invalid_argument("solve_finger_ik: bad finger index");
  const Eigen::Vector3d n_target = n_W_target.normalized();
  const std::vector<int> free = finger_free_q_indices(desc, finger, options.lock_spread);
  const int m = static_cast<int>(free.size());
  const FingerDescription& f = desc.fingers[finger];
  const Eigen::VectorXd lo = lower_limits(model), hi = upper_limits(model);
  const double w = options.normal_weight_m;

  struct Eval {
    double position_error, normal_error, cost;
    Eigen::Vector3d p, n;
  };
  auto evaluate = [&](const Eigen::VectorXd& qq, Eigen::VectorXd* r, Eigen::MatrixXd* Jr) {
    const auto X_WL = forward_kinematics(model, qq);
    Eval ev;
    finger_pad_in_world(desc, finger, X_WL, ev.p, ev.n);
    ev.position_error = (ev.p - p_W_target).norm();
    ev.normal_error = std::acos(std::clamp(ev.n.dot(n_target), -1.0, 1.0));
    ev.cost = (ev.p - p_W_target).squaredNorm() + w * w * (ev.n - n_target).squaredNorm();
    if (r) {
      r->resize(6);
      r->head<3>() = ev.p - p_W_target;
      r->tail<3>() = w * (ev.n - n_target);
      const Eigen::MatrixXd J = geometric_jacobian(model, X_WL, f.tip_link, f.pad_offset, MimicColumns::fold);
      Jr->resize(6, m);
      Eigen::Matrix3d n_hat;
      n_hat << 0, -ev.n.z(), ev.n.y(), ev.n.z(), 0, -ev.n.x(), -ev.n.y(), ev.n.x(), 0;
      for (int c = 0; c < m; ++c) {
        Jr->col(c).head<3>() = J.col(free[c]).head<3>();
        Jr->col(c).tail<3>() = -w * (n_hat * J.col(free[c]).tail<3>());  // d n / dt = omega x n
      }
    }
    return ev;
  };
  auto better = [&](const Eval& a, const Eval& b) {
    const bool ra = a.position_error <= options.position_tolerance_m;
    const bool rb = b.position_error <= options.position_tolerance_m;
    if (ra != rb) return ra;
    if (ra) return a.normal_error < b.normal_error - 1e-12;
    return a.cost < b.cost;
  };

  FingerIkResult result;
  Eigen::VectorXd best_q = expand_mimic(model, clamp_to_limits(model, q));
  Eval best = evaluate(best_q, nullptr, nullptr);
  int iterations = 0;
  for (int s = 0; s < std::max(1, options.starts); ++s) {
    Eigen::VectorXd qq = expand_mimic(model, clamp_to_limits(model, q));
    if (s > 0) {
      // Deterministic starts spread over the ranges: fractions 1/4, 1/2, 3/4, ... of each free joint's range.
      const double t = static_cast<double>(s) / (std::max(1, options.starts - 1) + 1);
      for (int c = 0; c < m; ++c) {
        const int i = free[c];
        const double a = std::isfinite(lo[i]) ? lo[i] : -M_PI, b = std::isfinite(hi[i]) ? hi[i] : M_PI;
        qq[i] = a + t * (b - a);
      }
      qq = expand_mimic(model, qq);
    }
    Eigen::VectorXd r;
    Eigen::MatrixXd Jr;
    Eval ev = evaluate(qq, &r, &Jr);
    double lambda = 1e-4;
    for (int it = 0; it < options.max_iterations && m > 0; ++it) {
      ++iterations;
      const Eigen::MatrixXd H = Jr.transpose() * Jr;
      const Eigen::VectorXd g = Jr.transpose() * r;
      Eigen::MatrixXd A = H;
      A.diagonal().array() += lambda * (1.0 + H.diagonal().array());
      Eigen::VectorXd dq = -A.ldlt().solve(g);
      Eigen::VectorXd trial = qq;
      for (int c = 0; c < m; ++c) trial[free[c]] = std::clamp(qq[free[c]] + dq[c], lo[free[c]], hi[free[c]]);
      trial = expand_mimic(model, trial);
      Eigen::VectorXd r_trial;
      Eigen::MatrixXd J_trial;
      const Eval ev_trial = evaluate(trial, &r_trial, &J_trial);
      if (ev_trial.cost < ev.cost) {
        const double gain = ev.cost - ev_trial.cost;
        qq = trial;
        r = r_trial;
        Jr = J_trial;
        ev = ev_trial;
        lambda = std::max(lambda * 0.3, 1e-9);
        if (gain < 1e-14) break;
      } else {
        lambda *= 10;
        if (lambda > 1e6) break;
      }
    }
    if (better(ev, best)) {
      best = ev;
      best_q = qq;
    }
  }
  result.q = best_q;
  result.position_error_m = best.position_error;
  result.normal_error_rad = best.normal_error;
  result.reachable = best.position_error <= options.position_tolerance_m;
  result.p_W_pad = best.p;
  result.n_W_pad = best.n;
  result.iterations = iterations;
  return result;
}

ArmIkOptions arm_ik_options(const RobotDescription& robot, ArmIkOptions base) {
  if (robot.ik_position_tolerance_m) base.position_tolerance_m = *robot.ik_position_tolerance_m;
  if (robot.ik_max_restarts) base.max_restarts = *robot.ik_max_restarts;
  return base;
}

}  // namespace graspsim
