#include "pipeline/progress.hpp"

#include <cmath>
#include <cstdio>

namespace graspsim::pipeline {

Progress::Progress(std::ostream& out, bool terminal, std::string label)
    : out_(out), terminal_(terminal), label_(std::move(label)), started_(std::chrono::steady_clock::now()) {}

void Progress::start(std::size_t total, std::size_t done, std::size_t compared, std::size_t agreed) {
  const std::lock_guard lock(mutex_);
  total_ = total;
  done_ = done_before_ = done;
  compared_ = compared;
  agreed_ = agreed;
  started_ = std::chrono::steady_clock::now();
  if (done_before_ > 0 || terminal_) print_locked();
}

void Progress::trial_done(std::optional<bool> agrees) {
  const std::lock_guard lock(mutex_);
  ++done_;
  if (agrees) ++compared_, agreed_ += *agrees ? 1 : 0;
  if (!terminal_ && total_ > 50) {  // plain lines for a big run: every 2 percent
    const std::size_t percent = done_ * 100 / total_;
    if (percent < last_printed_percent_ + 2 && done_ != total_) return;
    last_printed_percent_ = percent;
  }
  print_locked();
}

void Progress::finish() {
  const std::lock_guard lock(mutex_);
  if (terminal_ && total_ > 0) out_ << "\n" << std::flush;
}

std::string Progress::duration_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s >= 3600) std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60) std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(text, sizeof text, "%lds", s);
  return text;
}

void Progress::print_locked() {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  const std::size_t done_now = done_ - done_before_;
  const double left_s = done_ >= total_ ? 0.0
                       : done_now > 0 ? elapsed / static_cast<double>(done_now) * static_cast<double>(total_ - done_)
                                      : -1.0;
  const std::string eta = left_s < 0 ? std::string("?") : duration_text(left_s);
  char agreement[32] = "-";
  if (compared_ > 0) std::snprintf(agreement, sizeof agreement, "%.2f", double(agreed_) / double(compared_));
  const std::string counts = std::to_string(done_) + "/" + std::to_string(total_) + " trials, agreement " +
                             agreement + ", elapsed " + duration_text(elapsed) + ", ETA " + eta;
  if (terminal_) {
    constexpr int width = 30;
    const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
    out_ << "\r" << label_ << " [" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << counts
         << "   " << std::flush;
  } else {
    out_ << "graspsim: " << label_ << ": " << counts << "\n" << std::flush;
  }
}

}  // namespace graspsim::pipeline
