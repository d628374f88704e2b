// What the DEM tells its users about a run: a refused time step names the material and the
// sphere radius that limit it (rayleigh_time_step.hpp), and the lost-particle line reports the
// spheres that left the domain (lost_particles.hpp), as a warning unless the set-up removes
// spheres on purpose.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "virtual_planter/dem/dem_error.hpp"
#include "virtual_planter/dem/lost_particles.hpp"
#include "virtual_planter/dem/material_config.hpp"
#include "virtual_planter/dem/rayleigh_time_step.hpp"
#include "virtual_planter/dem/simulation.hpp"

namespace {

using vp::dem::Simulation;
using vp::dem::SimulationSettings;
using vp::dem::Vec3;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The materials of config/materials.yaml: soil (G = 1 MPa) and maize (G = 140 MPa).
vp::dem::MaterialTable repository_materials() {
  return vp::dem::load_materials_file(std::string(VP_SOURCE_DIR) + "/config/materials.yaml");
}

}  // namespace

// A 1 mm soil sphere and a 2.1 mm maize sphere: the maize sphere is larger but much stiffer,
// T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766) = 2.05e-5 s against 1.73e-4 s for the soil
// sphere, so it limits the step, and the reference study's 9e-6 s exceeds 0.3 of its T_R.
TEST(RunReports, RefusedTimeStepNamesTheLimitingMaterialAndRadius) {
  const vp::dem::MaterialTable materials = repository_materials();
  const int soil = materials.index("soil"), maize = materials.index("maize");
  const vp::dem::Material& m = materials.material(maize);
  const double t_maize =
      vp::dem::rayleigh_time_step(2.1e-3, m.density, m.shear_modulus, m.poisson_ratio);
  const vp::dem::Material& s = materials.material(soil);
  ASSERT_GT(vp::dem::rayleigh_time_step(1e-3, s.density, s.shear_modulus, s.poisson_ratio),
            5.0 * t_maize);
  ASSERT_GT(9e-6, 0.3 * t_maize);
  SimulationSettings settings;
  settings.time_step = 9e-6;
  settings.gravity = Vec3::Zero();
  Simulation sim(materials, settings);
  sim.add_sphere({0.2, 0.5, 0.5}, 1e-3, soil);  // first: the limit is not simply sphere 0
  sim.add_sphere({0.8, 0.5, 0.5}, 2.1e-3, maize);
  try {
    sim.step();
    ADD_FAILURE() << "accepted dt = 9e-6 s above 0.3 T_R = " << 0.3 * t_maize << " s";
  } catch (const vp::dem::DemError& e) {
    EXPECT_EQ(std::string(e.what()),
              "time step 9e-06 s exceeds 0.3 of the Rayleigh time step " + num(t_maize) +
                  " s of material 'maize' spheres of radius 2.1 mm (the particle that limits "
                  "the step); allowed (0, " +
                  num(0.3 * t_maize) + "] s (or set allow_large_time_step)");
  }
  EXPECT_EQ(sim.time(), 0.0);
}

// One sphere shot out of the domain and one at rest: the first is lost and the run goes on;
// the line warns with the count. The same count is not a warning where it is expected.
TEST(RunReports, LostParticlesAreCountedAndReported) {
  const vp::dem::MaterialTable materials = repository_materials();
  SimulationSettings settings;
  settings.time_step = 1e-5;
  settings.gravity = Vec3::Zero();
  settings.domain_max = Vec3(0.1, 0.1, 0.1);
  Simulation sim(materials, settings);
  const int soil = materials.index("soil");
  sim.add_sphere({0.05, 0.05, 0.05}, 4e-3, soil);
  EXPECT_EQ(vp::dem::lost_particles_line("bed making", sim.lost_particles()),
            "bed making: lost particles: 0 (none left the domain)");
  sim.add_sphere({0.09, 0.02, 0.02}, 4e-3, soil, Vec3(100.0, 0.0, 0.0));  // 1 mm a step
  sim.step(100);
  EXPECT_EQ(sim.lost_particles(), 1);
  EXPECT_EQ(sim.particles().size(), 1u);
  EXPECT_EQ(vp::dem::lost_particles_line("coupled run", sim.lost_particles()),
            "WARNING: coupled run: lost particles: 1 (spheres that left the domain and were "
            "removed)");
  EXPECT_EQ(vp::dem::lost_particles_line("slip test", sim.lost_particles(), "off the plate"),
            "slip test: lost particles: 1 (spheres that left the domain and were removed); "
            "expected: off the plate");
}
