// The coupling layer without ROS: the case file, body matching, the lock-step checks of both
// sides, the DEM step that divides the MBD step, URDF collision geometry as DEM walls, and seed
// releases.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "virtual_planter/config/config_error.hpp"
#include "virtual_planter/coupling/body_match.hpp"
#include "virtual_planter/coupling/coupled_run.hpp"
#include "virtual_planter/coupling/coupling_error.hpp"
#include "virtual_planter/dem/step_ratio.hpp"
#include "virtual_planter/dem/triangle_mesh.hpp"

#include "case_text.hpp"

namespace {

using vp::coupling::CoupledCase;
using vp::coupling::CouplingError;

const std::string kRoot = VP_SOURCE_DIR;

using vp::test::error_of;
using vp::test::read_text;
using vp::test::replaced;

std::string plate_yaml() {
  return read_text(kRoot + "/config/cases/plate_on_slider.yaml");
}

CoupledCase case_from(const std::string& text) {
  return vp::coupling::load_case(vp::config::ConfigNode::load_string(text, "case.yaml"), kRoot,
                                 kRoot);
}

TEST(CoupledCase, LoadsThePlateCase) {
  const CoupledCase c =
      vp::coupling::load_case_file(kRoot + "/config/cases/plate_on_slider.yaml", kRoot);
  EXPECT_EQ(c.urdf_file, kRoot + "/urdf/cases/plate_on_slider.urdf");
  EXPECT_DOUBLE_EQ(c.duration, 0.4);
  EXPECT_DOUBLE_EQ(c.mbd.settings.time_step, 4e-4);
  EXPECT_EQ(vp::coupling::step_count(c), 1000);
  EXPECT_DOUBLE_EQ(c.dem.time_step, 4e-5);  // 4e-4 / 4e-5 is whole: unchanged
  EXPECT_EQ(c.dem.steps_per_mbd_step, 10);
  EXPECT_EQ(c.dem.requested_time_step, 4e-5);
  EXPECT_DOUBLE_EQ(c.dem.bed.size.mean_radius, 2.5e-3);
  EXPECT_EQ(c.dem.bed_material, "beads");
  ASSERT_EQ(c.dem.bodies.size(), 1u);
  EXPECT_EQ(c.dem.bodies[0].link, "plate");
  EXPECT_DOUBLE_EQ(c.dem.cloud_rate, 20.0);
}

TEST(CoupledCase, RejectsInconsistentOrUnknownEntries) {
  EXPECT_NE(error_of([] {
              case_from(replaced(plate_yaml(), "contact_bodies: [plate]",
                                 "contact_bodies: [plate, wheel]"));
            }).find("key 'dem.bodies': has no entry for contact body 'wheel'"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              case_from(replaced(plate_yaml(), "contact_bodies: [plate]", "contact_bodies: []"));
            }).find("contact_bodies"),
            std::string::npos);
  EXPECT_NE(
      error_of([] {
        case_from(replaced(plate_yaml(), "time_step: 4e-5 s", "time_step: 4e-5 s\n  tyme: 1"));
      }).find("tyme"),
      std::string::npos);
  EXPECT_NE(error_of([] {
              case_from(replaced(plate_yaml(), "time_step: 4e-5 s", "time_step: 4e-2 s"));
            }).find("dem.time_step"),
            std::string::npos);
}

// A scenario by distance: travel / drive speed is the duration, so another speed keeps the
// distance and the drive's joint starts at the drive's speed (velocity: drive); a duration
// beside travel wins (the launch's duration:=); travel without a drive, or velocity: drive on
// another joint, name the key.
TEST(CoupledCase, TravelAndDriveVelocityFollowTheDrivesSpeed) {
  const std::string quick = read_text(kRoot + "/config/scenarios/quick.yaml");
  const CoupledCase c = case_from(quick);
  EXPECT_DOUBLE_EQ(c.duration, 3.86 / 1.11);
  EXPECT_EQ(vp::coupling::step_count(c), 11592);
  ASSERT_EQ(c.mbd.initial_joints.size(), 1u);
  EXPECT_DOUBLE_EQ(c.mbd.initial_joints[0].velocity, 1.11);
  const std::string fast = replaced(quick, "speed: 1.11 m/s", "speed: 1.47 m/s");
  const CoupledCase f = case_from(fast);
  EXPECT_DOUBLE_EQ(f.duration, 3.86 / 1.47);
  EXPECT_DOUBLE_EQ(f.mbd.initial_joints[0].velocity, 1.47);
  EXPECT_DOUBLE_EQ(
      case_from(replaced(fast, "travel: 3.86 m", "travel: 3.86 m\nduration: 2 s")).duration, 2.0);
  EXPECT_NE(error_of([&] {
              case_from(replaced(quick, "{joint: traction_x, position: 0.37 m, velocity: drive}",
                                 "{joint: hanger, position: 0 rad, velocity: drive}"));
            }).find("velocity': is 'drive', but mbd.drive does not drive joint 'hanger'"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              case_from(replaced(plate_yaml(), "duration: 0.4 s", "travel: 1 m"));
            }).find("key 'travel': needs mbd.drive"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              case_from(replaced(plate_yaml(), "duration: 0.4 s", ""));
            }).find("key 'duration': is missing"),
            std::string::npos);
}

