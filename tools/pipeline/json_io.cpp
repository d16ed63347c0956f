#include "pipeline/json_io.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "objects/error.hpp"

namespace graspsim::pipeline {

std::string read_text(const std::string& path) {
  if (path == "-") {
    std::ostringstream buffer;
    buffer << std::cin.rdbuf();
    return buffer.str();
  }
  reject_folder(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, std::string("cannot open file: ") + std::strerror(errno));
  // In one read of the file's size (a character iterator takes ~10 ns a byte: 90 ms for a 10,000-case batch);
  // a stream whose size is unknown (a pipe) is copied through a buffer.
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) {
    in.clear();
    in.seekg(0);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return std::move(buffer).str();
  }
  std::string text(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  in.read(text.data(), size);
  if (in.gcount() != size) throw InputError(path, std::string("cannot read file: ") + std::strerror(errno));
  return text;
}

nlohmann::json parse_json(const std::string& text, const std::string& path) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the 1-based offset of the error; turn it into a line number.
    const std::size_t end = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    throw InputError(path, "malformed JSON: " + (pos == std::string::npos ? what : what.substr(pos)), line);
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large for a double ("number overflow parsing '1e400'"). nlohmann gives no position, only the
    // token: its first occurrence gives the line.
    std::string what = e.what();
    int line = 0;
    const auto open = what.find('\''), close = what.rfind('\'');
    if (open != std::string::npos && close > open) {
      const std::size_t at = text.find(what.substr(open + 1, close - open - 1));
      if (at != std::string::npos)
        line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    }
    const auto pos = what.find("number overflow");
    throw InputError(path,
                     (pos == std::string::npos ? what : what.substr(pos)) +
                         " (a number too large for a double; numbers must be finite)",
                     line);
  }
}

void write_text_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path temporary = target.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, std::string("cannot write file: ") + std::strerror(errno));
    out << text;
    if (!out.flush()) throw InputError(path, "write failed");
  }
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) throw InputError(path, "cannot replace file: " + ec.message());
}

namespace {

namespace fs = std::filesystem;

// A folder we may create entries in (access() answers for the effective user, as the write would).
void require_writable_folder(const fs::path& folder, const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError(path, what + ": '" + folder.string() + "' is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw InputError(path, what + ": folder '" + folder.string() + "' is not writable (" + std::strerror(errno) + ")");
}

}  // namespace

void check_output_file(const std::string& path, const std::string& flag) {
  if (path.empty()) return;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, "is a folder; " + flag + " wants a file name");
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  if (!fs::exists(folder, ec))
    throw InputError(path, "cannot write " + flag + ": folder '" + folder.string() + "' does not exist");
  require_writable_folder(folder, path, "cannot write " + flag);
}

void check_output_folder(const std::string& dir, const std::string& flag) {
  std::error_code ec;
  const fs::path target(dir);
  if (fs::exists(target, ec)) {
    if (!fs::is_directory(target, ec))
      throw InputError(dir, "exists and is not a folder; " + flag +
                                " wants a folder (for results.jsonl and summary.json)");
    require_writable_folder(target, dir, "cannot write " + flag);
    return;
  }
  // The nearest ancestor that exists is where the folder would be created.
  fs::path ancestor = fs::absolute(target, ec).parent_path();
  while (!fs::exists(ancestor, ec)) {
    const fs::path up = ancestor.parent_path();
    if (up == ancestor) break;
    ancestor = up;
  }
  require_writable_folder(ancestor, dir, "cannot create " + flag);
}

void write_json(const nlohmann::json& value, const std::string& out_path) {
  const std::string text = value.dump(2) + "\n";
  if (out_path.empty()) {
    std::cout << text << std::flush;
    return;
  }
  write_text_atomically(out_path, text);
}

}  // namespace graspsim::pipeline
