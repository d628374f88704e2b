// Sleeping particles (sleep_settings.hpp): a settled bed falls asleep and stays bitwise in place,
// a moving wall wakes exactly what lies in its grown box, a falling sphere wakes what it hits,
// a sphere resting on a sleeper sits at its Hertz overlap, retirement removes sleepers only,
// runs with sleep are deterministic and continue bitwise from a checkpoint, bad settings are
// refused.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "virtual_planter/dem/dem_error.hpp"
#include "virtual_planter/dem/simulation.hpp"
#include "virtual_planter/dem/triangle_mesh.hpp"

#include "material_builders.hpp"
#include "temp_files.hpp"

namespace {

using vp::dem::DemError;
using vp::dem::ParticleStore;
using vp::dem::Simulation;
using vp::dem::SimulationSettings;
using vp::dem::Vec3;

constexpr double kRadius = 0.002;  // m
constexpr double kSide = 0.04;     // m, the bed's square floor

SimulationSettings sleep_settings(int threads = 1) {
  SimulationSettings s;
  s.domain_min = Vec3(-0.05, -0.05, -0.01);
  s.domain_max = Vec3(0.09, 0.09, 0.1);
  s.time_step = 1e-5;
  s.skin = 5e-4;
  s.threads = threads;
  s.parallel_min_particles = 0;
  s.sleep.enabled = true;
  s.sleep.distance = 1e-5;
  s.sleep.time = 0.02;
  s.sleep.wake_distance = 0.005;
  s.sleep.wake_speed = 0.02;
  s.sleep.check_interval = 10;
  return s;
}

// A damped Hertz-Mindlin grain (restitution 0.3, friction 0.5).
Simulation make_sim(const SimulationSettings& s) {
  return Simulation(vp::test::one_material(vp::test::make_material("grain", 2500.0, 5e6, 0.3),
                                           vp::test::make_pair(0.3, 0.5, 0.05)),
                    s);
}

// A pyramid stack in a square box of side kSide: 10 x 10 spheres on the floor, 9 x 9 in their
// hollows, 8 x 8 in the hollows of those (a stable packing), settled for 0.4 s.
Simulation settled_bed(int threads = 1) {
  Simulation sim = make_sim(sleep_settings(threads));
  const double e = 0.005, h = 0.03;
  sim.add_mesh_body(
      "floor", vp::dem::rectangle_mesh({-e, -e, 0}, {kSide + 2 * e, 0, 0}, {0, kSide + 2 * e, 0}),
      0);
  sim.add_mesh_body("x0", vp::dem::rectangle_mesh({0, -e, -e}, {0, kSide + 2 * e, 0}, {0, 0, h}),
                    0);
  sim.add_mesh_body("x1",
                    vp::dem::rectangle_mesh({kSide, -e, -e}, {0, 0, h}, {0, kSide + 2 * e, 0}), 0);
  sim.add_mesh_body("y0", vp::dem::rectangle_mesh({-e, 0, -e}, {0, 0, h}, {kSide + 2 * e, 0, 0}),
                    0);
  sim.add_mesh_body("y1",
                    vp::dem::rectangle_mesh({-e, kSide, -e}, {kSide + 2 * e, 0, 0}, {0, 0, h}), 0);
  const double pitch = kSide / 10.0;  // 2 r: the floor layer just fits
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 10 - k; ++i)
      for (int j = 0; j < 10 - k; ++j)
        sim.add_sphere(Vec3(pitch * (0.5 + 0.5 * k + i), pitch * (0.5 + 0.5 * k + j),
                            kRadius * (1.0 + k * std::sqrt(2.0)) + 1e-5 * k),
                       kRadius, 0);
  sim.step(40000);
  return sim;
}

std::map<std::int64_t, Vec3> positions_by_id(const Simulation& sim) {
  std::map<std::int64_t, Vec3> out;
  const ParticleStore& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) out[p.id[i]] = p.position[i];
  return out;
}

TEST(Sleep, SettledBedFallsAsleepAndStaysPut) {
  Simulation sim = settled_bed();
  ASSERT_EQ(sim.awake_count(), 0) << "a settled bed should be asleep after 0.4 s";
  const auto before = positions_by_id(sim);
  const std::int64_t contacts = sim.contact_count();
  sim.step(5000);
  EXPECT_EQ(positions_by_id(sim), before);
  EXPECT_EQ(sim.contact_count(), contacts);
  EXPECT_EQ(sim.lost_particles(), 0);
  for (const Vec3& v : sim.particles().velocity) EXPECT_EQ(v, Vec3::Zero());
}

