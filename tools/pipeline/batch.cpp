#include "pipeline/batch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "objects/error.hpp"
#include "pipeline/json_io.hpp"
#include "pipeline/parallel.hpp"
#include "pipeline/progress.hpp"
#include "pipeline/results_file.hpp"
#include "pipeline/trial_snapshots.hpp"
#include "pipeline/validate_json.hpp"
#include "pipeline/validate_report.hpp"

namespace graspsim::pipeline {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// (scenario name, trial index): the canonical order of a batch's trials.
using TrialKey = std::pair<std::string, std::size_t>;

std::string trial_id(const TrialKey& key) { return key.first + "/" + std::to_string(key.second); }

// A trial's picture folder, relative to the run's folder.
std::string trial_folder(const TrialKey& key) { return "trials/" + trial_id(key); }

struct StoredRecord {
  json value;
  std::string line;  // as written, so that rewriting never reformats a record
};
using Records = std::map<TrialKey, StoredRecord>;
using WallTimes = std::map<std::string, double>;  // trial id -> wall-clock seconds

// The inputs a run's folder belongs to (run.json).
struct Manifest {
  std::vector<std::string> scenario_files;
  bool floating_hand = false;
  int shard = 1, shards = 1;
  json to_json() const {
    return {{"scenario_files", scenario_files}, {"floating_hand", floating_hand},
            {"shard", std::to_string(shard) + "/" + std::to_string(shards)}};
  }
};

Manifest read_manifest(const fs::path& file) {
  const std::string path = file.string();
  const json j = parse_json(read_text(path), path);
  Manifest m;
  try {
    m.scenario_files = j.at("scenario_files").get<std::vector<std::string>>();
    m.floating_hand = j.at("floating_hand").get<bool>();
    const std::string shard = j.at("shard").get<std::string>();
    if (std::sscanf(shard.c_str(), "%d/%d", &m.shard, &m.shards) != 2) throw InputError(path, "bad 'shard': " + shard);
  } catch (const json::exception& e) {
    throw InputError(path, std::string("not a graspsim run file: ") + e.what());
  }
  return m;
}

// The records of a results file, by trial. A partial last line (a killed run) is dropped (and cut from the
// file with truncate_partial); anything else that is not a record is an error.
Records read_records(const fs::path& file, bool truncate_partial) {
  Records records;
  const std::string path = file.string();
  for (ResultsRecord& record : read_results_records(path, truncate_partial)) {
    const TrialKey key{record.scenario, record.trial};
    const auto [it, inserted] = records.try_emplace(key, StoredRecord{std::move(record.value), record.line});
    if (!inserted && it->second.line != record.line)
      throw InputError(path, "two different records of trial " + trial_id(key), record.line_number);
  }
  return records;
}

WallTimes read_wall_times(const fs::path& file, bool truncate_partial) {
  WallTimes times;
  for (const std::string& line : read_whole_lines(file.string(), truncate_partial)) {
    try {
      const json j = json::parse(line);
      times[j.at("id").get<std::string>()] = j.at("wall_time_s").get<double>();
    } catch (const json::exception&) {
      // Times are for reading only; a damaged one costs nothing but the figure.
    }
  }
  return times;
}

std::string records_text(const Records& records) {
  std::string text;
  for (const auto& [key, record] : records) text.append(record.line).append("\n");
  return text;
}

std::string wall_times_text(const WallTimes& times) {
  std::string text;
  for (const auto& [id, seconds] : times) text.append(json{{"id", id}, {"wall_time_s", seconds}}.dump()).append("\n");
  return text;
}

// One scenario of the batch: planned, or the reason it could not be.
struct BatchScenario {
  std::string file;
  std::optional<ValidateRun> run;
  std::string input_error;
};

// Plans every scenario (no physics yet), each on its own: bad input fails that scenario alone. Planned ones come
// first, sorted by name; a name used twice fails the later file.
std::vector<BatchScenario> plan_scenarios(const std::vector<std::string>& files, bool floating_hand, int jobs,
                                          std::ostream* messages) {
  std::vector<BatchScenario> scenarios;
  std::map<std::string, std::string> file_of_name;
  for (const std::string& file : files) {
    BatchScenario s;
    s.file = file;
    try {
      ValidateRequest request;
      request.input = file;
      request.require_scenario = true;
      request.floating_hand = floating_hand;
      request.jobs = jobs;
      // With the world: the grips and their predictions are part of every record and summary (the collider is
      // cached, so this costs little even for a scenario whose trials are all recorded).
      s.run = prepare_validate(request, true);
      const auto [it, fresh] = file_of_name.emplace(s.run->scenario.name, file);
      if (!fresh)
        throw InputError(file, "the scenario name '" + s.run->scenario.name + "' is also that of " + it->second +
                                   "; names must be unique in a batch");
    } catch (const InputError& e) {
      s.run.reset();
      s.input_error = e.what();
      if (messages) *messages << "graspsim: error: " << s.input_error << " (the other scenarios still run)\n";
    }
    scenarios.push_back(std::move(s));
  }
  std::stable_sort(scenarios.begin(), scenarios.end(), [](const BatchScenario& a, const BatchScenario& b) {
    if (a.run.has_value() != b.run.has_value()) return a.run.has_value();
    return a.run && a.run->scenario.name < b.run->scenario.name;
  });
  return scenarios;
}

// A trial's record in a batch: validate's record with its id and without the wall-clock time.
json batch_record(const ValidateRun& run, std::size_t i) {
  json record = trial_json(run, i);
  record.erase("wall_time_s");
  record["id"] = trial_id({run.scenario.name, i});
  return record;
}

struct Check {
  std::string what;
  bool passed = false;
  std::string detail;
};

// The scenario's expectations against its trials (every one recorded).
std::vector<Check> check_expectations(const ValidateRun& run) {
  const Expectations& e = run.scenario.expect;
  std::vector<Check> checks;
  for (GraspType type : e.found) {
    int n = 0;
    for (const TrialJob& t : run.plan.trials) n += t.candidate.type == type && t.quality.force_closure;
    checks.push_back({"found " + std::string(to_string(type)), n > 0,
                      std::to_string(n) + " force-closure trial(s) of that type"});
  }
  if (e.min_J) {
    double best = -std::numeric_limits<double>::infinity();
    bool unbounded = false;
    for (const TrialJob& t : run.plan.trials)
      if (t.quality.force_closure) {
        unbounded = unbounded || t.quality.J_unbounded;
        if (t.quality.J) best = std::max(best, *t.quality.J);
      }
    std::ostringstream detail;
    if (unbounded) detail << "best J unbounded";
    else if (std::isfinite(best)) detail << "best J " << best;
    else detail << "no force-closure trial";
    checks.push_back({"min_j " + json(*e.min_J).dump(), unbounded || best >= *e.min_J, detail.str()});
  }
  for (const auto& [type, want_held] : e.held) {
    int trials = 0, held = 0;
    for (std::size_t i = 0; i < run.plan.trials.size(); ++i) {
      const TrialJob& t = run.plan.trials[i];
      const TrialResult& r = run.runs[i].result;
      if (t.candidate.type != type || !t.quality.force_closure || r.physics_failure) continue;
      ++trials;
      held += r.held_after_shake;
    }
    const bool passed = trials > 0 && (want_held ? held == trials : held == 0);
    checks.push_back({"held " + std::string(to_string(type)) + (want_held ? " true" : " false"), passed,
                      std::to_string(held) + " of " + std::to_string(trials) + " force-closure trial(s) held"});
  }
  for (ContactSetCheck& c : check_contact_sets(e, run.contact_sets))
    checks.push_back({std::move(c.what), c.passed, std::move(c.detail)});
  if (e.agreement) {
    const std::optional<double> rate = run.statistics.agreement_rate();
    checks.push_back({"agreement " + json(*e.agreement).dump(), rate && *rate >= *e.agreement,
                      rate ? "agreement " + json(*rate).dump() : "no trial compared"});
  }
  return checks;
}

// The report and summary.json from the planned scenarios and the records (any subset of the trials).
BatchReport summarize(const std::vector<BatchScenario>& scenarios, const Records& records, const WallTimes& times,
                      const Manifest& manifest, int jobs, double wall_s, int trials_run_now) {
  BatchReport report;
  report.partial = manifest.shards > 1;
  report.trials_run_now = trials_run_now;
  json entries = json::array();
  int planned_total = 0, recorded_total = 0, compared_total = 0, agreed_total = 0, passed = 0, failed = 0, bad = 0;
  double wall_sum = 0.0;
  for (const BatchScenario& s : scenarios) {
    BatchScenarioReport r;
    r.file = s.file;
    if (!s.run) {
      r.name = fs::path(s.file).stem().string();
      r.input_error = s.input_error;
      entries.push_back({{"scenario", r.name}, {"scenario_file", s.file}, {"status", "input_error"},
                         {"error", s.input_error}});
      ++bad;
      report.scenarios.push_back(std::move(r));
      continue;
    }
    const ValidateRun& full = *s.run;
    r.name = full.scenario.name;
    r.planned = static_cast<int>(full.plan.trials.size());
    // The recorded trials as a run of their own (all of them, unless this is a shard or an unfinished merge).
    ValidateRun view = full;
    view.plan.trials.clear();
    view.runs.clear();
    view.execution.clear();
    std::vector<std::size_t> trial_of_view;  // the view's trials' indices in the scenario
    for (std::size_t i = 0; i < full.plan.trials.size(); ++i) {
      const auto it = records.find({r.name, i});
      if (it == records.end()) continue;
      trial_of_view.push_back(i);
      TrialRun run = trial_run_from_json(it->second.value);
      if (const auto t = times.find(trial_id(it->first)); t != times.end()) run.wall_s = t->second;
      view.plan.trials.push_back(full.plan.trials[i]);
      view.runs.push_back(run);
      view.execution.push_back(execution_from_json(it->second.value));
      const json& agrees = it->second.value.at("agrees");
      r.predicted += full.plan.trials[i].quality.force_closure;
      r.held += run.result.held_after_shake;
      if (!agrees.is_null()) ++r.compared, r.agreed += agrees.get<bool>();
      r.wall_s += run.wall_s;
    }
    r.recorded = static_cast<int>(view.runs.size());
    view.statistics = validate_statistics(trial_records(view.plan, view.runs));
    view.trials_wall_s = r.wall_s;
    view.jobs = jobs;
    std::vector<Check> checks;
    if (r.planned == 0 && (full.contact_sets.empty() || full.scenario.simulate_contact_sets))
      r.problems.push_back("no trial ran: the planner gave no grasp the robot can make (" +
                           std::to_string(full.plan.infeasible.size()) + " infeasible, listed in summary.json)");
    else if (!r.complete() && !report.partial)
      r.problems.push_back(std::to_string(r.planned - r.recorded) + " of " + std::to_string(r.planned) +
                           " trials have no record (a shard missing from the merge?)");
    else if (r.complete())
      for (Check& c : checks = check_expectations(view))
        if (!c.passed) r.problems.push_back("expectation '" + c.what + "' not met: " + c.detail);
    json checks_json = json::array();
    for (const Check& c : checks) checks_json.push_back({{"check", c.what}, {"passed", c.passed}, {"detail", c.detail}});
    const bool judged = r.complete() || !report.partial || r.planned == 0;
    const char* status = !r.problems.empty() ? "failed" : judged ? "passed" : "partial";
    (r.problems.empty() ? passed : failed) += judged ? 1 : 0;
    json summary = summary_json(view, r.wall_s);
    for (json& failure : summary["physics_failure_trials"])
      failure["trial"] = trial_of_view.at(failure["trial"].get<std::size_t>());
    entries.push_back({{"scenario", r.name}, {"scenario_file", s.file}, {"status", status}, {"problems", r.problems},
                       {"expectations", checks_json}, {"trials_planned", r.planned}, {"trials_recorded", r.recorded},
                       {"summary", summary}});
    planned_total += r.planned;
    recorded_total += r.recorded;
    compared_total += r.compared;
    agreed_total += r.agreed;
    wall_sum += r.wall_s;
    report.scenarios.push_back(std::move(r));
  }
  json& sum = report.summary;
  sum["scenarios"] = entries;
  sum["scenarios_passed"] = passed;
  sum["scenarios_failed"] = failed;
  sum["scenarios_with_input_errors"] = bad;
  sum["trials_planned"] = planned_total;
  sum["trials_recorded"] = recorded_total;
  sum["trials_compared"] = compared_total;
  sum["agreement_rate"] = compared_total ? json(double(agreed_total) / compared_total) : json(nullptr);
  sum["floating_hand"] = manifest.floating_hand;
  if (report.partial) sum["shard"] = std::to_string(manifest.shard) + "/" + std::to_string(manifest.shards);
  sum["status"] = bad ? "input_error" : failed ? "failed" : "passed";
  sum["timing"] = {{"wall_s", wall_s}, {"trial_wall_sum_s", wall_sum}, {"trials_run_now", trials_run_now},
                   {"jobs", jobs}};
  return report;
}

void write_outputs(const fs::path& dir, const Records& records, const WallTimes& times, const BatchReport& report) {
  write_text_atomically((dir / "results.jsonl").string(), records_text(records));
  write_text_atomically((dir / "timing.jsonl").string(), wall_times_text(times));
  write_json(report.summary, (dir / "summary.json").string());
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int BatchReport::exit_status() const {
  bool failed = false;
  for (const BatchScenarioReport& s : scenarios) {
    if (!s.input_error.empty()) return 2;
    failed = failed || !s.problems.empty();
  }
  return failed ? 1 : 0;
}

std::vector<std::string> scenario_files(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const std::string& input : inputs) {
    const fs::path path = fs::path(input).lexically_normal();
    if (!fs::exists(path)) throw InputError(input, "no such file or folder");
    if (!fs::is_directory(path)) {
      files.push_back(path.string());
      continue;
    }
    std::vector<std::string> found;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(path)) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".yaml" || ext == ".yml")) found.push_back(e.path().lexically_normal().string());
    }
    if (found.empty()) throw InputError(input, "the folder holds no scenario file (*.yaml, *.yml)");
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  std::vector<std::string> unique;
  std::set<std::string> seen;
  for (const std::string& f : files)
    if (seen.insert(f).second) unique.push_back(f);
  return unique;
}

