#include "planner/force_limited.hpp"

#include <glpk.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "planner/quality.hpp"
#include "planner/ray_shooting.hpp"

namespace graspsim {
namespace {

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// GLPK keeps one environment per thread (GLPK 5, thread-local storage). Terminal output is a setting of that
// environment, so it is turned off once per thread; the environment is freed when the thread ends, so worker
// threads do not leak it.
struct GlpkThreadEnvironment {
  GlpkThreadEnvironment() { glp_term_out(GLP_OFF); }
  ~GlpkThreadEnvironment() { glp_free_env(); }
};

void prepare_glpk() { thread_local GlpkThreadEnvironment environment; }

// One LP, built row by row with 1-based triplets as GLPK wants them; deleted on every path out.
class Lp {
 public:
  Lp(int rows, int cols, int direction) : lp_(glp_create_prob()) {
    prepare_glpk();
    glp_set_obj_dir(lp_, direction);
    glp_add_rows(lp_, rows);
    glp_add_cols(lp_, cols);
    ia_.push_back(0);
    ja_.push_back(0);
    ar_.push_back(0.0);
  }
  ~Lp() { glp_delete_prob(lp_); }
  Lp(const Lp&) = delete;
  Lp& operator=(const Lp&) = delete;

  // Rows and columns are 0-based here. Callers normalise the problem to order-1 entries; what is left below
  // 1e-15 is round-off (cos(pi/2) mu in a cone edge), and a structural zero there keeps GLPK's pivots clean.
  void entry(int row, int col, double value) {
    if (std::abs(value) < 1e-15) return;
    ia_.push_back(row + 1);
    ja_.push_back(col + 1);
    ar_.push_back(value);
  }
  void row_bounds(int row, int type, double lo, double hi) { glp_set_row_bnds(lp_, row + 1, type, lo, hi); }
  void col_bounds(int col, int type, double lo, double hi) { glp_set_col_bnds(lp_, col + 1, type, lo, hi); }
  void objective(int col, double c) { glp_set_obj_coef(lp_, col + 1, c); }

  // Solves; false if GLPK could not (a singular basis it could not repair, an iteration limit). exact: GLPK's
  // rational-arithmetic simplex from the current basis, for when the floating-point answer fails its check.
  bool solve(bool exact = false) {
    if (!loaded_) {
      // No glp_scale_prob: the callers scale rows and columns themselves (GLPK's automatic scaling blew round-off
      // entries up and returned s = 0 as "optimal" for a 6-edge cone).
      glp_load_matrix(lp_, static_cast<int>(ia_.size()) - 1, ia_.data(), ja_.data(), ar_.data());
      loaded_ = true;
    }
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.presolve = GLP_OFF;  // keeps the basis for a re-solve; these LPs are tiny anyway
    const int ret = exact ? glp_exact(lp_, &parm) : glp_simplex(lp_, &parm);
    if (ret != 0) {
      glp_std_basis(lp_);
      return false;
    }
    return true;
  }
  int status() const { return glp_get_status(lp_); }
  double value(int col) const { return glp_get_col_prim(lp_, col + 1); }
  double objective_value() const { return glp_get_obj_val(lp_); }
  double row_dual(int row) const { return glp_get_row_dual(lp_, row + 1); }

