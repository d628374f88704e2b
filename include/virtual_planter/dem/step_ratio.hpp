// The DEM step inside an MBD step (../shared/design.md, coupling): the DEM integrates whole
// steps of dt between two MBD steps of h, so dt must divide h. A requested dt that does not is
// reduced to h / N with
//   N = ceil(h / dt_requested (1 - 1e-9)),  at least 1
// (the tolerance keeps an exact ratio such as 5e-4 / 5e-5 at 10 despite rounding). The
// reference study's pair, h = 3e-4 s and dt = 9e-6 s (33.3), gives N = 34 and dt = 8.8235e-6 s.
#pragma once

namespace vp::dem {

// N above. std::invalid_argument unless both steps are positive and N <= 1e9.
int dem_steps_per_mbd_step(double mbd_time_step, double requested_dem_time_step);

}  // namespace vp::dem
