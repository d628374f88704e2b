// vp_check_config SCENARIO.yaml: loads a scenario and the materials it names, checks every
// value, and prints what was read in SI units. Exit 0 when valid, 1 with the error otherwise.
#include <iostream>

#include "virtual_planter/dem/material_config.hpp"
#include "virtual_planter/sowing/scenario.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: vp_check_config SCENARIO.yaml\n";
    return 2;
  }
  try {
    const vp::sowing::Scenario s = vp::sowing::load_scenario_file(argv[1]);
    const vp::dem::MaterialTable m = vp::dem::load_materials_file(s.materials_file);
    std::cout << "scenario " << argv[1] << ": valid\n"
              << "  forward speed " << s.forward_speed << " m/s, duration " << s.duration
              << " s, time steps MBD " << s.mbd_time_step << " s / DEM " << s.dem_time_step
              << " s (= MBD / " << s.dem_steps_per_mbd_step << ", requested "
              << s.requested_dem_time_step << " s)\n"
              << "  soil bin " << s.soil_bin.length << " x " << s.soil_bin.width << " m, soil "
              << s.soil_bin.soil_depth << " m deep, particle radius " << s.soil_bin.particle_radius
              << " m\n"
              << "  seed shape " << s.seed_shape << ", spacing " << s.plant_spacing
              << " m, sowing depth " << s.sowing_depth << " m\n"
              << "materials " << s.materials_file << ": " << m.size() << " materials, valid\n";
    for (int i = 0; i < m.size(); ++i)
      std::cout << "  " << m.material(i).name << ": density " << m.material(i).density
                << " kg/m^3, G " << m.material(i).shear_modulus << " Pa, E "
                << m.material(i).youngs_modulus << " Pa, nu " << m.material(i).poisson_ratio
                << "\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
