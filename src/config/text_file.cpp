#include "virtual_planter/config/text_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "virtual_planter/config/config_error.hpp"

namespace vp::config {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open (missing or unreadable)");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file_atomically(const std::string& path, const std::string& bytes) {
  const std::string tmp = path + ".tmp";
  std::ofstream out;
  errno = 0;
  out.open(tmp, std::ios::binary | std::ios::trunc);
  if (!out.is_open()) {
    const int err = errno;
    throw std::runtime_error(path + ": cannot open \"" + tmp + "\" for writing" +
                             (err != 0 ? std::string(": ") + std::strerror(err) : std::string()));
  }
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (out.fail()) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": writing \"" + tmp + "\" failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename \"" + tmp + "\" onto it: " + ec.message());
  }
}

}  // namespace vp::config
