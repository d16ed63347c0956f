#pragma once
// Fixed contact sets (a scenario's `contact_sets`, paper Table 1): the quality of contacts given by hand rather
// than planned, computed by the planner's own functions (planning_wrench_settings of the object's virtual
// primitive, evaluate_quality), and the scenario's checks of them. Pure; no physics.
// Frames: contacts in the object frame O, normals into the object. Units: m.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "objects/object_model.hpp"
#include "pipeline/scenario.hpp"
#include "planner/quality.hpp"

namespace graspsim::pipeline {

struct ContactSetQuality {
  std::string name;
  Quality quality;
};

// Each set's quality with every contact's friction = `friction`, the wrench centre and torque scale the planner
// uses for the object's virtual primitive, 8 cone edges, epsilon included.
std::vector<ContactSetQuality> evaluate_contact_sets(const ObjectModel& object, const std::vector<ContactSet>& sets,
                                                     double friction);

struct ContactSetCheck {
  std::string what;
  bool passed = false;
  std::string detail;
};

// The expectations on contact sets (`expect.force_closure`, `expect.j_order`; an unbounded J is above any bounded).
std::vector<ContactSetCheck> check_contact_sets(const Expectations& expect, const std::vector<ContactSetQuality>& sets);

// [{"name", "force_closure", "J", "J_unbounded", "epsilon", "PQ_over_PO"}] for summary.json.
nlohmann::json contact_sets_json(const std::vector<ContactSetQuality>& sets);

}  // namespace graspsim::pipeline
