#include "virtual_planter/sowing/scenario.hpp"

#include <algorithm>

#include "virtual_planter/dem/step_ratio.hpp"

namespace vp::sowing {

using config::ConfigNode;
using config::Dimension;
using config::Range;

namespace {

SoilBin read_bin(const ConfigNode& n) {
  SoilBin b;
  b.length = n.get_quantity("length", Dimension::kLength, Range::left_open(0.0, 100.0));
  b.width = n.get_quantity("width", Dimension::kLength, Range::left_open(0.0, 10.0));
  b.soil_depth = n.get_quantity("soil_depth", Dimension::kLength, Range::left_open(0.0, 5.0));
  b.particle_radius =
      n.get_quantity("particle_radius", Dimension::kLength, Range::left_open(0.0, 0.1));
  b.radius_spread = n.get_number("radius_spread", Range::right_open(0.0, 1.0));
  if (2.0 * b.particle_radius * (1.0 + b.radius_spread) > std::min(b.width, b.soil_depth))
    throw n.error("particle_radius", "particles larger than the bin's width or depth");
  return b;
}

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

}  // namespace

Scenario load_scenario(const ConfigNode& root) {
  const ConfigNode n = root.child("scenario");
  Scenario s;
  s.forward_speed = n.get_quantity("forward_speed", Dimension::kVelocity, Range::left_open(0, 5));
  s.speed_ramp_time = n.get_quantity("speed_ramp_time", Dimension::kTime, Range::closed(0.0, 10.0));
  s.duration = n.get_quantity("duration", Dimension::kTime, Range::left_open(0.0, 600.0));
  s.mbd_time_step = n.get_quantity("mbd_time_step", Dimension::kTime, Range::left_open(0.0, 1e-2));
  s.dem_time_step = n.get_quantity("dem_time_step", Dimension::kTime, Range::left_open(0.0, 1e-3));
  if (s.dem_time_step > s.mbd_time_step)
    throw n.error("dem_time_step", "must not exceed mbd_time_step");
  s.requested_dem_time_step = s.dem_time_step;
  s.dem_steps_per_mbd_step = dem::dem_steps_per_mbd_step(s.mbd_time_step, s.dem_time_step);
  s.dem_time_step = s.mbd_time_step / s.dem_steps_per_mbd_step;
  s.plant_spacing = n.get_quantity("plant_spacing", Dimension::kLength, Range::closed(0.02, 2.0));
  s.sowing_depth = n.get_quantity("sowing_depth", Dimension::kLength, Range::closed(0.01, 0.2));
  s.seed_shape = n.get_choice("seed_shape", {"horse_tooth", "spherical", "wedge", "irregular"});
  s.soil_bin = read_bin(n.child("soil_bin"));
  s.materials_file = folder_of(root.file()) + "/" + n.get_string("materials_file");
  s.random_seed = n.get_int("random_seed", 0, 2147483647L);
  s.threads = n.get_int("threads", 1, 256);
  root.check_all_used();
  return s;
}

Scenario load_scenario_file(const std::string& path) {
  return load_scenario(ConfigNode::load_file(path));
}

}  // namespace vp::sowing
