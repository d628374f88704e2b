#include "virtual_planter/dem/particle_store.hpp"

namespace vp::dem {

void ParticleStore::push_back(const Vec3& x, const Vec3& v, const Vec3& w, double r, double m,
                              int mat, std::int64_t pid) {
  position.push_back(x);
  velocity.push_back(v);
  omega.push_back(w);
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * r * r));
  material.push_back(mat);
  id.push_back(pid);
  clump.push_back(-1);
  body_offset.push_back(Vec3::Zero());
  awake.push_back(1);
  rest_time.push_back(0.0);
  rest_anchor.push_back(x);
}

namespace {
template <typename T>
void gather(std::vector<T>& a, const std::vector<std::int32_t>& new_to_old) {
  std::vector<T> out(new_to_old.size());
  for (std::size_t k = 0; k < new_to_old.size(); ++k) out[k] = a[new_to_old[k]];
  a.swap(out);
}
}  // namespace

void ParticleStore::permute(const std::vector<std::int32_t>& new_to_old) {
  gather(position, new_to_old);
  gather(velocity, new_to_old);
  gather(omega, new_to_old);
  gather(force, new_to_old);
  gather(torque, new_to_old);
  gather(radius, new_to_old);
  gather(mass, new_to_old);
  gather(inv_mass, new_to_old);
  gather(inv_inertia, new_to_old);
  gather(material, new_to_old);
  gather(id, new_to_old);
  gather(clump, new_to_old);
  gather(body_offset, new_to_old);
  gather(awake, new_to_old);
  gather(rest_time, new_to_old);
  gather(rest_anchor, new_to_old);
}

}  // namespace vp::dem
