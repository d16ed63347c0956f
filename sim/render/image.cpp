#include "sim/render/image.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "objects/error.hpp"

namespace graspsim {

std::array<std::uint8_t, 4> Image::pixel(int x, int y) const {
  const std::size_t i = 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

void check_image_size(int width, int height, const std::string& what) {
  if (width >= 1 && height >= 1 && width <= kMaxImageSide && height <= kMaxImageSide) return;
  throw InputError("", what + ": " + std::to_string(width) + " x " + std::to_string(height) +
                           " pixels is not an image size; width and height must be 1 to " +
                           std::to_string(kMaxImageSide) + " pixels");
}

namespace {

// libpng reports errors by longjmp: this function keeps only plain values on its stack. Fast settings (zlib level
// 1, the "sub" filter): renders are mostly flat colour, which compresses well either way, and a snapshot's budget
// is tens of milliseconds. Returns an empty string or why it failed.
const char* encode_png(std::FILE* file, const Image& image, std::vector<png_bytep>& rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return "out of memory";
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return "libpng failed (disk full?)";
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return "";
}

}  // namespace

void write_png(const std::string& path, const Image& image) {
  check_image_size(image.width, image.height);
  if (image.rgba.size() != 4 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw std::invalid_argument("write_png: buffer size does not match the image size");
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y)
    rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.rgba.data()) + 4 * static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width);
  const std::string temporary = path + ".tmp";
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file) throw InputError(path, "cannot write the PNG: " + std::string(std::strerror(errno)));
  std::string why = encode_png(file, image, rows);
  if (std::fclose(file) != 0 && why.empty()) why = std::strerror(errno);
  replace_with_temporary(temporary, path, why, "PNG");
}

void replace_with_temporary(const std::string& temporary, const std::string& path, const std::string& why,
                            const std::string& what) {
  std::error_code ec;
  if (why.empty()) std::filesystem::rename(temporary, path, ec);
  if (!why.empty() || ec) {
    std::remove(temporary.c_str());
    throw InputError(path, "cannot write the " + what + ": " + (why.empty() ? ec.message() : why));
  }
}

Image read_png(const std::string& path) {
  reject_folder(path);
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) throw InputError(path, std::string("cannot read the PNG: ") + png.message);
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw InputError(path, "cannot read the PNG: " + why);
  }
  return image;
}

double differing_pixel_fraction(const Image& a, const Image& b, int tolerance) {
  if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size()) return 1.0;
  if (a.rgba.empty()) return 0.0;
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    int worst = 0;
    for (std::size_t c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])));
    if (worst > tolerance) ++differing;
  }
  return static_cast<double>(differing) / static_cast<double>(a.rgba.size() / 4);
}

void paint_border(Image& image, const std::array<double, 3>& rgb, int thickness) {
  std::array<std::uint8_t, 4> colour{};
  for (int c = 0; c < 3; ++c) colour[c] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(rgb[c], 0.0, 1.0)));
  colour[3] = 255;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const bool edge = x < thickness || y < thickness || x >= image.width - thickness || y >= image.height - thickness;
      if (!edge) continue;
      std::copy(colour.begin(), colour.end(), image.rgba.begin() + 4 * (static_cast<std::ptrdiff_t>(y) * image.width + x));
    }
}

}  // namespace graspsim