BatchReport run_batch(const BatchRequest& a) {
  const auto started = std::chrono::steady_clock::now();
  if (a.shards < 1 || a.shard < 1 || a.shard > a.shards)
    throw InputError("", "--shard must be K/N with 1 <= K <= N, not " + std::to_string(a.shard) + "/" +
                             std::to_string(a.shards));
  if (a.out.empty()) throw InputError("", "run needs --out DIR");
  check_output_folder(a.out, "--out");
  const fs::path dir(a.out);
  const Manifest manifest{scenario_files(a.inputs), a.floating_hand, a.shard, a.shards};
  const fs::path manifest_file = dir / "run.json", results_file = dir / "results.jsonl", times_file = dir / "timing.jsonl";
  const bool holds_run = fs::exists(manifest_file) || (fs::exists(results_file) && fs::file_size(results_file) > 0);
  if (holds_run && !a.resume)
    throw InputError(a.out, "already holds a batch run (run.json, results.jsonl); add --resume to continue it, "
                            "or choose another --out");
  if (a.resume && fs::exists(manifest_file)) {
    const Manifest before = read_manifest(manifest_file);
    if (before.to_json() != manifest.to_json())
      throw InputError(manifest_file.string(), "--resume of a run with other inputs: it ran " +
                                                   before.to_json().dump() + ", this is " + manifest.to_json().dump());
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(a.out, "cannot create the output folder: " + ec.message());
  write_json(manifest.to_json(), manifest_file.string());
  Records records = read_records(results_file, true);
  WallTimes times = read_wall_times(times_file, true);
  const int jobs = static_cast<int>(worker_count(a.jobs, std::numeric_limits<std::size_t>::max()));

  std::vector<BatchScenario> scenarios = plan_scenarios(manifest.scenario_files, a.floating_hand, jobs, a.progress);
  // The suite's trials in canonical order; this shard's share of them.
  std::vector<std::pair<std::size_t, std::size_t>> selected;  // (scenario, trial)
  std::set<TrialKey> selected_keys;
  std::size_t position = 0;
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    if (!scenarios[s].run) continue;
    for (std::size_t i = 0; i < scenarios[s].run->plan.trials.size(); ++i, ++position)
      if (static_cast<int>(position % static_cast<std::size_t>(a.shards)) == a.shard - 1) {
        selected.emplace_back(s, i);
        selected_keys.insert({scenarios[s].run->scenario.name, i});
      }
  }
  for (const auto& [key, record] : records)
    if (!selected_keys.count(key))
      throw InputError(results_file.string(), "holds trial " + trial_id(key) + ", which this run does not plan");
  std::vector<std::pair<std::size_t, std::size_t>> pending;
  std::size_t done_before = 0, compared_before = 0, agreed_before = 0;
  for (const auto& [s, i] : selected) {
    const auto it = records.find({scenarios[s].run->scenario.name, i});
    if (it == records.end()) {
      pending.emplace_back(s, i);
      continue;
    }
    ++done_before;
    if (const json& agrees = it->second.value.at("agrees"); !agrees.is_null())
      ++compared_before, agreed_before += agrees.get<bool>();
  }
  // Worlds only for scenarios with trials left (a mesh's decomposition is the expensive part).
  std::set<std::size_t> need_world;
  for (const auto& p : pending) need_world.insert(p.first);
  for (std::size_t s : need_world) {
    ValidateRun& run = *scenarios[s].run;
    try {
      if (!run.world) build_validate_world(run);
      run.runs.resize(run.plan.trials.size());
    } catch (const InputError& e) {
      scenarios[s].input_error = e.what();
      scenarios[s].run.reset();
      if (a.progress) *a.progress << "graspsim: error: " << e.what() << " (the other scenarios still run)\n";
    }
  }
  std::erase_if(pending, [&](const auto& p) { return !scenarios[p.first].run; });
  // The robot's and the object's meshes for the pictures, once per scenario that runs.
  const bool draw = a.snapshots || a.animate;
  TrialMediaSettings media;
  media.key_frames = a.snapshots;
  media.animation = a.animate;
  std::map<std::size_t, TrialDrawingContext> drawing;
  if (draw)
    for (const auto& p : pending)
      if (!drawing.count(p.first)) {
        const ValidateRun& run = *scenarios[p.first].run;
        drawing.emplace(p.first, trial_drawing_context(*run.robot, *run.object, run.placement, run.X_WO));
      }

  Progress progress(a.progress ? *a.progress : std::cerr, a.progress_terminal, "run");
  if (a.progress) progress.start(selected.size(), done_before, compared_before, agreed_before);
  LineAppender results_out(results_file.string()), times_out(times_file.string());
  std::mutex mutex;
  std::vector<std::string> errors;
  for_each_index(pending.size(), worker_count(jobs, pending.size()), [&](std::size_t k) {
    const auto [s, i] = pending[k];
    ValidateRun& run = *scenarios[s].run;
    const TrialKey key{run.scenario.name, i};
    try {
      TrialRecorder recorder;
      TrialInstrument instrument;
      if (draw) instrument = [&recorder](std::size_t, TrialSettings& s) { attach_recorder(recorder, s); };
      TrialRun trial = run_one_trial(*run.world, run.plan.trials[i], run.test, i, instrument);
      // The pictures before the record: a run killed in between draws them again on resume.
      std::string drawing_error;
      if (draw) {
        try {
          write_trial_media((dir / trial_folder(key)).string(), run.plan.trials[i], trial, &recorder,
                            drawing.at(s), media);
        } catch (const std::exception& e) {
          drawing_error = e.what();
        }
      }
      std::unique_lock lock(mutex);
      if (!drawing_error.empty() && a.progress)
        *a.progress << "graspsim: warning: the pictures of " << trial_id(key) << " failed (its record is kept): "
                    << drawing_error << "\n";
      run.runs[i] = trial;
      const json record = batch_record(run, i);
      StoredRecord stored{record, record.dump()};
      results_out.append(stored.line);  // the record first: a time without its record would be a lie
      times_out.append(json{{"id", trial_id(key)}, {"wall_time_s", trial.wall_s}}.dump());
      times[trial_id(key)] = trial.wall_s;
      const json& agrees = record.at("agrees");
      records.emplace(key, std::move(stored));
      if (a.progress) progress.trial_done(agrees.is_null() ? std::nullopt : std::optional<bool>(agrees.get<bool>()));
      lock.unlock();
      if (a.on_trial) a.on_trial(run, i);
    } catch (const std::exception& e) {
      const std::lock_guard lock(mutex);
      errors.push_back(trial_id(key) + ": " + e.what());
    }
  });
  if (a.progress) progress.finish();
  BatchReport report = summarize(scenarios, records, times, manifest, jobs, seconds_since(started),
                                 static_cast<int>(pending.size() - errors.size()));
  write_outputs(dir, records, times, report);
  write_batch_report(dir.string());
  if (!errors.empty()) throw std::runtime_error(std::to_string(errors.size()) + " trial(s) failed: " + errors.front());
  return report;
}

