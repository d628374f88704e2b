// Structure-of-arrays storage of the spherical particles (SI units: m, m/s, rad/s, N, N*m, kg).
// Each quantity is one flat array indexed by the particle's current slot; slots are reordered
// by cell for locality (permute()), and `id` keeps each particle's permanent identity.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace vp::dem {

using Vec3 = Eigen::Vector3d;

struct ParticleStore {
  std::vector<Vec3> position;       // m
  std::vector<Vec3> velocity;       // m/s
  std::vector<Vec3> omega;          // rad/s
  std::vector<Vec3> force;          // N, contact forces of the current step
  std::vector<Vec3> torque;         // N*m
  std::vector<double> radius;       // m
  std::vector<double> mass;         // kg
  std::vector<double> inv_mass;     // 1/kg
  std::vector<double> inv_inertia;  // 1/(kg m^2), solid sphere: I = 2/5 m r^2 (clump
                                    // members: unused, their clump's inertia applies)
  std::vector<std::int32_t> material;
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> clump;  // owning clump (clump_store.hpp), -1 for a free sphere
  std::vector<Vec3> body_offset;    // m, member centre in the clump's body frame
  std::vector<std::uint8_t> awake;  // 0: asleep (sleep_settings.hpp), 1 otherwise
  std::vector<double> rest_time;    // s at rest so far (sleep_settings.hpp)
  std::vector<Vec3> rest_anchor;    // m, where that rest began

  std::size_t size() const { return position.size(); }
  // Appends a free sphere (clump -1).
  void push_back(const Vec3& x, const Vec3& v, const Vec3& w, double r, double m, int mat,
                 std::int64_t pid);
  // Keeps slots new_to_old[0..n) in that order (n <= size()); other particles are dropped.
  // On `threads` OpenMP threads (same result on any).
  void permute(const std::vector<std::int32_t>& new_to_old, int threads = 1);
};

}  // namespace vp::dem
