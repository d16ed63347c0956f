#include "pipeline/validate_report.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "objects/error.hpp"
#include "pipeline/json_io.hpp"
#include "pipeline/trial_snapshots.hpp"

namespace graspsim::pipeline {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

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
<title>graspsim report</title>
<style>
body{font-family:sans-serif;margin:1.2em;color:#222}
table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ccc;padding:3px 7px;text-align:left;vertical-align:top}
th.sortable{cursor:pointer;background:#eef}img.thumb{width:120px;margin:1px}
#viewer{width:640px;height:400px;background:#203040;display:block}
.charts{display:flex;flex-wrap:wrap;gap:2em}.chart{width:380px;height:240px}
.note{color:#a33}span.frames{white-space:nowrap}section.scenario{border-top:2px solid #99a;margin-top:1.5em}
.passed{color:#185}.failed,.input_error{color:#a22}.partial{color:#a60}
.o-held{background:#dfd}.o-dropped{background:#fdd}.o-beyond_hand_strength{background:#fec}.o-physics_failure{background:#eee}
</style>
</head>
<body>
<h1 id="title">graspsim report</h1>
<canvas id="viewer" width="640" height="400"></canvas>
<p id="viewer-caption"></p>
<details><summary><b>Settings and timing</b></summary><div id="settings"></div></details>
<div id="overview"></div>
<div id="sections"></div>
<script src="report/data.js"></script>
<script src="report/chart.min.js"></script>
<script src="report/three.min.js"></script>
<script src="report/GLTFLoader.js"></script>
<script src="report/OrbitControls.js"></script>
<script>
"use strict";
const R = window.GRASPSIM_REPORT;
window.GRASPSIM_SCENES = window.GRASPSIM_SCENES || {};
const el = (tag, text) => { const e = document.createElement(tag); if (text !== undefined) e.textContent = text; return e; };
const fmt = v => v === null || v === undefined ? "-" : (typeof v === "number" ? (Number.isInteger(v) ? String(v) : v.toPrecision(3)) : (typeof v === "object" ? JSON.stringify(v) : String(v)));
function table(rows, head, sortable) {
  const t = el("table");
  if (head) { const tr = el("tr"); head.forEach((h, c) => { const th = el("th", h); if (sortable) { th.className = "sortable"; th.onclick = () => sortBy(t, c); } tr.appendChild(th); }); t.appendChild(tr); }
  rows.forEach(r => { const tr = el("tr"); if (r.className) tr.className = r.className; r.forEach(v => { const td = el("td"); if (v instanceof Node) td.appendChild(v); else td.textContent = fmt(v); tr.appendChild(td); }); t.appendChild(tr); });
  return t;
}
function sortBy(t, c) {
  const rows = Array.from(t.rows).slice(1), key = r => r.cells[c].dataset.key ?? r.cells[c].textContent;
  const asc = t.dataset.sorted !== String(c); t.dataset.sorted = asc ? String(c) : "";
  rows.sort((a, b) => { const x = key(a), y = key(b), nx = parseFloat(x), ny = parseFloat(y);
    const d = !isNaN(nx) && !isNaN(ny) ? nx - ny : x.localeCompare(y); return asc ? d : -d; });
  rows.forEach(r => t.appendChild(r));
}
function heading(parent, level, text) { const h = el("h" + level, text); parent.appendChild(h); return h; }
function settingsRows(S) {
  const rows = [["scenario", S.scenario], ["scenario file", S.scenario_file], ["object", S.object + " (" + S.object_file + ")"],
    ["robot", S.robot], ["mode", S.mode], ["seed", S.seed], ["friction", S.friction], ["trials", S.trials],
    ["trials compared", S.trials_compared], ["physics failures", S.physics_failures],
    ["beyond the hand's strength", S.beyond_hand_strength], ["agreement rate", S.agreement_rate]];
  for (const [k, v] of Object.entries(S.timing || {})) rows.push(["timing." + k, v]);
  for (const [k, v] of Object.entries(S.physics || {})) rows.push(["physics." + k, v]);
  for (const [k, v] of Object.entries(S.test || {})) rows.push(["test." + k, v]);
  for (const [k, v] of Object.entries(S.grip || {})) rows.push(["grip." + k, v]);
  return rows;
}
function binLabel(b, name) { return b[name + "_unbounded"] ? name + " unbounded" : "[" + fmt(b.min) + ", " + (b.max === null ? "inf" : fmt(b.max)) + ")"; }
function plot(parent, bins, name, label) {
  const box = el("div"); box.className = "chart"; const canvas = el("canvas"); box.appendChild(canvas); parent.appendChild(box);
  if (!window.Chart) { box.replaceChildren(el("p", "Chart.js not available: install libjs-chart.js")); return; }
  new Chart(canvas, {type: "bar", data: {labels: bins.map(b => binLabel(b, name)),
    datasets: [{label: "held after shake (rate) by " + label, data: bins.map(b => b.success_rate), backgroundColor: "#4a7fc0"}]},
    options: {animation: false, responsive: true, maintainAspectRatio: false, scales: {y: {min: 0, max: 1}},
      plugins: {tooltip: {callbacks: {afterLabel: c => bins[c.dataIndex].held + " of " + bins[c.dataIndex].trials + " held"}}}}});
}
function why(t) {
  const o = t.observed || {}, outcome = t.outcome || (o.held_after_shake ? "held" : "dropped");
  if (outcome === "held") return "";
  if (t.physics_failure) return "physics failure: " + (t.physics_failure.reason || "") + (t.physics_failure.detail ? " (" + t.physics_failure.detail + ")" : "");
  if (t.beyond_hand_strength) return "beyond the hand's strength: " + t.beyond_hand_strength.reason;
  return (o.ended_phase ? o.ended_phase + ": " : "") + (o.drop_reason || "");
}
function section(sec, s) {
  const box = el("section"); box.className = "scenario";
  const S = sec.summary, name = S ? S.scenario : sec.name;
  const h = heading(box, 2, "Scenario " + name); h.id = "scenario-" + s;
  if (sec.status) {
    const st = el("p"); const b = el("b", sec.status.status); b.className = sec.status.status; st.appendChild(el("span", "status: ")); st.appendChild(b);
    st.appendChild(el("span", " (" + fmt(sec.status.trials_recorded) + " of " + fmt(sec.status.trials_planned) + " trials recorded)")); box.appendChild(st);
    (sec.status.problems || []).forEach(p => { const e = el("p", p); e.className = "note"; box.appendChild(e); });
    if ((sec.status.expectations || []).length)
      box.appendChild(table(sec.status.expectations.map(e => [e.check, e.passed ? "passed" : "FAILED", e.detail]), ["expectation", "result", "detail"]));
  }
  if (sec.error) { const e = el("p", "input error: " + sec.error); e.className = "note"; box.appendChild(e); return box; }
  if (!S) return box;
  const d = el("details"); d.appendChild(el("summary", "settings and timing")); d.appendChild(table(settingsRows(S), ["setting", "value"])); box.appendChild(d);
  heading(box, 3, "Prediction (force closure) against outcome");
  const c = S.confusion || {};
  box.appendChild(table([
    ["predicted force closure", c.predicted_fc_held, c.predicted_fc_dropped],
    ["predicted not force closure", c.predicted_non_fc_held, c.predicted_non_fc_dropped]], ["", "held after shake", "dropped"]));
  const a = S.agreement || {};
  box.appendChild(table([["force closure", a.force_closure], ["force-limited (planned contacts)", a.force_limited],
    ["force-limited, outside the marginal band", a.force_limited_outside_marginal], ["on the contacts made", a.execution]].map(([k, v]) =>
    [k, v ? v.agreed : null, v ? v.compared : null, v ? v.rate : null]), ["agreement", "agreed", "compared", "rate"]));
  const x = S.execution || {};
  heading(box, 3, "Execution: the grasp physics made against the plan");
  box.appendChild(table([
    ["contacts within " + (x.tolerance_m ? Math.round(1000 * x.tolerance_m) + " mm" : "tolerance") + " of plan", x.contacts_within_tolerance, x.trials],
    ["grips within " + (x.grip_tolerance ? Math.round(100 * x.grip_tolerance) + "%" : "tolerance") + " of their targets", x.grips_within_tolerance, x.grips_with_targets],
    ["median weakest finger's delivered / target", x.median_min_grip_delivered_ratio, x.grips_with_targets],
    ["median unplanned links' share of the normal force", x.median_unplanned_force_share, x.trials],
    ["median breakaway / predicted", x.median_breakaway_to_predicted, x.breakaway_probes]], ["figure", "value", "of"]));
  heading(box, 3, "Per grasp type");
  const types = Object.entries(S.confusion_by_type || {}).map(([t, m]) => {
    const n = m.predicted_fc_held + m.predicted_fc_dropped + m.predicted_non_fc_held + m.predicted_non_fc_dropped;
    const held = m.predicted_fc_held + m.predicted_non_fc_held, ag = (S.agreement_by_type || {})[t] || {};
    return [t, n, m.predicted_fc_held, m.predicted_fc_dropped, m.predicted_non_fc_held, m.predicted_non_fc_dropped, n ? held / n : null,
            ag.force_limited ? ag.force_limited.rate : null];
  });
  box.appendChild(table(types, ["type", "trials compared", "FC held", "FC dropped", "non-FC held", "non-FC dropped", "held rate", "agreement (force-limited)"]));
  heading(box, 3, "Held rate against J, epsilon and the force-limited scale");
  const charts = el("div"); charts.className = "charts"; box.appendChild(charts);
  plot(charts, S.success_rate_by_J || [], "J", "J (force-closure trials)");
  plot(charts, S.success_rate_by_epsilon || [], "epsilon", "epsilon (force-closure trials)");
  plot(charts, S.success_rate_by_force_limited_scale || [], "scale", "predicted force-limited scale");
  heading(box, 3, "Trials");
  const rows = sec.trials.map((t, i) => {
    const o = t.observed || {}, p = t.predicted || {}, m = sec.media[i] || {};
    const pictures = el("span"); pictures.className = "frames";
    (m.pictures || []).forEach(f => {
      const link = el("a"); link.href = f; const img = el("img"); img.src = f; img.className = "thumb"; img.alt = f; img.title = f; link.appendChild(img); pictures.appendChild(link); });
    let animation = "-";
    if (m.animation) { animation = el("a", "animation"); animation.href = m.animation; }
    let view = "-";
    if (m.scene) { view = el("button", "3-D"); view.onclick = () => { showScene(s, i); document.getElementById("viewer").scrollIntoView(); }; }
    const outcome = t.outcome || (o.held_after_shake ? "held" : "dropped");
    const made = o.execution ? o.execution.min_resisted_scale : null;
    const delivered = o.execution ? o.execution.min_grip_delivered_ratio : null;
    const row = [t.trial, t.grasp_type, p.force_closure, p.J, p.epsilon, p.min_resisted_scale, made, delivered, outcome, why(t), t.agrees, t.agrees_force_closure, o.slip_m, o.rotation_deg, pictures, animation, view];
    row.className = "o-" + outcome;
    return row;
  });
  box.appendChild(table(rows, ["trial", "type", "force closure", "J", "epsilon", "s planned", "s made", "grip delivered", "outcome", "why", "agrees (force-limited)", "agrees (force closure)", "slip m", "rotation deg", "key frames", "animation", "scene"], true));
  return box;
}
if (R.run) {
  const G = R.run;
  document.getElementById("title").textContent = "graspsim run: " + R.sections.length + " scenario(s), " + fmt(G.trials_recorded) + " trials";
  const rows = [["status", G.status], ["scenarios passed", G.scenarios_passed], ["scenarios failed", G.scenarios_failed],
    ["scenarios with input errors", G.scenarios_with_input_errors], ["trials planned", G.trials_planned], ["trials recorded", G.trials_recorded],
    ["trials compared", G.trials_compared], ["agreement rate", G.agreement_rate], ["floating hand", G.floating_hand]];
  for (const [k, v] of Object.entries(G.timing || {})) rows.push(["timing." + k, v]);
  document.getElementById("settings").appendChild(table(rows, ["setting", "value"]));
  const ov = document.getElementById("overview"); heading(ov, 2, "Scenarios");
  ov.appendChild(table(R.sections.map((sec, s) => {
    const link = el("a", sec.summary ? sec.summary.scenario : sec.name); link.href = "#scenario-" + s;
    const S = sec.summary || {}, st = el("span", sec.status ? sec.status.status : "-"); if (sec.status) st.className = sec.status.status;
    return [link, st, sec.status ? sec.status.trials_planned : null, S.trials_compared, S.confusion ? S.confusion.predicted_fc_held + S.confusion.predicted_non_fc_held : null,
            S.beyond_hand_strength, S.physics_failures, S.agreement_rate];
  }), ["scenario", "status", "planned", "compared", "held", "beyond strength", "physics failures", "agreement (force-limited)"], true));
} else if (R.sections.length) {
  const S = R.sections[0].summary;
  document.getElementById("title").textContent = "graspsim validate: " + S.scenario + " (" + S.object + ", " + S.robot + ")";
  document.getElementById("settings").appendChild(table(settingsRows(S), ["setting", "value"]));
}
const sections = document.getElementById("sections");
R.sections.forEach((sec, s) => sections.appendChild(section(sec, s)));

let renderer = null, scene3 = null, camera3 = null, controls = null;
function showScene(s, i) {
  const caption = document.getElementById("viewer-caption"), m = R.sections[s].media[i] || {}, key = s + "_" + i;
  if (!window.THREE || !THREE.GLTFLoader) { caption.textContent = "three.js not available: install libjs-three"; caption.className = "note"; return; }
  if (!m.scene) { caption.textContent = "this trial has no scene"; return; }
  if (!window.GRASPSIM_SCENES[key]) {
    const script = document.createElement("script"); script.src = m.scene; script.onload = () => showScene(s, i); document.body.appendChild(script); return;
  }
  const binary = atob(window.GRASPSIM_SCENES[key]), bytes = new Uint8Array(binary.length);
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
    const S = R.sections[s].summary;
    caption.textContent = (S ? S.scenario : "") + " trial " + R.sections[s].trials[i].trial + " (" + m.scene_file + "): drag to turn, scroll to zoom";
  }, e => { caption.textContent = "cannot read the scene: " + e; });
}
function draw() { if (renderer && scene3) renderer.render(scene3, camera3); }
let shown = false;
R.sections.forEach((sec, s) => (sec.media || []).forEach((m, i) => { if (!shown && m.scene) { shown = true; showScene(s, i); } }));
if (!shown) document.getElementById("viewer-caption").textContent = "no trial scenes (the trials were run without pictures)";
</script>
</body>
</html>
)HTML";

std::vector<json> read_records(const fs::path& file) {
  std::vector<json> records;
  std::istringstream lines(read_text(file.string()));
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) records.push_back(parse_json(line, file.string()));
  return records;
}

// A trial's files for the page: its pictures, its scene (as report/scene_<s>_<t>.js, written here) and its
// animation.
json trial_media(const fs::path& dir, const std::string& folder, std::size_t s, std::size_t t) {
  json media = {{"pictures", json::array()}, {"scene", nullptr}, {"scene_file", nullptr}, {"animation", nullptr}};
  for (const std::string& f : trial_media_files(dir.string(), folder)) {
    if (f.ends_with(".png")) {
      media["pictures"].push_back(f);
    } else if (f.ends_with(".webp")) {
      media["animation"] = f;
    } else if (f.ends_with(".glb") && media["scene"].is_null()) {
      const std::string key = std::to_string(s) + "_" + std::to_string(t), name = "report/scene_" + key + ".js";
      write_text_atomically((dir / name).string(), "window.GRASPSIM_SCENES = window.GRASPSIM_SCENES || {};\n"
                                                   "window.GRASPSIM_SCENES[\"" + key + "\"] = \"" +
                                                       base64(binary_file(dir / f)) + "\";\n");
      media["scene"] = name;
      media["scene_file"] = f;
    }
  }
  return media;
}

void write_page(const fs::path& out, const json& data, const std::string& javascript_dir) {
  const fs::path report = out / "report";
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

void make_report_folder(const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out / "report", ec);
  if (ec) throw InputError((out / "report").string(), "cannot create the report's folder: " + ec.message());
}

}  // namespace

