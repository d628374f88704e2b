// Rigid multi-sphere clumps (seeds): one rigid body per clump, its member spheres stored as
// particles slaved to it (ParticleStore::clump, ::body_offset). SI units; world frame unless
// stated. Clumps keep their index for the whole run; a clump whose centre of mass leaves the
// domain is marked lost and its spheres are removed.
//
// Per step (velocity Verlet for the translation, angular momentum L in the world frame):
//   V += dt/2 (F/M + g),  L += dt/2 T,  X += dt V
//   w(q) = R(q) I^-1 R(q)^T L;  q_mid = exp(dt/2 w(q_n)) q_n;  q_n+1 = exp(dt w(q_mid)) q_n
//   members: x = X + R b,  v = V + w x (R b),  w_member = w
//   forces: F = sum f_m,  T = sum (x_m - X) x f_m + tau_m;  then V += dt/2 (F/M + g), L += dt/2 T
// (explicit midpoint rotation: second order; a torque-free body keeps L exactly and its energy
// to O(dt^2), see test_clump_dynamics).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "virtual_planter/dem/particle_store.hpp"

namespace vp::dem {

struct ClumpStore {
  std::vector<Vec3> position;                   // m, centre of mass
  std::vector<Eigen::Quaterniond> orientation;  // body (principal axes) to world
  std::vector<Vec3> velocity;                   // m/s
  std::vector<Vec3> angular_momentum;           // kg m^2/s, about the centre of mass
  std::vector<Vec3> force;                      // N, summed from the members
  std::vector<Vec3> torque;                     // N*m about the centre of mass
  std::vector<double> mass;                     // kg
  std::vector<Vec3> inertia;                    // kg m^2, principal moments (body frame)
  std::vector<char> alive;                      // 0: left the domain, or retired
  std::vector<char> awake;                      // 0: asleep (sleep_settings.hpp)
  std::vector<double> rest_time;                // s at rest so far
  // Member particle slots of each clump (CSR), rebuilt whenever particles are reordered.
  std::vector<std::int64_t> member_offset;
  std::vector<std::int32_t> member;

  std::size_t size() const { return position.size(); }
  // Angular velocity w = R I^-1 R^T L of clump c at orientation q, rad/s.
  Vec3 omega(std::size_t c, const Eigen::Quaterniond& q) const {
    const Eigen::Matrix3d r = q.toRotationMatrix();
    return r * (r.transpose() * angular_momentum[c]).cwiseQuotient(inertia[c]);
  }
};

}  // namespace vp::dem
