// Animated WebP through libwebp: what is written decodes back with its size, its frames' times and their
// colours; bad sizes, frames and paths are refused with clear errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "objects/error.hpp"
#include "sim/render/animation.hpp"

namespace {

namespace fs = std::filesystem;
using graspsim::AnimationSettings;
using graspsim::Image;
using graspsim::WebpAnimation;

Image filled(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image image{width, height, {}};
  for (int k = 0; k < width * height; ++k) image.rgba.insert(image.rgba.end(), {r, g, b, 255});
  return image;
}

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("graspsim_animation_" + std::to_string(::getpid()) + "_" + name);
}

TEST(WebpAnimation, DecodesBackWithItsSizeFrameTimesAndColours) {
  const AnimationSettings settings{64, 48, 80.0f, 2};
  WebpAnimation animation(settings);
  // Red, green, blue, each shown 50 ms; the whole animation lasts 150 ms.
  animation.add_frame(filled(64, 48, 220, 20, 20), 0);
  animation.add_frame(filled(64, 48, 20, 220, 20), 50);
  animation.add_frame(filled(64, 48, 20, 20, 220), 100);
  const fs::path file = scratch("rgb.webp");
  animation.finish(file.string(), 150);
  const graspsim::DecodedAnimation decoded = graspsim::read_webp_animation(file.string());
  fs::remove(file);
  EXPECT_EQ(decoded.width, 64);
  EXPECT_EQ(decoded.height, 48);
  ASSERT_EQ(decoded.frames.size(), 3u);
  EXPECT_EQ(decoded.end_times_ms, (std::vector<int>{50, 100, 150}));
  for (std::size_t k = 0; k < 3; ++k) {
    const auto p = decoded.frames[k].pixel(32, 24);
    EXPECT_GT(p[k], 180) << "frame " << k;  // lossy, but its colour's channel dominates
    EXPECT_LT(p[(k + 1) % 3], 60) << "frame " << k;
  }
}

TEST(WebpAnimation, SameFramesGiveTheSameBytes) {
  auto write = [](const fs::path& file) {
    WebpAnimation animation({32, 32, 60.0f, 2});
    for (int k = 0; k < 4; ++k) animation.add_frame(filled(32, 32, std::uint8_t(40 * k), 100, 200), 40 * k);
    animation.finish(file.string(), 160);
  };
  const fs::path a = scratch("a.webp"), b = scratch("b.webp");
  write(a);
  write(b);
  auto bytes = [](const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(bytes(a), bytes(b));
  EXPECT_EQ(graspsim::read_webp_animation(a.string()).frames.size(), 4u);
  fs::remove(a);
  fs::remove(b);
}

TEST(WebpAnimation, RefusesBadSizesFramesAndTimes) {
  EXPECT_THROW(WebpAnimation({0, 240, 60.0f, 2}), graspsim::InputError);
  EXPECT_THROW(WebpAnimation({320, 9000, 60.0f, 2}), graspsim::InputError);
  WebpAnimation animation({16, 16, 60.0f, 2});
  EXPECT_THROW(animation.add_frame(filled(8, 16, 0, 0, 0), 0), std::invalid_argument);
  animation.add_frame(filled(16, 16, 0, 0, 0), 10);
  EXPECT_THROW(animation.add_frame(filled(16, 16, 0, 0, 0), 10), std::invalid_argument);
  EXPECT_THROW(WebpAnimation({16, 16, 60.0f, 2}).finish(scratch("empty.webp").string(), 100), std::runtime_error);
}

TEST(WebpAnimation, AnUnwritablePathIsAnInputErrorNamingIt) {
  WebpAnimation animation({16, 16, 60.0f, 2});
  animation.add_frame(filled(16, 16, 0, 0, 0), 0);
  try {
    animation.finish("/nonexistent-folder/x.webp", 100);
    FAIL() << "no error";
  } catch (const graspsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/x.webp"), std::string::npos) << e.what();
  }
}

TEST(WebpAnimation, ReadingSomethingElseIsAnInputError) {
  const fs::path file = scratch("not.webp");
  { std::FILE* f = std::fopen(file.c_str(), "w"); std::fputs("not a picture", f); std::fclose(f); }
  EXPECT_THROW(graspsim::read_webp_animation(file.string()), graspsim::InputError);
  fs::remove(file);
  EXPECT_THROW(graspsim::read_webp_animation(file.string()), graspsim::InputError);
}

}  // namespace
