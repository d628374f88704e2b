// libFuzzer target: the YAML configuration layer on the fuzz bytes as text: ConfigNode::
// load_string (config/config_node.hpp), then every loader that reads a whole file through it,
// each on its own fresh parse, with check_all_used after it: materials, seed shapes, scenario,
// planter geometry, multibody settings, metrics settings, virtual calibration test and the
// coupled case (which resolves its paths against the source tree). A ConfigError is the
// documented refusal; a crash, a sanitizer finding or any other exception is a finding.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "virtual_planter/calib/virtual_test.hpp"
#include "virtual_planter/config/config_node.hpp"
#include "virtual_planter/coupling/coupled_case.hpp"
#include "virtual_planter/dem/material_config.hpp"
#include "virtual_planter/mbd/multibody_settings.hpp"
#include "virtual_planter/metrics/metrics_settings.hpp"
#include "virtual_planter/sowing/planter_geometry.hpp"
#include "virtual_planter/sowing/scenario.hpp"
#include "virtual_planter/sowing/seed_templates.hpp"

namespace {

using vp::config::ConfigNode;

const std::string kRoot = VP_SOURCE_DIR;
const std::string kOrigin = kRoot + "/config/cases/fuzz.yaml";

const std::vector<std::function<void(const ConfigNode&)>> kLoaders = {
    [](const ConfigNode& n) { vp::dem::load_materials(n); },
    [](const ConfigNode& n) { vp::sowing::load_seed_templates(n); },
    [](const ConfigNode& n) { vp::sowing::load_scenario(n); },
    [](const ConfigNode& n) { vp::sowing::load_planter_geometry(n); },
    [](const ConfigNode& n) { vp::mbd::load_multibody_settings(n); },
    [](const ConfigNode& n) { vp::metrics::load_metrics_settings(n); },
    [](const ConfigNode& n) { vp::calib::load_virtual_test_soil(n); },
    [](const ConfigNode& n) { vp::coupling::load_case(n, kRoot, kRoot + "/config/cases"); },
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    ConfigNode::load_string(text, kOrigin);
  } catch (const vp::config::ConfigError&) {
    return 0;
  }
  for (const auto& load : kLoaders) {
    try {
      const ConfigNode root = ConfigNode::load_string(text, kOrigin);
      load(root);
      root.check_all_used();
    } catch (const vp::config::ConfigError&) {
    }
  }
  return 0;
}
