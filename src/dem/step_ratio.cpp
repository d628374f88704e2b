#include "virtual_planter/dem/step_ratio.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vp::dem {

int dem_steps_per_mbd_step(double mbd_time_step, double requested_dem_time_step) {
  constexpr double kMaxSteps = 1e9;
  const double ratio = mbd_time_step / requested_dem_time_step;
  if (!(mbd_time_step > 0.0 && requested_dem_time_step > 0.0 && ratio <= kMaxSteps)) {
    std::ostringstream msg;
    msg << "MBD step " << mbd_time_step << " s and DEM step " << requested_dem_time_step
        << " s must be positive with at most " << kMaxSteps << " DEM steps in an MBD step";
    throw std::invalid_argument(msg.str());
  }
  return std::max(1, int(std::ceil(ratio * (1.0 - 1e-9))));
}

}  // namespace vp::dem
