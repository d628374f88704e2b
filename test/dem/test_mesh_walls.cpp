// Mesh walls of the DEM engine against theory: the force of a sphere on a flat or convex
// triangulated surface is continuous across shared edges and vertices (one contact there, the
// Hertz force of that single contact), while at a concave corner of one body (a V-groove, an
// inside corner) the sphere feels each face it penetrates with that face's normal; the
// tangential history follows a sphere rolling across a shared edge; the impulse and angular
// impulse reported for a moving body balance the momentum given to the particles; a moving
// wall drags a sphere by friction (mu g while sliding, 2/7 of the belt speed when rolling),
// a spinning one through its velocity w x r at the contact point; and the pose of a body
// (rotation and translation) is the one the contacts see.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "virtual_planter/dem/closest_point_triangle.hpp"
#include "virtual_planter/dem/dem_error.hpp"
#include "virtual_planter/dem/simulation.hpp"

#include "material_builders.hpp"

namespace {

using vp::dem::Material;
using vp::dem::MaterialPair;
using vp::dem::MaterialTable;
using vp::dem::ParticleStore;
using vp::dem::Simulation;
using vp::dem::SimulationSettings;
using vp::dem::TriangleMesh;
using vp::dem::Vec3;

constexpr double kPi = 3.14159265358979323846;

// ---- helpers ----

using vp::test::make_material;
using vp::test::make_pair;
using vp::test::one_material;

// Hertz effective modulus: 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b.
double effective_modulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}

// Elastic Hertz force (4/3) E* sqrt(R*) delta^1.5.
double hertz(double e_star, double r_star, double delta) {
  return 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(delta, 1.5);
}

// Hertz overlap of a sphere on a wall under load f: delta = (f / ((4/3) E* sqrt(r)))^(2/3).
double hertz_overlap(double e_star, double r, double f) {
  return std::pow(f / (4.0 / 3.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
}

// Current slot of the particle with permanent id `id` (slots are re-sorted at rebuilds).
int slot_of(const ParticleStore& p, std::int64_t id) {
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.id[k] == id) return int(k);
  ADD_FAILURE() << "particle id " << id << " not found";
  return 0;
}

// Settings for a box [lo, hi] (m), time step dt (s), gravity (m/s^2; none by default).
SimulationSettings box_settings(const Vec3& lo, const Vec3& hi, double dt,
                                const Vec3& gravity = Vec3::Zero()) {
  SimulationSettings s;
  s.domain_min = lo;
  s.domain_max = hi;
  s.gravity = gravity;
  s.time_step = dt;
  s.skin = 1e-3;
  return s;
}

// ---- 1. continuity across shared edges ----

// A heavy elastic (e = 1, mu = 0) sphere slides at constant speed over a flat square made of
// two triangles, across their shared diagonal, pressed in by delta ~ 1e-4 m. At every step the
// force on the particle is the single Hertz force of its actual overlap, along +z, and the
// body's one-step wrench is its negation (torque about the body origin = contact point x F).
TEST(MeshWalls, SharedEdgeForceIsContinuous) {
  const double r = 0.005, delta0 = 1e-4, L = 0.1, dt = 1e-5;
  // Density 1e7 kg/m^3 keeps the normal motion small: a = F/m ~ 0.1 m/s^2.
  const Material mat = make_material("heavy", 1e7, 1e7, 0.3);
  const double e_star = effective_modulus(mat, mat);
  Simulation sim(one_material(mat, make_pair(1.0, 0.0)),
                 box_settings(Vec3(-0.01, -0.01, -0.05), Vec3(0.11, 0.11, 0.05), dt));
  // Triangles (0,0)-(L,0)-(L,L) (below the diagonal y = x) and (0,0)-(L,L)-(0,L) (above).
  const int body =
      sim.add_mesh_body("square", vp::dem::rectangle_mesh(Vec3::Zero(), {L, 0, 0}, {0, L, 0}), 0);
  const double y0 = 0.05;
  const std::int64_t id = sim.add_sphere(Vec3(0.045, y0, r - delta0), r, 0, Vec3(1.0, 0.0, 0.0));
  int below = 0, above = 0;
  double f_min = 1e300, f_max = 0.0, max_dev = 0.0;
  for (int k = 0; k < 1000; ++k) {
    sim.begin_wrench_window();
    sim.step(1);
    const ParticleStore& p = sim.particles();
    const int i = slot_of(p, id);
    const Vec3 x = p.position[i], f = p.force[i];
    const double expected = hertz(e_star, r, r - x.z());
    ASSERT_NEAR(f.z(), expected, 1e-9 * expected) << "step " << k << " x " << x.x();
    ASSERT_LE(f.head<2>().norm(), 1e-12 * expected) << "step " << k;
    EXPECT_NEAR(p.velocity[i].x(), 1.0, 1e-12);
    const vp::dem::BodyWrench w = sim.body_wrench(body);
    ASSERT_LE((w.force + f).norm(), 1e-12 * expected) << "step " << k;
    const Vec3 torque = Vec3(x.x(), x.y(), 0.0).cross(-f);  // body origin at 0
    ASSERT_LE((w.torque - torque).norm(), 1e-9 * torque.norm()) << "step " << k;
    max_dev = std::max(max_dev, std::abs(f.z() - expected) / expected);
    (x.x() < x.y() ? above : below) += 1;
    f_min = std::min(f_min, f.z());
    f_max = std::max(f_max, f.z());
  }
  EXPECT_GT(below, 100);
  EXPECT_GT(above, 100);
  EXPECT_GT(sim.neighbor_builds(), 2);
  // The overlap changes by the slow normal drift only (no jump): a few percent.
  EXPECT_LT(f_max / f_min, 1.2) << f_min << " " << f_max;
  RecordProperty("sliding_max_relative_deviation_from_hertz", testing::PrintToString(max_dev));

  // Spheres at rest at the same height over the lower triangle, the upper triangle and two
  // points of the shared edge (one being its midpoint) get the same force.
  Simulation sim2(one_material(mat, make_pair(1.0, 0.0)),
                  box_settings(Vec3(-0.01, -0.01, -0.05), Vec3(0.11, 0.11, 0.05), dt));
  const int body2 =
      sim2.add_mesh_body("square", vp::dem::rectangle_mesh(Vec3::Zero(), {L, 0, 0}, {0, L, 0}), 0);
  const std::vector<Vec3> where = {
      {0.07, 0.03, 0}, {0.03, 0.07, 0}, {0.05, 0.05, 0}, {0.025, 0.025, 0}};
  std::vector<std::int64_t> ids;
  for (const Vec3& c : where) ids.push_back(sim2.add_sphere(c + Vec3(0, 0, r - delta0), r, 0));
  sim2.begin_wrench_window();
  sim2.step(1);
  const ParticleStore& p = sim2.particles();
  const Vec3 f_ref = p.force[slot_of(p, ids[0])];
  const double expected = hertz(e_star, r, r - p.position[slot_of(p, ids[0])].z());
  EXPECT_NEAR(f_ref.z(), expected, 1e-9 * expected);
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const Vec3 f = p.force[slot_of(p, ids[k])];
    EXPECT_LE((f - f_ref).norm(), 1e-9 * f_ref.norm())
        << "sphere " << k << " at " << where[k].x() << ", " << where[k].y();
    sum += f;
  }
  EXPECT_LE((sim2.body_wrench(body2).force + sum).norm(), 1e-12 * sum.norm());
}

