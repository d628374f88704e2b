#include "virtual_planter/config/text_file.hpp"

#include <fstream>
#include <sstream>

#include "virtual_planter/config/config_error.hpp"

namespace vp::config {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open (missing or unreadable)");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace vp::config
