// Probe test (texture analyser, ../shared/reference_study.md, "Soil and contact models"): a flat
// steel probe presses into a settled soil sample at constant speed until the sample height is
// compressed by a given fraction, then rises at the same speed back to its start; the axial force
// against the displacement gives the largest push and the peak adhesion (the largest pull). SI
// units (m, s, N, Pa).
//
// Set-up: an open steel cup (dem/soil_bed.hpp add_bin_walls: floor at z = 0 and four walls) of
// inner side cup_size and wall height cup_depth, centred on the z axis; spheres fill the box
// cup_size x cup_size x fill_height until random sequential addition jams
// (particle_factory.hpp) and settle for settle_time. The sample height H is the highest sphere
// top z + r among the spheres whose centre lies within the probe's radius of the axis (the part
// of the sample under the probe). The probe is a closed steel cylinder (cylinder_mesh.hpp) of
// probe_diameter and probe_height on the axis, its flat face at z0 = H + start_gap. It moves
// down at probe_speed by travel = start_gap + compression H (its face then compression H below
// the sample top), then up at probe_speed back to z0 (the wall moves by its velocity each DEM
// step; its position is reset exactly at each output interval).
//
// Curve, one row per output interval (the last of each half may be shorter): time (s, the
// interval's midpoint, since the probe started), displacement (m, downward from z0, at the
// midpoint), depth (m, displacement - start_gap: below the sample top), force (N: the axial
// DEM force on the probe, Simulation::body_wrench z component averaged over the interval;
// positive = the soil pushes the probe up, negative = it pulls the probe down), direction
// (1 down, -1 up). Results: max_push = the largest force; peak_adhesion = the largest pull,
// -min(force) (0 when the force never goes negative), reported positive as the study does, and
// adhesion_pressure = peak_adhesion / (pi probe_diameter^2 / 4).
//
// Config section `probe:`, every key optional, defaults in brackets: cup_size [0.06 m],
// cup_depth [0.05 m], fill_height [0.032 m], settle_time [0.3 s], probe_diameter [30 mm],
// probe_height [10 mm], probe_segments [48], start_gap [1 mm], probe_speed [1 mm/s],
// compression [0.3], output_interval [0.05 s].
#pragma once

#include <cstdint>

#include "virtual_planter/calib/virtual_test.hpp"

namespace vp::calib {

struct ProbeTestParams {
  double cup_size = 0.06;        // m, inner side of the square cup
  double cup_depth = 0.05;       // m, wall height
  double fill_height = 0.032;    // m, top of the fill region
  double settle_time = 0.3;      // s
  double probe_diameter = 0.03;  // m
  double probe_height = 0.01;    // m
  int probe_segments = 48;
  double start_gap = 1e-3;        // m
  double probe_speed = 1e-3;      // m/s
  double compression = 0.3;       // fraction of the sample height
  double output_interval = 0.05;  // s
};

struct ProbeTestResult {
  std::int64_t particles = 0;          // spheres in the sample
  double sample_height = 0.0;          // m, H
  double start_height = 0.0;           // m, z0
  double travel = 0.0;                 // m
  double max_push = 0.0;               // N
  double push_displacement = 0.0;      // m, where max_push was reached
  double peak_adhesion = 0.0;          // N, >= 0
  double adhesion_pressure = 0.0;      // Pa
  double adhesion_displacement = 0.0;  // m, where peak_adhesion was reached
  std::int64_t lost_particles = 0;     // spheres that left the domain (0 in a sound run)
  Curve curve;                         // time, displacement, depth, force, direction
};

// The `probe:` section; ConfigError naming the key.
ProbeTestParams load_probe_test_params(const config::ConfigNode& section);

// Runs the test. Throws std::invalid_argument naming the parameter for one out of range:
// cup_size in (probe_diameter + 4 r_max, 10] m, fill_height in (2 r_max, cup_depth) m, cup_depth
// in (0, 10] m, settle_time in [0, 100] s, probe_diameter in (2 r_max, 1] m, probe_height in
// (0, 1] m, probe_segments in [8, 4096], start_gap in [0, 0.1] m, probe_speed in (0, 10] m/s,
// compression in (0, 0.9], output_interval in (0, 10] s; std::runtime_error when no sphere lies
// under the probe; DemError from the simulation.
ProbeTestResult run_probe_test(const VirtualTestSoil& soil, const ProbeTestParams& params,
                               const ProgressCallback& progress = {});

}  // namespace vp::calib
