#include "virtual_planter/coupling/dem_side.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "virtual_planter/coupling/body_match.hpp"
#include "virtual_planter/coupling/coupled_run.hpp"
#include "virtual_planter/coupling/coupling_error.hpp"
#include "virtual_planter/dem/material_config.hpp"
#include "virtual_planter/dem/particle_factory.hpp"
#include "virtual_planter/dem/rayleigh_time_step.hpp"
#include "virtual_planter/dem/soil_bed.hpp"
#include "virtual_planter/sowing/part_meshes.hpp"

namespace vp::coupling {

namespace {

constexpr int kCylinderSegments = 64;
constexpr double kActivityRate = 20.0;  // Hz of sim time, DemSide::activity()

dem::TriangleMesh shape_mesh(const mbd::CollisionShape& s) {
  dem::TriangleMesh m;
  switch (s.kind) {
    case mbd::ShapeKind::kMesh:
      m = dem::read_stl(s.mesh_file);
      for (auto& v : m.vertices) v = v.cwiseProduct(s.scale);
      break;
    case mbd::ShapeKind::kBox:
      m = sowing::box_mesh(-0.5 * s.size, 0.5 * s.size);
      break;
    case mbd::ShapeKind::kCylinder: {
      // disc_mesh's axis is y; a URDF cylinder's is z: turn y onto z (+90 deg about x).
      m = sowing::disc_mesh(2.0 * s.radius, s.length, kCylinderSegments);
      const Eigen::Matrix3d r = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).matrix();
      for (auto& v : m.vertices) v = r * v;
      break;
    }
    case mbd::ShapeKind::kSphere:
      throw CouplingError("link '" + s.link +
                          "': sphere collision geometry is not supported "
                          "by the DEM walls; give a mesh, box or cylinder");
  }
  for (auto& v : m.vertices) v = s.origin * v;
  return m;
}

dem::SimulationSettings settings_of(const DemCase& d) {
  dem::SimulationSettings s;
  const double m = d.domain_margin;
  s.domain_min = Eigen::Vector3d(-m, -0.5 * d.bed.width - m, -d.bed.depth - m);
  s.domain_max =
      Eigen::Vector3d(d.bed.length + m, 0.5 * d.bed.width + m, std::max(0.0, d.wall_height) + m);
  s.time_step = d.time_step;
  s.skin = d.skin;
  s.threads = d.threads;
  s.sleep = d.sleep;
  return s;
}

int material_index(const dem::MaterialTable& t, const std::string& name, const std::string& file,
                   const std::string& key) {
  try {
    return t.index(name);
  } catch (const std::invalid_argument& e) {
    throw CouplingError(key + ": material '" + name + "' is not in " + file + " (" + e.what() +
                        ")");
  }
}

// The materials file with the case's own pairs (dem.pairs).
dem::MaterialTable materials_of(const DemCase& d) {
  dem::MaterialTable t = dem::load_materials_file(d.materials_file);
  try {
    dem::replace_pairs(t, d.pairs);
  } catch (const std::invalid_argument& e) {
    throw CouplingError("dem.pairs: " + std::string(e.what()) + " (materials of " +
                        d.materials_file + ")");
  }
  return t;
}

bool finite_unit(const Eigen::Quaterniond& q) {
  return q.coeffs().allFinite() && std::abs(q.norm() - 1.0) < 1e-6;
}

}  // namespace

dem::TriangleMesh link_mesh(const std::vector<mbd::CollisionShape>& shapes,
                            const std::string& link) {
  dem::TriangleMesh out;
  bool any = false;
  for (const auto& s : shapes) {
    if (s.link != link) continue;
    out = any ? sowing::merge_meshes(out, shape_mesh(s)) : shape_mesh(s);
    any = true;
  }
  if (!any)
    throw CouplingError("link '" + link +
                        "' has no <collision> geometry in the robot "
                        "description; the DEM needs it to mesh the contact body");
  return out;
}