 private:
  glp_prob* lp_;
  std::vector<int> ia_, ja_;
  std::vector<double> ar_;
  bool loaded_ = false;
};

void check_inputs(std::span<const Contact> contacts, std::span<const double> limits, int cone_edges) {
  if (contacts.empty()) throw std::invalid_argument("force-limited quality: no contacts");
  if (limits.size() != contacts.size())
    throw std::invalid_argument("force-limited quality: " + std::to_string(limits.size()) + " force limits for " +
                                std::to_string(contacts.size()) + " contacts");
  for (double f : limits)
    if (!std::isfinite(f) || f < 0.0)
      throw std::invalid_argument("force-limited quality: a normal force limit must be finite and >= 0");
  if (cone_edges < 3) throw std::invalid_argument("force-limited quality: cone_edges must be at least 3");
}

void check_wrench(const Wrench& w) {
  if (!w.allFinite()) throw std::invalid_argument("force-limited quality: a test wrench is not finite");
}

// The force-limited problem in order-1 units: torque rows divided by the largest lever arm L, edge weights by
// the largest limit, so the LP sees neither newtons against newton-metres nor a 100 N limit against 1 N.
struct ScaledProblem {
  Eigen::Matrix<double, 6, Eigen::Dynamic> W;  // D W, D = diag(1, 1, 1, 1/L, 1/L, 1/L)
  std::vector<double> limits;                  // f_i / f_ref
  double lever = 1.0, force = 1.0;             // L, f_ref
  Wrench scale_rows(const Wrench& w) const {
    Wrench out = w;
    out.tail<3>() /= lever;
    return out;
  }
};

ScaledProblem scaled_problem(const ContactWrenches& cw, std::span<const Contact> contacts,
                             std::span<const double> limits, const Eigen::Vector3d& center) {
  ScaledProblem sp;
  double lever = 0.0;
  for (const Contact& c : contacts) lever = std::max(lever, (c.position - center).norm());
  sp.lever = lever > 0.0 ? lever : 1.0;
  const double f = *std::max_element(limits.begin(), limits.end());
  sp.force = f > 0.0 ? f : 1.0;
  sp.W = cw.wrenches;
  sp.W.bottomRows<3>() /= sp.lever;
  for (double l : limits) sp.limits.push_back(l / sp.force);
  return sp;
}

// The balance rows 0..5 (sum alpha_c W_c + extra = rhs) and the limit rows 6.. (sum over a contact <= limit).
void add_balance_and_limits(Lp& lp, const ScaledProblem& sp, const std::vector<int>& contact) {
  const int n = static_cast<int>(sp.W.cols());
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < 6; ++r) lp.entry(r, c, sp.W(r, c));
    lp.entry(6 + contact[static_cast<std::size_t>(c)], c, 1.0);
    lp.col_bounds(c, GLP_LO, 0.0, 0.0);
  }
  for (std::size_t i = 0; i < sp.limits.size(); ++i)
    lp.row_bounds(6 + static_cast<int>(i), GLP_UP, 0.0, sp.limits[i]);
}

// Relative acceptance of a floating-point solution (in the scaled problem, where everything is order 1).
constexpr double kCheckTolerance = 1e-9;

bool forces_ok(const ScaledProblem& sp, const std::vector<int>& contact, const Eigen::VectorXd& alpha,
               const Wrench& rest) {
  if ((alpha.array() < -kCheckTolerance).any()) return false;
  if ((sp.W * alpha + rest).cwiseAbs().maxCoeff() > kCheckTolerance) return false;
  std::vector<double> normal(sp.limits.size(), 0.0);
  for (Eigen::Index c = 0; c < alpha.size(); ++c) normal[static_cast<std::size_t>(contact[static_cast<std::size_t>(c)])] += alpha[c];
  for (std::size_t i = 0; i < sp.limits.size(); ++i)
    if (normal[i] > sp.limits[i] + kCheckTolerance) return false;
  return true;
}

// An upper bound on s from the balance rows' duals y (any y with y . w = 1 gives one): for a balanced
// solution s = -y^T W alpha <= sum_i f_i max(0, max_{c in i} -W_c^T y). nullopt when y . w vanishes.
std::optional<double> dual_bound(const ScaledProblem& sp, const std::vector<int>& contact, const Wrench& w,
                                 Wrench y) {
  const double yw = y.dot(w);
  if (!(std::abs(yw) > 1e-12 * y.norm() * w.norm())) return std::nullopt;
  y /= yw;
  std::vector<double> z(sp.limits.size(), 0.0);
  const Eigen::VectorXd lifts = -(sp.W.transpose() * y);
  for (Eigen::Index c = 0; c < lifts.size(); ++c) {
    double& zi = z[static_cast<std::size_t>(contact[static_cast<std::size_t>(c)])];
    zi = std::max(zi, lifts[c]);
  }
  double bound = 0.0;
  for (std::size_t i = 0; i < z.size(); ++i) bound += sp.limits[i] * z[i];
  return bound;
}

