// A sowing scenario: the machine's drive, the field, the time steps and the run settings.
// Loaded from YAML (config/scenario_default.yaml is the reference); SI units throughout.
#pragma once

#include <string>

#include "virtual_planter/config/config_node.hpp"

namespace vp::sowing {

struct SoilBin {
  double length = 0.0;           // m, along x (travel)
  double width = 0.0;            // m, along y
  double soil_depth = 0.0;       // m, soil below z = 0
  double particle_radius = 0.0;  // m, mean soil particle radius
  double radius_spread = 0.0;    // 1, half-width of the uniform radius distribution / mean
};

struct Scenario {
  double forward_speed = 0.0;    // m/s, along +x
  double speed_ramp_time = 0.0;  // s, linear ramp from rest
  double duration = 0.0;         // s of simulated time
  double mbd_time_step = 0.0;    // s
  double dem_time_step = 0.0;    // s, mbd_time_step / dem_steps_per_mbd_step (step_ratio.hpp)
  double requested_dem_time_step = 0.0;  // s, as the file gives it
  int dem_steps_per_mbd_step = 1;
  double plant_spacing = 0.0;  // m, target seed spacing
  double sowing_depth = 0.0;   // m, furrower working depth
  std::string seed_shape;      // horse_tooth | spherical | wedge | irregular
  SoilBin soil_bin;
  std::string materials_file;  // resolved against the scenario file's folder
  long random_seed = 0;
  long threads = 1;
};

Scenario load_scenario(const config::ConfigNode& root);
Scenario load_scenario_file(const std::string& path);

}  // namespace vp::sowing
