// Rigid clumps in the engine (clump_store.hpp): a torque-free tumbling clump keeps its angular
// momentum exactly and its kinetic energy to the integrator's order (Euler's equations: both
// are invariants of free rigid-body rotation); its spheres stay rigidly placed; a clump dropped
// on a plate comes to rest with the plate carrying its weight; spheres of one clump never
// collide with each other.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "virtual_planter/dem/dem_error.hpp"
#include "virtual_planter/dem/simulation.hpp"

using vp::dem::Simulation;
using vp::dem::Vec3;

namespace {

vp::dem::MaterialTable grain_table(double restitution) {
  vp::dem::MaterialTable t;
  const int a = t.add_material(vp::dem::material_from_shear_modulus("maize", 1200.0, 1.4e7, 0.4));
  vp::dem::MaterialPair p;
  p.restitution = restitution;
  p.static_friction = 0.5;
  p.rolling_friction = 0.05;
  t.set_pair(a, a, p);
  return t;
}

// An L-shaped clump of three touching (not overlapping) spheres: exact mass properties from
// 2/5 m r^2 per sphere and the parallel-axis theorem, then principal axes.
struct Clump {
  std::vector<Vec3> offsets;
  std::vector<double> radii;
  double mass = 0.0;
  Vec3 inertia;
};

Clump l_shape(double r, double density) {
  const std::vector<Vec3> centres = {{0, 0, 0}, {2 * r, 0, 0}, {0, 2 * r, 0}};
  const double ms = density * 4.0 / 3.0 * M_PI * r * r * r;
  Clump c;
  c.mass = 3 * ms;
  Vec3 com = Vec3::Zero();
  for (const Vec3& x : centres) com += x / 3.0;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (const Vec3& x : centres) {
    const Vec3 d = x - com;
    inertia += ms * (0.4 * r * r * Eigen::Matrix3d::Identity() +
                     (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) *= -1.0;
  c.inertia = eig.eigenvalues();
  for (const Vec3& x : centres) {
    c.offsets.push_back(axes.transpose() * (x - com));
    c.radii.push_back(r);
  }
  return c;
}

double kinetic_energy(const Simulation& sim, int c) {
  const auto& cl = sim.clumps();
  const Vec3 w = cl.omega(c, cl.orientation[c]);
  return 0.5 * cl.mass[c] * cl.velocity[c].squaredNorm() + 0.5 * w.dot(cl.angular_momentum[c]);
}

}  // namespace

TEST(ClumpDynamics, TorqueFreeTumblingKeepsMomentumAndEnergy) {
  vp::dem::SimulationSettings s;
  s.domain_min = Vec3(-1, -1, -1);
  s.domain_max = Vec3(1, 1, 1);
  s.gravity = Vec3::Zero();
  s.time_step = 1e-5;
  Simulation sim(grain_table(0.5), s);
  const Clump c = l_shape(0.004, 1200.0);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
  // Spin mostly about the intermediate axis plus a little about the others: it tumbles.
  const int id = sim.add_clump(c.offsets, c.radii, c.mass, c.inertia, 0, Vec3(0.1, 0, 0), q,
                               Vec3(0.01, 0, 0), Vec3(20, 3, -2));
  const Vec3 l0 = sim.clumps().angular_momentum[id];
  const double e0 = kinetic_energy(sim, id);
  const double d01 = (c.offsets[0] - c.offsets[1]).norm();
  auto slot_of = [&](std::int64_t pid) {
    const auto& ids = sim.particles().id;
    return std::size_t(std::find(ids.begin(), ids.end(), pid) - ids.begin());
  };
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    sim.step(1000);
    EXPECT_EQ(sim.clumps().angular_momentum[id], l0);  // no torque: exactly unchanged
    worst = std::max(worst, std::abs(kinetic_energy(sim, id) / e0 - 1.0));
    const auto& p = sim.particles();
    ASSERT_EQ(p.size(), 3u);
    EXPECT_NEAR((p.position[slot_of(0)] - p.position[slot_of(1)]).norm(), d01, 1e-12);
  }
  // 1 s of tumbling at ~20 rad/s (about 3 turns) with dt = 1e-5 s.
  EXPECT_LT(worst, 1e-6);
  EXPECT_NEAR(sim.clumps().position[id].x(), 0.1 + 0.01 * sim.time(), 1e-12);
  // The orientation really changed (it tumbled), and its members follow it.
  EXPECT_LT(std::abs(sim.clumps().orientation[id].dot(q)), 0.999);
}

TEST(ClumpDynamics, DroppedClumpRestsOnPlateWithItsWeight) {
  vp::dem::SimulationSettings s;
  s.domain_min = Vec3(-0.05, -0.05, -0.01);
  s.domain_max = Vec3(0.05, 0.05, 0.1);
  s.time_step = 2e-6;
  Simulation sim(grain_table(0.3), s);
  vp::dem::TriangleMesh plate;
  plate.vertices = {{-0.05, -0.05, 0}, {0.05, -0.05, 0}, {0.05, 0.05, 0}, {-0.05, 0.05, 0}};
  plate.triangles = {{0, 1, 2}, {0, 2, 3}};
  const int body = sim.add_mesh_body("plate", plate, 0);
  const Clump c = l_shape(0.004, 1200.0);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Vec3(1, 1, 0).normalized()));
  sim.add_clump(c.offsets, c.radii, c.mass, c.inertia, 0, Vec3(0, 0, 0.02), q);
  sim.step(150000);  // 0.3 s: falls, bounces, settles
  const auto& cl = sim.clumps();
  EXPECT_LT(cl.velocity[0].norm(), 1e-4);
  EXPECT_LT(cl.omega(0, cl.orientation[0]).norm(), 1e-2);
  sim.begin_wrench_window();
  sim.step(5000);
  const double weight = c.mass * 9.81;
  EXPECT_NEAR(sim.body_wrench(body).force.z(), -weight, 0.01 * weight);
  // At rest on the plate: the lowest sphere touches it.
  double lowest = 1.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    lowest = std::min(lowest, sim.particles().position[i].z() - sim.particles().radius[i]);
  EXPECT_LT(lowest, 0.0);
  EXPECT_GT(lowest, -1e-4);
}

