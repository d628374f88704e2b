// Simulation::check_guard: the blow-up guard's figures and diagnostic (blow_up_guard.hpp). Not
// on the per-contact path: one pass over the particles and the last step's wall contacts,
// once per call (a coupled run: once per MBD step).
#include <cmath>
#include <sstream>

#include "virtual_planter/dem/closest_point_triangle.hpp"
#include "virtual_planter/dem/simulation.hpp"

namespace vp::dem {

namespace {

std::string vec(const Vec3& a) {
  std::ostringstream s;
  s << "(" << a.x() << ", " << a.y() << ", " << a.z() << ")";
  return s.str();
}

}  // namespace

GuardReport Simulation::check_guard(const GuardSettings& g) const {
  const ParticleStore& p = particles_;
  GuardReport r;
  double energy2 = 0.0, mass = 0.0, fastest2 = -1.0;
  std::int32_t fastest = -1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v2 = p.velocity[i].squaredNorm();
    energy2 += p.mass[i] * v2;
    mass += p.mass[i];
    if (v2 > fastest2) {
      fastest2 = v2;
      fastest = std::int32_t(i);
    }
  }
  r.max_speed = fastest < 0 ? 0.0 : std::sqrt(fastest2);
  r.rms_speed = mass > 0.0 ? std::sqrt(energy2 / mass) : 0.0;
  std::int32_t pressed = -1, wall = -1;
  for (const WallContactList::Group& grp : walls_.groups) {
    const MeshBody& body = bodies_[grp.body];
    const std::int32_t i = grp.particle;
    for (int c = 0; c < grp.count; ++c) {
      const auto& t = body.mesh.triangles[grp.contact[c].triangle];
      const Vec3 q = closest_point_on_triangle(p.position[i], body.world_vertices[t[0]],
                                               body.world_vertices[t[1]], body.world_vertices[t[2]])
                         .point;
      const double overlap = (p.radius[i] - (q - p.position[i]).norm()) / p.radius[i];
      if (overlap > r.max_overlap) {
        r.max_overlap = overlap;
        pressed = i;
        wall = grp.body;
      }
    }
  }
  std::ostringstream m;
  const std::int64_t step = std::llround(time_ / settings_.time_step);
  auto where = [&](std::int32_t i) {
    std::ostringstream s;
    s << "particle id " << p.id[i] << (p.clump[i] >= 0 ? " (a clump's sphere)" : "") << " at "
      << vec(p.position[i]) << " m, material '" << materials_.material(p.material[i]).name
      << "', radius " << p.radius[i] << " m";
    return s.str();
  };
  const bool overlap = r.max_overlap > g.max_overlap, fast = r.max_speed > g.max_speed,
             energetic = r.rms_speed > g.max_rms_speed;
  if (!overlap && !fast && !energetic) return r;
  m << "blow-up at t = " << time_ << " s (DEM step " << step << "): ";
  const MeshBody* mover = nullptr;  // the fastest body: what drives the soil
  for (const MeshBody& b : bodies_)
    if (!mover || b.velocity.norm() > mover->velocity.norm()) mover = &b;
  auto cause = [&](std::int32_t i) {
    std::ostringstream s;
    s << "Likely cause: a body is forced into the soil faster than the soil can give way";
    if (mover)
      s << " (the fastest, '" << mover->name << "', moves at " << mover->velocity.norm() << " m/s)";
    s << ", or " << time_step_note(i);
    return s.str();
  };
  if (overlap) {
    m << where(pressed) << " overlaps body '" << bodies_[wall].name << "' by "
      << 100.0 * r.max_overlap << " % of its radius, beyond max_overlap " << 100.0 * g.max_overlap
      << " %. " << cause(pressed);
  } else if (fast) {
    m << where(fastest) << " moves at " << r.max_speed << " m/s, beyond max_speed " << g.max_speed
      << " m/s; its largest overlap is " << 100.0 * largest_overlap_fraction(fastest)
      << " % of its radius. " << cause(fastest);
  } else {
    m << "the kinetic energy of the DEM is that of all its mass moving at " << r.rms_speed
      << " m/s, beyond max_rms_speed " << g.max_rms_speed << " m/s (the fastest: " << where(fastest)
      << ", " << r.max_speed << " m/s): the bed is exploding. " << cause(fastest);
  }
  r.violation = m.str();
  return r;
}

}  // namespace vp::dem