TEST(CoupledCase, CostControlAndOwnPairsAreRead) {
  const std::string extra =
      "  sleep: {distance: 0.3 mm, time: 30 ms, wake_distance: 30 mm, wake_speed: 0.05 m/s,\n"
      "          check_interval: 20}\n"
      "  stream: {ahead: 0.3 m, behind: 0.1 m, slab: 50 mm}\n"
      "  pairs:\n"
      "    - {materials: [beads, steel], model: hertz_mindlin, restitution: 0.4,\n"
      "       static_friction: 0.45, rolling_friction: 0.3}\n";
  const CoupledCase c = case_from(plate_yaml() + extra);
  EXPECT_TRUE(c.dem.sleep.enabled);
  EXPECT_DOUBLE_EQ(c.dem.sleep.distance, 3e-4);
  EXPECT_DOUBLE_EQ(c.dem.sleep.time, 0.03);
  EXPECT_DOUBLE_EQ(c.dem.sleep.wake_distance, 0.03);
  EXPECT_DOUBLE_EQ(c.dem.sleep.wake_speed, 0.05);
  EXPECT_EQ(c.dem.sleep.check_interval, 20);
  EXPECT_TRUE(c.dem.stream.enabled);
  EXPECT_DOUBLE_EQ(c.dem.stream.ahead, 0.3);
  EXPECT_DOUBLE_EQ(c.dem.stream.behind, 0.1);
  EXPECT_DOUBLE_EQ(c.dem.stream.slab, 0.05);
  ASSERT_EQ(c.dem.pairs.size(), 1u);
  EXPECT_EQ(c.dem.pairs[0].b, "steel");
  EXPECT_DOUBLE_EQ(c.dem.pairs[0].pair.static_friction, 0.45);
  const CoupledCase plain = case_from(plate_yaml());
  EXPECT_FALSE(plain.dem.sleep.enabled);
  EXPECT_FALSE(plain.dem.stream.enabled);
  EXPECT_NE(error_of([&] {
              case_from(plate_yaml() + "  stream: {ahead: 0.3 m, behind: 0.1 m, slab: 50 mm}\n");
            }).find("key 'dem.stream': needs dem.sleep"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              case_from(replaced(plate_yaml() + extra, "distance: 0.3 mm", "distance: 0 mm"));
            }).find("dem.sleep.distance"),
            std::string::npos);
  // A pair of a material the materials file lacks: named before any bed is made.
  const CoupledCase clay =
      case_from(replaced(plate_yaml() + extra, "[beads, steel]", "[beads, clay]"));
  const std::string urdf = read_text(clay.urdf_file);
  EXPECT_NE(error_of([&] {
              vp::coupling::DemSide(clay, vp::mbd::collision_shapes(urdf, "plate.urdf", kRoot));
            }).find("dem.pairs: unknown material 'clay'"),
            std::string::npos);
}

TEST(BodyMatch, NamesUnknownRepeatedAndMissingBodies) {
  const std::vector<std::string> expected = {"plate", "wheel"};
  const auto at = vp::coupling::match_bodies(expected, {"wheel", "plate"}, "w: ");
  EXPECT_EQ(at, (std::vector<std::size_t>{1, 0}));
  EXPECT_EQ(error_of([&] {
              vp::coupling::match_bodies(expected, {"plate", "disc"}, "w: ");
            }),
            "w: unknown body 'disc' (expected: plate, wheel)");
  EXPECT_EQ(error_of([&] {
              vp::coupling::match_bodies(expected, {"plate", "plate", "wheel"}, "w: ");
            }),
            "w: body 'plate' appears twice");
  EXPECT_EQ(error_of([&] { vp::coupling::match_bodies(expected, {"plate"}, "w: "); }),
            "w: body 'wheel' is missing");
}

