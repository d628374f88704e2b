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

// Where a run stands, from wall_seconds and particle_steps since its start:
//   real-time factor = sim_time / wall_seconds, rate = particle_steps / wall_seconds,
//   ETA = (end_time - sim_time) / real-time factor (s of wall time).
struct RunProgress {
  double sim_time = 0.0;              // s
  double end_time = 0.0;              // s
  double fraction = 0.0;              // sim_time / end_time
  double real_time_factor = 0.0;      // s of sim time per s of wall time
  double particle_steps_per_s = 0.0;  // per s of wall time
  double eta = 0.0;                   // s of wall time left
};
RunProgress run_progress(double sim_time, double end_time, double wall_seconds,
                         std::int64_t particle_steps);

// "t = 0.120 / 0.400 s (30.0 %), real-time factor 0.052, 1.23e+07 particle-steps/s, ETA 5 s"
std::string progress_line(const RunProgress& p);
std::string progress_line(double sim_time, double end_time, double wall_seconds,
                          std::int64_t particle_steps);

// The run as CSV, one row per step and contact body:
//   step,time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz
// (state at t_k, SI units, world frame; 17 significant digits, so a value reads back exactly).
class CouplingRecord {
 public:
  explicit CouplingRecord(const std::string& path);  // CouplingError if it cannot be written
  void write(const StepStates& s, const StepWrenches& w);

 private:
  std::string path_;
  std::ofstream out_;
};

// Writes <dir>/inputs/: case.yaml (case_text), robot_description.urdf (urdf_text) and copies
// of the materials and seeds files the case names, so the run can be reproduced.
void save_inputs(const std::string& dir, const std::string& case_text, const std::string& urdf_text,
                 const CoupledCase& c);

}  // namespace vp::coupling
