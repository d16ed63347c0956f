#pragma once
// Key frames of physics trials, recorded from the trial's state through TrialSettings::on_step and drawn after the
// trial: reading the World only, so recording never changes the physics or the results.
//
// Frames recorded: the state at the first step of every phase (so the end of the one before) and a sample every
// sample_period_s. Key frames picked from them: pre_grasp (the approach begins), closed (the lift begins), lifted
// (the gravity test begins, or the shake when there is none), after_gravity (the shake begins), end (the last
// sample: after the shake), and drop (the first sample at or after the drop time, else the last one, which then
// stands for the end too) when the object was dropped.
// Frames: W the world (the robot's root link frame). Units: m, s.
#include <Eigen/Geometry>
#include <span>
#include <string>
#include <vector>

#include "objects/object_model.hpp"
#include "pipeline/trial_runner.hpp"
#include "pipeline/validate_plan.hpp"
#include "robots/hand_description.hpp"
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

// One trial's recorder; its record() is what on_step calls (one thread per trial).
class TrialRecorder {
 public:
  explicit TrialRecorder(double sample_period_s = 0.05) : period_s_(sample_period_s) {}
  void record(const World& world, const std::string& phase);
  // The key frames of the finished trial, in time order.
  std::vector<TrialFrame> key_frames(const TrialResult& result) const;

 private:
  TrialFrame capture(const World& world, std::string label) const;
  double period_s_;
  std::string phase_;
  double next_sample_s_ = 0.0;
  std::vector<TrialFrame> phase_starts_, samples_;
};

// Draws a trial's key frames as DIR/<k>_<label>.png (k from 1) and its end state as DIR/end.glb, one camera for
// every frame (framing the hand and the object in all of them), the planned contacts (object
// frame) moved with the object, the links that touched without being planned tinted, and the outcome as the
// frame colour. Returns the file names written, pictures first.
struct TrialPictureSettings {
  int width = 480, height = 360;
  ViewAngles view;
};
std::vector<std::string> write_trial_pictures(const std::string& dir, const std::vector<TrialFrame>& frames,
                                              const RobotDescription& robot, const RobotAppearance& appearance,
                                              const std::shared_ptr<const TriangleMesh>& object,
                                              const std::vector<Contact>& planned_contacts,
                                              const TablePlacement& table, SnapshotOutcome outcome,
                                              const TrialPictureSettings& settings = {});

// Makes settings.on_step feed the recorder (after any observer already attached).
void attach_recorder(TrialRecorder& recorder, TrialSettings& settings);

// The outcome a trial's pictures are framed in: held (after the shake), dropped, or none for a physics failure.
SnapshotOutcome snapshot_outcome(const TrialResult& result);

// Every trial's pictures into <dir>/trials/<trial index>/ (write_trial_pictures, the trial's planned contacts);
// per trial, the files written relative to dir.
std::vector<std::vector<std::string>> draw_trial_snapshots(const std::string& dir, std::span<const TrialJob> trials,
                                                           std::span<const TrialRun> runs,
                                                           std::span<const TrialRecorder> recorders,
                                                           const RobotDescription& robot, const ObjectModel& object,
                                                           const TablePlacement& table);

}  // namespace graspsim::pipeline
