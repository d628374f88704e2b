// The seed metrics of a sowing run from its messages, one way for metrics_node (live) and
// vp_bag_metrics (from a recorded bag), so that both give the same numbers: every
// dem/seed_states message, in order, with the parts' world x at its stamp from tf, and every
// dem/soil_cloud message, in order, with the furrower's x at its stamp, into a
// metrics::MetricsRecorder built from the case (the forward speed of its drive, the target
// spacing of its seed meter, the bed's sphere radius and width, the clouds' stride). The run's
// last seed state is the one within one seed-state period of the end (step count x MBD step).
#pragma once

#include <sensor_msgs/PointCloud2.h>
#include <tf2/buffer_core.h>
#include <virtual_planter/SeedStates.h>

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "virtual_planter/coupling/coupled_case.hpp"
#include "virtual_planter/metrics/metrics_recorder.hpp"

namespace vp::ros_io {

// World x of `frame` at `stamp` in `tf` (`latest`: the newest transform instead).
struct FrameX {
  std::optional<double> x;    // m, when tf has the frame at the stamp
  bool before_first = false;  // the stamp precedes every transform kept: it never will have it
};
FrameX frame_x(const tf2::BufferCore& tf, const std::string& frame, const ros::Time& stamp,
               bool latest);

// The x, y, z fields of a PointCloud2 (float32) as points.
std::vector<Eigen::Vector3f> cloud_points(const sensor_msgs::PointCloud2& m);

class MetricsFeed {
 public:
  // coupling::CouplingError naming `where` (the case's parameter or file) when the case has no
  // seed meter or no drive: there are no seeds to follow.
  MetricsFeed(const coupling::CoupledCase& c, const std::string& where);

  // One seed-state message; part_x(frame): the frame's world x at the message's stamp, nullopt
  // when tf has none (the stamp before its first transform); asked only when the message holds
  // seeds (the parts matter for nothing else). A sample without the parts' positions, or one the
  // tracker refuses, is skipped and the reason returned (std::invalid_argument's text).
  std::optional<std::string> add_seed_states(
      const virtual_planter::SeedStates& m,
      const std::function<std::optional<double>(const std::string&)>& part_x);
  // Whether a seed state at `stamp` is the run's last.
  bool last(const ros::Time& stamp) const;
  // One soil cloud with the furrower's world x at its stamp: the profiles taken from it. A cloud
  // before tf's first transform of the furrower has no place and is not given.
  std::vector<metrics::FurrowProfile> add_cloud(const sensor_msgs::PointCloud2& m,
                                                double furrower_x);
  const std::string& furrower() const { return settings_.furrower; }
  bool wants_clouds() const { return !settings_.furrow.stations.empty(); }
  // The end of the run (missing events get their reasons) and the report.
  metrics::MetricsReport finish();
  metrics::MetricsReport report() const { return recorder_.report(); }
  double end() const { return end_; }
  double target() const { return target_; }
  double last_time() const { return recorder_.last_time(); }
  // The recorder's state (a checkpoint, coupling/run_checkpoint.hpp).
  metrics::MetricsRecorder::State state() const { return recorder_.state(); }
  void set_state(const metrics::MetricsRecorder::State& s) { recorder_.set_state(s); }

 private:
  metrics::MetricsSettings settings_;
  double target_, end_, period_;
  metrics::MetricsRecorder recorder_;
};

}  // namespace vp::ros_io
