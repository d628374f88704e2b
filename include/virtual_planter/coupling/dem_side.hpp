// The DEM side of the lock-step coupling (../shared/design.md): the soil bin (a cached settled
// bed, soil_bed.hpp, in a floor-and-walls bin), one mesh wall per contact body meshed from the
// link's URDF <collision> geometry (urdf_collisions.hpp: STL meshes as the URDF names them,
// boxes, and cylinders as 64-gon prisms), and the seeds.
//
// advance(states of step k): every contact body is set to its pose and twist at t_k and moves
// with that twist inside the interval (mesh_body.hpp); the DEM integrates whole steps of dt up
// to the MBD clock, N_k = round((t_k + h) / dt) - (DEM steps so far). load_case makes dt = h / N
// (coupled_case.hpp, "Time steps"), so N_k = N in every step and the DEM clock meets the MBD
// clock at every step's end; the rounding only absorbs round-off in t_k (and keeps a case built
// in code with another dt within dt/2 of the MBD time, without drift). Seeds released in the
// step are injected at the DEM step nearest their release time. The reply holds the wrench
// averaged over the N_k steps (force, torque about the link origin). The whole message is
// checked before anything of it is applied: CouplingError for a step index other than the
// next, a time that does not follow the previous step, a non-positive duration, a missing,
// repeated or unknown body, a non-finite or non-unit state, and a release outside the step,
// non-finite, of a shape the seeds file lacks, or of a seed number released before.
//
// Cost control (dem.sleep, dem.stream; coupled_case.hpp): with dem.sleep the soil at rest away
// from the moving bodies sleeps (dem/sleep_settings.hpp). With dem.stream the DEM holds only the
// soil near the machine, so that a run's cost grows with the distance travelled, not with the
// bin's length. Before each step's DEM steps, with the contact bodies at their new poses:
// - in: the bed's spheres (at their settled positions, with fresh contacts as the whole bed has
//   at the start of a plain run) enter once the contact bodies' front x plus `ahead` passes
//   them, a slab of `slab` m along x at a time. They enter asleep: the newest slab is a fixed
//   face for the soil behind it (a free face would slump and the next slab would land on the
//   slumped spheres); the slabs behind it wake, settle as a plain bed does at its start, and
//   sleep again before the bodies come within wake_distance. Once the whole bed is in, its
//   last slab wakes too (the bin's far wall holds it);
// - out: what lies more than wake_distance + `behind` m behind the contact bodies' rear is put
//   to sleep (soil the machine has left behind; what still creeps there is frozen, a seed
//   included) and, a further slab behind, leaves the DEM for good (its last state kept for the
//   outputs), once that line has advanced a slab. The slab of sleepers between the two lines
//   is the fixed support of the awake soil ahead of it.
// soil_cloud() and seeds() cover the whole bin: spheres still to enter, in the DEM, and gone.
//
// Blow-up guard (dem.guard, dem/blow_up_guard.hpp): a contact body arriving faster than
// max_body_speed, and after the step's DEM steps a particle faster than max_speed, the DEM's
// mass moving at an RMS speed beyond max_rms_speed or a sphere pressed into a wall beyond
// max_overlap of its radius, stop the run with a CouplingError that names the body or
// particle, where, when and the likely cause; guard() holds the largest figures of the run.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "virtual_planter/coupling/coupled_case.hpp"
#include "virtual_planter/coupling/step_data.hpp"
#include "virtual_planter/dem/binary_io.hpp"
#include "virtual_planter/dem/height_map.hpp"
#include "virtual_planter/dem/simulation.hpp"
#include "virtual_planter/mbd/urdf_collisions.hpp"
#include "virtual_planter/sowing/seed_templates.hpp"

namespace vp::coupling {

// A seed in the bin now (clump centre of mass and principal-axes orientation).
struct SeedSnapshot {
  std::int64_t id = 0;
  std::string shape;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
};

// The link's collision geometry as one mesh in the link frame; CouplingError naming the link
// when it has none or a sphere (not supported: mesh it).
dem::TriangleMesh link_mesh(const std::vector<mbd::CollisionShape>& shapes,
                            const std::string& link);

class DemSide {
 public:
  // shapes: collision_shapes() of the robot description. Throws config::ConfigError,
  // dem::DemError, dem::MeshError or CouplingError naming the file, key or link.
  DemSide(const CoupledCase& c, const std::vector<mbd::CollisionShape>& shapes,
          const dem::Progress& progress = {});

