// A coupled DEM-MBD case: one YAML file with the run's length, the multibody side and the DEM
// side (test/ros/plate_on_slider.yaml is a complete example). SI units after loading.
//
//   urdf: package://virtual_planter/test/ros/plate_on_slider.urdf   # in-process runs; the ROS
//                                           # nodes take robot_description instead
//   duration: 0.3 s                         # simulated time, (0, 1000] s; or
//   travel: 3.552 m                         # the distance the drive drives, (0, 1000] m: the
//                                           # run lasts travel / mbd.drive.speed, so a speed
//                                           # override (speed:=) keeps the distance; a
//                                           # duration beside it (duration:=) wins
//   checkpoint_interval: 0.5 s              # optional, (0, 1000] s of sim time: the run
//                                           # checkpoints at every whole multiple of it, so
//                                           # that it can be resumed (run_checkpoint.hpp)
//   mbd:                                    # multibody_settings.hpp sections, and:
//     simulation: {time_step: 5e-4 s, gravity: [0, 0, -9.81]}
//     stops: {stiffness: 0, damping: 0}
//     contact_bodies: [plate]               # links that touch the soil, each once
//     initial_joints:                       # optional
//       - {joint: slider, position: 2 mm, velocity: 0 m/s}   # revolute: deg, rad, rad/s
//                                           # (bare numbers: SI of the joint's kind);
//                                           # velocity: drive = the drive's speed (its joint)
//     seed_meter:                           # optional; needs a drive (the ground speed)
//       {cells: 18, spacing: 0.24 m, shape: horse_tooth, release_link: carriage,   # or shape:
//                                           # mix: the seeds file's shapes in turn
//        release_point: [0, 0, -0.05],       # m, in the release link's frame
//        joint: metering_wheel_shaft,        # optional: turned at the meter's wheel speed
//        seeds: 2}                           # optional: release only the first N seeds (a
//                                            # short test run that follows each to the end)
//   dem:
//     materials: package://virtual_planter/test/ros/materials_beads.yaml
//     time_step: 5e-5 s                     # (0, 1e-3] s, requested; see "Time steps"
//     threads: 2                            # [1, 256]
//     skin: 1 mm                            # Verlet skin, (0, 0.1] m
//     domain_margin: 0.2 m                  # the domain is the bin plus this on every side
//     cache: output/beds                    # optional: folder of the settled beds
//                                           # (soil_bed.hpp); default: output/beds under
//                                           # the current directory (the launch files
//                                           # give cache:=, default $PWD/output/beds)
//     bed: {length: 0.12 m, width: 0.12 m, depth: 0.03 m, radius: 2.5 mm, radius_spread: 0.1,
//           material: beads, seed: 1, settle_time: 0.3 s, relax_time: 0.05 s,
//           wall_height: 0.05 m}            # bin walls from the floor to z = wall_height
//     bodies: [{link: plate, material: steel}]   # every contact body, meshed from the URDF
//     seeds: package://virtual_planter/config/seeds.yaml           # optional: seed shapes
//     seed_material: maize_dem              # optional: instead of the seeds file's material
//     pairs:                                # optional: the case's own set for pairs of the
//       - {materials: [soil, steel], ...}   # materials file, in its format (e.g. soil-steel
//                                           # calibrated for the case's particle size)
//     output: {seed_state_rate: 50 Hz, cloud_rate: 10 Hz, cloud_stride: 4,
//              surface_rate: 2 Hz, surface_cell: 10 mm}   # optional: soil height maps at
//                                           # that rate and at the end (dem/height_map.hpp;
//                                           # cell default: a sphere diameter)
//     sleep: {distance: 0.3 mm, time: 0.03 s, wake_distance: 30 mm, wake_speed: 0.05 m/s,
//             check_interval: 20}           # optional: soil at rest away from the moving
//                                           # bodies sleeps (dem/sleep_settings.hpp)
//     stream: {ahead: 0.3 m, behind: 0.1 m, slab: 0.05 m}   # optional, needs sleep: only the
//                                           # soil near the machine is in the DEM (dem_side.hpp)
//     guard: {max_speed: 20 m/s, max_rms_speed: 5 m/s, max_overlap: 1,
//             max_body_speed: 10 m/s}      # optional, each key too: the blow-up guard's
//                                           # bounds (dem/blow_up_guard.hpp; these defaults)
//   metrics: {events: {...}, parts: {...}, furrow: {...}}   # optional: seed events and furrow
//                                           # profile settings (metrics/metrics_settings.hpp)
//
// Paths: "package://virtual_planter/<p>" is <package_root>/<p>, absolute paths stay, other
// paths are relative to base_dir (the case file's folder; the package root for parameters).
// Every key is checked (presence, unit, range); unknown keys, a contact body without a DEM
// body entry (or the reverse) and a body listed twice are config::ConfigError naming the file
// and key.
//
// Time steps: one MBD step of h = mbd.simulation.time_step is a whole number N of DEM steps by
// construction. The DEM step used is
//   dt = h / N,   N = ceil(h / dt_requested)   (ratio less 1e-9 relative, so that
//                                                5e-4 / 5e-5 stays 10 and is not 11)
// i.e. the largest whole fraction of h that does not exceed the requested dem.time_step (a
// request above h gives dt = h). The reference study's 3e-4 s / 9e-6 s = 33.3 becomes N = 34,
// dt = 8.8235e-6 s: without it the DEM windows alternate 33/33/34 steps and the walls' poses
// jump by micrometres at each MBD step, comparable with soil-steel overlaps. Programs print
// time_step_line() at start.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "virtual_planter/config/config_node.hpp"
#include "virtual_planter/dem/material_config.hpp"
#include "virtual_planter/dem/soil_bed.hpp"
#include "virtual_planter/mbd/multibody_settings.hpp"
#include "virtual_planter/metrics/metrics_settings.hpp"

