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
void gather(std::vector<T>& a, const std::vector<std::int32_t>& new_to_old, int threads) {
  const std::int64_t n = std::int64_t(new_to_old.size());
  std::vector<T> out(n);
#pragma omp parallel for schedule(static) num_threads(threads) if (n >= 4096)
  for (std::int64_t k = 0; k < n; ++k) out[k] = a[new_to_old[k]];
  a.swap(out);
}
}  // namespace

void ParticleStore::permute(const std::vector<std::int32_t>& new_to_old, int threads) {
  gather(position, new_to_old, threads);
  gather(velocity, new_to_old, threads);
  gather(omega, new_to_old, threads);
  gather(force, new_to_old, threads);
  gather(torque, new_to_old, threads);
  gather(radius, new_to_old, threads);
  gather(mass, new_to_old, threads);
  gather(inv_mass, new_to_old, threads);
  gather(inv_inertia, new_to_old, threads);
  gather(material, new_to_old, threads);
  gather(id, new_to_old, threads);
  gather(clump, new_to_old, threads);
  gather(body_offset, new_to_old, threads);
  gather(awake, new_to_old, threads);
  gather(rest_time, new_to_old, threads);
  gather(rest_anchor, new_to_old, threads);
}

}  // namespace vp::dem
