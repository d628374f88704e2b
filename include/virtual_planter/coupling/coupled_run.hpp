// Running a coupled case in one process (no ROS), recording it, and reporting progress: the
// same libraries and the same order of operations as the two ROS nodes, so both paths give
// bitwise the same body trajectories and wrenches (same thread count).
#pragma once

#include <cstdint>
#include <fstream>
#include <functional>
#include <string>

#include "virtual_planter/coupling/coupled_case.hpp"
#include "virtual_planter/coupling/dem_side.hpp"
#include "virtual_planter/coupling/mbd_side.hpp"

namespace vp::coupling {

using StepCallback = std::function<void(const StepStates&, const StepWrenches&)>;

// For every step k: states of step k -> DEM advance -> MBD apply; then on_step(states, wrenches).
void run_in_process(MbdSide& mbd, DemSide& dem, const StepCallback& on_step = {});

// Where a run stands, from wall_seconds and particle_steps since it started at sim time
// start_time (a resumed run: its checkpoint's time):
//   real-time factor = (sim_time - start_time) / wall_seconds, rate = particle_steps /
//   wall_seconds, ETA = (end_time - sim_time) / real-time factor (s of wall time).
struct RunProgress {
  double sim_time = 0.0;              // s
  double end_time = 0.0;              // s
  double fraction = 0.0;              // sim_time / end_time
  double real_time_factor = 0.0;      // s of sim time per s of wall time
  double particle_steps_per_s = 0.0;  // per s of wall time
  double eta = 0.0;                   // s of wall time left
};
RunProgress run_progress(double sim_time, double end_time, double wall_seconds,
                         std::int64_t particle_steps, double start_time = 0.0);

// "t = 0.120 / 0.400 s (30.0 %), real-time factor 0.052, 1.23e+07 particle-steps/s, ETA 5 s"
std::string progress_line(const RunProgress& p);
std::string progress_line(double sim_time, double end_time, double wall_seconds,
                          std::int64_t particle_steps);

// The run as CSV, one row per step and contact body:
//   step,time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz
// (state at t_k, SI units, world frame; 17 significant digits, so a value reads back exactly).
class CouplingRecord {
 public:
  // resume_at: -1 a new file; else the bytes of the existing file to keep (a resumed run,
  // run_checkpoint.hpp), the rest cut off. CouplingError if it cannot be written.
  explicit CouplingRecord(const std::string& path, std::int64_t resume_at = -1);
  std::int64_t bytes() const;  // the file's size now (everything written is flushed)
  void write(const StepStates& s, const StepWrenches& w);

 private:
  std::string path_;
  std::ofstream out_;
};

// The multibody's joints as CSV, one row per step, after the step (time t_k + h):
//   step,time,<joint>.q,<joint>.qd,<joint>.effort,...,<loop>.gap,<loop>.misalignment,...
// for every movable joint (rad or m, rad/s or m/s, N*m or N: multibody.hpp) and every loop
// joint (gap m, misalignment rad), in the multibody's order; 17 significant digits.
class JointRecord {
 public:
  // resume_at: -1 a new file; else the bytes of the existing file to keep (a resumed run,
  // run_checkpoint.hpp), the rest cut off. CouplingError if it cannot be written.
  explicit JointRecord(const std::string& path, std::int64_t resume_at = -1);
  std::int64_t bytes() const;  // the file's size now (everything written is flushed)
  void write(std::int64_t step, const mbd::Multibody& mb);

 private:
  std::string path_;
  std::ofstream out_;
  bool header_ = false;
};

// Every seed's trajectory as CSV, one row per seed and write:
//   time,seed,shape,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz
// (centre of mass, orientation body -> world, velocities; SI units, world frame, 17 digits).
// Programs write it at dem.output.seed_state_rate of sim time (due_at).
class SeedRecord {
 public:
  // resume_at: -1 a new file; else the bytes of the existing file to keep (a resumed run,
  // run_checkpoint.hpp), the rest cut off. CouplingError if it cannot be written.
  explicit SeedRecord(const std::string& path, std::int64_t resume_at = -1);
  std::int64_t bytes() const;  // the file's size now (everything written is flushed)
  void write(double time, const std::vector<SeedSnapshot>& seeds);

 private:
  std::string path_;
  std::ofstream out_;
};

// The end-of-run summary (summary.json): sizes, cost and outcome of a coupled run.
struct RunSummary {
  std::int64_t spheres = 0;      // DEM spheres at the end (seed clump members included)
  std::int64_t bin_spheres = 0;  // soil spheres of the whole bin (dem_side.hpp, dem.stream)
  std::int64_t mbd_steps = 0;
  std::int64_t dem_steps = 0;
  double sim_time = 0.0;                  // s
  double wall_time = 0.0;                 // s of the coupling loop
  std::int64_t particle_steps = 0;        // sum over DEM steps of the spheres in the DEM
  std::int64_t awake_particle_steps = 0;  // the same of the spheres awake (dem.sleep)
  // A resumed run: the two sums at its checkpoint (the rates count the steps after it only,
  // those wall_time covers).
  std::int64_t resumed_particle_steps = 0, resumed_awake_particle_steps = 0;
  std::int64_t bed_lost_particles = 0;
  std::int64_t lost_particles = 0;
  std::int64_t retired_particles = 0;  // left the DEM asleep (dem.stream)
  std::int64_t seeds_released = 0;
  std::int64_t seeds_landed = 0;  // at rest (speed < 0.05 m/s) below the original surface z = 0
  std::vector<DemSide::Activity> activity;  // spheres in the DEM and awake over time
  dem::GuardReport guard;                   // the largest blow-up guard figures of the run
};
// The summary of `dem`'s run so far: wall_time s of the coupling loop (of a resumed run: since
// its checkpoint, whose particle-step sums `resumed_from` holds).
RunSummary run_summary(const DemSide& dem, double wall_time, const RunSummary& resumed_from = {});
// Seeds of `seeds` that have landed (as counted in RunSummary::seeds_landed).
std::int64_t landed_seeds(const std::vector<SeedSnapshot>& seeds);
// Writes `s` as one JSON object (keys as the members, activity as [time, spheres, awake, wall]
// rows, guard as {max_speed, rms_speed, max_overlap}, plus particle_steps_per_s and
// awake_particle_steps_per_s) to `path`.
void write_summary(const std::string& path, const RunSummary& s);

// The soil height map of `dem` now (cells of `cell` m; dem.output.surface_rate) to
// <dir>/surface/surface_<t>s.csv, t its sim time with 4 decimals; the folder is made.
// CouplingError if it cannot be, dem::DemError if the file cannot be written.
void write_surface(const std::string& dir, const DemSide& dem, double cell);

// Whether an output at `rate` Hz of sim time falls in (t0, t1]: floor(t1 rate) > floor(t0 rate).
bool due_at(double t0, double t1, double rate);

// Writes <dir>/inputs/: case.yaml (case_text), robot_description.urdf (urdf_text), copies of
// the materials and seeds files the case names, and versions.txt (virtual_planter's version and
// the source commit its build was configured from, the compiler, Eigen and Bullet, and the
// bed's random seed), so the run can be reproduced.
void save_inputs(const std::string& dir, const std::string& case_text, const std::string& urdf_text,
                 const CoupledCase& c);

}  // namespace vp::coupling
