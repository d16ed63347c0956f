#include "pipeline/default_robot.hpp"

#include <cstdlib>
#include <system_error>

#include "objects/error.hpp"

namespace graspsim::pipeline {

std::filesystem::path executable_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("/proc/self/exe", "cannot find the running executable: " + ec.message());
  return exe.parent_path();
}

std::string find_default_robot(const std::optional<std::string>& env_robot, const std::filesystem::path& exe_dir) {
  if (env_robot) return *env_robot;
  const std::filesystem::path path = (exe_dir / kDefaultRobotRelativePath).lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path.string(), "graspsim's robot is not here (searched $GRASPSIM_ROBOT, unset, then this path "
                                    "beside the executable); pass --robot ROBOT.yaml or set GRASPSIM_ROBOT");
  return path.string();
}

std::string default_robot_path() {
  const char* env = std::getenv("GRASPSIM_ROBOT");
  return find_default_robot(env ? std::optional<std::string>(env) : std::nullopt, executable_dir());
}

}  // namespace graspsim::pipeline
