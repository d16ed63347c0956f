// graspsim quality FILE [--out FILE] [--jobs N]
// Force closure and quality of grasps given as contacts or as primitive wrenches (a contract, see README):
//   case   = {"contacts":[{"position":[x,y,z], "normal":[x,y,z], "friction":0.5, "model":"point",
//              "torsional_friction":t}], "cone_edges":8, "center":[x,y,z], "torque_scale":1.0}
//          | {"wrenches":[[fx,fy,fz,tx,ty,tz], ...]}
//   result = {"force_closure", "rank", "wrench_count", "PO", "PQ" (when the hull exists), "J" and "epsilon"
//             (force closure only; "J": null with "J_unbounded": true when P == O)}
//   A contacts case may add "max_normal_force" (case-wide or per contact, N) and "test_wrenches" ([f, t] in N
//   and N m about center): the result adds "resisted_scale", "min_resisted_scale", "resisted_unbounded" and,
//   when not force closure, "weak_direction" (planner/force_limited.hpp).
// FILE ("-" = stdin) holds one case (one result is printed) or an array of cases (an array, same order).
// Unknown keys are ignored. Cases are read and evaluated in pipeline/quality_cases.hpp, in parallel; the output
// does not depend on --jobs.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "pipeline/quality_cases.hpp"

namespace graspsim::cli {
namespace {

using nlohmann::json;

// The force-limited keys, only for cases that asked for them: "resisted_scale" (one per test wrench; null for a
// zero wrench, unbounded, with "resisted_unbounded": true), "min_resisted_scale" (null when every entry is), and
// "weak_direction" for a non-force-closure case.
void add_force_limited(json& r, const pipeline::ForceLimitedCase& c, const pipeline::ForceLimitedResult& f) {
  if (!c.test_wrenches.empty()) {
    json scales = json::array();
    bool unbounded = false;
    for (double s : f.resisted_scale) {
      if (std::isinf(s)) {
        scales.push_back(nullptr);
        unbounded = true;
      } else {
        scales.push_back(s);
      }
    }
    r["resisted_scale"] = scales;
    const double m = min_resisted_scale(f.resisted_scale);
    r["min_resisted_scale"] = std::isinf(m) ? json(nullptr) : json(m);
    if (unbounded) r["resisted_unbounded"] = true;
  }
  if (f.weak_direction) {
    const Wrench& u = *f.weak_direction;
    r["weak_direction"] = {u[0], u[1], u[2], u[3], u[4], u[5]};
  }
}

json result_json(const Quality& q) {
  json r = {{"force_closure", q.force_closure}, {"rank", q.rank}, {"wrench_count", q.wrench_count}, {"PO", q.PO}};
  if (q.PQ) r["PQ"] = *q.PQ;
  if (q.force_closure) {
    if (q.J_unbounded) {
      r["J"] = nullptr;
      r["J_unbounded"] = true;
    } else {
      r["J"] = *q.J;
    }
    if (q.epsilon) r["epsilon"] = *q.epsilon;
  }
  return r;
}

int run_quality(const std::string& path, const std::string& out_path, int jobs) {
  pipeline::check_output_file(out_path, "--out");
  const pipeline::QualityCases cases = pipeline::read_quality_cases(read_text(path), path);
  const std::vector<Quality> results = pipeline::evaluate_quality_cases(cases.cases, jobs);
  const auto limited = pipeline::evaluate_force_limited_cases(cases.force_limited, cases.cases, results, jobs);
  auto result = [&](std::size_t i) {
    json r = result_json(results[i]);
    if (limited[i]) add_force_limited(r, *cases.force_limited[i], *limited[i]);
    return r;
  };
  if (!cases.batch) {
    write_json(result(0), out_path);
    return 0;
  }
  json out = json::array();
  for (std::size_t i = 0; i < results.size(); ++i) out.push_back(result(i));
  write_json(out, out_path);
  return 0;
}

}  // namespace

void add_quality_command(CLI::App& app, CommandRunner& runner) {
  CLI::App* cmd = app.add_subcommand(
      "quality", "Force closure, J (ray shooting) and Ferrari-Canny epsilon of grasps given as contacts or wrenches");
  auto path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(0);
  cmd->add_option("FILE", *path, "JSON file with one case or an array of cases ('-' = stdin)")->required();
  cmd->add_option("--out", *out, "write the JSON result to this file (atomically) instead of stdout");
  cmd->add_option("--jobs", *jobs, "worker threads (0 = all cores); results do not depend on it")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([&runner, path, out, jobs] { runner = [=] { return run_quality(*path, *out, *jobs); }; });
}

}  // namespace graspsim::cli
