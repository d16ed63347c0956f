// PLACEHOLDER until the 'robot' sub-command lands: registers it and reports that it is unavailable.
#include "cli_common.hpp"
#include "objects/error.hpp"

namespace graspsim::cli {

void add_robot_command(CLI::App& app, CommandRunner& runner) {
  CLI::App* cmd = app.add_subcommand("robot", "(not available yet)");
  cmd->allow_extras();
  cmd->callback([&runner] { runner = [] () -> int { throw InputError("", "the 'robot' command is not available yet"); }; });
}

}  // namespace graspsim::cli
