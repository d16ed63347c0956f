#pragma once
// Animated WebP files through libwebp's WebPAnimEncoder (libwebpmux), and their decoding back through
// WebPAnimDecoder (libwebpdemux): a trial's animation, frames of one size at given times.
//
// Frames are Images (image.hpp: RGBA, rows top first), all of the animation's size, added in time order. Lossy
// encoding (quality 0-100) with keyframes chosen by the encoder; the file is written atomically (a temporary file
// renamed into place) on finish(). Deterministic: the same frames and times give the same bytes. Times in ms.
#include <memory>
#include <string>
#include <vector>

#include "sim/render/image.hpp"

namespace graspsim {

struct AnimationSettings {
  int width = 320, height = 240;  // pixels, 1 to kMaxImageSide (checked by the constructor)
  float quality = 60.0f;          // lossy quality 0-100
  int method = 2;                 // encoder effort 0 (fast) - 6 (small)
};

class WebpAnimation {
 public:
  // Throws InputError for a bad size (before any work) and std::runtime_error when libwebp refuses.
  explicit WebpAnimation(const AnimationSettings& settings = {});
  ~WebpAnimation();
  WebpAnimation(const WebpAnimation&) = delete;
  WebpAnimation& operator=(const WebpAnimation&) = delete;

  // Adds a frame shown from time_ms on (strictly after the previous frame's time). Throws std::invalid_argument
  // for a frame of another size or a time that does not increase.
  void add_frame(const Image& frame, int time_ms);
  int frames() const { return frames_; }
  // Ends the animation at end_time_ms (the last frame's display ends then; > its time) and writes it to path.
  // Throws InputError(path, ...) when it cannot be written, std::runtime_error when there is no frame.
  void finish(const std::string& path, int end_time_ms);

 private:
  struct Encoder;
  std::unique_ptr<Encoder> encoder_;
  AnimationSettings settings_;
  int frames_ = 0, last_time_ms_ = -1;
};

// An animated WebP decoded back: its size, and each frame (fully composed) with the time its display ends.
struct DecodedAnimation {
  int width = 0, height = 0;
  std::vector<Image> frames;
  std::vector<int> end_times_ms;  // per frame
};
// Throws InputError(path, ...) for a missing file or one that is not an animated WebP.
DecodedAnimation read_webp_animation(const std::string& path);

}  // namespace graspsim
