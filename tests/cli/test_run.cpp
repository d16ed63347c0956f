// graspsim run / merge / replay / export end to end: a run killed with SIGKILL and resumed loses no trial, leaves
// no broken line and ends byte-identical to an uninterrupted run; shards merge into the same; bad input fails one
// scenario alone; expectations decide the exit status; a replay reproduces its record; exports have one row per
// trial.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/command.hpp"
#include "support/run_json.hpp"

namespace {

namespace fs = std::filesystem;
using graspsim::test::read_file;
using graspsim::test::without_timing;
using nlohmann::json;

fs::path scratch_root() {
  static const fs::path root = fs::temp_directory_path() / ("graspsim_run_" + std::to_string(::getpid()));
  return root;
}

graspsim::test::CommandResult graspsim_cmd(const std::string& args) {
  return graspsim::test::run_graspsim(args, scratch_root() / "streams");
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A small hand-only suite: 2 + 3 trials with shortened tests.
class Run : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(scratch_root());
    suite_ = scratch_root() / "suite";
    fs::create_directories(suite_);
    const std::string examples = std::string(GRASPSIM_SOURCE_DIR) + "/objects/examples/";
    std::ofstream(suite_ / "ball.yaml") << "name: ball\nobject: " << examples << "ball.yaml\nmode: floating_hand\n"
                                        << "grasps: 2\nseed: 4\nrejected_fraction: 0.5\n"
                                        << "test: {hold: 0.3, gravity_phase: 0.2}\n";
    std::ofstream(suite_ / "box.yaml") << "name: box\nobject: " << examples << "box.yaml\nmode: floating_hand\n"
                                       << "grasps: 3\nseed: 2\ntest: {hold: 0.3, gravity_phase: 0.2}\n";
    reference_ = scratch_root() / "reference";
    const auto r = graspsim_cmd("run " + suite_.string() + " --jobs 2 --out " + reference_.string());
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(scratch_root()); }
  static fs::path suite_, reference_;
};
fs::path Run::suite_, Run::reference_;

TEST_F(Run, RecordsOneLinePerTrialInCanonicalOrderWithoutWallTimes) {
  const std::vector<std::string> lines = lines_of(read_file(reference_ / "results.jsonl"));
  ASSERT_EQ(lines.size(), 5u);
  const char* ids[] = {"ball/0", "ball/1", "box/0", "box/1", "box/2"};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const json r = json::parse(lines[i]);
    EXPECT_EQ(r["id"], ids[i]);
    EXPECT_FALSE(r.contains("wall_time_s"));
    for (const char* key : {"grasp_parameters", "palm_pose_O", "joints", "object_pose_W", "mode"})
      EXPECT_TRUE(r["rerun"].contains(key)) << key;
    EXPECT_TRUE(r.contains("seed"));
    EXPECT_NE(r["scenario_file"].get<std::string>().find("suite"), std::string::npos);
  }
  EXPECT_EQ(lines_of(read_file(reference_ / "timing.jsonl")).size(), 5u);
  const json summary = json::parse(read_file(reference_ / "summary.json"));
  EXPECT_EQ(summary["trials_planned"], 5);
  EXPECT_EQ(summary["trials_recorded"], 5);
  EXPECT_EQ(summary["scenarios"].size(), 2u);
  EXPECT_EQ(summary["scenarios"][0]["summary"]["trials"], 2);
}

// The summary is built from the records read back: each scenario's execution figures count its records'.
TEST_F(Run, EachScenariosExecutionFiguresCountItsRecords) {
  // trials measured, contacts within, grips with targets, within, unplanned links over the limit, inside at the
  // plan, both
  std::map<std::string, std::array<int, 7>> counted;
  for (const std::string& line : lines_of(read_file(reference_ / "results.jsonl"))) {
    const json r = json::parse(line);
    const json& e = r["observed"]["execution"];
    if (!e.is_object()) continue;
    std::array<int, 7>& c = counted[r["scenario"].get<std::string>()];
    ++c[0];
    c[1] += e["contacts_within_tolerance"].get<bool>();
    c[2] += !e["grip_delivered_ratio"].empty();
    c[3] += e["grip_within_tolerance"].get<bool>();
    const bool over = e["unplanned_force_share"].get<double>() >= 0.2;
    const json& clearance = r["predicted"]["unplanned_clearance_m"];  // null: nothing measurable, +inf
    const bool inside = clearance.is_number() && clearance.get<double>() < 0.0;
    c[4] += over;
    c[5] += inside;
    c[6] += over && inside;
  }
  const json summary = json::parse(read_file(reference_ / "summary.json"));
  int measured = 0;
  for (const json& scenario : summary["scenarios"]) {
    const json& e = scenario["summary"]["execution"];
    const std::array<int, 7> c = counted[scenario["scenario"].get<std::string>()];
    EXPECT_EQ(e["trials"], c[0]) << scenario["scenario"];
    EXPECT_EQ(e["contacts_within_tolerance"], c[1]);
    EXPECT_EQ(e["grips_with_targets"], c[2]);
    EXPECT_EQ(e["grips_within_tolerance"], c[3]);
    EXPECT_EQ(e["unplanned_force_share_limit"], 0.2);
    EXPECT_EQ(e["unplanned_over_limit"], c[4]);
    EXPECT_EQ(e["unplanned_inside_at_plan"], c[5]);
    EXPECT_EQ(e["unplanned_over_limit_inside_at_plan"], c[6]);
    if (c[0] > 0) {
      EXPECT_TRUE(e["median_unplanned_force_share"].is_number());
    }
    measured += c[0];
  }
  EXPECT_GT(measured, 0);
}

