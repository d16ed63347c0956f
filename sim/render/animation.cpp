#include "sim/render/animation.hpp"

#include <webp/demux.h>
#include <webp/encode.h>
#include <webp/mux.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "objects/error.hpp"

namespace graspsim {

struct WebpAnimation::Encoder {
  WebPAnimEncoder* encoder = nullptr;
  ~Encoder() { WebPAnimEncoderDelete(encoder); }
};

WebpAnimation::WebpAnimation(const AnimationSettings& settings) : encoder_(std::make_unique<Encoder>()), settings_(settings) {
  check_image_size(settings.width, settings.height, "animation size");
  WebPAnimEncoderOptions options;
  if (!WebPAnimEncoderOptionsInit(&options)) throw std::runtime_error("libwebp: WebPAnimEncoderOptionsInit failed");
  options.anim_params.loop_count = 0;  // loop for ever
  options.anim_params.bgcolor = 0xffffffff;
  encoder_->encoder = WebPAnimEncoderNew(settings.width, settings.height, &options);
  if (!encoder_->encoder) throw std::runtime_error("libwebp: cannot make an animation encoder");
}

WebpAnimation::~WebpAnimation() = default;

void WebpAnimation::add_frame(const Image& frame, int time_ms) {
  if (frame.width != settings_.width || frame.height != settings_.height ||
      frame.rgba.size() != 4 * static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height))
    throw std::invalid_argument("animation frame of " + std::to_string(frame.width) + " x " + std::to_string(frame.height) +
                                " pixels in an animation of " + std::to_string(settings_.width) + " x " +
                                std::to_string(settings_.height));
  if (time_ms <= last_time_ms_) throw std::invalid_argument("animation frame times must increase");
  WebPConfig config;
  if (!WebPConfigInit(&config)) throw std::runtime_error("libwebp: WebPConfigInit failed");
  config.quality = settings_.quality;
  config.method = settings_.method;
  WebPPicture picture;
  if (!WebPPictureInit(&picture)) throw std::runtime_error("libwebp: WebPPictureInit failed");
  picture.width = frame.width;
  picture.height = frame.height;
  picture.use_argb = 1;
  const bool imported = WebPPictureImportRGBA(&picture, frame.rgba.data(), 4 * frame.width) != 0;
  const bool added = imported && WebPAnimEncoderAdd(encoder_->encoder, &picture, time_ms, &config) != 0;
  WebPPictureFree(&picture);
  if (!added) throw std::runtime_error(std::string("libwebp: cannot add a frame: ") + WebPAnimEncoderGetError(encoder_->encoder));
  last_time_ms_ = time_ms;
  ++frames_;
}

void WebpAnimation::finish(const std::string& path, int end_time_ms) {
  if (frames_ == 0) throw std::runtime_error("an animation without frames");
  if (end_time_ms <= last_time_ms_) end_time_ms = last_time_ms_ + 1;
  WebPData data;
  WebPDataInit(&data);
  if (!WebPAnimEncoderAdd(encoder_->encoder, nullptr, end_time_ms, nullptr) ||
      !WebPAnimEncoderAssemble(encoder_->encoder, &data)) {
    WebPDataClear(&data);
    throw std::runtime_error(std::string("libwebp: cannot assemble the animation: ") +
                             WebPAnimEncoderGetError(encoder_->encoder));
  }
  const std::string temporary = path + ".tmp";
  std::string why;
  if (std::FILE* file = std::fopen(temporary.c_str(), "wb")) {
    if (std::fwrite(data.bytes, 1, data.size, file) != data.size) why = std::strerror(errno);
    if (std::fclose(file) != 0 && why.empty()) why = std::strerror(errno);
  } else {
    why = std::strerror(errno);
  }
  WebPDataClear(&data);
  replace_with_temporary(temporary, path, why, "animation");
}

DecodedAnimation read_webp_animation(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path)) throw InputError(path, "cannot read the animation: no such file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  WebPAnimDecoderOptions options;
  if (!WebPAnimDecoderOptionsInit(&options)) throw std::runtime_error("libwebp: WebPAnimDecoderOptionsInit failed");
  options.color_mode = MODE_RGBA;
  options.use_threads = 0;
  const WebPData data{reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()};
  WebPAnimDecoder* decoder = WebPAnimDecoderNew(&data, &options);
  if (!decoder) throw InputError(path, "not a WebP animation");
  DecodedAnimation out;
  WebPAnimInfo info;
  bool ok = WebPAnimDecoderGetInfo(decoder, &info) != 0;
  if (ok) {
    out.width = static_cast<int>(info.canvas_width);
    out.height = static_cast<int>(info.canvas_height);
  }
  while (ok && WebPAnimDecoderHasMoreFrames(decoder)) {
    std::uint8_t* pixels = nullptr;
    int end_ms = 0;
    ok = WebPAnimDecoderGetNext(decoder, &pixels, &end_ms) != 0;
    if (!ok) break;
    Image frame;
    frame.width = out.width;
    frame.height = out.height;
    frame.rgba.assign(pixels, pixels + 4 * static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
    out.frames.push_back(std::move(frame));
    out.end_times_ms.push_back(end_ms);
  }
  WebPAnimDecoderDelete(decoder);
  if (!ok) throw InputError(path, "a damaged WebP animation");
  return out;
}

}  // namespace graspsim
