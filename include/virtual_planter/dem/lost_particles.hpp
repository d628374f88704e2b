// The end-of-run report of lost particles: spheres (clump members included) that left the
// simulation domain and were removed, Simulation::lost_particles(). Every program that runs the
// DEM prints this one line at the end of each run, so that the text is the same everywhere:
//   "<run>: lost particles: 0 (none left the domain)"
//   "WARNING: <run>: lost particles: 3 (spheres that left the domain and were removed)"
// With `expected` (a run whose set-up removes spheres on purpose, e.g. soil sliding off a test
// plate) a non-zero count is reported without the warning, followed by "; expected: <expected>".
// A non-finite state is not a lost particle: the simulation stops with an error instead.
#pragma once

#include <cstdint>
#include <string>

namespace vp::dem {

std::string lost_particles_line(const std::string& run, std::int64_t lost,
                                const std::string& expected = "");

}  // namespace vp::dem
