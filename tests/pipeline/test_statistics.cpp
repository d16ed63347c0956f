// Statistics over hand-made trial records: confusion counts overall and by type, J and epsilon bins, agreement.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pipeline/statistics.hpp"

namespace graspsim::pipeline {
namespace {

TrialRecord fc(GraspType type, std::optional<double> J, std::optional<double> epsilon, bool held) {
  return {type, true, J, false, epsilon, held};
}
TrialRecord non_fc(GraspType type, bool held) { return {type, false, std::nullopt, false, std::nullopt, held}; }

TEST(Statistics, ZeroTrials) {
  const ValidateStatistics s = validate_statistics({});
  EXPECT_EQ(s.trials, 0);
  EXPECT_EQ(s.confusion.trials(), 0);
  EXPECT_TRUE(s.by_type.empty());
  EXPECT_FALSE(s.agreement_rate());
  ASSERT_EQ(s.by_J.size(), 4u);
  ASSERT_EQ(s.by_epsilon.size(), 4u);
  for (const SuccessBin& b : s.by_J) EXPECT_FALSE(b.success_rate());
  for (const SuccessBin& b : s.by_epsilon) EXPECT_FALSE(b.success_rate());
  EXPECT_FALSE(s.J_unbounded.success_rate());
}

TEST(Statistics, BinEdges) {
  const std::vector<SuccessBin> j = j_bins(), e = epsilon_bins();
  const double edges_j[] = {0.0, 0.5, 1.0, 2.0}, edges_e[] = {0.0, 0.01, 0.03, 0.1};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(j[i].min, edges_j[i]);
    EXPECT_EQ(e[i].min, edges_e[i]);
    if (i + 1 < 4) {
      EXPECT_EQ(j[i].max, edges_j[i + 1]);
      EXPECT_EQ(e[i].max, edges_e[i + 1]);
    }
  }
  EXPECT_TRUE(std::isinf(j.back().max));
  EXPECT_TRUE(std::isinf(e.back().max));
}

TEST(Statistics, KnownCounts) {
  const std::vector<TrialRecord> records = {
      fc(GraspType::pinch, 0.3, 0.005, true),     // J bin 0, eps bin 0, held
      fc(GraspType::pinch, 0.5, 0.01, false),     // J bin 1 (lower edge inclusive), eps bin 1
      fc(GraspType::pinch, 2.5, 0.2, true),       // J bin 3, eps bin 3
      non_fc(GraspType::pinch, false),            // agrees
      non_fc(GraspType::spherical, true),         // disagrees
      {GraspType::spherical, true, std::nullopt, true, 0.05, true},  // J unbounded, eps bin 2
      fc(GraspType::spherical, 1.0, std::nullopt, false),            // J bin 2, no epsilon
  };
  const ValidateStatistics s = validate_statistics(records);
  EXPECT_EQ(s.trials, 7);
  EXPECT_EQ(s.confusion.fc_held, 3);
  EXPECT_EQ(s.confusion.fc_dropped, 2);
  EXPECT_EQ(s.confusion.nfc_held, 1);
  EXPECT_EQ(s.confusion.nfc_dropped, 1);
  ASSERT_EQ(s.by_type.size(), 2u);
  const Confusion& pinch = s.by_type.at(GraspType::pinch);
  EXPECT_EQ(pinch.fc_held, 2);
  EXPECT_EQ(pinch.fc_dropped, 1);
  EXPECT_EQ(pinch.nfc_held, 0);
  EXPECT_EQ(pinch.nfc_dropped, 1);
  const Confusion& spherical = s.by_type.at(GraspType::spherical);
  EXPECT_EQ(spherical.fc_held, 1);
  EXPECT_EQ(spherical.fc_dropped, 1);
  EXPECT_EQ(spherical.nfc_held, 1);
  EXPECT_EQ(spherical.nfc_dropped, 0);
  // (fc held + non-fc dropped) / trials
  EXPECT_EQ(s.agreement_rate(), 4.0 / 7.0);

  const int j_trials[] = {1, 1, 1, 1}, j_held[] = {1, 0, 0, 1};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(s.by_J[i].trials, j_trials[i]) << i;
    EXPECT_EQ(s.by_J[i].held, j_held[i]) << i;
  }
  EXPECT_EQ(s.by_J[0].success_rate(), 1.0);
  EXPECT_EQ(s.by_J[1].success_rate(), 0.0);
  EXPECT_EQ(s.J_unbounded.trials, 1);
  EXPECT_EQ(s.J_unbounded.held, 1);
  const int e_trials[] = {1, 1, 1, 1}, e_held[] = {1, 0, 1, 1};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(s.by_epsilon[i].trials, e_trials[i]) << i;
    EXPECT_EQ(s.by_epsilon[i].held, e_held[i]) << i;
  }
}