// An open, inconsistently wound plate is a legal wall (docs/robustness.md): the square of
// two triangles with the second one flipped (facing -z while the first faces +z), spheres at
// the same overlap above and below each triangle. Every sphere gets the same Hertz force, away
// from the plate on its own side: the contact normal is the direction from the closest point to
// the centre, not the triangles' winding, so a thin plate needs no closed or oriented mesh.
TEST(MeshWalls, OpenInconsistentlyWoundPlateIsTwoSided) {
  const double r = 0.005, delta0 = 1e-4, L = 0.1, dt = 1e-5;
  const Material mat = make_material("heavy", 1e7, 1e7, 0.3);
  const double e_star = effective_modulus(mat, mat);
  Simulation sim(one_material(mat, make_pair(1.0, 0.0)),
                 box_settings(Vec3(-0.01, -0.01, -0.05), Vec3(0.11, 0.11, 0.05), dt));
  TriangleMesh plate = vp::dem::rectangle_mesh(Vec3::Zero(), {L, 0, 0}, {0, L, 0});
  std::swap(plate.triangles[1][1], plate.triangles[1][2]);
  const int body = sim.add_mesh_body("plate", plate, 0);
  // Over the first triangle (below the diagonal y = x) and the flipped one (above it), the
  // spheres below the plate 18 mm beside those above it (not touching each other).
  const std::vector<Vec3> above = {{0.07, 0.03, 0}, {0.03, 0.07, 0}};
  const std::vector<Vec3> below = {{0.085, 0.02, 0}, {0.02, 0.085, 0}};
  std::vector<std::int64_t> up, down;
  for (std::size_t k = 0; k < above.size(); ++k) {
    up.push_back(sim.add_sphere(above[k] + Vec3(0, 0, r - delta0), r, 0));
    down.push_back(sim.add_sphere(below[k] - Vec3(0, 0, r - delta0), r, 0));
  }
  sim.begin_wrench_window();
  sim.step(1);
  const ParticleStore& p = sim.particles();
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = 0; k < above.size(); ++k)
    for (const std::int64_t id : {up[k], down[k]}) {
      const int i = slot_of(p, id);
      const double side = p.position[i].z() > 0 ? 1.0 : -1.0;
      const double expected = hertz(e_star, r, r - std::abs(p.position[i].z()));
      EXPECT_NEAR(side * p.force[i].z(), expected, 1e-9 * expected)
          << "sphere " << id << " at " << p.position[i].transpose();
      EXPECT_LE(p.force[i].head<2>().norm(), 1e-12 * expected);
      sum += p.force[i];
    }
  EXPECT_LE(sum.norm(), 1e-9 * hertz(e_star, r, delta0));
  EXPECT_LE(sim.body_wrench(body).force.norm(), 1e-9 * hertz(e_star, r, delta0));
}