DemSide::DemSide(const CoupledCase& c, const std::vector<mbd::CollisionShape>& shapes,
                 const dem::Progress& progress)
    : materials_(materials_of(c.dem)), sim_(materials_, settings_of(c.dem)) {
  const dem::MaterialTable& materials = materials_;
  const std::string& file = c.dem.materials_file;
  soil_ = material_index(materials, c.dem.bed_material, file, "dem.bed.material");
  if (!c.dem.seeds_file.empty()) {
    templates_ = sowing::load_seed_templates_file(c.dem.seeds_file);
    std::vector<double> radius;
    std::vector<std::int32_t> material;
    for (const auto& t : templates_) {
      template_material_.push_back(
          c.dem.seed_material.empty()
              ? material_index(materials, t.material, file, c.dem.seeds_file)
              : material_index(materials, c.dem.seed_material, file, "dem.seed_material"));
      for (double r : t.clump.radii) {
        radius.push_back(r);
        material.push_back(template_material_.back());
      }
    }
    // Every sphere of every shape the meter may release limits the step: checked here, before
    // the bed is made, not at the first release minutes into the run.
    const dem::SimulationSettings& s = sim_.settings();
    const dem::RayleighLimit limit = dem::rayleigh_limit(radius, material, materials);
    if (!s.allow_large_time_step && s.time_step > s.max_rayleigh_fraction * limit.time_step)
      throw CouplingError("dem.time_step: seeds of " + c.dem.seeds_file + ": " +
                          dem::rayleigh_limit_exceeded(
                              s.time_step, s.max_rayleigh_fraction, limit.time_step,
                              materials.material(material[limit.index]).name, radius[limit.index]));
  }
  dem::BedParameters bed = c.dem.bed;
  bed.material = soil_;
  const dem::SoilBed soil = dem::cached_bed(c.dem.cache_dir, materials, bed, progress);
  bed_lost_particles_ = soil.lost_particles;
  bin_spheres_ = std::int64_t(soil.position.size());
  bin_length_ = bed.length;
  bin_width_ = bed.width;
  stream_ = c.dem.stream;
  guard_ = c.dem.guard;
  wake_distance_ = c.dem.sleep.wake_distance;
  if (stream_.enabled) {  // the spheres enter at each step (stream())
    std::vector<std::size_t> order(soil.position.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return std::make_pair(soil.position[a].x(), a) < std::make_pair(soil.position[b].x(), b);
    });
    for (std::size_t i : order) {
      pending_.push_back(soil.position[i]);
      pending_radius_.push_back(soil.radius[i]);
    }
  } else {
    dem::add_bed(sim_, soil, soil_);
  }
  dem::add_bin_walls(sim_, {0.0, -0.5 * bed.width, -bed.depth},
                     {bed.length, 0.5 * bed.width, c.dem.wall_height}, soil_);
  for (const DemBody& b : c.dem.bodies) {
    const int mat = material_index(materials, b.material, file, "dem.bodies (" + b.link + ")");
    names_.push_back(b.link);
    bodies_.push_back(sim_.add_mesh_body(b.link, link_mesh(shapes, b.link), mat));
  }
}

void DemSide::check_releases(const StepStates& s, const std::string& where) const {
  const double slack = 1e-9 * std::max(1.0, std::abs(s.time + s.duration));
  std::int64_t after = seeds_.empty() ? -1 : seeds_.back().id;
  std::vector<std::int64_t> ids;
  for (const SeedReleaseData& r : s.releases) {
    const std::string seed = where + "seed release " + std::to_string(r.seed) + ": ";
    if (!(std::isfinite(r.time) && r.time >= s.time - slack &&
          r.time <= s.time + s.duration + slack))
      throw CouplingError(seed + "time " + std::to_string(r.time) + " s is outside the step [" +
                          std::to_string(s.time) + ", " + std::to_string(s.time + s.duration) +
                          "] s");
    if (!r.position.allFinite() || !r.linear_velocity.allFinite() ||
        !r.angular_velocity.allFinite() || !finite_unit(r.orientation))
      throw CouplingError(seed + "a non-finite state or a non-unit quaternion");
    if (std::none_of(templates_.begin(), templates_.end(),
                     [&](const sowing::SeedTemplate& t) { return t.shape == r.shape; }))
      throw CouplingError(seed + "shape '" + r.shape + "' is not in the seeds file (dem.seeds)" +
                          (templates_.empty() ? "; the case has no dem.seeds" : ""));
    ids.push_back(r.seed);
  }
  std::sort(ids.begin(), ids.end());
  for (std::int64_t id : ids) {
    if (id <= after)
      throw CouplingError(where + "seed release " + std::to_string(id) +
                          ": released before (seed numbers run up, each once)");
    after = id;
  }
}

void DemSide::inject(const SeedReleaseData& r) {
  std::size_t t = 0;
  while (templates_[t].shape != r.shape) ++t;  // check_releases: the shape is there
  const int mat = template_material_[t];
  const int clump =
      dem::inject_clump(sim_, templates_[t].clump, materials_.material(mat).density, mat,
                        r.position, r.orientation, r.linear_velocity, r.angular_velocity);
  seeds_.push_back({r.seed, r.shape, clump});
  gone_seed_.resize(std::size_t(clump) + 1);
}