double solve_scale(const ContactWrenches& cw, const ScaledProblem& sp, const Wrench& w_physical) {
  check_wrench(w_physical);
  if ((w_physical.array() == 0.0).all()) return std::numeric_limits<double>::infinity();
  Wrench w = sp.scale_rows(w_physical);
  const double w_norm = w.norm();
  w /= w_norm;
  const int n = static_cast<int>(sp.W.cols());
  const int k = static_cast<int>(sp.limits.size());
  Lp lp(6 + k, n + 1, GLP_MAX);
  add_balance_and_limits(lp, sp, cw.contact);
  for (int r = 0; r < 6; ++r) {
    lp.entry(r, n, w[r]);
    lp.row_bounds(r, GLP_FX, 0.0, 0.0);
  }
  lp.col_bounds(n, GLP_LO, 0.0, 0.0);
  lp.objective(n, 1.0);
  // alpha = 0, s = 0 is feasible and s is bounded for w != 0, so anything but an optimum is a solver failure.
  // The answer is accepted when the forces balance within the limits (primal) and the duals bound s from above
  // to the same value (optimal): GLPK has been seen to stop at a wrong "optimum" on degenerate cones.
  for (bool exact : {false, true}) {
    if (!lp.solve(exact) || lp.status() != GLP_OPT) continue;
    Eigen::VectorXd alpha(n);
    for (int c = 0; c < n; ++c) alpha[c] = lp.value(c);
    const double s = std::max(0.0, lp.value(n));
    if (!forces_ok(sp, cw.contact, alpha, s * w)) continue;
    Wrench y;
    for (int r = 0; r < 6; ++r) y[r] = lp.row_dual(r);
    const std::optional<double> bound = dual_bound(sp, cw.contact, w, y);
    const bool optimal = bound && *bound <= s + kCheckTolerance * std::max(1.0, s);
    // All-zero limits admit no force at all: s = 0 whatever the duals say.
    const bool no_force = *std::max_element(sp.limits.begin(), sp.limits.end()) == 0.0;
    if (optimal || no_force || exact) return s * sp.force / w_norm;
  }
  throw std::runtime_error("force-limited quality: GLPK found no checked optimum for the resisted scale");
}

// Per-contact sums of the edge weights (normal forces) and the forces and soft-finger torsion they make.
BalancingForces forces_from_edges(const ContactWrenches& cw, std::span<const Contact> contacts,
                                  const Eigen::VectorXd& edge_weights, const Eigen::Vector3d& center) {
  const std::size_t k = contacts.size();
  BalancingForces out;
  out.edge_weights = edge_weights;
  out.forces.assign(k, Eigen::Vector3d::Zero());
  out.normal_forces.assign(k, 0.0);
  out.torsion.assign(k, 0.0);
  for (Eigen::Index c = 0; c < edge_weights.size(); ++c) {
    const std::size_t i = static_cast<std::size_t>(cw.contact[static_cast<std::size_t>(c)]);
    const double a = edge_weights[c];
    const Eigen::Vector3d f = cw.wrenches.col(c).head<3>();
    out.forces[i] += a * f;
    out.normal_forces[i] += a;
    const Eigen::Vector3d p = contacts[i].position - center;
    out.torsion[i] += a * contacts[i].normal.dot(cw.wrenches.col(c).tail<3>() - p.cross(f));
  }
  out.max_normal_force = *std::max_element(out.normal_forces.begin(), out.normal_forces.end());
  return out;
}

}  // namespace