namespace vp::coupling {

struct InitialJoint {
  std::string joint;
  double position = 0.0;                                  // rad or m
  double velocity = 0.0;                                  // rad/s or m/s
  mbd::JointUnits units = mbd::JointUnits::kUnspecified;  // the family their units name
};

// The seed meter of mbd/seed_meter.hpp driven by the ground speed (the drive joint's velocity);
// each release leaves from release_point on release_link with that point's velocity.
struct MeterCase {
  int cells = 1;
  double spacing = 0.0;             // m
  std::string shape;                // a seed shape, or "mix": every shape of dem.seeds in turn
  std::vector<std::string> shapes;  // what it releases, in turn (seed k: shapes[k % size])
  std::string release_link;
  Eigen::Vector3d release_point = Eigen::Vector3d::Zero();  // m, link frame
  std::string joint;                                        // "" : no joint turned
  std::int64_t max_seeds = -1;  // releases after the first max_seeds are dropped; -1: no limit
};

struct MbdCase {
  mbd::MultibodySettings settings;
  std::vector<std::string> contact_bodies;
  std::vector<InitialJoint> initial_joints;
  std::optional<MeterCase> seed_meter;
};

// dem.stream (dem_side.hpp): the bed's spheres enter the DEM `ahead` m before the contact
// bodies' front, in slabs of `slab` m along x; what lies more than the sleep wake_distance +
// `behind` m behind their rear is put to sleep, and a slab further behind leaves the DEM.
struct StreamSettings {
  bool enabled = false;
  double ahead = 0.3;    // m
  double behind = 0.05;  // m
  double slab = 0.05;    // m
};

struct DemBody {
  std::string link;
  std::string material;
};

struct DemCase {
  std::string materials_file;
  double time_step = 0.0;            // s, the step used: h_mbd / steps_per_mbd_step
  double requested_time_step = 0.0;  // s, dem.time_step as given
  int steps_per_mbd_step = 1;        // N, DEM steps in one MBD step
  int threads = 1;
  double skin = 1e-3;          // m
  double domain_margin = 0.0;  // m
  std::string cache_dir;
  dem::BedParameters bed;  // material index unresolved (see bed_material)
  std::string bed_material;
  double wall_height = 0.0;  // m, top of the bin walls above z = 0
  std::vector<DemBody> bodies;
  std::string seeds_file;             // empty: no seeds
  std::string seed_material;          // empty: the seeds file's material
  double seed_state_rate = 0.0;       // Hz of sim time
  double cloud_rate = 0.0;            // Hz of sim time
  int cloud_stride = 1;               // every n-th soil sphere in the cloud
  double surface_rate = 0.0;          // Hz of sim time, soil height maps (0: none)
  double surface_cell = 0.0;          // m, their cells
  std::vector<dem::NamedPair> pairs;  // dem.pairs: replace these pairs of the materials file
  dem::SleepSettings sleep;           // enabled when dem.sleep is given
  StreamSettings stream;              // enabled when dem.stream is given
  dem::GuardSettings guard;           // dem.guard, else the defaults
};

struct CoupledCase {
  std::string urdf_file;
  double duration = 0.0;             // s
  double checkpoint_interval = 0.0;  // s of sim time; 0: no checkpoints
  MbdCase mbd;
  DemCase dem;
  metrics::MetricsSettings metrics;  // defaults when the case has no `metrics` section
};

// The whole case from a parsed file or parameter tree (check_all_used included).
CoupledCase load_case(const config::ConfigNode& root, const std::string& package_root,
                      const std::string& base_dir);
// Reads `path`; relative paths inside are relative to its folder.
CoupledCase load_case_file(const std::string& path, const std::string& package_root);

// Number of MBD steps of the run: round(duration / h_mbd), at least 1.
std::int64_t step_count(const CoupledCase& c);

// The start-up line of the programs that run a case, e.g.
//   "DEM time step 8.8235e-06 s = MBD step 0.0003 s / 34 (requested 9e-06 s)"
std::string time_step_line(const CoupledCase& c);

}  // namespace vp::coupling
