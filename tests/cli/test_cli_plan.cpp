// `graspsim plan` as a user runs it: the JSON contract, determinism, exit statuses.
#include <gtest/gtest.h>

#include "support/command.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using graspsim::test::CommandResult;
using graspsim::test::read_file;
std::string q(const std::string& text) { return graspsim::test::shell_quote(text); }

class CliPlan : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("graspsim_cli_plan_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CommandResult plan(const std::string& args) { return graspsim::test::run_graspsim("plan " + args, dir_ / "run"); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }

  static std::string example(const std::string& name) {
    return std::string(GRASPSIM_SOURCE_DIR) + "/objects/examples/" + name;
  }

  fs::path dir_;
};

TEST_F(CliPlan, PrintsTheFittedPrimitiveAndRankedGrasps) {
  const CommandResult r = plan(example("can.yaml") + " --seed 3 --grasps 4");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["virtual_primitive"]["kind"], "cylinder");
  EXPECT_DOUBLE_EQ(j["virtual_primitive"]["dims"]["radius"].get<double>(), 0.034);
  EXPECT_DOUBLE_EQ(j["virtual_primitive"]["dims"]["height"].get<double>(), 0.102);
  EXPECT_EQ(j["virtual_primitive"]["pose"]["xyz"].size(), 3u);
  EXPECT_EQ(j["virtual_primitive"]["pose"]["rotation"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["virtual_primitive"]["fit_score"].get<double>(), 1.0);
  EXPECT_TRUE(j["found"].get<bool>());
  ASSERT_EQ(j["grasps"].size(), 4u);
  for (std::size_t i = 0; i < j["grasps"].size(); ++i) {
    const json& g = j["grasps"][i];
    EXPECT_EQ(g["place"], i + 1);
    EXPECT_EQ(g["rank"], 6);  // wrench-matrix rank of a force-closure grasp
    EXPECT_EQ(g["type"], "pinch");  // the can's first taxonomy type
    EXPECT_TRUE(g["force_closure"].get<bool>());
    EXPECT_TRUE(g["J"].is_number());
    EXPECT_FALSE(g["J_unbounded"].get<bool>());
    EXPECT_GT(g["epsilon"].get<double>(), 0.0);
    EXPECT_GE(g["trials"].get<int>(), 1);
    EXPECT_EQ(g["center"].size(), 3u);
    EXPECT_GT(g["torque_scale"].get<double>(), 0.0);
    for (const char* key : {"angle", "depth", "spacing"}) EXPECT_TRUE(g["parameters"].contains(key)) << key;
    ASSERT_EQ(g["contacts"].size(), 3u);
    EXPECT_EQ(g["contacts"][0]["finger"], "thumb");
    EXPECT_EQ(g["contacts"][1]["finger"], "F1");
    EXPECT_EQ(g["contacts"][2]["finger"], "F2");
    for (const json& c : g["contacts"]) {
      EXPECT_EQ(c["position"].size(), 3u);
      EXPECT_EQ(c["normal"].size(), 3u);
      EXPECT_DOUBLE_EQ(c["friction"].get<double>(), 0.5);  // the can's friction
    }
    if (i > 0) {
      EXPECT_LE(g["J"].get<double>(), j["grasps"][i - 1]["J"].get<double>());
    }
  }
  EXPECT_TRUE(j["timing"]["total_ms"].is_number());
  EXPECT_TRUE(j["timing"]["first_grasp_ms"].is_number());
  EXPECT_EQ(j["types"][0]["type"], "pinch");
}

TEST_F(CliPlan, UnboundedJIsNullWithFlag) {
  const CommandResult r = plan(example("can.yaml") + " --types spherical --grasps 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  for (const json& g : j["grasps"]) {
    EXPECT_EQ(g["type"], "spherical");
    EXPECT_TRUE(g["J"].is_null());
    EXPECT_TRUE(g["J_unbounded"].get<bool>());
  }
}

