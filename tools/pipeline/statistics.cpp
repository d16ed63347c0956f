#include "pipeline/statistics.hpp"

namespace graspsim::pipeline {

std::vector<SuccessBin> j_bins() {
  const double inf = std::numeric_limits<double>::infinity();
  return {{0.0, 0.5}, {0.5, 1.0}, {1.0, 2.0}, {2.0, inf}};
}

std::vector<SuccessBin> epsilon_bins() {
  const double inf = std::numeric_limits<double>::infinity();
  return {{0.0, 0.01}, {0.01, 0.03}, {0.03, 0.1}, {0.1, inf}};
}

std::vector<SuccessBin> scale_bins() {
  const double inf = std::numeric_limits<double>::infinity();
  return {{0.0, 0.5}, {0.5, 1.0}, {1.0, 2.0}, {2.0, 4.0}, {4.0, inf}};
}

void count(Confusion& c, bool fc, bool held) { (fc ? (held ? c.fc_held : c.fc_dropped) : (held ? c.nfc_held : c.nfc_dropped))++; }

namespace {

void add_to_bins(std::vector<SuccessBin>& bins, double value, bool held) {
  for (SuccessBin& b : bins)
    if (value >= b.min && value < b.max) ++b.trials, b.held += held;
}

}  // namespace

ValidateStatistics validate_statistics(std::span<const TrialRecord> records) {
  ValidateStatistics s;
  s.trials = static_cast<int>(records.size());
  for (const TrialRecord& r : records) {
    if (r.physics_failure) {
      ++s.physics_failures;
      continue;
    }
    if (r.beyond_hand_strength) {
      ++s.beyond_hand_strength;
      ++s.beyond_hand_strength_by_type[r.type];
      continue;
    }
    const bool predicted = r.predicted_scale >= 1.0;
    const bool marginal = r.predicted_scale >= kMarginalLow && r.predicted_scale <= kMarginalHigh;
    for (AgreementSet* a : {&s.agreement, &s.agreement_by_type[r.type]}) {
      a->force_closure.add(r.force_closure, r.held);
      a->force_limited.add(predicted, r.held);
      (marginal ? a->force_limited_marginal : a->force_limited_outside_marginal).add(predicted, r.held);
      if (r.execution_scale) a->execution.add(*r.execution_scale >= 1.0, r.held);
    }
    for (const TrialRecord::Phase& p : r.phases) s.force_limited_by_phase[p.name].add(p.predicted_scale >= 1.0, p.held);
    add_to_bins(s.by_scale, r.predicted_scale, r.held);
    count(s.confusion, r.force_closure, r.held);
    count(s.by_type[r.type], r.force_closure, r.held);
    if (!r.force_closure) continue;
    if (r.J_unbounded) {
      ++s.J_unbounded.trials;
      s.J_unbounded.held += r.held;
    } else if (r.J) {
      add_to_bins(s.by_J, *r.J, r.held);
    }
    if (r.epsilon) add_to_bins(s.by_epsilon, *r.epsilon, r.held);
  }
  return s;
}

}  // namespace graspsim::pipeline
