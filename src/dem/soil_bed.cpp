#include "virtual_planter/dem/soil_bed.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "virtual_planter/dem/binary_io.hpp"
#include "virtual_planter/dem/dem_error.hpp"
#include "virtual_planter/dem/material_io.hpp"
#include "virtual_planter/dem/rayleigh_time_step.hpp"

namespace vp::dem {

namespace {

constexpr char kMagic[9] = "VPDEMBED";
constexpr std::uint32_t kVersion = 2;
// Part of the cache key: bumped whenever the contact law changes what a settled bed looks like,
// so that beds made by an older engine are made again rather than reused. 2: the EEPA friction
// load bounded by the largest pull, the rolling torque capped (contact_law.hpp).
constexpr std::uint32_t kPhysicsRevision = 2;

SimulationSettings bin_settings(const BedParameters& p, const Vec3& lo, const Vec3& hi, double dt) {
  SimulationSettings s;
  s.domain_min = lo - Vec3::Constant(0.01);
  s.domain_max = hi + Vec3::Constant(0.01);
  s.time_step = dt;
  s.skin = 0.5 * p.size.mean_radius;
  s.threads = p.threads;
  return s;
}

void run_for(Simulation& sim, double duration, const std::string& what, const Progress& progress) {
  const auto steps = std::int64_t(std::ceil(duration / sim.time_step()));
  const std::int64_t chunk = std::max<std::int64_t>(1, steps / 10);
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t done = 0; done < steps; done += chunk) {
    const std::int64_t now = std::min(chunk, steps - done);
    sim.step(now);
    if (progress) {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double fraction = double(done + now) / double(steps);
      std::ostringstream s;
      s << what << ": sim time " << sim.time() << " s, " << int(100.0 * fraction + 0.5) << " %, "
        << sim.particles().size() << " spheres, "
        << double(sim.particles().size()) * double(done + now) / std::max(wall, 1e-9)
        << " particle-steps/s, ETA " << wall * (1.0 - fraction) / fraction << " s";
      progress(s.str());
    }
  }
}

void put_params(BinaryWriter& w, const BedParameters& p) {
  w.put(p.length);
  w.put(p.width);
  w.put(p.depth);
  w.put(p.size.mean_radius);
  w.put(p.size.spread);
  w.put<std::int32_t>(p.material);
  w.put(p.seed);
  w.put(p.settle_time);
  w.put(p.relax_time);
  w.put(p.rayleigh_fraction);
  w.put<std::int32_t>(p.threads);
}

}  // namespace

void add_bin_walls(Simulation& sim, const Vec3& lo, const Vec3& hi, int material) {
  const Vec3 d = hi - lo;
  sim.add_mesh_body("floor", rectangle_mesh(lo, {d.x(), 0, 0}, {0, d.y(), 0}), material);
  sim.add_mesh_body("wall_x0", rectangle_mesh(lo, {0, 0, d.z()}, {0, d.y(), 0}), material);
  sim.add_mesh_body(
      "wall_x1", rectangle_mesh({hi.x(), lo.y(), lo.z()}, {0, d.y(), 0}, {0, 0, d.z()}), material);
  sim.add_mesh_body("wall_y0", rectangle_mesh(lo, {d.x(), 0, 0}, {0, 0, d.z()}), material);
  sim.add_mesh_body(
      "wall_y1", rectangle_mesh({lo.x(), hi.y(), lo.z()}, {0, 0, d.z()}, {d.x(), 0, 0}), material);
}

