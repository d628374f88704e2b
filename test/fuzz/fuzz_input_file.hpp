// Fuzz-target support: the fuzz bytes as a file, for readers that take a path. Each process has
// its own file (mkstemp in /tmp, so parallel fuzzers never share one), rewritten for every
// input and removed when the process exits normally.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace vp::fuzz {

class InputFile {
 public:
  InputFile() {
    char name[] = "/tmp/vp_fuzz_XXXXXX";
    const int fd = mkstemp(name);
    if (fd < 0) {
      std::perror("vp fuzz: mkstemp");
      std::abort();
    }
    close(fd);
    path_ = name;
  }
  ~InputFile() { std::remove(path_.c_str()); }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  // Replaces the file's content with the n bytes at p; returns its path.
  const std::string& write(const void* p, std::size_t n) {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (!f || (n && std::fwrite(p, 1, n, f) != n) || std::fclose(f) != 0) {
      std::perror(("vp fuzz: writing " + path_).c_str());
      std::abort();
    }
    return path_;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The process's input file, written with the n bytes at p.
inline const std::string& write_input(const std::uint8_t* p, std::size_t n) {
  static InputFile file;
  return file.write(p, n);
}

}  // namespace vp::fuzz
