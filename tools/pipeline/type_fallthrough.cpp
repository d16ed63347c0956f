#include "pipeline/type_fallthrough.hpp"

#include <algorithm>
#include <random>

#include "planner/taxonomy.hpp"

namespace graspsim::pipeline {
namespace {

const TypeReport* report_of(const PlanResult& plan, GraspType type) {
  for (const TypeReport& r : plan.reports)
    if (r.type == type) return &r;
  return nullptr;
}

}  // namespace

std::vector<GraspType> fall_through_types(const PlanResult& first) {
  std::vector<GraspType> out;
  for (GraspType t : first.types) {
    const TypeReport* r = report_of(first, t);
    if (!r || (r->accepted == 0 && r->skipped.empty())) out.push_back(t);
  }
  return out;
}

PlanResult plan_one_type(const ObjectModel& object, PlanOptions options, const PlanResult& first, GraspType type,
                         std::uint64_t seed) {
  const auto place = static_cast<std::uint64_t>(std::find(first.types.begin(), first.types.end(), type) - first.types.begin());
  options.types = {type};
  std::mt19937_64 rng(seed + 0x9e3779b97f4a7c15ULL * (place + 1));
  return plan_grasps(object, default_taxonomy(), options, rng);
}

std::vector<RobotTypeReport> robot_type_reports(const PlanResult& first, const std::vector<GraspType>& planned_types,
                                                const std::vector<std::pair<GraspType, std::string>>& tried) {
  std::vector<RobotTypeReport> out;
  for (GraspType t : first.types) {
    RobotTypeReport r;
    r.type = t;
    std::string first_reason;
    for (const auto& [type, reason] : tried) {
      if (type != t) continue;
      ++r.planned;
      if (reason.empty()) ++r.feasible;
      else if (first_reason.empty()) first_reason = reason;
    }
    const TypeReport* planner = report_of(first, t);
    const bool planned_alone = std::find(planned_types.begin(), planned_types.end(), t) != planned_types.end();
    if (r.feasible > 0) {
      r.left = "";
    } else if (planner && !planner->skipped.empty()) {
      r.left = "skipped by the planner: " + planner->skipped;
    } else if (r.planned > 0) {
      r.left = "all " + std::to_string(r.planned) + " planned grasps infeasible for the robot (first: " + first_reason + ")";
    } else if ((planner && planner->accepted == 0) || planned_alone) {
      r.left = "no force-closure grasp";
    } else {
      r.left = "not needed: enough feasible grasps from earlier types";
    }
    out.push_back(std::move(r));
  }
  return out;
}

nlohmann::json robot_types_json(const std::vector<RobotTypeReport>& reports) {
  nlohmann::json a = nlohmann::json::array();
  for (const RobotTypeReport& r : reports)
    a.push_back({{"type", std::string(to_string(r.type))}, {"planned", r.planned}, {"feasible", r.feasible},
                 {"left", r.left.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.left)}});
  return a;
}

}  // namespace graspsim::pipeline
