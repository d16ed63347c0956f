#pragma once
// Progress of a long run on standard error: on a terminal one bar redrawn in place (trials done of all, the
// agreement so far, an estimate of the time left); otherwise plain lines, at most one per trial and thinned out
// for big runs, so that logs of batch jobs stay readable. Thread-safe: workers report as their trials end.
// Wall-clock time is used only for the estimate printed here, never in a result.
#include <chrono>
#include <cstddef>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>

namespace graspsim::pipeline {

class Progress {
 public:
  // terminal: redraw a bar (isatty of the stream); label names the run in each line.
  Progress(std::ostream& out, bool terminal, std::string label);

  // total trials of the run, of which `done` already finished earlier (a resumed run), `agreed` of the
  // `compared` ones among them agreeing with the prediction.
  void start(std::size_t total, std::size_t done = 0, std::size_t compared = 0, std::size_t agreed = 0);
  // One trial ended; agrees: nullopt when physics says nothing (a physics failure).
  void trial_done(std::optional<bool> agrees);
  // Ends the bar's line (a terminal); nothing otherwise.
  void finish();

  // "1h02m", "3m20s", "45s".
  static std::string duration_text(double seconds);

 private:
  void print_locked();
  std::ostream& out_;
  bool terminal_;
  std::string label_;
  std::mutex mutex_;
  std::size_t total_ = 0, done_ = 0, done_before_ = 0, compared_ = 0, agreed_ = 0;
  std::size_t last_printed_percent_ = 0;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace graspsim::pipeline
