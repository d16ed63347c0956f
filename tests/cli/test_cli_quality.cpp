// `graspsim quality` end to end: runs GRASPSIM_BINARY on files in a temporary directory and checks stdout,
// stderr and the exit status (the command's JSON keys and errors are a contract).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "planner/contact.hpp"
#include "support/command.hpp"
#include "planner/quality.hpp"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using Outcome = test::CommandResult;
using test::read_file;

class CliQuality : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("graspsim_cli_quality_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  // Runs `graspsim quality ARGS` with optional stdin text.
  Outcome run(const std::string& args, const std::string& stdin_text = "") {
    return test::run_graspsim("quality " + args, dir_ / "run", stdin_text);
  }
  fs::path dir_;
};

json contact_json(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  return {{"position", {p.x(), p.y(), p.z()}}, {"normal", {n.x(), n.y(), n.z()}}};
}

json pinch_case(double thumb_x, double mu) {
  json c = {{"contacts",
             {contact_json({thumb_x, -0.02, 0}, {0, 1, 0}), contact_json({-0.015, 0.02, 0}, {0, -1, 0}),
              contact_json({0.015, 0.02, 0}, {0, -1, 0})}},
            {"torque_scale", 0.02}};
  for (json& k : c["contacts"]) k["friction"] = mu;
  return c;
}

std::set<std::string> keys(const json& object) {
  std::set<std::string> names;
  for (const auto& [key, value] : object.items()) names.insert(key);
  return names;
}

