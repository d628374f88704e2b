// SeedEventTracker (seed_events.hpp) on synthetic seed paths and machine poses: the machine
// moves at 1 m/s (discs at x = t - 1.005 m, press wheel at t - 1.505 m), samples every 20 ms,
// default thresholds; piecewise paths whose boundaries fall between samples, so that every
// event is at a known sample and every displacement is exact.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "virtual_planter/metrics/seed_events.hpp"

using vp::metrics::EventSettings;
using vp::metrics::PartsX;
using vp::metrics::SeedEvents;
using vp::metrics::SeedEventTracker;
using vp::metrics::SeedSample;

namespace {

const double kDt = 0.02;
const Eigen::Vector3d kP0(0.0, 0.0, -0.05);
const Eigen::Vector3d kCoverVelocity(0.1, 0.02, -0.05);    // 1.15 s to 1.25 s
const Eigen::Vector3d kP1 = kP0 + 0.1 * kCoverVelocity;    // at rest from 1.25 s
const Eigen::Vector3d kCompactVelocity(0.0, 0.0, -0.1);    // 1.71 s to 1.81 s
const Eigen::Vector3d kP2 = kP1 + 0.1 * kCompactVelocity;  // at rest from 1.81 s

PartsX parts(double t) {
  return {t - 1.005, t - 1.505};
}

// Seed 3: falls until 0.31 s, rests at P0, is pushed by the covering, rests, is pressed down
// after the press wheel passed, rests.
SeedSample seed_a(double t) {
  SeedSample s{3, "wedge", {}};
  if (t < 0.31)
    s.position = kP0 + (0.31 - t) * Eigen::Vector3d(0, 0, 1);  // falling at 1 m/s
  else if (t < 1.15)
    s.position = kP0;
  else if (t < 1.25)
    s.position = kP0 + (t - 1.15) * kCoverVelocity;  // 2.27 mm per sample
  else if (t < 1.71)
    s.position = kP1;
  else if (t < 1.75)
    s.position = kP1 + (t - 1.71) * kCompactVelocity;  // 5 mm per sample
  else
    s.position = kP2;
  return s;
}

// Seed 5: creeps forward at 0.05 m/s (1 mm per sample, 5 mm per rest time): never at rest.
SeedSample seed_b(double t) {
  return {5, "horse_tooth", {0.5 + 0.05 * t, 0.0, -0.05}};
}

// Seed 7: from 1.0 s at rest far ahead (x = 1.5 m): only t1 before the run ends.
SeedSample seed_c() {
  return {7, "wedge", {1.5, 0.01, -0.05}};
}

std::vector<SeedEvents> run(SeedEventTracker& tracker, int samples) {
  for (int k = 0; k <= samples; ++k) {
    const double t = k * kDt;
    std::vector<SeedSample> seeds{seed_a(t), seed_b(t)};
    if (t >= 1.0) seeds.push_back(seed_c());
    tracker.add(t, parts(t), seeds);
  }
  tracker.finish();
  return tracker.seeds();
}

}  // namespace

TEST(SeedEvents, EventsAtTheRightSamplesAndExactDisplacements) {
  SeedEventTracker tracker{EventSettings{}};
  const std::vector<SeedEvents> seeds = run(tracker, 100);  // 0 to 2 s
  ASSERT_EQ(seeds.size(), 3u);
  const SeedEvents& a = seeds[0];
  EXPECT_EQ(a.id, 3);
  EXPECT_EQ(a.shape, "wedge");
  // t1: at P0 from the 0.32 s sample (10 mm from the last falling one), at rest 0.1 s later;
  //     the discs reach x = 0 at 1.145 s.
  // t2: first sample with t - 1.005 - 0.25 >= x(t): 1.28 s (x = 0.01 m, after the push).
  // t3: the push moves the seed 1.1 mm by 1.16 s (within 2 mm: the rest goes on), then 2.3 mm
  //     per sample; its last new anchor is the 1.24 s sample (P1 is 1.1 mm from it), so at
  //     rest counting from t2 at 1.38 s.
  // t4: the wheel passes x = 0.01 m at 1.665 s (sample 1.68 s); the press from 1.71 s starts
  //     new anchors at 1.72, 1.74 and 1.76 s (P2), so at rest at 1.86 s.
  const double expected_time[4] = {0.42, 1.28, 1.38, 1.86};
  for (int k = 0; k < 4; ++k) {
    EXPECT_TRUE(a.reached[k]) << "t" << k + 1;
    EXPECT_NEAR(a.time[k], expected_time[k], 1e-9) << "t" << k + 1;
  }
  EXPECT_TRUE(a.complete());
  EXPECT_EQ(a.incomplete, "");
  EXPECT_LT((a.position[0] - kP0).norm(), 1e-15);
  EXPECT_LT((a.cover() - (kP1 - kP0)).norm(), 1e-12);  // p(1.28) - p(0.42)
  EXPECT_LT((a.compaction() - (kP2 - kP1)).norm(), 1e-12);
  EXPECT_LT((a.last_position - kP2).norm(), 1e-15);

  const SeedEvents& b = seeds[1];  // never at rest: only t2 (1.86 s), with reasons
  EXPECT_FALSE(b.reached[0]);
  EXPECT_TRUE(b.reached[1]);
  EXPECT_NEAR(b.time[1], 1.86, 1e-9);
  EXPECT_FALSE(b.reached[2]);
  EXPECT_FALSE(b.reached[3]);
  EXPECT_FALSE(b.complete());
  EXPECT_FALSE(b.ever_at_rest);
  EXPECT_NE(b.incomplete.find("t1 missing: the discs reached it before it came to rest"),
            std::string::npos)
      << b.incomplete;
  EXPECT_NE(b.incomplete.find("t3 missing"), std::string::npos) << b.incomplete;
  EXPECT_NE(b.incomplete.find("t4 missing: the press wheel has not passed it"), std::string::npos)
      << b.incomplete;
  EXPECT_NE(b.incomplete.find("the run ended at t = 2"), std::string::npos) << b.incomplete;

  const SeedEvents& c = seeds[2];  // at rest from 1.0 s: t1 at 1.1 s, nothing else
  EXPECT_TRUE(c.reached[0]);
  EXPECT_NEAR(c.time[0], 1.1, 1e-9);
  EXPECT_TRUE(c.ever_at_rest);
  EXPECT_FALSE(c.reached[1] || c.reached[2] || c.reached[3]);
  EXPECT_NE(c.incomplete.find("t2 missing: the discs have not passed it"), std::string::npos);
}

