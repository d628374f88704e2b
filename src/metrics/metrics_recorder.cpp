#include "virtual_planter/metrics/metrics_recorder.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace vp::metrics {

MetricsRecorder::MetricsRecorder(const MetricsSettings& settings, double speed, double target,
                                 double sphere_radius, double bin_width, int cloud_stride)
    : settings_(settings),
      speed_(speed),
      target_(target),
      radius_(sphere_radius),
      width_(bin_width),
      stride_(std::max(1, cloud_stride)),
      tracker_(settings.events),
      done_(settings.furrow.stations.size(), false) {}

void MetricsRecorder::add_seeds(double time, const PartsX& parts,
                                const std::vector<SeedSample>& seeds) {
  tracker_.add(time, parts, seeds);
}

bool MetricsRecorder::wants_cloud(double furrower_x) const {
  for (std::size_t i = 0; i < done_.size(); ++i)
    if (!done_[i] && furrower_x - settings_.furrow.stations[i] >= settings_.furrow.after_share)
      return true;
  return false;
}

std::vector<FurrowProfile> MetricsRecorder::add_cloud(double time, double furrower_x,
                                                      const std::vector<Eigen::Vector3f>& centres) {
  const FurrowSettings& f = settings_.furrow;
  std::vector<FurrowProfile> taken;
  for (std::size_t i = 0; i < done_.size(); ++i) {
    if (done_[i] || furrower_x - f.stations[i] < f.after_share) continue;
    FurrowProfile p =
        furrow_profile(surface_section(centres, radius_, f.stations[i], f.window * stride_, f.cell,
                                       -0.5 * width_, 0.5 * width_),
                       0.0, f.search_half_width);
    p.station = f.stations[i];
    p.time = time;
    furrow_.push_back(p);
    taken.push_back(p);
    done_[i] = true;
  }
  return taken;
}

MetricsReport MetricsRecorder::report() const {
  return make_report(tracker_.seeds(), speed_, target_, furrow_);
}

void MetricsRecorder::set_state(const State& s) {
  if (s.done.size() != done_.size())
    throw std::invalid_argument("metrics state of " + std::to_string(s.done.size()) +
                                " furrow stations; the case has " + std::to_string(done_.size()));
  tracker_.set_state(s.tracker);
  furrow_ = s.furrow;
  done_ = s.done;
}

}  // namespace vp::metrics
