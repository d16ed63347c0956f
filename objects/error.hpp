#pragma once
// Errors for bad input. Every loader throws InputError naming the file (and line where known); the command line
// prints "graspsim: error: <file>[:<line>]: <what>" and exits with status 2. Outcomes such as "no force-closure
// grasp found" or "dropped" are values in results, never errors.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace graspsim {

class InputError : public std::runtime_error {
 public:
  // file: the offending file ("-" for stdin, "" when no file is involved, e.g. a bad flag).
  // line: 1-based line number, 0 when unknown.
  InputError(std::string file, std::string what, int line = 0)
      : std::runtime_error(format(file, what, line)), file_(std::move(file)), line_(line), detail_(std::move(what)) {}

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  // The message without the file and line prefix.
  const std::string& detail() const noexcept { return detail_; }

 private:
  static std::string format(const std::string& file, const std::string& what, int line) {
    if (file.empty()) return what;
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on the chained operator+ form.
    std::string message = file;
    if (line > 0) message.append(":").append(std::to_string(line));
    message.append(": ").append(what);
    return message;
  }
  std::string file_;
  int line_;
  std::string detail_;
};

// A folder named where a file is expected is bad input; left to the readers it fails oddly (an ifstream opens a
// folder and reports an enormous size).
inline void reject_folder(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "is a folder, not a file");
}

}  // namespace graspsim
