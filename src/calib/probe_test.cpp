#include "virtual_planter/calib/probe_test.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "virtual_planter/calib/cylinder_mesh.hpp"
#include "virtual_planter/dem/soil_bed.hpp"

namespace vp::calib {

using config::Dimension;
using config::Range;
using dem::Vec3;

namespace {

void check(const VirtualTestSoil& soil, const ProbeTestParams& p) {
  const double d = 2.0 * max_radius(soil);
  const char* t = "probe test";
  require_parameter(p.probe_diameter > d && p.probe_diameter <= 1, t, "probe_diameter",
                    p.probe_diameter, "(2 r_max, 1] m");
  require_parameter(p.cup_size > p.probe_diameter + 2 * d && p.cup_size <= 10, t, "cup_size",
                    p.cup_size, "(probe_diameter + 4 r_max, 10] m");
  require_parameter(p.cup_depth > 0 && p.cup_depth <= 10, t, "cup_depth", p.cup_depth, "(0, 10] m");
  require_parameter(p.fill_height > d && p.fill_height < p.cup_depth, t, "fill_height",
                    p.fill_height, "(2 r_max, cup_depth) m");
  require_parameter(p.settle_time >= 0 && p.settle_time <= 100, t, "settle_time", p.settle_time,
                    "[0, 100] s");
  require_parameter(p.probe_height > 0 && p.probe_height <= 1, t, "probe_height", p.probe_height,
                    "(0, 1] m");
  require_parameter(p.probe_segments >= 8 && p.probe_segments <= 4096, t, "probe_segments",
                    p.probe_segments, "[8, 4096]");
  require_parameter(p.start_gap >= 0 && p.start_gap <= 0.1, t, "start_gap", p.start_gap,
                    "[0, 0.1] m");
  require_parameter(p.probe_speed > 0 && p.probe_speed <= 10, t, "probe_speed", p.probe_speed,
                    "(0, 10] m/s");
  require_parameter(p.compression > 0 && p.compression <= 0.9, t, "compression", p.compression,
                    "(0, 0.9]");
  require_parameter(p.output_interval > 0 && p.output_interval <= 10, t, "output_interval",
                    p.output_interval, "(0, 10] s");
}

}  // namespace

ProbeTestParams load_probe_test_params(const config::ConfigNode& s) {
  ProbeTestParams p;
  const Range length = Range::left_open(0.0, 10.0);
  p.cup_size = quantity_or(s, "cup_size", Dimension::kLength, length, p.cup_size);
  p.cup_depth = quantity_or(s, "cup_depth", Dimension::kLength, length, p.cup_depth);
  p.fill_height = quantity_or(s, "fill_height", Dimension::kLength, length, p.fill_height);
  p.settle_time =
      quantity_or(s, "settle_time", Dimension::kTime, Range::closed(0.0, 100.0), p.settle_time);
  p.probe_diameter = quantity_or(s, "probe_diameter", Dimension::kLength,
                                 Range::left_open(0.0, 1.0), p.probe_diameter);
  p.probe_height = quantity_or(s, "probe_height", Dimension::kLength, Range::left_open(0.0, 1.0),
                               p.probe_height);
  if (s.has("probe_segments")) p.probe_segments = int(s.get_int("probe_segments", 8, 4096));
  p.start_gap =
      quantity_or(s, "start_gap", Dimension::kLength, Range::closed(0.0, 0.1), p.start_gap);
  p.probe_speed = quantity_or(s, "probe_speed", Dimension::kVelocity, length, p.probe_speed);
  p.compression = number_or(s, "compression", Range::left_open(0.0, 0.9), p.compression);
  p.output_interval =
      quantity_or(s, "output_interval", Dimension::kTime, length, p.output_interval);
  return p;
}

ProbeTestResult run_probe_test(const VirtualTestSoil& soil, const ProbeTestParams& p,
                               const ProgressCallback& progress) {
  check(soil, p);
  const double half = 0.5 * p.cup_size, radius = 0.5 * p.probe_diameter, margin = 0.02;
  const double top = p.cup_depth + p.probe_height + p.start_gap + margin;
  dem::Simulation sim(soil.materials,
                      test_settings(soil, Vec3(-half - margin, -half - margin, -margin),
                                    Vec3(half + margin, half + margin, top)));
  const Vec3 lo(-half, -half, 0.0);
  dem::add_bin_walls(sim, lo, Vec3(half, half, p.cup_depth), soil.steel);
  const double travel_max = p.start_gap + p.compression * p.fill_height;
  const double planned_end = p.settle_time + 2.0 * travel_max / p.probe_speed;

  ProbeTestResult r;
  dem::SphereFactory factory({lo, Vec3(half, half, p.fill_height)},
                             {soil.radius, soil.radius_spread}, soil.soil, soil.seed);
  r.particles = factory.insert(sim, {std::int64_t(1) << 40, 0.0}).inserted;
  if (p.settle_time > 0) run_phase(sim, p.settle_time, "settling", planned_end, progress);
  const dem::ParticleStore& ps = sim.particles();
  bool under = false;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (std::hypot(ps.position[i].x(), ps.position[i].y()) > radius) continue;
    r.sample_height = std::max(r.sample_height, ps.position[i].z() + ps.radius[i]);
    under = true;
  }
  if (!under) throw std::runtime_error("probe test: no sphere lies under the probe");
  r.particles = std::int64_t(ps.size());
  r.start_height = r.sample_height + p.start_gap;
  r.travel = p.start_gap + p.compression * r.sample_height;

  const int probe = sim.add_mesh_body(
      "probe", cylinder_mesh(radius, p.probe_height, p.probe_segments, true), soil.steel);
  r.curve.header = {"time", "displacement", "depth", "force", "direction"};
  const double dt = sim.time_step(), t0 = sim.time();
  const std::int64_t half_steps = steps_in(r.travel / p.probe_speed, dt);
  const std::int64_t per = steps_in(p.output_interval, dt);
  const Eigen::Quaterniond still = Eigen::Quaterniond::Identity();
  double min_force = 0.0;
  for (const int direction : {1, -1}) {
    const Vec3 velocity(0.0, 0.0, -direction * p.probe_speed);
    for (std::int64_t done = 0; done < half_steps;) {
      const double d0 = direction > 0 ? double(done) / double(half_steps) * r.travel
                                      : (1.0 - double(done) / double(half_steps)) * r.travel;
      sim.set_body_state(probe, Vec3(0.0, 0.0, r.start_height - d0), still, velocity, Vec3::Zero());
      sim.begin_wrench_window();
      const std::int64_t n = std::min(per, half_steps - done);
      sim.step(n);
      done += n;
      const double force = sim.body_wrench(probe).force.z();
      const double d = d0 + direction * 0.5 * double(n) * dt * p.probe_speed;
      r.curve.rows.push_back(
          {sim.time() - 0.5 * double(n) * dt - t0, d, d - p.start_gap, force, double(direction)});
      if (force > r.max_push) {
        r.max_push = force;
        r.push_displacement = d;
      }
      if (force < min_force) {
        min_force = force;
        r.adhesion_displacement = d;
      }
      report(progress, direction > 0 ? "probe down" : "probe up", sim.time(), planned_end);
    }
  }
  r.peak_adhesion = -min_force;
  r.adhesion_pressure = r.peak_adhesion / (M_PI * radius * radius);
  r.lost_particles = sim.lost_particles();
  return r;
}

}  // namespace vp::calib
