#include "virtual_planter/calib/slip_test.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>

namespace vp::calib {

using config::Dimension;
using config::Range;
using dem::Vec3;

namespace {

constexpr double kDeg = M_PI / 180.0;

void check(const VirtualTestSoil& soil, const SlipTestParams& p) {
  const double d = 2.0 * max_radius(soil);
  const char* t = "slip test";
  require_parameter(p.plate_length > 2 * d && p.plate_length <= 10, t, "plate_length",
                    p.plate_length, "(4 r_max, 10] m");
  require_parameter(p.plate_width > 2 * d && p.plate_width <= 10, t, "plate_width", p.plate_width,
                    "(4 r_max, 10] m");
  const double side = std::min(p.plate_length, p.plate_width);
  require_parameter(p.fill_margin >= 0 && p.fill_margin < 0.5 * side - d, t, "fill_margin",
                    p.fill_margin, "[0, side / 2 - 2 r_max) m");
  require_parameter(p.fill_height > d && p.fill_height <= 10, t, "fill_height", p.fill_height,
                    "(2 r_max, 10] m");
  require_parameter(p.settle_time >= 0 && p.settle_time <= 100, t, "settle_time", p.settle_time,
                    "[0, 100] s");
  require_parameter(p.tilt_rate > 0 && p.tilt_rate <= 10, t, "tilt_rate", p.tilt_rate,
                    "(0, 10] rad/s");
  require_parameter(p.max_angle > 0 && p.max_angle <= 0.5 * M_PI, t, "max_angle", p.max_angle,
                    "(0, pi/2] rad");
  require_parameter(p.gap >= 0 && p.gap <= 1, t, "gap", p.gap, "[0, 1] m");
  require_parameter(p.slid_fraction > 0 && p.slid_fraction <= 1, t, "slid_fraction",
                    p.slid_fraction, "(0, 1]");
  require_parameter(p.output_interval > 0 && p.output_interval <= 10, t, "output_interval",
                    p.output_interval, "(0, 10] s");
}

std::int64_t on_plate(const dem::Simulation& sim, const dem::MeshBody& plate,
                      const SlipTestParams& p) {
  const Eigen::Matrix3d to_plate = plate.orientation.toRotationMatrix().transpose();
  const dem::ParticleStore& ps = sim.particles();
  std::int64_t n = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec3 x = to_plate * (ps.position[i] - plate.position);
    n += std::abs(x.x()) <= 0.5 * p.plate_length && std::abs(x.y()) <= 0.5 * p.plate_width &&
         x.z() >= 0.0 && x.z() - ps.radius[i] <= p.gap;
  }
  return n;
}

}  // namespace

SlipTestParams load_slip_test_params(const config::ConfigNode& s) {
  SlipTestParams p;
  const Range length = Range::left_open(0.0, 10.0);
  p.plate_length = quantity_or(s, "plate_length", Dimension::kLength, length, p.plate_length);
  p.plate_width = quantity_or(s, "plate_width", Dimension::kLength, length, p.plate_width);
  p.amount = amount_or(s, p.amount);
  p.fill_margin =
      quantity_or(s, "fill_margin", Dimension::kLength, Range::closed(0.0, 5.0), p.fill_margin);
  p.fill_height = quantity_or(s, "fill_height", Dimension::kLength, length, p.fill_height);
  p.settle_time =
      quantity_or(s, "settle_time", Dimension::kTime, Range::closed(0.0, 100.0), p.settle_time);
  p.tilt_rate = quantity_or(s, "tilt_rate", Dimension::kAngularVelocity,
                            Range::left_open(0.0, 10.0), p.tilt_rate);
  p.max_angle = quantity_or(s, "max_angle", Dimension::kAngle, Range::left_open(0.0, 0.5 * M_PI),
                            p.max_angle);
  p.gap = quantity_or(s, "gap", Dimension::kLength, Range::closed(0.0, 1.0), p.gap);
  p.slid_fraction = number_or(s, "slid_fraction", Range::left_open(0.0, 1.0), p.slid_fraction);
  p.output_interval = quantity_or(s, "output_interval", Dimension::kTime,
                                  Range::left_open(0.0, 10.0), p.output_interval);
  return p;
}

SlipTestResult run_slip_test(const VirtualTestSoil& soil, const SlipTestParams& p,
                             const ProgressCallback& progress) {
  check(soil, p);
  const double hx = 0.5 * p.plate_length, hy = 0.5 * p.plate_width, margin = 0.02;
  const Vec3 lo(-hx - margin, -hy - margin, -hx - margin);
  const Vec3 hi(hx + margin, hy + margin, std::max(p.fill_height, hx) + margin);
  dem::Simulation sim(soil.materials, test_settings(soil, lo, hi));
  const int plate = sim.add_mesh_body(
      "plate", dem::rectangle_mesh({-hx, -hy, 0.0}, {p.plate_length, 0, 0}, {0, p.plate_width, 0}),
      soil.steel);
  const double tilt_time = p.max_angle / p.tilt_rate, round_time = 0.1;
  const double planned_end = round_time + p.settle_time + tilt_time;

  SlipTestResult r;
  const dem::Box region{{-hx + p.fill_margin, -hy + p.fill_margin, 0.0},
                        {hx - p.fill_margin, hy - p.fill_margin, p.fill_height}};
  r.poured = pour_soil(sim, soil, region, p.amount, round_time, 50, planned_end, progress).inserted;
  if (p.settle_time > 0) run_phase(sim, p.settle_time, "settling", planned_end, progress);
  r.settled_on_plate = on_plate(sim, sim.bodies()[plate], p);
  if (r.settled_on_plate == 0)
    throw std::runtime_error("slip test: no sphere is left on the plate after settling");
  const std::int64_t limit =
      r.settled_on_plate - std::int64_t(std::ceil(p.slid_fraction * r.settled_on_plate - 1e-9));

  r.tilt_start_time = sim.time();
  r.curve.header = {"time", "angle_deg", "particles_on_plate"};
  r.curve.rows.push_back({0.0, 0.0, double(r.settled_on_plate)});
  const double dt = sim.time_step();
  const std::int64_t total = steps_in(tilt_time, dt), per = steps_in(p.output_interval, dt);
  const Vec3 axis = Vec3::UnitY();
  for (std::int64_t done = 0; done < total;) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(p.tilt_rate * double(done) * dt, axis));
    sim.set_body_state(plate, Vec3::Zero(), q, Vec3::Zero(), p.tilt_rate * axis);
    const std::int64_t n = std::min(per, total - done);
    sim.step(n);
    done += n;
    const double t = double(done) * dt, angle = std::min(p.tilt_rate * t, p.max_angle) / kDeg;
    const std::int64_t count = on_plate(sim, sim.bodies()[plate], p);
    r.curve.rows.push_back({t, angle, double(count)});
    r.end_angle_deg = angle;
    report(progress, "tilting", sim.time(), planned_end);
    if (count <= limit) {
      r.reached = true;
      r.slip_angle_deg = angle;
      break;
    }
  }
  r.lost_particles = sim.lost_particles();
  return r;
}

}  // namespace vp::calib
