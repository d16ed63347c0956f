// The bad-input battery: every malformed file under tests/cli/bad_inputs/<format>/ goes through the graspsim
// executable as a user would give it. Each must end with status 2 (bad input, never 3: an internal error is a
// bug), a "graspsim: error:" message naming the file, and no sanitizer report (the battery also runs in the
// ASan + UBSan build).
//
// Formats and the command each file is given to:
//   quality/   graspsim quality FILE
//   object/    graspsim plan FILE          (object YAML)
//   mesh/      graspsim plan FILE          (OBJ, STL, PLY through assimp)
//   robot/     graspsim robot FILE         (robot description YAML; files point at the shipped URDF)
//   urdf/      graspsim robot DESC         (DESC: the shipped description with its 'urdf' key set to FILE)
//   scenario/  graspsim validate FILE --out DIR
//   results/   graspsim export RUN --format csv   (RUN: a folder named after FILE, FILE as its results.jsonl)
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/command.hpp"

namespace {

namespace fs = std::filesystem;
using graspsim::test::CommandResult;

const fs::path kBattery = fs::path(GRASPSIM_SOURCE_DIR) / "tests/cli/bad_inputs";

std::vector<fs::path> battery_files() {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::recursive_directory_iterator(kBattery, ec))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class BadInput : public ::testing::TestWithParam<fs::path> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("graspsim_bad_input_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The command line that hands `file` to graspsim where its format is expected.
  std::string arguments(const fs::path& file) const {
    const std::string format = file.parent_path().filename().string();
    const std::string quoted = graspsim::test::shell_quote(file.string());
    if (format == "quality") return "quality" + quoted;
    if (format == "object" || format == "mesh") return "plan" + quoted;
    if (format == "robot") return "robot" + quoted;
    if (format == "scenario") return "validate" + quoted + "--out" + graspsim::test::shell_quote((dir_ / "out").string());
    if (format == "results") {
      const fs::path run = dir_ / file.filename();
      fs::create_directories(run);
      fs::copy_file(file, run / "results.jsonl");
      return "export" + graspsim::test::shell_quote(run.string()) + "--format csv --out" +
             graspsim::test::shell_quote((dir_ / "table.csv").string());
    }
    if (format == "urdf") {
      const fs::path shipped = fs::path(GRASPSIM_SOURCE_DIR) / "robots/graspsim_arm_hand/graspsim_arm_hand.yaml";
      std::string description = graspsim::test::read_file(shipped);
      const std::string key = "urdf: graspsim_arm_hand.urdf";
      const std::size_t at = description.find(key);
      if (at == std::string::npos) return "";
      description.replace(at, key.size(), "urdf: " + file.string());
      const fs::path written = dir_ / "description.yaml";
      std::ofstream(written) << description;
      return "robot" + graspsim::test::shell_quote(written.string());
    }
    return "";
  }

  fs::path dir_;
};

TEST(BadInputBattery, HoldsAtLeastFiftyFilesInEveryFormat) {
  const std::vector<fs::path> files = battery_files();
  EXPECT_GE(files.size(), 50u);
  for (const std::string format : {"quality", "object", "mesh", "robot", "urdf", "scenario", "results"}) {
    const auto count = std::count_if(files.begin(), files.end(),
                                     [&](const fs::path& f) { return f.parent_path().filename() == format; });
    EXPECT_GE(count, 5) << format;
  }
}

TEST_P(BadInput, EndsWithStatusTwoAndAMessageNamingTheFile) {
  const fs::path& file = GetParam();
  const std::string args = arguments(file);
  ASSERT_FALSE(args.empty()) << "no command for " << file;
  const CommandResult r = graspsim::test::run_graspsim(args, dir_ / "run");
  EXPECT_EQ(r.status, 2) << file << "\n" << r.err;
  EXPECT_TRUE(has(r.err, "graspsim: error: ")) << r.err;
  EXPECT_TRUE(has(r.err, file.filename().string())) << "the message does not name the file:\n" << r.err;
  EXPECT_FALSE(has(r.err, "internal error")) << r.err;
  EXPECT_FALSE(has(r.err, "ERROR: AddressSanitizer")) << r.err;
  EXPECT_FALSE(has(r.err, "runtime error:")) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out")) << "bad input, yet an output folder was made";
}

// merge and replay read results files as export does: a bad record fails them before any planning, naming the
// file and the line.
TEST(BadResultsFile, FailsMergeAndReplayNamingTheLine) {
  const fs::path dir = fs::temp_directory_path() / ("graspsim_bad_results_" + std::to_string(::getpid()));
  const fs::path run = dir / "shard";
  fs::create_directories(run);
  std::ofstream(run / "run.json") << R"({"floating_hand":false,"scenario_files":[],"shard":"1/1"})";
  fs::copy_file(kBattery / "results/second_line_cut_short.jsonl", run / "results.jsonl");
  const std::string results = (run / "results.jsonl").string();
  const CommandResult merged = graspsim::test::run_graspsim(
      "merge" + graspsim::test::shell_quote(run.string()) + "--out" + graspsim::test::shell_quote((dir / "merged").string()),
      dir / "cwd");
  EXPECT_EQ(merged.status, 2) << merged.err;
  EXPECT_TRUE(has(merged.err, results + ":2: not a trial record")) << merged.err;
  EXPECT_FALSE(fs::exists(dir / "merged"));
  const CommandResult replayed =
      graspsim::test::run_graspsim("replay" + graspsim::test::shell_quote(run.string()) + "--trial s/0", dir / "cwd");
  EXPECT_EQ(replayed.status, 2) << replayed.err;
  EXPECT_TRUE(has(replayed.err, results + ":2: not a trial record")) << replayed.err;
  fs::remove_all(dir);
}

std::string test_name(const ::testing::TestParamInfo<fs::path>& info) {
  std::string name = info.param.parent_path().filename().string() + "_" + info.param.filename().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Files, BadInput, ::testing::ValuesIn(battery_files()), test_name);

}  // namespace
