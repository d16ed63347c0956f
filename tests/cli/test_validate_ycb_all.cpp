// Every YCB object in GRASPSIM_TESTDATA_DIR, loaded from its URDF (the scan as the surface, the shipped pieces as
// the collider), through `graspsim validate` with the arm and with the floating hand: each trial's hand really
// touches the object (at least two links, a contact force) without a physics failure (no deep penetration, no
// object thrown out of the scene), and the summary says which collider was used. Skips when the data is absent.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/command.hpp"

namespace {

namespace fs = std::filesystem;

struct Case {
  const char* id;
  const char* urdf;
  const char* mode;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.id << " " << c.mode; }

class ValidateEveryYcbObject : public ::testing::TestWithParam<Case> {};

TEST_P(ValidateEveryYcbObject, TheHandTouchesItWithoutPhysicsFailures) {
  const Case& c = GetParam();
  const fs::path urdf = fs::path(GRASPSIM_TESTDATA_DIR) / "objects/ycb" / c.id / c.urdf;
  if (!fs::exists(urdf)) GTEST_SKIP() << "no YCB object at " << urdf;
  const fs::path dir = fs::temp_directory_path() / ("graspsim_ycb_all_" + std::string(c.id) + "_" + c.mode + "_" +
                                                    std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.yaml") << "object: " << urdf.string() << "\nmode: " << c.mode
                                       << "\ngrasps: 2\nrejected_fraction: 0\nseed: 1\n"
                                       << "test: {hold: 0.3, gravity_test: false, shake_test: false}\n";
  const graspsim::test::CommandResult r = graspsim::test::run_graspsim(
      "validate " + (dir / "scenario.yaml").string() + " --jobs 2 --cache " + (dir / "cache").string() + " --out " +
          (dir / "out").string(),
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(graspsim::test::read_file(dir / "out" / "results.jsonl"));
  int n = 0;
  for (std::string line; std::getline(lines, line); ++n) {
    const nlohmann::json t = nlohmann::json::parse(line);
    SCOPED_TRACE("trial " + std::to_string(n));
    EXPECT_NE(t["outcome"], "physics_failure") << t.value("physics_failure", nlohmann::json()).dump();
    EXPECT_LT(t["observed"]["max_penetration_m"].get<double>(), 0.005);
    for (const nlohmann::json& p : t["observed"]["phases"])
      if (p["name"] == "close") {
        EXPECT_GE(p["hand_links_touching"].get<int>(), 2);
        EXPECT_GT(p["contact_force_n"].get<double>(), 0.0);
      }
  }
  EXPECT_GE(n, 1);
  const nlohmann::json summary = nlohmann::json::parse(graspsim::test::read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["physics_failures"], 0);
  EXPECT_EQ(summary["collider"]["kind"], "convex_pieces");  // the URDF's shipped V-HACD pieces
  EXPECT_LE(summary["collider"]["vertices"].get<int>(), 64 * summary["collider"]["hulls"].get<int>());
  fs::remove_all(dir);
}

const Case kCases[] = {
    {"003_cracker_box", "cracker_box.relative.urdf", "arm"},
    {"003_cracker_box", "cracker_box.relative.urdf", "floating_hand"},
    {"005_tomato_soup_can", "tomato_soup_can.relative.urdf", "arm"},
    {"005_tomato_soup_can", "tomato_soup_can.relative.urdf", "floating_hand"},
    {"006_mustard_bottle", "mustard_bottle.relative.urdf", "arm"},
    {"006_mustard_bottle", "mustard_bottle.relative.urdf", "floating_hand"},
    {"009_gelatin_box", "gelatin_box.relative.urdf", "arm"},
    {"009_gelatin_box", "gelatin_box.relative.urdf", "floating_hand"},
    {"013_apple", "apple.relative.urdf", "arm"},
    {"013_apple", "apple.relative.urdf", "floating_hand"},
    {"025_mug", "mug.relative.urdf", "arm"},
    {"025_mug", "mug.relative.urdf", "floating_hand"},
    {"056_tennis_ball", "tennis_ball.relative.urdf", "arm"},
    {"056_tennis_ball", "tennis_ball.relative.urdf", "floating_hand"},
};
INSTANTIATE_TEST_SUITE_P(Ycb, ValidateEveryYcbObject, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.id).substr(4) + "_" + info.param.mode;
                         });

}  // namespace
