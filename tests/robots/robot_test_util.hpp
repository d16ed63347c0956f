#pragma once
// Shared helpers of the robots/ tests: temporary files, the test robots' paths, the WAM testdata.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace graspsim::test {

inline std::filesystem::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("graspsim_robots_" + std::string(info->test_suite_name()) + "_" + info->name());
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write_file(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path.string();
}

inline std::string robots_data(const std::string& name) {
  return std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/robots/" + name;
}

inline std::string wam_dir() { return std::string(GRASPSIM_TESTDATA_DIR) + "/robots/barrett_wam_bh282"; }

inline bool have_wam() { return std::filesystem::exists(wam_dir() + "/wam_bh282.urdf"); }

#define GRASPSIM_REQUIRE_WAM()                                                                             \
  do {                                                                                                     \
    if (!::graspsim::test::have_wam())                                                                     \
      GTEST_SKIP() << "testdata absent: " << ::graspsim::test::wam_dir() << " (set GRASPSIM_TESTDATA_DIR)"; \
  } while (0)

// The WAM description with its urdf and package paths pointed at GRASPSIM_TESTDATA_DIR (the shipped YAML
// assumes the default location ../shared/testdata next to the project).
inline std::string wam_yaml(const std::string& urdf_name = "wam_bh282.urdf") {
  std::ifstream in(robots_data("wam_bh282.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string rel = "../../../../shared/testdata/robots/barrett_wam_bh282";
  for (std::size_t pos; (pos = text.find(rel)) != std::string::npos;) text.replace(pos, rel.size(), wam_dir());
  const std::string from = wam_dir() + "/wam_bh282.urdf";
  if (auto pos = text.find(from); pos != std::string::npos) text.replace(pos, from.size(), wam_dir() + "/" + urdf_name);
  return write_file(temp_dir() / "wam_bh282.yaml", text);
}

}  // namespace graspsim::test
