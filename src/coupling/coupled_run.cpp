#include "virtual_planter/coupling/coupled_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <Eigen/Core>

#include "virtual_planter/coupling/body_match.hpp"
#include "virtual_planter/coupling/coupling_error.hpp"

namespace fs = std::filesystem;

namespace vp::coupling {

namespace {

// A record's stream: a new file, or (resume_at >= 0) the file cut to its first resume_at bytes
// (what a checkpoint saw) and continued after them.
std::ofstream open_record(const std::string& path, std::int64_t resume_at,
                          const std::string& what) {
  if (resume_at < 0) {
    std::ofstream out(path, std::ios::trunc);
    if (!out) throw CouplingError(path + ": cannot write the " + what);
    return out;
  }
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec || size < std::uintmax_t(resume_at))
    throw CouplingError(path + ": the " + what + " to resume is " +
                        (ec ? "missing"
                            : "shorter than its checkpoint says (" + std::to_string(size) + " < " +
                                  std::to_string(resume_at) + " bytes)"));
  fs::resize_file(path, std::uintmax_t(resume_at), ec);
  std::ofstream out(path, std::ios::app);
  if (ec || !out) throw CouplingError(path + ": cannot continue the " + what);
  return out;
}

std::int64_t record_bytes(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw CouplingError(path + ": cannot read the size of the record: " + ec.message());
  return std::int64_t(size);
}

}  // namespace

void run_in_process(MbdSide& mbd, DemSide& dem, const StepCallback& on_step) {
  while (!mbd.done()) {
    const StepStates s = mbd.states();
    const StepWrenches w = dem.advance(s);
    mbd.apply(w);
    if (on_step) on_step(s, w);
  }
}

RunProgress run_progress(double sim_time, double end_time, double wall_seconds,
                         std::int64_t particle_steps, double start_time) {
  RunProgress p;
  p.sim_time = sim_time;
  p.end_time = end_time;
  p.fraction = end_time > 0 ? sim_time / end_time : 1.0;
  p.real_time_factor = wall_seconds > 0 ? (sim_time - start_time) / wall_seconds : 0.0;
  p.particle_steps_per_s = wall_seconds > 0 ? double(particle_steps) / wall_seconds : 0.0;
  p.eta = p.real_time_factor > 0 ? std::max(0.0, end_time - sim_time) / p.real_time_factor : 0.0;
  return p;
}

std::string progress_line(const RunProgress& p) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "t = %.3f / %.3f s (%.1f %%), real-time factor %.3g, %.3g particle-steps/s, "
                "ETA %.0f s",
                p.sim_time, p.end_time, 100.0 * p.fraction, p.real_time_factor,
                p.particle_steps_per_s, p.eta);
  return buf;
}

std::string progress_line(double sim_time, double end_time, double wall_seconds,
                          std::int64_t particle_steps) {
  return progress_line(run_progress(sim_time, end_time, wall_seconds, particle_steps));
}

SeedRecord::SeedRecord(const std::string& path, std::int64_t resume_at)
    : path_(path), out_(open_record(path, resume_at, "seed record")) {
  if (resume_at < 0) out_ << "time,seed,shape,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz\n";
}

std::int64_t SeedRecord::bytes() const {
  return record_bytes(path_);
}

void SeedRecord::write(double time, const std::vector<SeedSnapshot>& seeds) {
  char buf[64];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.17g", v);
    out_ << buf;
  };
  for (const SeedSnapshot& s : seeds) {
    std::snprintf(buf, sizeof buf, "%.17g", time);
    out_ << buf << "," << s.id << "," << s.shape;
    for (double v : {s.position.x(), s.position.y(), s.position.z(), s.orientation.w(),
                     s.orientation.x(), s.orientation.y(), s.orientation.z(), s.linear_velocity.x(),
                     s.linear_velocity.y(), s.linear_velocity.z(), s.angular_velocity.x(),
                     s.angular_velocity.y(), s.angular_velocity.z()})
      num(v);
    out_ << "\n";
  }
  out_.flush();
  if (!out_) throw CouplingError(path_ + ": write failed");
}

