// Cost control of the coupled DEM side (dem_side.hpp, dem.sleep and dem.stream): a towed wheel
// rolls over a bin that the DEM holds only near the wheel. Every sphere of the bin is accounted
// for at every step (still to enter, in the DEM, gone), the soil that enters ahead of the wheel
// settles without being thrown about, soil behind the wheel leaves the DEM, nothing is lost, and
// the wheel sinks and drags as on the plain bed.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <sstream>

#include "virtual_planter/config/config_node.hpp"
#include "virtual_planter/coupling/coupled_run.hpp"
#include "virtual_planter/mbd/urdf_collisions.hpp"

#include "case_text.hpp"

namespace {

using vp::coupling::CoupledCase;

const std::string kRoot = VP_SOURCE_DIR;

using vp::test::read_text;
using vp::test::replaced;

// config/cases/towed_wheel.yaml on a 0.7 m bin for `duration` (1 s: 0.28 m of travel); with
// cost control when `streamed`, the soil entering `ahead` of the wheel in slabs of `slab`.
CoupledCase wheel_case(bool streamed, const std::string& duration = "1.0 s",
                       const std::string& ahead = "0.06 m", const std::string& slab = "0.02 m") {
  std::string text = read_text(kRoot + "/config/cases/towed_wheel.yaml");
  text = replaced(text, "duration: 0.7 s", "duration: " + duration);
  text = replaced(text, "bed: {length: 0.45 m", "bed: {length: 0.7 m");
  if (streamed)
    text +=
        "  sleep: {distance: 0.02 mm, time: 0.03 s, wake_distance: 10 mm, wake_speed: 0.05 m/s,\n"
        "          check_interval: 20}\n"
        "  stream: {ahead: " +
        ahead + ", behind: 0.03 m, slab: " + slab + "}\n";
  return vp::coupling::load_case(vp::config::ConfigNode::load_string(text, "towed_wheel.yaml"),
                                 kRoot, kRoot);
}

struct WheelRun {
  double sinkage = 0.0;        // m, mean wheel centre height over the last 0.3 s
  double drag = 0.0;           // N, mean -fx over the last 0.3 s
  double fastest_ahead = 0.0;  // m/s, fastest soil sphere 20 mm or more ahead of the wheel
  std::int64_t largest_dem = 0;
  vp::coupling::RunSummary summary;
};

WheelRun run(bool streamed) {
  const CoupledCase c = wheel_case(streamed);
  const std::string urdf = read_text(c.urdf_file);
  vp::coupling::MbdSide mbd(c, urdf, c.urdf_file, kRoot);
  vp::coupling::DemSide dem(c, vp::mbd::collision_shapes(urdf, c.urdf_file, kRoot));
  WheelRun out;
  int samples = 0;
  vp::coupling::run_in_process(mbd, dem, [&](const auto& s, const auto& w) {
    const vp::dem::Simulation& sim = dem.simulation();
    const vp::dem::ParticleStore& p = sim.particles();
    EXPECT_EQ(std::int64_t(dem.soil_cloud(1).size()) + sim.lost_particles(), dem.bin_spheres())
        << "step " << s.step;
    out.largest_dem = std::max(out.largest_dem, std::int64_t(p.size()));
    const double front = s.bodies[0].position.x() + 0.1;  // wheel radius 0.1 m
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.position[i].x() > front + 0.02)
        out.fastest_ahead = std::max(out.fastest_ahead, p.velocity[i].norm());
    if (s.time < 0.7) return;
    out.sinkage += s.bodies[0].position.z();
    out.drag -= w.bodies[0].force.x();
    ++samples;
  });
  out.sinkage /= samples;
  out.drag /= samples;
  out.summary = vp::coupling::run_summary(dem, 0.0);
  return out;
}

TEST(DemSideStream, HoldsOnlyTheSoilNearTheWheelAndRollsItAsThePlainBed) {
  const WheelRun plain = run(false), streamed = run(true);
  const vp::coupling::RunSummary& s = streamed.summary;
  EXPECT_EQ(s.lost_particles, 0);
  EXPECT_EQ(s.bin_spheres, plain.summary.bin_spheres);
  EXPECT_GT(s.retired_particles, s.bin_spheres / 5) << "the soil behind the wheel should leave";
  EXPECT_LT(streamed.largest_dem, 0.7 * s.bin_spheres);
  EXPECT_LT(s.awake_particle_steps, 0.4 * plain.summary.particle_steps);
  // The soil that enters settles as the plain bed does at its start: nothing ahead of the wheel
  // is thrown about (a slab landing on soil that slumped into its place throws spheres at m/s).
  EXPECT_LT(streamed.fastest_ahead, 2.0 * plain.fastest_ahead);
  // The wheel as on the plain bed, within a fifth of a sphere radius (2.5 mm): the plain bed's
  // sinkage spreads over 0.19 mm between bed seeds 1-3, streamed - plain was +0.36, +0.01 and
  // +0.07 mm on them (2026-12-17), and a change of thread count alone moves it by 0.06 mm.
  EXPECT_NEAR(streamed.sinkage, plain.sinkage, 5e-4);
  EXPECT_NEAR(streamed.drag, plain.drag, 0.1 * std::abs(plain.drag) + 0.05);
  std::cout << "plain: sinkage " << plain.sinkage << " m, drag " << plain.drag
            << " N, fastest ahead " << plain.fastest_ahead << " m/s; streamed: " << streamed.sinkage
            << " m, " << streamed.drag << " N, " << streamed.fastest_ahead << " m/s, largest DEM "
            << streamed.largest_dem << " of " << s.bin_spheres << ", retired "
            << s.retired_particles << ", awake particle-steps " << s.awake_particle_steps
            << " against " << plain.summary.particle_steps << "\n";
}

TEST(DemSideStream, NothingStaysFrozenOnceTheWholeBedIsIn) {
  // Slabs of 0.4 m entering 0.2 m ahead of the wheel's front (0.22 m): two slabs take the whole
  // 0.7 m bed at the first step; the newest, from about 0.4 m on, is awake with the rest (the
  // bin's far wall holds it), not a frozen face the wheel would meet.
  const CoupledCase c = wheel_case(true, "4 ms", "0.2 m", "0.4 m");
  const std::string urdf = read_text(c.urdf_file);
  vp::coupling::MbdSide mbd(c, urdf, c.urdf_file, kRoot);
  vp::coupling::DemSide dem(c, vp::mbd::collision_shapes(urdf, c.urdf_file, kRoot));
  vp::coupling::run_in_process(mbd, dem);
  EXPECT_EQ(std::int64_t(dem.simulation().particles().size()), dem.bin_spheres());
  EXPECT_EQ(dem.simulation().awake_count(), dem.bin_spheres());
}

}  // namespace