TEST_F(CliQuality, OneCaseGivesOneResultWithTheContractKeys) {
  const Outcome r = run(write("pinch.json", pinch_case(0.0, 0.5).dump()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const json result = json::parse(r.out);
  ASSERT_TRUE(result.is_object());
  EXPECT_EQ(keys(result), (std::set<std::string>{"force_closure", "rank", "wrench_count", "PO", "PQ", "J", "epsilon"}));
  EXPECT_TRUE(result["force_closure"].get<bool>());
  EXPECT_EQ(result["rank"], 6);
  EXPECT_EQ(result["wrench_count"], 24);
  EXPECT_NEAR(result["J"].get<double>(), 3.0, 1e-9);  // paper Table 1, the balanced pinch
}

TEST_F(CliQuality, BatchKeepsOrderAndMatchesTheLibrary) {
  json cases = json::array();
  std::vector<std::vector<Contact>> contacts_of;
  std::vector<WrenchSettings> settings_of;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> shift(-0.06, 0.06), mu(0.2, 1.0);
  for (int i = 0; i < 60; ++i) {
    const double x = shift(rng), friction = mu(rng);
    json c = pinch_case(x, friction);
    c["cone_edges"] = 4 + i % 6;
    c["center"] = {0.001, 0.0, -0.002};
    cases.push_back(c);
    std::vector<Contact> contacts(3);
    const Eigen::Vector3d positions[3] = {{x, -0.02, 0}, {-0.015, 0.02, 0}, {0.015, 0.02, 0}};
    const Eigen::Vector3d normals[3] = {{0, 1, 0}, {0, -1, 0}, {0, -1, 0}};
    for (int k = 0; k < 3; ++k) contacts[k] = Contact{positions[k], normals[k], friction, ContactModel::point, 0.0, HandPart::none};
    contacts_of.push_back(contacts);
    settings_of.push_back({4 + i % 6, Eigen::Vector3d(0.001, 0.0, -0.002), 0.02});
  }
  const Outcome r = run(write("batch.json", cases.dump(1)));
  ASSERT_EQ(r.status, 0) << r.err;
  const json results = json::parse(r.out);
  ASSERT_TRUE(results.is_array());
  ASSERT_EQ(results.size(), cases.size());
  int closures = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const Quality q = evaluate_quality(contacts_of[i], settings_of[i]);
    const json& got = results[i];
    EXPECT_EQ(got["force_closure"].get<bool>(), q.force_closure) << i;
    EXPECT_EQ(got["rank"], q.rank);
    EXPECT_EQ(got["wrench_count"], q.wrench_count);
    EXPECT_DOUBLE_EQ(got["PO"].get<double>(), q.PO);
    ASSERT_TRUE(q.PQ.has_value());
    EXPECT_DOUBLE_EQ(got["PQ"].get<double>(), *q.PQ);
    if (q.force_closure) {
      ++closures;
      EXPECT_DOUBLE_EQ(got["J"].get<double>(), *q.J);
      EXPECT_DOUBLE_EQ(got["epsilon"].get<double>(), *q.epsilon);
    } else {
      EXPECT_EQ(keys(got), (std::set<std::string>{"force_closure", "rank", "wrench_count", "PO", "PQ"})) << i;
    }
  }
  EXPECT_GT(closures, 10);
  EXPECT_LT(closures, 55);
}

TEST_F(CliQuality, UnboundedFlatAndWrenchCases) {
  // Three fingertips at 120 degrees on a sphere's equator: P == O.
  json tripod = json::object({{"contacts", json::array()}});
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / 3.0;
    const Eigen::Vector3d p(0.04 * std::cos(a), 0.04 * std::sin(a), 0.0);
    tripod["contacts"].push_back(contact_json(p, -p));
  }
  // Two antipodal point contacts: rank 5, no hull; soft fingers: force closure.
  json antipodal = {{"contacts", {contact_json({0, 0, 0.03}, {0, 0, -1}), contact_json({0, 0, -0.03}, {0, 0, 1})}}};
  json soft = antipodal;
  for (json& k : soft["contacts"]) k["model"] = "soft";
  // The same pinch given as its primitive wrenches must give the same result.
  std::vector<Contact> contacts = {Contact{{0.004, -0.02, 0}, {0, 1, 0}, 0.5, ContactModel::point, 0, HandPart::none},
                                   Contact{{-0.015, 0.02, 0}, {0, -1, 0}, 0.5, ContactModel::point, 0, HandPart::none},
                                   Contact{{0.015, 0.02, 0}, {0, -1, 0}, 0.5, ContactModel::point, 0, HandPart::none}};
  const auto W = primitive_wrenches(contacts, {8, Eigen::Vector3d::Zero(), 0.02});
  json wrenches = {{"wrenches", json::array()}};
  for (Eigen::Index j = 0; j < W.cols(); ++j) {
    json w = json::array();
    for (int i = 0; i < 6; ++i) w.push_back(W(i, j));
    wrenches["wrenches"].push_back(w);
  }
  const json cases = {tripod, antipodal, soft, wrenches, pinch_case(0.004, 0.5)};
  const Outcome r = run("-", cases.dump());
  ASSERT_EQ(r.status, 0) << r.err;
  const json results = json::parse(r.out);
  ASSERT_EQ(results.size(), 5u);
  EXPECT_TRUE(results[0]["force_closure"].get<bool>());
  EXPECT_TRUE(results[0]["J"].is_null());
  EXPECT_TRUE(results[0]["J_unbounded"].get<bool>());
  EXPECT_GT(results[0]["epsilon"].get<double>(), 0.0);
  EXPECT_FALSE(results[1]["force_closure"].get<bool>());
  EXPECT_EQ(results[1]["rank"], 5);
  EXPECT_EQ(keys(results[1]), (std::set<std::string>{"force_closure", "rank", "wrench_count", "PO"}));
  EXPECT_TRUE(results[2]["force_closure"].get<bool>());
  EXPECT_EQ(results[2]["rank"], 6);
  EXPECT_EQ(results[3]["wrench_count"], 24);
  for (const char* key : {"force_closure", "rank", "PO", "PQ", "J", "epsilon"})
    EXPECT_EQ(results[3][key].dump(), results[4][key].dump()) << key;
}

TEST_F(CliQuality, OutWritesTheFileAndNothingToStdout) {
  const std::string out = (dir_ / "result.json").string();
  std::ofstream(out) << "old contents";
  const Outcome r = run(write("case.json", pinch_case(0.01, 0.5).dump()) + " --out \"" + out + "\"");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const json result = json::parse(read_file(out));
  EXPECT_TRUE(result["force_closure"].get<bool>());
  EXPECT_FALSE(fs::exists(out + ".tmp"));
  // A failing run leaves the previous file alone.
  const std::string before = read_file(out);
  const Outcome bad = run(write("bad.json", "{\"contacts\": []}") + " --out \"" + out + "\"");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(read_file(out), before);
}

TEST_F(CliQuality, ResultsDoNotDependOnJobs) {
  json cases = json::array();
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> shift(-0.05, 0.05);
  for (int i = 0; i < 300; ++i) cases.push_back(pinch_case(shift(rng), 0.3 + 0.001 * i));
  const std::string file = write("cases.json", cases.dump());
  const Outcome one = run(file + " --jobs 1");
  const Outcome two = run(file + " --jobs 2");
  const Outcome all = run(file);
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  EXPECT_EQ(one.out, all.out);
}

struct BadInput {
  std::string text;
  std::string message;  // expected after "graspsim: error: FILE"
};

