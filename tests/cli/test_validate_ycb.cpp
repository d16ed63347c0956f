// A scanned mesh through `graspsim validate`: the YCB tomato soup can (16,384 triangles, metres, mesh origin off
// the can's centre) stands on the table and the hand really grasps it. Needs GRASPSIM_TESTDATA_DIR's YCB folder.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/command.hpp"

namespace {

TEST(ValidateYcb, SoupCanIsTouchedByTheHandWithoutPhysicsFailures) {
  const std::filesystem::path mesh =
      std::filesystem::path(GRASPSIM_TESTDATA_DIR) / "objects/ycb/005_tomato_soup_can/google_16k/textured.obj";
  if (!std::filesystem::exists(mesh)) GTEST_SKIP() << "no YCB soup can at " << mesh;
  const auto dir = std::filesystem::temp_directory_path() / ("graspsim_validate_ycb_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // The convex hull as collider: HACD on the scan takes tens of seconds, and the fingers meet the can's outside.
  std::ofstream(dir / "soup_can.yaml") << "mesh: {path: " << mesh.string() << ", collision: convex_hull}\nmass: 0.35\n";
  std::ofstream(dir / "scenario.yaml") << "object: soup_can.yaml\nmode: floating_hand\ngrasps: 3\nseed: 1\n"
                                       << "test: {hold: 0.3, gravity_test: false, shake_test: false}\n";
  const graspsim::test::CommandResult r = graspsim::test::run_graspsim(
      "validate " + (dir / "scenario.yaml").string() + " --jobs 2 --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  std::istringstream lines(graspsim::test::read_file(dir / "out" / "results.jsonl"));
  int n = 0, simulated = 0;
  for (std::string line; std::getline(lines, line); ++n) {
    const nlohmann::json t = nlohmann::json::parse(line);
    SCOPED_TRACE("trial " + std::to_string(n));
    if (t["outcome"] == "beyond_hand_strength") {  // not simulated, and says why
      EXPECT_FALSE(t["beyond_hand_strength"]["reason"].get<std::string>().empty());
      continue;
    }
    ++simulated;
    EXPECT_FALSE(t.contains("physics_failure"));
    EXPECT_NE(t["outcome"], "physics_failure");
    EXPECT_LT(t["observed"]["max_penetration_m"].get<double>(), 0.005);
    bool closed = false;
    for (const nlohmann::json& p : t["observed"]["phases"])
      if (p["name"] == "close") {
        closed = true;
        EXPECT_GE(p["hand_links_touching"].get<int>(), 2);
        EXPECT_GT(p["contact_force_n"].get<double>(), 0.0);
      }
    EXPECT_TRUE(closed);
  }
  EXPECT_EQ(n, 3);
  EXPECT_GE(simulated, 1);
  const nlohmann::json summary = nlohmann::json::parse(graspsim::test::read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["physics_failures"], 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
