// Fuzz target: URDF through urdfdom into the RobotModel (a description's 'urdf' file). Parsed from memory;
// meshes are resolved but not loaded.
#include <string>

#include "fuzz_input.hpp"
#include "robots/urdf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  graspsim::UrdfLoadOptions options;
  options.load_collision_meshes = false;
  options.load_visual_meshes = false;
  return graspsim::fuzz::accept_input_errors([&] {
    graspsim::parse_urdf(std::string(reinterpret_cast<const char*>(data), size), "fuzz.urdf", options);
  });
}
