// Rayleigh time step of a sphere (Li, Xu & Thornton 2005, Powder Technol. 159; as in EDEM):
//   T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766)      [s; r in m, rho kg/m^3, G Pa]
// the time a Rayleigh surface wave needs to cross the sphere. Explicit DEM is stable and
// accurate for time steps of a small fraction of it (EDEM advises 20-40 %).
//
// The sphere that limits the step is the one with the smallest T_R (small, light and stiff:
// T_R grows with r and with sqrt(rho / G)); a refused step names its material and radius.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "virtual_planter/dem/material.hpp"

namespace vp::dem {

inline double rayleigh_time_step(double radius, double density, double shear_modulus,
                                 double poisson_ratio) {
  return M_PI * radius * std::sqrt(density / shear_modulus) / (0.1631 * poisson_ratio + 0.8766);
}

// The first sphere with the smallest T_R among spheres i of radius[i] (m) and material index
// material[i] in `materials`: its index and T_R (s); {0, infinity} when there are none.
struct RayleighLimit {
  std::size_t index = 0;
  double time_step = std::numeric_limits<double>::infinity();  // s
};
RayleighLimit rayleigh_limit(const std::vector<double>& radius,
                             const std::vector<std::int32_t>& material,
                             const MaterialTable& materials);

// The text of a refused step (times in s, radius in m, printed in mm), e.g.
//   "time step 9e-06 s exceeds 0.3 of the Rayleigh time step 2.1e-05 s of material 'maize'
//    spheres of radius 2.1 mm (the particle that limits the step); allowed (0, 6.3e-06] s"
// where 6.3e-06 = fraction * rayleigh_time_step.
std::string rayleigh_limit_exceeded(double time_step, double fraction, double rayleigh_time_step,
                                    const std::string& material, double radius);

}  // namespace vp::dem
