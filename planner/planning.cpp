#include "planner/planning.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "objects/error.hpp"
#include "planner/edge_reach.hpp"

namespace graspsim {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void count_reason(TypeReport& report, const std::string& reason) {
  for (auto& [text, count] : report.invalid_reasons)
    if (text == reason) {
      ++count;
      return;
    }
  report.invalid_reasons.emplace_back(reason, 1);
}

// Probe samples (PlanOptions::probe_rejected): turns tried in steps up to the largest, and the margin past the
// first that breaks force closure [rad].
constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kProbeTurnStep = 5.0 * kDegree;
constexpr double kProbeTurnMax = 150.0 * kDegree;
constexpr double kProbeMarginMin = 10.0 * kDegree;
constexpr double kProbeMarginMax = 25.0 * kDegree;
constexpr double kProbeWideMin = 30.0 * kDegree;

bool accepted(const Quality& q, double min_J) {
  return q.force_closure && (q.J_unbounded || (q.J && *q.J >= min_J));
}

}  // namespace

bool turn_finger_print(std::vector<FingerPrint>& prints, const Primitive& vp, HandPart part, double angle) {
  for (FingerPrint& f : prints) {
    if (f.part != part) continue;
    const Eigen::Vector3d axis = vp.axis(), origin = vp.origin();
    const Eigen::Vector3d along = (f.point - origin).dot(axis) * axis;
    const Eigen::Vector3d radial = f.point - origin - along;
    if (radial.norm() < 1e-9) return false;  // a cap print: turning it changes nothing
    const Eigen::AngleAxisd turn(angle, axis);
    const double out = 1.05 * characteristic_size(vp) / radial.norm();
    f.point = origin + along + out * (turn * radial);
    f.axis_direction = (turn * f.axis_direction).normalized();
    return true;
  }
  return false;
}

std::string_view to_string(RayTarget target) { return target == RayTarget::origin ? "origin" : "axis"; }

std::optional<RayTarget> ray_target_from_string(std::string_view name) {
  if (name == "origin") return RayTarget::origin;
  if (name == "axis") return RayTarget::axis;
  return std::nullopt;
}

std::string_view to_string(RejectReason reason) {
  return reason == RejectReason::not_force_closure ? "not_force_closure" : "below_threshold";
}

void validate(const PlanOptions& o) {
  if (o.trials < 1) throw InputError("", "trials must be at least 1, got " + std::to_string(o.trials));
  if (o.grasps < 1) throw InputError("", "grasps must be at least 1, got " + std::to_string(o.grasps));
  if (o.cone_edges < 3) throw InputError("", "cone edges must be at least 3, got " + std::to_string(o.cone_edges));
  if (o.friction && !(std::isfinite(*o.friction) && *o.friction >= 0))
    throw InputError("", "friction must be a finite number >= 0, got " + std::to_string(*o.friction));
  if (!(std::isfinite(o.min_J) && o.min_J >= 0))
    throw InputError("", "the J threshold must be a finite number >= 0, got " + std::to_string(o.min_J));
  if (!(std::isfinite(o.torsional_friction) && o.torsional_friction >= 0))
    throw InputError("", "torsional friction must be >= 0, got " + std::to_string(o.torsional_friction));
  if (o.max_rejected < 0) throw InputError("", "max_rejected must be >= 0");
  if (o.rejected_wanted < 0 || o.rejected_wanted > o.max_rejected)
    throw InputError("", "rejected_wanted must be between 0 and max_rejected, got " +
                             std::to_string(o.rejected_wanted));
  for (std::size_t i = 0; i < o.types.size(); ++i)
    for (std::size_t j = i + 1; j < o.types.size(); ++j)
      if (o.types[i] == o.types[j])
        throw InputError("", "grasp type '" + std::string(to_string(o.types[i])) + "' listed twice");
}

double characteristic_size(const Primitive& p) {
  switch (p.kind) {
    case PrimitiveKind::box: return p.half_extents.norm();
    case PrimitiveKind::sphere: return p.radius;
    case PrimitiveKind::cylinder:
    case PrimitiveKind::cone: return std::hypot(p.radius, p.height / 2);
  }
  return 1.0;
}

WrenchSettings planning_wrench_settings(const Primitive& virtual_primitive, int cone_edges) {
  WrenchSettings s;
  s.cone_edges = cone_edges;
  s.center = virtual_primitive.origin();
  s.torque_scale = characteristic_size(virtual_primitive);
  return s;
}