// A convex roof ridge (two faces of slope s meeting along the y axis at z = 0, each face two
// triangles) and a row of spheres, one per x offset across the ridge, all at height zc above
// the ridge line. Over the faces the distance is the plane distance (s |x| + z)/sqrt(1 + s^2)
// and the normal the face normal; within |x| <= s z (the ridge's Voronoi wedge) the nearest
// point is the ridge itself, distance sqrt(x^2 + z^2). The force equals Hertz of r - distance
// along that direction, a continuous function of x: no jump and no doubling on the ridge.
TEST(MeshWalls, ConvexRidgeForceIsContinuous) {
  const double r = 0.005, delta0 = 2e-4, s = 0.1, a = 0.02, dt = 1e-5;
  const double zc = r - delta0;
  const Material mat = make_material("heavy", 1e7, 1e7, 0.3);
  const double e_star = effective_modulus(mat, mat);
  const int n = 41;
  const double spacing = 3 * r, length = (n + 1) * spacing;
  Simulation sim(one_material(mat, make_pair(1.0, 0.0)),
                 box_settings(Vec3(-0.03, -0.01, -0.02), Vec3(0.03, length + 0.01, 0.02), dt));
  TriangleMesh roof;
  roof.vertices = {{-a, 0, -s * a},      {0, 0, 0},      {a, 0, -s * a},
                   {-a, length, -s * a}, {0, length, 0}, {a, length, -s * a}};
  roof.triangles = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
  sim.add_mesh_body("roof", roof, 0);
  const double x_max = 2e-3;  // out of contact at |x| = (r sqrt(1 + s^2) - zc) / s = 2.25 mm
  std::vector<double> xs;
  std::vector<std::int64_t> ids;
  for (int k = 0; k < n; ++k) {
    xs.push_back(-x_max + 2.0 * x_max * k / (n - 1));
    ids.push_back(sim.add_sphere(Vec3(xs.back(), (k + 1) * spacing, zc), r, 0));
  }
  sim.step(1);
  const ParticleStore& p = sim.particles();
  const double root = std::sqrt(1.0 + s * s);
  std::vector<double> mag(n), top(n);
  int on_ridge = 0;
  for (int k = 0; k < n; ++k) {
    const int i = slot_of(p, ids[k]);
    const Vec3 x = p.position[i], f = p.force[i];
    double dist;
    Vec3 normal;
    if (std::abs(x.x()) <= s * x.z()) {
      dist = std::hypot(x.x(), x.z());
      normal = Vec3(x.x(), 0.0, x.z()) / dist;
      ++on_ridge;
    } else {
      const double sign = x.x() > 0 ? 1.0 : -1.0;
      dist = (s * std::abs(x.x()) + x.z()) / root;
      normal = Vec3(sign * s, 0.0, 1.0) / root;
    }
    const double expected = hertz(e_star, r, r - dist);
    EXPECT_LE((f - expected * normal).norm(), 1e-9 * expected)
        << "x " << x.x() << ": force " << f.transpose() << ", expected " << expected << " along "
        << normal.transpose();
    mag[k] = f.norm();
    top[k] = hertz(e_star, r, r - x.z());  // the force of a single contact at this height
  }
  EXPECT_GE(on_ridge, 5);
  // Symmetric offsets give the same magnitude; neighbours differ by the smooth slope only.
  for (int k = 0; k < n; ++k) EXPECT_NEAR(mag[k], mag[n - 1 - k], 1e-9 * mag[k]) << "k " << k;
  const double f_top = top[n / 2];
  EXPECT_NEAR(mag[n / 2], f_top, 1e-9 * f_top);  // on the ridge: one contact, not two
  RecordProperty("ridge_force_ratio", testing::PrintToString(mag[n / 2] / f_top));
  for (int k = 0; k + 1 < n; ++k)
    EXPECT_LT(std::abs(mag[k + 1] - mag[k]), 0.2 * f_top)
        << "between x " << xs[k] << " and " << xs[k + 1];
}

// ---- 2. shared vertex ----

// A flat fan of n = 4, 6, 8 triangles around a vertex at the origin; a sphere exactly above the
// vertex, one above the middle of a shared spoke edge and one over a face, all pressed in by
// delta. Sphere and wall have different materials; each sphere feels the single Hertz force
// (4/3) E* sqrt(r) delta^1.5 (R* = r for a wall), not n or 2 times it.
TEST(MeshWalls, VertexContactNotCountedTwice) {
  const double r = 0.005, delta0 = 1e-4, ring = 0.05, dt = 1e-5;
  const Material ball = make_material("ball", 1e7, 2e7, 0.25);
  const Material wall = make_material("wall", 7800, 2e11, 0.3);
  const double e_star = effective_modulus(ball, wall);
  for (int n : {4, 6, 8}) {
    SCOPED_TRACE("fan of " + std::to_string(n) + " triangles");
    MaterialTable t;
    const int mb = t.add_material(ball), mw = t.add_material(wall);
    t.set_pair(mb, mb, make_pair(0.5, 0.5));
    t.set_pair(mw, mw, make_pair(0.5, 0.5));
    t.set_pair(mb, mw, make_pair(1.0, 0.5));
    Simulation sim(t, box_settings(Vec3(-0.06, -0.06, -0.02), Vec3(0.06, 0.06, 0.02), dt));
    TriangleMesh fan;
    fan.vertices.push_back(Vec3::Zero());
    for (int k = 0; k < n; ++k)
      fan.vertices.push_back(ring *
                             Vec3(std::cos(2 * kPi * k / n), std::sin(2 * kPi * k / n), 0.0));
    for (int k = 0; k < n; ++k) fan.triangles.push_back({0, 1 + k, 1 + (k + 1) % n});
    const int body = sim.add_mesh_body("fan", fan, mw);
    const double half = kPi / n;  // bisector of the first triangle
    const std::vector<Vec3> where = {Vec3::Zero(), Vec3(0.02, 0, 0),
                                     0.035 * Vec3(std::cos(half), std::sin(half), 0.0)};
    std::vector<std::int64_t> ids;
    for (const Vec3& c : where) ids.push_back(sim.add_sphere(c + Vec3(0, 0, r - delta0), r, mb));
    sim.begin_wrench_window();
    sim.step(1);
    const ParticleStore& p = sim.particles();
    Vec3 sum = Vec3::Zero();
    const char* names[] = {"vertex", "edge", "face"};
    for (int k = 0; k < 3; ++k) {
      const int i = slot_of(p, ids[k]);
      const Vec3 f = p.force[i];
      const double expected = hertz(e_star, r, r - p.position[i].z());
      EXPECT_NEAR(f.z(), expected, 1e-9 * expected) << names[k] << ": ratio " << f.z() / expected;
      EXPECT_LE(f.head<2>().norm(), 1e-12 * expected) << names[k];
      RecordProperty(std::string("fan") + std::to_string(n) + "_" + names[k] + "_ratio",
                     testing::PrintToString(f.z() / expected));
      sum += f;
    }
    EXPECT_LE((sim.body_wrench(body).force + sum).norm(), 1e-12 * sum.norm());
  }
}

