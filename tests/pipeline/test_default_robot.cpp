// The default robot: $GRASPSIM_ROBOT first, else beside the executable; nothing found is an InputError naming
// the path searched.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "objects/error.hpp"
#include "pipeline/default_robot.hpp"

namespace graspsim::pipeline {
namespace {

namespace fs = std::filesystem;

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(DefaultRobot, TheEnvironmentWins) {
  EXPECT_EQ(find_default_robot(std::string("/somewhere/robot.yaml"), "/nonexistent"), "/somewhere/robot.yaml");
}

// The build copies our robot where the graspsim executable looks for it.
TEST(DefaultRobot, FoundBesideTheBuiltExecutable) {
  const fs::path exe_dir = fs::path(GRASPSIM_BINARY).parent_path();
  const std::string path = find_default_robot(std::nullopt, exe_dir);
  EXPECT_EQ(path, (exe_dir / kDefaultRobotRelativePath).lexically_normal().string());
  const std::string shipped = std::string(GRASPSIM_SOURCE_DIR) + "/robots/graspsim_arm_hand/graspsim_arm_hand.yaml";
  EXPECT_EQ(contents(path), contents(shipped));
}

TEST(DefaultRobot, AnInstalledLayoutIsFound) {
  const fs::path prefix = fs::temp_directory_path() / ("graspsim_prefix_" + std::to_string(::getpid()));
  const fs::path yaml = prefix / "share/graspsim/robots/graspsim_arm_hand/graspsim_arm_hand.yaml";
  fs::create_directories(yaml.parent_path());
  fs::create_directories(prefix / "bin");
  std::ofstream(yaml) << "name: x\n";
  EXPECT_EQ(find_default_robot(std::nullopt, prefix / "bin"), yaml.string());
  fs::remove_all(prefix);
}

TEST(DefaultRobot, NothingFoundNamesThePathSearched) {
  const fs::path nowhere = fs::temp_directory_path() / ("graspsim_nowhere_" + std::to_string(::getpid())) / "bin";
  const std::string expected = (nowhere / kDefaultRobotRelativePath).lexically_normal().string();
  try {
    find_default_robot(std::nullopt, nowhere);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), expected);
    EXPECT_NE(std::string(e.what()).find("GRASPSIM_ROBOT"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--robot"), std::string::npos) << e.what();
  }
}

TEST(DefaultRobot, DefaultRobotPathReadsTheEnvironment) {
  const char* old = std::getenv("GRASPSIM_ROBOT");
  const std::string saved = old ? old : "";
  ::setenv("GRASPSIM_ROBOT", "/from/env.yaml", 1);
  EXPECT_EQ(default_robot_path(), "/from/env.yaml");
  if (old) ::setenv("GRASPSIM_ROBOT", saved.c_str(), 1);
  else ::unsetenv("GRASPSIM_ROBOT");
}

TEST(DefaultRobot, ExecutableDirIsThisTestsFolder) {
  EXPECT_TRUE(fs::exists(executable_dir()));
  EXPECT_TRUE(fs::is_directory(executable_dir()));
}

}  // namespace
}  // namespace graspsim::pipeline
