#include "pipeline/trial_snapshots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "objects/error.hpp"
#include "pipeline/grasp_pictures.hpp"
#include "pipeline/parallel.hpp"
#include "sim/render/gltf_export.hpp"
#include "sim/render/renderer.hpp"

namespace graspsim::pipeline {

namespace fs = std::filesystem;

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
  // Samples on a fixed grid of simulated time, so that the animation's frames are evenly spaced.
  if (world.time() + 1e-9 >= static_cast<double>(next_sample_) * period_s_) {
    samples_.push_back(capture(world, "sample"));
    while (static_cast<double>(next_sample_) * period_s_ <= world.time() + 1e-9) ++next_sample_;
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

void attach_recorder(TrialRecorder& recorder, TrialSettings& settings) {
  settings.on_step = [&recorder, before = settings.on_step](const World& world, const std::string& phase,
                                                            const Eigen::Isometry3d& X_WP_commanded) {
    if (before) before(world, phase, X_WP_commanded);
    recorder.record(world, phase);
  };
}

SnapshotOutcome snapshot_outcome(const TrialJob& job, const TrialRun& run) {
  if (!run.ran && job.grip.beyond_hand_strength) return SnapshotOutcome::beyond_hand_strength;
  if (run.result.physics_failure) return SnapshotOutcome::none;
  return run.result.held_after_shake ? SnapshotOutcome::held : SnapshotOutcome::dropped;
}

TrialDrawingContext trial_drawing_context(const RobotDescription& robot, const ObjectModel& object,
                                          const TablePlacement& table, const Eigen::Isometry3d& X_WO) {
  return {&robot, robot_appearance(robot.model), object_surface(object), table, X_WO};
}

namespace {

// The scenes of one trial's frames: the planned contacts ride with the object, touching links that were not
// planned are tinted, the outcome frames the picture.
class TrialScenes {
 public:
  TrialScenes(const TrialDrawingContext& context, const TrialJob& job, SnapshotOutcome outcome)
      : context_(context), job_(job), outcome_(outcome), hand_(hand_links(*context.robot)) {
    const RobotDescription& robot = *context.robot;
    for (const Contact& c : job.candidate.contacts) {
      if (c.part == HandPart::palm) planned_links_.push_back(robot.palm.link);
      else if (const int f = robot.finger_of(c.part); f >= 0)
        planned_links_.push_back(robot.fingers[static_cast<std::size_t>(f)].tip_link);
    }
  }

  RenderScene of(const std::vector<Eigen::Isometry3d>& X_WL, const std::vector<int>& drawn_links,
                 const Eigen::Isometry3d& X_WO, const std::vector<ContactMark>& contacts,
                 const std::vector<int>& touching) const {
    GraspScene scene;
    scene.X_WL = X_WL;
    scene.drawn_links = drawn_links;
    scene.X_WO = X_WO;
    scene.table = context_.table;
    for (const Contact& c : job_.candidate.contacts)
      scene.planned_contacts.push_back({X_WO * c.position, X_WO.linear() * c.normal, c.friction, c.part});
    scene.physics_contacts = contacts;
    for (int link : touching)
      if (std::find(planned_links_.begin(), planned_links_.end(), link) == planned_links_.end())
        scene.touching_links.push_back(link);
    scene.outcome = outcome_;
    ComposeOptions options;
    options.framed_links = hand_;
    return compose(scene, &context_.appearance, context_.object, options);
  }
  RenderScene of(const TrialFrame& frame) const {
    return of(frame.X_WL, frame.drawn_links, frame.X_WO, frame.contacts, frame.touching_links);
  }
  // The robot at the planned grasp, as the planner left it (no physics).
  RenderScene planned() const {
    const RobotPoses poses = robot_poses(*context_.robot, job_.pose.q, job_.pose.X_WP, job_.pose.arm_solved);
    return of(poses.X_WL, poses.drawn_links, context_.X_WO, {}, {});
  }

 private:
  const TrialDrawingContext& context_;
  const TrialJob& job_;
  SnapshotOutcome outcome_;
  std::vector<int> hand_, planned_links_;
};

// One camera for a whole trial, framing the hand and the object in every scene.
Camera trial_camera(const std::vector<RenderScene>& scenes, const ViewAngles& view, int width, int height) {
  RenderScene framing;
  for (const RenderScene& s : scenes) framing.items.insert(framing.items.end(), s.items.begin(), s.items.end());
  return frame_camera(framing, view, static_cast<double>(width) / height);
}

}  // namespace

std::vector<std::string> write_trial_media(const std::string& dir, const TrialJob& job, const TrialRun& run,
                                           const TrialRecorder* recorder, const TrialDrawingContext& context,
                                           const TrialMediaSettings& settings) {
  std::vector<std::string> files;
  const TrialScenes scenes(context, job, snapshot_outcome(job, run));
  const fs::path folder(dir);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw InputError(dir, "cannot create the trial's picture folder: " + ec.message());
  const RenderOptions key_options{settings.width, settings.height, 4};
  if (!run.ran || !recorder) {
    if (!settings.key_frames) return files;
    const std::vector<RenderScene> planned{scenes.planned()};
    write_png((folder / "1_planned.png").string(),
              render(planned[0], trial_camera(planned, settings.view, settings.width, settings.height), key_options));
    write_glb((folder / "planned.glb").string(), planned[0]);
    return {"1_planned.png", "planned.glb"};
  }
  if (settings.key_frames) {
    const std::vector<TrialFrame> frames = recorder->key_frames(run.result);
    std::vector<RenderScene> drawn;
    for (const TrialFrame& frame : frames) drawn.push_back(scenes.of(frame));
    if (!drawn.empty()) {
      const Camera camera = trial_camera(drawn, settings.view, settings.width, settings.height);
      for (std::size_t k = 0; k < frames.size(); ++k) {
        const std::string name = std::to_string(k + 1) + "_" + frames[k].label + ".png";
        write_png((folder / name).string(), render(drawn[k], camera, key_options));
        files.push_back(name);
      }
      write_glb((folder / "end.glb").string(), drawn.back());
      files.push_back("end.glb");
    }
  }
  const std::vector<TrialFrame>& samples = recorder->samples();
  if (settings.animation && !samples.empty()) {
    const AnimationSettings& size = settings.animation_size;
    std::vector<RenderScene> drawn;
    drawn.reserve(samples.size());
    for (const TrialFrame& frame : samples) drawn.push_back(scenes.of(frame));
    const Camera camera = trial_camera(drawn, settings.view, size.width, size.height);
    const RenderOptions options{size.width, size.height, 4};
    WebpAnimation animation(size);
    const double t0 = samples.front().time_s;
    int time_ms = -1;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      time_ms = std::max(time_ms + 1, static_cast<int>(std::lround(1e3 * (samples[k].time_s - t0))));
      animation.add_frame(render(drawn[k], camera, options), time_ms);
    }
    animation.finish((folder / "animation.webp").string(),
                     time_ms + static_cast<int>(std::lround(1e3 * recorder->sample_period_s())));
    files.push_back("animation.webp");
  }
  return files;
}

std::vector<std::vector<std::string>> draw_trial_snapshots(const std::string& dir, std::span<const TrialJob> trials,
                                                           std::span<const TrialRun> runs,
                                                           std::span<const TrialRecorder> recorders,
                                                           const TrialDrawingContext& context,
                                                           const TrialMediaSettings& settings, int jobs) {
  std::vector<std::vector<std::string>> files(trials.size());
  std::vector<std::string> errors(trials.size());
  // Each thread draws with its own OpenGL context (sim/render/renderer.hpp).
  for_each_index(trials.size(), worker_count(jobs, trials.size()), [&](std::size_t i) {
    try {
      const std::string folder = "trials/" + std::to_string(i);
      for (const std::string& name : write_trial_media((fs::path(dir) / folder).string(), trials[i], runs[i],
                                                       i < recorders.size() ? &recorders[i] : nullptr, context, settings))
        files[i].push_back(folder + "/" + name);
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
  });
  for (const std::string& e : errors)
    if (!e.empty()) throw InputError(dir, "cannot draw a trial: " + e);
  return files;
}

std::vector<std::string> trial_media_files(const std::string& dir, const std::string& folder) {
  std::vector<std::pair<int, std::string>> pictures;
  std::vector<std::string> scenes, animations;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(dir) / folder, ec)) {
    const std::string name = e.path().filename().string(), ext = e.path().extension().string();
    if (!e.is_regular_file()) continue;
    if (ext == ".png") pictures.emplace_back(std::atoi(name.c_str()), name);
    else if (ext == ".glb") scenes.push_back(name);
    else if (ext == ".webp") animations.push_back(name);
  }
  std::sort(pictures.begin(), pictures.end());
  std::sort(scenes.begin(), scenes.end());
  std::sort(animations.begin(), animations.end());
  std::vector<std::string> files;
  for (const auto& [k, name] : pictures) files.push_back(folder + "/" + name);
  for (const std::string& name : scenes) files.push_back(folder + "/" + name);
  for (const std::string& name : animations) files.push_back(folder + "/" + name);
  return files;
}

}  // namespace graspsim::pipeline
