#include "sim/grip.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace graspsim {
namespace {

// 6 x m: column i is contact i's unit wrench (force; torque about the centroid over the RMS lever arm).
Eigen::MatrixXd unit_wrenches(const std::vector<GripContact>& contacts) {
  const int m = static_cast<int>(contacts.size());
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const GripContact& c : contacts) centroid += c.point;
  centroid /= std::max(m, 1);
  double lever2 = 0.0;
  for (const GripContact& c : contacts) lever2 += (c.point - centroid).squaredNorm();
  const double lever = std::sqrt(lever2 / std::max(m, 1));
  Eigen::MatrixXd A(6, m);
  for (int i = 0; i < m; ++i) {
    const Eigen::Vector3d n = contacts[i].normal.normalized();
    A.col(i).head<3>() = n;
    A.col(i).tail<3>() = lever > 1e-9 ? Eigen::Vector3d((contacts[i].point - centroid).cross(n) / lever) : Eigen::Vector3d::Zero();
  }
  return A;
}

}  // namespace

std::vector<double> balanced_squeeze(const std::vector<GripContact>& contacts, double min_share) {
  const int m = static_cast<int>(contacts.size());
  std::vector<double> lambda(m, 0.0);
  int active = 0;
  for (const GripContact& c : contacts) active += c.passive ? 0 : 1;
  if (active == 0 || m > 12) return lambda;
  // min |A l|^2  s.t.  sum over active contacts of l = active,  l_i >= lower_i. A handful of variables: try every
  // set of variables held at their bounds, solve the rest by the KKT system, keep the feasible best (the first of
  // equals, so the answer is deterministic).
  const Eigen::MatrixXd A = unit_wrenches(contacts);
  Eigen::VectorXd e(m), lower(m);
  for (int i = 0; i < m; ++i) {
    e[i] = contacts[i].passive ? 0.0 : 1.0;
    lower[i] = contacts[i].passive ? 0.0 : min_share;
  }
  Eigen::VectorXd best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (unsigned bound = 0; bound < (1u << m); ++bound) {
    std::vector<int> free;
    Eigen::VectorXd l = Eigen::VectorXd::Zero(m);
    for (int i = 0; i < m; ++i) {
      if (bound & (1u << i)) l[i] = lower[i];
      else free.push_back(i);
    }
    const double rest = active - e.dot(l);
    const int f = static_cast<int>(free.size());
    double e_free = 0.0;
    for (int i : free) e_free += e[i];
    if (e_free == 0.0) {
      if (std::abs(rest) > 1e-12) continue;
    } else {
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(f + 1, f + 1);
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(f + 1);
      const Eigen::VectorXd fixed_wrench = A * l;
      for (int a = 0; a < f; ++a) {
        for (int b = 0; b < f; ++b) K(a, b) = 2.0 * A.col(free[a]).dot(A.col(free[b]));
        K(a, a) += 1e-12;
        K(a, f) = K(f, a) = e[free[a]];
        rhs[a] = -2.0 * A.col(free[a]).dot(fixed_wrench);
      }
      rhs[f] = rest;
      const Eigen::VectorXd x = K.completeOrthogonalDecomposition().solve(rhs);
      bool feasible = true;
      for (int a = 0; a < f; ++a) {
        if (!(x[a] >= lower[free[a]] - 1e-12)) feasible = false;
        l[free[a]] = std::max(x[a], lower[free[a]]);
      }
      if (!feasible) continue;
    }
    const double cost = (A * l).squaredNorm();
    if (cost < best_cost - 1e-15) {
      best_cost = cost;
      best = l;
    }
  }
  if (best.size() == 0) best = e;
  const double mean = e.dot(best) / active;
  for (int i = 0; i < m; ++i) lambda[i] = best[i] / mean;
  return lambda;
}

double squeeze_imbalance(const std::vector<GripContact>& contacts, const std::vector<double>& lambda) {
  const Eigen::MatrixXd A = unit_wrenches(contacts);
  const Eigen::VectorXd l = Eigen::Map<const Eigen::VectorXd>(lambda.data(), static_cast<long>(lambda.size()));
  const double total = l.cwiseAbs().sum();
  return total > 0.0 ? (A * l).norm() / total : 0.0;
}

std::vector<double> balanced_grip_targets(const std::vector<double>& target_n, const std::vector<double>& measured_n,
                                          double slack) {
  double weakest = 1.0;
  for (std::size_t f = 0; f < target_n.size() && f < measured_n.size(); ++f)
    if (target_n[f] > 0.0 && measured_n[f] > 0.0) weakest = std::min(weakest, measured_n[f] / target_n[f]);
  const double share = std::min(1.0, weakest + slack);
  std::vector<double> out(target_n.size());
  for (std::size_t f = 0; f < target_n.size(); ++f) out[f] = target_n[f] * share;
  return out;
}

}  // namespace graspsim
