// Prediction against physics end to end: every record carries the force-limited prediction and the three
// comparisons; the force-controlled and the spring grip deliver their targets; the summary counts agreement three
// ways.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/command.hpp"

namespace {

using graspsim::test::read_file;
using nlohmann::json;

std::vector<json> validate_records(const std::string& scenario, const std::filesystem::path& dir, json& summary,
                                   std::string* printed = nullptr) {
  std::filesystem::remove_all(dir);
  const auto r = graspsim::test::run_graspsim("validate " + scenario + " --jobs 2 --out " + dir.string(), dir.parent_path());
  EXPECT_EQ(r.status, 0) << r.err;
  if (printed) *printed = r.out;
  std::vector<json> records;
  std::istringstream lines(read_file(dir / "results.jsonl"));
  for (std::string line; std::getline(lines, line);) records.push_back(json::parse(line));
  summary = json::parse(read_file(dir / "summary.json"));
  return records;
}

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("graspsim_fidelity_" + std::to_string(::getpid())) / name;
}

// On the ball, the hand's fingertips meet the sphere at points: each finger's measured normal force (lifted,
// before the tests) is within 10% of its target, and the predicted scale of a force-closure grasp is >= 2 (the
// targets' safety factor at 0.8 mu, more at mu).
TEST(ValidateFidelity, ForceControlledGripDeliversItsTargetsOnTheBall) {
  json summary;
  const auto records = validate_records(std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/regression/ball_floating.yaml",
                                        scratch("ball"), summary);
  int checked = 0;
  for (const json& r : records) {
    if (r["outcome"] != "held" && r["outcome"] != "dropped") continue;
    if (r["observed"]["phases"][1]["held"] != true) continue;  // lost in the lift: no lifted grip to measure
    // Targets per contact; the ball's contacts are all fingers, in finger order thumb, F1, F2 of the plan.
    double target_total = 0.0, measured_total = 0.0;
    for (const json& f : r["predicted"]["grip_normal_force_n"]) target_total += f.get<double>();
    for (const json& f : r["observed"]["grip_finger_normal_force_n"]) {
      measured_total += f.get<double>();
      EXPECT_GT(f.get<double>(), 0.0);
    }
    EXPECT_NEAR(measured_total, target_total, 0.1 * target_total) << r.dump();
    for (const json& f : r["observed"]["grip_finger_normal_force_n"])
      EXPECT_NEAR(f.get<double>(), target_total / 3.0, 0.1 * target_total / 3.0) << r.dump();
    if (r["predicted"]["force_closure"] == true) {
      EXPECT_GE(r["predicted"]["min_resisted_scale"].get<double>(), 2.0);
    }
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

// The default spring grip is sized to the targets, which scale with the object's weight: the same can planned
// the same way at twice the mass gets twice the targets, and on its line contacts the fingers press with their
// targets' total within 10% (measured at the end of the hold, before the tests).
TEST(ValidateFidelity, SpringGripPressesWithTargetsThatScaleWithTheWeight) {
  const std::filesystem::path root = scratch("weight");
  std::filesystem::create_directories(root);
  std::vector<std::vector<double>> target_totals, measured_totals;
  for (const double mass_kg : {0.075, 0.15}) {
    const std::string name = "can_" + std::to_string(static_cast<int>(mass_kg * 1000));
    std::ofstream(root / (name + ".yaml")) << "name: " << name << "\nprimitive: {type: cylinder, radius: 0.034, "
                                           << "height: 0.102}\nmass: " << mass_kg << "\nfriction: 0.5\n";
    std::ofstream(root / (name + "_scenario.yaml"))
        << "object: " << name << ".yaml\nmode: arm\ntypes: [pinch]\ngrasps: 2\nrejected_fraction: 0\nseed: 3\n"
        << "test: {hold: 0.5, gravity_test: false, torque_test: false, shake_test: false}\n";
    json summary;
    const auto records = validate_records((root / (name + "_scenario.yaml")).string(), root / name, summary);
    std::vector<double> targets, measured;
    for (const json& r : records) {
      ASSERT_EQ(r["outcome"], "held") << r.dump();
      double target_total = 0.0, measured_total = 0.0;
      for (const json& f : r["predicted"]["grip_normal_force_n"]) target_total += f.get<double>();
      for (const json& f : r["observed"]["grip_finger_normal_force_n"]) measured_total += f.get<double>();
      EXPECT_NEAR(measured_total, target_total, 0.10 * target_total) << r.dump();
      targets.push_back(target_total);
      measured.push_back(measured_total);
    }
    ASSERT_FALSE(targets.empty());
    target_totals.push_back(targets);
    measured_totals.push_back(measured);
  }
  ASSERT_EQ(target_totals[0].size(), target_totals[1].size());
  for (std::size_t i = 0; i < target_totals[0].size(); ++i) {
    EXPECT_NEAR(target_totals[1][i], 2.0 * target_totals[0][i], 1e-6 * target_totals[1][i]);
    EXPECT_NEAR(measured_totals[1][i] / measured_totals[0][i], 2.0, 0.3);
  }
}

// Each finger's springs are rescaled until it presses with its own target: on the can's spherical grasps, where
// J^T f preloads alone left the thumb at 0.85-0.89 of its target on four of the six, every finger of every grip
// ends the hold within 10% of its target.
TEST(ValidateFidelity, SpringGripGivesEachFingerItsTargetOnTheCansSphericalGrasps) {
  const std::filesystem::path root = scratch("spherical");
  std::filesystem::create_directories(root);
  std::ofstream(root / "scenario.yaml")
      << "object: " << GRASPSIM_SOURCE_DIR << "/objects/examples/can.yaml\nmode: arm\ntypes: [spherical]\n"
      << "grasps: 6\nrejected_fraction: 0\nseed: 1\n"
      << "test: {gravity_test: false, torque_test: false, shake_test: false}\n";
  json summary;
  const auto records = validate_records((root / "scenario.yaml").string(), root / "out", summary);
  int checked = 0;
  for (const json& r : records) {
    if (r["outcome"] != "held") continue;
    const json& e = r["observed"]["execution"];
    ASSERT_EQ(e["grip_delivered_ratio"].size(), 3u) << r.dump();
    for (const json& ratio : e["grip_delivered_ratio"]) EXPECT_NEAR(ratio.get<double>(), 1.0, 0.1) << r.dump();
    EXPECT_TRUE(e["grip_within_tolerance"].get<bool>());
    EXPECT_FALSE(r["observed"]["grip_short_of_target"].get<bool>());
    ++checked;
  }
  EXPECT_GE(checked, 4);
  EXPECT_EQ(summary["execution"]["grips_within_tolerance"], checked);
}

// The thumb-supported pinch on a 200 g can: the thumb, pressing on a side of its own, touches before F1 and F2
// (which face each other across the can). Pressing lightly once touched (touch_hold_fraction, 0.1 of its effort),
// it waits for them and the can stays near where it stood: every grip ends with the can within 6 mm of where the
// plan had it (3.6-5.4 mm measured). Pressing on with the closing effort (0.2, as touch_effort_fraction), the
// thumb pushed it farther on every grasp (6.4-10.2 mm) before the others arrived.
// (The shipped 350 g can is beyond the hand's strength for this pinch no deeper than the fingertips reach below
// the rim.)
TEST(ValidateFidelity, TheFingerThatTouchesFirstDoesNotPushTheCanBeforeTheOthersArrive) {
  const std::filesystem::path root = scratch("touch");
  std::filesystem::create_directories(root);
  std::ofstream(root / "light_can.yaml") << "name: light_can\nprimitive: {type: cylinder, radius: 0.034, "
                                         << "height: 0.102}\nmass: 0.2\nfriction: 0.5\n";
  auto offsets_mm = [&](const std::string& hold) {
    const std::string name = "scenario" + hold + ".yaml";
    std::ofstream(root / name) << "object: light_can.yaml\nmode: arm\n"
                               << "types: [thumb_supported_pinch]\ngrasps: 6\nrejected_fraction: 0\nseed: 1\n"
                               << "test: {gravity_test: false, torque_test: false, shake_test: false, hold: 0.2"
                               << (hold.empty() ? "" : ", touch_hold_fraction: " + hold) << "}\n";
    json summary;
    std::string printed;
    std::vector<double> out;
    int within = 0;
    for (const json& r : validate_records((root / name).string(), root / ("out" + hold), summary, &printed)) {
      if (r["outcome"] == "beyond_hand_strength") continue;
      out.push_back(1000.0 * r["observed"]["execution"]["object_offset_m"].get<double>());
      within += r["observed"]["execution"]["contacts_within_tolerance"].get<bool>();
    }
    // The printed summary says how well the grasps were made.
    EXPECT_NE(printed.find("  execution: contacts within 5 mm of plan in " + std::to_string(within) + "/" +
                           std::to_string(out.size()) + "; links that plan no contact carry 20% or more"),
              std::string::npos)
        << printed;
    return out;
  };
  const std::vector<double> light = offsets_mm(""), firm = offsets_mm("0.2");
  ASSERT_GE(light.size(), 2u);
  ASSERT_EQ(light.size(), firm.size());  // the same grasps, pressed differently
  double firmest = 0.0;
  for (std::size_t i = 0; i < light.size(); ++i) {
    EXPECT_LT(light[i], 6.0);
    EXPECT_LT(light[i], firm[i]);
    firmest = std::max(firmest, firm[i]);
  }
  EXPECT_GT(firmest, 6.0);
}

// Spherical grasps on the can, the samples the planner rejected included: closing through the touch approach,
// each pad meets the can where planned; straight from the pre-grasp, some pads sweep across the side and touch it
// early, more than 5 mm off.
TEST(ValidateFidelity, ThroughTheTouchApproachEverySphericalGraspTouchesTheCanWherePlanned) {
  const std::filesystem::path root = scratch("touch_approach");
  std::filesystem::create_directories(root);
  struct Made {
    int trials = 0, within = 0;
    double worst_m = 0.0;
  };
  auto made = [&](bool approach) {
    const std::string name = std::string("spherical_") + (approach ? "approach" : "straight") + ".yaml";
    std::ofstream(root / name) << "object: " << GRASPSIM_SOURCE_DIR << "/objects/examples/can.yaml\nmode: arm\n"
                               << "types: [spherical]\ngrasps: 9\nseed: 1\n"
                               << "test: {gravity_test: false, torque_test: false, shake_test: false, hold: 0.2, "
                               << "touch_approach: " << (approach ? "true" : "false") << "}\n";
    json summary;
    Made out;
    for (const json& r : validate_records((root / name).string(), root / (approach ? "approach" : "straight"), summary)) {
      if (r["outcome"] == "beyond_hand_strength") continue;
      const json& e = r["observed"]["execution"];
      ++out.trials;
      out.within += e["contacts_within_tolerance"].get<bool>();
      out.worst_m = std::max(out.worst_m, e["max_planned_distance_m"].get<double>());
    }
    EXPECT_EQ(summary["test"]["touch_approach"], approach);
    return out;
  };
  const Made approach = made(true), straight = made(false);
  ASSERT_GE(approach.trials, 6);
  ASSERT_EQ(approach.trials, straight.trials);  // the same grasps, closed two ways
  EXPECT_EQ(approach.within, approach.trials);
  EXPECT_LT(straight.within, straight.trials);
  EXPECT_LT(approach.worst_m, straight.worst_m);
}

// Fixed pinches on the light box, simulated: the balanced one holds through every phase, the crisscrossed one
// (not force closure) drops, the marginal one is beyond the hand's strength, never silently dropped.
TEST(ValidateFidelity, FixedBoxPinchesHaveTheirRegressionOutcomesInPhysics) {
  json summary;
  const auto records = validate_records(
      std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/paper/table1_pinches_physics.yaml", scratch("pinches"), summary);
  std::map<std::string, json> by_set;
  for (const json& r : records) by_set[r["contact_set"].get<std::string>()] = r;
  ASSERT_EQ(by_set.size(), 3u);
  const json& balanced = by_set["balanced"];
  EXPECT_TRUE(balanced["predicted"]["force_closure"].get<bool>());
  EXPECT_EQ(balanced["outcome"], "held") << balanced.dump();
  std::set<std::string> phases;
  for (const json& p : balanced["observed"]["phases"])
    if (p["ran"] == true) {
      EXPECT_TRUE(p["held"].get<bool>()) << p.dump();
      phases.insert(p["name"].get<std::string>());
    }
  EXPECT_EQ(phases, (std::set<std::string>{"close", "lift", "gravity", "torque", "shake"}));
  const json& crisscrossed = by_set["crisscrossed"];
  EXPECT_FALSE(crisscrossed["predicted"]["force_closure"].get<bool>());
  EXPECT_EQ(crisscrossed["outcome"], "dropped") << crisscrossed.dump();
  EXPECT_TRUE(crisscrossed["agrees"].get<bool>());
  const json& marginal = by_set["marginal"];
  EXPECT_TRUE(marginal["predicted"]["force_closure"].get<bool>());
  EXPECT_EQ(marginal["outcome"], "beyond_hand_strength") << marginal.dump();
  EXPECT_LT(marginal["predicted"]["J"].get<double>(), balanced["predicted"]["J"].get<double>());
}

// Every record says what the prediction was and how each comparison came out; a held force-closure grasp
// agrees three ways; the summary adds the comparisons up.
TEST(ValidateFidelity, RecordsAndSummaryCarryTheThreeComparisons) {
  json summary;
  const auto records = validate_records(std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/regression/ball_floating.yaml",
                                        scratch("keys"), summary);
  ASSERT_FALSE(records.empty());
  int compared = 0, agreed = 0, with_targets = 0, grips_within = 0;
  for (const json& r : records) {
    if (const json& e = r["observed"]["execution"]; e.is_object() && !e["grip_delivered_ratio"].empty()) {
      ++with_targets;
      grips_within += e["grip_within_tolerance"].get<bool>();
      for (const json& ratio : e["grip_delivered_ratio"])
        EXPECT_GE(ratio.get<double>(), e["min_grip_delivered_ratio"].get<double>());
    }
    for (const char* key : {"agrees", "agrees_force_closure", "agrees_execution", "outcome"}) EXPECT_TRUE(r.contains(key)) << key;
    const json& p = r["predicted"];
    for (const char* key : {"min_resisted_scale", "resisted_scale", "grip_normal_force_n", "strength_ratio"})
      EXPECT_TRUE(p.contains(key)) << key;
    EXPECT_EQ(p["resisted_scale"].size(), p["force_closure"] == true ? 12u : 13u);  // + weak_direction
    for (const char* key : {"ended_phase", "held_after_torque", "execution", "shake_peak_accel_mps2"})
      EXPECT_TRUE(r["observed"].contains(key)) << key;
    if (r["agrees"].is_boolean()) {
      ++compared;
      agreed += r["agrees"].get<bool>();
      const bool held = r["outcome"] == "held";
      EXPECT_EQ(r["agrees"].get<bool>(), (p["min_resisted_scale"].get<double>() >= 1.0) == held);
      EXPECT_EQ(r["agrees_force_closure"].get<bool>(), p["force_closure"].get<bool>() == held);
    }
  }
  EXPECT_EQ(summary["agreement"]["force_limited"]["compared"], compared);
  EXPECT_EQ(summary["agreement"]["force_limited"]["agreed"], agreed);
  for (const char* key : {"force_closure", "force_limited", "force_limited_outside_marginal", "force_limited_marginal",
                          "execution"})
    EXPECT_TRUE(summary["agreement"].contains(key)) << key;
  EXPECT_TRUE(summary.contains("agreement_by_type"));
  EXPECT_TRUE(summary.contains("force_limited_agreement_by_phase"));
  EXPECT_TRUE(summary["execution"].contains("contacts_within_tolerance_rate"));
  EXPECT_GT(with_targets, 0);  // the ball's grips have targets
  EXPECT_EQ(summary["execution"]["grips_with_targets"], with_targets);
  EXPECT_EQ(summary["execution"]["grips_within_tolerance"], grips_within);
  EXPECT_TRUE(summary["execution"]["median_min_grip_delivered_ratio"].is_number());
}

}  // namespace