ContactWrenches physical_wrenches(std::span<const Contact> contacts, int cone_edges, const Eigen::Vector3d& center) {
  ContactWrenches out;
  out.wrenches = primitive_wrenches(contacts, WrenchSettings{cone_edges, center, 1.0});
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const int columns = contacts[i].model == ContactModel::frictionless ? 1
                        : contacts[i].model == ContactModel::soft    ? 2 * cone_edges
                                                                     : cone_edges;
    out.contact.insert(out.contact.end(), static_cast<std::size_t>(columns), static_cast<int>(i));
  }
  if (out.contact.size() != static_cast<std::size_t>(out.wrenches.cols()))
    throw std::logic_error("physical_wrenches: column count differs from primitive_wrenches");
  return out;
}

double resisted_scale(std::span<const Contact> contacts, std::span<const double> max_normal_force, const Wrench& w,
                      int cone_edges, const Eigen::Vector3d& center) {
  check_inputs(contacts, max_normal_force, cone_edges);
  const ContactWrenches cw = physical_wrenches(contacts, cone_edges, center);
  return solve_scale(cw, scaled_problem(cw, contacts, max_normal_force, center), w);
}

std::vector<double> resisted_scales(std::span<const Contact> contacts, std::span<const double> max_normal_force,
                                    std::span<const Wrench> test_wrenches, int cone_edges,
                                    const Eigen::Vector3d& center) {
  check_inputs(contacts, max_normal_force, cone_edges);
  const ContactWrenches cw = physical_wrenches(contacts, cone_edges, center);
  const ScaledProblem sp = scaled_problem(cw, contacts, max_normal_force, center);
  std::vector<double> out;
  out.reserve(test_wrenches.size());
  for (const Wrench& w : test_wrenches) out.push_back(solve_scale(cw, sp, w));
  return out;
}

double min_resisted_scale(std::span<const double> scales) {
  double m = std::numeric_limits<double>::infinity();
  for (double s : scales) m = std::min(m, s);
  return m;
}

std::optional<BalancingForces> balancing_forces(std::span<const Contact> contacts,
                                                std::span<const double> max_normal_force, const Wrench& w,
                                                double s_required, int cone_edges, const Eigen::Vector3d& center) {
  check_inputs(contacts, max_normal_force, cone_edges);
  check_wrench(w);
  if (!std::isfinite(s_required) || s_required < 0.0)
    throw std::invalid_argument("force-limited quality: s_required must be finite and >= 0");
  const ContactWrenches cw = physical_wrenches(contacts, cone_edges, center);
  const ScaledProblem sp = scaled_problem(cw, contacts, max_normal_force, center);
  const int n = static_cast<int>(cw.wrenches.cols());
  const int k = static_cast<int>(contacts.size());
  const Wrench load = sp.scale_rows(s_required * w) / sp.force;
  // Columns alpha (n) and t; rows: balance (6), limits (k), t-bounds (k).
  Lp lp(6 + 2 * k, n + 1, GLP_MIN);
  add_balance_and_limits(lp, sp, cw.contact);
  for (int r = 0; r < 6; ++r) lp.row_bounds(r, GLP_FX, -load[r], -load[r]);
  for (int c = 0; c < n; ++c) lp.entry(6 + k + cw.contact[static_cast<std::size_t>(c)], c, 1.0);
  for (int i = 0; i < k; ++i) {
    lp.entry(6 + k + i, n, -1.0);
    lp.row_bounds(6 + k + i, GLP_UP, 0.0, 0.0);
  }
  lp.col_bounds(n, GLP_LO, 0.0, 0.0);
  lp.objective(n, 1.0);
  bool infeasible = false;
  for (bool exact : {false, true}) {
    if (!lp.solve(exact)) continue;
    const int status = lp.status();
    if (status == GLP_NOFEAS) {
      infeasible = true;
      if (!exact) continue;  // confirm in exact arithmetic: a borderline s_required deserves it
      break;
    }
    if (status != GLP_OPT) continue;
    infeasible = false;
    BalancingForces out;
    out.edge_weights.resize(n);
    for (int c = 0; c < n; ++c) out.edge_weights[c] = std::max(0.0, lp.value(c));
    if (!forces_ok(sp, cw.contact, out.edge_weights, load)) continue;
    return forces_from_edges(cw, contacts, out.edge_weights * sp.force, center);
  }
  if (infeasible) return std::nullopt;
  throw std::runtime_error("force-limited quality: GLPK found no checked solution for the balancing forces");
}