// A physics failure is counted apart: in no matrix, bin or rate, whatever its prediction and held flag.
TEST(Statistics, PhysicsFailuresAreLeftOutOfTheComparison) {
  TrialRecord failed = fc(GraspType::pinch, 0.3, 0.005, false);
  failed.physics_failure = true;
  TrialRecord failed_nfc = non_fc(GraspType::spherical, false);
  failed_nfc.physics_failure = true;
  const std::vector<TrialRecord> records = {fc(GraspType::pinch, 0.3, 0.005, true), non_fc(GraspType::pinch, true),
                                            failed, failed_nfc};
  const ValidateStatistics s = validate_statistics(records);
  EXPECT_EQ(s.trials, 4);
  EXPECT_EQ(s.physics_failures, 2);
  EXPECT_EQ(s.compared(), 2);
  EXPECT_EQ(s.confusion.trials(), 2);
  EXPECT_EQ(s.confusion.nfc_dropped, 0);
  EXPECT_EQ(s.by_type.count(GraspType::spherical), 0u);
  EXPECT_EQ(s.by_J[0].trials, 1);
  EXPECT_EQ(s.agreement_rate(), 0.5);
  failed.physics_failure = failed_nfc.physics_failure = true;
  const std::vector<TrialRecord> only_failures = {failed, failed_nfc};
  EXPECT_FALSE(validate_statistics(only_failures).agreement_rate().has_value());
}

// Non-force-closure trials never enter the bins, whatever their values.
TEST(Statistics, BinsCountForceClosureOnly) {
  const std::vector<TrialRecord> records = {{GraspType::pinch, false, 1.5, false, 0.05, true}};
  const ValidateStatistics s = validate_statistics(records);
  for (const SuccessBin& b : s.by_J) EXPECT_EQ(b.trials, 0);
  for (const SuccessBin& b : s.by_epsilon) EXPECT_EQ(b.trials, 0);
  EXPECT_EQ(s.agreement_rate(), 0.0);
}

// Three comparisons of the same trials: plain force closure, the force-limited scale on the planned contacts
// (its marginal band 0.8 <= s <= 1.25 counted apart) and on the contacts made; each test phase against its own
// loads' scale; trials beyond the hand's strength in none of them.
TEST(Statistics, AgreementThreeWaysWithTheMarginalBandApartAndPerPhase) {
  auto record = [](bool force_closure, double predicted, std::optional<double> executed, bool held) {
    TrialRecord r;
    r.force_closure = force_closure;
    r.predicted_scale = predicted;
    r.execution_scale = executed;
    r.held = held;
    r.phases.push_back({"gravity", predicted, held});
    return r;
  };
  std::vector<TrialRecord> records = {
      record(true, 2.5, 2.0, true),    // all three agree
      record(true, 2.5, 0.6, false),   // the plan said held; the execution explains the drop
      record(true, 1.1, 1.2, true),    // marginal, agrees
      record(false, 0.0, 0.0, false),  // not force closure, dropped: all agree
      record(false, 0.0, std::nullopt, true),  // held against every prediction; no execution measured
  };
  TrialRecord beyond = record(true, 0.5, std::nullopt, false);
  beyond.beyond_hand_strength = true;
  records.push_back(beyond);
  const ValidateStatistics s = validate_statistics(records);
  EXPECT_EQ(s.beyond_hand_strength, 1);
  ASSERT_EQ(s.beyond_hand_strength_by_type.size(), 1u);
  EXPECT_EQ(s.beyond_hand_strength_by_type.at(beyond.type), 1);
  EXPECT_EQ(s.compared(), 5);
  const AgreementSet& a = s.agreement;
  EXPECT_EQ(a.force_closure.compared, 5);
  EXPECT_EQ(a.force_closure.agreed, 3);
  EXPECT_EQ(a.force_limited.agreed, 3);
  EXPECT_EQ(a.force_limited_marginal.compared, 1);
  EXPECT_EQ(a.force_limited_marginal.agreed, 1);
  EXPECT_EQ(a.force_limited_outside_marginal.compared, 4);
  EXPECT_EQ(a.force_limited_outside_marginal.agreed, 2);
  EXPECT_EQ(a.execution.compared, 4);
  EXPECT_EQ(a.execution.agreed, 4);
  EXPECT_EQ(a.execution.rate(), 1.0);
  ASSERT_EQ(s.force_limited_by_phase.count("gravity"), 1u);
  EXPECT_EQ(s.force_limited_by_phase.at("gravity").compared, 5);
  EXPECT_EQ(s.force_limited_by_phase.at("gravity").agreed, 3);
}

TEST(Statistics, SuccessRateOfABin) {
  SuccessBin b;
  b.trials = 4;
  b.held = 3;
  EXPECT_EQ(b.success_rate(), 0.75);
}

}  // namespace
}  // namespace graspsim::pipeline
