// Blow-up guard of a run (coupled runs check it after every MBD step, coupling/dem_side.hpp):
// a DEM that has gone unstable does not always produce non-finite numbers at once (that check
// is Simulation's own); it first produces speeds and overlaps no soil, seed or machine has.
// What is measured (SI units), over the particles in the DEM (asleep ones move at 0):
//   max_speed      the largest particle speed |v| (a clump member's: its clump's motion)
//   rms_speed      sqrt(sum m |v|^2 / sum m): the kinetic energy of the whole DEM as a speed
//                  of all its mass (a collective explosion at moderate speeds)
//   max_overlap    the largest sphere-wall overlap of the last step's wall contacts, as a
//                  fraction of the sphere's radius (a body forced into the soil)
// Defaults, and why: a machine at the study's 1.47 m/s throws soil at 1-3 m/s, and a seed
// leaves a 0.4 m tube at ~3 m/s, so no particle of a sane run reaches 20 m/s; a whole DEM
// whose mass moves at 5 m/s on average is exploding (the soil the tools move is a small part
// of it); elastic contact overlaps stay at a few percent of the radius, but EEPA soil yields
// plastically: under the machine a soil sphere on the bin's floor reached 50.06 % of its radius
// on the short sowing scenario (test/ros/sowing_short.yaml) and 99.9996 % on the coarse sweep
// case (test/ros/sweep_tiny.yaml at 1.47 m/s, where spheres are pushed through the tools and
// lost), so by default the bound is the whole radius, which the measure (closest point to the
// centre) cannot exceed: the overlap bound is off unless a case sets it (elastic materials:
// 0.5 is a blow-up). Bodies (the multibody's
// links, checked on arrival): 10 m/s, seven times the study's fastest speed.
#pragma once

#include <string>

namespace vp::dem {

struct GuardSettings {
  double max_speed = 20.0;       // m/s, any particle
  double max_rms_speed = 5.0;    // m/s, the DEM's kinetic energy as a speed of its mass
  double max_overlap = 1.0;      // of the radius, sphere-wall
  double max_body_speed = 10.0;  // m/s, a contact body's origin
};

// The figures of one check and, when a bound is exceeded, the diagnostic: which particle and
// where, when, the bound, and the likely cause (Simulation::check_guard).
struct GuardReport {
  double max_speed = 0.0;    // m/s
  double rms_speed = 0.0;    // m/s
  double max_overlap = 0.0;  // fraction of the radius
  std::string violation;     // empty when every bound holds
};

}  // namespace vp::dem
