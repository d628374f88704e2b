#include "virtual_planter/dem/lost_particles.hpp"

namespace vp::dem {

std::string lost_particles_line(const std::string& run, std::int64_t lost,
                                const std::string& expected) {
  const std::string count = run + ": lost particles: " + std::to_string(lost);
  if (lost == 0) return count + " (none left the domain)";
  const std::string what = count + " (spheres that left the domain and were removed)";
  return expected.empty() ? "WARNING: " + what : what + "; expected: " + expected;
}

}  // namespace vp::dem