// ---- 3. impulse of a moving body ----

// No gravity; 75 spheres at rest in free space (three jittered layers, off the axis), hit by a
// piston plate moved with set_body_state every step at (0.5, 0, 0.1) m/s (the z component makes
// friction act), then pulled back so that nothing touches it at the end. Only the piston
// touches particles from outside, so its impulse sum F_k dt equals minus the particles' change
// of linear momentum, and its angular impulse about the world origin sum (T_k + p_k x F_k) dt
// (T_k about the body origin p_k) equals minus their change of angular momentum
// sum m x x v + I w (velocity Verlet conserves both exactly when the end forces vanish).
TEST(MeshWalls, PistonImpulseEqualsMomentumGiven) {
  const double r = 0.003, dt = 2e-5, w = 0.06;
  const Material mat = make_material("grain", 2500, 1e7, 0.3);
  Simulation sim(one_material(mat, make_pair(0.5, 0.5, 0.05)),
                 box_settings(Vec3(-0.05, -0.1, -0.1), Vec3(0.25, 0.1, 0.1), dt));
  // The plate lies at x = 0.01 in the body frame, the body origin at (-0.01, 0.005, 0).
  const Vec3 p0(-0.01, 0.005, 0.0);
  const int piston = sim.add_mesh_body(
      "piston", vp::dem::rectangle_mesh(Vec3(0.01, -w, -w), {0, 2 * w, 0}, {0, 0, 2 * w}), 0);
  std::uint64_t seed = 12345;
  auto jitter = [&seed]() {  // uniform in [-0.5, 0.5) mm, reproducible (LCG)
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double(seed >> 11) / 9007199254740992.0 - 0.5) * 1e-3;
  };
  for (int layer = 0; layer < 3; ++layer)
    for (int iy = 0; iy < 5; ++iy)
      for (int iz = 0; iz < 5; ++iz)
        sim.add_sphere(Vec3(0.01 + 0.008 * layer + jitter(), 0.02 + 0.008 * iy + jitter(),
                            0.01 + 0.008 * iz + jitter()),
                       r, 0);
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Vec3 pos = p0;
  Vec3 impulse = Vec3::Zero(), angular = Vec3::Zero();
  double max_force = 0.0;
  const int push = 2000, back = 500;  // 40 ms at 0.5 m/s, then 10 ms at -2 m/s
  for (int k = 0; k < push + back; ++k) {
    const Vec3 v = k < push ? Vec3(0.5, 0.0, 0.1) : Vec3(-2.0, 0.0, 0.0);
    sim.set_body_state(piston, pos, q, v, Vec3::Zero());
    sim.begin_wrench_window();
    sim.step(1);
    pos += v * dt;
    const vp::dem::BodyWrench wr = sim.body_wrench(piston);
    const Vec3 pk = sim.bodies()[piston].position;  // where the forces were evaluated
    ASSERT_LE((pk - pos).norm(), 1e-15);
    impulse += wr.force * dt;
    angular += (wr.torque + pk.cross(wr.force)) * dt;
    max_force = std::max(max_force, wr.force.norm());
    // Every triangle a sphere touches is among its wall candidates, also between the rebuilds
    // of the wall list alone that the moving piston causes.
    const ParticleStore& ps = sim.particles();
    const vp::dem::MeshBody& body = sim.bodies()[piston];
    const vp::dem::WallContactList& wl = sim.wall_contacts();
    for (std::size_t i = 0; i < ps.size(); ++i)
      for (std::size_t t = 0; t < body.mesh.triangles.size(); ++t) {
        const auto& tri = body.mesh.triangles[t];
        const Vec3 c = vp::dem::closest_point_on_triangle(
                           ps.position[i], body.world_vertices[tri[0]], body.world_vertices[tri[1]],
                           body.world_vertices[tri[2]])
                           .point;
        if ((c - ps.position[i]).norm() >= ps.radius[i]) continue;
        bool listed = false;
        for (const auto& g : wl.groups)
          if (g.particle == int(i))
            for (std::int64_t e = g.first; e < g.last; ++e) listed |= wl.triangles[e] == int(t);
        ASSERT_TRUE(listed) << "sphere " << i << " touches triangle " << t << " unlisted, step "
                            << k;
      }
    if (k == push + back - 1) {
      EXPECT_EQ(wr.force.norm(), 0.0) << "piston still in contact";
    }
  }
  EXPECT_GT(max_force, 0.0);
  EXPECT_GE(sim.wall_builds(), 2) << "the piston's motion alone rebuilds the wall list";
  const ParticleStore& p = sim.particles();
  ASSERT_EQ(p.size(), 75u);
  Vec3 momentum = Vec3::Zero(), ang_momentum = Vec3::Zero();
  double spin = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    momentum += p.mass[i] * p.velocity[i];
    ang_momentum += p.mass[i] * p.position[i].cross(p.velocity[i]) + p.omega[i] / p.inv_inertia[i];
    spin += p.omega[i].norm();
  }
  EXPECT_GT(spin, 0.0);  // friction acted
  EXPECT_GT(momentum.x(), 0.0);
  EXPECT_LE((impulse + momentum).norm(), 1e-6 * momentum.norm())
      << "piston impulse " << impulse.transpose() << ", particle momentum " << momentum.transpose();
  EXPECT_LE((angular + ang_momentum).norm(), 1e-6 * ang_momentum.norm())
      << "piston angular impulse " << angular.transpose() << ", particle angular momentum "
      << ang_momentum.transpose();
  EXPECT_GT(std::abs(impulse.z()), 1e-3 * std::abs(impulse.x()));  // friction along z
  RecordProperty("linear_relative_error",
                 testing::PrintToString((impulse + momentum).norm() / momentum.norm()));
  RecordProperty("angular_relative_error",
                 testing::PrintToString((angular + ang_momentum).norm() / ang_momentum.norm()));
  RecordProperty("momentum", std::to_string(momentum.x()) + " " + std::to_string(momentum.y()) +
                                 " " + std::to_string(momentum.z()));
}