void DemSide::stream() {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::AlignedBox3d bodies;  // the contact bodies now
  for (int b : bodies_)
    for (const Eigen::Vector3d& v : sim_.bodies()[b].world_vertices) bodies.extend(v);
  const double front = bodies.max().x() + stream_.ahead;
  if (front > in_to_ && next_pending_ < pending_.size()) {
    in_to_ = std::max(in_to_, pending_[next_pending_].x());
    in_to_ += stream_.slab * std::ceil((front - in_to_) / stream_.slab);
    const double from = pending_[next_pending_].x();
    for (; next_pending_ < pending_.size() && pending_[next_pending_].x() < in_to_; ++next_pending_)
      sim_.add_sphere(pending_[next_pending_], pending_radius_[next_pending_], soil_);
    // The newest slab is frozen, a fixed face for the soil behind it; the slabs behind it wake
    // and settle (their contacts are new). Once the whole bed is in, the bin's far wall holds
    // it: nothing stays frozen.
    const bool all_in = next_pending_ == pending_.size();
    const double face = all_in ? inf : in_to_ - stream_.slab;
    sim_.set_frozen_box(all_in ? Eigen::AlignedBox3d()
                               : Eigen::AlignedBox3d(Eigen::Vector3d(face, -inf, -inf),
                                                     Eigen::Vector3d(inf, inf, inf)));
    sim_.set_sleeping(Eigen::AlignedBox3d(Eigen::Vector3d(std::min(from, woken_to_), -inf, -inf),
                                          Eigen::Vector3d(face, inf, inf)),
                      false);
    woken_to_ = face;
  }
  const double out = bodies.min().x() - wake_distance_ - stream_.behind;
  if (out < out_to_ + stream_.slab) return;
  out_to_ = out;
  sim_.set_sleeping(
      Eigen::AlignedBox3d(Eigen::Vector3d(-inf, -inf, -inf), Eigen::Vector3d(out, inf, inf)), true);
  const dem::ClumpStore& cs = sim_.clumps();
  const dem::RetiredParticles gone = sim_.retire_sleeping(out - stream_.slab);
  for (std::size_t k = 0; k < gone.id.size(); ++k)
    if (gone.material[k] == soil_) {
      gone_soil_.push_back(gone.position[k].cast<float>());
      gone_soil_radius_.push_back(gone.radius[k]);
    }
  for (int c : gone.clumps)
    for (const Seed& seed : seeds_)
      if (seed.clump == c)
        gone_seed_[c] = SeedSnapshot{seed.id,
                                     seed.shape,
                                     cs.position[c],
                                     cs.orientation[c],
                                     Eigen::Vector3d::Zero(),
                                     Eigen::Vector3d::Zero()};
}

void DemSide::step_to(std::int64_t target) {
  const std::int64_t steps = target - dem_steps_;
  particle_steps_ += std::int64_t(sim_.particles().size()) * steps;
  awake_particle_steps_ += sim_.awake_count() * steps;
  sim_.step(steps);
  dem_steps_ = target;
}