TEST_F(Run, KilledAndResumedLosesNothingAndEndsIdentical) {
  const fs::path out = scratch_root() / "killed";
  const fs::path results = out / "results.jsonl";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    const std::string suite = suite_.string(), out_text = out.string();
    ::execl(GRASPSIM_BINARY, GRASPSIM_BINARY, "run", suite.c_str(), "--jobs", "1", "--out", out_text.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it once two trials are recorded (one at a time, so three are still to come).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  bool exited = false;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(results) && lines_of(read_file(results)).size() >= 2) break;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_FALSE(exited) << "the run ended before it could be killed";
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const std::string killed = read_file(results);
  ASSERT_FALSE(killed.empty());
  EXPECT_EQ(killed.back(), '\n') << "a broken last line";
  const std::vector<std::string> finished = lines_of(killed);
  EXPECT_GE(finished.size(), 2u);
  EXPECT_LT(finished.size(), 5u);
  for (const std::string& line : finished) EXPECT_TRUE(json::accept(line)) << line;

  // Without --resume the folder is refused (nothing there is touched).
  const auto refused = graspsim_cmd("run " + suite_.string() + " --out " + out.string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("--resume"), std::string::npos) << refused.err;
  EXPECT_EQ(read_file(results), killed);

  const auto resumed = graspsim_cmd("run " + suite_.string() + " --resume --jobs 2 --out " + out.string());
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const std::string final_text = read_file(results);
  EXPECT_EQ(final_text, read_file(reference_ / "results.jsonl"));
  for (const std::string& line : finished) EXPECT_NE(final_text.find(line + "\n"), std::string::npos);
  const json summary = json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(summary["timing"]["trials_run_now"], 5 - static_cast<int>(finished.size()));
  EXPECT_EQ(without_timing(summary), without_timing(json::parse(read_file(reference_ / "summary.json"))));
}

