#include "pipeline/trial_snapshots.hpp"

#include <algorithm>
#include <filesystem>

#include "pipeline/grasp_pictures.hpp"
#include "sim/render/gltf_export.hpp"
#include "sim/render/renderer.hpp"

namespace graspsim::pipeline {

TrialFrame TrialRecorder::capture(const World& world, std::string label) const {
  const WorldModel& model = world.model();
  TrialFrame frame;
  frame.label = std::move(label);
  frame.time_s = world.time();
  frame.X_WL.assign(model.body_of_link.size(), Eigen::Isometry3d::Identity());
  for (std::size_t l = 0; l < model.body_of_link.size(); ++l)
    if (model.body_of_link[l] >= 0) {
      frame.X_WL[l] = world.link_pose(static_cast<int>(l));
      frame.drawn_links.push_back(static_cast<int>(l));
    }
  frame.X_WO = world.object_pose();
  for (const World::ContactPoint& c : world.object_contact_points()) {
    frame.contacts.push_back({c.point_W, c.normal_W, 0.0, HandPart::none});
    const int link = model.bodies[static_cast<std::size_t>(c.body)].link;
    if (std::find(frame.touching_links.begin(), frame.touching_links.end(), link) == frame.touching_links.end())
      frame.touching_links.push_back(link);
  }
  return frame;
}

void TrialRecorder::record(const World& world, const std::string& phase) {
  if (phase != phase_) {
    phase_ = phase;
    phase_starts_.push_back(capture(world, "start_" + phase));
  }
  if (world.time() + 1e-12 >= next_sample_s_) {
    samples_.push_back(capture(world, "sample"));
    next_sample_s_ = world.time() + period_s_;
  }
}

std::vector<TrialFrame> TrialRecorder::key_frames(const TrialResult& result) const {
  auto start_of = [&](const std::string& phase) -> const TrialFrame* {
    for (const TrialFrame& f : phase_starts_)
      if (f.label == "start_" + phase) return &f;
    return nullptr;
  };
  std::vector<TrialFrame> frames;
  auto add = [&](const TrialFrame* f, const std::string& label) {
    if (!f) return;
    frames.push_back(*f);
    frames.back().label = label;
  };
  add(start_of("approach"), "pre_grasp");
  add(start_of("lift"), "closed");
  add(start_of("gravity") ? start_of("gravity") : start_of("shake"), "lifted");
  if (start_of("gravity")) add(start_of("shake"), "after_gravity");
  const TrialFrame* last = samples_.empty() ? nullptr : &samples_.back();
  if (result.drop_time_s >= 0.0 && last) {
    // A trial that stops at its drop has no sample after it: its last one is the drop frame.
    const auto drop = std::find_if(samples_.begin(), samples_.end(),
                                   [&](const TrialFrame& f) { return f.time_s >= result.drop_time_s - 1e-9; });
    add(drop != samples_.end() ? &*drop : last, "drop");
    if (drop == samples_.end() || &*drop == last) last = nullptr;
  }
  add(last, "end");
  std::stable_sort(frames.begin(), frames.end(), [](const TrialFrame& a, const TrialFrame& b) { return a.time_s < b.time_s; });
  return frames;
}

std::vector<std::string> write_trial_pictures(const std::string& dir, const std::vector<TrialFrame>& frames,
                                              const RobotDescription& robot, const RobotAppearance& appearance,
                                              const std::shared_ptr<const TriangleMesh>& object,
                                              const std::vector<Contact>& planned_contacts,
                                              const TablePlacement& table, SnapshotOutcome outcome,
                                              const TrialPictureSettings& settings) {
  std::vector<std::string> files;
  if (frames.empty()) return files;
  std::filesystem::create_directories(dir);
  // Planned links: the fingers' tips (and the palm) that the plan put contacts on.
  std::vector<int> planned_links;
  for (const Contact& c : planned_contacts) {
    if (c.part == HandPart::palm) planned_links.push_back(robot.palm.link);
    else if (const int f = robot.finger_of(c.part); f >= 0) planned_links.push_back(robot.fingers[static_cast<std::size_t>(f)].tip_link);
  }
  auto scene_of = [&](const TrialFrame& frame) {
    GraspScene scene;
    scene.X_WL = frame.X_WL;
    scene.drawn_links = frame.drawn_links;
    scene.X_WO = frame.X_WO;
    scene.table = table;
    for (const Contact& c : planned_contacts)
      scene.planned_contacts.push_back({frame.X_WO * c.position, frame.X_WO.linear() * c.normal, c.friction, c.part});
    scene.physics_contacts = frame.contacts;
    for (int link : frame.touching_links)
      if (std::find(planned_links.begin(), planned_links.end(), link) == planned_links.end()) scene.touching_links.push_back(link);
    scene.outcome = outcome;
    ComposeOptions options;
    options.framed_links = hand_links(robot);
    return compose(scene, &appearance, object, options);
  };
  // One camera for the whole trial, framing the hand and the object in every key frame.
  std::vector<RenderScene> scenes;
  RenderScene framing;
  for (const TrialFrame& frame : frames) {
    scenes.push_back(scene_of(frame));
    framing.items.insert(framing.items.end(), scenes.back().items.begin(), scenes.back().items.end());
  }
  const Camera camera = frame_camera(framing, settings.view, static_cast<double>(settings.width) / settings.height);
  const RenderOptions options{settings.width, settings.height, 4};
  const std::filesystem::path folder(dir);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::string name = std::to_string(k + 1) + "_" + frames[k].label + ".png";
    write_png((folder / name).string(), render(scenes[k], camera, options));
    files.push_back(name);
  }
  write_glb((folder / "end.glb").string(), scenes.back());
  files.push_back("end.glb");
  return files;
}

void attach_recorder(TrialRecorder& recorder, TrialSettings& settings) {
  settings.on_step = [&recorder, before = settings.on_step](const World& world, const std::string& phase,
                                                            const Eigen::Isometry3d& X_WP_commanded) {
    if (before) before(world, phase, X_WP_commanded);
    recorder.record(world, phase);
  };
}

SnapshotOutcome snapshot_outcome(const TrialResult& result) {
  if (result.physics_failure) return SnapshotOutcome::none;
  return result.held_after_shake ? SnapshotOutcome::held : SnapshotOutcome::dropped;
}

std::vector<std::vector<std::string>> draw_trial_snapshots(const std::string& dir, std::span<const TrialJob> trials,
                                                           std::span<const TrialRun> runs,
                                                           std::span<const TrialRecorder> recorders,
                                                           const RobotDescription& robot, const ObjectModel& object,
                                                           const TablePlacement& table) {
  const RobotAppearance appearance = robot_appearance(robot.model);
  const std::shared_ptr<const TriangleMesh> surface = object_surface(object);
  std::vector<std::vector<std::string>> files(trials.size());
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const std::string folder = "trials/" + std::to_string(i);
    const std::vector<TrialFrame> frames = recorders[i].key_frames(runs[i].result);
    for (const std::string& name :
         write_trial_pictures((std::filesystem::path(dir) / folder).string(), frames, robot, appearance, surface,
                              trials[i].candidate.contacts, table, snapshot_outcome(runs[i].result)))
      files[i].push_back(folder + "/" + name);
  }
  return files;
}

}  // namespace graspsim::pipeline