std::int64_t landed_seeds(const std::vector<SeedSnapshot>& seeds) {
  std::int64_t n = 0;
  for (const SeedSnapshot& s : seeds) n += s.position.z() < 0.0 && s.linear_velocity.norm() < 0.05;
  return n;
}

RunSummary run_summary(const DemSide& dem, double wall_time, const RunSummary& resumed_from) {
  const auto seeds = dem.seeds();
  const dem::Simulation& sim = dem.simulation();
  RunSummary s;
  s.spheres = std::int64_t(sim.particles().size());
  s.bin_spheres = dem.bin_spheres();
  s.mbd_steps = dem.next_step();
  s.dem_steps = std::llround(sim.time() / sim.time_step());
  s.sim_time = sim.time();
  s.wall_time = wall_time;
  s.particle_steps = dem.particle_steps();
  s.awake_particle_steps = dem.awake_particle_steps();
  s.resumed_particle_steps = resumed_from.particle_steps;
  s.resumed_awake_particle_steps = resumed_from.awake_particle_steps;
  s.bed_lost_particles = dem.bed_lost_particles();
  s.lost_particles = sim.lost_particles();
  s.retired_particles = sim.retired_particles();
  s.seeds_released = std::int64_t(seeds.size());
  s.seeds_landed = landed_seeds(seeds);
  s.activity = dem.activity();
  s.guard = dem.guard();
  return s;
}

void write_summary(const std::string& path, const RunSummary& s) {
  std::ofstream out(path);
  char buf[64];
  auto g = [&](const char* format, double v) {
    std::snprintf(buf, sizeof buf, format, v);
    return std::string(buf);
  };
  const double wall = s.wall_time > 0 ? s.wall_time : 0.0;
  out << "{\"spheres\": " << s.spheres << ", \"bin_spheres\": " << s.bin_spheres
      << ", \"mbd_steps\": " << s.mbd_steps << ", \"dem_steps\": " << s.dem_steps
      << ", \"sim_time\": " << g("%.9g", s.sim_time) << ", \"wall_time\": " << g("%.6g", wall)
      << ", \"particle_steps\": " << s.particle_steps << ", \"particle_steps_per_s\": "
      << g("%.6g", wall > 0 ? (s.particle_steps - s.resumed_particle_steps) / wall : 0.0)
      << ", \"awake_particle_steps\": " << s.awake_particle_steps
      << ", \"awake_particle_steps_per_s\": "
      << g("%.6g",
           wall > 0 ? (s.awake_particle_steps - s.resumed_awake_particle_steps) / wall : 0.0)
      << ", \"bed_lost_particles\": " << s.bed_lost_particles
      << ", \"lost_particles\": " << s.lost_particles
      << ", \"retired_particles\": " << s.retired_particles
      << ", \"seeds_released\": " << s.seeds_released << ", \"seeds_landed\": " << s.seeds_landed
      << ", \"activity\": [";
  for (std::size_t k = 0; k < s.activity.size(); ++k)
    out << (k ? ", " : "") << "[" << g("%.6g", s.activity[k].time) << ", " << s.activity[k].spheres
        << ", " << s.activity[k].awake << ", " << g("%.6g", s.activity[k].wall) << "]";
  out << "], \"guard\": {\"max_speed\": " << g("%.6g", s.guard.max_speed)
      << ", \"rms_speed\": " << g("%.6g", s.guard.rms_speed)
      << ", \"max_overlap\": " << g("%.6g", s.guard.max_overlap) << "}}\n";
  if (!out) throw CouplingError(path + ": cannot write the run summary");
}

void write_surface(const std::string& dir, const DemSide& dem, double cell) {
  const fs::path folder = fs::path(dir) / "surface";
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw CouplingError(folder.string() + ": cannot make the folder (" + ec.message() + ")");
  char name[64];
  std::snprintf(name, sizeof name, "surface_%.4fs.csv", dem.simulation().time());
  vp::dem::write_height_map((folder / name).string(), dem.surface(cell));
}

