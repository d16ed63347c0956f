// PLACEHOLDER until the 'plan' sub-command lands: registers it and reports that it is unavailable.
#include "cli_common.hpp"
#include "objects/error.hpp"

namespace graspsim::cli {

void add_plan_command(CLI::App& app, CommandRunner& runner) {
  CLI::App* cmd = app.add_subcommand("plan", "(not available yet)");
  cmd->allow_extras();
  cmd->callback([&runner] { runner = [] () -> int { throw InputError("", "the 'plan' command is not available yet"); }; });
}

}  // namespace graspsim::cli
