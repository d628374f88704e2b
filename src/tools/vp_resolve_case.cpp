// vp_resolve_case CASE.yaml --package-root DIR [--speed V] [--duration T] [--shape S]
// The launch files' check of a coupled case (coupled_case.hpp) before anything starts: loads
// the case with the launch overrides (speed: mbd.drive.speed, duration, shape:
// mbd.seed_meter.shape; empty = the case's own), builds its multibody from the URDF its `urdf` key
// names (joints, springs, drive, initial joints, contact bodies), and prints that URDF on stdout
// for the robot_description parameter
// (<param command="...">). On any error: one line "vp_resolve_case: ..." on stderr naming the
// file, key or launch argument and what is allowed, nothing on stdout, exit 1; usage errors
// exit 2. A missing case file lists the cases shipped beside it.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "virtual_planter/config/text_file.hpp"
#include "virtual_planter/coupling/coupled_run.hpp"
#include "virtual_planter/sowing/seed_templates.hpp"

namespace fs = std::filesystem;

namespace {

// The names (file stems) of the case files in `dir`: YAML files with an `mbd` section.
std::string cases_in(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() != ".yaml") continue;
    try {
      if (YAML::LoadFile(e.path().string())["mbd"]) names.push_back(e.path().stem().string());
    } catch (const YAML::Exception&) {
    }
  }
  std::sort(names.begin(), names.end());
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string usage =
      "usage: vp_resolve_case CASE.yaml --package-root DIR [--speed V] [--duration T] "
      "[--shape S]\n";
  std::string case_path, root, speed, duration, shape;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--package-root" && k + 1 < argc) {
      root = argv[++k];
    } else if (a == "--speed" && k + 1 < argc) {
      speed = argv[++k];
    } else if (a == "--duration" && k + 1 < argc) {
      duration = argv[++k];
    } else if (a == "--shape" && k + 1 < argc) {
      shape = argv[++k];
    } else if (case_path.empty() && a.rfind("--", 0) != 0) {
      case_path = a;
    } else {
      std::cerr << usage;
      return 2;
    }
  }
  if (case_path.empty() || root.empty()) {
    std::cerr << usage;
    return 2;
  }
  try {
    const fs::path folder =
        fs::path(case_path).has_parent_path() ? fs::path(case_path).parent_path() : ".";
    if (!fs::is_regular_file(case_path))
      throw std::runtime_error("case file " + case_path + " does not exist; cases in " +
                               folder.string() + ": " + cases_in(folder) +
                               " (case:=NAME), or give case_file:=PATH");
    YAML::Node tree;
    try {
      tree = YAML::LoadFile(case_path);
    } catch (const YAML::Exception& e) {  // yaml-cpp's message has the line, not the file
      throw std::runtime_error(case_path + ": not valid YAML: " + e.what());
    }
    if (!tree.IsMap())
      throw std::runtime_error(case_path + ": the top level must be a map of keys");
    if (!speed.empty()) {
      if (!tree["mbd"] || !tree["mbd"]["drive"])
        throw std::runtime_error("speed:=" + speed + ": case " + case_path +
                                 " has no mbd.drive (nothing is driven); leave speed empty");
      tree["mbd"]["drive"]["speed"] = speed;
    }
    if (!duration.empty()) tree["duration"] = duration;
    if (!shape.empty()) {
      if (!tree["mbd"] || !tree["mbd"]["seed_meter"])
        throw std::runtime_error("shape:=" + shape + ": case " + case_path +
                                 " has no mbd.seed_meter (no seeds); leave shape empty");
      tree["mbd"]["seed_meter"]["shape"] = shape;
    }
    std::stringstream text;
    text << tree;
    const vp::coupling::CoupledCase c =
        vp::coupling::load_case(vp::config::ConfigNode::load_string(text.str(), case_path), root,
                                fs::path(case_path).parent_path().string());
    const std::string urdf = vp::config::read_text_file(c.urdf_file);
    vp::coupling::MbdSide check(c, urdf, c.urdf_file, root);
    if (c.mbd.seed_meter && !c.dem.seeds_file.empty()) {
      const auto templates = vp::sowing::load_seed_templates_file(c.dem.seeds_file);
      try {
        for (const std::string& shape : c.mbd.seed_meter->shapes)
          vp::sowing::find_seed_template(templates, shape);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(case_path + ": mbd.seed_meter.shape: " + e.what());
      }
    }
    std::cout << urdf;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "vp_resolve_case: " << e.what() << "\n";
    return 1;
  }
}
