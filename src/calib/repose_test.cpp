#include "virtual_planter/calib/repose_test.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "virtual_planter/calib/cylinder_mesh.hpp"

namespace vp::calib {

using config::Dimension;
using config::Range;
using dem::Vec3;

namespace {

void check_band(const char* t, double band_low, double band_high) {
  require_parameter(band_low >= 0 && band_low < band_high, t, "band_low", band_low,
                    "[0, band_high)");
  require_parameter(band_high <= 1, t, "band_high", band_high, "(band_low, 1]");
}

void check(const VirtualTestSoil& soil, const ReposeTestParams& p) {
  const double d = 2.0 * max_radius(soil);
  const char* t = "repose test";
  require_parameter(p.amount.count > 0 || p.amount.mass > 0, t, "amount", 0.0,
                    "a count of spheres or a mass in (0, inf)");
  require_parameter(p.cylinder_diameter > 2 * d && p.cylinder_diameter <= 10, t,
                    "cylinder_diameter", p.cylinder_diameter, "(4 r_max, 10] m");
  require_parameter(p.cylinder_height > d && p.cylinder_height <= 10, t, "cylinder_height",
                    p.cylinder_height, "(2 r_max, 10] m");
  require_parameter(p.cylinder_segments >= 8 && p.cylinder_segments <= 4096, t, "cylinder_segments",
                    p.cylinder_segments, "[8, 4096]");
  require_parameter(p.plate_size > p.cylinder_diameter && p.plate_size <= 100, t, "plate_size",
                    p.plate_size, "(cylinder_diameter, 100] m");
  require_parameter(p.fill_time >= 0 && p.fill_time <= 100, t, "fill_time", p.fill_time,
                    "[0, 100] s");
  require_parameter(p.settle_time >= 0 && p.settle_time <= 100, t, "settle_time", p.settle_time,
                    "[0, 100] s");
  require_parameter(p.lift_speed > 0 && p.lift_speed <= 10, t, "lift_speed", p.lift_speed,
                    "(0, 10] m/s");
  require_parameter(p.clearance >= 0 && p.clearance <= 1, t, "clearance", p.clearance, "[0, 1] m");
  require_parameter(p.bin_width >= 0 && p.bin_width <= 1, t, "bin_width", p.bin_width, "[0, 1] m");
  check_band(t, p.band_low, p.band_high);
}

}  // namespace

HeapFit fit_heap(const std::vector<Vec3>& x, const std::vector<double>& r, const Vec3& axis_point,
                 double bin_width, double band_low, double band_high) {
  if (x.size() != r.size())
    throw std::invalid_argument("fit_heap: " + std::to_string(x.size()) + " centres but " +
                                std::to_string(r.size()) + " radii");
  require_parameter(std::isfinite(bin_width) && bin_width > 0, "fit_heap", "bin_width", bin_width,
                    "(0, inf) m");
  check_band("fit_heap", band_low, band_high);
  std::map<std::int64_t, double> top;  // bin -> highest sphere top above the base
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double rho = std::hypot(x[i].x() - axis_point.x(), x[i].y() - axis_point.y());
    const std::int64_t k = std::int64_t(rho / bin_width);
    const double z = x[i].z() + r[i] - axis_point.z();
    const auto [it, added] = top.emplace(k, z);
    if (!added) it->second = std::max(it->second, z);
  }
  HeapFit f;
  f.outline.header = {"rho", "z_top", "in_fit"};
  for (const auto& [k, z] : top) f.height = std::max(f.height, z);
  double n = 0, sr = 0, sz = 0, srr = 0, srz = 0;
  for (const auto& [k, z] : top) {
    const double rho = (double(k) + 0.5) * bin_width;
    const bool in = z >= band_low * f.height && z <= band_high * f.height;
    f.outline.rows.push_back({rho, z, in ? 1.0 : 0.0});
    f.extent = double(k + 1) * bin_width;
    if (!in) continue;
    n += 1;
    sr += rho;
    sz += z;
    srr += rho * rho;
    srz += rho * z;
  }
  f.bins_used = int(n);
  if (f.bins_used < 2) return f;
  f.fitted = true;
  f.slope = (n * srz - sr * sz) / (n * srr - sr * sr);
  f.intercept = (sz - f.slope * sr) / n;
  f.angle_deg = std::atan(-f.slope) * 180.0 / M_PI;
  return f;
}

