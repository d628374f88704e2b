#include "virtual_planter/mbd/seed_meter.hpp"

#include <cmath>
#include <string>

#include "virtual_planter/mbd/mbd_error.hpp"

namespace vp::mbd {

SeedMeter::SeedMeter(int cells, double spacing, double first_release_at)
    : cells_(cells), spacing_(spacing) {
  if (cells < 1 || cells > 1000)
    throw MbdError("seed meter: cells " + std::to_string(cells) + " must be in [1, 1000]");
  if (!(spacing > 0 && spacing <= 10))
    throw MbdError("seed meter: plant spacing " + std::to_string(spacing) +
                   " m must be in (0, 10]");
  if (!(first_release_at > 0 && first_release_at <= 1))
    throw MbdError("seed meter: first release fraction must be in (0, 1]");
  pitch_ = 2.0 * M_PI / cells;
  next_ = first_release_at * pitch_;
}

double SeedMeter::wheel_speed(double v) const {
  return 2.0 * M_PI * v / (cells_ * spacing_);
}

std::vector<SeedRelease> SeedMeter::advance(double t, double dt, double v0, double v1) {
  if (!(dt >= 0 && v0 >= 0 && v1 >= 0 && std::isfinite(dt + v0 + v1)))
    throw MbdError("seed meter: step and ground speeds must be finite and non-negative");
  std::vector<SeedRelease> out;
  const double w0 = wheel_speed(v0), w1 = wheel_speed(v1);
  const double end = angle_ + 0.5 * (w0 + w1) * dt;
  while (next_ <= end && dt > 0) {
    // Solve angle_ + w0 s + (w1 - w0) s^2 / (2 dt) = next_ for s in (0, dt].
    const double a = 0.5 * (w1 - w0) / dt, b = w0, c = angle_ - next_;
    double s;
    if (std::abs(a) < 1e-300) {
      s = -c / b;
    } else {
      const double disc = std::sqrt(std::max(0.0, b * b - 4.0 * a * c));
      s = (2.0 * -c) / (b + disc);  // the root in (0, dt], stable form
    }
    out.push_back({t + std::min(std::max(s, 0.0), dt), released_, int(released_ % cells_)});
    ++released_;
    next_ += pitch_;
  }
  angle_ = end;
  return out;
}

void SeedMeter::set_state(const State& s) {
  if (!std::isfinite(s.angle) || !std::isfinite(s.next) || s.released < 0)
    throw MbdError("seed meter: state with a non-finite angle or a negative release count");
  angle_ = s.angle;
  next_ = s.next;
  released_ = s.released;
}

}  // namespace vp::mbd
