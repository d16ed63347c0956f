#pragma once
// Shared by the fuzz targets: the input as a file (most loaders read paths, as the command line does) and the
// rule that bad input may only end as InputError. Any other exception escapes LLVMFuzzerTestOneInput and
// libFuzzer reports it as a crash: in graspsim it would be an internal error (exit status 3), a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "objects/error.hpp"

namespace graspsim::fuzz {

// A scratch folder of this process, made once; the replay removes it at the end, a fuzzer leaves it in the
// temporary folder.
inline const std::filesystem::path& scratch_folder() {
  static const std::filesystem::path folder = [] {
    const std::filesystem::path f = std::filesystem::temp_directory_path() / ("graspsim_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(f);
    return f;
  }();
  return folder;
}

// Writes the input to scratch_folder()/name and returns the path.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::filesystem::path path = scratch_folder() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

// Runs the parser; InputError is the expected end of bad input.
template <class Parse>
int accept_input_errors(Parse&& parse) {
  try {
    parse();
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace graspsim::fuzz