// ---- 4. moving wall velocity in the contact ----

// A sphere settled on a horizontal plate that then moves at V along x (mu = 0.5, e = 0.5, no
// rolling friction). While it slides the sphere accelerates at mu g; the slip ends after
// 2 V / (7 mu g), and angular momentum about the contact line gives the rolling speed
// v = 2/7 V with the contact point moving with the belt: v - r w_y = V.
TEST(MeshWalls, MovingWallVelocityEntersContact) {
  const double r = 0.005, dt = 1e-5, mu = 0.5, g = 9.81, V = 0.1;
  const Material mat = make_material("grain", 2500, 1e7, 0.3);
  const SimulationSettings s =
      box_settings(Vec3(-0.15, -0.1, -0.05), Vec3(0.15, 0.1, 0.05), dt, Vec3(0, 0, -g));
  Simulation sim(one_material(mat, make_pair(0.5, mu)), s);
  const int belt = sim.add_mesh_body(
      "belt", vp::dem::rectangle_mesh(Vec3(-0.1, -0.05, 0), {0.2, 0, 0}, {0, 0.1, 0}), 0);
  const double mass = mat.density * 4.0 / 3.0 * kPi * r * r * r;
  const double delta_eq = hertz_overlap(effective_modulus(mat, mat), r, mass * g);
  const std::int64_t id = sim.add_sphere(Vec3(0, 0, r - delta_eq), r, 0);
  sim.step(1000);  // settle
  {
    const ParticleStore& p = sim.particles();
    ASSERT_LT(p.velocity[slot_of(p, id)].norm(), 1e-4);
  }
  sim.set_body_state(belt, sim.bodies()[belt].position, Eigen::Quaterniond::Identity(),
                     Vec3(V, 0, 0), Vec3::Zero());
  auto vx = [&]() {
    const ParticleStore& p = sim.particles();
    return p.velocity[slot_of(p, id)].x();
  };
  sim.step(100);  // 1 ms
  const double v1 = vx();
  sim.step(200);  // 3 ms (sliding lasts 2 V / (7 mu g) = 5.8 ms)
  const double v3 = vx();
  const double accel = (v3 - v1) / (200 * dt);
  EXPECT_NEAR(accel, mu * g, 0.02 * mu * g) << "sliding acceleration";
  sim.step(3500);  // 38 ms
  double v_sum = 0.0, slip_sum = 0.0;
  const int samples = 500;
  for (int k = 0; k < samples; ++k) {  // average over the last 5 ms
    sim.step(1);
    const ParticleStore& p = sim.particles();
    const int i = slot_of(p, id);
    v_sum += p.velocity[i].x();
    slip_sum += p.velocity[i].x() - r * p.omega[i].y();
  }
  const double v_final = v_sum / samples, contact_speed = slip_sum / samples;
  EXPECT_NEAR(v_final, 2.0 / 7.0 * V, 0.02 * 2.0 / 7.0 * V) << "rolling speed";
  EXPECT_NEAR(contact_speed, V, 0.02 * V) << "contact point speed";
  RecordProperty("sliding_acceleration", std::to_string(accel));
  RecordProperty("rolling_speed", std::to_string(v_final));
}

// ---- 5. rotated and translated body ----

