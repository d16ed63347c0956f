// Fuzz target: quality JSON (graspsim quality FILE), parsed and, when small, evaluated (force closure, J,
// epsilon on odd but accepted numbers).
#include <string>

#include "fuzz_input.hpp"
#include "pipeline/quality_cases.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return graspsim::fuzz::accept_input_errors([&] {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const graspsim::pipeline::QualityCases cases = graspsim::pipeline::read_quality_cases(text, "fuzz.json");
    long wrenches = 0;
    for (const auto& w : cases.cases) wrenches += w.cols();
    if (wrenches <= 96) graspsim::pipeline::evaluate_quality_cases(cases.cases, 1);
  });
}
