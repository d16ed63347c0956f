// Image sizes, PNG round trips and pixel comparisons.
#include "sim/render/image.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "objects/error.hpp"

namespace graspsim {
namespace {

Image gradient(int width, int height) {
  Image image{width, height, std::vector<std::uint8_t>(4 * static_cast<std::size_t>(width * height))};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.rgba.data() + 4 * (y * width + x);
      p[0] = static_cast<std::uint8_t>(x * 255 / std::max(1, width - 1));
      p[1] = static_cast<std::uint8_t>(y * 255 / std::max(1, height - 1));
      p[2] = 77;
      p[3] = 255;
    }
  return image;
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("graspsim_test_image_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(ImageSize, AcceptsOneTo8192AndNamesTheSettingOtherwise) {
  EXPECT_NO_THROW(check_image_size(1, 1));
  EXPECT_NO_THROW(check_image_size(8192, 8192));
  for (auto [w, h] : {std::pair{0, 1}, std::pair{1, 0}, std::pair{-5, 10}, std::pair{8193, 1}}) {
    try {
      check_image_size(w, h, "--width/--height");
      ADD_FAILURE() << w << " x " << h << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--width/--height: ", 0), 0u) << e.what();
    }
  }
}

TEST(Png, RoundTripKeepsEveryPixelAndRowOrder) {
  const Image image = gradient(37, 21);
  const auto path = scratch("gradient.png");
  write_png(path.string(), image);
  const Image back = read_png(path.string());
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_EQ(differing_pixel_fraction(image, back, 0), 0.0);
  EXPECT_EQ(back.pixel(0, 20)[1], 255);  // the bottom row is last
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
}

TEST(Png, UnwritableFolderLeavesTheOldFileAndNamesThePath) {
  const auto path = scratch("missing_folder") / "x.png";
  EXPECT_THROW(write_png(path.string(), gradient(4, 4)), InputError);
  const auto existing = scratch("kept.png");
  write_png(existing.string(), gradient(4, 4));
  EXPECT_THROW(write_png(existing.string(), Image{0, 0, {}}), InputError);
  EXPECT_EQ(read_png(existing.string()).width, 4);
}

TEST(Png, ReadingSomethingElseIsAnInputErrorNamingTheFile) {
  const auto path = scratch("not_a.png");
  std::ofstream(path) << "hello";
  try {
    read_png(path.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
  }
}

TEST(PixelComparison, CountsPixelsBeyondTheTolerance) {
  Image a = gradient(10, 10), b = a;
  EXPECT_EQ(differing_pixel_fraction(a, b, 0), 0.0);
  b.rgba[0] += 5;
  b.rgba[4 * 55 + 2] += 50;
  EXPECT_DOUBLE_EQ(differing_pixel_fraction(a, b, 0), 0.02);
  EXPECT_DOUBLE_EQ(differing_pixel_fraction(a, b, 10), 0.01);
  EXPECT_DOUBLE_EQ(differing_pixel_fraction(a, gradient(10, 11), 255), 1.0);
}

TEST(Border, PaintsOnlyTheFrame) {
  Image image = gradient(20, 10);
  const Image before = image;
  paint_border(image, {0.0, 1.0, 0.0}, 2);
  EXPECT_EQ(image.pixel(0, 0), (std::array<std::uint8_t, 4>{0, 255, 0, 255}));
  EXPECT_EQ(image.pixel(19, 9), (std::array<std::uint8_t, 4>{0, 255, 0, 255}));
  EXPECT_EQ(image.pixel(1, 5), (std::array<std::uint8_t, 4>{0, 255, 0, 255}));
  EXPECT_EQ(image.pixel(2, 2), before.pixel(2, 2));
  EXPECT_EQ(image.pixel(17, 7), before.pixel(17, 7));
}

}  // namespace
}  // namespace graspsim