// A square plate (z = 0 in its body frame) posed by set_body_state with a rotation of 30 degrees
// about (1, 1, 0)/sqrt(2) and a translation: its world vertices are R v + p; a sphere pressed
// into it along the rotated normal R z gets the Hertz force along R z, and the body torque about
// its origin is (c - p) x F_body with c the foot of the sphere centre on the plate. Then a body
// with a twist is advanced by it within a step: p + v dt, exp(omega dt) q.
TEST(MeshWalls, RotatingBodyPose) {
  const double r = 0.005, delta0 = 1e-4, dt = 1e-5;
  const Material mat = make_material("heavy", 1e7, 1e7, 0.3);
  const double e_star = effective_modulus(mat, mat);
  Simulation sim(one_material(mat, make_pair(1.0, 0.3)),
                 box_settings(Vec3(-0.1, -0.1, -0.1), Vec3(0.1, 0.1, 0.1), dt));
  const TriangleMesh plate =
      vp::dem::rectangle_mesh(Vec3(-0.05, -0.05, 0), {0.1, 0, 0}, {0, 0.1, 0});
  const int body = sim.add_mesh_body("plate", plate, 0);
  const Vec3 pos(0.01, 0.02, 0.03);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(kPi / 6, Vec3(1, 1, 0).normalized()));
  sim.set_body_state(body, pos, q, Vec3::Zero(), Vec3::Zero());
  const Eigen::Matrix3d rot = q.toRotationMatrix();
  for (std::size_t k = 0; k < plate.vertices.size(); ++k)
    EXPECT_LE((sim.bodies()[body].world_vertices[k] - (rot * plate.vertices[k] + pos)).norm(),
              1e-15);
  const Vec3 normal = rot * Vec3::UnitZ();
  const std::int64_t id =
      sim.add_sphere(pos + rot * Vec3(0.01, -0.005, 0) + (r - delta0) * normal, r, 0);
  sim.begin_wrench_window();
  sim.step(1);
  const ParticleStore& p = sim.particles();
  const int i = slot_of(p, id);
  const Vec3 x = p.position[i], f = p.force[i];
  const double dist = (x - pos).dot(normal);
  const double expected = hertz(e_star, r, r - dist);
  EXPECT_LE((f - expected * normal).norm(), 1e-9 * expected)
      << "force " << f.transpose() << ", expected " << (expected * normal).transpose();
  EXPECT_LT(std::acos(std::min(1.0, f.normalized().dot(normal))), 1e-9);
  const vp::dem::BodyWrench wr = sim.body_wrench(body);
  const Vec3 foot = x - dist * normal;
  EXPECT_LE((wr.force + f).norm(), 1e-12 * expected);
  const Vec3 torque = (foot - pos).cross(-f);
  EXPECT_LE((wr.torque - torque).norm(), 1e-9 * torque.norm());

  // A body with a twist is advanced by it within the step.
  Simulation sim2(one_material(mat, make_pair(1.0, 0.3)),
                  box_settings(Vec3(-0.02, -0.02, -0.02), Vec3(0.02, 0.02, 0.02), dt));
  const int b2 = sim2.add_mesh_body("plate", plate, 0);
  const Vec3 vel(0.1, -0.2, 0.3), omega(1.0, 2.0, -3.0);
  sim2.set_body_state(b2, pos, q, vel, omega);
  sim2.step(1);
  const vp::dem::MeshBody& mb = sim2.bodies()[b2];
  EXPECT_LE((mb.position - (pos + vel * dt)).norm(), 1e-15);
  const Eigen::Quaterniond q1 =
      Eigen::Quaterniond(Eigen::AngleAxisd(omega.norm() * dt, omega.normalized())) * q;
  EXPECT_LE(mb.orientation.angularDistance(q1), 1e-12);
  const Eigen::Matrix3d rot1 = q1.toRotationMatrix();
  for (std::size_t k = 0; k < plate.vertices.size(); ++k)
    EXPECT_LE((mb.world_vertices[k] - (rot1 * plate.vertices[k] + mb.position)).norm(), 1e-14);
}

}  // namespace

