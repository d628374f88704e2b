// A whole text file as a string (a URDF, a case file to copy beside a run's outputs).
#pragma once

#include <string>

namespace vp::config {

// The file's bytes; ConfigError "<path>: cannot open (missing or unreadable)".
std::string read_text_file(const std::string& path);

}  // namespace vp::config
