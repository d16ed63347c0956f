#pragma once
// JSON helpers for the batch-run tests.
#include <nlohmann/json.hpp>

namespace graspsim::test {

// A run's JSON without its wall-clock figures (every `timing` key, at any depth).
inline nlohmann::json without_timing(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("timing");
    for (auto& [key, value] : j.items()) value = without_timing(value);
  } else if (j.is_array()) {
    for (auto& value : j) value = without_timing(value);
  }
  return j;
}

}  // namespace graspsim::test
