// graspsim: grasp planning for three-fingered hands and physics validation of the plans.
#include <Eigen/Core>
#include <algorithm>
#include <cctype>
#include <exception>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli_common.hpp"
#include "objects/error.hpp"
#include "version_info.hpp"

namespace {

// Levenshtein distance, for suggesting the name a typo meant.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The closest name, if close enough to be a typo (a few edits, or one name a prefix of the other: --output).
std::optional<std::string> closest(const std::string& word, const std::vector<std::string>& names) {
  auto bare = [](std::string_view s) { return s.substr(std::min(s.find_first_not_of('-'), s.size())); };
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const std::string& name : names) {
    const std::size_t d = edit_distance(bare(word), bare(name));
    if (!best || d < best_distance) best = name, best_distance = d;
  }
  if (!best) return std::nullopt;
  const std::string_view w = bare(word), b = bare(*best);
  const bool prefix = !w.empty() && !b.empty() && (w.starts_with(b) || b.starts_with(w));
  if (best_distance <= std::max<std::size_t>(2, w.size() / 3) || prefix) return best;
  return std::nullopt;
}

std::string suggestion(const std::string& kind, const std::string& word, const std::vector<std::string>& names) {
  std::string message = "unknown " + kind + " '" + word + "'";
  if (const auto near = closest(word, names)) return message + "; did you mean '" + *near + "'?";
  message += "; expected one of:";
  for (const std::string& name : names) message += " " + name;
  return message;
}

std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* option : app.get_options()) {
    for (const std::string& n : option->get_lnames()) names.push_back("--" + n);
    for (const std::string& n : option->get_snames()) names.push_back("-" + n);
  }
  return names;
}

// A flag or command name graspsim does not know, with a suggestion; empty when every name is known. Run before
// CLI11, whose messages for these ("A subcommand is required", "--out is required", "arguments were not
// expected") do not name the typo.
std::string unknown_name(CLI::App& app, int argc, char** argv) {
  CLI::App* scope = &app;
  bool command_seen = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;  // the rest are values
    const bool long_flag = arg.starts_with("--");
    // "-1" is a value, "-" standard input; "-h" a short flag.
    const bool short_flag =
        !long_flag && arg.size() == 2 && arg[0] == '-' && std::isalpha(static_cast<unsigned char>(arg[1]));
    if (long_flag || short_flag) {
      const std::string name = arg.substr(0, arg.find('='));
      const std::vector<std::string> names = option_names(*scope);
      if (std::find(names.begin(), names.end(), name) == names.end()) return suggestion("option", name, names);
      continue;
    }
    if (command_seen) continue;  // a value or a positional argument
    // The first word that is not a flag (top-level flags take no values) names the command.
    command_seen = true;
    std::vector<std::string> commands;
    for (const CLI::App* sub : app.get_subcommands({})) commands.push_back(sub->get_name());
    if (std::find(commands.begin(), commands.end(), arg) == commands.end()) return suggestion("command", arg, commands);
    scope = app.get_subcommand(arg);
  }
  return {};
}

void print_version() {
  std::cout << "graspsim " << GRASPSIM_VERSION << " (git " << GRASPSIM_GIT_REVISION << ")\n"
            << "  Eigen " << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION << "\n"
            << "  Bullet " << GRASPSIM_BULLET_VERSION << "\n"
            << "  assimp " << GRASPSIM_ASSIMP_VERSION << "\n"
            << "  Embree " << GRASPSIM_EMBREE_VERSION << "\n"
            << "  yaml-cpp " << GRASPSIM_YAML_CPP_VERSION << "\n"
            << "  nlohmann-json " << NLOHMANN_JSON_VERSION_MAJOR << "." << NLOHMANN_JSON_VERSION_MINOR << "."
            << NLOHMANN_JSON_VERSION_PATCH << "\n"
            << "  CLI11 " << CLI11_VERSION << "\n"
            << "  Qhull " << GRASPSIM_QHULL_VERSION << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"graspsim: taxonomy-based grasp planning for three-fingered hands, checked in physics"};
  app.require_subcommand(1);
  bool version = false;
  app.add_flag("--version", version, "print graspsim's version, git revision and library versions, and exit");
  graspsim::cli::CommandRunner runner;
  graspsim::cli::add_quality_command(app, runner);
  graspsim::cli::add_plan_command(app, runner);
  graspsim::cli::add_robot_command(app, runner);
  graspsim::cli::add_validate_command(app, runner);
  graspsim::cli::add_render_command(app, runner);
  graspsim::cli::add_run_command(app, runner);
  graspsim::cli::add_merge_command(app, runner);
  graspsim::cli::add_replay_command(app, runner);
  graspsim::cli::add_export_command(app, runner);

  // --version alone needs no command (CLI11 would ask for one).
  if (argc == 2 && std::string_view(argv[1]) == "--version") {
    print_version();
    return 0;
  }
  if (const std::string unknown = unknown_name(app, argc, argv); !unknown.empty()) {
    std::cerr << "graspsim: error: " << unknown << "\n";
    return 2;
  }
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
  if (version) {
    print_version();
    return 0;
  }
  if (!runner) {
    std::cerr << "graspsim: error: no command given (graspsim --help lists them)\n";
    return 2;
  }
  try {
    return runner();
  } catch (const graspsim::InputError& e) {
    std::cerr << "graspsim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // Not bad input: a broken invariant inside graspsim. Loud, and distinct from the documented statuses.
    std::cerr << "graspsim: internal error: " << e.what() << "\n";
    return 3;
  }
}