TEST(ClumpDynamics, BadClumpsAreRejected) {
  vp::dem::SimulationSettings s;
  Simulation sim(grain_table(0.5), s);
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  auto message = [&](auto f) -> std::string {
    try {
      f();
    } catch (const vp::dem::DemError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_NE(message([&] {
              sim.add_clump({}, {}, 1.0, Vec3(1, 1, 1), 0, Vec3::Zero(), q);
            }).find("at least one sphere"),
            std::string::npos);
  EXPECT_NE(message([&] {
              sim.add_clump({Vec3::Zero()}, {0.001}, 0.0, Vec3(1, 1, 1), 0, Vec3::Zero(), q);
            }).find("clump mass 0 kg must be in (0, inf)"),
            std::string::npos);
  EXPECT_NE(message([&] {
              sim.add_clump({Vec3::Zero()}, {-0.001}, 1.0, Vec3(1, 1, 1), 0, Vec3::Zero(), q);
            }).find("radius -0.001 m must be in (0, inf)"),
            std::string::npos);
  EXPECT_NE(message([&] {
              sim.add_clump({Vec3::Zero()}, {0.001}, 1.0, Vec3(1, 0, 1), 0, Vec3::Zero(), q);
            }).find("moments of inertia"),
            std::string::npos);
}

// Rolling resistance on a clump member uses the clump's inertia about the rolling axis. A
// vertical dumbbell (two spheres r = 4 mm, centres 10 mm either side of the centre of mass, so
// I about a horizontal axis is 2 (2/5 m_s r^2 + m_s d^2), 17 times 2/5 M r^2) stands with its
// lower sphere on a plate, and then on a heavy free sphere, spinning at w0 = 0.01 rad/s about
// the horizontal y axis; no gravity, no sliding friction, rolling friction large enough that
// the constant directional torque is capped at I |w| / dt, the torque that stops the relative
// rotation in one step (contact_law.hpp). Velocity Verlet with that torque halves w at the
// first half kick, leaves w0/4 after one step and 0 after two, never reversing it. With the
// sphere's 2/5 M r^2 in the cap (17 times too small) w would still be about 0.94 w0.
TEST(ClumpDynamics, RollingCapUsesTheClumpInertia) {
  const double r = 0.004, d = 0.010, density = 1200.0, w0 = 0.01, delta = 1e-5;
  const double ms = density * 4.0 / 3.0 * M_PI * r * r * r;
  const double ix = 2 * 0.4 * ms * r * r, iy = 2 * (0.4 * ms * r * r + ms * d * d);
  for (const bool on_sphere : {false, true}) {
    vp::dem::MaterialTable t;
    const int maize =
        t.add_material(vp::dem::material_from_shear_modulus("maize", density, 1.4e7, 0.4));
    const int heavy =
        t.add_material(vp::dem::material_from_shear_modulus("heavy", 1e6, 1.4e7, 0.4));
    vp::dem::MaterialPair p;
    p.restitution = 0.5;
    p.static_friction = 0.0;
    p.rolling_friction = 1.0;
    for (int a : {maize, heavy})
      for (int b : {maize, heavy}) t.set_pair(a, b, p);
    vp::dem::SimulationSettings s;
    s.domain_min = Vec3(-0.05, -0.05, -0.05);
    s.domain_max = Vec3(0.05, 0.05, 0.1);
    s.gravity = Vec3::Zero();
    s.time_step = 1e-5;
    Simulation sim(t, s);
    if (on_sphere) {
      const double big = 0.02;
      sim.add_sphere(Vec3(0, 0, -big), big, heavy);
    } else {
      vp::dem::TriangleMesh plate;
      plate.vertices = {{-0.05, -0.05, 0}, {0.05, -0.05, 0}, {0.05, 0.05, 0}, {-0.05, 0.05, 0}};
      plate.triangles = {{0, 1, 2}, {0, 2, 3}};
      sim.add_mesh_body("plate", plate, heavy);
    }
    // Body x (the dumbbell's axis) turned onto world z.
    const Eigen::Quaterniond q(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitY()));
    const int c = sim.add_clump({Vec3(-d, 0, 0), Vec3(d, 0, 0)}, {r, r}, 2 * ms, Vec3(ix, iy, iy),
                                maize, Vec3(0, 0, r - delta + d), q, Vec3::Zero(), Vec3(0, w0, 0));
    const auto& cl = sim.clumps();
    sim.step(1);
    EXPECT_NEAR(cl.omega(c, cl.orientation[c]).y(), w0 / 4, 1e-4 * w0)
        << (on_sphere ? "on the sphere" : "on the plate");
    sim.step(1);
    EXPECT_NEAR(cl.omega(c, cl.orientation[c]).y(), 0.0, 1e-4 * w0)
        << (on_sphere ? "on the sphere" : "on the plate");
  }
}
