#include "pipeline/results_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "objects/error.hpp"
#include "pipeline/json_io.hpp"

namespace graspsim::pipeline {

LineAppender::LineAppender(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path_, std::string("cannot open for appending: ") + std::strerror(errno));
}

LineAppender::~LineAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void LineAppender::append(const std::string& line) {
  const std::string whole = line + "\n";
  // One write for the whole line: with O_APPEND it lands at the end in one piece. A short write (a full disk)
  // is an error, not retried, so no line is ever spliced from two writes.
  const ssize_t n = ::write(fd_, whole.data(), whole.size());
  if (n != static_cast<ssize_t>(whole.size()))
    throw std::runtime_error(path_ + ": cannot append a line: " + (n < 0 ? std::strerror(errno) : "short write"));
  ::fdatasync(fd_);
}

std::vector<std::string> read_whole_lines(const std::string& path, bool truncate_partial) {
  std::vector<std::string> lines;
  if (!std::filesystem::exists(path)) return lines;
  const std::string text = read_text(path);
  std::size_t begin = 0;
  for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1)
    if (end > begin) lines.push_back(text.substr(begin, end - begin));
  if (begin < text.size() && truncate_partial) {
    // The interrupted line's bytes go; the whole lines before it stay as they are.
    std::error_code ec;
    std::filesystem::resize_file(path, begin, ec);
    if (ec) throw InputError(path, "cannot drop the partial last line: " + ec.message());
  }
  return lines;
}

}  // namespace graspsim::pipeline
