// Simulation::throw_non_finite: the diagnostic of a non-finite particle or clump state
// (simulation.hpp). Not on the hot path: it runs once, when a step has found such a state.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "virtual_planter/dem/closest_point_triangle.hpp"
#include "virtual_planter/dem/dem_error.hpp"
#include "virtual_planter/dem/rayleigh_time_step.hpp"
#include "virtual_planter/dem/simulation.hpp"

namespace vp::dem {

namespace {

bool finite(const Vec3& a) {
  return a.allFinite();
}

std::string vec(const Vec3& a) {
  std::ostringstream s;
  s << "(" << a.x() << ", " << a.y() << ", " << a.z() << ")";
  return s.str();
}

}  // namespace

double Simulation::largest_overlap_fraction(std::int32_t i) const {
  const ParticleStore& p = particles_;
  double worst = 0.0;
  auto consider = [&](double delta, double radius) {
    if (std::isfinite(delta) && delta > 0.0) worst = std::max(worst, delta / radius);
  };
  const NeighborList& nl = neighbors_;
  for (std::size_t a = 0; a + 1 < nl.offset.size(); ++a)
    for (std::int64_t k = nl.offset[a]; k < nl.offset[a + 1]; ++k) {
      const std::int32_t b = nl.partner[k];
      if (std::int32_t(a) != i && b != i) continue;
      const double delta = p.radius[a] + p.radius[b] - (p.position[a] - p.position[b]).norm();
      consider(delta, std::min(p.radius[a], p.radius[b]));
    }
  for (const WallContactList::Group& g : walls_.groups) {
    if (g.particle != i) continue;
    const MeshBody& body = bodies_[g.body];
    for (std::int64_t k = g.first; k < g.last; ++k) {
      const auto& t = body.mesh.triangles[walls_.triangles[k]];
      const Vec3 q = closest_point_on_triangle(p.position[i], body.world_vertices[t[0]],
                                               body.world_vertices[t[1]], body.world_vertices[t[2]])
                         .point;
      consider(p.radius[i] - (q - p.position[i]).norm(), p.radius[i]);
    }
  }
  return worst;
}

void Simulation::throw_non_finite() const {
  const ParticleStore& p = particles_;
  const ClumpStore& c = clumps_;
  const double dt = settings_.time_step;
  std::ostringstream m;
  m << "non-finite state after step " << std::llround(time_ / dt) << " (t = " << time_ << " s): ";
  std::int32_t sphere = -1;  // a sphere of the offender, for the causes
  for (std::size_t k = 0; k < c.size() && sphere < 0; ++k) {
    if (!c.alive[k] ||
        (finite(c.force[k]) && finite(c.torque[k]) && finite(c.velocity[k]) &&
         finite(c.angular_momentum[k]) && finite(c.velocity[k] + dt * c.force[k] / c.mass[k]) &&
         finite(c.angular_momentum[k] + dt * c.torque[k])))
      continue;
    sphere = c.member[c.member_offset[k]];
    m << "clump " << k << " (" << c.member_offset[k + 1] - c.member_offset[k]
      << " spheres, first particle id " << p.id[sphere] << ") at " << vec(c.position[k])
      << " m: velocity " << vec(c.velocity[k]) << " m/s, angular momentum "
      << vec(c.angular_momentum[k]) << " kg m^2/s, force " << vec(c.force[k]) << " N, torque "
      << vec(c.torque[k]) << " N m";
  }
  for (std::size_t i = 0; i < p.size() && sphere < 0; ++i) {
    if (p.clump[i] >= 0) continue;
    const Vec3 v = p.velocity[i] + dt * p.inv_mass[i] * p.force[i];
    const Vec3 w = p.omega[i] + dt * p.inv_inertia[i] * p.torque[i];
    if (finite(v) && finite(w) && finite(p.position[i] + dt * v)) continue;
    sphere = std::int32_t(i);
    m << "particle id " << p.id[i] << " at " << vec(p.position[i]) << " m: velocity "
      << vec(p.velocity[i]) << " m/s, angular velocity " << vec(p.omega[i]) << " rad/s, force "
      << vec(p.force[i]) << " N, torque " << vec(p.torque[i]) << " N m";
  }
  if (sphere < 0) throw DemError(m.str() + "(the offending particle was not found)");
  throw DemError(m.str() + ". " + likely_cause(sphere));
}

std::string Simulation::likely_cause(std::int32_t sphere) const {
  const ParticleStore& p = particles_;
  std::ostringstream m;
  const double overlap = largest_overlap_fraction(sphere);
  m << "Material '" << materials_.material(p.material[sphere]).name << "', sphere radius "
    << p.radius[sphere] << " m. Likely cause: ";
  if (overlap > kOverlapWarningFraction)
    m << "an overlap of " << 100.0 * overlap << " % of the radius (above "
      << 100.0 * kOverlapWarningFraction
      << " % the contact is too soft for its load, or the particle too fast for the time step)";
  else
    m << "no overlap above " << 100.0 * kOverlapWarningFraction
      << " % of the radius, so a non-finite input (a body pose or twist, an edited velocity)";
  return m.str() + "; " + time_step_note(sphere);
}

std::string Simulation::time_step_note(std::int32_t sphere) const {
  const Material& mat = materials_.material(particles_.material[sphere]);
  const double dt = settings_.time_step;
  const double tr = vp::dem::rayleigh_time_step(particles_.radius[sphere], mat.density,
                                                mat.shear_modulus, mat.poisson_ratio);
  std::ostringstream m;
  m << "the time step " << dt << " s is " << dt / tr << " of this sphere's Rayleigh time step "
    << tr << " s (accepted up to " << settings_.max_rayleigh_fraction << ")";
  return m.str();
}

}  // namespace vp::dem
