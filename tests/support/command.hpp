#pragma once
// Running the graspsim executable from tests, as a user would: arguments through the shell, standard output,
// standard error and the exit status captured. Shared by every command-line test.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace graspsim::test {

struct CommandResult {
  int status = -1;  // exit status; -1 if the process did not exit normally
  std::string out, err;
};

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// ' text ' quoted for the shell, with spaces around it (built piecewise: GCC 12 warns falsely, -Wrestrict, on
// chained operator+ here).
inline std::string shell_quote(const std::string& text) {
  std::string out = " '";
  out.append(text).append("' ");
  return out;
}

// Runs `graspsim ARGS` (ARGS as the shell sees them) with stdin_text on standard input; scratch is a folder for
// the captured streams.
inline CommandResult run_graspsim(const std::string& args, const std::filesystem::path& scratch,
                                  const std::string& stdin_text = "") {
  std::filesystem::create_directories(scratch);
  const std::filesystem::path in = scratch / "stdin.txt", out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  std::ofstream(in, std::ios::binary) << stdin_text;
  std::string command = shell_quote(GRASPSIM_BINARY);
  command.append(args).append(" <").append(shell_quote(in.string()));
  command.append(" >").append(shell_quote(out.string())).append(" 2>").append(shell_quote(err.string()));
  const int raw = std::system(command.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

}  // namespace graspsim::test