TEST(LinkMesh, BoxAndCylinderFromTheUrdfInTheLinkFrame) {
  const auto plate = vp::mbd::collision_shapes(
      read_text(kRoot + "/urdf/cases/plate_on_slider.urdf"), "plate.urdf", kRoot);
  const vp::dem::TriangleMesh box = vp::coupling::link_mesh(plate, "plate");
  EXPECT_NEAR(vp::dem::mesh_volume(box), 0.08 * 0.08 * 0.01, 1e-12);
  const auto wheel = vp::mbd::collision_shapes(read_text(kRoot + "/urdf/cases/towed_wheel.urdf"),
                                               "wheel.urdf", kRoot);
  const vp::dem::TriangleMesh cyl = vp::coupling::link_mesh(wheel, "wheel");
  const int n = 64;
  EXPECT_NEAR(vp::dem::mesh_volume(cyl), 0.5 * n * 0.1 * 0.1 * std::sin(2 * M_PI / n) * 0.05,
              1e-12);
  // The URDF cylinder's axis (z) is turned onto y by the collision origin (roll 90 deg).
  Eigen::Vector3d lo = cyl.vertices[0], hi = cyl.vertices[0];
  for (const auto& v : cyl.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  EXPECT_NEAR(hi.y() - lo.y(), 0.05, 1e-12);
  EXPECT_NEAR(hi.x() - lo.x(), 0.2, 1e-12);
  EXPECT_NEAR(hi.z() - lo.z(), 0.2 * std::cos(M_PI / n), 1e-3);
  EXPECT_NE(error_of([&] {
              vp::coupling::link_mesh(wheel, "hub");
            }).find("link 'hub' has no <collision> geometry"),
            std::string::npos);
}

class Sides : public ::testing::Test {
 protected:
  void make(const std::string& yaml) {
    c_ = case_from(yaml);
    urdf_ = read_text(c_.urdf_file);
    mbd_ = std::make_unique<vp::coupling::MbdSide>(c_, urdf_, "plate.urdf", kRoot);
    dem_ = std::make_unique<vp::coupling::DemSide>(
        c_, vp::mbd::collision_shapes(urdf_, "plate.urdf", kRoot));
  }
  CoupledCase c_;
  std::string urdf_;
  std::unique_ptr<vp::coupling::MbdSide> mbd_;
  std::unique_ptr<vp::coupling::DemSide> dem_;
};

TEST_F(Sides, MbdSideRefusesAWrongStepOrBody) {
  make(plate_yaml());
  vp::coupling::StepWrenches w{3, 4e-4, {{"plate", {0, 0, 1}, {0, 0, 0}}}};
  EXPECT_NE(error_of([&] { mbd_->apply(w); }).find("expected step 0"), std::string::npos);
  w.step = 0;
  w.bodies[0].name = "disc";
  EXPECT_NE(error_of([&] { mbd_->apply(w); }).find("unknown body 'disc'"), std::string::npos);
  w.bodies.clear();
  EXPECT_NE(error_of([&] { mbd_->apply(w); }).find("body 'plate' is missing"), std::string::npos);
  w.bodies = {{"plate", {0, 0, NAN}, {0, 0, 0}}};
  EXPECT_NE(error_of([&] { mbd_->apply(w); }).find("non-finite"), std::string::npos);
  EXPECT_EQ(mbd_->step(), 0);  // nothing was applied
  EXPECT_THROW(vp::coupling::MbdSide(case_from(replaced(replaced(plate_yaml(), "[plate]", "[lid]"),
                                                        "link: plate", "link: lid")),
                                     urdf_, "plate.urdf", kRoot),
               CouplingError);
}

TEST_F(Sides, DemSideRefusesAWrongStepTimeOrBody) {
  make(plate_yaml());
  vp::coupling::StepStates s = mbd_->states();
  s.step = 1;
  EXPECT_NE(error_of([&] { dem_->advance(s); }).find("expected step 0"), std::string::npos);
  s.step = 0;
  s.time = 0.1;
  EXPECT_NE(error_of([&] { dem_->advance(s); }).find("does not follow"), std::string::npos);
  s.time = 0.0;
  s.bodies.clear();
  EXPECT_NE(error_of([&] { dem_->advance(s); }).find("body 'plate' is missing"), std::string::npos);
  s = mbd_->states();
  s.bodies[0].orientation.coeffs() *= 2.0;
  EXPECT_NE(error_of([&] { dem_->advance(s); }).find("non-unit quaternion"), std::string::npos);
  EXPECT_EQ(dem_->next_step(), 0);
}

// A release message is checked whole before anything of it is applied: outside the step's
// time, non-finite, an unknown shape, a seed number twice or released before.
TEST_F(Sides, DemSideRefusesABadReleaseBeforeApplyingAnything) {
  make(replaced(replaced(plate_yaml(), "time_step: 4e-5 s", "time_step: 4e-6 s"),
                "  bodies: [{link: plate, material: steel}]",
                "  bodies: [{link: plate, material: steel}]\n"
                "  seeds: package://virtual_planter/config/seeds.yaml"));
  vp::coupling::SeedReleaseData r;
  r.time = 2e-4;
  r.seed = 7;
  r.shape = "horse_tooth";
  r.position = {0.11, 0.04, 0.02};
  auto refused = [&](auto edit, std::size_t copies = 1) {
    vp::coupling::StepStates s = mbd_->states();
    vp::coupling::SeedReleaseData q = r;
    edit(q);
    s.releases.assign(copies, q);
    return error_of([&] { dem_->advance(s); });
  };
  EXPECT_NE(refused([](auto& q) { q.time = 5e-4; })
                .find("seed release 7: time 0.000500 s is "
                      "outside the step [0.000000, 0.000400]"),
            std::string::npos);
  EXPECT_NE(refused([](auto& q) { q.position.y() = NAN; }).find("seed release 7: a non-finite"),
            std::string::npos);
  EXPECT_NE(refused([](auto& q) { q.orientation.coeffs() *= 3.0; }).find("non-unit quaternion"),
            std::string::npos);
  EXPECT_NE(refused([](auto& q) { q.shape = "pumpkin"; }).find("shape 'pumpkin' is not in"),
            std::string::npos);
  EXPECT_NE(refused([](auto&) {}, 2).find("seed release 7: released before"), std::string::npos);
  EXPECT_EQ(dem_->next_step(), 0);  // nothing was applied
  EXPECT_TRUE(dem_->seeds().empty());
  EXPECT_EQ(dem_->simulation().time(), 0.0);
  vp::coupling::StepStates s = mbd_->states();
  s.releases = {r};
  mbd_->apply(dem_->advance(s));
  r.seed = 5;
  r.time = 6e-4;
  s = mbd_->states();
  s.releases = {r};
  EXPECT_NE(error_of([&] { dem_->advance(s); }).find("seed release 5: released before"),
            std::string::npos);
}

TEST_F(Sides, MbdSideRefusesAReplyForAnotherTime) {
  make(plate_yaml());
  const vp::coupling::StepWrenches w{0, 1.0, {{"plate", {0, 0, 1}, {0, 0, 0}}}};
  EXPECT_NE(error_of([&] {
              mbd_->apply(w);
            }).find("end time 1.000000 s is not the step's end 0.000400 s"),
            std::string::npos);
  EXPECT_EQ(mbd_->step(), 0);
}

// The blow-up guard's body bound (dem.guard.max_body_speed): a body arriving faster is named
// with its speed and the likely cause; the case's dem.guard sets the bounds.
TEST_F(Sides, ABodyBeyondMaxBodySpeedStopsTheRun) {
  make(plate_yaml());
  vp::coupling::StepStates s = mbd_->states();
  s.bodies[0].linear_velocity = {12.0, 0.0, 0.0};
  const std::string e = error_of([&] { dem_->advance(s); });
  EXPECT_NE(e.find("body 'plate' moves at 12.000000 m/s, beyond dem.guard.max_body_speed "
                   "10.000000 m/s"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("multibody is unstable"), std::string::npos) << e;
  EXPECT_EQ(dem_->next_step(), 0);
  const CoupledCase c =
      case_from(replaced(plate_yaml(), "  bodies: [{link: plate, material: steel}]",
                         "  bodies: [{link: plate, material: steel}]\n"
                         "  guard: {max_body_speed: 20 m/s, max_overlap: 0.2}"));
  EXPECT_EQ(c.dem.guard.max_body_speed, 20.0);
  EXPECT_EQ(c.dem.guard.max_overlap, 0.2);
  EXPECT_EQ(c.dem.guard.max_speed, 20.0);  // the default
  EXPECT_NE(error_of([&] {
              case_from(replaced(plate_yaml(), "  bodies: [{link: plate, material: steel}]",
                                 "  bodies: [{link: plate, material: steel}]\n"
                                 "  guard: {max_overlap: 2}"));
            }).find("max_overlap"),
            std::string::npos);
}

// N = ceil(h / dt_requested) with a relative tolerance of 1e-9: whole ratios stay as they are
// even where the division rounds up by an ulp (5e-4 / 5e-5 = 10.000000000000002).
TEST(CoupledCase, DemStepsPerMbdStepRoundUpOnlyRealFractions) {
  using vp::dem::dem_steps_per_mbd_step;
  EXPECT_EQ(dem_steps_per_mbd_step(3e-4, 9e-6), 34);  // 33.3: the reference study's pair
  EXPECT_EQ(dem_steps_per_mbd_step(5e-4, 5e-5), 10);
  EXPECT_EQ(dem_steps_per_mbd_step(3e-4, 1e-4), 3);
  EXPECT_EQ(dem_steps_per_mbd_step(3e-4, 4e-5), 8);       // 7.5
  EXPECT_EQ(dem_steps_per_mbd_step(3e-4, 2.999e-5), 11);  // 10.003: a real fraction
  EXPECT_EQ(dem_steps_per_mbd_step(3e-4, 5e-4), 1);       // above h: one DEM step of h
  EXPECT_THROW(dem_steps_per_mbd_step(3e-4, 0.0), std::invalid_argument);
  EXPECT_NE(error_of([&] {
              case_from(replaced(plate_yaml(), "time_step: 4e-5 s", "time_step: 1e-15 s"));
            }).find("dem.time_step"),
            std::string::npos);
}

// The reference study's steps, h = 3e-4 s and dt = 9e-6 s (33.3 DEM steps per MBD step), give
// dt = 3e-4 / 34, and every MBD step is exactly 34 DEM steps: the DEM clock meets the MBD clock
// at every step's end instead of alternating 33/33/34-step windows.
TEST_F(Sides, DemStepDividesTheMbdStepExactly) {
  make(replaced(replaced(plate_yaml(), "time_step: 4e-4 s", "time_step: 3e-4 s"),
                "time_step: 4e-5 s", "time_step: 9e-6 s"));
  EXPECT_EQ(c_.dem.steps_per_mbd_step, 34);
  EXPECT_EQ(c_.dem.time_step, 3e-4 / 34);
  EXPECT_EQ(c_.dem.requested_time_step, 9e-6);
  EXPECT_EQ(dem_->simulation().time_step(), 3e-4 / 34);
  EXPECT_EQ(vp::coupling::time_step_line(c_),
            "DEM time step 8.8235e-06 s = MBD step 0.0003 s / 34 (requested 9e-06 s)");
  const double dt = 3e-4 / 34;
  for (int k = 0; k < 30; ++k) {
    const double t0 = dem_->simulation().time();
    const std::int64_t p0 = dem_->particle_steps();
    const auto spheres = std::int64_t(dem_->simulation().particles().size());
    const vp::coupling::StepStates s = mbd_->states();
    mbd_->apply(dem_->advance(s));
    EXPECT_EQ(dem_->particle_steps() - p0, 34 * spheres) << "step " << k;
    EXPECT_NEAR(dem_->simulation().time() - t0, 34 * dt, 1e-12) << "step " << k;
    EXPECT_NEAR(dem_->simulation().time(), mbd_->multibody().time(), 1e-12) << "step " << k;
  }
  EXPECT_EQ(dem_->bed_lost_particles(), 0);
}

TEST_F(Sides, ReleasedSeedsEnterTheBinAndAreReported) {
  make(replaced(replaced(plate_yaml(), "time_step: 4e-5 s", "time_step: 4e-6 s"),
                "  bodies: [{link: plate, material: steel}]",
                "  bodies: [{link: plate, material: steel}]\n"
                "  seeds: package://virtual_planter/config/seeds.yaml"));
  vp::coupling::StepStates s = mbd_->states();
  vp::coupling::SeedReleaseData r;
  r.time = 2e-4;
  r.seed = 7;
  r.shape = "horse_tooth";
  r.position = {0.11, 0.04, 0.02};  // clear of the plate (x in [0.02, 0.10])
  r.linear_velocity = {0.0, 0.0, -1.0};
  s.releases.push_back(r);
  dem_->advance(s);
  const auto seeds = dem_->seeds();
  ASSERT_EQ(seeds.size(), 1u);
  EXPECT_EQ(seeds[0].id, 7);
  EXPECT_EQ(seeds[0].shape, "horse_tooth");
  // Injected at t = 2e-4 s and moved for the remaining 2e-4 s of the step, falling at ~1 m/s.
  EXPECT_NEAR(seeds[0].position.z(), 0.02 - 2e-4 * 1.0, 1e-5);
  r.shape = "pumpkin";
  r.seed = 8;
  r.time = 6e-4;
  s = mbd_->states();
  s.step = 1;
  s.time = 4e-4;
  s.releases = {r};
  EXPECT_NE(error_of([&] { dem_->advance(s); }).find("shape 'pumpkin'"), std::string::npos);
}

// config/cases/towed_wheel.yaml with a 4-cell seed meter releasing 50 mm below the carriage.
std::string towed_wheel_with_meter(const std::string& spacing, const std::string& shape) {
  return replaced(read_text(kRoot + "/config/cases/towed_wheel.yaml"), "  contact_bodies: [wheel]",
                  "  contact_bodies: [wheel]\n  seed_meter: {cells: 4, spacing: " + spacing +
                      ", shape: " + shape +
                      ", release_link: carriage, release_point: [0, 0, -0.05]}");
}

TEST(MbdSideMeter, ReleasesOneSeedPerSpacingOfTravelFromTheReleasePoint) {
  // The towed wheel's carriage starts at x = 0.12 m and is driven to 0.3 m/s over 0.1 s: it has
  // travelled 0.015 + 0.3 (t - 0.1) m at t >= 0.1 s, so with a spacing of 0.05 m the first two
  // seeds leave at t = 0.2167 s and 0.3833 s, 0.05 m below the carriage origin.
  const std::string yaml = towed_wheel_with_meter("0.05 m", "spherical");
  const CoupledCase c = case_from(yaml);
  vp::coupling::MbdSide mbd(c, read_text(c.urdf_file), "wheel.urdf", kRoot);
  std::vector<vp::coupling::SeedReleaseData> releases;
  while (mbd.multibody().time() < 0.5) {
    const vp::coupling::StepStates s = mbd.states();
    for (const auto& r : s.releases) {
      EXPECT_GE(r.time, s.time);
      EXPECT_LE(r.time, s.time + s.duration);
      releases.push_back(r);
    }
    vp::coupling::StepWrenches w{s.step, s.time + s.duration, {{"wheel", {0, 0, 0}, {0, 0, 0}}}};
    mbd.apply(w);
  }
  ASSERT_EQ(releases.size(), 2u);
  const double times[2] = {0.1 + (0.05 - 0.015) / 0.3, 0.1 + (0.10 - 0.015) / 0.3};
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(releases[k].seed, k);
    EXPECT_EQ(releases[k].shape, "spherical");
    EXPECT_NEAR(releases[k].time, times[k], 1e-9);
    // Within one step of travel, v h = 0.12 mm: the MBD's semi-implicit Euler position leads the
    // trapezoidal travel the meter integrates by v h / 2.
    EXPECT_NEAR(releases[k].position.x(), 0.12 + 0.05 * (k + 1), 0.3 * 4e-4);
    EXPECT_NEAR(releases[k].position.z(), 0.105 - 0.05, 1e-9);
    EXPECT_NEAR(releases[k].linear_velocity.x(), 0.3, 1e-9);
  }
  EXPECT_NE(error_of([&] {
              case_from(replaced(replaced(yaml,
                                          "  drive: {joint: traction, speed: 0.3 m/s, "
                                          "ramp_time: 0.1 s}\n",
                                          ""),
                                 "", ""));
            }).find("needs a drive"),
            std::string::npos);
}

// shape: mix releases every shape of the seeds file in turn (seed k: shapes[k % 4]).
TEST(MbdSideMeter, MixReleasesTheSeedsFilesShapesInTurn) {
  std::string yaml = towed_wheel_with_meter("0.01 m", "mix");
  EXPECT_NE(error_of([&] { case_from(yaml); }).find("'mix' needs dem.seeds"), std::string::npos);
  yaml = replaced(yaml, "  bodies: [{link: wheel, material: steel}]",
                  "  bodies: [{link: wheel, material: steel}]\n"
                  "  seeds: package://virtual_planter/config/seeds.yaml");
  const CoupledCase c = case_from(yaml);
  const std::vector<std::string> shapes{"horse_tooth", "spherical", "wedge", "irregular"};
  EXPECT_EQ(c.mbd.seed_meter->shapes, shapes);
  vp::coupling::MbdSide mbd(c, read_text(c.urdf_file), "wheel.urdf", kRoot);
  std::vector<std::string> released;
  while (released.size() < 6 && mbd.multibody().time() < 1.0) {
    const vp::coupling::StepStates s = mbd.states();
    for (const auto& r : s.releases) released.push_back(r.shape);
    mbd.apply({s.step, s.time + s.duration, {{"wheel", {0, 0, 0}, {0, 0, 0}}}});
  }
  ASSERT_GE(released.size(), 6u);
  for (std::size_t k = 0; k < released.size(); ++k) EXPECT_EQ(released[k], shapes[k % 4]) << k;
}

// seed_meter.seeds: the meter keeps turning, but only the first N seeds are released.
TEST(MbdSideMeter, ReleasesOnlyTheFirstNSeeds) {
  const std::string yaml =
      replaced(towed_wheel_with_meter("0.01 m", "spherical"), "release_point: [0, 0, -0.05]}",
               "release_point: [0, 0, -0.05], seeds: 3}");
  const CoupledCase c = case_from(yaml);
  EXPECT_EQ(c.mbd.seed_meter->max_seeds, 3);
  vp::coupling::MbdSide mbd(c, read_text(c.urdf_file), "wheel.urdf", kRoot);
  std::vector<std::int64_t> released;
  while (mbd.multibody().time() < 0.5) {  // 0.1 m of travel: 10 cells pass the release point
    const vp::coupling::StepStates s = mbd.states();
    for (const auto& r : s.releases) released.push_back(r.seed);
    mbd.apply({s.step, s.time + s.duration, {{"wheel", {0, 0, 0}, {0, 0, 0}}}});
  }
  EXPECT_EQ(released, (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_NE(error_of([&] {
              case_from(replaced(yaml, "seeds: 3}", "seeds: -1}"));
            }).find("mbd.seed_meter.seeds"),
            std::string::npos);
}

// initial_joints take units of the joint's kind (as the case header documents): lengths and
// speeds for prismatic joints, angles and angular speeds for revolute ones; bare numbers are SI.
TEST(MbdSideInitialJoints, TakeUnitsOfTheJointKind) {
  const std::string yaml = read_text(kRoot + "/config/cases/towed_wheel.yaml");
  auto with_joints = [&](const std::string& joints) {
    return case_from(replaced(yaml, "  contact_bodies: [wheel]",
                              "  contact_bodies: [wheel]\n  initial_joints:\n" + joints));
  };
  const CoupledCase c = with_joints(
      "    - {joint: lift, position: 2 mm, velocity: -5 mm/s}\n"
      "    - {joint: wheel_axle, position: 90 deg, velocity: 3}\n");
  ASSERT_EQ(c.mbd.initial_joints.size(), 2u);
  EXPECT_DOUBLE_EQ(c.mbd.initial_joints[0].position, 0.002);
  EXPECT_DOUBLE_EQ(c.mbd.initial_joints[0].velocity, -0.005);
  EXPECT_DOUBLE_EQ(c.mbd.initial_joints[1].position, M_PI / 2);
  const std::string urdf = read_text(c.urdf_file);
  const vp::coupling::MbdSide mbd(c, urdf, "wheel.urdf", kRoot);
  EXPECT_NEAR(mbd.multibody().joint_state("lift").position, 0.002, 1e-12);
  EXPECT_NEAR(mbd.multibody().joint_state("lift").velocity, -0.005, 1e-12);
  EXPECT_NEAR(mbd.multibody().joint_state("wheel_axle").position, M_PI / 2, 1e-12);
  EXPECT_NEAR(mbd.multibody().joint_state("wheel_axle").velocity, 3.0, 1e-12);
  const std::string wrong = error_of([&] {
    vp::coupling::MbdSide(with_joints("    - {joint: lift, position: 5 deg}\n"), urdf, "wheel.urdf",
                          kRoot);
  });
  EXPECT_NE(wrong.find("joint 'lift' is prismatic"), std::string::npos) << wrong;
  EXPECT_NE(error_of([&] {
              with_joints("    - {joint: lift, position: 2 mm, velocity: 1 rad/s}\n");
            }).find("mixes angular and linear units"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              with_joints("    - {joint: lift, position: 2 kg}\n");
            }).find("initial_joints[0].position"),
            std::string::npos);
}

// The seeds' Rayleigh limit is checked when the DEM side is built, for every shape of the seeds
// file, before the bed is made: not at the first release, minutes into the run.
TEST(DemSideSeeds, RefusesATimeStepTooLargeForTheSeedsAtStart) {
  const CoupledCase c =
      case_from(replaced(plate_yaml(), "  bodies: [{link: plate, material: steel}]",
                         "  bodies: [{link: plate, material: steel}]\n"
                         "  seeds: package://virtual_planter/config/seeds.yaml"));
  const std::string urdf = read_text(c.urdf_file);
  const std::string e = error_of([&] {
    vp::coupling::DemSide(c, vp::mbd::collision_shapes(urdf, "plate.urdf", kRoot),
                          [](const std::string& line) { ADD_FAILURE() << "bed made: " << line; });
  });
  EXPECT_NE(e.find("dem.time_step: seeds of " + kRoot + "/config/seeds.yaml"), std::string::npos)
      << e;
  EXPECT_NE(e.find("time step 4e-05 s exceeds 0.3 of the Rayleigh time step"), std::string::npos)
      << e;
  EXPECT_NE(e.find("of material 'maize'"), std::string::npos) << e;
}

// dem.seed_material replaces the seeds file's material: in the time-step check at start (and in
// the seeds made); it needs dem.seeds and a material of the materials file.
TEST(DemSideSeeds, SeedMaterialReplacesTheSeedsFilesMaterial) {
  const std::string seeds =
      replaced(replaced(plate_yaml(), "time_step: 4e-5 s", "time_step: 3e-5 s"),
               "  bodies: [{link: plate, material: steel}]",
               "  bodies: [{link: plate, material: steel}]\n"
               "  seeds: package://virtual_planter/config/seeds.yaml");
  const std::string urdf = read_text(kRoot + "/urdf/cases/plate_on_slider.urdf");
  const auto shapes = vp::mbd::collision_shapes(urdf, "plate.urdf", kRoot);
  // maize (1.4e8 Pa) needs dt <= 4.7e-6 s; beads (5e6 Pa) allow the 2.86e-5 s of this case.
  EXPECT_NE(error_of([&] {
              vp::coupling::DemSide(case_from(seeds), shapes);
            }).find("of material 'maize'"),
            std::string::npos);
  const CoupledCase soft = case_from(seeds + "  seed_material: beads\n");
  EXPECT_EQ(soft.dem.seed_material, "beads");
  EXPECT_EQ(error_of([&] { vp::coupling::DemSide(soft, shapes); }), "(no error)");
  EXPECT_NE(error_of([&] {
              vp::coupling::DemSide(case_from(seeds + "  seed_material: wood\n"), shapes);
            }).find("dem.seed_material: material 'wood' is not in"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              case_from(plate_yaml() + "  seed_material: beads\n");
            }).find("needs dem.seeds"),
            std::string::npos);
}

// seeds.csv: one row per seed and write, 17 digits (read back exactly); summary.json: the run's
// figures; a seed has landed when at rest (< 0.05 m/s) below z = 0.
TEST(RunOutputs, SeedRecordSummaryAndLandedSeeds) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("vp_outputs_" + std::to_string(getpid())))
          .string();
  std::filesystem::create_directories(dir);
  std::vector<vp::coupling::SeedSnapshot> seeds(2);
  seeds[0] = {3, "wedge", {0.1, 0.2, -0.0123456789012345}, {1, 0, 0, 0}, {0.01, 0, 0}, {0, 1, 0}};
  seeds[1] = {4, "spherical", {0.3, 0.0, 0.2}, {0, 0, 1, 0}, {0, 0, -1.5}, {0, 0, 0}};
  {
    vp::coupling::SeedRecord record(dir + "/seeds.csv");
    record.write(0.02, seeds);
  }
  EXPECT_EQ(read_text(dir + "/seeds.csv"),
            "time,seed,shape,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz\n"
            "0.02,3,wedge,0.10000000000000001,0.20000000000000001,-0.012345678901234501,1,0,0,0,"
            "0.01,0,0,0,1,0\n"
            "0.02,4,spherical,0.29999999999999999,0,0.20000000000000001,0,0,1,0,0,0,-1.5,0,0,0\n");
  EXPECT_EQ(vp::coupling::landed_seeds(seeds), 1);
  vp::coupling::RunSummary s;
  s.spheres = 10;
  s.mbd_steps = 2;
  s.dem_steps = 16;
  s.sim_time = 6e-4;
  s.wall_time = 2.0;
  s.particle_steps = 160;
  s.seeds_released = 2;
  s.seeds_landed = 1;
  s.bin_spheres = 9;
  s.awake_particle_steps = 40;
  s.retired_particles = 3;
  s.activity = {{0.0003, 10, 8, 0.5}, {0.0006, 10, 4, 2.0}};
  vp::coupling::write_summary(dir + "/summary.json", s);
  EXPECT_EQ(read_text(dir + "/summary.json"),
            "{\"spheres\": 10, \"bin_spheres\": 9, \"mbd_steps\": 2, \"dem_steps\": 16, "
            "\"sim_time\": 0.0006, \"wall_time\": 2, \"particle_steps\": 160, "
            "\"particle_steps_per_s\": 80, \"awake_particle_steps\": 40, "
            "\"awake_particle_steps_per_s\": 20, \"bed_lost_particles\": 0, \"lost_particles\": 0, "
            "\"retired_particles\": 3, \"seeds_released\": 2, \"seeds_landed\": 1, "
            "\"activity\": [[0.0003, 10, 8, 0.5], [0.0006, 10, 4, 2]], "
            "\"guard\": {\"max_speed\": 0, \"rms_speed\": 0, \"max_overlap\": 0}}\n");
  // inputs/: the case as run, the URDF, the files it names and the versions with the bed seed.
  const CoupledCase plate = case_from(plate_yaml());
  vp::coupling::save_inputs(dir, plate_yaml(), "<robot/>", plate);
  EXPECT_EQ(read_text(dir + "/inputs/case.yaml"), plate_yaml());
  EXPECT_EQ(read_text(dir + "/inputs/robot_description.urdf"), "<robot/>");
  EXPECT_EQ(read_text(dir + "/inputs/materials_beads.yaml"),
            read_text(kRoot + "/config/cases/materials_beads.yaml"));
  const std::string versions = read_text(dir + "/inputs/versions.txt");
  EXPECT_EQ(versions.rfind("virtual_planter 0.1.0, source commit ", 0), 0u) << versions;
  EXPECT_NE(versions.find("\nEigen 3."), std::string::npos) << versions;
  EXPECT_NE(versions.find("\nBullet 3."), std::string::npos) << versions;
  EXPECT_NE(versions.find("\nbed random seed (dem.bed.seed) 1\n"), std::string::npos) << versions;
  EXPECT_THROW(vp::coupling::SeedRecord("/nonexistent/dir/seeds.csv"), CouplingError);
  EXPECT_TRUE(vp::coupling::due_at(0.019, 0.021, 50.0));
  EXPECT_FALSE(vp::coupling::due_at(0.021, 0.039, 50.0));
  std::filesystem::remove_all(dir);
}

TEST(ProgressLine, ShowsTimePercentRateAndEta) {
  EXPECT_EQ(vp::coupling::progress_line(0.1, 0.4, 2.0, 20000000),
            "t = 0.100 / 0.400 s (25.0 %), real-time factor 0.05, 1e+07 particle-steps/s, "
            "ETA 6 s");
}

}  // namespace
