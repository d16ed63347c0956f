#pragma once
// Grasp types fall through for a robot, as the paper moves on to the next type when one yields nothing: when the
// planned grasps leave the robot short of feasible ones, every taxonomy type the planner found no grasp in (or
// never reached, having filled its K from earlier types) is planned alone, in taxonomy order, until enough are
// feasible. A per-type report says what the robot made of each type and why the next one was tried.
// Deterministic: the type at place i of PlanResult::types plans from seed + 0x9e3779b97f4a7c15 (i + 1).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "objects/grasp.hpp"
#include "objects/object_model.hpp"
#include "planner/planning.hpp"

namespace graspsim::pipeline {

struct RobotTypeReport {
  GraspType type = GraspType::pinch;
  int planned = 0;   // force-closure grasps of this type given to the grasp pose solver
  int feasible = 0;  // of them, feasible for the robot
  // Empty when the type gave feasible grasps; otherwise why the next type was tried: "skipped by the planner:
  // ...", "no force-closure grasp", "all N planned grasps infeasible for the robot (first: ...)", or "not needed:
  // enough feasible grasps from earlier types".
  std::string left;
};

// The types of `first` to plan alone when the robot needs more grasps: those with no accepted grasp in its
// reports (not skipped by the planner), and those it never reached, in order.
std::vector<GraspType> fall_through_types(const PlanResult& first);

// The planning loop on one type alone (options.types replaced), seeded for its place in first.types.
PlanResult plan_one_type(const ObjectModel& object, PlanOptions options, const PlanResult& first, GraspType type,
                         std::uint64_t seed);

// One report per type of first.types. planned_types: the types planned alone; tried / feasible: the type of every
// candidate given to the grasp pose solver and whether it was feasible; first_reason: per type, the first
// infeasibility reason.
std::vector<RobotTypeReport> robot_type_reports(const PlanResult& first, const std::vector<GraspType>& planned_types,
                                                const std::vector<std::pair<GraspType, std::string>>& tried);

// The reports as JSON: [{"type", "planned", "feasible", "left" (null when the type gave feasible grasps)}].
nlohmann::json robot_types_json(const std::vector<RobotTypeReport>& reports);

}  // namespace graspsim::pipeline
