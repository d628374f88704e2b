// The metrics of one run as it goes (metrics_node live, vp_couple in process): seed samples
// with the parts' positions into the event tracker (seed_events.hpp), soil clouds into the
// furrow profiles of the stations the share has passed (furrow_profile.hpp,
// metrics_settings.hpp: a station is taken from the first cloud at which the furrower's x is
// `after_share` past it), and the report of both (metrics_report.hpp). SI units.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "virtual_planter/metrics/metrics_report.hpp"
#include "virtual_planter/metrics/metrics_settings.hpp"
#include "virtual_planter/metrics/seed_events.hpp"

namespace vp::metrics {

class MetricsRecorder {
 public:
  // speed: the run's forward speed (m/s), target: the plant spacing x_ref (m); the soil's
  // sphere radius and the bin's width (m, centred on y = 0) for the furrow sections, and the
  // clouds' stride (every stride-th sphere: dem.output.cloud_stride): a section takes the
  // spheres within window x stride / 2 of its station, so that each cell samples as many
  // spheres as it would from the whole soil.
  MetricsRecorder(const MetricsSettings& settings, double speed, double target,
                  double sphere_radius, double bin_width, int cloud_stride);

  // SeedEventTracker::add (std::invalid_argument for a bad sample, the recorder unchanged).
  void add_seeds(double time, const PartsX& parts, const std::vector<SeedSample>& seeds);
  // Whether a station is due with the furrower at furrower_x (m): a cloud is wanted.
  bool wants_cloud(double furrower_x) const;
  // Profiles of the due stations from the soil's sphere centres; returns those taken now.
  std::vector<FurrowProfile> add_cloud(double time, double furrower_x,
                                       const std::vector<Eigen::Vector3f>& centres);
  // The end of the run: the missing events' reasons say so.
  void finish() { tracker_.finish(); }

  MetricsReport report() const;
  double last_time() const { return tracker_.last_time(); }

  // The whole state (a coupled run's checkpoint): set_state(state()) continues exactly;
  // std::invalid_argument for a state of another station count.
  struct State {
    SeedEventTracker::State tracker;
    std::vector<FurrowProfile> furrow;  // taken so far
    std::vector<bool> done;             // per station
  };
  State state() const { return {tracker_.state(), furrow_, done_}; }
  void set_state(const State& s);

 private:
  MetricsSettings settings_;
  double speed_, target_, radius_, width_;
  int stride_;
  SeedEventTracker tracker_;
  std::vector<FurrowProfile> furrow_;
  std::vector<bool> done_;
};

}  // namespace vp::metrics
