// Inclined-plate slip test (../shared/reference_study.md, "Virtual tests used for calibration"):
// soil spheres are poured onto a horizontal steel plate and settled, then the plate tilts at a
// constant rate and the test reports the plate angle at which the soil has slid off. SI units
// inside (m, s, rad); angles in the results and the curve are in degrees, as the study reports.
//
// Set-up: the plate is a rectangle plate_length (x) by plate_width (y) at z = 0, centred on the
// origin, its upper face the contact face (the wall acts on both faces). The soil (a count or a
// mass) is poured (virtual_test.hpp, pour_soil) into the box fill_margin inside the plate outline
// from z = 0 to fill_height and settled for settle_time. The plate then turns about the y axis
// through its centre (the +x edge goes down) at angular velocity tilt_rate, set on the wall with
// Simulation::set_body_state, so that the angle is theta(t) = tilt_rate (t - t_tilt).
//
// On the plate: a sphere whose centre, in the plate frame (x' = R(theta)^T x), lies inside the
// outline, |x'| <= plate_length / 2 and |y'| <= plate_width / 2, on the upper side, z' >= 0, and
// whose lowest point is within `gap` of the surface, z' - r <= gap (the spheres resting on the
// plate, a loose second layer included for the default gap of 2 mm). N0 is the count when the
// tilt begins (spheres that rolled off while settling do not count). The result is the first
// angle, sampled every output_interval, at which at least ceil(slid_fraction N0) spheres have
// left (slid_fraction 1: all of them, the study's "all particles have slid off"). The run stops
// there, or at max_angle with `reached` false.
//
// Config section `slip:` (virtual_test.hpp), every key optional, defaults in brackets:
//   plate_length [0.1 m], plate_width [0.1 m], particles [200] or mass (kg), fill_margin
//   [0.01 m], fill_height [0.05 m], settle_time [0.5 s], tilt_rate [8 deg/s], max_angle
//   [90 deg], gap [2 mm], slid_fraction [1], output_interval [0.01 s].
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "virtual_planter/calib/virtual_test.hpp"

namespace vp::calib {

struct SlipTestParams {
  double plate_length = 0.1;              // m, along the slope (x)
  double plate_width = 0.1;               // m
  dem::InsertionTarget amount{200, 0.0};  // spheres or kg poured onto the plate
  double fill_margin = 0.01;              // m, pour region inset from the outline
  double fill_height = 0.05;              // m, top of the pour region above the plate
  double settle_time = 0.5;               // s
  double tilt_rate = 8.0 * M_PI / 180.0;  // rad/s
  double max_angle = 0.5 * M_PI;          // rad, in (0, pi/2]
  double gap = 2e-3;                      // m
  double slid_fraction = 1.0;             // (0, 1]
  double output_interval = 0.01;          // s
};

struct SlipTestResult {
  bool reached = false;  // the fraction slid off before max_angle
  double slip_angle_deg = std::numeric_limits<double>::quiet_NaN();  // NaN when not reached
  double end_angle_deg = 0.0;         // plate angle when the run stopped
  std::int64_t poured = 0;            // spheres poured
  std::int64_t settled_on_plate = 0;  // N0
  double tilt_start_time = 0.0;       // s, sim time when the tilt began
  std::int64_t lost_particles = 0;    // spheres that left the domain (slid off the plate)
  Curve curve;  // time (s since the tilt began), angle_deg, particles_on_plate
};

// The `slip:` section; ConfigError naming the key for a value out of range (the ranges are
// run_slip_test's).
SlipTestParams load_slip_test_params(const config::ConfigNode& section);

// Runs the test. Throws std::invalid_argument naming the parameter for one out of range:
// plate sides in (4 r_max, 10] m, fill_margin in [0, side / 2 - 2 r_max), fill_height in
// (2 r_max, 10] m, settle_time in [0, 100] s, tilt_rate in (0, 10] rad/s, max_angle in (0, pi/2],
// gap in [0, 1] m, slid_fraction in (0, 1], output_interval in (0, 10] s; std::runtime_error
// when the soil cannot be poured or no sphere is left on the plate after settling; DemError
// from the simulation.
SlipTestResult run_slip_test(const VirtualTestSoil& soil, const SlipTestParams& params,
                             const ProgressCallback& progress = {});

}  // namespace vp::calib
