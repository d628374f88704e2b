// Seed events (../shared/design.md, "Measurements"; ../shared/reference_study.md): each seed
// followed from the furrow floor through covering and compaction. SI units, world frame
// (x = travel, z up, the original soil surface at z = 0).
//
// Input, in time order: samples of every seed (centre of mass) and the machine's parts along
// x at the same time (the discs' and the press wheel's link frames, from tf).
// Definitions (EventSettings holds the thresholds):
//  - at rest at time t: the seed has stayed within rest_distance of the place where its rest
//    began (its anchor: the first sample farther than rest_distance from the previous anchor
//    starts a new one) for at least rest_time (the event is at t, when the rest is known; the
//    same displacement criterion as the DEM's sleeping particles, dem/sleep_settings.hpp: a
//    resting seed in DEM soil rattles at cm/s, so a speed threshold misses rests);
//  - the parts travel +x and come to a seed at x_s from behind: the discs have reached it once
//    disc_x - discs_reach >= x_s (disc_x the mean x of the disc frames) and passed it once
//    disc_x - discs_passed >= x_s; the press wheel has passed it once
//    press_wheel_x - press_wheel_passed >= x_s;
//  - t1: at rest on the furrow floor: the first rest that began before the discs reached the
//    seed (the event at the rest's confirmation, rest_time after its start: the seeds land
//    between the discs and come to rest about when the discs' rear edges arrive);
//  - t2: first sample at which the discs have passed the seed (covered);
//  - t3: first time at rest counting only samples from t2 on (covered and at rest);
//  - t4: first time at rest counting only samples from the press wheel's passing on.
// Displacement by covering = p(t2) - p(t1), by compaction = p(t4) - p(t3).
// A seed lacking an event keeps those it reached and a reason (`incomplete`): never rested
// before the discs reached it, the run ended first, and so on; it is never dropped.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace vp::metrics {

// Thresholds, read from a scenario's `metrics.events` (metrics_settings.hpp). Why these values:
//  - rest_distance 2 mm: under half a maize seed's thickness (4-6 mm) and a third of the
//    scenarios' soil sphere radius; a seed on a part or in the tube moves with the machine
//    (0.75-1.47 m/s, 75 mm or more in rest_time), a falling one faster still;
//  - rest_time 0.1 s: longer than a bounce (a seed dropped 30 mm, the tube's outlet height,
//    is airborne for about 0.08 s between contacts) and five samples at 50 Hz seed states;
//  - discs_reach 0.14 m: where the discs close the furrow over the row, their rear edges,
//    r cos(opening / 2) = 0.15 cos 20 deg = 0.141 m behind the disc centres (they converge
//    rearward, so the soil they move meets over the row there; the seeds of the quick scenario
//    come to rest between the discs' centres and that point, docs/metrics.md);
//  - discs_passed 0.25 m: the rear edges 0.11 m past the seed, so the soil the discs throw
//    (at about the machine's speed, airborne for about 0.1 s) has landed over it;
//  - press_wheel_passed 0.15 m: the wheel's radius 0.13 m plus 20 mm.
struct EventSettings {
  double rest_distance = 0.002;      // m
  double rest_time = 0.1;            // s
  double discs_reach = 0.14;         // m
  double discs_passed = 0.25;        // m
  double press_wheel_passed = 0.15;  // m
};

// The machine's parts along x at one time (world x of the link frames).
struct PartsX {
  double discs = 0.0;        // m, mean of the disc frames
  double press_wheel = 0.0;  // m
};

struct SeedSample {
  std::int64_t id = 0;
  std::string shape;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m
};

enum Event { kT1 = 0, kT2 = 1, kT3 = 2, kT4 = 3 };

struct SeedEvents {
  std::int64_t id = 0;
  std::string shape;
  std::array<bool, 4> reached{};                            // t1..t4
  std::array<double, 4> time{};                             // s (valid where reached)
  std::array<Eigen::Vector3d, 4> position{};                // m (valid where reached)
  Eigen::Vector3d last_position = Eigen::Vector3d::Zero();  // m, at the last sample
  double last_time = 0.0;                                   // s
  bool ever_at_rest = false;  // at rest at some time (sown), whatever the events
  std::string incomplete;     // empty when all four events are reached

  bool complete() const { return reached[0] && reached[1] && reached[2] && reached[3]; }
  bool has_cover() const { return reached[kT1] && reached[kT2]; }
  bool has_compaction() const { return reached[kT3] && reached[kT4]; }
  Eigen::Vector3d cover() const { return position[kT2] - position[kT1]; }
  Eigen::Vector3d compaction() const { return position[kT4] - position[kT3]; }
};

class SeedEventTracker {
 public:
  explicit SeedEventTracker(const EventSettings& settings);

  // One sample time: every seed present (new ids start a track) and the parts. Throws
  // std::invalid_argument for a time not after the previous one, a non-finite value or an id
  // twice in one sample; the tracker is unchanged then.
  void add(double time, const PartsX& parts, const std::vector<SeedSample>& seeds);

  // Every seed seen, by id; `incomplete` says what is missing and why (finish() fills in the
  // reasons of seeds the run ended before).
  std::vector<SeedEvents> seeds() const;
  // Marks the end of the run: the reasons of the missing events.
  void finish();
  double last_time() const { return last_time_; }

  // One seed's track: its events so far and where its current rest began.
  struct Track {
    SeedEvents e;
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  // where the current rest began
    double rest_since = 0.0;                           // and when
    // When the discs reached it and the press wheel passed it (+inf: not yet); t3's rest counts
    // from t2 (e.time[kT2]), t4's from wheel_since.
    double reached_time = std::numeric_limits<double>::infinity();
    double wheel_since = std::numeric_limits<double>::infinity();
  };
  // The whole state (a coupled run's checkpoint): set_state(state()) continues exactly.
  struct State {
    std::map<std::int64_t, Track> tracks;
    double last_time = -1e300;  // s
    bool finished = false;
  };
  State state() const { return {tracks_, last_time_, finished_}; }
  void set_state(const State& s) {
    tracks_ = s.tracks;
    last_time_ = s.last_time;
    finished_ = s.finished;
  }

 private:
  EventSettings settings_;
  std::map<std::int64_t, Track> tracks_;
  double last_time_ = -1e300;
  bool finished_ = false;
};

}  // namespace vp::metrics