TEST(SeedEvents, ThresholdsComeFromTheSettings) {
  // A longer rest time moves t1 by the difference; discs that reach farther come to seed 3
  // before it rests.
  EventSettings longer;
  longer.rest_time = 0.2;
  SeedEventTracker tracker(longer);
  const std::vector<SeedEvents> seeds = run(tracker, 100);
  EXPECT_NEAR(seeds[0].time[0], 0.52, 1e-9);
  EventSettings far;
  far.discs_reach = -0.9;  // 0.9 m ahead of their frames: at x = 0 at 0.105 s, before seed 3 rests
  far.discs_passed = -0.85;
  SeedEventTracker t2(far);
  const std::vector<SeedEvents> s2 = run(t2, 100);
  EXPECT_FALSE(s2[0].reached[0]);
  EXPECT_NE(s2[0].incomplete.find("discs reached it before it came to rest"), std::string::npos);
}

TEST(SeedEvents, BadSamplesAreRefusedAndLeaveTheTrackerUnchanged) {
  SeedEventTracker tracker{EventSettings{}};
  tracker.add(0.0, parts(0.0), {seed_a(0.0)});
  auto message = [&](double t, const PartsX& p, const std::vector<SeedSample>& s) {
    try {
      tracker.add(t, p, s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "accepted t = " << t;
    return std::string();
  };
  EXPECT_NE(message(0.0, parts(0.0), {seed_a(0.0)}).find("out of order"), std::string::npos);
  EXPECT_NE(message(0.02, parts(0.02), {seed_a(0.02), seed_a(0.02)}).find("seed 3 appears twice"),
            std::string::npos);
  SeedSample bad = seed_a(0.02);
  bad.position.x() = std::nan("");
  EXPECT_NE(message(0.02, parts(0.02), {bad}).find("seed 3 has a non-finite"), std::string::npos);
  EXPECT_NE(message(std::nan(""), parts(0.02), {}).find("non-finite"), std::string::npos);
  // Unchanged: the next good sample is accepted and the seed's track continues.
  tracker.add(0.02, parts(0.02), {seed_a(0.02)});
  EXPECT_EQ(tracker.seeds().size(), 1u);
  EXPECT_NEAR(tracker.seeds()[0].last_time, 0.02, 1e-15);
}

TEST(SeedEvents, ARestThatBeganBeforeTheDiscsArrivedIsT1EvenIfConfirmedAfter) {
  // Seed 9 comes to rest at x = 1.2 m from 2.30 s; the discs (x = t - 1.005) reach it at
  // 2.345 s, before the rest is 0.1 s long (2.40 s): t1 at 2.40 s all the same. Seed 10 comes
  // to rest only at 2.36 s, after the discs reached it: no t1.
  SeedEventTracker tracker{EventSettings{}};
  for (int k = 100; k <= 130; ++k) {
    const double t = k * kDt;
    const double x9 = t < 2.29 ? 1.2 + 0.5 * (2.29 - t) : 1.2;
    const double x10 = t < 2.35 ? 1.2 + 0.5 * (2.35 - t) : 1.2;
    tracker.add(t, parts(t), {{9, "wedge", {x9, 0, -0.05}}, {10, "wedge", {x10, 0, -0.05}}});
  }
  const std::vector<SeedEvents> s = tracker.seeds();
  EXPECT_TRUE(s[0].reached[0]);
  EXPECT_NEAR(s[0].time[0], 2.40, 1e-9);
  EXPECT_FALSE(s[1].reached[0]);
}