bool due_at(double t0, double t1, double rate) {
  return std::floor(t1 * rate) > std::floor(t0 * rate);
}

CouplingRecord::CouplingRecord(const std::string& path, std::int64_t resume_at)
    : path_(path), out_(open_record(path, resume_at, "coupling record")) {
  if (resume_at < 0)
    out_ << "step,time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz\n";
}

std::int64_t CouplingRecord::bytes() const {
  return record_bytes(path_);
}

void CouplingRecord::write(const StepStates& s, const StepWrenches& w) {
  char buf[64];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.17g", v);
    out_ << buf;
  };
  auto vec = [&](const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) num(v[i]);
  };
  std::vector<std::string> expected, received;
  for (const auto& d : s.bodies) expected.push_back(d.name);
  for (const auto& d : w.bodies) received.push_back(d.name);
  const std::vector<std::size_t> at =
      match_bodies(expected, received, "record of step " + std::to_string(s.step) + ": ");
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    const BodyStateData& d = s.bodies[b];
    out_ << s.step;
    num(s.time);
    out_ << "," << d.name;
    vec(d.position);
    for (double q : {d.orientation.w(), d.orientation.x(), d.orientation.y(), d.orientation.z()})
      num(q);
    vec(d.linear_velocity);
    vec(d.angular_velocity);
    vec(w.bodies[at[b]].force);
    vec(w.bodies[at[b]].torque);
    out_ << "\n";
  }
  out_.flush();  // a reader that saw the step (a test, a user) finds it in the file
  if (!out_) throw CouplingError(path_ + ": writing the coupling record failed");
}

JointRecord::JointRecord(const std::string& path, std::int64_t resume_at)
    : path_(path), out_(open_record(path, resume_at, "joint record")), header_(resume_at > 0) {}

std::int64_t JointRecord::bytes() const {
  return record_bytes(path_);
}

void JointRecord::write(std::int64_t step, const mbd::Multibody& mb) {
  const std::vector<mbd::JointState> joints = mb.joint_states();
  const std::vector<mbd::LoopState> loops = mb.loop_states();
  if (!header_) {
    out_ << "step,time";
    for (const auto& j : joints)
      out_ << "," << j.name << ".q," << j.name << ".qd," << j.name << ".effort";
    for (const auto& l : loops) out_ << "," << l.joint << ".gap," << l.joint << ".misalignment";
    out_ << "\n";
    header_ = true;
  }
  char buf[32];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.17g", v);
    out_ << buf;
  };
  out_ << step;
  num(mb.time());
  for (const auto& j : joints)
    for (double v : {j.position, j.velocity, j.effort}) num(v);
  for (const auto& l : loops)
    for (double v : {l.gap, l.misalignment}) num(v);
  out_ << "\n";
  out_.flush();
  if (!out_) throw CouplingError(path_ + ": writing the joint record failed");
}

void save_inputs(const std::string& dir, const std::string& case_text, const std::string& urdf_text,
                 const CoupledCase& c) {
  const fs::path in = fs::path(dir) / "inputs";
  fs::create_directories(in);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream f(in / name);
    f << text;
    if (!f) throw CouplingError((in / name).string() + ": cannot write");
  };
  write("case.yaml", case_text);
  write("robot_description.urdf", urdf_text);
  std::ostringstream v;
  v << "virtual_planter " << VP_VERSION << ", source commit " << VP_GIT_COMMIT
    << " (when the build was configured)\ncompiler " << __VERSION__ << "\nEigen "
    << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION
    << "\nBullet " << mbd::bullet_version() << "\nbed random seed (dem.bed.seed) " << c.dem.bed.seed
    << "\n";
  write("versions.txt", v.str());
  for (const std::string& file : {c.dem.materials_file, c.dem.seeds_file})
    if (!file.empty())
      fs::copy_file(file, in / fs::path(file).filename(), fs::copy_options::overwrite_existing);
}

}  // namespace vp::coupling
