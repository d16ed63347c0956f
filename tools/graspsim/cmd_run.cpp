// The batch commands (pipeline/batch.hpp, pipeline/export.hpp): graspsim run PATH... and graspsim merge DIR...
// print a table per scenario on standard output and write DIR/summary.json and the report DIR/index.html, each
// failing scenario named on standard error with the reason; graspsim replay DIR --trial ID reruns one trial and compares its record;
// graspsim export DIR --format csv|hdf5 writes the records as a table.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "objects/error.hpp"
#include "pipeline/batch.hpp"
#include "pipeline/export.hpp"

namespace graspsim::cli {
namespace {

// "K/N" -> (K, N); anything else is a usage error.
std::pair<int, int> parse_shard(const std::string& text) {
  int k = 0, n = 0;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &rest) != 2 || n < 1 || k < 1 || k > n)
    throw InputError("", "--shard must be K/N with 1 <= K <= N (e.g. 2/8), not '" + text + "'");
  return {k, n};
}

int report(const pipeline::BatchReport& r, const std::string& out) {
  std::cout << pipeline::batch_table(r) << std::flush;
  for (const pipeline::BatchScenarioReport& s : r.scenarios) {
    if (!s.input_error.empty()) std::cerr << "graspsim: scenario " << s.name << " did not run: " << s.input_error << "\n";
    for (const std::string& p : s.problems) std::cerr << "graspsim: scenario " << s.name << " failed: " << p << "\n";
  }
  std::cerr << "graspsim: report in " << out << "/index.html (open it in a browser; figures in " << out
            << "/summary.json, records in " << out << "/results.jsonl)";
  if (r.partial) std::cerr << "; a shard: expectations are checked by graspsim merge";
  std::cerr << "\n";
  return r.exit_status();
}

struct RunArgs {
  pipeline::BatchRequest request;
  std::string shard;
  bool no_snapshots = false;
};

int run_run(RunArgs& a) {
  if (!a.shard.empty()) std::tie(a.request.shard, a.request.shards) = parse_shard(a.shard);
  if (a.no_snapshots) a.request.snapshots = false;
  a.request.progress = &std::cerr;
  a.request.progress_terminal = ::isatty(STDERR_FILENO) == 1;
  return report(pipeline::run_batch(a.request), a.request.out);
}

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
};

struct ReplayArgs {
  std::string dir, id;
  bool animate = false;
};

int run_replay(const ReplayArgs& a) {
  const pipeline::Replay r = pipeline::replay_trial(a.dir, a.id, a.animate);
  nlohmann::json out = {{"id", r.id}, {"identical", r.identical}, {"record", r.rerun}};
  if (a.animate) out["animation"] = r.animation;
  if (!r.identical) out["differences"] = nlohmann::json::diff(r.stored, r.rerun);
  write_json(out, "");
  if (!r.identical) {
    std::cerr << "graspsim: the rerun of " << r.id << " differs from its record (differences in the output)\n";
    return 1;
  }
  return 0;
}

struct ExportArgs {
  std::string dir, format, out;
};

int run_export(const ExportArgs& a) {
  pipeline::ExportFormat format;
  if (a.format == "csv") format = pipeline::ExportFormat::csv;
  else if (a.format == "hdf5" || a.format == "h5") format = pipeline::ExportFormat::hdf5;
  else throw InputError("", "--format must be csv or hdf5, not '" + a.format + "'");
  const std::string out = !a.out.empty() ? a.out
                          : a.dir + (format == pipeline::ExportFormat::csv ? "/results.csv" : "/results.h5");
  const int rows = pipeline::export_results(a.dir, format, out);
  std::cerr << "graspsim: " << rows << " trials written to " << out << "\n";
  return 0;
}

}  // namespace

void add_replay_command(CLI::App& app, CommandRunner& runner) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand("replay", "Rerun one trial of a batch run and compare it with its record");
  cmd->add_option("DIR", args->dir, "the run's --out folder")->required();
  cmd->add_option("--trial", args->id, "trial id, <scenario>/<index> (the record's \"id\")")->required();
  cmd->add_flag("--animate", args->animate,
                "also draw the rerun as DIR/trials/<scenario>/<trial>/animation.webp (animated WebP)");
  cmd->callback([args, &runner] { runner = [args] { return run_replay(*args); }; });
}

void add_export_command(CLI::App& app, CommandRunner& runner) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand("export", "Write a run's records as a table: one row per trial (CSV or HDF5)");
  cmd->add_option("DIR", args->dir, "a run's folder (graspsim run or validate --out)")->required();
  cmd->add_option("--format", args->format, "csv or hdf5")->required();
  cmd->add_option("--out", args->out, "output file (default DIR/results.csv or DIR/results.h5)");
  cmd->callback([args, &runner] { runner = [args] { return run_export(*args); }; });
}

void add_run_command(CLI::App& app, CommandRunner& runner) {
  auto args = std::make_shared<RunArgs>();
  pipeline::BatchRequest& r = args->request;
  r.out = "out/run";
  CLI::App* cmd = app.add_subcommand("run", "Run every trial of scenario files or folders of them (a batch)");
  cmd->add_option("PATH", r.inputs, "scenario files, or folders searched for *.yaml")->required();
  cmd->add_option("--out", r.out, "output folder: results.jsonl, timing.jsonl, run.json, summary.json (default out/run)");
  cmd->add_option("--jobs", r.jobs, "parallel worlds (default: all cores)");
  cmd->add_option("--shard", args->shard, "run shard K of N of the suite's trials (K/N, 1 <= K <= N)");
  cmd->add_flag("--resume", r.resume, "continue the run in --out: skip trials already recorded");
  cmd->add_flag("--floating-hand", r.floating_hand, "drive the hand's base directly, no arm (every scenario)");
  cmd->add_flag("--no-snapshots", args->no_snapshots,
                "do not draw the trials' key frames and scenes (DIR/trials/); the report is still written");
  cmd->add_flag("--animate", r.animate,
                "also draw each trial as DIR/trials/<scenario>/<trial>/animation.webp (animated WebP)");
  cmd->callback([args, &runner] { runner = [args] { return run_run(*args); }; });
}

void add_merge_command(CLI::App& app, CommandRunner& runner) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand("merge", "Join the folders of a sharded run into one run's results and summary");
  cmd->add_option("DIR", args->dirs, "the shards' --out folders")->required();
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->callback([args, &runner] {
    runner = [args] { return report(pipeline::merge_batches(args->dirs, args->out), args->out); };
  });
}

}  // namespace graspsim::cli
