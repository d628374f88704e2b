// Shared parts of the virtual calibration tests (slip_test.hpp, repose_test.hpp,
// probe_test.hpp; ../shared/reference_study.md, "Virtual tests used for calibration"): the soil
// and steel of a test and its YAML loader, the simulation settings, pouring soil into a region,
// stepping with progress reports, and the CSV writer of the result curves. SI units (m, s, kg,
// N, Pa).
//
// Configuration file (config/calib/{slip,repose,probe}_test.yaml), top-level keys:
//   materials: ../materials.yaml   # material file (material_config.hpp), relative to this file
//   soil: soil                     # material of the spheres, a name in that file
//   steel: steel                   # material of every wall (plate, cylinder, cup, probe)
//   radius: 4 mm                   # mean sphere radius, (0, 0.1] m
//   radius_spread: 0.1             # radii uniform in radius (1 +- spread), [0, 1)
//   time_step: 1e-4 s              # DEM time step, (0, 0.3 T_R]
//   threads: 2                     # OpenMP threads, [1, 256]
//   seed: 1                        # random insertion, [0, 2^31 - 1]
//   slip: {...}                    # the section of the test that is run (its header lists it)
// Every key is required; the test's section keys are optional (defaults: the study's values).
//
// Time step: Simulation refuses dt above 0.3 of the Rayleigh time step (rayleigh_time_step.hpp)
//   T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766)
// of the smallest sphere, r = radius (1 - spread); the loader checks it and names the key. With
// steel at G = 7e10 Pa the soil-steel contact modulus E* = 1 / ((1 - nu_s^2) / E_s + (1 - nu_w^2)
// / E_w) is within 0.002 % of the soil's E_s / (1 - nu_s^2), so the soft soil (G = 1e6 Pa) alone
// sets the stiffness and T_R; for r = 3.6 mm T_R = 6.2e-4 s. EEPA unloading is stiffer than
// loading by 1 / (1 - lambda_p) (eepa_normal_force.hpp), which shortens the contact period by
// sqrt(1 - lambda_p) (0.63 for lambda_p = 0.6): the configs use about 0.15 T_R.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "virtual_planter/config/config_node.hpp"
#include "virtual_planter/dem/material.hpp"
#include "virtual_planter/dem/particle_factory.hpp"
#include "virtual_planter/dem/simulation.hpp"

namespace vp::calib {

struct VirtualTestSoil {
  dem::MaterialTable materials;
  int soil = 0;                // index of the sphere material
  int steel = 1;               // index of the wall material
  double radius = 0.004;       // m, mean sphere radius
  double radius_spread = 0.1;  // 1
  double time_step = 1e-4;     // s
  int threads = 2;
  std::uint64_t seed = 1;
  std::string materials_file;  // the file it was loaded from ("" when built in code)
};

// Reads the top-level keys above from `root` (not the test's section, not check_all_used).
// Throws config::ConfigError naming the file and the key (the material file's own errors name
// that file), e.g. for a time step above 0.3 T_R.
VirtualTestSoil load_virtual_test_soil(const config::ConfigNode& root);

// A test section's optional keys: the value of `key` in `section` (SI) when present, else
// `fallback` (the default of the test's parameters). ConfigError as ConfigNode's getters.
double quantity_or(const config::ConfigNode& section, const std::string& key, config::Dimension dim,
                   const config::Range& range, double fallback);
double number_or(const config::ConfigNode& section, const std::string& key,
                 const config::Range& range, double fallback);
// An amount of soil: `particles` (a count in [1, 10^7]) or `mass` (kg, (0, 1000]), not both;
// `fallback` when neither is given.
dem::InsertionTarget amount_or(const config::ConfigNode& section,
                               const dem::InsertionTarget& fallback);

// Throws std::invalid_argument "<test>: <name> <value> is outside the allowed range <allowed>"
// unless ok.
void require_parameter(bool ok, const std::string& test, const std::string& name, double value,
                       const std::string& allowed);

// Largest sphere radius, radius (1 + spread), m.
double max_radius(const VirtualTestSoil& soil);

struct TestProgress {
  std::string phase;      // e.g. "settling", "tilting"
  double sim_time = 0.0;  // s
  double fraction = 0.0;  // of the planned simulated time, [0, 1]
};
using ProgressCallback = std::function<void(const TestProgress&)>;

// Calls progress (when set) with fraction = min(1, sim_time / planned_end).
void report(const ProgressCallback& progress, const std::string& phase, double sim_time,
            double planned_end);

// Settings of a test simulation: domain [lo, hi] (m), the soil's time step and threads, gravity
// 9.81 m/s^2 along -z, Verlet skin 0.5 mean radius.
dem::SimulationSettings test_settings(const VirtualTestSoil& soil, const dem::Vec3& lo,
                                      const dem::Vec3& hi);

// Steps of dt in a duration: max(1, round(duration / dt)).
std::int64_t steps_in(double duration, double dt);

// Advances sim by `duration` (s) in about 20 chunks, reporting after each.
void run_phase(dem::Simulation& sim, double duration, const std::string& phase, double planned_end,
               const ProgressCallback& progress);

// Pours soil spheres (the soil's size distribution, material and seed) into `region` until
// `target` (a count or a mass) is met: each round fills the region as far as random sequential
// addition allows (particle_factory.hpp), then runs round_time (s) so that the spheres fall out
// of the region and make room. Throws std::runtime_error with the amount poured when max_rounds
// rounds do not meet the target.
dem::InsertionResult pour_soil(dem::Simulation& sim, const VirtualTestSoil& soil,
                               const dem::Box& region, const dem::InsertionTarget& target,
                               double round_time, int max_rounds, double planned_end,
                               const ProgressCallback& progress);

// A result curve: named columns, one row per sample.
struct Curve {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

// Writes the header line and the rows, cells separated by ',', numbers with 17 significant
// digits (csv_table.hpp, format_double). Throws std::runtime_error naming the path when it
// cannot be written or a row's length differs from the header's; such a curve leaves no file.
void write_curve_csv(const std::string& path, const Curve& curve);

}  // namespace vp::calib
