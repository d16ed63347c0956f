// Line files that survive a kill: whole lines appended, a partial last line dropped (and cut off on request).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

// The keys merge, replay, summaries and export read back, and nothing else.
const std::string kMinimalRecord =
    R"({"agrees":null,"observed":{"drop_reason":null,"drop_time_s":null,"held_after_gravity":true,)"
    R"("held_after_lift":true,"held_after_shake":false,"max_penetration_m":null,"object_lift_m":0.1,)"
    R"("rotation_deg":null,"slip_m":null},"scenario":"box","scenario_file":"box.yaml","sim_time_s":2.5,)"
    R"("steps":2500,"trial":3})";

TEST(ResultsFile, RecordsAreReadBackWithTheirKeyAndLineAsWritten) {
  const fs::path path = scratch_file("records.jsonl");
  std::ofstream(path, std::ios::binary) << "\n" << kMinimalRecord << "\n";
  const std::vector<ResultsRecord> records = read_results_records(path.string(), false);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].scenario, "box");
  EXPECT_EQ(records[0].trial, 3u);
  EXPECT_EQ(records[0].line, kMinimalRecord);
  EXPECT_EQ(records[0].line_number, 2);
}

// Each wrong record names its line counted in the file, blank lines included.
TEST(ResultsFile, ABadRecordIsBadInputAtItsLine) {
  const fs::path path = scratch_file("bad_records.jsonl");
  auto line_of_error = [&](const std::string& second_line) {
    std::ofstream(path, std::ios::binary) << kMinimalRecord << "\n\n" << second_line << "\n";
    try {
      read_results_records(path.string(), false);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path.string());
      return e.line();
    }
    return 0;
  };
  auto replaced = [](const std::string& from, const std::string& to) {
    std::string record = kMinimalRecord;
    record.replace(record.find(from), from.size(), to);
    return record;
  };
  EXPECT_EQ(line_of_error("not json"), 3);
  EXPECT_EQ(line_of_error("[1]"), 3);
  EXPECT_EQ(line_of_error(replaced(R"("trial":3)", R"("trial":-3)")), 3);
  EXPECT_EQ(line_of_error(replaced(R"("trial":3)", R"("trial":1e300)")), 3);
  EXPECT_EQ(line_of_error(replaced(R"("steps":2500)", R"("steps":2.5e30)")), 3);
  EXPECT_EQ(line_of_error(replaced(R"("agrees":null)", R"("agrees":"yes")")), 3);
  EXPECT_EQ(line_of_error(replaced(R"("scenario":"box")", R"("scenario":1)")), 3);
  EXPECT_EQ(line_of_error(replaced(R"("held_after_shake":false)", R"("held_after_shake":0)")), 3);
  EXPECT_EQ(line_of_error(replaced(R"("sim_time_s":2.5)", R"("sim_time_s":1e400)")), 3);
  EXPECT_EQ(line_of_error(kMinimalRecord), 0);
}

// What a summary counts of a trial's execution and breakaway probes comes back from its record; a record without
// them (the minimal one) has none, and a wrong type is bad input.
TEST(ResultsFile, ExecutionAndBreakawayAreReadBackFromTheRecord) {
  nlohmann::json record = nlohmann::json::parse(kMinimalRecord);
  EXPECT_FALSE(execution_from_json(record).measured);
  EXPECT_TRUE(trial_run_from_json(record).result.breakaway.empty());
  record["observed"]["execution"] = nlohmann::json::parse(
      R"({"planned_distance_m":[0.002,null],"max_planned_distance_m":null,"contacts_within_tolerance":false,)"
      R"("unplanned_links":["f1_proximal_link"],"unplanned_force_share":0.25,"total_normal_force_n":12.0,)"
      R"("resisted_scale":[1.5,2.5],"min_resisted_scale":1.5,"grip_delivered_ratio":[0.95,0.6],)"
      R"("min_grip_delivered_ratio":0.6,"grip_within_tolerance":false})");
  record["observed"]["breakaway"] = nlohmann::json::parse(
      R"([{"direction_palm":[0,0,-1],"breakaway_weights":2.25,"gave_way":true,"predicted_scale":2.0}])");
  const ExecutionReport e = execution_from_json(record);
  EXPECT_TRUE(e.measured);
  ASSERT_EQ(e.planned_distance_m.size(), 2u);
  EXPECT_EQ(e.planned_distance_m[0], 0.002);
  EXPECT_TRUE(std::isinf(e.planned_distance_m[1]));  // its finger touched nothing
  EXPECT_EQ(e.unplanned_links, std::vector<std::string>{"f1_proximal_link"});
  EXPECT_EQ(e.unplanned_force_share, 0.25);
  EXPECT_EQ(e.min_resisted_scale, 1.5);
  EXPECT_EQ(e.grip_delivered_ratio, (std::vector<double>{0.95, 0.6}));
  EXPECT_EQ(e.min_grip_delivered_ratio, 0.6);
  EXPECT_FALSE(e.grip_within_tolerance);
  const TrialRun run = trial_run_from_json(record);
  ASSERT_EQ(run.result.breakaway.size(), 1u);
  EXPECT_EQ(run.result.breakaway[0].direction_P, Eigen::Vector3d(0, 0, -1));
  EXPECT_EQ(run.result.breakaway[0].breakaway_weights, 2.25);
  EXPECT_TRUE(run.result.breakaway[0].gave_way);

  const fs::path path = scratch_file("execution_records.jsonl");
  record["observed"]["execution"]["unplanned_force_share"] = "a quarter";
  std::ofstream(path, std::ios::binary) << record.dump() << "\n";
  EXPECT_THROW(read_results_records(path.string(), false), InputError);
}

}  // namespace
}  // namespace graspsim::pipeline
