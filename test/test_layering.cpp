// Enforces the layering of ../shared/design.md on the source tree: core layers include no
// ROS header and no header of a layer above them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace {

// Layers each layer may include (itself included).
const std::map<std::string, std::set<std::string>> kAllowed = {
    {"config", {"config"}},
    {"dem", {"config", "dem"}},
    {"mbd", {"config", "mbd"}},
    {"metrics", {"config", "metrics"}},
    {"calib", {"config", "dem", "calib"}},
    {"sowing", {"config", "dem", "mbd", "sowing"}},
    {"coupling", {"config", "dem", "mbd", "sowing", "metrics", "coupling"}},
};

std::vector<std::string> includes_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  const std::regex inc(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, inc)) out.push_back(m[1]);
  return out;
}

}  // namespace

TEST(Layering, CoreLayersIncludeNoRosAndNothingAbove) {
  int files = 0;
  for (const auto& [layer, allowed] : kAllowed) {
    for (const std::string top : {"include/virtual_planter/", "src/"}) {
      const fs::path dir = fs::path(VP_SOURCE_DIR) / (top + layer);
      if (!fs::exists(dir)) continue;
      for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        ++files;
        for (const std::string& inc : includes_of(entry.path())) {
          EXPECT_NE(inc.rfind("ros/", 0), 0u) << entry.path() << " includes " << inc;
          const std::string prefix = "virtual_planter/";
          if (inc.rfind(prefix, 0) != 0) continue;
          const std::string used =
              inc.substr(prefix.size(), inc.find('/', prefix.size()) - prefix.size());
          EXPECT_TRUE(allowed.count(used)) << entry.path() << " (layer " << layer << ") includes "
                                           << inc << " of layer " << used;
        }
      }
    }
  }
  EXPECT_GT(files, 4);
}
