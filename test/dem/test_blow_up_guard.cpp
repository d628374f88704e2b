// The blow-up guard (Simulation::check_guard, blow_up_guard.hpp): the figures it measures are
// the exact speeds, RMS speed and wall overlap of the state, and each bound, when exceeded,
// gives a diagnostic naming the particle (its id), where, when, the bound and the likely cause.
#include <gtest/gtest.h>

#include <cmath>

#include "virtual_planter/dem/simulation.hpp"
#include "virtual_planter/dem/triangle_mesh.hpp"

#include "material_builders.hpp"

namespace {

using vp::dem::GuardReport;
using vp::dem::GuardSettings;
using vp::dem::Simulation;
using vp::dem::SimulationSettings;
using vp::dem::Vec3;

SimulationSettings settings() {
  SimulationSettings s;
  s.domain_min = Vec3(-1, -1, -1);
  s.domain_max = Vec3(1, 1, 1);
  s.gravity = Vec3::Zero();
  s.time_step = 1e-6;
  s.skin = 1e-3;
  return s;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Two free spheres of equal mass at 3 and 4 m/s: max 4 m/s, RMS sqrt((9 + 16) / 2); no bound.
TEST(BlowUpGuard, MeasuresTheFastestParticleAndTheRmsSpeed) {
  Simulation sim(vp::test::one_material(), settings());
  sim.add_sphere(Vec3(0, 0, 0), 0.005, 0, Vec3(3, 0, 0));
  sim.add_sphere(Vec3(0.5, 0, 0), 0.005, 0, Vec3(0, 0, -4));
  const GuardReport r = sim.check_guard(GuardSettings{});
  EXPECT_DOUBLE_EQ(r.max_speed, 4.0);
  EXPECT_DOUBLE_EQ(r.rms_speed, std::sqrt(12.5));
  EXPECT_EQ(r.max_overlap, 0.0);
  EXPECT_TRUE(r.violation.empty()) << r.violation;
}

TEST(BlowUpGuard, AParticleBeyondMaxSpeedIsNamed) {
  Simulation sim(vp::test::one_material(), settings());
  sim.add_sphere(Vec3(0, 0, 0), 0.005, 0);
  const std::int64_t id = sim.add_sphere(Vec3(0.5, 0.25, 0), 0.005, 0, Vec3(0, 30, 0));
  const GuardReport r = sim.check_guard(GuardSettings{});
  EXPECT_DOUBLE_EQ(r.max_speed, 30.0);
  EXPECT_TRUE(has(r.violation, "particle id " + std::to_string(id) + " at (0.5, 0.25, 0) m"))
      << r.violation;
  EXPECT_TRUE(has(r.violation, "moves at 30 m/s, beyond max_speed 20 m/s")) << r.violation;
  EXPECT_TRUE(has(r.violation, "its largest overlap is 0 % of its radius")) << r.violation;
  EXPECT_TRUE(has(r.violation, "Rayleigh time step")) << r.violation;
  EXPECT_TRUE(has(r.violation, "blow-up at t = 0 s")) << r.violation;
}

// Every sphere at 6 m/s: none beyond 20 m/s, but the DEM's mass moves at 6 m/s > 5 m/s.
TEST(BlowUpGuard, TheWholeDemTooEnergeticIsAnExplosion) {
  Simulation sim(vp::test::one_material(), settings());
  for (int k = 0; k < 10; ++k) sim.add_sphere(Vec3(0.05 * k, 0, 0), 0.005, 0, Vec3(0, 0, 6));
  const GuardReport r = sim.check_guard(GuardSettings{});
  EXPECT_NEAR(r.rms_speed, 6.0, 1e-12);
  EXPECT_TRUE(has(r.violation, "moving at 6 m/s, beyond max_rms_speed 5 m/s")) << r.violation;
  EXPECT_TRUE(has(r.violation, "the bed is exploding")) << r.violation;
  GuardSettings loose;
  loose.max_rms_speed = 7.0;
  EXPECT_TRUE(sim.check_guard(loose).violation.empty());
}

// A sphere pressed 60 % of its radius into a plate: the overlap (from the last step's wall
// contacts) and the body are named.
TEST(BlowUpGuard, ASpherePressedIntoAWallBeyondMaxOverlapNamesTheBody) {
  Simulation sim(vp::test::one_material(), settings());
  const double r = 0.005;
  sim.add_mesh_body("share", vp::dem::rectangle_mesh(Vec3(-0.1, -0.1, 0), {0.2, 0, 0}, {0, 0.2, 0}),
                    0);
  const std::int64_t id = sim.add_sphere(Vec3(0, 0, 0.4 * r), r, 0);
  sim.step(1);
  GuardSettings half;
  half.max_overlap = 0.5;
  EXPECT_TRUE(sim.check_guard(GuardSettings{}).violation.empty());  // the default: the radius
  const GuardReport g = sim.check_guard(half);
  EXPECT_NEAR(g.max_overlap, 0.6, 1e-3);
  EXPECT_TRUE(has(g.violation, "particle id " + std::to_string(id))) << g.violation;
  EXPECT_TRUE(has(g.violation, "overlaps body 'share' by 59.99")) << g.violation;
  EXPECT_TRUE(has(g.violation, "beyond max_overlap 50 %")) << g.violation;
  EXPECT_TRUE(has(g.violation,
                  "forced into the soil faster than the soil can give way (the fastest, "
                  "'share', moves at 0 m/s)"))
      << g.violation;
}

}  // namespace
