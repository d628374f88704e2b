// Test support of every gtest (test/ is on their include path): unique temporary file and
// folder names per test, removed (with any ".tmp" sibling) when the test program exits, and
// reading a whole file.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

namespace vp::test {

struct TempFiles {
  std::vector<std::string> paths;
  ~TempFiles() {
    std::error_code ec;
    for (const std::string& p : paths) {
      std::filesystem::remove_all(p, ec);
      std::filesystem::remove_all(p + ".tmp", ec);
    }
  }
};

// <test temp dir>/vp_<tag>_<suite>_<test>_<pid>_<suffix>.
inline std::string temp_path(const std::string& tag, const std::string& suffix) {
  static TempFiles files;
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir(testing::TempDir());
  const std::string path =
      (dir / ("vp_" + tag + "_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
              std::to_string(static_cast<long>(getpid())) + "_" + suffix))
          .string();
  files.paths.push_back(path);
  return path;
}

// A new empty folder <test temp dir>/vp_<tag>_<suite>_<test>_<pid>_dir, removed with all in it
// when the test program exits.
inline std::string temp_dir(const std::string& tag) {
  const std::string path = temp_path(tag, "dir");
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  return path;
}

inline std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.is_open()) << path;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace vp::test