std::optional<std::vector<Contact>> shoot_finger_prints(const ObjectModel& object, const Primitive& virtual_primitive,
                                                        std::span<const FingerPrint> prints, RayTarget target,
                                                        const Contact& contact_template, std::string* why) {
  const double margin = 0.02 * characteristic_size(virtual_primitive) + 1e-6;
  const Eigen::Vector3d origin = virtual_primitive.origin();
  std::vector<Contact> contacts;
  contacts.reserve(prints.size());
  for (const FingerPrint& print : prints) {
    Eigen::Vector3d direction;
    double length;  // from the print to the ray's target
    if (target == RayTarget::origin) {
      direction = origin - print.point;
      length = direction.norm();
      if (length < 1e-12) {
        if (why) *why = std::string(to_string(print.part)) + ": finger-print at the origin";
        return std::nullopt;
      }
      direction /= length;
    } else {
      direction = print.axis_direction;
      // To the axis point at the print's depth; a cap print goes through the whole object along the axis.
      const Eigen::Vector3d axis = virtual_primitive.axis();
      const Eigen::Vector3d offset = print.point - origin;
      const Eigen::Vector3d radial = offset - offset.dot(axis) * axis;
      length = radial.norm() > 1e-9 && std::abs(direction.dot(axis)) < 0.5 ? radial.norm()
                                                                           : 2 * characteristic_size(virtual_primitive);
    }
    Ray ray{print.point - margin * direction, direction, length + margin};
    const std::optional<RayHit> hit = cast_ray(object, ray);
    if (!hit) {
      if (why) *why = std::string(to_string(print.part)) + ": ray missed the object";
      return std::nullopt;
    }
    if (hit->normal.dot(direction) >= 0.0) {
      if (why) *why = std::string(to_string(print.part)) + ": ray hit the inside of the surface";
      return std::nullopt;
    }
    Contact c = contact_template;
    c.position = hit->point;
    c.normal = -hit->normal;
    c.part = print.part;
    contacts.push_back(std::move(c));
  }
  return contacts;
}