TEST(Sleep, MovingWallWakesWhatLiesInItsGrownBox) {
  Simulation sim = settled_bed();
  ASSERT_EQ(sim.awake_count(), 0);
  const auto before = positions_by_id(sim);
  // A plate 1 mm above the bed's top over x < 10 mm, moving up (away from the soil).
  double top = 0.0;
  for (const Vec3& x : sim.particles().position) top = std::max(top, x.z() + kRadius);
  const int plate = sim.add_mesh_body(
      "plate", vp::dem::rectangle_mesh({0, 0, 0}, {0.01, 0, 0}, {0, kSide, 0}), 0);
  sim.set_body_state(plate, Vec3(0, 0, top + 0.001), Eigen::Quaterniond::Identity(),
                     Vec3(0, 0, 1e-6), Vec3::Zero());
  sim.step(1);  // the first step's check
  const ParticleStore& p = sim.particles();
  const Eigen::AlignedBox3d grown(Vec3(-0.005, -0.005, top + 0.001 - 0.005),
                                  Vec3(0.015, kSide + 0.005, top + 0.001 + 0.005));
  int woken = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(bool(p.awake[i]), grown.contains(p.position[i])) << "sphere " << p.id[i];
    woken += p.awake[i];
  }
  EXPECT_GT(woken, 5);
  EXPECT_EQ(sim.awake_count(), woken);
  // The plate stops: the woken spheres settle and sleep again; the others never moved.
  sim.set_body_state(plate, Vec3(0, 0, top + 0.001), Eigen::Quaterniond::Identity(), Vec3::Zero(),
                     Vec3::Zero());
  sim.step(10000);
  EXPECT_EQ(sim.awake_count(), 0);
  const auto after = positions_by_id(sim);
  for (const auto& [id, x] : before) {
    if (!grown.contains(x)) {
      EXPECT_EQ(after.at(id), x) << "sphere " << id;
    }
  }
}

TEST(Sleep, FallingSphereWakesWhatItHitsAndSleepsOnTop) {
  Simulation sim = settled_bed();
  ASSERT_EQ(sim.awake_count(), 0);
  const auto before = positions_by_id(sim);
  double top = 0.0;
  for (const Vec3& x : sim.particles().position) top = std::max(top, x.z());
  const Vec3 drop(0.5 * kSide, 0.5 * kSide, top + 0.02);
  const std::int64_t id = sim.add_sphere(drop, kRadius, 0);
  std::int64_t most_awake = 0;
  for (int k = 0; k < 3000; ++k) {
    sim.step(10);
    most_awake = std::max(most_awake, sim.awake_count());
  }
  EXPECT_GT(most_awake, 2) << "the impact (about 0.6 m/s) should wake the spheres it hits";
  EXPECT_EQ(sim.awake_count(), 0) << "and everything should sleep again";
  const auto after = positions_by_id(sim);
  EXPECT_LT(after.at(id).z(), top + 2.0 * kRadius);
  EXPECT_GT(after.at(id).z(), top);
  // What lies beyond the reach of the impact never moved.
  for (const auto& [pid, x] : before) {
    if ((x - drop).head<2>().norm() > 0.015) {
      EXPECT_EQ(after.at(pid), x) << "sphere " << pid;
    }
  }
}

TEST(Sleep, SphereOnASleeperRestsAtItsHertzOverlap) {
  Simulation sim = make_sim(sleep_settings());
  sim.add_mesh_body("floor", vp::dem::rectangle_mesh({-0.01, -0.01, 0}, {0.02, 0, 0}, {0, 0.02, 0}),
                    0);
  sim.add_sphere(Vec3(0, 0, kRadius), kRadius, 0);
  sim.step(5000);
  ASSERT_EQ(sim.awake_count(), 0);
  const Vec3 bottom = sim.particles().position[0];
  const std::int64_t top = sim.add_sphere(bottom + Vec3(0, 0, 2 * kRadius), kRadius, 0);
  sim.step(20000);
  const auto x = positions_by_id(sim);
  EXPECT_EQ(x.at(0), bottom) << "the support slept through";
  // Hertz: F = 4/3 E* sqrt(R*) delta^3/2 = m g, E* = E / (2 (1 - nu^2)), R* = r / 2.
  const double e_star = 5e6 / (2.0 * (1.0 - 0.09));
  const double m = 2500.0 * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3);
  const double delta =
      std::pow(3.0 * m * 9.81 / (4.0 * e_star * std::sqrt(0.5 * kRadius)), 2.0 / 3);
  EXPECT_NEAR(2 * kRadius - (x.at(top) - bottom).norm(), delta, 0.01 * delta);
}

