#include "virtual_planter/dem/rayleigh_time_step.hpp"

#include <sstream>

namespace vp::dem {

RayleighLimit rayleigh_limit(const std::vector<double>& radius,
                             const std::vector<std::int32_t>& material,
                             const MaterialTable& materials) {
  RayleighLimit limit;
  for (std::size_t i = 0; i < radius.size(); ++i) {
    const Material& m = materials.material(material[i]);
    const double t = rayleigh_time_step(radius[i], m.density, m.shear_modulus, m.poisson_ratio);
    if (t < limit.time_step) limit = {i, t};
  }
  return limit;
}

std::string rayleigh_limit_exceeded(double time_step, double fraction, double rayleigh_time_step,
                                    const std::string& material, double radius) {
  std::ostringstream s;
  s << "time step " << time_step << " s exceeds " << fraction << " of the Rayleigh time step "
    << rayleigh_time_step << " s of material '" << material << "' spheres of radius "
    << radius * 1e3 << " mm (the particle that limits the step); allowed (0, "
    << fraction * rayleigh_time_step << "] s";
  return s.str();
}

}  // namespace vp::dem
