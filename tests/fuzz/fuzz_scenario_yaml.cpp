// Fuzz target: scenario YAML (graspsim validate SCENARIO.yaml), the reader alone (no object is loaded).
#include "fuzz_input.hpp"
#include "pipeline/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return graspsim::fuzz::accept_input_errors(
      [&] { graspsim::pipeline::load_scenario(graspsim::fuzz::write_input(data, size, "scenario.yaml")); });
}
