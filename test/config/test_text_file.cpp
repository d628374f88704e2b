// Whole files (text_file.hpp): a file reads back byte for byte; an atomic write replaces what
// the path held, and one that fails (the folder missing, the path a folder) names the path,
// leaves the path as it was and leaves no temporary.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "virtual_planter/config/config_error.hpp"
#include "virtual_planter/config/text_file.hpp"

#include "temp_files.hpp"

namespace fs = std::filesystem;
using vp::config::read_text_file;
using vp::config::write_file_atomically;

namespace {

// Message of the std::runtime_error that writing `bytes` to `path` throws.
std::string write_error(const std::string& path, const std::string& bytes) {
  try {
    write_file_atomically(path, bytes);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception writing " << path;
  return "";
}

TEST(TextFile, AtomicWriteReplacesTheFileAndReadsBackByteForByte) {
  const fs::path dir = vp::test::temp_dir("text_file");
  const std::string path = (dir / "table.csv").string();
  const std::string bytes("a,b\n1,2\n\0\xff\r\n", 12);
  write_file_atomically(path, "old contents, longer than the new ones\n");
  write_file_atomically(path, bytes);
  EXPECT_EQ(read_text_file(path), bytes);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(TextFile, FailedWritesNameThePathAndLeaveNothingBehind) {
  const fs::path dir = vp::test::temp_dir("text_file");
  const std::string missing = (dir / "no_such_folder" / "x.csv").string();
  EXPECT_EQ(write_error(missing, "x")
                .rfind(missing + ": cannot open \"" + missing +
                           ".tmp\" for writing: No such file or directory",
                       0),
            0u);
  EXPECT_FALSE(fs::exists(missing + ".tmp"));
  // The path is a folder that holds a file: the temporary is written, the rename fails.
  const std::string folder = (dir / "results.csv").string();
  fs::create_directories(folder + "/inside");
  EXPECT_EQ(write_error(folder, "x").rfind(folder + ": cannot rename \"" + folder + ".tmp\"", 0),
            0u);
  EXPECT_FALSE(fs::exists(folder + ".tmp"));
  EXPECT_TRUE(fs::is_directory(folder + "/inside"));
}

TEST(TextFile, MissingFileIsAConfigErrorNamingIt) {
  try {
    read_text_file("/nonexistent/case.yaml");
    ADD_FAILURE() << "no exception";
  } catch (const vp::config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/case.yaml: cannot open (missing or unreadable)");
  }
}

}  // namespace