PlanResult plan_grasps(const ObjectModel& object, const Taxonomy& taxonomy, const PlanOptions& options,
                       std::mt19937_64& rng) {
  validate(options);
  const Clock::time_point start = Clock::now();
  PlanResult result;
  result.virtual_primitive = object.virtual_primitive;
  const Primitive& vp = object.virtual_primitive.primitive;
  result.settings = planning_wrench_settings(vp, options.cone_edges);
  result.friction = options.friction ? *options.friction : surface_friction(object);
  result.types = options.types.empty() ? taxonomy.grasp_types(vp.kind) : options.types;

  Contact contact_template;
  contact_template.friction = result.friction;
  contact_template.model = options.contact_model;
  contact_template.torsional_friction = options.torsional_friction;
  const QualityOptions fast{.compute_epsilon = false};
  const QualityOptions full{.compute_epsilon = options.compute_epsilon};

  // Hands from the top reach only so far below the real top edge (planner/edge_reach.hpp).
  constexpr double kNoLimit = std::numeric_limits<double>::infinity();
  const auto from_top = [](GraspType type) { return type != GraspType::palm_supported_pinch; };
  const double reachable = std::any_of(result.types.begin(), result.types.end(), from_top)
                               ? deepest_reachable_depth(object, vp, options.hand, 2.0 * characteristic_size(vp))
                               : kNoLimit;
  const auto depth_limit = [&](GraspType type) { return from_top(type) ? reachable : kNoLimit; };
  const auto contacts_out_of_reach = [&](GraspType type, std::span<const Contact> contacts) {
    return from_top(type) ? beyond_edge_reach(object, vp, contacts, options.hand) : std::string();
  };

  int accepted_total = 0;
  const auto done = [&] {
    return accepted_total >= options.grasps && result.rejected_not_force_closure >= options.rejected_wanted;
  };
  for (GraspType type : result.types) {
    if (done()) break;  // later types are not needed (paper step 6)
    TypeReport& report = result.reports.emplace_back();
    report.type = type;
    const PreformedGrasp pattern = make_preformed_grasp(type, vp, options.hand, depth_limit(type));
    if (!pattern.fits()) {
      report.skipped = pattern.unfit_reason;
      continue;
    }
    std::vector<double> params;
    bool fresh = true;
    int effort = 0;
    for (int trial = 0; trial < options.trials && !done(); ++trial) {
      params = fresh ? sample_parameters(pattern, rng) : perturb_parameters(pattern, params, rng);
      fresh = false;
      ++effort;
      ++report.trials;
      ++result.samples;

      const FingerPrints prints = lay_finger_prints(pattern, params);
      std::string why;
      std::optional<std::vector<Contact>> contacts;
      if (prints.valid()) {
        contacts = shoot_finger_prints(object, vp, prints.prints, options.rays, contact_template, &why);
        if (contacts) why = contacts_out_of_reach(type, *contacts);
        if (!why.empty()) contacts.reset();
      } else {
        why = prints.invalid_reason;
      }
      if (!contacts) {
        ++report.invalid;
        ++result.invalid_samples;
        count_reason(report, why);
        continue;
      }

      GraspCandidate candidate;
      candidate.type = type;
      candidate.params.reserve(params.size());
      for (std::size_t i = 0; i < params.size(); ++i)
        candidate.params.push_back(GraspParameter{pattern.parameters[i].name, params[i]});
      candidate.contacts = std::move(*contacts);
      candidate.settings = result.settings;
      candidate.trials = effort;

      Quality quality = evaluate_quality(candidate.contacts, result.settings, fast);
      if (accepted(quality, options.min_J)) {
        fresh = true;
        effort = 0;
        if (accepted_total >= options.grasps) continue;  // only hunting rejected samples now
        if (options.compute_epsilon) quality = evaluate_quality(candidate.contacts, result.settings, full);
        result.grasps.push_back(PlannedGrasp{std::move(candidate), quality});
        ++report.accepted;
        ++accepted_total;
        if (!result.timing.first_grasp_s) result.timing.first_grasp_s = seconds_since(start);
      } else {
        ++report.rejected;
        ++result.rejected_total;
        if (static_cast<int>(result.rejected.size()) < options.max_rejected) {
          const RejectReason reason =
              quality.force_closure ? RejectReason::below_threshold : RejectReason::not_force_closure;
          result.rejected.push_back(RejectedSample{std::move(candidate), quality, reason});
          result.rejected_not_force_closure += reason == RejectReason::not_force_closure;
        }
      }
    }
  }
  if (options.probe_rejected && result.rejected_not_force_closure < options.rejected_wanted) {
    for (GraspType type : result.types) {
      const PreformedGrasp pattern = make_preformed_grasp(type, vp, options.hand, depth_limit(type));
      if (!pattern.fits()) continue;
      for (int trial = 0; trial < options.trials && result.rejected_not_force_closure < options.rejected_wanted &&
                          static_cast<int>(result.rejected.size()) < options.max_rejected;
           ++trial) {
        // The thumb, F1 and F2 in turn: a thumb turned from two fingers breaks a pinch, but F1 and F2 facing each
        // other (thumb-supported pinch) or three fingers 120 degrees apart need one of the others turned.
        const HandPart part = kHandFingers[trial % 3];
        const std::vector<double> params = sample_parameters(pattern, rng);
        const double sign = uniform01(rng) < 0.5 ? -1.0 : 1.0;
        const double margin = kProbeMarginMin + (kProbeMarginMax - kProbeMarginMin) * uniform01(rng);
        const double wide = uniform01(rng);
        ++result.samples;
        const FingerPrints prints = lay_finger_prints(pattern, params);
        if (!prints.valid()) continue;
        // The least turn that breaks force closure, then a margin past it: the fingers still nearly face their
        // contacts, as a hand can make them (a print turned far round the axis leaves its pad tilted away from
        // the surface), and the polyhedral cones' conservatism is not what decides the prediction.
        const auto turned = [&](double angle) -> std::optional<std::vector<Contact>> {
          std::vector<FingerPrint> moved = prints.prints;
          if (!turn_finger_print(moved, vp, part, angle)) return std::nullopt;
          return shoot_finger_prints(object, vp, moved, options.rays, contact_template, nullptr);
        };
        // Every other probe is turned by a uniform 30-150 degrees instead: where the least turn brings the finger
        // against another (three fingers round a ball), those reach past it.
        std::optional<double> breaking;
        if (trial % 2 == 0) {
          for (double angle = kProbeTurnStep; angle <= kProbeTurnMax && !breaking; angle += kProbeTurnStep) {
            const std::optional<std::vector<Contact>> c = turned(sign * angle);
            if (c && !evaluate_quality(*c, result.settings, fast).force_closure) breaking = angle;
          }
          if (!breaking) continue;
        }
        const double turn =
            sign * (breaking ? *breaking + margin : kProbeWideMin + (kProbeTurnMax - kProbeWideMin) * wide);
        std::optional<std::vector<Contact>> contacts = turned(turn);
        if (!contacts || !contacts_out_of_reach(type, *contacts).empty()) continue;
        const Quality quality = evaluate_quality(*contacts, result.settings, fast);
        if (quality.force_closure) continue;
        ++result.probes;
        GraspCandidate candidate;
        candidate.type = type;
        for (std::size_t i = 0; i < params.size(); ++i)
          candidate.params.push_back(GraspParameter{pattern.parameters[i].name, params[i]});
        candidate.params.push_back(GraspParameter{std::string(to_string(part)) + "_displacement", turn});
        candidate.contacts = std::move(*contacts);
        candidate.settings = result.settings;
        candidate.trials = 1;
        result.rejected.push_back(RejectedSample{std::move(candidate), quality, RejectReason::not_force_closure});
        ++result.rejected_not_force_closure;
      }
    }
  }
  std::stable_sort(result.grasps.begin(), result.grasps.end(),
                   [](const PlannedGrasp& a, const PlannedGrasp& b) { return better_quality(a.quality, b.quality); });
  result.timing.total_s = seconds_since(start);
  return result;
}

}  // namespace graspsim