  StepWrenches advance(const StepStates& s);

  // Every seed released, in release order (those gone from the DEM at their last state).
  std::vector<SeedSnapshot> seeds() const;
  // Every stride-th soil sphere of the bin (free spheres of the bed material), m.
  std::vector<Eigen::Vector3f> soil_cloud(int stride) const;
  // The soil surface of the whole bin now (dem/height_map.hpp; cells of `cell` m over the bin's
  // floor).
  dem::HeightMap surface(double cell) const;

  // Soil and seed spheres of the DEM now (the whole bin without dem.stream), awake now.
  struct Activity {
    double time = 0.0;  // s
    std::int64_t spheres = 0;
    std::int64_t awake = 0;
    double wall = 0.0;  // s of wall time in advance() so far (the DEM's share of the run)
  };
  // One sample per 0.05 s of sim time (and at the start).
  const std::vector<Activity>& activity() const { return activity_; }
  // Soil spheres of the bin (in the DEM, still to enter and gone).
  std::int64_t bin_spheres() const { return bin_spheres_; }

  const dem::Simulation& simulation() const { return sim_; }
  // Spheres lost while the bed was made (soil_bed.hpp; stored with a cached bed).
  std::int64_t bed_lost_particles() const { return bed_lost_particles_; }
  // Sum over DEM steps of the spheres in the DEM, and of those awake (at each MBD step's start).
  std::int64_t particle_steps() const { return particle_steps_; }
  std::int64_t awake_particle_steps() const { return awake_particle_steps_; }
  std::int64_t next_step() const { return next_step_; }
  // The largest guard figures over the run so far (violation empty).
  const dem::GuardReport& guard() const { return guard_max_; }

  // The whole state (a coupled run's checkpoint, run_checkpoint.hpp): the DEM with its contact
  // histories, the seeds and the streaming state. restore() on a DemSide made from the same
  // case continues bitwise as the saved one (same thread count); DemError for a file that does
  // not fit the case.
  void save(dem::BinaryWriter& w) const;
  void restore(dem::BinaryReader& r);

 private:
  struct Seed {
    std::int64_t id;
    std::string shape;
    int clump;
  };
  // CouplingError (prefixed `where`) for a release outside the step's time, non-finite, with a
  // non-unit quaternion, an unknown shape, or a seed number released before or twice.
  void check_releases(const StepStates& s, const std::string& where) const;
  void inject(const SeedReleaseData& r);
  // dem.stream's in and out for the bodies' poses of now.
  void stream();
  // f(position, radius) for every soil sphere of the bin: gone, in the DEM, still to enter.
  template <typename F>
  void for_each_soil_sphere(F&& f) const;
  // DEM steps up to the DEM step count `target` (>= the count so far), counting particle-steps.
  void step_to(std::int64_t target);

  dem::MaterialTable materials_;
  dem::Simulation sim_;
  int soil_ = 0;
  std::int64_t bed_lost_particles_ = 0;
  std::vector<std::string> names_;
  std::vector<int> bodies_;
  std::vector<sowing::SeedTemplate> templates_;
  std::vector<int> template_material_;
  std::vector<Seed> seeds_;
  std::int64_t next_step_ = 0;
  double next_time_ = 0.0;  // s, end of the previous step
  std::int64_t dem_steps_ = 0;
  std::int64_t particle_steps_ = 0;
  std::int64_t awake_particle_steps_ = 0;
  StreamSettings stream_;
  double wake_distance_ = 0.0;            // m, of dem.sleep
  std::vector<Eigen::Vector3d> pending_;  // bed spheres still to enter, ascending x
  std::vector<double> pending_radius_;
  std::size_t next_pending_ = 0;
  double in_to_ = -1e300;                               // m, soil below this x has entered
  double woken_to_ = 1e300;                             // m, entered soil below this x has woken
  double out_to_ = -1e300;                              // m, sleeping soil below this x has left
  std::vector<Eigen::Vector3f> gone_soil_;              // last positions of the soil that left
  std::vector<double> gone_soil_radius_;                // m
  std::vector<std::optional<SeedSnapshot>> gone_seed_;  // [clump], last state once gone
  std::vector<Activity> activity_;
  double wall_ = 0.0;  // s in advance()
  std::int64_t bin_spheres_ = 0;
  double bin_length_ = 0.0, bin_width_ = 0.0;  // m
  dem::GuardSettings guard_;
  dem::GuardReport guard_max_;
};

}  // namespace vp::coupling
