// spacing_stats (spacing.hpp) on hand-computed sets: one multiple and one miss among six
// spacings at x_ref = 0.24 m, perfect spacing, and the degenerate cases.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "virtual_planter/metrics/spacing.hpp"

using vp::metrics::spacing_stats;
using vp::metrics::SpacingStats;

TEST(Spacing, IndicesAndCvOfAHandComputedSet) {
  // Positions (unsorted) giving spacings 0.24, 0.26, 0.10 (<= 0.12: a multiple), 0.24, 0.46
  // (> 0.36: a miss), 0.24. N = 6: D = M = 100/6 %, A = 200/3 %. Mean 1.54 / 6 m; sample SD
  // 0.115527774 m (by hand: sum of squared deviations 0.0667333, / 5, sqrt); CV 45.0108 %.
  // The precision band (0.24, 0.26, 0.24, 0.24): mean 0.245, SD sqrt(3e-4 / 3) = 0.01 m, so
  // C = 0.01 / 0.24 = 4.16667 %.
  const SpacingStats s = spacing_stats({0.84, 0.0, 0.5, 0.24, 1.54, 0.6, 1.3}, 0.24);
  ASSERT_TRUE(s.valid);
  EXPECT_EQ(s.seeds, 7);
  EXPECT_EQ(s.spacings, 6);
  ASSERT_EQ(s.values.size(), 6u);
  const double expected[6] = {0.24, 0.26, 0.10, 0.24, 0.46, 0.24};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(s.values[i], expected[i], 1e-12);
  EXPECT_NEAR(s.mean, 1.54 / 6, 1e-12);
  EXPECT_NEAR(s.sd, 0.11552777443829976, 1e-12);
  EXPECT_NEAR(s.cv, 45.01082120972718, 1e-9);
  EXPECT_NEAR(s.uniformity, 100 - 45.01082120972718, 1e-9);
  EXPECT_NEAR(s.multiples, 100.0 / 6, 1e-9);
  EXPECT_NEAR(s.misses, 100.0 / 6, 1e-9);
  EXPECT_NEAR(s.quality_of_feed, 200.0 / 3, 1e-9);
  EXPECT_NEAR(s.precision, 4.1666666666666705, 1e-9);
  EXPECT_EQ(s.note, "");
}

TEST(Spacing, PerfectRowAndBandEdges) {
  // Every spacing exactly x_ref: SD 0, CV 0, uniformity 100 %, quality of feed 100 %.
  const SpacingStats p = spacing_stats({0.0, 0.25, 0.5, 0.75}, 0.25);
  EXPECT_NEAR(p.sd, 0.0, 1e-15);
  EXPECT_NEAR(p.cv, 0.0, 1e-12);
  EXPECT_NEAR(p.uniformity, 100.0, 1e-12);
  EXPECT_NEAR(p.quality_of_feed, 100.0, 1e-12);
  // 0.5 x_ref counts as a multiple (<=), 1.5 x_ref as feed (a miss is > 1.5 x_ref).
  const SpacingStats e = spacing_stats({0.0, 0.125, 0.5, 0.875}, 0.25);  // 0.125, 0.375, 0.375
  EXPECT_NEAR(e.multiples, 100.0 / 3, 1e-9);
  EXPECT_NEAR(e.misses, 0.0, 1e-12);
}

TEST(Spacing, TooFewSeedsGiveNotesNotNumbers) {
  const SpacingStats one = spacing_stats({0.3}, 0.24);
  EXPECT_FALSE(one.valid);
  EXPECT_TRUE(std::isnan(one.mean));
  EXPECT_NE(one.note.find("fewer than two seeds (1)"), std::string::npos);
  const SpacingStats two = spacing_stats({0.3, 0.55}, 0.24);  // one spacing: no SD
  EXPECT_TRUE(two.valid);
  EXPECT_NEAR(two.mean, 0.25, 1e-12);
  EXPECT_TRUE(std::isnan(two.sd));
  EXPECT_TRUE(std::isnan(two.precision));
  EXPECT_NE(two.note.find("one spacing"), std::string::npos);
  EXPECT_NE(two.note.find("no precision index"), std::string::npos);
  EXPECT_THROW(spacing_stats({0.0, std::nan("")}, 0.24), std::invalid_argument);
  EXPECT_THROW(spacing_stats({0.0, 1.0}, 0.0), std::invalid_argument);
}