SoilBed generate_bed(const MaterialTable& materials, const BedParameters& p,
                     const Progress& progress) {
  const double r_max = p.size.mean_radius * (1.0 + p.size.spread);
  if (!(p.length > 0 && p.width > 0 && p.depth > 0 && std::isfinite(p.length * p.width * p.depth)))
    throw DemError("soil bed: length, width and depth must be in (0, inf) m");
  if (!(p.size.mean_radius > 0) || !(p.size.spread >= 0 && p.size.spread < 1))
    throw DemError("soil bed: mean radius must be in (0, inf) m and spread in [0, 1)");
  if (std::min({p.length, p.width, p.depth}) < 4.0 * r_max)
    throw DemError("soil bed: the bin (" + std::to_string(p.length) + " x " +
                   std::to_string(p.width) + " x " + std::to_string(p.depth) +
                   " m) is smaller than its particles: every side must be at least two of the "
                   "largest diameters, " +
                   std::to_string(4.0 * r_max) + " m");
  if (p.material < 0 || p.material >= materials.size())
    throw DemError("soil bed: material index " + std::to_string(p.material) + " is unknown");
  if (!(p.settle_time > 0 && p.relax_time >= 0 && p.rayleigh_fraction > 0 &&
        p.rayleigh_fraction <= 0.3))
    throw DemError(
        "soil bed: settle_time must be in (0, inf) s, relax_time in [0, inf) s and "
        "rayleigh_fraction in (0, 0.3]");
  const Material& m = materials.material(p.material);
  const double r_min = p.size.mean_radius * (1.0 - p.size.spread);
  const double dt =
      p.rayleigh_fraction * rayleigh_time_step(r_min, m.density, m.shear_modulus, m.poisson_ratio);

  // 1. One block of the bin's width (the bin's length split into equal tiles).
  const int tiles = std::max(1, int(std::ceil(p.length / std::max(p.width, 4.0 * r_max) - 1e-9)));
  const double block = p.length / tiles;
  const Vec3 lo(0.0, -0.5 * p.width, -p.depth), hi(block, 0.5 * p.width, p.depth * 1.2);
  Simulation sim(materials, bin_settings(p, lo, hi, dt));
  add_bin_walls(sim, lo, hi, p.material);
  SphereFactory factory({lo, hi}, p.size, p.material, p.seed);
  factory.insert(sim, {std::int64_t(1) << 40, 0.0});  // fill the region until it jams
  run_for(sim, p.settle_time, "settling block 1 of " + std::to_string(tiles), progress);

  // 2. Cut at the surface, tile along x.
  SoilBed bed;
  bed.params = p;
  bed.material = m;
  const ParticleStore& ps = sim.particles();
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.position[i].z() <= 0.0) keep.push_back(i);
  Simulation bin(materials, bin_settings(p, lo, Vec3(p.length, hi.y(), hi.z()), dt));
  add_bin_walls(bin, lo, Vec3(p.length, hi.y(), hi.z()), p.material);
  for (int t = 0; t < tiles; ++t)
    for (std::size_t i : keep)
      bin.add_sphere(ps.position[i] + Vec3(t * block, 0, 0), ps.radius[i], p.material);

  // 3. Relax the tiled bin.
  if (p.relax_time > 0) run_for(bin, p.relax_time, "relaxing the tiled bin", progress);
  const ParticleStore& b = bin.particles();
  double mass = 0.0, volume = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.position[i].z() > 0.0) continue;
    bed.position.push_back(b.position[i]);
    bed.radius.push_back(b.radius[i]);
    mass += b.mass[i];
    volume += 4.0 / 3.0 * M_PI * std::pow(b.radius[i], 3);
  }
  const double bulk = p.length * p.width * p.depth;
  bed.bulk_density = mass / bulk;
  bed.porosity = 1.0 - volume / bulk;
  bed.lost_particles = sim.lost_particles() + bin.lost_particles();
  return bed;
}

void save_bed(const std::string& path, const SoilBed& bed) {
  BinaryWriter w;
  put_params(w, bed.params);
  put_material(w, bed.material);
  w.put_vector(bed.position);
  w.put_vector(bed.radius);
  w.put(bed.bulk_density);
  w.put(bed.porosity);
  w.put(bed.lost_particles);
  w.save(path, kMagic, kVersion);
}

SoilBed load_bed(const std::string& path) {
  BinaryReader r(path, kMagic, kVersion, "bed file");
  SoilBed bed;
  BedParameters& p = bed.params;
  p.length = r.get<double>();
  p.width = r.get<double>();
  p.depth = r.get<double>();
  p.size.mean_radius = r.get<double>();
  p.size.spread = r.get<double>();
  p.material = r.get<std::int32_t>();
  p.seed = r.get<std::uint64_t>();
  p.settle_time = r.get<double>();
  p.relax_time = r.get<double>();
  p.rayleigh_fraction = r.get<double>();
  p.threads = r.get<std::int32_t>();
  bed.material = get_material(r);
  bed.position = r.get_vector<Vec3>();
  bed.radius = r.get_vector<double>();
  bed.bulk_density = r.get<double>();
  bed.porosity = r.get<double>();
  bed.lost_particles = r.get<std::int64_t>();
  r.finish();
  if (bed.position.size() != bed.radius.size()) r.fail("position and radius counts differ");
  return bed;
}

std::string bed_cache_key(const MaterialTable& materials, const BedParameters& p) {
  BinaryWriter w;
  put_params(w, p);
  put_material(w, materials.material(p.material));
  put_pair(w, materials.pair(p.material, p.material));
  w.put(kVersion);
  w.put(kPhysicsRevision);
  std::ostringstream hex;
  hex << std::hex << fnv1a(w.bytes().data(), w.bytes().size());
  return hex.str();
}

SoilBed cached_bed(const std::string& cache_dir, const MaterialTable& materials,
                   const BedParameters& p, const Progress& progress) {
  const std::string path = cache_dir + "/bed_" + bed_cache_key(materials, p) + ".vpbed";
  if (std::filesystem::exists(path)) {
    if (progress) progress("loading cached bed " + path);
    try {
      return load_bed(path);
    } catch (const DemError& e) {
      // Not regenerated behind the user's back: a damaged cache is worth knowing about.
      throw DemError(std::string(e.what()) +
                     "; it is a cached bed: delete it and the bed is made again");
    }
  }
  SoilBed bed = generate_bed(materials, p, progress);
  std::filesystem::create_directories(cache_dir);
  save_bed(path, bed);
  if (progress) progress("saved bed " + path);
  return bed;
}

void add_bed(Simulation& sim, const SoilBed& bed, int material) {
  for (std::size_t i = 0; i < bed.position.size(); ++i)
    sim.add_sphere(bed.position[i], bed.radius[i], material);
}

}  // namespace vp::dem
