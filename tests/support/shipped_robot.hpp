#pragma once
// graspsim's own arm and hand (robots/graspsim_arm_hand), loaded once per test program.
#include <string>

#include "robots/hand_description.hpp"

namespace graspsim::test {

inline const RobotDescription& shipped_robot() {
  static const RobotDescription robot =
      load_robot_description(std::string(GRASPSIM_SOURCE_DIR) + "/robots/graspsim_arm_hand/graspsim_arm_hand.yaml");
  return robot;
}

}  // namespace graspsim::test
