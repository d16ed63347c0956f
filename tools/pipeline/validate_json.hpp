#pragma once
// The validate outputs, built from the typed run (a contract: keys, their order and number formatting are what
// README.md documents and scripts read):
//   results.jsonl  one JSON object per trial, in trial order, compact (dump()), one per line;
//   summary.json   the run's settings, confusion matrices, success bins, infeasible grasps and timing.
// Positions and normals are in the object frame O [m]; times in s. Everything but the wall-clock fields
// (wall_time_s, timing) is byte-identical for any --jobs.
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/validate.hpp"

namespace graspsim::pipeline {

// The results.jsonl record of trial i.
nlohmann::json trial_json(const ValidateRun& run, std::size_t i);

// Every record, one per line.
std::string results_jsonl(const ValidateRun& run);

// summary.json; wall_s is the run's wall-clock time up to now.
nlohmann::json summary_json(const ValidateRun& run, double wall_s);

}  // namespace graspsim::pipeline
