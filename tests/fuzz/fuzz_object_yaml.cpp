// Fuzz target: object YAML (graspsim plan OBJECT.yaml).
#include "fuzz_input.hpp"
#include "objects/object_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return graspsim::fuzz::accept_input_errors(
      [&] { graspsim::load_object(graspsim::fuzz::write_input(data, size, "object.yaml")); });
}
