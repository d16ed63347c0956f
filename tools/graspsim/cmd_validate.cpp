// graspsim validate SCENARIO|OBJECT: plans grasps, executes each in Bullet, and compares the planner's
// force-closure prediction with what physics shows (pipeline/validate.hpp). Writes DIR/results.jsonl (one trial
// per line, in trial order) and DIR/summary.json (keys in pipeline/validate_json.hpp are a contract).
#include <unistd.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli_common.hpp"
#include "objects/error.hpp"
#include "pipeline/validate.hpp"
#include "pipeline/validate_report.hpp"

namespace graspsim::cli {
namespace {

struct ValidateArgs {
  pipeline::ValidateRequest request;
  std::string out;
  bool snapshots = false;
  bool report = false;
  bool animate = false;
};

int run_validate(const ValidateArgs& a) {
  if (a.out.empty()) throw InputError("", "validate needs --out DIR");
  pipeline::check_output_folder(a.out, "--out");  // before minutes of simulation, not after
  pipeline::ValidateRequest request = a.request;
  if (a.snapshots || a.report || a.animate) request.snapshot_dir = a.out;
  request.key_frames = a.snapshots || a.report;
  request.animate = a.animate;
  pipeline::Progress progress(std::cerr, ::isatty(STDERR_FILENO) == 1, "validate");
  const pipeline::ValidateRun run = pipeline::run_validate(request, &progress);
  for (const std::string& w : run.robot_warnings) std::cerr << "graspsim: warning: " << w << "\n";
  pipeline::write_validate_outputs(run, a.out);
  if (a.report) pipeline::write_validate_report(a.out);
  std::cout << pipeline::validate_summary_text(run);
  // The outputs are written either way; the line makes sure nobody reads a failed simulation as a result.
  if (const std::string failures = pipeline::physics_failure_summary(run); !failures.empty())
    std::cerr << "graspsim: warning: " << failures << "\n";
  // A run that tested nothing did not do what was asked.
  if (run.plan.trials.empty()) {
    std::cerr << "graspsim: no trial ran: the planner gave no grasp the robot can make (" << run.plan.infeasible.size()
              << " infeasible, listed in " << a.out << "/summary.json)\n";
    return 1;
  }
  return 0;
}

}  // namespace

void add_validate_command(CLI::App& app, CommandRunner& runner) {
  auto args = std::make_shared<ValidateArgs>();
  pipeline::ValidateRequest& r = args->request;
  CLI::App* cmd = app.add_subcommand("validate", "Plan grasps and test each one in physics (Bullet)");
  cmd->add_option("SCENARIO", r.input, "scenario file (YAML with an 'object' key) or object/mesh file")->required();
  cmd->add_option("--robot", r.robot, "robot description YAML (default: graspsim's arm and hand)");
  cmd->add_option("--grasps", r.grasps, "trials K (default 6, or the scenario's)");
  cmd->add_option("--seed", r.seed, "random seed (default 1, or the scenario's)");
  cmd->add_option("--jobs", r.jobs, "parallel worlds (default: all cores)");
  cmd->add_flag("--floating-hand", r.floating_hand, "drive the hand's base directly, no arm");
  cmd->add_option("--rejected-fraction", r.rejected_fraction,
                  "share of trials from samples the planner rejected as not force closure (default 1/3)");
  cmd->add_option("--cache", r.cache,
                  "folder of cached object colliders (default: $XDG_CACHE_HOME/graspsim/colliders)");
  cmd->add_flag("--no-cache", r.no_cache, "build the object's collider without reading or writing the cache");
  cmd->add_option("--trials", r.trials, "planner samples per grasp type (default 60, or the scenario's)");
  cmd->add_option("--friction", r.friction, "friction mu of planner and object (default: the scenario's, the object's)");
  cmd->add_option("--types", r.types, "grasp types, comma-separated (default: the scenario's, the taxonomy's)");
  cmd->add_option("--taxonomy", r.taxonomy, "taxonomy YAML file (default: the scenario's, paper Table 2)");
  cmd->add_option("--min-j", r.min_J, "planner J threshold (default 0.1, or the scenario's)");
  cmd->add_option("--out", args->out, "output folder for results.jsonl and summary.json")->required();
  cmd->add_flag("--snapshots", args->snapshots,
                "also draw every trial's key frames into DIR/trials/<trial>/ (PNG, and end.glb); results unchanged");
  cmd->add_flag("--animate", args->animate,
                "also draw every trial's animation as DIR/trials/<trial>/animation.webp (animated WebP); results unchanged");
  cmd->add_flag("--report", args->report,
                "also write DIR/index.html, a self-contained report with plots, thumbnails and 3-D views (implies --snapshots)");
  cmd->callback([args, &runner] { runner = [args] { return run_validate(*args); }; });
}

}  // namespace graspsim::cli
