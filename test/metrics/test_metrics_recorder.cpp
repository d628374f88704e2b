// MetricsRecorder (metrics_recorder.hpp): a station's furrow profile is taken from the first
// soil cloud at which the share is after_share past it, once; seed samples go to the events and
// the report carries both.
#include <gtest/gtest.h>

#include <cmath>

#include "virtual_planter/metrics/metrics_recorder.hpp"

using vp::metrics::MetricsRecorder;
using vp::metrics::MetricsSettings;

namespace {

// Sphere centres (radius 6 mm) of a bin 0.3 m wide whose surface is a V furrow 40 mm deep
// with 45 deg walls, flat 2 mm above the original surface beside it (float centres put a
// surface at exactly 0 a hair below it), from x = 0.9 to 1.1 m.
std::vector<Eigen::Vector3f> v_furrow_cloud() {
  std::vector<Eigen::Vector3f> c;
  for (int i = -75; i <= 75; ++i) {
    const double y = i * 0.002;
    const double top = std::min(-0.04 + std::abs(y), 0.002);
    for (double x = 0.9; x <= 1.1; x += 0.004)
      c.emplace_back(float(x), float(y), float(top - 0.006));
  }
  return c;
}

}  // namespace

TEST(MetricsRecorder, TakesEachStationOnceTheSharePassedIt) {
  MetricsSettings s;
  s.furrow.stations = {1.0};
  MetricsRecorder r(s, 1.11, 0.24, 0.006, 0.3, 1);
  EXPECT_FALSE(r.wants_cloud(1.2));  // 0.2 m past: the share (0.25 m long) is still over it
  EXPECT_TRUE(r.wants_cloud(1.27));
  EXPECT_TRUE(r.add_cloud(0.5, 1.2, v_furrow_cloud()).empty());
  const auto taken = r.add_cloud(0.6, 1.3, v_furrow_cloud());
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_NEAR(taken[0].station, 1.0, 1e-15);
  EXPECT_NEAR(taken[0].time, 0.6, 1e-15);
  // Cells of 12 mm take the highest sphere in each: the bottom cell's top lies up to half a
  // cell (6 mm on 45 deg walls) above the V's 40 mm; the walls measure 45 deg within the
  // cells' resolution.
  EXPECT_NEAR(taken[0].depth, 0.04, 0.006);
  EXPECT_NEAR(taken[0].left_slope, 45.0, 5.0);
  EXPECT_NEAR(taken[0].right_slope, 45.0, 5.0);
  EXPECT_FALSE(r.wants_cloud(2.0));  // done
  EXPECT_TRUE(r.add_cloud(0.7, 1.4, v_furrow_cloud()).empty());
  r.add_seeds(0.1, {-1.0, -1.5}, {{1, "wedge", {0.2, 0.0, -0.05}}});
  r.finish();
  const auto report = r.report();
  ASSERT_EQ(report.furrow.size(), 1u);
  ASSERT_EQ(report.seeds.size(), 1u);
  EXPECT_DOUBLE_EQ(report.speed, 1.11);
  EXPECT_DOUBLE_EQ(report.target, 0.24);
}
