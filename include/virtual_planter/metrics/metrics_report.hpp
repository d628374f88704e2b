// The metrics of one run: seed events and displacements (seed_events.hpp), their statistics
// per seed shape, the spacing along the row (spacing.hpp) of the seeds' final positions and of
// their positions at t1, and the furrow profiles (furrow_profile.hpp); written as
// metrics.json (everything) and metrics.csv (one row per seed). SI units (m, s), indices %.
//
// Displacement statistics per shape (and "all"): over the seeds with both events of the pair,
// per component x (longitudinal), y (transverse), z (depth) the mean, the sample standard
// deviation (NaN for one seed) and the mean absolute value.
// Spacing: "final" over the seeds that came to rest at some time (sown), at their last
// position (the last row of seeds.csv); "t1" over the seeds with t1, at their t1 position.
// `partial` is set, with `note`, when a seed is incomplete or a figure could not be computed.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "virtual_planter/metrics/furrow_profile.hpp"
#include "virtual_planter/metrics/seed_events.hpp"
#include "virtual_planter/metrics/spacing.hpp"

namespace vp::metrics {

struct ComponentStats {
  int seeds = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();      // m
  Eigen::Vector3d sd = Eigen::Vector3d::Zero();        // m
  Eigen::Vector3d mean_abs = Eigen::Vector3d::Zero();  // m
};

struct DisplacementStats {
  std::string shape;  // a seed shape, or "all"
  ComponentStats cover;
  ComponentStats compaction;
};

struct MetricsReport {
  double speed = 0.0;   // m/s, the drive's
  double target = 0.0;  // m, x_ref
  std::vector<SeedEvents> seeds;
  std::vector<DisplacementStats> displacements;  // per shape in name order, then "all"
  SpacingStats final_spacing;
  SpacingStats t1_spacing;
  std::vector<FurrowProfile> furrow;
  int complete = 0;
  bool partial = false;
  std::string note;
};

MetricsReport make_report(const std::vector<SeedEvents>& seeds, double speed, double target,
                          const std::vector<FurrowProfile>& furrow);

// Throw std::runtime_error naming the file when it cannot be written.
void write_metrics_json(const std::string& path, const MetricsReport& r);
void write_metrics_csv(const std::string& path, const MetricsReport& r);

// The console summary, e.g. "metrics: 10 of 14 seeds complete; final spacing mean 0.236 m,
// sd 0.061 m, CV 25.9 %, multiples 0.0 %, misses 7.7 %, quality of feed 92.3 %, precision
// 21.3 %; covering moved seeds by |dx| 12.3 mm, |dy| 2.1 mm, |dz| 4.0 mm, compaction by ...;
// furrow floor 54.8 mm deep, 112 mm wide at the top (3 stations, mean)" (the valid stations).
std::string headline(const MetricsReport& r);

}  // namespace vp::metrics
