#pragma once
// Checks of a report folder (pipeline/validate_report.hpp) shared by the validate and batch report tests: every
// picture, scene and animation the report's data names exists and decodes, the page's tags balance, and headless
// Chromium draws it with its 3-D view.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>

#include "sim/render/animation.hpp"
#include "sim/render/image.hpp"
#include "support/command.hpp"

namespace graspsim::test {

// The report's data: report/data.js is "window.GRASPSIM_REPORT = {...};".
inline nlohmann::json report_data(const std::filesystem::path& dir) {
  const std::string js = read_file(dir / "report" / "data.js");
  const auto begin = js.find('{'), end = js.rfind('}');
  return nlohmann::json::parse(js.substr(begin, end - begin + 1));
}

struct ReportCounts {
  int trials = 0, pictures = 0, scenes = 0, animations = 0;
};

// Every file the data names exists and decodes: PNGs through libpng, scenes through tinygltf (with more than 10
// meshes: robot links, object, table, contacts), animations through WebPAnimDecoder. Counts what it checked.
inline ReportCounts check_report_files(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  ReportCounts n;
  const nlohmann::json d = report_data(dir);
  for (const auto& section : d["sections"]) {
    EXPECT_EQ(section["trials"].size(), section["media"].size());
    n.trials += static_cast<int>(section["trials"].size());
    for (const auto& m : section["media"]) {
      for (const std::string f : m["pictures"]) {
        EXPECT_TRUE(fs::exists(dir / f)) << f;
        EXPECT_GT(read_png((dir / f).string()).width, 0) << f;
        ++n.pictures;
      }
      if (!m["scene"].is_null()) {
        EXPECT_TRUE(fs::exists(dir / m["scene"].get<std::string>())) << m["scene"];
        tinygltf::Model model;
        tinygltf::TinyGLTF loader;
        std::string error, warning;
        const std::string glb = (dir / m["scene_file"].get<std::string>()).string();
        EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, glb)) << glb << ": " << error;
        EXPECT_GT(model.meshes.size(), 10u) << glb;
        ++n.scenes;
      }
      if (!m["animation"].is_null()) {
        const DecodedAnimation a = read_webp_animation((dir / m["animation"].get<std::string>()).string());
        EXPECT_FALSE(a.frames.empty()) << m["animation"];
        ++n.animations;
      }
    }
  }
  for (const char* library : {"chart.min.js", "three.min.js", "GLTFLoader.js", "OrbitControls.js"})
    EXPECT_TRUE(fs::exists(dir / "report" / library)) << library;
  // Every local file the page itself names exists.
  const std::string html = read_file(dir / "index.html");
  const std::regex source("src=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), source); it != std::sregex_iterator(); ++it)
    EXPECT_TRUE(fs::exists(dir / (*it)[1].str())) << (*it)[1].str();
  return n;
}

// The page is HTML whose tags balance (scripts and styles aside).
inline void check_page_parses(const std::filesystem::path& dir) {
  std::string html = read_file(dir / "index.html");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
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

// Headless Chromium screenshots the page: not blank, and the 3-D view (its #203040 background) drew a scene.
inline void check_chromium_draws(const std::string& chromium, const std::filesystem::path& dir) {
  const std::filesystem::path shot = dir / "screenshot.png";
  const std::string command = chromium +
                              " --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1000,900"
                              " --screenshot=" + shot.string() + " file://" + (dir / "index.html").string() +
                              " >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const Image image = read_png(shot.string());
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
}

}  // namespace graspsim::test
