// Settled soil beds for the soil bin, made once and reused. SI units; the bed fills
// x in [0, length], y in [-width/2, width/2], z in [-depth, 0] (the soil surface is z = 0).
//
// Generation (as EDEM's block factory, see ../shared/reference_study.md): spheres are inserted
// loosely (particle_factory.hpp) into one block of the bin's width, about twice the bed depth
// high, settled under gravity for settle_time between a floor and four walls, cut at z = 0,
// tiled along x to the bin's length, and the whole bin relaxed for relax_time so the seams
// between tiles settle. Reported: bulk density = particle mass / (length width depth) and
// porosity = 1 - particle volume / (length width depth) (kg/m^3, 1), and the spheres lost while
// settling and relaxing (they left the bin's domain, Simulation::lost_particles(); 0 for a
// sound bed; the spheres above z = 0 that the cut removes are not counted).
//
// Files: binary_io.hpp format "VPDEMBED" version 2 with the parameters, the material, every
// sphere and the lost count (version 1 had no lost count); cached_bed() names the file by a hash of
// everything that shapes the bed, so a bed is generated once per parameter set and loaded
// afterwards.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "virtual_planter/dem/material.hpp"
#include "virtual_planter/dem/particle_factory.hpp"
#include "virtual_planter/dem/simulation.hpp"

namespace vp::dem {

struct BedParameters {
  double length = 0.0;             // m
  double width = 0.0;              // m
  double depth = 0.0;              // m
  SizeDistribution size;           // sphere radii
  int material = 0;                // index in the material table (the walls use it too)
  std::uint64_t seed = 1;          // random insertion
  double settle_time = 0.3;        // s, block settling under gravity
  double relax_time = 0.05;        // s, whole bin after tiling
  double rayleigh_fraction = 0.2;  // time step = this fraction of the Rayleigh time step
  int threads = 1;
};

struct SoilBed {
  BedParameters params;
  Material material;
  std::vector<Vec3> position;       // m
  std::vector<double> radius;       // m
  double bulk_density = 0.0;        // kg/m^3
  double porosity = 0.0;            // 1
  std::int64_t lost_particles = 0;  // spheres that left the domain while the bed was made
};

using Progress = std::function<void(const std::string&)>;

// DemError for a non-positive size, a bin smaller than its particles (every side must hold two
// of the largest diameter), an unknown material, or a bad time or fraction.
SoilBed generate_bed(const MaterialTable& materials, const BedParameters& p,
                     const Progress& progress = {});
void save_bed(const std::string& path, const SoilBed& bed);
// DemError for a missing, foreign, truncated, corrupt or other-version file.
SoilBed load_bed(const std::string& path);
// Hex key of everything that shapes the bed: the parameters, the material and its self-pair,
// the file version and the engine's physics revision.
std::string bed_cache_key(const MaterialTable& materials, const BedParameters& p);
// Loads <cache_dir>/bed_<key>.vpbed when it exists, else generates it and saves it there. A
// cached file that load_bed() refuses is an error (its message, and that deleting the file
// makes the bed again), not silently made again.
SoilBed cached_bed(const std::string& cache_dir, const MaterialTable& materials,
                   const BedParameters& p, const Progress& progress = {});
// Adds the bin: a floor at z = lo.z and four side walls around [lo, hi] (mesh bodies "floor",
// "wall_x0", "wall_x1", "wall_y0", "wall_y1", facing inwards) of `material`.
void add_bin_walls(Simulation& sim, const Vec3& lo, const Vec3& hi, int material);
// Adds the bed's spheres (material index `material`) to a simulation.
void add_bed(Simulation& sim, const SoilBed& bed, int material);

}  // namespace vp::dem
