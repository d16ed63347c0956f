#pragma once
// Prediction against physics, counted: the confusion matrix (predicted force closure x held after the shake)
// overall and per grasp type, success per J and epsilon bin, and the agreement rate. Pure functions over typed
// trial records; the same records in the same order give the same values.
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "objects/grasp.hpp"

namespace graspsim::pipeline {

// What statistics need of one trial.
struct TrialRecord {
  GraspType type = GraspType::pinch;
  bool force_closure = false;      // predicted
  std::optional<double> J;         // force closure only; nullopt when unbounded
  bool J_unbounded = false;
  std::optional<double> epsilon;   // force closure only
  bool held = false;               // observed: held after the shake
  bool physics_failure = false;    // the trial left the simulation's bounds: counted apart, compared with nothing
  bool beyond_hand_strength = false;  // not simulated: counted apart, compared with nothing
  // Force-limited scales: on the planned contacts with the commanded forces (predicted; >= 1: held), and on the
  // contacts made with the forces measured at the end of the grip (nullopt: not measured).
  double predicted_scale = 0.0;
  std::optional<double> execution_scale{};
  // Each test phase that ran ("gravity", "torque", "weak_direction"): the predicted scale of its own loads and
  // whether the grasp held through it (having held until it began).
  struct Phase {
    std::string name;
    double predicted_scale = 0.0;
    bool held = false;
  };
  std::vector<Phase> phases{};
};

// How often a prediction matched the outcome.
struct Agreement {
  int compared = 0, agreed = 0;
  void add(bool predicted_held, bool held) { ++compared, agreed += predicted_held == held; }
  std::optional<double> rate() const { return compared ? std::optional<double>(double(agreed) / compared) : std::nullopt; }
};

// The three comparisons: plain force closure; force-limited s >= 1 on the planned contacts with the commanded
// forces (checks the planner), outside the marginal band 0.8 <= s <= 1.25 and within it; the same on the contacts
// made with the measured forces (checks the execution).
struct AgreementSet {
  Agreement force_closure, force_limited, force_limited_outside_marginal, force_limited_marginal, execution;
};
inline constexpr double kMarginalLow = 0.8, kMarginalHigh = 1.25;

struct Confusion {
  int fc_held = 0, fc_dropped = 0, nfc_held = 0, nfc_dropped = 0;
  int trials() const { return fc_held + fc_dropped + nfc_held + nfc_dropped; }
};

// Trials whose value lies in [min, max) (max = +inf for the last bin).
struct SuccessBin {
  double min = 0.0, max = std::numeric_limits<double>::infinity();
  int trials = 0, held = 0;
  std::optional<double> success_rate() const {  // held / trials; nullopt for an empty bin
    return trials ? std::optional<double>(double(held) / trials) : std::nullopt;
  }
};

// The bin edges: J [0, 0.5, 1, 2, inf), epsilon [0, 0.01, 0.03, 0.1, inf).
std::vector<SuccessBin> j_bins();
std::vector<SuccessBin> epsilon_bins();
// The force-limited scale's bins (the predicted min_resisted_scale): [0, 0.5, 1, 2, 4, inf).
std::vector<SuccessBin> scale_bins();

struct ValidateStatistics {
  int trials = 0;            // every trial, physics failures included
  int physics_failures = 0;  // trials that ended in a physics failure: in no matrix, bin or rate below
  Confusion confusion;
  std::map<GraspType, Confusion> by_type;  // only the types that ran
  // Force-closure trials only: by J (bounded J), those with J unbounded, and by epsilon.
  std::vector<SuccessBin> by_J = j_bins();
  SuccessBin J_unbounded;
  std::vector<SuccessBin> by_epsilon = epsilon_bins();
  // Every compared trial by its predicted force-limited scale.
  std::vector<SuccessBin> by_scale = scale_bins();
  int beyond_hand_strength = 0;  // not simulated: in no matrix, bin or rate
  std::map<GraspType, int> beyond_hand_strength_by_type;  // the same per type (only the types that have any)
  AgreementSet agreement;
  std::map<GraspType, AgreementSet> agreement_by_type;
  std::map<std::string, Agreement> force_limited_by_phase;  // prediction against held after that phase
  int compared() const { return trials - physics_failures - beyond_hand_strength; }  // trials whose physics says something
  // (fc held + non-fc dropped) / compared trials; nullopt without any.
  std::optional<double> agreement_rate() const {
    return compared() ? std::optional<double>(double(confusion.fc_held + confusion.nfc_dropped) / compared())
                      : std::nullopt;
  }
};

// Adds one trial to a confusion matrix.
void count(Confusion& confusion, bool force_closure, bool held);

ValidateStatistics validate_statistics(std::span<const TrialRecord> records);

}  // namespace graspsim::pipeline
