// PLACEHOLDER until the 'quality' sub-command lands: registers it and reports that it is unavailable.
#include "cli_common.hpp"
#include "objects/error.hpp"

namespace graspsim::cli {

void add_quality_command(CLI::App& app, CommandRunner& runner) {
  CLI::App* cmd = app.add_subcommand("quality", "(not available yet)");
  cmd->allow_extras();
  cmd->callback([&runner] { runner = [] () -> int { throw InputError("", "the 'quality' command is not available yet"); }; });
}

}  // namespace graspsim::cli
