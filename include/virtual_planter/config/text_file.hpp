// Whole files: one read into a string (a URDF, a case file to copy beside a run's outputs), one
// written from a string in a single step (a VTK frame, a table of results).
#pragma once

#include <string>

namespace vp::config {

// The file's bytes; ConfigError "<path>: cannot open (missing or unreadable)".
std::string read_text_file(const std::string& path);

// Writes `bytes` to "<path>.tmp" and renames that onto `path`: a write that fails or is cut
// short never leaves part of `bytes` under `path` (it keeps what it held), and the temporary
// is removed on failure. std::runtime_error naming `path`, the temporary and the system's
// reason when the temporary cannot be opened or written, or the rename fails.
void write_file_atomically(const std::string& path, const std::string& bytes);

}  // namespace vp::config
