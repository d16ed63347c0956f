#pragma once
// Running physics trials in parallel. The world description (robot, object, table, physics) is built once and
// shared read-only by every trial; what differs per trial (a floating hand's start pose, the values its spread
// joints are welded at) is the trial's WorldStart. Each trial runs in its own World on one of `jobs` threads; results land by index, so the
// number of threads never changes a result. Wall-clock times are measured and reported, never used to decide.
// This file is where the pipeline calls into sim/world.hpp and sim/trial.hpp.
//
// Frames: W world (the robot's root link frame, z up), O object. Units: m, s.
#include <Eigen/Geometry>
#include <functional>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "objects/object_model.hpp"
#include "pipeline/validate_plan.hpp"
#include "robots/grasp_pose.hpp"
#include "robots/hand_description.hpp"
#include "sim/physics_settings.hpp"
#include "sim/trial.hpp"
#include "sim/world.hpp"
#include "sim/world_model.hpp"

namespace graspsim::pipeline {

// The world every trial of a run starts from.
struct TrialWorld {
  std::shared_ptr<const WorldModel> model;
};

// Builds the shared world for the object at X_WO standing on the placement's table, before any trial runs, so
// that a robot or object Bullet cannot take is reported (InputError, status 2) first. With
// physics.lock_spread_joints, the description's spread joints are welded (each trial gives their values). The
// object's collider is built with physics.collider, through the cache folder when one is given
// (sim/collider.hpp); WorldModel::object_collider says how it was made.
TrialWorld make_trial_world(const RobotDescription& robot, const ObjectModel& object, const Eigen::Isometry3d& X_WO,
                            const TablePlacement& placement, const PhysicsSettings& physics, double friction,
                            bool floating_hand,
                            const std::optional<std::filesystem::path>& collider_cache = std::nullopt);

struct TrialRun {
  TrialResult result;
  double wall_s = 0.0;  // wall-clock time of this trial [s]
  bool ran = true;      // false: not simulated (its grip is beyond the hand's strength)
  // A record read back (results.jsonl): the force-limited scale on the contacts made, which its contacts are not
  // read back to recompute.
  std::optional<double> execution_scale;
};

// Fills every trial's grip from the shared world (the object's mass and centre of mass, the joints' effort
// limits): with policy.force_control the finger normal-force targets, the torque-probe lever and the
// weak-direction probe go into its TrialGrasp (see grip_plan.hpp); the prediction goes into TrialJob::grip.
void plan_grips(std::vector<TrialJob>& trials, const RobotDescription& robot, const TrialWorld& world,
                const Eigen::Isometry3d& X_WO, const GripPolicy& policy);

// `instrument`, when set, is called with each trial's index and its own copy of the settings before it runs (to
// attach an on_step observer, e.g. a TrialRecorder; pipeline/trial_snapshots.hpp).
using TrialInstrument = std::function<void(std::size_t trial, TrialSettings& settings)>;
// Called from a worker thread as each trial finishes (trial index, its run); must be thread-safe.
using TrialFinished = std::function<void(std::size_t, const TrialRun&)>;

// Runs one trial (index i of its run: GRASPSIM_TRACE below) in its own World. Throws what the trial throws. A
// trial whose grip is beyond the hand's strength is not simulated (TrialRun::ran false).
TrialRun run_one_trial(const TrialWorld& world, const TrialJob& trial, const TrialSettings& settings, std::size_t i,
                       const TrialInstrument& instrument = {});

// Runs every trial on `jobs` threads
// (>= 1). Returns one TrialRun per trial, in trial order. A trial that throws makes the whole call throw
// std::runtime_error("trial I: what") after every thread has finished.
// GRASPSIM_TRACE=<trial index> prints a line every 100 steps of that trial on stderr (diagnostics only).
// on_finished (optional) hears of every trial that did not throw, in completion order.
std::vector<TrialRun> run_trials(const TrialWorld& world, std::span<const TrialJob> trials, const TrialSettings& settings,
                                 int jobs, const TrialInstrument& instrument = {}, const TrialFinished& on_finished = {});

}  // namespace graspsim::pipeline
