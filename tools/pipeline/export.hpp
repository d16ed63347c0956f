#pragma once
// `graspsim export DIR --format csv|hdf5`: a run's records as a table, one row per trial, for analysis tools and
// for the layout grasp datasets ship in (HDF5, as ACRONYM and Dex-Net do). Columns, in this order: the trial's
// id, scenario, index, grasp type, source, seed, scenario file and mode; the prediction (force closure, J,
// J unbounded, epsilon); the outcome (outcome, agrees, held after lift / gravity / shake, slip, rotation,
// penetration, drop reason and time, simulated time); the palm pose in the object frame and the object pose in
// the world (px py pz qw qx qy qz); each contact k (part, position, inward normal, friction; as many as the
// trial with most); the grasp parameters (param_<name>) and joint values (q_<joint>) over all trials, by name.
// A value a trial lacks is empty in CSV, NaN (numbers), -1 (booleans) or "" (text) in HDF5.
//
// CSV: a header line, then one line per trial, numbers in shortest round-trip form. HDF5 (libhdf5): a group
// /trials with one 1-D dataset per column (float64, int8 for booleans, variable-length UTF-8 strings) and the
// attribute `columns` on it listing them in order.
#include <string>

namespace graspsim::pipeline {

enum class ExportFormat { csv, hdf5 };

// Reads DIR/results.jsonl (a batch run or a validate run) and writes `out`. Returns the number of rows. Throws
// InputError on a folder without records or an output that cannot be written.
int export_results(const std::string& dir, ExportFormat format, const std::string& out);

}  // namespace graspsim::pipeline
