// Fuzz target: robot description YAML (graspsim robot ROBOT.yaml). The description is written next to a link
// "robot" to the shipped robot's folder, so inputs can name its URDF as "robot/graspsim_arm_hand.urdf"; meshes
// are resolved but not loaded (the description, not assimp, is under test here).
#include <filesystem>

#include "fuzz_input.hpp"
#include "robots/hand_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool linked = [] {
    const std::filesystem::path link = graspsim::fuzz::scratch_folder() / "robot";
    std::error_code ec;
    std::filesystem::create_directory_symlink(std::filesystem::path(GRASPSIM_SOURCE_DIR) / "robots/graspsim_arm_hand",
                                              link, ec);
    return true;
  }();
  (void)linked;
  graspsim::UrdfLoadOptions options;
  options.load_collision_meshes = false;
  options.load_visual_meshes = false;
  return graspsim::fuzz::accept_input_errors([&] {
    graspsim::load_robot_description(graspsim::fuzz::write_input(data, size, "description.yaml"), {}, options);
  });
}
