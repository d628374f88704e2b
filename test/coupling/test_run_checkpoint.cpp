// Checkpoints of a coupled run (run_checkpoint.hpp): which checkpoint is complete and kept, the
// run key, the records cut back to a checkpoint, and a run restored from a checkpoint that
// continues bitwise as the uninterrupted one (bodies, wrenches, seeds, streamed soil).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "virtual_planter/coupling/coupled_run.hpp"
#include "virtual_planter/coupling/coupling_error.hpp"
#include "virtual_planter/coupling/run_checkpoint.hpp"

#include "case_text.hpp"
#include "temp_files.hpp"

namespace {

namespace fs = std::filesystem;
using vp::coupling::CheckpointStore;
using vp::coupling::CoupledCase;
using vp::test::error_of;
using vp::test::read_text;
using vp::test::replaced;

const std::string kRoot = VP_SOURCE_DIR;

void write_part(const CheckpointStore& store, const std::string& part, std::int64_t n) {
  vp::dem::BinaryWriter w = store.writer();
  w.put(n);
  store.write(part, n, w);
}

// A checkpoint is complete once every part has its file; each part deletes only its own files
// older than the newest complete one, so the newest complete checkpoint survives any order.
TEST(CheckpointStore, NewestCompleteCheckpointIsFoundAndKept) {
  const std::string dir = vp::test::temp_dir("ckp");
  const CheckpointStore store(dir, {"mbd", "dem"}, 42);
  EXPECT_FALSE(store.latest_complete());
  EXPECT_NE(error_of([&] { store.read_latest("mbd"); }).find("nothing to resume"),
            std::string::npos);
  write_part(store, "mbd", 10);
  EXPECT_FALSE(store.latest_complete());
  write_part(store, "dem", 10);
  EXPECT_EQ(*store.latest_complete(), 10);
  write_part(store, "mbd", 20);  // dem is killed before its 20
  EXPECT_EQ(*store.latest_complete(), 10);
  EXPECT_TRUE(fs::exists(store.path("mbd", 10)));
  write_part(store, "dem", 20);
  EXPECT_EQ(*store.latest_complete(), 20);
  EXPECT_FALSE(fs::exists(store.path("dem", 10)));
  EXPECT_TRUE(fs::exists(store.path("mbd", 10)));  // mbd prunes its own at its next write
  write_part(store, "mbd", 30);
  EXPECT_FALSE(fs::exists(store.path("mbd", 10)));
  EXPECT_TRUE(fs::exists(store.path("mbd", 20)));
  std::int64_t n = 0;
  vp::dem::BinaryReader r = store.read_latest("dem", &n);
  EXPECT_EQ(n, 20);
  EXPECT_EQ(r.get<std::int64_t>(), 20);
  r.finish();
  // Another run's key (another case or override) is refused, naming the file.
  const CheckpointStore other(dir, {"mbd", "dem"}, 43);
  const std::string e = error_of([&] { other.read_latest("dem"); });
  EXPECT_NE(e.find(store.path("dem", 20)), std::string::npos) << e;
  EXPECT_NE(e.find("checkpoint of another run"), std::string::npos) << e;
  EXPECT_NE(vp::coupling::run_key("a", "b"), vp::coupling::run_key("a", "c"));
  EXPECT_NE(vp::coupling::run_key("ab", ""), vp::coupling::run_key("a", "b"));
}

TEST(CheckpointStore, DueAtWholeMultiplesOfThePeriodBeforeTheEnd) {
  CoupledCase c = vp::coupling::load_case_file(kRoot + "/config/cases/towed_wheel.yaml", kRoot);
  EXPECT_EQ(vp::coupling::checkpoint_period(c), 0);
  EXPECT_FALSE(vp::coupling::checkpoint_due(c, 250));
  c.checkpoint_interval = 0.1;  // 250 steps of 4e-4 s; the run has 1750
  EXPECT_EQ(vp::coupling::checkpoint_period(c), 250);
  EXPECT_TRUE(vp::coupling::checkpoint_due(c, 250));
  EXPECT_FALSE(vp::coupling::checkpoint_due(c, 251));
  EXPECT_FALSE(vp::coupling::checkpoint_due(c, 0));
  EXPECT_TRUE(vp::coupling::checkpoint_due(c, 1500));
  EXPECT_FALSE(vp::coupling::checkpoint_due(c, 1750));  // the end: the outputs are final
}

// A record resumed at a checkpoint's byte count drops what was written after it.
TEST(RunRecords, ResumeCutsTheRecordBackToTheCheckpoint) {
  const std::string dir = vp::test::temp_dir("ckp");
  const std::string path = dir + "/seeds.csv";
  std::int64_t kept = 0;
  {
    vp::coupling::SeedRecord r(path);
    r.write(0.1, {{3, "wedge", {1, 2, 3}, {1, 0, 0, 0}, {0, 0, 0}, {0, 0, 0}}});
    kept = r.bytes();
    r.write(0.2, {{3, "wedge", {9, 9, 9}, {1, 0, 0, 0}, {0, 0, 0}, {0, 0, 0}}});
  }
  const std::string first = read_text(path);
  {
    vp::coupling::SeedRecord r(path, kept);
    EXPECT_EQ(r.bytes(), kept);
    r.write(0.2, {{3, "wedge", {9, 9, 9}, {1, 0, 0, 0}, {0, 0, 0}, {0, 0, 0}}});
  }
  EXPECT_EQ(read_text(path), first);
  EXPECT_NE(error_of([&] {
              vp::coupling::SeedRecord(path, kept + 10000);
            }).find("shorter than its checkpoint says"),
            std::string::npos);
  EXPECT_NE(error_of([&] { vp::coupling::SeedRecord(dir + "/none.csv", 0); }).find("missing"),
            std::string::npos);
}

// The towed wheel with a seed meter, seeds, sleep and streaming: restored from a checkpoint
// after 250 steps (seeds in the bin, soil entered, part of the bin still to enter), the run
// continues with states, wrenches and seeds bitwise equal to the uninterrupted run's.
TEST(RunCheckpoint, RestoredSidesContinueBitwise) {
  const std::string yaml = replaced(
      replaced(
          replaced(read_text(kRoot + "/config/cases/towed_wheel.yaml"), "  contact_bodies: [wheel]",
                   "  contact_bodies: [wheel]\n  seed_meter: {cells: 4, spacing: 0.01 m, "
                   "shape: mix, release_link: carriage, release_point: [0, 0, -0.03]}"),
          "  bodies: [{link: wheel, material: steel}]",
          "  bodies: [{link: wheel, material: steel}]\n"
          "  seeds: package://virtual_planter/config/seeds.yaml\n"
          "  seed_material: beads\n"
          "  sleep: {distance: 0.3 mm, time: 0.02 s, wake_distance: 20 mm, wake_speed: "
          "0.05 m/s, check_interval: 10}\n"
          "  stream: {ahead: 0.08 m, behind: 0.03 m, slab: 0.02 m}"),
      "time_step: 4e-5 s", "time_step: 3e-5 s");  // within the seeds' Rayleigh limit
  const CoupledCase c =
      vp::coupling::load_case(vp::config::ConfigNode::load_string(yaml, "case.yaml"), kRoot, kRoot);
  const std::string urdf = read_text(c.urdf_file);
  const auto shapes = vp::mbd::collision_shapes(urdf, "wheel.urdf", kRoot);
  const std::string dir = vp::test::temp_dir("ckp");
  const CheckpointStore store(dir, {"run"}, vp::coupling::run_key(yaml, urdf));
  constexpr int kSaveAt = 250, kEnd = 400;
  std::vector<vp::coupling::StepWrenches> wrenches;
  std::vector<vp::coupling::StepStates> states;
  std::vector<vp::coupling::SeedSnapshot> seeds;
  {
    vp::coupling::MbdSide mbd(c, urdf, "wheel.urdf", kRoot);
    vp::coupling::DemSide dem(c, shapes);
    for (int k = 0; k < kEnd; ++k) {
      if (k == kSaveAt) {
        vp::dem::BinaryWriter w = store.writer();
        mbd.save(w);
        dem.save(w);
        store.write("run", k, w);
      }
      states.push_back(mbd.states());
      wrenches.push_back(dem.advance(states.back()));
      mbd.apply(wrenches.back());
    }
    seeds = dem.seeds();
    ASSERT_GE(seeds.size(), 3u);
    // Streaming: part of the bin is still to enter.
    ASSERT_LT(std::int64_t(dem.simulation().particles().size()), dem.bin_spheres());
  }
  vp::coupling::MbdSide mbd(c, urdf, "wheel.urdf", kRoot);
  vp::coupling::DemSide dem(c, shapes);
  std::int64_t n = 0;
  vp::dem::BinaryReader r = store.read_latest("run", &n);
  ASSERT_EQ(n, kSaveAt);
  mbd.restore(r);
  dem.restore(r);
  r.finish();
  EXPECT_EQ(mbd.step(), kSaveAt);
  EXPECT_EQ(dem.next_step(), kSaveAt);
  for (int k = kSaveAt; k < kEnd; ++k) {
    const vp::coupling::StepStates s = mbd.states();
    ASSERT_EQ(s.time, states[k].time) << "step " << k;
    ASSERT_EQ(s.releases.size(), states[k].releases.size()) << "step " << k;
    ASSERT_TRUE(s.bodies[0].position == states[k].bodies[0].position) << "step " << k;
    ASSERT_TRUE(s.bodies[0].linear_velocity == states[k].bodies[0].linear_velocity);
    const vp::coupling::StepWrenches w = dem.advance(s);
    ASSERT_TRUE(w.bodies[0].force == wrenches[k].bodies[0].force) << "step " << k;
    ASSERT_TRUE(w.bodies[0].torque == wrenches[k].bodies[0].torque) << "step " << k;
    mbd.apply(w);
  }
  const auto after = dem.seeds();
  ASSERT_EQ(after.size(), seeds.size());
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    EXPECT_EQ(after[i].id, seeds[i].id);
    EXPECT_EQ(after[i].shape, seeds[i].shape);
    EXPECT_TRUE(after[i].position == seeds[i].position) << "seed " << seeds[i].id;
    EXPECT_TRUE(after[i].angular_velocity == seeds[i].angular_velocity);
  }
  // A checkpoint of the wheel does not fit a case with another time step.
  const CoupledCase finer = vp::coupling::load_case(
      vp::config::ConfigNode::load_string(replaced(yaml, "time_step: 3e-5 s", "time_step: 2e-5 s"),
                                          "case.yaml"),
      kRoot, kRoot);
  vp::coupling::MbdSide mbd2(finer, urdf, "wheel.urdf", kRoot);
  vp::coupling::DemSide dem2(finer, shapes);
  vp::dem::BinaryReader r2 = store.read("run", kSaveAt);
  mbd2.restore(r2);
  EXPECT_NE(error_of([&] { dem2.restore(r2); }).find("does not fit the case"), std::string::npos);
}