namespace {

// A squeeze's wrenches and scaled problem, its inputs checked (`who` names the caller in the error).
std::pair<ContactWrenches, ScaledProblem> squeeze_problem(std::span<const Contact> contacts,
                                                          std::span<const double> min_normal_force, int cone_edges,
                                                          const Eigen::Vector3d& center, const char* who) {
  check_inputs(contacts, min_normal_force, cone_edges);
  const double reference = *std::max_element(min_normal_force.begin(), min_normal_force.end());
  if (!(reference > 0.0)) throw std::invalid_argument(std::string(who) + ": every minimum normal force is 0");
  ContactWrenches cw = physical_wrenches(contacts, cone_edges, center);
  ScaledProblem sp = scaled_problem(cw, contacts, min_normal_force, center);
  return {std::move(cw), std::move(sp)};
}

}  // namespace

std::optional<BalancingForces> internal_squeeze(std::span<const Contact> contacts,
                                                std::span<const double> min_normal_force, int cone_edges,
                                                const Eigen::Vector3d& center) {
  const auto [cw, sp] = squeeze_problem(contacts, min_normal_force, cone_edges, center, "internal_squeeze");
  const int n = static_cast<int>(cw.wrenches.cols());
  const int k = static_cast<int>(contacts.size());
  Lp lp(6 + k, n, GLP_MIN);
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < 6; ++r) lp.entry(r, c, sp.W(r, c));
    lp.entry(6 + cw.contact[static_cast<std::size_t>(c)], c, 1.0);
    lp.col_bounds(c, GLP_LO, 0.0, 0.0);
    lp.objective(c, 1.0);
  }
  for (int r = 0; r < 6; ++r) lp.row_bounds(r, GLP_FX, 0.0, 0.0);
  for (int i = 0; i < k; ++i) lp.row_bounds(6 + i, GLP_LO, sp.limits[static_cast<std::size_t>(i)], 0.0);
  for (bool exact : {false, true}) {
    if (!lp.solve(exact)) continue;
    if (lp.status() == GLP_NOFEAS) {
      if (exact) return std::nullopt;
      continue;  // confirm in exact arithmetic
    }
    if (lp.status() != GLP_OPT) continue;
    Eigen::VectorXd alpha(n);
    for (int c = 0; c < n; ++c) alpha[c] = std::max(0.0, lp.value(c));
    if ((sp.W * alpha).cwiseAbs().maxCoeff() > kCheckTolerance * std::max(1.0, alpha.sum())) continue;
    return forces_from_edges(cw, contacts, alpha * sp.force, center);
  }
  throw std::runtime_error("force-limited quality: GLPK found no checked solution for the internal squeeze");
}

