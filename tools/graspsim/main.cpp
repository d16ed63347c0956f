// graspsim: grasp planning for three-fingered hands and physics validation of the plans.
#include <exception>
#include <iostream>

#include "cli_common.hpp"
#include "objects/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"graspsim: taxonomy-based grasp planning for three-fingered hands, checked in physics"};
  app.require_subcommand(1);
  graspsim::cli::CommandRunner runner;
  graspsim::cli::add_quality_command(app, runner);
  graspsim::cli::add_plan_command(app, runner);
  graspsim::cli::add_robot_command(app, runner);
  graspsim::cli::add_validate_command(app, runner);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "graspsim: error: " << e.what() << "\n";
    return 2;
  }
  try {
    return runner ? runner() : 2;
  } catch (const graspsim::InputError& e) {
    std::cerr << "graspsim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // Not bad input: a broken invariant inside graspsim. Loud, and distinct from the documented statuses.
    std::cerr << "graspsim: internal error: " << e.what() << "\n";
    return 3;
  }
}