TEST_F(CliPlan, SameSeedSameOutputAndOutFile) {
  auto strip = [](json j) {
    j.erase("timing");
    return j.dump();
  };
  const std::string args = example("box.yaml") + " --types pinch,thumb-supported-pinch --grasps 6 --seed 99";
  const CommandResult a = plan(args), b = plan(args), c = plan(example("box.yaml") + " --grasps 6 --seed 100");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(strip(json::parse(a.out)), strip(json::parse(b.out)));
  EXPECT_NE(strip(json::parse(a.out)), strip(json::parse(c.out)));
  const fs::path out = dir_ / "plan.json";
  const CommandResult d = plan(args + " --out" + q(out.string()));
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_TRUE(d.out.empty());
  EXPECT_EQ(strip(json::parse(read_file(out))), strip(json::parse(a.out)));
}

TEST_F(CliPlan, FlagsReachThePlanner) {
  const CommandResult r = plan(example("ball.yaml") + " --friction 0.9 --cone-edges 6 --trials 7 --grasps 1 --rays axis");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["settings"]["friction"].get<double>(), 0.9);
  EXPECT_EQ(j["settings"]["cone_edges"], 6);
  EXPECT_EQ(j["settings"]["rays"], "axis");
  EXPECT_EQ(j["grasps"][0]["cone_edges"], 6);
  EXPECT_EQ(j["grasps"][0]["wrench_count"], 18);  // 3 contacts x 6 edges
  EXPECT_DOUBLE_EQ(j["grasps"][0]["contacts"][0]["friction"].get<double>(), 0.9);
  EXPECT_LE(j["types"][0]["trials"].get<int>(), 7);
}

TEST_F(CliPlan, PrintsRejectedSamplesWhenAsked) {
  const CommandResult r = plan(example("box.yaml") + " --grasps 2 --rejected 3 --trials 200");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["grasps"].size(), 2u);
  ASSERT_EQ(j["rejected"].size(), 3u);
  for (const json& s : j["rejected"]) {
    EXPECT_FALSE(s["force_closure"].get<bool>());
    EXPECT_TRUE(s["J"].is_null());
    EXPECT_EQ(s["contacts"].size(), 3u);
  }
}

TEST_F(CliPlan, MeshFileAndUserTaxonomy) {
  // A 6 x 4 x 10 cm box as an OBJ in metres, planned with a taxonomy that allows only thumb-supported pinches.
  const fs::path mesh = write("brick.obj",
                              "v -0.03 -0.02 -0.05\nv 0.03 -0.02 -0.05\nv 0.03 0.02 -0.05\nv -0.03 0.02 -0.05\n"
                              "v -0.03 -0.02 0.05\nv 0.03 -0.02 0.05\nv 0.03 0.02 0.05\nv -0.03 0.02 0.05\n"
                              "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
                              "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  const fs::path taxonomy = write("mine.yaml", "box: [thumb-supported-pinch]\ncylinder: [thumb_supported_pinch]\n");
  const CommandResult r = plan(q(mesh.string()) + "--taxonomy" + q(taxonomy.string()) + "--grasps 2");
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["object"]["surface"], "mesh");
  EXPECT_EQ(j["virtual_primitive"]["kind"], "box");
  for (const json& g : j["grasps"]) EXPECT_EQ(g["type"], "thumb_supported_pinch");
}

TEST_F(CliPlan, NoForceClosureGraspExitsOne) {
  // Frictionless point contacts: three can never be force closure. An outcome, not an error.
  const CommandResult r = plan(example("can.yaml") + " --types pinch --friction 0 --trials 20");
  EXPECT_EQ(r.status, 1) << r.err;
  const json j = json::parse(r.out);
  EXPECT_FALSE(j["found"].get<bool>());
  EXPECT_TRUE(j["grasps"].empty());
  EXPECT_EQ(j["samples"]["rejected"], 20);
}