// A body forced into the soil at an absurd speed (the plate of plate_on_slider.yaml thrown down
// onto the beads at 8 m/s) stops the run with the DEM guard's diagnostic; the checkpoints
// written before are intact: the newest restores to its step, and running on from it meets the
// same stop, bitwise.
TEST(RunCheckpoint, BlowUpStopsWithTheDiagnosticAndKeepsTheLastGoodCheckpoint) {
  const std::string yaml =
      replaced(read_text(kRoot + "/config/cases/plate_on_slider.yaml"), "  contact_bodies: [plate]",
               "  contact_bodies: [plate]\n  initial_joints: [{joint: slider, "
               "position: 0 m, velocity: -8 m/s}]");
  CoupledCase c =
      vp::coupling::load_case(vp::config::ConfigNode::load_string(yaml, "case.yaml"), kRoot, kRoot);
  c.dem.guard.max_overlap = 0.5;   // the beads are elastic: half the radius is a blow-up
  c.checkpoint_interval = 0.0008;  // every 2 steps: the plate hits the beads within 5
  const std::string urdf = read_text(c.urdf_file);
  const auto shapes = vp::mbd::collision_shapes(urdf, "plate.urdf", kRoot);
  const std::string dir = vp::test::temp_dir("ckp");
  const CheckpointStore store(dir, {"run"}, vp::coupling::run_key(yaml, urdf));
  auto run = [&](vp::coupling::MbdSide& mbd, vp::coupling::DemSide& dem) {
    return error_of([&] {
      vp::coupling::run_in_process(mbd, dem, [&](const auto& s, const auto&) {
        if (!vp::coupling::checkpoint_due(c, s.step + 1)) return;
        vp::dem::BinaryWriter w = store.writer();
        mbd.save(w);
        dem.save(w);
        store.write("run", s.step + 1, w);
      });
    });
  };
  vp::coupling::MbdSide mbd(c, urdf, "plate.urdf", kRoot);
  vp::coupling::DemSide dem(c, shapes);
  const std::string e = run(mbd, dem);
  std::cout << e << "\n";
  EXPECT_NE(e.find("dem.guard: blow-up at t = "), std::string::npos) << e;
  EXPECT_NE(e.find("beyond max_"), std::string::npos) << e;
  EXPECT_NE(e.find("Likely cause"), std::string::npos) << e;
  EXPECT_NE(e.find("its last checkpoint (if any) is the last good state"), std::string::npos) << e;
  const std::int64_t stopped = mbd.step();
  EXPECT_LT(stopped, vp::coupling::step_count(c));
  std::int64_t n = 0;
  vp::dem::BinaryReader r = store.read_latest("run", &n);
  EXPECT_GT(n, 0);
  EXPECT_LE(n, stopped);
  vp::coupling::MbdSide mbd2(c, urdf, "plate.urdf", kRoot);
  vp::coupling::DemSide dem2(c, shapes);
  mbd2.restore(r);
  dem2.restore(r);
  r.finish();
  EXPECT_EQ(mbd2.step(), n);
  EXPECT_EQ(run(mbd2, dem2), e);  // the same stop at the same step, bitwise
  EXPECT_EQ(mbd2.step(), stopped);
}

}  // namespace
