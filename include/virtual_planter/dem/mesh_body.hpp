// A rigid wall made of triangles, moved from outside (the MBD side): pose and twist in the
// world frame (m, rad, m/s, rad/s). Within a DEM step of dt the body is advanced by its twist:
//   p <- p + v dt,   q <- exp(omega dt / 2) q   (rotation by |omega| dt about omega)
// and the contact forces on it are accumulated as impulses, so that the force and the torque
// about the body origin averaged over a caller-given window are
//   F = (sum F_k dt) / (sum dt),   T = (sum (c_k - p) x F_k dt) / (sum dt).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "virtual_planter/dem/particle_store.hpp"
#include "virtual_planter/dem/triangle_mesh.hpp"

namespace vp::dem {

struct BodyWrench {
  Vec3 force = Vec3::Zero();   // N, world frame
  Vec3 torque = Vec3::Zero();  // N*m about the body origin, world frame
};

struct MeshBody {
  std::string name;
  TriangleMesh mesh;  // body frame
  int material = 0;
  Vec3 position = Vec3::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Vec3 velocity = Vec3::Zero();
  Vec3 omega = Vec3::Zero();
  std::vector<Vec3> world_vertices;     // current
  std::vector<Vec3> vertices_at_build;  // at the last neighbour-list build
  // m, how much farther than r_max + skin the body was from every particle at that build (the
  // distance between its bounding box and the particles' grid): it may move that much more
  // before its wall list can miss a contact (0 for a body among the particles).
  double slack = 0.0;
  Vec3 impulse = Vec3::Zero();          // N*s since the window began
  Vec3 angular_impulse = Vec3::Zero();  // N*m*s about the origin
  double window = 0.0;                  // s

  void update_world_vertices();
  void advance(double dt);
  // Largest vertex displacement since the last build, m.
  double max_displacement() const;
  // Velocity of the body's material point at world position x.
  Vec3 point_velocity(const Vec3& x) const { return velocity + omega.cross(x - position); }
  BodyWrench average_wrench() const;
};

}  // namespace vp::dem
