#pragma once
// Pictures of physics trials, recorded from the trial's state through TrialSettings::on_step and drawn after the
// trial: reading the World only, so recording never changes the physics or the results.
//
// Frames recorded: the state at the first step of every phase (so the end of the one before) and a sample at
// every multiple of sample_period_s of simulated time (the first step at or after it). Key frames picked from
// them: pre_grasp (the approach begins), closed (the lift begins), lifted (the gravity test begins, or the shake
// when there is none), after_gravity (the shake begins), end (the last sample: after the shake), and drop (the
// first sample at or after the drop time, else the last one, which then stands for the end too) when the object
// was dropped. The animation is every sample, in time order.
// Frames: W the world (the robot's root link frame). Units: m, s (animation times in ms of simulated time).
#include <Eigen/Geometry>
#include <span>
#include <string>
#include <vector>

#include "objects/object_model.hpp"
#include "pipeline/trial_runner.hpp"
#include "pipeline/validate_plan.hpp"
#include "robots/hand_description.hpp"
#include "sim/render/animation.hpp"
#include "sim/render/grasp_scene.hpp"
#include "sim/trial.hpp"
#include "sim/world.hpp"
#include "sim/world_model.hpp"

namespace graspsim::pipeline {

struct TrialFrame {
  std::string label;  // "pre_grasp", "closed", "lifted", "after_gravity", "end", "drop"; recorded: "start_<phase>"
  double time_s = 0.0;  // simulated
  std::vector<Eigen::Isometry3d> X_WL;  // per RobotModel link (identity where not simulated)
  std::vector<int> drawn_links;         // the simulated links
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  std::vector<ContactMark> contacts;    // hand-object contact points physics made (normals into the object)
  std::vector<int> touching_links;      // links of the hand bodies touching the object
};

// The animation's frame rate: 20 frames per second of simulated time.
inline constexpr double kAnimationPeriod_s = 0.05;

// One trial's recorder; its record() is what on_step calls (one thread per trial).
class TrialRecorder {
 public:
  explicit TrialRecorder(double sample_period_s = kAnimationPeriod_s) : period_s_(sample_period_s) {}
  void record(const World& world, const std::string& phase);
  // The key frames of the finished trial, in time order.
  std::vector<TrialFrame> key_frames(const TrialResult& result) const;
  // Every sample, in time order (the animation's frames).
  const std::vector<TrialFrame>& samples() const { return samples_; }
  double sample_period_s() const { return period_s_; }

 private:
  TrialFrame capture(const World& world, std::string label) const;
  double period_s_;
  std::string phase_;
  long next_sample_ = 0;  // index of the next sample time (next_sample_ * period_s_)
  std::vector<TrialFrame> phase_starts_, samples_;
};

// Makes settings.on_step feed the recorder (after any observer already attached).
void attach_recorder(TrialRecorder& recorder, TrialSettings& settings);

// What to draw of a trial, and how big.
struct TrialMediaSettings {
  bool key_frames = true;  // <k>_<label>.png and end.glb (a trial not simulated: 1_planned.png and planned.glb)
  bool animation = false;  // animation.webp: every sample, 20 frames per simulated second
  int width = 480, height = 360;  // key frames
  AnimationSettings animation_size{320, 240, 60.0f, 2};
  ViewAngles view;
};

// The outcome a trial's pictures are framed in: beyond the hand's strength (not simulated), held (after the
// shake), dropped, or none for a physics failure.
SnapshotOutcome snapshot_outcome(const TrialJob& job, const TrialRun& run);

// The scene every picture of one run shares: the robot's and the object's meshes, made once.
struct TrialDrawingContext {
  const RobotDescription* robot = nullptr;
  RobotAppearance appearance;
  std::shared_ptr<const TriangleMesh> object;
  TablePlacement table;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  // where the plan put the object (planner views)
};
TrialDrawingContext trial_drawing_context(const RobotDescription& robot, const ObjectModel& object,
                                          const TablePlacement& table, const Eigen::Isometry3d& X_WO);

// Draws one trial into `dir` (created): the key frames as <k>_<label>.png (k from 1) and the end state as
// end.glb, one camera for every frame (framing the hand and the object in all of them), the planned contacts
// (object frame) moved with the object, the links that touched without being planned tinted, and the outcome as
// the frame colour; with settings.animation, animation.webp. A trial that was not simulated (beyond the hand's
// strength) is drawn as the planner left it: the robot at the grasp, the planned contacts, framed orange
// (1_planned.png, planned.glb; no animation). `recorder` may be null for such a trial. Returns the file names
// written (pictures first, then the scene, then the animation). Throws InputError when a file cannot be written.
std::vector<std::string> write_trial_media(const std::string& dir, const TrialJob& job, const TrialRun& run,
                                           const TrialRecorder* recorder, const TrialDrawingContext& context,
                                           const TrialMediaSettings& settings = {});

// Every trial's pictures into <dir>/trials/<trial index>/ (write_trial_media) on `jobs` threads; per trial, the
// files written relative to dir.
std::vector<std::vector<std::string>> draw_trial_snapshots(const std::string& dir, std::span<const TrialJob> trials,
                                                           std::span<const TrialRun> runs,
                                                           std::span<const TrialRecorder> recorders,
                                                           const TrialDrawingContext& context,
                                                           const TrialMediaSettings& settings, int jobs);

// The media files of a trial folder as write_trial_media wrote them (also those of an earlier run or another
// shard): pictures in frame order, then scenes, then the animation; names relative to `dir`. Empty when the
// folder does not exist.
std::vector<std::string> trial_media_files(const std::string& dir, const std::string& folder);

}  // namespace graspsim::pipeline
