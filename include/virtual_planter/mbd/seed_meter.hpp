// The spoon-wheel seed meter's timing: the metering wheel carries `cells` seed cells evenly
// around it and turns at the rate that gives the target plant spacing s at the current ground
// speed v:
//   omega = 2 pi v / (cells s)        [rad/s]
// so one cell passes the release point for every s of travel. advance() integrates the wheel
// angle over a step (trapezoidal in the speed, exact for a speed that changes linearly within
// the step) and reports each release with its time interpolated inside the step. SI units.
#pragma once

#include <cstdint>
#include <vector>

namespace vp::mbd {

struct SeedRelease {
  double time = 0.0;      // s, when the cell reached the release point
  std::int64_t seed = 0;  // running number of the seed (0, 1, 2, ...)
  int cell = 0;           // cell index on the wheel
};

class SeedMeter {
 public:
  // cells >= 1, spacing in (0, 10] m, first_release_at: fraction of a cell pitch the wheel must
  // turn before the first release, in (0, 1]. Throws MbdError otherwise.
  SeedMeter(int cells, double spacing, double first_release_at = 1.0);

  // Advances the wheel from t to t + dt while the ground speed goes from v0 to v1 (m/s, >= 0);
  // returns the releases inside (t, t + dt].
  std::vector<SeedRelease> advance(double t, double dt, double v0, double v1);

  double angle() const { return angle_; }  // rad, total wheel rotation
  // Wheel speed for ground speed v, rad/s.
  double wheel_speed(double v) const;

  // Where the wheel stands (a coupled run's checkpoint): set_state(state()) continues the
  // releases exactly; MbdError for a non-finite angle or a negative count.
  struct State {
    double angle = 0.0;  // rad, total rotation
    double next = 0.0;   // rad, angle of the next release
    std::int64_t released = 0;
  };
  State state() const { return {angle_, next_, released_}; }
  void set_state(const State& s);

 private:
  int cells_;
  double spacing_;
  double pitch_;  // rad between cells
  double angle_ = 0.0;
  double next_ = 0.0;  // rad, angle of the next release
  std::int64_t released_ = 0;
};

}  // namespace vp::mbd
