#pragma once
// The validate report: DIR/index.html, static and self-contained (opens from the file system, no network), from
// the run's own DIR/summary.json and DIR/results.jsonl (so its figures are theirs) and the trials' pictures
// (validate --snapshots). Contents: the run's settings and timing; the confusion matrix of prediction against
// outcome overall and per grasp type; plots of the success rate against J and epsilon (Chart.js); one row per
// trial with its prediction, outcome, why it failed and its key-frame thumbnails linking to full size (columns
// sort on a click); and an interactive 3-D view of a trial's end.glb (three.js, first trial shown on opening).
//
// Files: DIR/index.html, DIR/report/data.js (the summary and records), DIR/report/scene_<trial>.js (each end.glb
// as base64, loaded on demand: a browser reading file:// refuses XMLHttpRequest but runs scripts), and Debian's
// Chart.js (libjs-chart.js) and three.js (libjs-three: three.min.js, GLTFLoader.js, OrbitControls.js) copied
// into DIR/report/. A missing library leaves its part out, with a note on the page. Each file written atomically.
#include <string>

#include "pipeline/validate.hpp"

namespace graspsim::pipeline {

// Where Debian installs the JavaScript libraries (overridable for tests).
inline constexpr const char* kDebianJavascriptDir = "/usr/share/javascript";

// Writes the report for a run whose outputs (write_validate_outputs) and snapshots are in dir.
void write_validate_report(const ValidateRun& run, const std::string& dir,
                           const std::string& javascript_dir = kDebianJavascriptDir);

}  // namespace graspsim::pipeline