TEST_F(CliQuality, BadInputIsReportedWithFileLineAndKey) {
  const std::vector<BadInput> cases = {
      {"{\"contacts\": [\n", ":2: malformed JSON"},
      {"[{\"contacts\":[{\"position\":[0,0,1],\"normal\":[0,0,1]}]},\n{\"contacts\":[{\"position\":[0,0,1],\n"
       "\"normal\":[0,0,0]}]}]",
       ":3: case 1: contacts[0].normal: zero vector"},
      {"{\"contacts\":[{\"position\":[0,0,1],\"normal\":[0,0,1],\n\"friction\":-0.5}]}",
       ":2: contacts[0].friction: must be >= 0"},
      {"{\"contacts\":[]}", ":1: contacts: needs at least 1 contact"},
      {"{\"contacts\":[{\"position\":[0,0,1],\"normal\":[0,0,1]}],\n \"cone_edges\": 2}",
       ":2: cone_edges: must be at least 3"},
      {"{\"contacts\":[{\"position\":[0,0,1],\"normal\":[0,0,1],\"model\":\"sticky\"}]}",
       ":1: contacts[0].model: unknown contact model \"sticky\""},
      {"{\"contacts\":[{\"position\":[0,1],\"normal\":[0,0,1]}]}", ":1: contacts[0].position: expected 3 numbers, got 2"},
      {"{\"wrenches\":[[1,2,3,4,5,6],\n[1,2,3]]}", ":2: wrenches[1]: expected 6 numbers, got 3"},
      {"{\"contacts\":[{\"position\":[0,0,1],\"normal\":[0,NaN,1]}]}", ":1: malformed JSON"},
      {"{\"contacts\":[{\"position\":[0,0,\"x\"],\"normal\":[0,0,1]}]}", ":1: contacts[0].position[2]: expected a number"},
      {"{\"contacts\":[{\"normal\":[0,0,1]}]}", ":1: contacts[0]: missing \"position\""},
      {"{\"contacts\":[{\"position\":[0,0,1],\"normal\":[0,0,1]}],\"torque_scale\":0}", ":1: torque_scale: must be positive"},
      {"{\"contacts\":[{\"position\":[0,0,1],\"normal\":[0,0,1]}],\"cone_edges\":7.5}", ":1: cone_edges: must be an integer"},
      {"[1]", ":1: case 0: a case must be an object"},
      {"{\"contacts\":[], \"wrenches\":[]}", ":1: a case needs exactly one of \"contacts\" and \"wrenches\""},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string file = write("bad" + std::to_string(i) + ".json", cases[i].text);
    const Outcome r = run(file);
    EXPECT_EQ(r.status, 2) << cases[i].text;
    EXPECT_EQ(r.out, "");
    const std::string prefix = "graspsim: error: " + file;
    EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
    EXPECT_NE(r.err.find(prefix + cases[i].message), std::string::npos) << "got: " << r.err;
  }
  // stdin is named "-".
  const Outcome r = run("-", "{\"contacts\": 3}");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("graspsim: error: -:1: contacts: expected an array", 0), 0u) << r.err;
  // A missing file.
  const Outcome missing = run((dir_ / "absent.json").string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("absent.json: cannot open file"), std::string::npos) << missing.err;
}

// Force-limited keys: two opposed fingertips on a box (normals +-x through the centre), mu 0.5, limit F = 10 N,
// the weight of 0.3 kg along a face (z) and along the normal (x): s = 2 mu F / (m g) and F / (m g).
json opposed_pair_case() {
  return {{"contacts", {contact_json({-0.03, 0, 0}, {1, 0, 0}), contact_json({0.03, 0, 0}, {-1, 0, 0})}},
          {"torque_scale", 0.03}};
}