StepWrenches DemSide::advance(const StepStates& s) {
  const auto start = std::chrono::steady_clock::now();
  const std::string where = "body states of step " + std::to_string(s.step) + ": ";
  if (s.step != next_step_)
    throw CouplingError(where + "expected step " + std::to_string(next_step_) +
                        " (a message for another step is an error, not something to skip)");
  if (!(std::isfinite(s.duration) && s.duration > 0.0))
    throw CouplingError(where + "duration " + std::to_string(s.duration) +
                        " s must be positive and finite");
  if (!(std::isfinite(s.time) &&
        std::abs(s.time - next_time_) <= 1e-9 * std::max(1.0, std::abs(next_time_))))
    throw CouplingError(where + "time " + std::to_string(s.time) + " s does not follow the " +
                        "previous step (expected " + std::to_string(next_time_) + " s)");
  std::vector<std::string> received;
  for (const auto& b : s.bodies) received.push_back(b.name);
  const std::vector<std::size_t> at = match_bodies(names_, received, where);
  check_releases(s, where);
  for (std::size_t b = 0; b < names_.size(); ++b) {
    const BodyStateData& d = s.bodies[at[b]];
    if (!d.position.allFinite() || !d.linear_velocity.allFinite() ||
        !d.angular_velocity.allFinite() || !finite_unit(d.orientation))
      throw CouplingError(where + "body '" + d.name +
                          "' has a non-finite state or a non-unit quaternion");
    if (d.linear_velocity.norm() > guard_.max_body_speed)
      throw CouplingError(
          where + "body '" + d.name + "' moves at " + std::to_string(d.linear_velocity.norm()) +
          " m/s, beyond dem.guard.max_body_speed " + std::to_string(guard_.max_body_speed) +
          " m/s (t = " + std::to_string(s.time) +
          " s). Likely cause: the multibody is unstable (springs or stops too "
          "stiff for its time step) or its drive is set far too fast; the run "
          "stops here, its last checkpoint (if any) is the last good state");
  }
  for (std::size_t b = 0; b < names_.size(); ++b) {
    const BodyStateData& d = s.bodies[at[b]];
    sim_.set_body_state(bodies_[b], d.position, d.orientation.normalized(), d.linear_velocity,
                        d.angular_velocity);
  }
  // Release order: by time, then as listed. Indices are sorted, not the releases: the
  // temporary buffer of std::stable_sort is not aligned for Eigen's quaternions (GCC 12).
  std::vector<std::size_t> order(s.releases.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::make_pair(s.releases[a].time, a) < std::make_pair(s.releases[b].time, b);
  });
  if (stream_.enabled) stream();
  const double dt = sim_.time_step();
  const std::int64_t end = std::llround((s.time + s.duration) / dt);
  sim_.begin_wrench_window();
  for (std::size_t i : order) {
    const SeedReleaseData& r = s.releases[i];
    const std::int64_t at_step =
        std::clamp<std::int64_t>(std::llround(r.time / dt), dem_steps_, std::max(end, dem_steps_));
    step_to(at_step);
    inject(r);
  }
  if (end > dem_steps_) step_to(end);
  const dem::GuardReport g = sim_.check_guard(guard_);
  if (!g.violation.empty())
    throw CouplingError(
        "dem.guard: " + g.violation +
        ". The run stops here; its last checkpoint (if any) is the last good state");
  guard_max_.max_speed = std::max(guard_max_.max_speed, g.max_speed);
  guard_max_.rms_speed = std::max(guard_max_.rms_speed, g.rms_speed);
  guard_max_.max_overlap = std::max(guard_max_.max_overlap, g.max_overlap);
  wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (s.step == 0 || due_at(s.time, s.time + s.duration, kActivityRate))
    activity_.push_back(
        {s.time + s.duration, std::int64_t(sim_.particles().size()), sim_.awake_count(), wall_});
  StepWrenches w;
  w.step = s.step;
  w.end_time = s.time + s.duration;
  for (std::size_t b = 0; b < names_.size(); ++b) {
    const dem::BodyWrench bw = sim_.body_wrench(bodies_[b]);
    w.bodies.push_back({names_[b], bw.force, bw.torque});
  }
  ++next_step_;
  next_time_ = w.end_time;
  return w;
}

std::vector<SeedSnapshot> DemSide::seeds() const {
  std::vector<SeedSnapshot> out;
  const dem::ClumpStore& cs = sim_.clumps();
  for (const Seed& seed : seeds_) {
    const auto c = std::size_t(seed.clump);
    if (gone_seed_[c])
      out.push_back(*gone_seed_[c]);
    else if (cs.alive[c])
      out.push_back({seed.id, seed.shape, cs.position[c], cs.orientation[c], cs.velocity[c],
                     cs.omega(c, cs.orientation[c])});
  }
  return out;
}

template <typename F>
void DemSide::for_each_soil_sphere(F&& f) const {
  for (std::size_t i = 0; i < gone_soil_.size(); ++i)
    f(Eigen::Vector3d(gone_soil_[i].cast<double>()), gone_soil_radius_[i]);
  const dem::ParticleStore& p = sim_.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.clump[i] < 0 && p.material[i] == soil_) f(p.position[i], p.radius[i]);
  for (std::size_t i = next_pending_; i < pending_.size(); ++i) f(pending_[i], pending_radius_[i]);
}

dem::HeightMap DemSide::surface(double cell) const {
  std::vector<Eigen::Vector3d> x;
  std::vector<double> r;
  for_each_soil_sphere([&](const Eigen::Vector3d& c, double radius) {
    x.push_back(c);
    r.push_back(radius);
  });
  return dem::height_map(x, r, 0.0, bin_length_, -0.5 * bin_width_, 0.5 * bin_width_, cell);
}