BatchReport merge_batches(const std::vector<std::string>& dirs, const std::string& out) {
  const auto started = std::chrono::steady_clock::now();
  if (dirs.empty()) throw InputError("", "merge needs at least one run folder");
  check_output_folder(out, "--out");
  const fs::path out_dir(out);
  bool out_is_input = false;
  std::optional<Manifest> manifest;
  Records records;
  WallTimes times;
  for (const std::string& d : dirs) {
    const fs::path dir(d);
    if (!fs::exists(dir / "run.json")) throw InputError(d, "holds no batch run (no run.json)");
    std::error_code ec;
    out_is_input = out_is_input || fs::equivalent(dir, out_dir, ec);
    Manifest m = read_manifest(dir / "run.json");
    if (manifest && (m.scenario_files != manifest->scenario_files || m.floating_hand != manifest->floating_hand))
      throw InputError((dir / "run.json").string(), "a run of other inputs than " + dirs.front() + "'s");
    if (!manifest) manifest = m;
    for (auto& [key, record] : read_records(dir / "results.jsonl", false)) {
      const auto [it, inserted] = records.try_emplace(key, record);
      if (!inserted && it->second.line != record.line)
        throw InputError((dir / "results.jsonl").string(), "its record of trial " + trial_id(key) +
                                                               " differs from another folder's");
    }
    for (const auto& [id, seconds] : read_wall_times(dir / "timing.jsonl", false)) times.emplace(id, seconds);
  }
  // The shards' pictures, so that the merged report shows every trial's.
  for (const std::string& d : dirs) {
    std::error_code ec;
    if (fs::equivalent(fs::path(d), out_dir, ec) || !fs::is_directory(fs::path(d) / "trials")) continue;
    fs::create_directories(out_dir / "trials", ec);
    fs::copy(fs::path(d) / "trials", out_dir / "trials",
             fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
    if (ec) throw InputError(out, "cannot copy the pictures of " + d + ": " + ec.message());
  }
  if (!out_is_input && fs::exists(out_dir / "run.json"))
    throw InputError(out, "already holds a batch run; merge into a new folder");
  manifest->shard = manifest->shards = 1;
  const int jobs = static_cast<int>(worker_count(0, std::numeric_limits<std::size_t>::max()));
  const std::vector<BatchScenario> scenarios = plan_scenarios(manifest->scenario_files, manifest->floating_hand, jobs,
                                                              &std::cerr);
  std::set<TrialKey> planned;
  for (const BatchScenario& s : scenarios)
    if (s.run)
      for (std::size_t i = 0; i < s.run->plan.trials.size(); ++i) planned.insert({s.run->scenario.name, i});
  for (const auto& [key, record] : records)
    if (!planned.count(key)) throw InputError(out, "a shard holds trial " + trial_id(key) + ", which is not planned");
  BatchReport report = summarize(scenarios, records, times, *manifest, jobs, seconds_since(started), 0);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError(out, "cannot create the output folder: " + ec.message());
  write_json(manifest->to_json(), (out_dir / "run.json").string());
  write_outputs(out_dir, records, times, report);
  write_batch_report(out_dir.string());
  return report;
}

Replay replay_trial(const std::string& dir_text, const std::string& id, bool animate) {
  const fs::path dir(dir_text);
  if (!fs::exists(dir / "run.json")) throw InputError(dir_text, "holds no batch run (no run.json)");
  const Manifest manifest = read_manifest(dir / "run.json");
  const Records records = read_records(dir / "results.jsonl", false);
  const auto it = std::find_if(records.begin(), records.end(),
                               [&](const auto& entry) { return trial_id(entry.first) == id; });
  if (it == records.end())
    throw InputError((dir / "results.jsonl").string(), "has no record of trial '" + id + "' (ids are <scenario>/<trial>)");
  Replay replay;
  replay.id = id;
  replay.stored = it->second.value;
  ValidateRequest request;
  request.input = replay.stored.at("scenario_file").get<std::string>();
  request.require_scenario = true;
  request.floating_hand = manifest.floating_hand;
  request.jobs = 1;
  ValidateRun run = prepare_validate(request, true);
  const std::size_t i = it->first.second;
  if (run.scenario.name != it->first.first || i >= run.plan.trials.size())
    throw InputError(request.input, "no longer plans trial '" + id + "' (the scenario changed since the run)");
  const fs::path folder = dir / trial_folder(it->first);
  if (animate) check_output_folder(folder.string(), "the animation's folder");
  run.runs.resize(run.plan.trials.size());
  TrialRecorder recorder;
  TrialInstrument instrument;
  if (animate) instrument = [&recorder](std::size_t, TrialSettings& s) { attach_recorder(recorder, s); };
  run.runs[i] = run_one_trial(*run.world, run.plan.trials[i], run.test, i, instrument);
  if (animate) {
    TrialMediaSettings media;
    media.key_frames = false;
    media.animation = true;
    const std::vector<std::string> files =
        write_trial_media(folder.string(), run.plan.trials[i], run.runs[i], &recorder,
                          trial_drawing_context(*run.robot, *run.object, run.placement, run.X_WO), media);
    if (!files.empty()) replay.animation = (folder / files.back()).string();
    if (fs::exists(dir / "summary.json")) write_batch_report(dir.string());  // now linking the animation
  }
  replay.rerun = batch_record(run, i);
  replay.identical = replay.rerun.dump() == it->second.line;
  return replay;
}

std::string batch_table(const BatchReport& report) {
  std::ostringstream table;
  char line[512];
  std::size_t width = 8;
  for (const BatchScenarioReport& s : report.scenarios) width = std::max(width, s.name.size());
  std::snprintf(line, sizeof line, "%-*s %8s %9s %5s %9s %9s  %s\n", static_cast<int>(width), "scenario", "planned",
                "predicted", "held", "agreement", "time", "status");
  table << line;
  for (const BatchScenarioReport& s : report.scenarios) {
    char agreement[32] = "-", time[32];
    if (s.compared) std::snprintf(agreement, sizeof agreement, "%.2f", double(s.agreed) / s.compared);
    std::snprintf(time, sizeof time, "%.1f s", s.wall_s);
    const std::string status = !s.input_error.empty() ? "input error"
                               : !s.problems.empty()  ? "FAILED"
                               : (s.complete() || s.planned == 0) ? "ok"
                                                                   : "partial (" + std::to_string(s.recorded) + " recorded)";
    std::snprintf(line, sizeof line, "%-*s %8d %9d %5d %9s %9s  %s\n", static_cast<int>(width), s.name.c_str(),
                  s.planned, s.predicted, s.held, agreement, time, status.c_str());
    table << line;
  }
  return table.str();
}

}  // namespace graspsim::pipeline
