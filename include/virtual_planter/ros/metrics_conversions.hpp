// The metrics layer's results (metrics/metrics_report.hpp) as the messages of msg/ and as rviz
// markers. SI units, frame "world".
#pragma once

#include <virtual_planter/Displacements.h>
#include <virtual_planter/FurrowProfiles.h>
#include <virtual_planter/SeedEvents.h>
#include <virtual_planter/Spacing.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Core>

#include <map>
#include <vector>

#include "virtual_planter/metrics/metrics_report.hpp"

namespace vp::ros_io {

virtual_planter::SeedEvents seed_events_msg(const metrics::MetricsReport& r, double time);
virtual_planter::Displacements displacements_msg(const metrics::MetricsReport& r, double time);
virtual_planter::Spacing spacing_msg(const metrics::MetricsReport& r, double time);
virtual_planter::FurrowProfiles furrow_msg(const metrics::MetricsReport& r, double time);

// metrics/markers: per seed (ids from the seed id) a sphere at its last position coloured by
// shape (ns "seed"), its path (ns "path", LINE_STRIP of `paths`), its positions at t1 and t4
// joined by a line (ns "t1_t4"), and a label with its covering and compaction displacement in
// mm (ns "label"); per furrow station its contour (ns "furrow", LINE_STRIP in the y-z plane).
visualization_msgs::MarkerArray metrics_markers(
    const metrics::MetricsReport& r,
    const std::map<std::int64_t, std::vector<Eigen::Vector3d>>& paths, double time);

}  // namespace vp::ros_io