TEST_F(Run, APartialLastLineIsDroppedOnResume) {
  const fs::path out = scratch_root() / "partial";
  fs::create_directories(out);
  fs::copy_file(reference_ / "run.json", out / "run.json");
  const std::vector<std::string> lines = lines_of(read_file(reference_ / "results.jsonl"));
  std::ofstream(out / "results.jsonl") << lines[0] << "\n" << lines[1].substr(0, lines[1].size() / 2);
  const auto r = graspsim_cmd("run " + suite_.string() + " --resume --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_file(out / "results.jsonl"), read_file(reference_ / "results.jsonl"));
}

TEST_F(Run, ShardsMergeIntoTheSingleMachineRun) {
  std::string dirs;
  for (int k = 1; k <= 3; ++k) {
    const fs::path out = scratch_root() / ("shard" + std::to_string(k));
    const auto r = graspsim_cmd("run " + suite_.string() + " --shard " + std::to_string(k) + "/3 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_LE(lines_of(read_file(out / "results.jsonl")).size(), 2u);
    dirs += " " + out.string();
  }
  const fs::path merged = scratch_root() / "merged";
  const auto r = graspsim_cmd("merge" + dirs + " --out " + merged.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_file(merged / "results.jsonl"), read_file(reference_ / "results.jsonl"));
  EXPECT_EQ(without_timing(json::parse(read_file(merged / "summary.json"))),
            without_timing(json::parse(read_file(reference_ / "summary.json"))));
  // Two of three shards: trials are missing, and the merge says so.
  const fs::path half = scratch_root() / "half";
  const auto missing = graspsim_cmd("merge " + (scratch_root() / "shard1").string() + " " +
                                    (scratch_root() / "shard2").string() + " --out " + half.string());
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("have no record"), std::string::npos) << missing.err;
  EXPECT_EQ(graspsim_cmd("run " + suite_.string() + " --shard 4/3 --out " + (scratch_root() / "bad").string()).status, 2);
}

TEST_F(Run, ReplayReproducesTheRecord) {
  const auto r = graspsim_cmd("replay " + reference_.string() + " --trial box/1");
  ASSERT_EQ(r.status, 0) << r.err;
  const json out = json::parse(r.out);
  EXPECT_TRUE(out["identical"].get<bool>());
  EXPECT_EQ(out["record"].dump(), lines_of(read_file(reference_ / "results.jsonl"))[3]);
  EXPECT_EQ(graspsim_cmd("replay " + reference_.string() + " --trial box/9").status, 2);
  // A record that physics does not reproduce (its step count altered): status 1 and the difference named.
  const fs::path altered = scratch_root() / "altered";
  fs::create_directories(altered);
  fs::copy_file(reference_ / "run.json", altered / "run.json");
  std::vector<std::string> lines = lines_of(read_file(reference_ / "results.jsonl"));
  const std::size_t at = lines[3].find("\"steps\":");
  ASSERT_NE(at, std::string::npos);
  std::string changed = lines[3].substr(0, at + 8);  // built piecewise: GCC 12 warns falsely (-Wrestrict) on insert
  changed.push_back('9');
  changed.append(lines[3], at + 8);
  lines[3] = changed;
  std::ofstream text(altered / "results.jsonl");
  for (const std::string& line : lines) text << line << "\n";
  text.close();
  const auto differs = graspsim_cmd("replay " + altered.string() + " --trial box/1");
  EXPECT_EQ(differs.status, 1) << differs.err;
  const json diff = json::parse(differs.out);
  EXPECT_FALSE(diff["identical"].get<bool>());
  ASSERT_EQ(diff["differences"].size(), 1u) << diff["differences"].dump();
  EXPECT_EQ(diff["differences"][0]["path"], "/steps");
}

TEST_F(Run, ExportsOneRowPerTrial) {
  const fs::path csv = scratch_root() / "t.csv", h5 = scratch_root() / "t.h5";
  ASSERT_EQ(graspsim_cmd("export " + reference_.string() + " --format csv --out " + csv.string()).status, 0);
  const std::vector<std::string> rows = lines_of(read_file(csv));
  ASSERT_EQ(rows.size(), 6u);
  for (const char* column : {"id,", ",J,", ",outcome,", ",palm_O_px,", ",object_W_qw,", ",c0_px,", ",c2_nz,", ",param_angle,"})
    EXPECT_NE(rows[0].find(column), std::string::npos) << column;
  EXPECT_EQ(rows[1].substr(0, 7), "ball/0,");
  ASSERT_EQ(graspsim_cmd("export " + reference_.string() + " --format hdf5 --out " + h5.string()).status, 0);
  EXPECT_EQ(read_file(h5).substr(0, 8), std::string("\x89HDF\r\n\x1a\n", 8));
  EXPECT_EQ(graspsim_cmd("export " + reference_.string() + " --format xls").status, 2);
}

TEST_F(Run, BadInputFailsItsScenarioAloneAndExpectationsDecideTheStatus) {
  const fs::path suite = scratch_root() / "mixed";
  fs::create_directories(suite);
  const std::string examples = std::string(GRASPSIM_SOURCE_DIR) + "/objects/examples/";
  std::ofstream(suite / "good.yaml") << "object: " << examples << "ball.yaml\nmode: floating_hand\ngrasps: 1\n"
                                     << "test: {hold: 0.3, gravity_phase: 0.2}\nexpect: {found: [spherical]}\n";
  std::ofstream(suite / "missing.yaml") << "object: " << (suite / "nothing.stl").string() << "\n";
  std::ofstream(suite / "typo.yaml") << "object: " << examples << "ball.yaml\ngrasp: 2\n";
  const fs::path out = scratch_root() / "mixed_out";
  const auto r = graspsim_cmd("run " + suite.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("nothing.stl"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("typo.yaml:2: unknown key 'grasp'"), std::string::npos) << r.err;
  EXPECT_EQ(lines_of(read_file(out / "results.jsonl")).size(), 1u);
  const json summary = json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(summary["scenarios_with_input_errors"], 2);
  EXPECT_EQ(summary["scenarios_passed"], 1);

  // An expectation not met: status 1, the scenario and the expectation named.
  std::ofstream(suite / "strict.yaml") << "name: strict\nobject: " << examples << "ball.yaml\nmode: floating_hand\n"
                                       << "grasps: 1\ntest: {hold: 0.3, gravity_phase: 0.2}\n"
                                       << "expect: {min_j: 1000000, found: [spherical]}\n";
  // A scenario that plans no trial (the cone's palm-supported pinch is out of the arm's reach) fails too.
  std::ofstream(suite / "unreachable.yaml") << "name: unreachable\nobject: " << examples << "cone.yaml\n"
                                            << "types: [palm_supported_pinch]\ngrasps: 1\n";
  const auto strict = graspsim_cmd("run " + (suite / "strict.yaml").string() + " " + (suite / "good.yaml").string() +
                                   " " + (suite / "unreachable.yaml").string() + " --out " +
                                   (scratch_root() / "strict_out").string());
  EXPECT_EQ(strict.status, 1) << strict.err;
  EXPECT_NE(strict.err.find("scenario strict failed: expectation 'min_j"), std::string::npos)
      << strict.err;
  EXPECT_NE(strict.err.find("scenario unreachable failed: no trial ran"), std::string::npos) << strict.err;
  EXPECT_EQ(strict.err.find("scenario good failed"), std::string::npos) << strict.err;
  // --out is checked before any work.
  std::ofstream(scratch_root() / "a_file") << "x";
  const auto bad_out = graspsim_cmd("run " + suite.string() + " --out " + (scratch_root() / "a_file" / "x").string());
  EXPECT_EQ(bad_out.status, 2);
  EXPECT_EQ(bad_out.err.find("run:"), std::string::npos) << "trials ran before --out was checked";
}

}  // namespace