ReposeTestParams load_repose_test_params(const config::ConfigNode& s) {
  ReposeTestParams p;
  const Range length = Range::left_open(0.0, 10.0), time = Range::closed(0.0, 100.0);
  p.amount = amount_or(s, p.amount);
  p.cylinder_diameter =
      quantity_or(s, "cylinder_diameter", Dimension::kLength, length, p.cylinder_diameter);
  p.cylinder_height =
      quantity_or(s, "cylinder_height", Dimension::kLength, length, p.cylinder_height);
  if (s.has("cylinder_segments"))
    p.cylinder_segments = int(s.get_int("cylinder_segments", 8, 4096));
  p.plate_size =
      quantity_or(s, "plate_size", Dimension::kLength, Range::left_open(0.0, 100.0), p.plate_size);
  p.fill_time = quantity_or(s, "fill_time", Dimension::kTime, time, p.fill_time);
  p.lift_speed = quantity_or(s, "lift_speed", Dimension::kVelocity, length, p.lift_speed);
  p.clearance =
      quantity_or(s, "clearance", Dimension::kLength, Range::closed(0.0, 1.0), p.clearance);
  p.settle_time = quantity_or(s, "settle_time", Dimension::kTime, time, p.settle_time);
  p.bin_width =
      quantity_or(s, "bin_width", Dimension::kLength, Range::closed(0.0, 1.0), p.bin_width);
  p.band_low = number_or(s, "band_low", Range::right_open(0.0, 1.0), p.band_low);
  p.band_high = number_or(s, "band_high", Range::left_open(0.0, 1.0), p.band_high);
  return p;
}

ReposeTestResult run_repose_test(const VirtualTestSoil& soil, const ReposeTestParams& p,
                                 const ProgressCallback& progress) {
  check(soil, p);
  const double bin = p.bin_width > 0 ? p.bin_width : 2.0 * soil.radius;
  const double half = 0.5 * p.plate_size, margin = 0.02, radius = 0.5 * p.cylinder_diameter;
  const double lift_max = p.cylinder_height + p.clearance;
  dem::Simulation sim(
      soil.materials,
      test_settings(soil, Vec3(-half - margin, -half - margin, -margin),
                    Vec3(half + margin, half + margin, p.cylinder_height + lift_max + margin)));
  sim.add_mesh_body(
      "plate", dem::rectangle_mesh({-half, -half, 0.0}, {p.plate_size, 0, 0}, {0, p.plate_size, 0}),
      soil.steel);
  const int tube = sim.add_mesh_body(
      "cylinder", cylinder_mesh(radius, p.cylinder_height, p.cylinder_segments, false), soil.steel);
  const double round_time = 0.1;
  const double planned_end = round_time + p.fill_time + lift_max / p.lift_speed + p.settle_time;

  ReposeTestResult r;
  const double a = radius / std::sqrt(2.0);
  const dem::InsertionResult poured =
      pour_soil(sim, soil, {{-a, -a, 0.0}, {a, a, p.cylinder_height}}, p.amount, round_time, 100,
                planned_end, progress);
  r.poured = poured.inserted;
  r.poured_mass = poured.mass;
  if (p.fill_time > 0)
    run_phase(sim, p.fill_time, "settling in the cylinder", planned_end, progress);
  const dem::ParticleStore& ps = sim.particles();
  for (std::size_t i = 0; i < ps.size(); ++i)
    r.column_height = std::max(r.column_height, ps.position[i].z() + ps.radius[i]);

  const double lift = r.column_height + p.clearance, dt = sim.time_step();
  const std::int64_t total = steps_in(lift / p.lift_speed, dt), per = steps_in(0.01, dt);
  const Vec3 up(0.0, 0.0, p.lift_speed);
  const Eigen::Quaterniond still = Eigen::Quaterniond::Identity();
  for (std::int64_t done = 0; done < total;) {
    sim.set_body_state(tube, double(done) * dt * up, still, up, Vec3::Zero());
    const std::int64_t n = std::min(per, total - done);
    sim.step(n);
    done += n;
    report(progress, "lifting the cylinder", sim.time(), planned_end);
  }
  r.lift_end_time = sim.time();
  sim.set_body_state(tube, Vec3(0.0, 0.0, 1e3), still, Vec3::Zero(), Vec3::Zero());
  if (p.settle_time > 0) run_phase(sim, p.settle_time, "settling the heap", planned_end, progress);

  std::vector<Vec3> x;
  std::vector<double> rad;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec3& c = ps.position[i];
    if (c.z() < 0.0 || std::abs(c.x()) > half || std::abs(c.y()) > half) continue;
    x.push_back(c);
    rad.push_back(ps.radius[i]);
    r.mass_on_plate += ps.mass[i];
  }
  r.on_plate = std::int64_t(x.size());
  r.heap = fit_heap(x, rad, Vec3::Zero(), bin, p.band_low, p.band_high);
  r.lost_particles = sim.lost_particles();
  return r;
}

}  // namespace vp::calib
