// Angle-of-repose test (../shared/reference_study.md, "Virtual tests used for calibration"):
// soil is poured into an open steel cylinder standing on a steel plate and settled, the cylinder
// is lifted, the heap settles, and its slope angle is fitted from its outline. SI units inside
// (m, s, kg); the angle is reported in degrees.
//
// Set-up: a square plate of side plate_size at z = 0 centred on the origin; an open tube
// (cylinder_mesh.hpp) of inner diameter cylinder_diameter and height cylinder_height about the z
// axis, its lower rim on the plate. The soil (default 0.4 kg, the study's amount) is poured
// (virtual_test.hpp, pour_soil) into the square inscribed in the tube's circle, from the plate
// to the tube's top, and settled for fill_time. The tube then rises at lift_speed until its rim
// is `clearance` above the highest sphere top of the settled column, and is taken away (moved
// far outside the domain, so that no sphere hangs on it); the heap settles for settle_time.
// Spheres that leave the plate fall out of the domain and are removed.
//
// Heap outline and angle (fit_heap): the spheres whose centre is on the plate (z >= 0, inside
// its outline) are binned by their radial distance rho from the tube axis in bins of
// bin_width (default one mean diameter); each occupied bin k gives the highest sphere top
// z_k = max(z + r) at its centre rho_k = (k + 1/2) bin_width. H = max z_k is the heap height.
// A straight line z = a + b rho is fitted by least squares to the bins with
// band_low H <= z_k <= band_high H (default 20 % to 80 %: away from the rounded tip and from the
// loose toe of the heap), and the angle of repose is atan(-b). With fewer than two bins in the
// band (a heap one or two spheres high, e.g. a cohesionless, frictionless soil that spread
// flat) there is no slope to fit: `fitted` is false and the angle is 0.
//
// Config section `repose:`, every key optional, defaults in brackets: mass [0.4 kg] or
// particles, cylinder_diameter [0.1 m], cylinder_height [0.15 m], cylinder_segments [48],
// plate_size [0.4 m], fill_time [0.5 s], lift_speed [0.05 m/s], clearance [0.01 m],
// settle_time [1 s], bin_width [0 = one mean diameter], band_low [0.2], band_high [0.8].
#pragma once

#include <cstdint>
#include <vector>

#include "virtual_planter/calib/virtual_test.hpp"

namespace vp::calib {

struct ReposeTestParams {
  dem::InsertionTarget amount{0, 0.4};  // spheres or kg poured into the cylinder
  double cylinder_diameter = 0.1;       // m, inner
  double cylinder_height = 0.15;        // m
  int cylinder_segments = 48;
  double plate_size = 0.4;   // m, side of the square plate
  double fill_time = 0.5;    // s, settling in the cylinder
  double lift_speed = 0.05;  // m/s
  double clearance = 0.01;   // m
  double settle_time = 1.0;  // s, heap settling after the lift
  double bin_width = 0.0;    // m; 0: one mean sphere diameter
  double band_low = 0.2;     // of the heap height
  double band_high = 0.8;
};

struct HeapFit {
  Curve outline;  // rho (m), z_top (m above the base), in_fit (1 for a bin of the fit, else 0)
  double height = 0.0;  // m, H
  double extent = 0.0;  // m, outer edge of the outermost occupied bin
  int bins_used = 0;
  bool fitted = false;
  double intercept = 0.0;  // a, m
  double slope = 0.0;      // b, 1
  double angle_deg = 0.0;  // atan(-b)
};

struct ReposeTestResult {
  HeapFit heap;
  std::int64_t poured = 0;
  double poured_mass = 0.0;         // kg
  std::int64_t on_plate = 0;        // spheres in the heap at the end
  double mass_on_plate = 0.0;       // kg
  double column_height = 0.0;       // m, highest sphere top in the cylinder before the lift
  double lift_end_time = 0.0;       // s, sim time when the cylinder was clear
  std::int64_t lost_particles = 0;  // spheres that left the domain (off the plate)
};

// Outline and fitted angle of the spheres (centres x, radii r) about the vertical axis through
// axis_point, heights above axis_point.z(). Throws std::invalid_argument for sizes that differ,
// bin_width outside (0, inf) m or a band outside 0 <= band_low < band_high <= 1. No spheres: an
// empty outline, fitted false.
HeapFit fit_heap(const std::vector<dem::Vec3>& x, const std::vector<double>& r,
                 const dem::Vec3& axis_point, double bin_width, double band_low, double band_high);

// The `repose:` section; ConfigError naming the key.
ReposeTestParams load_repose_test_params(const config::ConfigNode& section);

// Runs the test. Throws std::invalid_argument naming the parameter for one out of range: an
// amount that is not set, cylinder_diameter in (4 r_max, 10] m, cylinder_height in (2 r_max, 10]
// m, cylinder_segments in [8, 4096], plate_size in (cylinder_diameter, 100] m, fill_time and
// settle_time in [0, 100] s, lift_speed in (0, 10] m/s, clearance in [0, 1] m, bin_width in
// [0, 1] m, the band as fit_heap; std::runtime_error when the soil cannot be poured; DemError
// from the simulation.
ReposeTestResult run_repose_test(const VirtualTestSoil& soil, const ReposeTestParams& params,
                                 const ProgressCallback& progress = {});

}  // namespace vp::calib
