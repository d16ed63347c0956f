#include "robots/robot_model.hpp"

namespace graspsim {

int RobotModel::link_index(const std::string& link_name) const {
  for (int i = 0; i < static_cast<int>(links.size()); ++i)
    if (links[i].name == link_name) return i;
  return -1;
}

int RobotModel::joint_index(const std::string& joint_name) const {
  for (int i = 0; i < static_cast<int>(joints.size()); ++i)
    if (joints[i].name == joint_name) return i;
  return -1;
}

}  // namespace graspsim
