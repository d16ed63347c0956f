#pragma once
// Shared pieces of the graspsim command line: sub-command registration, input reading, JSON output.
#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

namespace graspsim::cli {

// A parsed sub-command turns into a runner returning the exit status: 0 ok, 1 a run whose checks failed,
// 2 bad input or usage (thrown as InputError and reported by main).
using CommandRunner = std::function<int()>;

void add_quality_command(CLI::App& app, CommandRunner& runner);
void add_plan_command(CLI::App& app, CommandRunner& runner);
void add_robot_command(CLI::App& app, CommandRunner& runner);
void add_validate_command(CLI::App& app, CommandRunner& runner);

// Whole contents of a file; "-" reads standard input. Throws InputError(path, ...) if it cannot be read.
std::string read_text(const std::string& path);

// Parses JSON text; a syntax error becomes InputError(path, "...", line).
nlohmann::json parse_json(const std::string& text, const std::string& path);

// Writes JSON (pretty, newline-terminated) to standard output when out_path is empty, else to out_path through
// a temporary file renamed into place, so a failed run never leaves a half-written or truncated file.
void write_json(const nlohmann::json& value, const std::string& out_path);

// Writes text atomically (temporary file + rename). Throws InputError(path, ...) on failure.
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace graspsim::cli
