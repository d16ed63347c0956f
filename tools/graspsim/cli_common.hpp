#pragma once
// Shared pieces of the graspsim command line: sub-command registration. Each command parses its flags, calls the
// pipeline (tools/pipeline/) and prints; file input and output are the pipeline's (pipeline/json_io.hpp).
#include <CLI/CLI.hpp>
#include <functional>

#include "pipeline/json_io.hpp"

namespace graspsim::cli {

// A parsed sub-command turns into a runner returning the exit status: 0 ok, 1 a run whose checks failed,
// 2 bad input or usage (thrown as InputError and reported by main).
using CommandRunner = std::function<int()>;

void add_quality_command(CLI::App& app, CommandRunner& runner);
void add_plan_command(CLI::App& app, CommandRunner& runner);
void add_robot_command(CLI::App& app, CommandRunner& runner);
void add_validate_command(CLI::App& app, CommandRunner& runner);
void add_render_command(CLI::App& app, CommandRunner& runner);
void add_run_command(CLI::App& app, CommandRunner& runner);
void add_merge_command(CLI::App& app, CommandRunner& runner);
void add_replay_command(CLI::App& app, CommandRunner& runner);
void add_export_command(CLI::App& app, CommandRunner& runner);

using pipeline::read_text;
using pipeline::write_json;

}  // namespace graspsim::cli
