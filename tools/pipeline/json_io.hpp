#pragma once
// Reading inputs and writing outputs: whole files, JSON parsed with line numbers in its errors, and atomic
// writes (a temporary file renamed into place, so a failed run never leaves a half-written or truncated file).
// Deterministic: JSON is written with nlohmann's dump(2) (keys sorted, shortest round-trip numbers) and a
// trailing newline.
#include <nlohmann/json.hpp>
#include <string>

namespace graspsim::pipeline {

// Whole contents of a file; "-" reads standard input. Throws InputError(path, ...) if it cannot be read.
std::string read_text(const std::string& path);

// Parses JSON text; a syntax error becomes InputError(path, "...", line).
nlohmann::json parse_json(const std::string& text, const std::string& path);

// Writes JSON (pretty, newline-terminated) to standard output when out_path is empty, else atomically to out_path.
void write_json(const nlohmann::json& value, const std::string& out_path);

// Writes text atomically (temporary file + rename). Throws InputError(path, ...) on failure.
void write_text_atomically(const std::string& path, const std::string& text);

// Checks, before any work, that an output can be written, so that a long run does not fail at its end:
// check_output_file: `path` ("" = standard output) is not a folder and its folder exists and is writable;
// check_output_folder: `dir` is a writable folder, or can be created (its nearest existing ancestor is a
// writable folder). Throw InputError(path, ...) naming the flag `flag`; nothing is created or written.
void check_output_file(const std::string& path, const std::string& flag);
void check_output_folder(const std::string& dir, const std::string& flag);

}  // namespace graspsim::pipeline