BalancingForces least_push_squeeze(std::span<const Contact> contacts, std::span<const double> min_normal_force,
                                   int cone_edges, const Eigen::Vector3d& center) {
  const auto [cw, sp] = squeeze_problem(contacts, min_normal_force, cone_edges, center, "least_push_squeeze");
  const int n = static_cast<int>(cw.wrenches.cols());
  const int k = static_cast<int>(contacts.size());
  // Columns: the edge weights, then the net wrench's positive and negative parts (12 slacks). The total normal
  // force is weighted far below the net, so that it only breaks ties.
  constexpr double kForceWeight = 1e-6;
  Lp lp(6 + k, n + 12, GLP_MIN);
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < 6; ++r) lp.entry(r, c, sp.W(r, c));
    lp.entry(6 + cw.contact[static_cast<std::size_t>(c)], c, 1.0);
    lp.col_bounds(c, GLP_LO, 0.0, 0.0);
    lp.objective(c, kForceWeight);
  }
  for (int r = 0; r < 6; ++r) {
    lp.entry(r, n + r, -1.0);
    lp.entry(r, n + 6 + r, 1.0);
    for (int side : {0, 6}) {
      lp.col_bounds(n + side + r, GLP_LO, 0.0, 0.0);
      lp.objective(n + side + r, 1.0);
    }
    lp.row_bounds(r, GLP_FX, 0.0, 0.0);
  }
  for (int i = 0; i < k; ++i) lp.row_bounds(6 + i, GLP_LO, sp.limits[static_cast<std::size_t>(i)], 0.0);
  for (bool exact : {false, true}) {
    if (!lp.solve(exact) || lp.status() != GLP_OPT) continue;
    Eigen::VectorXd alpha(n);
    for (int c = 0; c < n; ++c) alpha[c] = std::max(0.0, lp.value(c));
    return forces_from_edges(cw, contacts, alpha * sp.force, center);
  }
  throw std::runtime_error("force-limited quality: GLPK found no solution for the least-push squeeze");
}

std::optional<Wrench> weak_direction(const Eigen::Ref<const Matrix6X>& W, double rank_tolerance) {
  if (W.cols() == 0) return Wrench::UnitX();
  if (wrench_rank(W, rank_tolerance) < 6) {
    const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(W * W.transpose(), Eigen::ComputeFullU);
    Wrench u = svd.matrixU().col(5).normalized();
    Eigen::Index largest = 0;
    u.cwiseAbs().maxCoeff(&largest);
    if (u[largest] < 0.0) u = -u;
    return u;
  }
  const int n = static_cast<int>(W.cols());
  const Wrench P = W.rowwise().mean();
  const double size = W.colwise().norm().maxCoeff();
  Lp lp(n, 6, GLP_MIN);
  for (int i = 0; i < n; ++i) {
    for (int r = 0; r < 6; ++r) lp.entry(i, r, W(r, i) / size);
    lp.row_bounds(i, GLP_UP, 0.0, 0.0);
  }
  for (int r = 0; r < 6; ++r) {
    lp.col_bounds(r, GLP_DB, -1.0, 1.0);
    lp.objective(r, P[r] / size);
  }
  // h = 0 is feasible and the box bounds everything: an optimum always exists.
  for (bool exact : {false, true}) {
    if (!lp.solve(exact) || lp.status() != GLP_OPT) continue;
    Wrench h;
    for (int r = 0; r < 6; ++r) h[r] = lp.value(r);
    if (!(h.norm() > 1e-9) || lp.objective_value() > -1e-12) break;  // no separating h: see the ray below
    if ((W.transpose() * h).maxCoeff() > kCheckTolerance * size * h.norm()) continue;
    return Wrench(-h.normalized());
  }
  // The origin is inside the hull or within a tolerance of its boundary. Force closure by quality.hpp's test
  // has no weak direction; otherwise the exit facet of the ray from P through O is the nearest to separating.
  const Quality q = evaluate_wrenches(W, QualityOptions{.compute_epsilon = false, .rank_tolerance = rank_tolerance});
  if (q.force_closure) return std::nullopt;
  const double po = P.norm();
  if (!(po > 0.0)) return std::nullopt;
  const std::optional<RayShot> shot = ray_exit_distance(W, P, Wrench(-P / po));
  if (!shot) return std::nullopt;
  return Wrench(-shot->facet_normal.normalized());
}

}  // namespace graspsim