TEST_F(CliQuality, ForceLimitedKeysGiveTheResistedScales) {
  const double mg = 0.3 * 9.81, mu = 0.6, F = 10;
  json c = opposed_pair_case();
  for (json& k : c["contacts"]) k["friction"] = mu;
  c["max_normal_force"] = F;
  c["test_wrenches"] = {{0, 0, -mg, 0, 0, 0}, {mg, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}};
  const Outcome r = run(write("pair.json", c.dump()));
  ASSERT_EQ(r.status, 0) << r.err;
  const json result = json::parse(r.out);
  EXPECT_EQ(keys(result), (std::set<std::string>{"force_closure", "rank", "wrench_count", "PO", "resisted_scale",
                                                 "min_resisted_scale", "resisted_unbounded", "weak_direction"}));
  ASSERT_EQ(result["resisted_scale"].size(), 3u);
  EXPECT_NEAR(result["resisted_scale"][0].get<double>(), 2 * mu * F / mg, 1e-9);
  EXPECT_NEAR(result["resisted_scale"][1].get<double>(), F / mg, 1e-9);
  EXPECT_TRUE(result["resisted_scale"][2].is_null());
  EXPECT_EQ(result["resisted_unbounded"], true);
  EXPECT_NEAR(result["min_resisted_scale"].get<double>(), F / mg, 1e-9);
  // Rank 5: the torque about the finger axis, in torque_scale'd coordinates like PO.
  const json& u = result["weak_direction"];
  ASSERT_EQ(u.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(u[i].get<double>(), i == 3 ? 1.0 : 0.0, 1e-9) << i;

  // Per-contact limits win over the case's; doubling them doubles s; the weak direction is not resisted.
  c["contacts"][0]["max_normal_force"] = 2 * F;
  c["contacts"][1]["max_normal_force"] = 2 * F;
  c["test_wrenches"] = {{0, 0, -mg, 0, 0, 0}, {0, 0, 0, 0.03, 0, 0}};
  const json doubled = json::parse(run(write("doubled.json", c.dump())).out);
  EXPECT_NEAR(doubled["resisted_scale"][0].get<double>(), 4 * mu * F / mg, 1e-9);
  EXPECT_NEAR(doubled["resisted_scale"][1].get<double>(), 0.0, 1e-9);
  EXPECT_FALSE(doubled.contains("resisted_unbounded"));
}

TEST_F(CliQuality, ForceClosureWithLimitsHasNoWeakDirectionAndOldKeysAreUnchanged) {
  json c = pinch_case(0.0, 0.5);
  const Outcome plain = run(write("plain.json", c.dump()));
  c["max_normal_force"] = 5;
  c["test_wrenches"] = {{0, 0, -1, 0, 0, 0}};
  const Outcome limited = run(write("limited.json", c.dump()));
  ASSERT_EQ(limited.status, 0) << limited.err;
  json a = json::parse(plain.out), b = json::parse(limited.out);
  EXPECT_FALSE(b.contains("weak_direction"));
  EXPECT_GT(b["resisted_scale"][0].get<double>(), 0.0);
  for (const char* key : {"resisted_scale", "min_resisted_scale"}) b.erase(key);
  EXPECT_EQ(a, b);
}

TEST_F(CliQuality, BadForceLimitsAreReportedWithTheKeyPath) {
  struct Bad {
    std::string text, message;
  };
  json pair = opposed_pair_case();
  auto with = [&](const char* key, json value) {
    json c = pair;
    c[key] = value;
    return c;
  };
  json per_contact = pair;
  per_contact["contacts"][0]["max_normal_force"] = 3;
  json negative_contact = pair;
  negative_contact["max_normal_force"] = 1;
  negative_contact["contacts"][1]["max_normal_force"] = -2;
  json wrench_case = {{"wrenches", {{1, 0, 0, 0, 0, 0}}}, {"max_normal_force", 1}};
  const std::vector<Bad> bad = {
      {with("max_normal_force", -1).dump(), "max_normal_force: must be >= 0"},
      {with("max_normal_force", "ten").dump(), "max_normal_force: expected a number"},
      {with("test_wrenches", json::array({{1, 0, 0, 0, 0, 0}})).dump(), "test_wrenches: needs \"max_normal_force\""},
      {[&] { json c = with("max_normal_force", 1); c["test_wrenches"] = {{1, 0, 0}}; return c.dump(); }(),
       "test_wrenches[0]: expected 6 numbers, got 3"},
      {[&] { json c = with("max_normal_force", 1); c["test_wrenches"] = 5; return c.dump(); }(),
       "test_wrenches: expected an array"},
      {per_contact.dump(), "contacts[1]: missing \"max_normal_force\""},
      {negative_contact.dump(), "contacts[1].max_normal_force: must be >= 0"},
      {wrench_case.dump(), "max_normal_force: needs \"contacts\""},
  };
  for (const Bad& b : bad) {
    const std::string path = write("bad.json", b.text);
    const Outcome r = run(path);
    EXPECT_EQ(r.status, 2) << b.text;
    EXPECT_NE(r.err.find("bad.json:1: " + b.message), std::string::npos) << "got: " << r.err;
  }
  // A non-finite limit cannot be written in JSON (1e999 fails in the JSON reader itself, before any key).
}

}  // namespace
}  // namespace graspsim
