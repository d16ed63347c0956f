#pragma once
// Where graspsim's own arm and hand are when no --robot is given.
//
// The rule, in order:
//   1. $GRASPSIM_ROBOT, if set, as it is (an unreadable file is reported by the description loader);
//   2. <exe dir>/../share/graspsim/robots/graspsim_arm_hand/graspsim_arm_hand.yaml, <exe dir> being the folder
//      of the running executable (/proc/self/exe). The build copies robots/graspsim_arm_hand to
//      <build>/share/graspsim/robots/ and the executable sits in <build>/tools/, so the same rule finds the robot
//      in a build tree and in an installed prefix (bin/ and share/ side by side), and never depends on where the
//      sources were.
// Nothing else is searched; a missing file is an InputError naming the path looked at.
#include <filesystem>
#include <optional>
#include <string>

namespace graspsim::pipeline {

// The description's path relative to an executable's folder (rule 2).
inline constexpr const char* kDefaultRobotRelativePath = "../share/graspsim/robots/graspsim_arm_hand/graspsim_arm_hand.yaml";

// Folder of the running executable (/proc/self/exe). Throws InputError when it cannot be read.
std::filesystem::path executable_dir();

// The rule above for a given $GRASPSIM_ROBOT value (nullopt: unset) and executable folder. Throws InputError
// (the path searched, and how to name a robot) when rule 2 finds no file.
std::string find_default_robot(const std::optional<std::string>& env_robot, const std::filesystem::path& exe_dir);

// find_default_robot(getenv("GRASPSIM_ROBOT"), executable_dir()).
std::string default_robot_path();

}  // namespace graspsim::pipeline