TEST_F(CliPlan, BadInputExitsTwoWithTheDocumentedError) {
  CommandResult r = plan(example("can.yaml") + " --types pinch,grab");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("graspsim: error: unknown grasp type 'grab'"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());

  r = plan(example("can.yaml") + " --friction=-0.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("friction must be"), std::string::npos) << r.err;

  r = plan(q((dir_ / "missing.yaml").string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.yaml"), std::string::npos) << r.err;

  const fs::path bad = write("bad.yaml", "box: [pinch]\nsphere: [spherical, grab]\n");
  r = plan(example("can.yaml") + " --taxonomy" + q(bad.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("graspsim: error: " + bad.string() + ":2: unknown grasp type 'grab'"), std::string::npos)
      << r.err;

  const fs::path malformed = write("malformed.yaml", "box: [pinch\n");
  r = plan(example("can.yaml") + " --taxonomy" + q(malformed.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(malformed.string() + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("malformed YAML"), std::string::npos) << r.err;

  r = plan(example("can.yaml") + " --cone-edges 2");
  EXPECT_EQ(r.status, 2);
  r = plan(example("can.yaml") + " --grasps 0");
  EXPECT_EQ(r.status, 2);
  r = plan(example("can.yaml") + " --rays sideways");
  EXPECT_EQ(r.status, 2);
  r = plan("");
  EXPECT_EQ(r.status, 2);  // OBJECT is required
}

TEST_F(CliPlan, EveryShippedExampleGetsAGrasp) {
  int examples = 0;
  for (const auto& entry : fs::directory_iterator(std::string(GRASPSIM_SOURCE_DIR) + "/objects/examples")) {
    if (entry.path().extension() != ".yaml") continue;
    ++examples;
    const CommandResult r = plan(q(entry.path().string()));
    EXPECT_EQ(r.status, 0) << entry.path() << ": " << r.err;
  }
  EXPECT_GE(examples, 4);
}

}  // namespace

namespace {

// `plan --robot`: the planner's grasps filtered by the robot's grasp pose solver (planner and robot meet in tools/).
TEST_F(CliPlan, RobotKeepsOnlyGraspsItsPoseSolverReaches) {
  const std::string robot = std::string(GRASPSIM_SOURCE_DIR) + "/robots/graspsim_arm_hand/graspsim_arm_hand.yaml";
  const std::string box = std::string(GRASPSIM_SOURCE_DIR) + "/objects/examples/box.yaml";
  const CommandResult r = plan(q(box) + "--grasps 2 --seed 1 --robot" + q(robot));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["grasps"].size(), 2u);
  for (const json& g : j["grasps"]) {
    EXPECT_TRUE(g["robot"]["feasible"].get<bool>());
    EXPECT_TRUE(g["robot"]["arm_solved"].get<bool>());
    EXPECT_LE(g["robot"]["max_residual_m"].get<double>(), 0.002);
    EXPECT_GE(g["robot"]["min_joint_margin"].get<double>(), 0.0);
  }
  // Every grasp left out says why.
  for (const json& g : j["robot"]["infeasible"]) EXPECT_FALSE(g["reason"].get<std::string>().empty());
  // Without a robot nothing is filtered and no robot block is printed.
  const json plain = json::parse(plan(q(box) + "--grasps 2 --seed 1").out);
  EXPECT_TRUE(plain["robot"].is_null());
  EXPECT_FALSE(plain["grasps"][0].contains("robot"));
}

TEST_F(CliPlan, BadRobotDescriptionIsStatusTwo) {
  const std::string box = std::string(GRASPSIM_SOURCE_DIR) + "/objects/examples/box.yaml";
  const fs::path robot = write("robot.yaml", "name: r\nurdf: missing.urdf\n");
  const CommandResult r = plan(q(box) + "--robot" + q(robot.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("graspsim: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("robot.yaml"), std::string::npos) << r.err;
}

}  // namespace
