// graspsim validate --report: every picture and scene the report references exists and decodes, the page's tags
// balance, and headless Chromium draws it, the 3-D view included.
#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>

#include "sim/render/image.hpp"
#include "support/command.hpp"

namespace {

namespace fs = std::filesystem;
using graspsim::test::read_file;

class ValidateReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("graspsim_validate_report_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    const std::string scenario = std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/regression/box_floating.yaml";
    status_ = graspsim::test::run_graspsim("validate " + scenario + " --jobs 2 --report --out " + dir_->string(),
                                           *dir_ / "streams").status;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  // The report's data: report/data.js is "window.GRASPSIM_REPORT = {...};".
  static nlohmann::json data() {
    const std::string js = read_file(*dir_ / "report" / "data.js");
    const auto begin = js.find('{'), end = js.rfind('}');
    return nlohmann::json::parse(js.substr(begin, end - begin + 1));
  }
  static fs::path* dir_;
  static int status_;
};
fs::path* ValidateReport::dir_ = nullptr;
int ValidateReport::status_ = -1;

TEST_F(ValidateReport, EveryReferencedPictureAndSceneExistsAndDecodes) {
  ASSERT_EQ(status_, 0);
  const nlohmann::json d = data();
  ASSERT_EQ(d["trials"].size(), d["pictures"].size());
  EXPECT_EQ(d["summary"], nlohmann::json::parse(read_file(*dir_ / "summary.json")));  // the figures are summary.json's
  int pictures = 0;
  for (const auto& files : d["pictures"])
    for (const std::string f : files) {
      ASSERT_TRUE(fs::exists(*dir_ / f)) << f;
      if (f.ends_with(".png")) {
        EXPECT_GT(graspsim::read_png((*dir_ / f).string()).width, 0) << f;
        ++pictures;
      } else {
        tinygltf::Model model;
        tinygltf::TinyGLTF loader;
        std::string error, warning;
        EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, (*dir_ / f).string())) << f << ": " << error;
        EXPECT_GT(model.meshes.size(), 10u) << f;  // robot links, object, table, contacts
      }
    }
  // Trials beyond the hand's strength are not simulated: they have no key frames.
  int simulated = 0;
  for (const auto& t : d["trials"]) simulated += t["outcome"] != "beyond_hand_strength";
  EXPECT_GE(pictures, 3 * simulated);
  for (const auto& scene : d["scenes"]) {
    if (!scene.is_null()) {
      EXPECT_TRUE(fs::exists(*dir_ / scene.get<std::string>())) << scene;
    }
  }
  for (const char* library : {"chart.min.js", "three.min.js", "GLTFLoader.js", "OrbitControls.js"})
    EXPECT_TRUE(fs::exists(*dir_ / "report" / library)) << library;
  // Every local file the page itself names exists.
  const std::string html = read_file(*dir_ / "index.html");
  const std::regex source("src=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), source); it != std::sregex_iterator(); ++it)
    EXPECT_TRUE(fs::exists(*dir_ / (*it)[1].str())) << (*it)[1].str();
}

TEST_F(ValidateReport, PageIsHtmlWhoseTagsBalance) {
  ASSERT_EQ(status_, 0);
  std::string html = read_file(*dir_ / "index.html");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  // Scripts and styles are not markup.
  html = std::regex_replace(html, std::regex("<(script|style)[^>]*>[\\s\\S]*?</\\1>"), "");
  std::map<std::string, int> open;
  const std::set<std::string> empty{"meta", "img", "br", "link", "input", "!DOCTYPE"};
  const std::regex tag("<(/?)([A-Za-z!][A-Za-z0-9]*)[^>]*>");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), tag); it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[2].str();
    if (empty.contains(name)) continue;
    open[name] += (*it)[1].str().empty() ? 1 : -1;
    EXPECT_GE(open[name], 0) << "closing " << name << " before opening it";
  }
  for (const auto& [name, count] : open) EXPECT_EQ(count, 0) << name;
  EXPECT_EQ(open.count("html"), 1u);
}

TEST_F(ValidateReport, HeadlessChromiumDrawsThePageAndTheThreeDimensionalView) {
  ASSERT_EQ(status_, 0);
#ifndef GRASPSIM_CHROMIUM
  GTEST_SKIP() << "chromium not found when configuring (tools/scripts/install-deps.sh installs it)";
#else
  const fs::path shot = *dir_ / "screenshot.png";
  const std::string command = std::string(GRASPSIM_CHROMIUM) +
                              " --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1000,900"
                              " --screenshot=" + shot.string() + " file://" + (*dir_ / "index.html").string() +
                              " >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const graspsim::Image image = graspsim::read_png(shot.string());
  ASSERT_EQ(image.width, 1000);
  std::set<std::uint32_t> colours;
  int viewer = 0, x0 = image.width, x1 = -1, y0 = image.height, y1 = -1;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto p = image.pixel(x, y);
      colours.insert(std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]);
      if (p[0] == 0x20 && p[1] == 0x30 && p[2] == 0x40) {  // the viewer's background
        ++viewer;
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    }
  EXPECT_GT(colours.size(), 100u) << "the page looks blank";
  ASSERT_GT(viewer, 20000) << "no 3-D view on the page";
  int drawn = 0;  // pixels inside the view that are not its background: the scene
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const auto p = image.pixel(x, y);
      drawn += std::abs(p[0] - 0x20) + std::abs(p[1] - 0x30) + std::abs(p[2] - 0x40) > 60;
    }
  EXPECT_GT(drawn, (x1 - x0 + 1) * (y1 - y0 + 1) / 20) << "the 3-D view drew nothing";
#endif
}

}  // namespace
