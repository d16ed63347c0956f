// Fuzz target: a run's results.jsonl as graspsim merge, replay and export read it back (read_results_records),
// through export to CSV, and to HDF5 when the CSV export accepted it (most inputs end at the reader, so the slower
// HDF5 writer runs only on whole records).
#include <string>

#include "fuzz_input.hpp"
#include "pipeline/export.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = graspsim::fuzz;
  namespace pipeline = graspsim::pipeline;
  const std::string dir = fuzz::scratch_folder().string();
  fuzz::write_input(data, size, "results.jsonl");
  return fuzz::accept_input_errors([&] {
    pipeline::export_results(dir, pipeline::ExportFormat::csv, dir + "/table.csv");
    pipeline::export_results(dir, pipeline::ExportFormat::hdf5, dir + "/table.h5");
  });
}