void write_validate_report(const std::string& dir, const std::string& javascript_dir) {
  const fs::path out(dir);
  make_report_folder(out);
  json section;
  section["summary"] = parse_json(read_text((out / "summary.json").string()), (out / "summary.json").string());
  section["status"] = nullptr;
  section["error"] = nullptr;
  section["trials"] = read_records(out / "results.jsonl");
  section["media"] = json::array();
  for (std::size_t i = 0; i < section["trials"].size(); ++i)
    section["media"].push_back(trial_media(out, "trials/" + std::to_string(i), 0, i));
  write_page(out, {{"run", nullptr}, {"sections", json::array({section})}}, javascript_dir);
}

void write_batch_report(const std::string& dir, const std::string& javascript_dir) {
  const fs::path out(dir);
  make_report_folder(out);
  json run = parse_json(read_text((out / "summary.json").string()), (out / "summary.json").string());
  const std::vector<json> records = read_records(out / "results.jsonl");
  json sections = json::array();
  for (const json& entry : run.value("scenarios", json::array())) {
    json section;
    const std::string name = entry.value("scenario", "");
    section["name"] = name;
    section["summary"] = entry.contains("summary") ? entry["summary"] : json(nullptr);
    section["error"] = entry.contains("error") ? entry["error"] : json(nullptr);
    section["status"] = {{"status", entry.value("status", "")},
                         {"problems", entry.value("problems", json::array())},
                         {"expectations", entry.value("expectations", json::array())},
                         {"trials_planned", entry.value("trials_planned", json(nullptr))},
                         {"trials_recorded", entry.value("trials_recorded", json(nullptr))}};
    section["trials"] = json::array();
    section["media"] = json::array();
    const std::size_t s = sections.size();
    // results.jsonl is in canonical order: scenario name, then trial index.
    for (const json& record : records)
      if (record.value("scenario", "") == name) {
        const std::size_t t = section["trials"].size();
        section["trials"].push_back(record);
        section["media"].push_back(
            trial_media(out, "trials/" + name + "/" + std::to_string(record.value("trial", 0)), s, t));
      }
    sections.push_back(std::move(section));
  }
  run.erase("scenarios");
  write_page(out, {{"run", run}, {"sections", sections}}, javascript_dir);
}

}  // namespace graspsim::pipeline
