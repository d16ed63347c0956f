#pragma once
// Line files that survive being killed: results.jsonl and timing.jsonl of a batch run. Each line is appended with
// one write() of the whole line, newline included, then flushed to the disk (fdatasync), so a run killed at any
// moment leaves whole lines and at most one partial last line, which reading drops. Also the records of a
// results.jsonl read back (by merge, replay, summaries and export), each checked before any of them uses it.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/execution.hpp"
#include "pipeline/trial_runner.hpp"

namespace graspsim::pipeline {

// An open file that lines are appended to (created if absent). Not thread-safe: callers serialise appends.
class LineAppender {
 public:
  explicit LineAppender(std::string path);  // throws InputError(path, ...) if it cannot be opened
  ~LineAppender();
  LineAppender(const LineAppender&) = delete;
  LineAppender& operator=(const LineAppender&) = delete;
  // Appends `line` and a newline (line holds none). Throws std::runtime_error on a failed write.
  void append(const std::string& line);

 private:
  std::string path_;
  int fd_ = -1;
};

// The whole lines of a file (none if it does not exist); a last line without its newline, left by an
// interrupted write, is left out, and with truncate_partial also cut from the file. Empty lines are skipped.
std::vector<std::string> read_whole_lines(const std::string& path, bool truncate_partial);

// What a summary needs of a trial, read back from its record (trial_json's keys): the held flags, slip and
// rotation, drop, simulated time and steps, the physics failure, the breakaway probes, and wall_time_s when the
// record has it. Throws nlohmann::json::exception on a record without those keys.
TrialRun trial_run_from_json(const nlohmann::json& record);

// The execution report a record carries (observed.execution; null: not measured), as far as the summary's
// execution figures need it: distances from plan, the unplanned links and their share, the scale on the contacts
// made and the grip delivered. A record written before a key existed leaves it at its default.
ExecutionReport execution_from_json(const nlohmann::json& record);

// A trial's record read back from a results.jsonl (graspsim run or validate): parsed, and the line as written (a
// rewrite never reformats it).
struct ResultsRecord {
  std::string scenario;
  std::size_t trial = 0;
  nlohmann::json value;
  std::string line;
  int line_number = 0;  // 1-based, in the file
};

// The records of a results file in file order, as read_whole_lines reads its lines (none if it does not exist).
// Each is checked to hold what merge, replay, summaries and export read back: an object with a text 'scenario', a
// whole number 'trial' >= 0, a text 'scenario_file', 'agrees' true, false or null, and what trial_run_from_json
// reads. Throws InputError(path, what, line) for the first line that is not such a record.
std::vector<ResultsRecord> read_results_records(const std::string& path, bool truncate_partial);

}  // namespace graspsim::pipeline
