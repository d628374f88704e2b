// config/scenario_default.yaml loads to its exact values; inconsistent values are rejected.
#include <gtest/gtest.h>

#include "virtual_planter/sowing/scenario.hpp"

using vp::config::ConfigError;
using vp::config::ConfigNode;

TEST(Scenario, DefaultFileLoads) {
  const auto s =
      vp::sowing::load_scenario_file(std::string(VP_SOURCE_DIR) + "/config/scenario_default.yaml");
  EXPECT_EQ(s.forward_speed, 1.11);
  EXPECT_EQ(s.speed_ramp_time, 0.2);
  EXPECT_EQ(s.duration, 5.0);
  EXPECT_EQ(s.mbd_time_step, 3e-4);
  EXPECT_EQ(s.requested_dem_time_step, 9e-6);
  EXPECT_EQ(s.dem_steps_per_mbd_step, 34);  // 33.3 DEM steps: the DEM step divides the MBD step
  EXPECT_EQ(s.dem_time_step, 3e-4 / 34);
  EXPECT_EQ(s.plant_spacing, 0.24);
  EXPECT_DOUBLE_EQ(s.sowing_depth, 0.05);
  EXPECT_EQ(s.seed_shape, "horse_tooth");
  EXPECT_EQ(s.soil_bin.width, 0.42);
  EXPECT_DOUBLE_EQ(s.soil_bin.particle_radius, 0.004);
  EXPECT_EQ(s.random_seed, 1);
  EXPECT_EQ(s.threads, 2);
  EXPECT_EQ(s.materials_file, std::string(VP_SOURCE_DIR) + "/config/materials.yaml");
}

TEST(Scenario, InconsistentValuesAreRejected) {
  const std::string base = R"(scenario:
  forward_speed: 1.11 m/s
  speed_ramp_time: 0.2 s
  duration: 5 s
  mbd_time_step: 3e-4 s
  dem_time_step: DT
  plant_spacing: 0.24 m
  sowing_depth: 50 mm
  seed_shape: SHAPE
  soil_bin: {length: 1 m, width: 0.4 m, soil_depth: 0.1 m, particle_radius: 4 mm,
             radius_spread: 0.1}
  materials_file: materials.yaml
  random_seed: 1
  threads: 2
)";
  auto make = [&](const std::string& dt, const std::string& shape) {
    std::string t = base;
    t.replace(t.find("DT"), 2, dt);
    t.replace(t.find("SHAPE"), 5, shape);
    return t;
  };
  auto error_of = [](const std::string& yaml) -> std::string {
    try {
      vp::sowing::load_scenario(ConfigNode::load_string(yaml, "/tmp/s.yaml"));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(error_of(make("9e-6 s", "wedge")), "accepted");
  EXPECT_EQ(error_of(make("1e-3 s", "wedge")),
            "/tmp/s.yaml: key 'scenario.dem_time_step': must not exceed mbd_time_step");
  EXPECT_EQ(error_of(make("9e-6 s", "cone")),
            "/tmp/s.yaml: key 'scenario.seed_shape': value 'cone' is not allowed; allowed "
            "horse_tooth, spherical, wedge, irregular");
}
