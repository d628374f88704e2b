// Per-contact memory carried from step to step: the tangential spring (m, in the tangent plane,
// particle i relative to j or the wall) and, for EEPA, the largest overlap so far (m). Both are
// zero for a new contact and reset when the contact opens.
#pragma once

#include "virtual_planter/dem/particle_store.hpp"

namespace vp::dem {

struct ContactHistory {
  Vec3 shear = Vec3::Zero();
  double delta_max = 0.0;
};

}  // namespace vp::dem
