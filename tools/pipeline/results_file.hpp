#pragma once
// Line files that survive being killed: results.jsonl and timing.jsonl of a batch run. Each line is appended with
// one write() of the whole line, newline included, then flushed to the disk (fdatasync), so a run killed at any
// moment leaves whole lines and at most one partial last line, which reading drops.
#include <string>
#include <vector>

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

}  // namespace graspsim::pipeline
