#pragma once
// The HTML reports of validate and of a batch run: DIR/index.html, static and self-contained (opens from the file
// system, no network), built from the run's own files only, so that its figures are theirs and a merged run gives
// the same report as a single-machine one: DIR/summary.json, DIR/results.jsonl and the trials' pictures in
// DIR/trials/ (trial_snapshots.hpp; whatever is there). Contents: the run's settings and timing; per scenario its
// status and expectations (a batch), the confusion matrix of prediction against outcome, the summary per grasp
// type, plots of the held rate against J, epsilon and the force-limited scale (Chart.js), and one row per trial
// with its prediction, outcome, why it failed, its key-frame thumbnails linking to full size and its animation
// (columns sort on a click); and an interactive 3-D view of a trial's scene (three.js, the first one shown on
// opening).
//
// Files: DIR/index.html, DIR/report/data.js (the summaries, records and file lists), DIR/report/scene_<s>_<t>.js
// (scenario s's trial t's .glb as base64, loaded on demand: a browser reading file:// refuses XMLHttpRequest but
// runs scripts), and Debian's Chart.js (libjs-chart.js) and three.js (libjs-three: three.min.js, GLTFLoader.js,
// OrbitControls.js) copied into DIR/report/. A missing library leaves its part out, with a note on the page. Each
// file written atomically.
#include <string>

namespace graspsim::pipeline {

// Where Debian installs the JavaScript libraries (overridable for tests).
inline constexpr const char* kDebianJavascriptDir = "/usr/share/javascript";

// The report of `graspsim validate` whose outputs (write_validate_outputs) and pictures (DIR/trials/<trial>/) are
// in dir.
void write_validate_report(const std::string& dir, const std::string& javascript_dir = kDebianJavascriptDir);

// The report of a batch run (`graspsim run`, `graspsim merge`) in dir: its summary.json, results.jsonl and
// pictures (DIR/trials/<scenario>/<trial>/), grouped per scenario.
void write_batch_report(const std::string& dir, const std::string& javascript_dir = kDebianJavascriptDir);

}  // namespace graspsim::pipeline