TEST(Sleep, RetirementRemovesSleepersOnly) {
  Simulation sim = settled_bed();
  ASSERT_EQ(sim.awake_count(), 0);
  const auto before = positions_by_id(sim);
  int behind = 0;
  for (const auto& [id, x] : before) behind += x.x() < 0.5 * kSide;
  const vp::dem::RetiredParticles gone = sim.retire_sleeping(0.5 * kSide);
  EXPECT_EQ(int(gone.id.size()), behind);
  for (std::size_t k = 0; k < gone.id.size(); ++k) {
    EXPECT_EQ(gone.position[k], before.at(gone.id[k]));
    EXPECT_EQ(gone.radius[k], kRadius);
  }
  EXPECT_EQ(sim.retired_particles(), behind);
  sim.step(1000);
  EXPECT_EQ(sim.particles().size(), before.size() - behind);
  EXPECT_EQ(sim.lost_particles(), 0);
  EXPECT_EQ(sim.retired_particles(), behind);
  // An awake sphere is never retired.
  sim.add_sphere(Vec3(0.01, 0.01, 0.05), kRadius, 0);
  EXPECT_EQ(sim.retire_sleeping(1.0).id.size(), before.size() - behind);
  sim.step(1);
  EXPECT_EQ(sim.particles().size(), 1u);
  EXPECT_EQ(sim.awake_count(), 1);
}

TEST(Sleep, RunsAreDeterministicAndContinueFromACheckpoint) {
  auto run = [](int threads) {
    Simulation sim = settled_bed(threads);
    sim.add_sphere(Vec3(0.5 * kSide, 0.5 * kSide, 0.03), kRadius, 0);
    sim.step(3000);
    return sim;
  };
  const Simulation a = run(2), b = run(2);
  EXPECT_EQ(a.particles().position, b.particles().position);
  EXPECT_EQ(a.particles().awake, b.particles().awake);
  const std::string path = vp::test::temp_path("sleep", "ckp");
  a.save_checkpoint(path);
  Simulation c = Simulation::load_checkpoint(path);
  Simulation d = a;
  c.step(2000);
  d.step(2000);
  EXPECT_EQ(c.particles().position, d.particles().position);
  EXPECT_EQ(c.particles().velocity, d.particles().velocity);
  EXPECT_EQ(c.particles().awake, d.particles().awake);
  EXPECT_EQ(c.particles().rest_time, d.particles().rest_time);
}

TEST(Sleep, BadSettingsAreRefused) {
  auto error = [](auto change) {
    SimulationSettings s = sleep_settings();
    change(s);
    try {
      make_sim(s);
    } catch (const DemError& e) {
      return std::string(e.what());
    }
    return std::string("nothing thrown");
  };
  EXPECT_EQ(error([](SimulationSettings& s) { s.sleep.distance = 0; }),
            "sleep distance 0 m must be in (0, inf)");
  EXPECT_EQ(error([](SimulationSettings& s) { s.sleep.wake_speed = -1; }),
            "sleep wake_speed -1 m/s must be in (0, inf)");
  EXPECT_EQ(error([](SimulationSettings& s) { s.sleep.check_interval = 0; }),
            "sleep check_interval 0 steps must be in [1, 1000000]");
  EXPECT_EQ(
      error([](SimulationSettings& s) { s.sleep.time = std::numeric_limits<double>::quiet_NaN(); }),
      "sleep time nan s must be in [0, inf)");
  SimulationSettings plain = sleep_settings();
  plain.sleep.enabled = false;
  Simulation sim = make_sim(plain);
  EXPECT_THROW(sim.retire_sleeping(0.0), DemError);
}

}  // namespace
