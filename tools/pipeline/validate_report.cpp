#include "pipeline/validate_report.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "objects/error.hpp"
#include "pipeline/json_io.hpp"

namespace graspsim::pipeline {
namespace {

namespace fs = std::filesystem;

std::string base64(const std::string& bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[v & 63] : '=';
  }
  return out;
}

std::string binary_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The page: static markup plus a script that builds the tables, plots and viewer from report/data.js.
constexpr const char* kPage = R"HTML(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>graspsim validate report</title>
<style>
body{font-family:sans-serif;margin:1.2em;color:#222}
table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ccc;padding:3px 7px;text-align:left;vertical-align:top}
th.sortable{cursor:pointer;background:#eef}img.thumb{width:120px;margin:1px}
#viewer{width:640px;height:400px;background:#203040;display:block}
.charts{display:flex;flex-wrap:wrap;gap:2em}.chart{width:420px;height:260px}
.note{color:#a33}span.frames{white-space:nowrap}
</style>
</head>
<body>
<h1 id="title">graspsim validate report</h1>
<canvas id="viewer" width="640" height="400"></canvas>
<p id="viewer-caption"></p>
<details><summary><b>Settings and timing</b></summary><div id="settings"></div></details>
<h2>Prediction against outcome</h2><div id="confusion"></div>
<h2>Per grasp type</h2><div id="by-type"></div>
<h2>Success against J and epsilon</h2>
<div class="charts"><div class="chart"><canvas id="chart-J"></canvas></div><div class="chart"><canvas id="chart-epsilon"></canvas></div></div>
<h2>Trials</h2><div id="trials"></div>
<script src="report/data.js"></script>
<script src="report/chart.min.js"></script>
<script src="report/three.min.js"></script>
<script src="report/GLTFLoader.js"></script>
<script src="report/OrbitControls.js"></script>
<script>
"use strict";
const R = window.GRASPSIM_REPORT, S = R.summary;
window.GRASPSIM_SCENES = window.GRASPSIM_SCENES || {};
const el = (tag, text) => { const e = document.createElement(tag); if (text !== undefined) e.textContent = text; return e; };
const fmt = v => v === null || v === undefined ? "-" : (typeof v === "number" ? (Number.isInteger(v) ? String(v) : v.toPrecision(3)) : (typeof v === "object" ? JSON.stringify(v) : String(v)));
function table(rows, head, sortable) {
  const t = el("table");
  if (head) { const tr = el("tr"); head.forEach((h, c) => { const th = el("th", h); if (sortable) { th.className = "sortable"; th.onclick = () => sortBy(t, c); } tr.appendChild(th); }); t.appendChild(tr); }
  rows.forEach(r => { const tr = el("tr"); r.forEach(v => { const td = el("td"); if (v instanceof Node) td.appendChild(v); else td.textContent = fmt(v); tr.appendChild(td); }); t.appendChild(tr); });
  return t;
}
function sortBy(t, c) {
  const rows = Array.from(t.rows).slice(1), key = r => r.cells[c].dataset.key ?? r.cells[c].textContent;
  const asc = t.dataset.sorted !== String(c); t.dataset.sorted = asc ? String(c) : "";
  rows.sort((a, b) => { const x = key(a), y = key(b), nx = parseFloat(x), ny = parseFloat(y);
    const d = !isNaN(nx) && !isNaN(ny) ? nx - ny : x.localeCompare(y); return asc ? d : -d; });
  rows.forEach(r => t.appendChild(r));
}
document.getElementById("title").textContent = "graspsim validate: " + S.scenario + " (" + S.object + ", " + S.robot + ")";
const settings = [["scenario", S.scenario], ["scenario file", S.scenario_file], ["object", S.object + " (" + S.object_file + ")"],
  ["robot", S.robot], ["mode", S.mode], ["seed", S.seed], ["friction", S.friction], ["trials", S.trials],
  ["trials compared", S.trials_compared], ["physics failures", S.physics_failures], ["agreement rate", S.agreement_rate]];
for (const [k, v] of Object.entries(S.timing || {})) settings.push(["timing." + k, v]);
for (const [k, v] of Object.entries(S.physics || {})) settings.push(["physics." + k, v]);
for (const [k, v] of Object.entries(S.test || {})) settings.push(["test." + k, v]);
document.getElementById("settings").appendChild(table(settings, ["setting", "value"]));
const c = S.confusion || {};
document.getElementById("confusion").appendChild(table([
  ["predicted force closure", c.predicted_fc_held, c.predicted_fc_dropped],
  ["predicted not force closure", c.predicted_non_fc_held, c.predicted_non_fc_dropped]], ["", "held after shake", "dropped"]));
const types = Object.entries(S.confusion_by_type || {}).map(([t, m]) => {
  const n = m.predicted_fc_held + m.predicted_fc_dropped + m.predicted_non_fc_held + m.predicted_non_fc_dropped;
  const held = m.predicted_fc_held + m.predicted_non_fc_held;
  return [t, n, m.predicted_fc_held, m.predicted_fc_dropped, m.predicted_non_fc_held, m.predicted_non_fc_dropped, n ? held / n : null];
});
document.getElementById("by-type").appendChild(table(types, ["type", "trials", "FC held", "FC dropped", "non-FC held", "non-FC dropped", "held rate"]));
function binLabel(b, name) { return b[name + "_unbounded"] ? name + " unbounded" : "[" + fmt(b.min) + ", " + (b.max === null ? "inf" : fmt(b.max)) + ")"; }
function plot(id, bins, name) {
  const canvas = document.getElementById(id);
  if (!window.Chart) { canvas.replaceWith(el("p", "Chart.js not available: install libjs-chart.js")); return; }
  new Chart(canvas, {type: "bar", data: {labels: bins.map(b => binLabel(b, name)),
    datasets: [{label: "held after shake (rate) by " + name, data: bins.map(b => b.success_rate), backgroundColor: "#4a7fc0"}]},
    options: {animation: false, responsive: true, maintainAspectRatio: false, scales: {y: {min: 0, max: 1}}}});
}
plot("chart-J", S.success_rate_by_J || [], "J");
plot("chart-epsilon", S.success_rate_by_epsilon || [], "epsilon");
const rows = R.trials.map((t, i) => {
  const o = t.observed || {}, p = t.predicted || {};
  const pictures = el("span"); pictures.className = "frames";
  (R.pictures[i] || []).filter(f => f.endsWith(".png")).forEach(f => {
    const a = el("a"); a.href = f; const img = el("img"); img.src = f; img.className = "thumb"; img.alt = f; img.title = f; a.appendChild(img); pictures.appendChild(a); });
  const view = el("button", "3-D"); view.onclick = () => showScene(i);
  const outcome = t.outcome || (o.held_after_shake ? "held" : "dropped");
  const why = outcome === "held" ? "" : (t.physics_failure ? "physics failure: " + t.physics_failure.reason
      : t.beyond_hand_strength ? t.beyond_hand_strength.reason
      : (o.ended_phase ? o.ended_phase + ": " : "") + (o.drop_reason || ""));
  const made = o.execution ? o.execution.min_resisted_scale : null;
  return [t.trial, t.grasp_type, p.force_closure, p.J, p.epsilon, p.min_resisted_scale, made, outcome, why, t.agrees, t.agrees_force_closure, o.slip_m, o.rotation_deg, pictures, view];
});
document.getElementById("trials").appendChild(table(rows, ["trial", "type", "force closure", "J", "epsilon", "s planned", "s made", "outcome", "why", "agrees (force-limited)", "agrees (force closure)", "slip m", "rotation deg", "key frames", "scene"], true));

let renderer = null, scene3 = null, camera3 = null, controls = null;
function showScene(i) {
  const caption = document.getElementById("viewer-caption");
  if (!window.THREE || !THREE.GLTFLoader) { caption.textContent = "three.js not available: install libjs-three"; caption.className = "note"; return; }
  if (!R.scenes[i]) { caption.textContent = "trial " + i + " has no scene"; return; }
  if (!window.GRASPSIM_SCENES[i]) {
    const s = document.createElement("script"); s.src = R.scenes[i]; s.onload = () => showScene(i); document.body.appendChild(s); return;
  }
  const binary = atob(window.GRASPSIM_SCENES[i]), bytes = new Uint8Array(binary.length);
  for (let k = 0; k < binary.length; ++k) bytes[k] = binary.charCodeAt(k);
  new THREE.GLTFLoader().parse(bytes.buffer, "", gltf => {
    const canvas = document.getElementById("viewer");
    if (!renderer) {
      renderer = new THREE.WebGLRenderer({canvas: canvas, antialias: true, preserveDrawingBuffer: true});
      camera3 = new THREE.PerspectiveCamera(35, canvas.width / canvas.height, 0.01, 50);
      if (THREE.OrbitControls) { controls = new THREE.OrbitControls(camera3, canvas); controls.addEventListener("change", draw); }
    }
    scene3 = new THREE.Scene(); scene3.background = new THREE.Color(0x203040);
    scene3.add(new THREE.HemisphereLight(0xffffff, 0x404040, 0.9));
    const sun = new THREE.DirectionalLight(0xffffff, 0.7); sun.position.set(1, 2, 1.5); scene3.add(sun);
    scene3.add(gltf.scene);
    scene3.updateMatrixWorld(true);
    // Frame the object (glTF y up: the object node is named "object").
    const focus = gltf.scene.getObjectByName("object") || gltf.scene, box = new THREE.Box3().setFromObject(focus);
    const centre = box.getCenter(new THREE.Vector3()), size = Math.max(box.getSize(new THREE.Vector3()).length(), 0.05);
    camera3.position.copy(centre).add(new THREE.Vector3(1.2, 0.8, 1.4).multiplyScalar(size * 2.2));
    camera3.lookAt(centre);
    if (controls) { controls.target.copy(centre); controls.update(); }
    draw();
    caption.textContent = "trial " + i + ", end state (" + R.scenes[i] + "): drag to turn, scroll to zoom";
  }, e => { caption.textContent = "cannot read the scene: " + e; });
}
function draw() { if (renderer && scene3) renderer.render(scene3, camera3); }
const first = R.scenes.findIndex(s => s);
if (first >= 0) showScene(first); else document.getElementById("viewer-caption").textContent = "no trial scenes (run validate with --snapshots)";
</script>
</body>
</html>
)HTML";

}  // namespace

void write_validate_report(const ValidateRun& run, const std::string& dir, const std::string& javascript_dir) {
  const fs::path out(dir), report = out / "report";
  fs::create_directories(report);
  nlohmann::json data;
  data["summary"] = parse_json(read_text((out / "summary.json").string()), (out / "summary.json").string());
  data["trials"] = nlohmann::json::array();
  std::istringstream lines(read_text((out / "results.jsonl").string()));
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) data["trials"].push_back(parse_json(line, (out / "results.jsonl").string()));
  data["pictures"] = nlohmann::json::array();
  data["scenes"] = nlohmann::json::array();
  for (std::size_t i = 0; i < data["trials"].size(); ++i) {
    const std::vector<std::string> files = i < run.snapshots.size() ? run.snapshots[i] : std::vector<std::string>{};
    data["pictures"].push_back(files);
    nlohmann::json scene = nullptr;
    for (const std::string& f : files)
      if (f.ends_with(".glb")) {
        const std::string name = "report/scene_" + std::to_string(i) + ".js";
        write_text_atomically((out / name).string(), "window.GRASPSIM_SCENES = window.GRASPSIM_SCENES || {};\n"
                                                     "window.GRASPSIM_SCENES[" + std::to_string(i) + "] = \"" +
                                                         base64(binary_file(out / f)) + "\";\n");
        scene = name;
      }
    data["scenes"].push_back(scene);
  }
  write_text_atomically((report / "data.js").string(), "window.GRASPSIM_REPORT = " + data.dump() + ";\n");
  // The libraries, copied so that the report opens offline; a missing one is reported on the page.
  const fs::path js(javascript_dir);
  for (const auto& [from, to] : {std::pair{"chart.js/chart.min.js", "chart.min.js"}, std::pair{"three/build/three.min.js", "three.min.js"},
                                 std::pair{"three/examples/js/loaders/GLTFLoader.js", "GLTFLoader.js"},
                                 std::pair{"three/examples/js/controls/OrbitControls.js", "OrbitControls.js"}}) {
    std::error_code ec;
    fs::copy_file(js / from, report / to, fs::copy_options::overwrite_existing, ec);
  }
  write_text_atomically((out / "index.html").string(), kPage);
}

}  // namespace graspsim::pipeline
