#pragma once
// Batch runs (`graspsim run`, `graspsim merge`): every trial of every scenario of a suite, in parallel across
// scenarios, each record appended to DIR/results.jsonl as it finishes, resumable after a kill, splittable into
// shards for a cluster's job array and merged back.
//
// Trials and their order. A scenario plans exactly as `graspsim validate` plans it (validate.hpp; its trial
// seeds derive from the scenario's seed and the trial index). Trial ids are "<scenario name>/<trial index>";
// the canonical order sorts by scenario name, then index. Shard K of N (1 <= K <= N) runs the trials at
// positions K-1, K-1+N, ... of the canonical order of the whole suite, so shards, jobs and resumes never change
// what a trial computes. Records carry no wall-clock time (per-trial times go to DIR/timing.jsonl), and the final
// results.jsonl is rewritten in canonical order, so a resumed run and a merge of shards give a results file
// byte-identical to one uninterrupted run; summary.json is identical apart from its `timing` keys.
//
// Files in DIR: run.json (the inputs: scenario files, mode, shard; a resume must match it), results.jsonl,
// timing.jsonl ({"id", "wall_time_s"} per trial), summary.json and index.html with report/ (the HTML report,
// pipeline/validate_report.hpp; both written at the end), trials/<scenario>/<trial>/ (the pictures).
//
// Bad input in one scenario (a missing mesh, a NaN, a negative mass, an unknown grasp type or key, a robot file
// that does not parse) fails that scenario alone: it is reported in the summary and the others run.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "pipeline/validate.hpp"

namespace graspsim::pipeline {

struct BatchRequest {
  std::vector<std::string> inputs;  // scenario files, or folders searched recursively for *.yaml / *.yml
  std::string out;
  int jobs = 0;                     // parallel worlds; <= 0: every core
  int shard = 1, shards = 1;        // run shard K of N
  bool resume = false;
  bool floating_hand = false;
  // Pictures of each trial this invocation runs, recorded from its state (never changing a result) and drawn on
  // its worker thread into DIR/trials/<scenario>/<trial>/ before its record is appended
  // (pipeline/trial_snapshots.hpp): the key frames and end.glb (snapshots), the animation.webp (animate).
  bool snapshots = true;
  bool animate = false;
  // Called, from the worker thread, after each trial this invocation ran and recorded, with its scenario's run
  // (world, plan, test settings; read-only) and the trial index. Null: nothing.
  std::function<void(const ValidateRun&, std::size_t)> on_trial;
  std::ostream* progress = nullptr;  // where progress goes (standard error); null: none
  bool progress_terminal = false;    // redraw a bar (the stream is a terminal)
};

// What a batch says of one scenario.
struct BatchScenarioReport {
  std::string name, file;
  std::string input_error;            // non-empty: the scenario's input is bad and it did not run
  std::vector<std::string> problems;  // why it failed: expectations not met, no trial, trials missing
  int planned = 0;                    // trials planned (the whole scenario, any shard)
  int recorded = 0;                   // trials with a record in this results file
  int predicted = 0, held = 0;        // of the recorded: predicted force closure, held after the shake
  int compared = 0, agreed = 0;       // recorded without a physics failure; of them agreeing with the prediction
  double wall_s = 0.0;                // sum of the recorded trials' wall-clock times
  bool complete() const { return recorded == planned; }
};

struct BatchReport {
  std::vector<BatchScenarioReport> scenarios;  // sorted by name (input errors by file, after them)
  nlohmann::json summary;                      // what summary.json holds
  bool partial = false;                        // a shard of a suite: expectations left to the merge
  int trials_run_now = 0;                      // trials this invocation ran
  // 2 when any scenario's input is bad, else 1 when any failed (an expectation, no trial, trials missing from
  // a merge), else 0.
  int exit_status() const;
};

// The scenario files named by `inputs`: files as given, folders searched recursively for *.yaml and *.yml,
// sorted, duplicates removed. Throws InputError for a path that does not exist or a folder without any.
std::vector<std::string> scenario_files(const std::vector<std::string>& inputs);

// Runs the batch (see above). Throws InputError before any work for a bad --out, a bad --shard, an --out that
// already holds a run without --resume, or a --resume whose inputs differ from the run's.
BatchReport run_batch(const BatchRequest& request);

// Joins the shards' folders into `out` (results.jsonl, timing.jsonl, run.json, summary.json, the trials'
// pictures and the report as one unsharded run would have written them). Plans the scenarios again (no physics) for their summaries. Throws
// InputError when a folder holds no run, the runs are of different inputs, or two records of a trial differ.
BatchReport merge_batches(const std::vector<std::string>& dirs, const std::string& out);

// A trial of a batch run again (`graspsim replay DIR --trial ID`): the scenario is planned as the run planned it
// (its file and the run's mode from the record and run.json), the trial runs in a world of its own, and its
// record is compared with the stored one.
struct Replay {
  std::string id;
  nlohmann::json stored, rerun;  // the records
  bool identical = false;        // byte for byte
  std::string animation;         // with animate: the animation written (DIR/trials/<scenario>/<trial>/animation.webp)
};
// With animate, the rerun is also drawn as an animation into the run's folder (checked writable before any
// work) and the run's report rewritten to link it. Throws InputError for a folder without a run, an id it has no record of, or an unwritable folder.
Replay replay_trial(const std::string& dir, const std::string& id, bool animate = false);

// The per-scenario table printed at the end (scenario, planned, predicted, held, agreement, time, status).
std::string batch_table(const BatchReport& report);

}  // namespace graspsim::pipeline