std::vector<Eigen::Vector3f> DemSide::soil_cloud(int stride) const {
  std::vector<Eigen::Vector3f> out;
  const std::size_t every = std::size_t(std::max(1, stride));
  std::size_t k = 0;
  for_each_soil_sphere([&](const Eigen::Vector3d& x, double) {
    if (k++ % every == 0) out.push_back(x.cast<float>());
  });
  return out;
}

void DemSide::save(dem::BinaryWriter& w) const {
  sim_.write_state(w);
  w.put<std::uint64_t>(seeds_.size());
  for (const Seed& seed : seeds_) {
    w.put(seed.id);
    w.put_string(seed.shape);
    w.put<std::int32_t>(seed.clump);
  }
  w.put<std::uint64_t>(gone_seed_.size());
  for (const auto& g : gone_seed_) {
    w.put<std::uint8_t>(g.has_value());
    if (!g) continue;
    w.put(g->id);
    w.put_string(g->shape);
    w.put(g->position);
    w.put(g->orientation);
    w.put(g->linear_velocity);
    w.put(g->angular_velocity);
  }
  for (std::int64_t v : {next_step_, dem_steps_, particle_steps_, awake_particle_steps_,
                         std::int64_t(next_pending_)})
    w.put(v);
  for (double v : {next_time_, in_to_, woken_to_, out_to_, wall_, guard_max_.max_speed,
                   guard_max_.rms_speed, guard_max_.max_overlap})
    w.put(v);
  w.put_vector(gone_soil_);
  w.put_vector(gone_soil_radius_);
  w.put_vector(activity_);
}

void DemSide::restore(dem::BinaryReader& r) {
  dem::Simulation sim = dem::Simulation::read_state(r);
  if (sim.bodies().size() != sim_.bodies().size() || sim.time_step() != sim_.time_step())
    r.fail("the DEM state does not fit the case (other contact bodies or another time step)");
  std::vector<Seed> seeds;
  const auto count = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < count; ++k) {
    Seed seed;
    seed.id = r.get<std::int64_t>();
    seed.shape = r.get_string();
    seed.clump = r.get<std::int32_t>();
    if (seed.clump < 0 || std::size_t(seed.clump) >= sim.clumps().position.size())
      r.fail("seed " + std::to_string(seed.id) + " has no clump in the DEM state");
    seeds.push_back(std::move(seed));
  }
  const auto gone_count = r.get<std::uint64_t>();
  if (gone_count > sim.clumps().position.size()) r.fail("more gone seeds than clumps");
  std::vector<std::optional<SeedSnapshot>> gone(gone_count);
  for (auto& g : gone) {
    if (r.get<std::uint8_t>() == 0) continue;
    SeedSnapshot snap;
    snap.id = r.get<std::int64_t>();
    snap.shape = r.get_string();
    snap.position = r.get<Eigen::Vector3d>();
    snap.orientation = r.get<Eigen::Quaterniond>();
    snap.linear_velocity = r.get<Eigen::Vector3d>();
    snap.angular_velocity = r.get<Eigen::Vector3d>();
    g = std::move(snap);
  }
  std::int64_t counts[5];
  for (std::int64_t& v : counts) v = r.get<std::int64_t>();
  double at[8];
  for (double& v : at) v = r.get<double>();
  std::vector<Eigen::Vector3f> gone_soil = r.get_vector<Eigen::Vector3f>();
  std::vector<double> gone_soil_radius = r.get_vector<double>();
  std::vector<Activity> activity = r.get_vector<Activity>();
  if (counts[4] < 0 || std::size_t(counts[4]) > pending_.size() ||
      gone_soil.size() != gone_soil_radius.size())
    r.fail("the streaming state does not fit the case's bed");
  for (const Seed& seed : seeds)
    if (std::size_t(seed.clump) >= gone.size())
      r.fail("seed " + std::to_string(seed.id) + " beyond the gone-seed table");
  sim_ = std::move(sim);
  seeds_ = std::move(seeds);
  gone_seed_ = std::move(gone);
  next_step_ = counts[0];
  dem_steps_ = counts[1];
  particle_steps_ = counts[2];
  awake_particle_steps_ = counts[3];
  next_pending_ = std::size_t(counts[4]);
  next_time_ = at[0];
  in_to_ = at[1];
  woken_to_ = at[2];
  out_to_ = at[3];
  wall_ = at[4];
  guard_max_.max_speed = at[5];
  guard_max_.rms_speed = at[6];
  guard_max_.max_overlap = at[7];
  gone_soil_ = std::move(gone_soil);
  gone_soil_radius_ = std::move(gone_soil_radius);
  activity_ = std::move(activity);
}

}  // namespace vp::coupling
