// Line files that survive a kill: whole lines appended, a partial last line dropped (and cut off on request).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "objects/error.hpp"
#include "pipeline/results_file.hpp"

namespace graspsim::pipeline {
namespace {

namespace fs = std::filesystem;

fs::path scratch_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("graspsim_results_file_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ResultsFile, AppendedLinesAreReadBackWhole) {
  const fs::path path = scratch_file("append.jsonl");
  fs::remove(path);
  {
    LineAppender out(path.string());
    out.append("{\"a\":1}");
    out.append("{\"b\":2}");
  }
  LineAppender(path.string()).append("{\"c\":3}");  // reopened: appends, never truncates
  EXPECT_EQ(contents(path), "{\"a\":1}\n{\"b\":2}\n{\"c\":3}\n");
  EXPECT_EQ(read_whole_lines(path.string(), false), (std::vector<std::string>{"{\"a\":1}", "{\"b\":2}", "{\"c\":3}"}));
}

TEST(ResultsFile, APartialLastLineIsDroppedAndCutOffOnRequest) {
  const fs::path path = scratch_file("partial.jsonl");
  std::ofstream(path, std::ios::binary) << "one\n\ntwo\nthr";
  EXPECT_EQ(read_whole_lines(path.string(), false), (std::vector<std::string>{"one", "two"}));
  EXPECT_EQ(contents(path), "one\n\ntwo\nthr");  // left alone
  EXPECT_EQ(read_whole_lines(path.string(), true), (std::vector<std::string>{"one", "two"}));
  EXPECT_EQ(contents(path), "one\n\ntwo\n");
  LineAppender(path.string()).append("three");
  EXPECT_EQ(read_whole_lines(path.string(), false), (std::vector<std::string>{"one", "two", "three"}));
}

TEST(ResultsFile, AMissingFileHasNoLinesAndAnUnwritableOneIsBadInput) {
  EXPECT_TRUE(read_whole_lines(scratch_file("absent.jsonl").string(), true).empty());
  EXPECT_THROW(LineAppender("/nonexistent-folder/results.jsonl"), InputError);
}

}  // namespace
}  // namespace graspsim::pipeline
