#pragma once
// Images as the renderer makes them and PNG files through libpng.
//
// An Image is 8-bit RGBA, rows top first (row 0 is the top of the picture; OpenGL's bottom-up rows are flipped
// by the renderer), pixel (x, y) at rgba[4 * (y * width + x)]. Sizes are checked before any work:
// 1 <= width, height <= kMaxImageSide.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace graspsim {

// The largest image side the renderer accepts [pixels] (an 8192 x 8192 RGBA buffer is 256 MB).
inline constexpr int kMaxImageSide = 8192;

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // 4 * width * height bytes, rows top first

  std::array<std::uint8_t, 4> pixel(int x, int y) const;  // x, y within the image (not checked)
};

// Throws InputError("", "<what>: ... must be 1 to 8192 pixels ...") unless 1 <= width, height <= kMaxImageSide.
// `what` names the setting (e.g. "--width/--height") for the message.
void check_image_size(int width, int height, const std::string& what = "image size");

// Writes the image as an 8-bit RGBA PNG, atomically (a temporary file renamed into place, so an existing file is
// replaced only by a complete one). Throws InputError(path, ...) when it cannot be written.
void write_png(const std::string& path, const Image& image);
// The last step of an atomic write: renames the finished `temporary` file onto `path`; when `why` is not empty (the
// write failed) or the rename fails, removes the temporary file and throws InputError(path, "cannot write the
// <what>: ...").
void replace_with_temporary(const std::string& temporary, const std::string& path, const std::string& why,
                            const std::string& what);
// Reads a PNG (any colour type, converted to 8-bit RGBA). Throws InputError(path, ...) on a missing or bad file.
Image read_png(const std::string& path);

// Fraction of pixels whose largest channel difference exceeds `tolerance` (0-255): 0 for equal images, 1 when
// sizes differ.
double differing_pixel_fraction(const Image& a, const Image& b, int tolerance);

// Paints a border `thickness` pixels wide in a colour (rgb in [0, 1], opaque): the outcome frame of a snapshot.
void paint_border(Image& image, const std::array<double, 3>& rgb, int thickness);

}  // namespace graspsim
