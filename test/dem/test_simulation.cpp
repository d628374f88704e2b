// The DEM engine as a whole: bitwise determinism with threads and neighbour rebuilds, removal
// of particles that leave the domain, the Rayleigh time-step guard, rejection of bad input with
// messages that name the problem and the allowed range, and exact free fall under velocity
// Verlet.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "virtual_planter/dem/dem_error.hpp"
#include "virtual_planter/dem/rayleigh_time_step.hpp"
#include "virtual_planter/dem/simulation.hpp"
#include "virtual_planter/dem/triangle_mesh.hpp"

#include "material_builders.hpp"

namespace {

using vp::dem::DemError;
using vp::dem::Material;
using vp::dem::MaterialPair;
using vp::dem::MaterialTable;
using vp::dem::ParticleStore;
using vp::dem::Simulation;
using vp::dem::SimulationSettings;
using vp::dem::TriangleMesh;
using vp::dem::Vec3;

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- helpers ----

using vp::test::make_material;
using vp::test::make_pair;
using vp::test::one_material;

// Open-topped box [0, a] x [0, b] x [0, ...) of five rectangles (floor and four sides, normals
// pointing inwards), overhanging by e so that no sphere meets a wall edge.
void add_box(Simulation& sim, double a, double b, double h, int mat) {
  const double e = 0.01;
  sim.add_mesh_body(
      "floor", vp::dem::rectangle_mesh({-e, -e, 0}, {a + 2 * e, 0, 0}, {0, b + 2 * e, 0}), mat);
  sim.add_mesh_body(
      "x0", vp::dem::rectangle_mesh({0, -e, -e}, {0, b + 2 * e, 0}, {0, 0, h + 2 * e}), mat);
  sim.add_mesh_body(
      "x1", vp::dem::rectangle_mesh({a, -e, -e}, {0, 0, h + 2 * e}, {0, b + 2 * e, 0}), mat);
  sim.add_mesh_body(
      "y0", vp::dem::rectangle_mesh({-e, 0, -e}, {0, 0, h + 2 * e}, {a + 2 * e, 0, 0}), mat);
  sim.add_mesh_body(
      "y1", vp::dem::rectangle_mesh({-e, b, -e}, {a + 2 * e, 0, 0}, {0, 0, h + 2 * e}), mat);
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Runs f, expects a DemError and returns its message ("" and a failure otherwise).
std::string dem_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const DemError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected DemError, got another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected DemError, nothing thrown";
  return "";
}

#define EXPECT_HAS(message, part) \
  EXPECT_NE(std::string(message).find(part), std::string::npos) << "message: " << (message)

// ---- 6. determinism ----

struct RunResult {
  std::vector<Vec3> position, velocity, omega;
  std::vector<std::int64_t> id;
  std::int64_t builds = 0, contacts = 0;
};

// 3072 spheres (r = 1.5 mm) on a jittered lattice with random velocities (seeded) in a box,
// under gravity, 400 steps of 2e-5 s. `team_min` is parallel_min_particles: 0 runs the thread
// ranges on the whole OpenMP team, a large value one after the other on one thread.
RunResult run_box(int threads, std::size_t team_min = 0) {
  SimulationSettings s;
  s.parallel_min_particles = team_min;
  const double a = 0.06, h = 0.12, r = 0.0015, spacing = 0.0036;
  s.domain_min = Vec3(0, 0, 0);
  s.domain_max = Vec3(a, a, h);
  s.time_step = 2e-5;
  s.skin = 1e-3;
  s.threads = threads;
  Simulation sim(one_material(make_material("grain"), make_pair(0.5, 0.5, 0.05)), s);
  add_box(sim, a, a, h, 0);
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> jitter(-2e-4, 2e-4), speed(-0.3, 0.3);
  for (int k = 0; k < 12; ++k)
    for (int i = 0; i < 16; ++i)
      for (int j = 0; j < 16; ++j) {
        const Vec3 x(0.0025 + spacing * i + jitter(rng), 0.0025 + spacing * j + jitter(rng),
                     0.0025 + spacing * k + jitter(rng));
        const Vec3 v(speed(rng), speed(rng), speed(rng));
        sim.add_sphere(x, r, 0, v);
      }
  sim.step(400);
  RunResult out;
  const ParticleStore& p = sim.particles();
  out.position = p.position;
  out.velocity = p.velocity;
  out.omega = p.omega;
  out.id = p.id;
  out.builds = sim.neighbor_builds();
  out.contacts = sim.contact_count();
  return out;
}

TEST(Determinism, TwoRunsAreBitwiseIdentical) {
  const RunResult a = run_box(2), b = run_box(2);
  ASSERT_EQ(a.id.size(), 3072u);
  ASSERT_EQ(b.id.size(), a.id.size());
  EXPECT_GT(a.builds, 2);
  EXPECT_GT(a.contacts, 100);  // the particles interact
  EXPECT_EQ(a.builds, b.builds);
  EXPECT_EQ(a.contacts, b.contacts);
  EXPECT_EQ(a.id, b.id);
  const std::size_t bytes = a.id.size() * sizeof(Vec3);
  EXPECT_EQ(std::memcmp(a.position.data(), b.position.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(a.velocity.data(), b.velocity.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(a.omega.data(), b.omega.data(), bytes), 0);
  // The ids were re-sorted by cell (not still in insertion order).
  bool sorted = true;
  for (std::size_t k = 1; k < a.id.size(); ++k) sorted = sorted && a.id[k] > a.id[k - 1];
  EXPECT_FALSE(sorted);
  RecordProperty("neighbor_builds", std::to_string(a.builds));
  RecordProperty("contacts", std::to_string(a.contacts));
}

// The same thread count gives the same result whether its ranges run in parallel or in turn.
TEST(Determinism, SerialFallbackEqualsParallelRun) {
  const RunResult a = run_box(2, 0), b = run_box(2, 1000000);
  ASSERT_EQ(a.id, b.id);
  const std::size_t bytes = a.id.size() * sizeof(Vec3);
  EXPECT_EQ(std::memcmp(a.position.data(), b.position.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(a.velocity.data(), b.velocity.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(a.omega.data(), b.omega.data(), bytes), 0);
}

// ---- 7. lost particles and non-finite states ----

// No gravity, domain [0, 0.1]^3, time step dt.
SimulationSettings free_box(double dt) {
  SimulationSettings s;
  s.domain_min = Vec3::Zero();
  s.domain_max = Vec3(0.1, 0.1, 0.1);
  s.gravity = Vec3::Zero();
  s.time_step = dt;
  return s;
}

// No gravity, domain [0, 0.1]^3. Four slow bystanders and five spheres shot at 5 m/s out of
// the domain through different faces. After the run the five are removed and counted, and the
// bystanders are bitwise where a run without the shot spheres puts them.
TEST(Simulation, LostParticlesAreRemovedAndCounted) {
  const SimulationSettings s = free_box(1e-5);
  const double r = 0.002;
  const std::vector<Vec3> calm_x = {
      {0.03, 0.03, 0.03}, {0.07, 0.03, 0.05}, {0.03, 0.07, 0.07}, {0.07, 0.07, 0.02}};
  const std::vector<Vec3> calm_v = {
      {0.01, 0, 0}, {0, -0.02, 0.01}, {0.003, 0.004, -0.005}, {0, 0, 0}};
  const std::vector<Vec3> shot_x = {{0.095, 0.05, 0.05},
                                    {0.005, 0.05, 0.05},
                                    {0.05, 0.095, 0.05},
                                    {0.05, 0.05, 0.005},
                                    {0.05, 0.05, 0.095}};
  const std::vector<Vec3> shot_v = {{5, 0, 0}, {-5, 0, 0}, {0, 5, 0}, {0, 0, -5}, {3, 3, 3}};

  Simulation sim(one_material(), s), ref(one_material(), s);
  for (std::size_t k = 0; k < calm_x.size(); ++k) {
    EXPECT_EQ(sim.add_sphere(calm_x[k], r, 0, calm_v[k]), std::int64_t(k));
    ref.add_sphere(calm_x[k], r, 0, calm_v[k]);
  }
  for (std::size_t k = 0; k < shot_x.size(); ++k) sim.add_sphere(shot_x[k], r, 0, shot_v[k]);
  sim.step(50);  // 0.5 ms: the shot spheres are 2.5 mm away, still inside
  EXPECT_EQ(sim.lost_particles(), 0);
  EXPECT_EQ(sim.particles().size(), 9u);
  sim.step(350);  // 4 ms: 20 mm travelled, all five are out and rebuilds have happened
  ref.step(400);
  EXPECT_EQ(sim.lost_particles(), 5);
  EXPECT_EQ(ref.lost_particles(), 0);
  const ParticleStore& p = sim.particles();
  const ParticleStore& q = ref.particles();
  ASSERT_EQ(p.size(), 4u);
  std::map<std::int64_t, int> in_ref;
  for (std::size_t k = 0; k < q.size(); ++k) in_ref[q.id[k]] = int(k);
  for (std::size_t k = 0; k < p.size(); ++k) {
    ASSERT_TRUE(in_ref.count(p.id[k])) << "unexpected id " << p.id[k];
    const int j = in_ref[p.id[k]];
    EXPECT_EQ(p.position[k], q.position[j]) << "id " << p.id[k];
    EXPECT_EQ(p.velocity[k], q.velocity[j]) << "id " << p.id[k];
    EXPECT_EQ(p.velocity[k], calm_v[p.id[k]]);
  }
  sim.step(10);  // goes on without them
  EXPECT_EQ(sim.particles().size(), 4u);
  EXPECT_EQ(sim.lost_particles(), 5);
}

// A non-finite state stops the run: no gravity, a lone sphere and a pair overlapping by 10 %
// of the radius, one step taken; then a NaN velocity is given to the lone sphere (no overlap:
// the message names a non-finite input) or to one of the pair (the message names the 10 %
// overlap). Either way step() throws DemError naming the particle id, its position, the step
// and sim time, its material and radius and the time step against its Rayleigh step; nothing
// is counted as lost.
TEST(Simulation, NonFiniteVelocityStopsTheRun) {
  const SimulationSettings s = free_box(1e-6);
  const double r = 0.002;
  for (const bool in_overlap : {false, true}) {
    Simulation sim(one_material(make_material("loam")), s);
    const std::int64_t lone = sim.add_sphere({0.02, 0.05, 0.05}, r, 0);
    const std::int64_t a = sim.add_sphere({0.07, 0.05, 0.05}, r, 0);
    sim.add_sphere({0.07 + 1.9 * r, 0.05, 0.05}, r, 0);
    sim.step(1);
    const std::int64_t target = in_overlap ? a : lone;
    std::size_t slot = 0;
    while (sim.particles().id[slot] != target) ++slot;
    const Vec3 where = sim.particles().position[slot];
    sim.set_particle_velocity(slot, Vec3(kNaN, 0, 0), Vec3::Zero());
    const std::string msg = dem_error_of([&] { sim.step(3); });
    EXPECT_HAS(msg, "non-finite state after step 1 (t = 1e-06 s)");
    EXPECT_HAS(msg, "particle id " + std::to_string(target) + " at (" + num(where.x()) + ", " +
                        num(where.y()) + ", " + num(where.z()) + ") m: velocity (nan, 0, 0)");
    EXPECT_HAS(msg, "Material 'loam', sphere radius 0.002 m");
    const Material m = make_material("loam");
    const double tr = vp::dem::rayleigh_time_step(r, m.density, m.shear_modulus, m.poisson_ratio);
    EXPECT_HAS(msg, "the time step 1e-06 s is " + num(1e-6 / tr) +
                        " of this sphere's Rayleigh time step " + num(tr) + " s");
    std::smatch overlap;
    if (in_overlap) {
      ASSERT_TRUE(
          std::regex_search(msg, overlap, std::regex("an overlap of ([0-9.]+) % of the radius")))
          << msg;
      EXPECT_NEAR(std::stod(overlap[1]), 10.0, 0.01);
    } else {
      EXPECT_HAS(msg, "no overlap above 5 % of the radius, so a non-finite input");
    }
    EXPECT_EQ(sim.lost_particles(), 0);
  }
}

// ---- 8. Rayleigh time step ----

// T_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766) of the smallest particle; dt above
// max_rayleigh_fraction T_R is refused on step() (also after a smaller particle is added) with
// a message naming dt and the allowed range; allow_large_time_step lets it run.
// The domain is closed: spheres exactly on its faces (min and max) stay in the run.
TEST(Simulation, SpheresOnTheDomainFacesAreKept) {
  SimulationSettings s;
  s.domain_min = Vec3::Zero();
  s.domain_max = Vec3(0.1, 0.2, 0.3);
  s.gravity = Vec3::Zero();
  Simulation sim(one_material(), s);
  sim.add_sphere(Vec3(0.1, 0.2, 0.3), 0.002, 0);
  sim.add_sphere(Vec3(0.0, 0.0, 0.0), 0.002, 0);
  sim.add_sphere(Vec3(0.1, 0.0, 0.3), 0.002, 0);
  sim.step();
  EXPECT_EQ(sim.lost_particles(), 0);
  EXPECT_EQ(sim.particles().size(), 3u);
}

TEST(Simulation, RayleighTimeStep) {
  const Material m = make_material("grain", 2650.0, 1e7, 0.25);
  const double g = 1e7 / (2.0 * 1.25);
  const double t_small = kPi * 0.001 * std::sqrt(2650.0 / g) / (0.1631 * 0.25 + 0.8766);
  SimulationSettings s;
  s.domain_max = Vec3(0.1, 0.1, 0.1);
  s.gravity = Vec3::Zero();
  {
    Simulation sim(one_material(m), s);
    EXPECT_EQ(sim.rayleigh_time_step(), kInf);
    sim.add_sphere({0.03, 0.05, 0.05}, 0.002, 0);
    sim.add_sphere({0.07, 0.05, 0.05}, 0.001, 0);
    EXPECT_NEAR(sim.rayleigh_time_step(), t_small, 1e-12 * t_small);
    EXPECT_NEAR(sim.rayleigh_time_step(), vp::dem::rayleigh_time_step(0.001, 2650.0, g, 0.25),
                1e-14 * t_small);
  }
  RecordProperty("rayleigh_time_step", testing::PrintToString(t_small));

  auto make = [&](double dt, bool allow, double small_radius) {
    SimulationSettings t = s;
    t.time_step = dt;
    t.allow_large_time_step = allow;
    auto sim = std::make_unique<Simulation>(one_material(m), t);
    sim->add_sphere({0.03, 0.05, 0.05}, 0.002, 0);
    sim->add_sphere({0.07, 0.05, 0.05}, small_radius, 0);
    return sim;
  };
  // The limit itself is accepted.
  const double limit = 0.3 * make(1e-6, false, 0.001)->rayleigh_time_step();
  EXPECT_NO_THROW(make(limit, false, 0.001)->step(5));
  // Above it: refused, with the step, the fraction and the allowed range in the message.
  const double dt = 1.05 * limit;
  {
    auto sim = make(dt, false, 0.001);
    const std::string msg = dem_error_of([&] { sim->step(1); });
    EXPECT_HAS(msg, "time step " + num(dt) + " s");
    EXPECT_HAS(msg, "0.3");
    EXPECT_HAS(msg, num(t_small));
    EXPECT_HAS(msg, "allowed (0, " + num(limit) + "] s");
    EXPECT_EQ(sim->time(), 0.0);
  }
  // Allowed explicitly: runs.
  {
    auto sim = make(dt, true, 0.001);
    EXPECT_NO_THROW(sim->step(5));
    EXPECT_NEAR(sim->time(), 5 * dt, 1e-15);
  }
  // A run that is fine until a smaller particle is added.
  {
    auto sim = make(0.45 * t_small, false, 0.002);  // limits: 0.6 T_R(1 mm) for 2 mm, 0.3 for 1 mm
    EXPECT_NO_THROW(sim->step(2));
    sim->add_sphere({0.05, 0.02, 0.05}, 0.001, 0);
    const std::string msg = dem_error_of([&] { sim->step(1); });
    EXPECT_HAS(msg, "time step");
    EXPECT_HAS(msg, "allowed (0, ");
  }
}

// ---- 9. bad input ----

TEST(Simulation, BadInput) {
  SimulationSettings s;
  s.gravity = Vec3::Zero();
  // Spheres.
  {
    Simulation sim(one_material(), s);
    const Vec3 x(0.5, 0.5, 0.5);
    std::string msg = dem_error_of([&] { sim.add_sphere(x, -0.001, 0); });
    EXPECT_HAS(msg, "radius -0.001 m");
    EXPECT_HAS(msg, "(0, inf)");
    msg = dem_error_of([&] { sim.add_sphere(x, 0.0, 0); });
    EXPECT_HAS(msg, "radius 0 m");
    EXPECT_HAS(msg, "(0, inf)");
    msg = dem_error_of([&] { sim.add_sphere(x, kNaN, 0); });
    EXPECT_HAS(msg, "radius");
    EXPECT_HAS(msg, "nan");
    EXPECT_HAS(msg, "(0, inf)");
    msg = dem_error_of([&] { sim.add_sphere(x, kInf, 0); });
    EXPECT_HAS(msg, "(0, inf)");
    msg = dem_error_of([&] { sim.add_sphere(Vec3(0.5, kInf, 0.5), 0.001, 0); });
    EXPECT_HAS(msg, "position");
    EXPECT_HAS(msg, "finite");
    msg = dem_error_of([&] { sim.add_sphere(x, 0.001, 0, Vec3(kNaN, 0, 0)); });
    EXPECT_HAS(msg, "finite");
    msg = dem_error_of([&] { sim.add_sphere(x, 0.001, 1); });
    EXPECT_HAS(msg, "material index 1");
    EXPECT_HAS(msg, "unknown");
    EXPECT_HAS(msg, "0..0");
    msg = dem_error_of([&] { sim.add_sphere(x, 0.001, -1); });
    EXPECT_HAS(msg, "material index -1");
    EXPECT_EQ(sim.particles().size(), 0u);  // nothing was added
  }
  // Material pairs: the constructor names the pair and the range.
  {
    MaterialTable t;
    const int soil = t.add_material(make_material("soil"));
    const int steel = t.add_material(make_material("steel", 7800, 2e11, 0.3));
    t.set_pair(soil, soil, make_pair());
    t.set_pair(steel, steel, make_pair());
    std::string msg = dem_error_of([&] { Simulation sim(t, s); });
    EXPECT_HAS(msg, "pair soil-steel");
    EXPECT_HAS(msg, "not given");
    struct Bad {
      double restitution, friction, rolling;
      const char* part;
      const char* range;
    };
    for (const Bad& b : {Bad{0.0, 0.5, 0.0, "restitution 0", "(0, 1]"},
                         Bad{1.5, 0.5, 0.0, "restitution 1.5", "(0, 1]"},
                         Bad{kNaN, 0.5, 0.0, "restitution nan", "(0, 1]"},
                         Bad{-0.5, 0.5, 0.0, "restitution -0.5", "(0, 1]"},
                         Bad{0.5, -0.1, 0.0, "static friction -0.1", "[0, inf)"},
                         Bad{0.5, kNaN, 0.0, "static friction nan", "[0, inf)"},
                         Bad{0.5, 0.5, -0.01, "rolling friction -0.01", "[0, inf)"}}) {
      SCOPED_TRACE(b.part);
      MaterialTable u = t;
      u.set_pair(soil, steel, make_pair(b.restitution, b.friction, b.rolling));
      msg = dem_error_of([&] { Simulation sim(u, s); });
      EXPECT_HAS(msg, "pair soil-steel");
      EXPECT_HAS(msg, b.part);
      EXPECT_HAS(msg, b.range);
    }
    t.set_pair(soil, steel, make_pair());
    EXPECT_NO_THROW(Simulation(t, s));
    MaterialTable none;
    EXPECT_HAS(dem_error_of([&] { Simulation sim(none, s); }), "no materials");
    MaterialTable bad_e = one_material(make_material("clay", 1800, -1.0, 0.3));
    msg = dem_error_of([&] { Simulation sim(bad_e, s); });
    EXPECT_HAS(msg, "material 'clay'");
    EXPECT_HAS(msg, "(0, inf)");
  }
  // Mesh bodies and their state.
  {
    Simulation sim(one_material(), s);
    std::string msg = dem_error_of([&] { sim.add_mesh_body("lid", TriangleMesh{}, 0); });
    EXPECT_HAS(msg, "'lid'");
    EXPECT_HAS(msg, "no triangles");
    const TriangleMesh plate = vp::dem::rectangle_mesh(Vec3::Zero(), {0.1, 0, 0}, {0, 0.1, 0});
    msg = dem_error_of([&] { sim.add_mesh_body("plate", plate, 3); });
    EXPECT_HAS(msg, "'plate'");
    EXPECT_HAS(msg, "material index 3");
    EXPECT_HAS(msg, "unknown");
    EXPECT_EQ(sim.bodies().size(), 0u);
    const int b = sim.add_mesh_body("plate", plate, 0);
    const Eigen::Quaterniond unit = Eigen::Quaterniond::Identity();
    msg = dem_error_of([&] {
      sim.set_body_state(b, Vec3::Zero(), Eigen::Quaterniond(1, 1, 0, 0), Vec3::Zero(),
                         Vec3::Zero());
    });
    EXPECT_HAS(msg, "'plate'");
    EXPECT_HAS(msg, "unit quaternion");
    msg = dem_error_of([&] {
      sim.set_body_state(b, Vec3::Zero(), Eigen::Quaterniond(kNaN, 0, 0, 0), Vec3::Zero(),
                         Vec3::Zero());
    });
    EXPECT_HAS(msg, "unit quaternion");
    msg = dem_error_of(
        [&] { sim.set_body_state(b, Vec3(kNaN, 0, 0), unit, Vec3::Zero(), Vec3::Zero()); });
    EXPECT_HAS(msg, "finite");
    msg = dem_error_of(
        [&] { sim.set_body_state(b, Vec3::Zero(), unit, Vec3(0, kInf, 0), Vec3::Zero()); });
    EXPECT_HAS(msg, "finite");
    msg = dem_error_of(
        [&] { sim.set_body_state(b, Vec3::Zero(), unit, Vec3::Zero(), Vec3(0, 0, kNaN)); });
    EXPECT_HAS(msg, "finite");
    msg = dem_error_of(
        [&] { sim.set_body_state(1, Vec3::Zero(), unit, Vec3::Zero(), Vec3::Zero()); });
    EXPECT_HAS(msg, "unknown body 1");
    // A state within the rounding tolerance of a unit quaternion is accepted.
    EXPECT_NO_THROW(sim.set_body_state(b, Vec3::Zero(), Eigen::Quaterniond(1 + 1e-9, 0, 0, 0),
                                       Vec3::Zero(), Vec3::Zero()));
  }
  // Settings.
  {
    SimulationSettings t = s;
    t.domain_max = Vec3(1, 0, 1);  // y: max == min
    EXPECT_HAS(dem_error_of([&] { Simulation sim(one_material(), t); }), "must exceed domain_min");
    t = s;
    t.domain_min = Vec3(0, 0, 2);  // z: max < min
    EXPECT_HAS(dem_error_of([&] { Simulation sim(one_material(), t); }), "must exceed domain_min");
    t = s;
    t.time_step = 0.0;
    std::string msg = dem_error_of([&] { Simulation sim(one_material(), t); });
    EXPECT_HAS(msg, "time step 0 s");
    EXPECT_HAS(msg, "(0, inf)");
    t.time_step = -1e-5;
    EXPECT_HAS(dem_error_of([&] { Simulation sim(one_material(), t); }), "time step -1e-05 s");
    t.time_step = kNaN;
    EXPECT_HAS(dem_error_of([&] { Simulation sim(one_material(), t); }), "(0, inf)");
    t = s;
    t.threads = 0;
    msg = dem_error_of([&] { Simulation sim(one_material(), t); });
    EXPECT_HAS(msg, "threads 0");
    EXPECT_HAS(msg, "[1, ");
    t = s;
    t.skin = -1e-3;
    EXPECT_HAS(dem_error_of([&] { Simulation sim(one_material(), t); }), "skin");
  }
}

// The STL reader's errors (tested in full in test_triangle_mesh.cpp) are MeshError, the way
// a bad wall file reaches the engine's user.
TEST(Simulation, MissingStlThrowsMeshError) {
  const std::string path = testing::TempDir() + "/vp_no_such_wall_file.stl";
  try {
    vp::dem::read_stl(path);
    ADD_FAILURE() << "no exception";
  } catch (const vp::dem::MeshError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
  }
}

// ---- 10. free fall ----

// One sphere, no walls, gravity: velocity Verlet is exact for a constant acceleration, so after
// N steps z = z0 + vz0 t - g t^2/2, v = v0 - g t with t = N dt, to rounding (1e-12 relative),
// and the horizontal motion is uniform.
// Spheres added while others are in contact (a factory inserting at a rate, a seed meter)
// keep those contacts' histories. A column of two spheres stands on a plate under a gravity
// tilted below the friction and rolling thresholds, held by stretched tangential springs
// (sphere-sphere and sphere-wall); adding far-away spheres, each forcing a neighbour-list
// rebuild, leaves its motion unchanged. (With the pair springs dropped at those rebuilds the
// top sphere ends 2.6e-5 m away.)
TEST(Simulation, AddingSpheresMidRunKeepsContactHistories) {
  auto run = [](bool add) {
    SimulationSettings s;
    s.domain_min = Vec3(-0.05, -0.05, -0.01);
    s.domain_max = Vec3(0.05, 0.05, 0.1);
    s.gravity = 9.81 * Vec3(std::sin(0.1), 0.0, -std::cos(0.1));
    s.time_step = 1e-5;
    Simulation sim(one_material(make_material("grain"), make_pair(0.3, 0.6, 0.3)), s);
    sim.add_mesh_body(
        "plate", vp::dem::rectangle_mesh(Vec3(-0.05, -0.05, 0), Vec3(0.1, 0, 0), Vec3(0, 0.1, 0)),
        0);
    sim.add_sphere(Vec3(0.0, 0.0, 0.002), 0.002, 0);
    sim.add_sphere(Vec3(0.0, 0.0, 0.006 + 1e-6), 0.002, 0);
    sim.step(20000);  // settle: the springs stretch to hold the spheres
    for (int part = 0; part < 4; ++part) {
      if (add) sim.add_sphere(Vec3(-0.04 + 0.01 * part, 0.04, 0.09), 0.002, 0);
      sim.step(2000);
    }
    std::vector<Vec3> x(2);
    const ParticleStore& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.id[i] < 2) x[p.id[i]] = p.position[i];
    return x;
  };
  const std::vector<Vec3> quiet = run(false), added = run(true);
  // Rebuilds at other steps only reorder sums; the rolling-friction creep follows the
  // round-off (4e-8 m seen).
  for (int k = 0; k < 2; ++k) EXPECT_LT((added[k] - quiet[k]).norm(), 1e-6) << "sphere " << k;
}

TEST(Simulation, GravityFreeFall) {
  SimulationSettings s;
  s.domain_min = Vec3(0.1, 0.1, 0.7);
  s.domain_max = Vec3(0.4, 0.4, 1.0);
  s.gravity = Vec3(0, 0, -9.81);
  s.time_step = 1e-4;
  Simulation sim(one_material(make_material("grain", 2500, 1e7, 0.3)), s);
  const Vec3 x0(0.2, 0.3, 0.9), v0(0.5, -0.25, 0.4);
  sim.add_sphere(x0, 0.005, 0, v0);
  const int n = 1000;
  sim.step(n);
  const double t = n * s.time_step;
  const ParticleStore& p = sim.particles();
  ASSERT_EQ(p.size(), 1u);
  const Vec3 x_expected = x0 + v0 * t + 0.5 * s.gravity * t * t;
  const Vec3 v_expected = v0 + s.gravity * t;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(p.position[0][k], x_expected[k], 1e-12 * std::abs(x_expected[k])) << "axis " << k;
    EXPECT_NEAR(p.velocity[0][k], v_expected[k], 1e-12 * std::abs(v_expected[k])) << "axis " << k;
  }
  EXPECT_EQ(p.omega[0], Vec3::Zero());
  EXPECT_NEAR(sim.time(), t, 1e-12 * t);
  EXPECT_GT(sim.neighbor_builds(), 10);  // rebuilds do not disturb the motion
  RecordProperty(
      "z_relative_error",
      testing::PrintToString(std::abs(p.position[0].z() - x_expected.z()) / x_expected.z()));
  RecordProperty("vz_relative_error",
                 testing::PrintToString(std::abs(p.velocity[0].z() - v_expected.z()) /
                                        std::abs(v_expected.z())));
}

}  // namespace