namespace {

// ---- 6. concave corners of one body ----

// Two rectangles joined along a line, as one mesh body: faces with outward normals n1 and n2.
TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m = a;
  const int base = int(m.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return m;
}

// The contacts of the group of particle slot i, if any.
const vp::dem::WallContactList::Group* group_of(const Simulation& sim, int i) {
  for (const auto& g : sim.wall_contacts().groups)
    if (g.particle == i) return &g;
  return nullptr;
}

// A sphere in a 90-degree V-groove (faces at +-45 deg about the y axis, one mesh body), placed
// at rest where each face carries m g / (2 cos 45 deg), the Hertz overlap of that load: over
// 1 s it feels both faces (two contacts, each along its face normal), the overlaps stay the
// Hertz overlap of that load within 1 %, and it does not drift along or across the groove.
// With one contact per body it would sink into the other face.
TEST(MeshWalls, SphereRestsInVGrooveOnBothFaces) {
  const double r = 0.005, dt = 1e-5, g = 9.81;
  const Material mat = make_material("grain", 2500, 1e7, 0.3);
  const SimulationSettings s =
      box_settings(Vec3(-0.1, -0.1, -0.1), Vec3(0.1, 0.1, 0.1), dt, Vec3(0, 0, -g));
  Simulation sim(one_material(mat, make_pair(0.3, 0.5)), s);
  const double l = 0.04;  // face length along the slope
  const Vec3 down_left = Vec3(1, 0, 1).normalized() * l, along(0, 0.08, 0);
  // Left face rises to -x, right face to +x; both face up into the groove.
  const TriangleMesh left =
      vp::dem::rectangle_mesh(Vec3(0, -0.04, 0), along, Vec3(-down_left.x(), 0, down_left.z()));
  const TriangleMesh right = vp::dem::rectangle_mesh(Vec3(0, -0.04, 0), down_left, along);
  sim.add_mesh_body("groove", merged(left, right), 0);
  const double mass = mat.density * 4.0 / 3.0 * kPi * r * r * r;
  const double e_star = effective_modulus(mat, mat);
  const double load = mass * g / (2.0 * std::cos(kPi / 4));
  const double delta = hertz_overlap(e_star, r, load);
  // Distance to each face r - delta; the centre is on the groove's axis plane x = 0.
  const std::int64_t id = sim.add_sphere(Vec3(0, 0, (r - delta) * std::sqrt(2.0)), r, 0);
  const Vec3 n_left = Vec3(1, 0, 1).normalized(), n_right = Vec3(-1, 0, 1).normalized();
  for (int k = 0; k < 100; ++k) {
    sim.step(1000);
    const ParticleStore& p = sim.particles();
    const int i = slot_of(p, id);
    const Vec3 x = p.position[i];
    for (const Vec3& n : {n_left, n_right})
      EXPECT_NEAR(r - x.dot(n), delta, 0.01 * delta) << "overlap at t = " << sim.time();
    EXPECT_LT(std::abs(x.x()), 1e-3 * delta) << "drift across at t = " << sim.time();
    EXPECT_LT(std::abs(x.y()), 1e-3 * delta) << "drift along at t = " << sim.time();
    const auto* gr = group_of(sim, i);
    ASSERT_NE(gr, nullptr);
    ASSERT_EQ(gr->count, 2) << "contacts at t = " << sim.time();
    const Vec3 a = gr->contact[0].normal, b = gr->contact[1].normal;
    EXPECT_NEAR(std::max(a.dot(n_left), b.dot(n_left)), 1.0, 1e-9);
    EXPECT_NEAR(std::max(a.dot(n_right), b.dot(n_right)), 1.0, 1e-9);
  }
  // Each face's Hertz force of the final overlap is the load.
  const Vec3 x = sim.particles().position[slot_of(sim.particles(), id)];
  for (const Vec3& n : {n_left, n_right})
    EXPECT_NEAR(hertz(e_star, r, r - x.dot(n)), load, 0.01 * load);
}

// A sphere pushed into the inside corner of an L (floor z = 0 for x > 0, wall x = 0 for
// z > 0, one body) by a load F along (-1, 0, -1)/sqrt(2) (gravity pointing into the corner),
// frictionless so that the faces share the load in one way only: each carries F / sqrt(2), so
// the overlap with each is the Hertz overlap of that load and no deeper; over 10,000 steps
// both contacts keep their triangles and face normals.
TEST(MeshWalls, SpherePushedIntoInsideCornerFeelsBothFaces) {
  const double r = 0.005, dt = 1e-5, g = 50.0;
  const Material mat = make_material("grain", 2500, 1e7, 0.3);
  const SimulationSettings s = box_settings(Vec3(-0.1, -0.1, -0.1), Vec3(0.1, 0.1, 0.1), dt,
                                            Vec3(-1, 0, -1).normalized() * g);
  Simulation sim(one_material(mat, make_pair(0.3, 0.0)), s);
  const TriangleMesh floor = vp::dem::rectangle_mesh(Vec3(0, -0.04, 0), {0.05, 0, 0}, {0, 0.08, 0});
  const TriangleMesh wall = vp::dem::rectangle_mesh(Vec3(0, -0.04, 0), {0, 0.08, 0}, {0, 0, 0.05});
  sim.add_mesh_body("corner", merged(floor, wall), 0);
  const double mass = mat.density * 4.0 / 3.0 * kPi * r * r * r;
  const double e_star = effective_modulus(mat, mat);
  const double delta = hertz_overlap(e_star, r, mass * g / std::sqrt(2.0));
  // Start 20 % further out than the rest overlap: it is pushed in and settles.
  const std::int64_t id = sim.add_sphere(Vec3(r - 0.8 * delta, 0.003, r - 0.8 * delta), r, 0);
  sim.step(2000);
  std::int32_t tri[2] = {-1, -1};
  for (int k = 0; k < 100; ++k) {
    sim.step(100);
    const ParticleStore& p = sim.particles();
    const int i = slot_of(p, id);
    const Vec3 x = p.position[i];
    EXPECT_NEAR(r - x.x(), delta, 0.01 * delta) << "wall overlap at t = " << sim.time();
    EXPECT_NEAR(r - x.z(), delta, 0.01 * delta) << "floor overlap at t = " << sim.time();
    const auto* gr = group_of(sim, i);
    ASSERT_NE(gr, nullptr);
    ASSERT_EQ(gr->count, 2) << "contacts at t = " << sim.time();
    const int floor_contact = gr->contact[0].normal.z() > 0.5 ? 0 : 1;
    EXPECT_NEAR(gr->contact[floor_contact].normal.z(), 1.0, 1e-12);
    EXPECT_NEAR(gr->contact[1 - floor_contact].normal.x(), 1.0, 1e-12);
    if (k == 0) {
      tri[0] = gr->contact[floor_contact].triangle;
      tri[1] = gr->contact[1 - floor_contact].triangle;
    }
    EXPECT_EQ(gr->contact[floor_contact].triangle, tri[0]) << "floor contact changed triangle";
    EXPECT_EQ(gr->contact[1 - floor_contact].triangle, tri[1]) << "wall contact changed triangle";
  }
}

// ---- 7. history across an edge ----

// A sphere rolls without slipping down a plate tilted by atan 0.2 (gravity tilted along -x;
// mu = 0.5, no rolling friction): static friction holds f = (2/7) m g_x in the tangential
// spring while the contact point moves over the plate. The plate is two triangles with a
// shared diagonal that the sphere rolls across after 8 mm. The contact moves to the other
// triangle and its spring with it: f stays (2/7) m g_x within 2 % at every step (a spring
// restarted from zero there would let the sphere slip until it had stretched again).
TEST(MeshWalls, TangentialHistoryFollowsTheSphereAcrossAnEdge) {
  const double r = 0.005, dt = 1e-5, g = 9.81, tilt = 0.2;
  const Material mat = make_material("grain", 2500, 1e7, 0.3);
  const SimulationSettings s = box_settings(Vec3(-0.1, -0.1, -0.1), Vec3(0.1, 0.1, 0.1), dt,
                                            Vec3(-tilt, 0, -1).normalized() * g);
  Simulation sim(one_material(mat, make_pair(0.5, 0.5)), s);
  // Square [-0.03, 0.03]^2: triangles (0, 1, 2) and (0, 2, 3); the diagonal is x = y.
  TriangleMesh plate;
  plate.vertices = {{-0.03, -0.03, 0}, {0.03, -0.03, 0}, {0.03, 0.03, 0}, {-0.03, 0.03, 0}};
  plate.triangles = {{0, 1, 2}, {0, 2, 3}};
  sim.add_mesh_body("plate", plate, 0);
  const double mass = mat.density * 4.0 / 3.0 * kPi * r * r * r;
  const double gz = g / std::sqrt(1 + tilt * tilt), gx = tilt * gz;
  const double delta = hertz_overlap(effective_modulus(mat, mat), r, mass * gz);
  // Start at (0.004, -0.004), over triangle (0, 1, 2); rolling in -x it meets the diagonal at
  // x = -0.004, after 8 mm (t = 0.108 s at a = (5/7) g_x).
  const std::int64_t id = sim.add_sphere(Vec3(0.004, -0.004, r - delta), r, 0);
  const double f = 2.0 / 7.0 * mass * gx;
  auto triangle = [&]() {
    const auto* gr = group_of(sim, slot_of(sim.particles(), id));
    return gr && gr->count == 1 ? gr->contact[0].triangle : -1;
  };
  sim.step(2000);  // the spring's start-up transient decays
  ASSERT_EQ(triangle(), 0);
  double worst = 0.0;
  for (int k = 0; k < 13000; ++k) {  // to t = 0.15 s, x = -0.011 m
    sim.step(1);
    const ParticleStore& p = sim.particles();
    const Vec3& force = p.force[slot_of(p, id)];
    worst = std::max(worst, std::hypot(force.x() - f, force.y()));
  }
  EXPECT_EQ(triangle(), 1) << "the sphere is over the other triangle";
  EXPECT_LT(worst, 0.02 * f) << "largest deviation of the friction force from (2/7) m g_x";
  const ParticleStore& p = sim.particles();
  EXPECT_LT(p.position[slot_of(p, id)].x(), -0.008) << "rolled across the diagonal";
}

// ---- 8. rotating wall velocity in the contact ----

// A square plate spinning about its normal (z, through its centre) at w = 10 rad/s under a
// sphere resting on it at rho = 0.05 m from the axis (mu = 0.5): the plate's surface moves at
// w x (c - p) = w rho under the sphere, so the sphere slides and the friction on it is
// mu m g along w x (c - p), the plate feeding the torque -mu m g rho about its axis. A wall
// velocity without the w x r term would give no force at all.
TEST(MeshWalls, SpinningDiscDragsARestingSphere) {
  const double r = 0.005, dt = 1e-5, g = 9.81, mu = 0.5, w = 10.0, rho = 0.05;
  const Material mat = make_material("grain", 2500, 1e7, 0.3);
  const SimulationSettings s =
      box_settings(Vec3(-0.2, -0.2, -0.1), Vec3(0.2, 0.2, 0.1), dt, Vec3(0, 0, -g));
  Simulation sim(one_material(mat, make_pair(0.5, mu)), s);
  const int disc = sim.add_mesh_body(
      "disc", vp::dem::rectangle_mesh(Vec3(-0.1, -0.1, 0), {0.2, 0, 0}, {0, 0.2, 0}), 0);
  const double mass = mat.density * 4.0 / 3.0 * kPi * r * r * r;
  const double delta = hertz_overlap(effective_modulus(mat, mat), r, mass * g);
  const std::int64_t id = sim.add_sphere(Vec3(rho, 0, r - delta), r, 0);
  sim.step(1000);  // at rest on the still plate
  sim.set_body_state(disc, Vec3::Zero(), Eigen::Quaterniond::Identity(), Vec3::Zero(),
                     Vec3(0, 0, w));
  sim.step(20);
  for (int k = 0; k < 5; ++k) {
    sim.begin_wrench_window();
    sim.step(1);
    const ParticleStore& p = sim.particles();
    const int i = slot_of(p, id);
    const Vec3 foot(p.position[i].x(), p.position[i].y(), 0.0);
    const Vec3 surface = Vec3(0, 0, w).cross(foot);  // plate velocity under the sphere
    const Vec3 slip = surface - (p.velocity[i] - r * p.omega[i].cross(Vec3(0, 0, -1)));
    const Vec3 ft(p.force[i].x(), p.force[i].y(), 0.0);
    EXPECT_NEAR(ft.norm(), mu * p.force[i].z(), 1e-9 * mu * mass * g) << "Coulomb limit";
    EXPECT_NEAR(ft.norm(), mu * mass * g, 0.01 * mu * mass * g);
    EXPECT_LT(std::acos(std::min(1.0, ft.normalized().dot(slip.normalized()))), 1e-6)
        << "force along the slip";
    EXPECT_LT(std::acos(std::min(1.0, ft.normalized().dot(surface.normalized()))), 0.01);
    const vp::dem::BodyWrench wr = sim.body_wrench(disc);
    EXPECT_NEAR(wr.torque.z(), -foot.cross(ft).z(), 1e-6 * mu * mass * g * rho);
    EXPECT_NEAR(wr.torque.z(), -mu * mass * g * rho, 0.01 * mu * mass * g * rho);
  }
}

}  // namespace
