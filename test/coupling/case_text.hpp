// Test support: reading a case file as text and editing it before loading (coupled_case.hpp),
// and the message of what a call throws.
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <fstream>
#include <sstream>
#include <string>

namespace vp::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `text` with its first `from` replaced by `to` (a test failure when there is none).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// What f() throws (its what()), "(no error)" when it does not.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace vp::test
