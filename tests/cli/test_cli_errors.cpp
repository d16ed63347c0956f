// Bad input as a new user gives it, on every command: status 2 and a message naming the file and what is wrong
// (status 3 is for bugs only); typos get a suggestion; every non-zero status says why on standard error.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/command.hpp"

namespace {

namespace fs = std::filesystem;
using graspsim::test::CommandResult;
using graspsim::test::read_file;
std::string q(const std::string& text) { return graspsim::test::shell_quote(text); }

class CliErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("graspsim_cli_errors_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_ / "locked", fs::perms::owner_all, ec);
    fs::remove_all(dir_);
  }
  CommandResult run(const std::string& args) { return graspsim::test::run_graspsim(args, dir_ / "run"); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  static std::string source(const std::string& relative) { return std::string(GRASPSIM_SOURCE_DIR) + "/" + relative; }
  static bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

  fs::path dir_;
};

const std::string kBox = "objects/examples/box.yaml";
const std::string kRobot = "robots/graspsim_arm_hand/graspsim_arm_hand.yaml";
const std::string kUrdf = "robots/graspsim_arm_hand/graspsim_arm_hand.urdf";

TEST_F(CliErrors, NumberTooLargeForADoubleNamesTheFileAndLine) {
  const std::string file = write("huge.json", "{\"wrenches\": [\n  [1e400, 0, 0, 0, 0, 0]\n]}\n");
  const CommandResult r = run("quality" + q(file));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(has(r.err, "graspsim: error: " + file + ":2: number overflow")) << r.err;
  EXPECT_FALSE(has(r.err, "internal error")) << r.err;
}

TEST_F(CliErrors, AFolderWhereAFileIsExpected) {
  const std::string folder = (dir_ / "folder").string();
  fs::create_directories(folder);
  for (const std::string& args :
       {"quality" + q(folder), "plan" + q(folder), "robot" + q(folder),
        "validate" + q(folder) + "--out" + q((dir_ / "out").string()),
        "plan" + q(source(kBox)) + "--taxonomy" + q(folder), "plan" + q(source(kBox)) + "--robot" + q(folder),
        "validate" + q(source(kBox)) + "--robot" + q(folder) + "--out" + q((dir_ / "out").string())}) {
    const CommandResult r = run(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_TRUE(has(r.err, "graspsim: error: " + folder + ": is a folder, not a file")) << args << ": " << r.err;
  }
}

TEST_F(CliErrors, DegenerateAndEmptyMeshesAreBadInput) {
  const std::string line = write("line.obj", "v 0 0 0\nv 0.05 0 0\nv 0.1 0 0\nv 0.02 0 0\nf 1 2 3\nf 1 4 2\n");
  CommandResult r = run("plan" + q(line));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(has(r.err, "graspsim: error: " + line + ": the mesh is degenerate (zero area / all vertices collinear)"))
      << r.err;
  const std::string points = write("points.obj", "v 0 0 0\nv 0.05 0 0\nv 0 0.05 0\n");
  r = run("plan" + q(points));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(has(r.err, "graspsim: error: " + points + ":")) << r.err;
  const std::string empty = write("empty.obj", "");
  r = run("plan" + q(empty));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(has(r.err, "graspsim: error: " + empty + ":")) << r.err;
}

TEST_F(CliErrors, ValidateChecksItsOutputFolderBeforeAnyWork) {
  const std::string file = write("results.txt", "keep me\n");
  const auto start = std::chrono::steady_clock::now();
  CommandResult r = run("validate" + q(source(kBox)) + "--grasps 1 --out" + q(file));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(has(r.err, "graspsim: error: " + file + ": exists and is not a folder")) << r.err;
  EXPECT_LT(seconds, 3.0);  // no simulation ran
  EXPECT_EQ(read_file(file), "keep me\n");

  // Below a file nothing can be created.
  r = run("validate" + q(source(kBox)) + "--grasps 1 --out" + q(file + "/out"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(has(r.err, "graspsim: error: " + file + "/out: cannot create --out")) << r.err;

  // A read-only folder (root writes anywhere: not testable as root).
  if (::geteuid() != 0) {
    const fs::path locked = dir_ / "locked";
    fs::create_directories(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
    r = run("validate" + q(source(kBox)) + "--grasps 1 --out" + q((locked / "out").string()));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(has(r.err, "is not writable")) << r.err;
  }

  // plan --out a folder: reported before planning.
  r = run("plan" + q(source(kBox)) + "--out" + q(dir_.string()));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(has(r.err, "graspsim: error: " + dir_.string() + ": is a folder; --out wants a file name")) << r.err;
}

TEST_F(CliErrors, AnObjectInMillimetresGetsAWarning) {
  // A 70 x 50 x 30 mm box written in millimetres.
  std::string obj;
  for (int i = 0; i < 8; ++i)
    obj += "v " + std::to_string((i & 1) ? 35 : -35) + " " + std::to_string((i & 2) ? 25 : -25) + " " +
           std::to_string((i & 4) ? 15 : -15) + "\n";
  obj += "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";
  const std::string mesh = write("box_mm.obj", obj);
  const CommandResult r = run("plan" + q(mesh) + "--trials 5");
  EXPECT_TRUE(r.status == 0 || r.status == 1) << r.err;  // the run goes on
  EXPECT_TRUE(has(r.err, "graspsim: warning: " + mesh +
                             ": the object is 70 m across; is it in millimetres? set 'scale: 0.001' in an object file"))
      << r.err;
  EXPECT_FALSE(r.out.empty());
  // validate goes on too; nothing fits the hand, so no trial runs: it says so and does not exit 0.
  const CommandResult v = run("validate" + q(mesh) + "--grasps 2 --jobs 1 --out" + q((dir_ / "out").string()));
  EXPECT_EQ(v.status, 1) << v.err;
  EXPECT_TRUE(has(v.err, "graspsim: warning: " + mesh + ": the object is 70 m across")) << v.err;
  EXPECT_TRUE(has(v.err, "graspsim: no trial ran")) << v.err;
  // A sensible object: no warning.
  EXPECT_EQ(run("plan" + q(source(kBox)) + "--trials 5").err, "");
}

TEST_F(CliErrors, MisspeltFlagsAndCommandsGetASuggestion) {
  CommandResult r = run("plan" + q(source(kBox)) + "--grasp 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "graspsim: error: unknown option '--grasp'; did you mean '--grasps'?")) << r.err;
  // The unknown flag is named, not the required one it hides.
  r = run("validate" + q(source(kBox)) + "--output" + q((dir_ / "out").string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "unknown option '--output'; did you mean '--out'?")) << r.err;
  EXPECT_FALSE(has(r.err, "--out is required")) << r.err;
  r = run("validat x");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "graspsim: error: unknown command 'validat'; did you mean 'validate'?")) << r.err;
  r = run("quality --jobz 2 x.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "unknown option '--jobz'; did you mean '--jobs'?")) << r.err;
  // Values that look like flags are left alone ("-" is standard input, "-1" a number).
  r = run("plan" + q(source(kBox)) + "--friction -1");
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(has(r.err, "unknown option")) << r.err;
}

TEST_F(CliErrors, AUrdfWhereTheDescriptionIsWanted) {
  const std::string urdf = source(kUrdf);
  CommandResult r = run("robot" + q(urdf));
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "graspsim: error: " + urdf + ": this looks like a URDF; `graspsim robot`")) << r.err;
  r = run("plan" + q(source(kBox)) + "--robot" + q(urdf));
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, urdf + ": this looks like a URDF")) << r.err;
  // XML content under a .yaml name.
  const std::string disguised = write("robot.yaml", read_file(urdf));
  r = run("robot" + q(disguised));
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, disguised + ": this looks like a URDF")) << r.err;
}

TEST_F(CliErrors, VersionNamesGraspsimAndItsLibraries) {
  const CommandResult r = run("--version");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "graspsim " GRASPSIM_TEST_VERSION " (git ")) << r.out;
  for (const char* library : {"Eigen 3.", "Bullet ", "assimp ", "Embree ", "yaml-cpp ", "nlohmann-json 3.", "CLI11 ",
                              "Qhull "})
    EXPECT_TRUE(has(r.out, std::string("\n  ") + library)) << library << "\n" << r.out;
}

TEST_F(CliErrors, NoForceClosureGraspSaysWhyOnStandardError) {
  const std::string can = source("objects/examples/can.yaml");
  const CommandResult r = run("plan" + q(can) + "--types pinch --friction 0 --trials 20");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, "graspsim: no force-closure grasp found (20 samples over types pinch)")) << r.err;
}

}  // namespace
