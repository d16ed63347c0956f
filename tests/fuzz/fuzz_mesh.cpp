// Fuzz target: a mesh file through assimp (graspsim plan MESH); built once per format, the file name extension
// (GRASPSIM_FUZZ_MESH_EXTENSION) choosing assimp's reader.
#include "fuzz_input.hpp"
#include "objects/mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return graspsim::fuzz::accept_input_errors(
      [&] { graspsim::load_mesh(graspsim::fuzz::write_input(data, size, "mesh" GRASPSIM_FUZZ_MESH_EXTENSION)); });
}
