// furrow_profile and surface_section (furrow_profile.hpp) on a synthetic V-shaped furrow:
// 62.5 mm deep, its left wall at 45 deg and its right wall at atan(0.5) = 26.565 deg, flat soil
// beside it at z = 0, sampled every 1/64 m (binary fractions, so no round-off): the walls meet
// the surface on sample points and depth, floor depth, width and slopes are exact.
#include <gtest/gtest.h>

#include <cmath>

#include "virtual_planter/metrics/furrow_profile.hpp"

using vp::metrics::furrow_profile;
using vp::metrics::FurrowProfile;
using vp::metrics::surface_section;
using vp::metrics::SurfacePoint;

namespace {

double v_furrow(double y) {
  const double wall = y >= 0 ? y * 1.0 : -y * 0.5;
  return std::min(-0.0625 + wall, 0.0);
}

}  // namespace

TEST(FurrowProfile, VShapedFurrowIsMeasuredExactly) {
  std::vector<SurfacePoint> section;
  for (int i = -12; i <= 12; ++i) {
    const double y = i / 64.0;
    section.push_back({y, v_furrow(y)});
  }
  const FurrowProfile f = furrow_profile(section, 0.0, 0.1);
  EXPECT_TRUE(f.valid) << f.note;
  EXPECT_NEAR(f.depth, 0.0625, 1e-15);
  EXPECT_NEAR(f.bottom_y, 0.0, 1e-15);
  EXPECT_NEAR(f.top_width, 0.0625 + 0.125, 1e-15);  // edges at y = 0.0625 and -0.125
  // The floor, below half the depth (-1/32 m): the bottom (-4/64 m), one point up the left
  // wall (-3/64) and three up the right one (-3.5/64, -3/64, -2.5/64): 16/64 m over five.
  EXPECT_NEAR(f.floor_depth, 0.05, 1e-15);
  EXPECT_NEAR(f.left_slope, 45.0, 1e-9);
  EXPECT_NEAR(f.right_slope, std::atan(0.5) * 180 / M_PI, 1e-9);
}

TEST(FurrowProfile, NoFurrowOrAnOpenSideIsReported) {
  const FurrowProfile flat = furrow_profile({{-0.1, 0.0}, {0.0, 0.001}, {0.1, 0.0}}, 0.0, 0.1);
  EXPECT_FALSE(flat.valid);
  EXPECT_NE(flat.note.find("no furrow"), std::string::npos);
  EXPECT_TRUE(std::isnan(flat.floor_depth));
  // The left side never climbs back to the surface.
  const FurrowProfile open = furrow_profile(
      {{-0.05, 0.0}, {-0.03, -0.02}, {-0.01, -0.04}, {0.0, -0.05}, {0.02, -0.04}, {0.04, -0.03}},
      0.0, 0.1);
  EXPECT_FALSE(open.valid);
  EXPECT_TRUE(std::isnan(open.top_width));
  EXPECT_NE(open.note.find("left side never reaches the original surface"), std::string::npos)
      << open.note;
  EXPECT_NEAR(open.depth, 0.05, 1e-12);
  EXPECT_FALSE(furrow_profile({}, 0.0, 0.1).valid);
}

TEST(FurrowProfile, SurfaceSectionTakesTheTopOfTheHighestSphereNearTheStation) {
  const double r = 0.006;
  const std::vector<Eigen::Vector3f> centres{
      {1.000f, -0.015f, -0.020f},  // cell 0 (y in [-0.02, -0.01)), lower
      {1.005f, -0.012f, -0.010f},  // cell 0, highest in it
      {1.030f, -0.012f, 0.050f},   // outside the window (|x - 1| > 0.012): ignored
      {0.995f, 0.005f, -0.040f},   // cell 2
  };
  const std::vector<SurfacePoint> s = surface_section(centres, r, 1.0, 0.024, 0.01, -0.02, 0.02);
  ASSERT_EQ(s.size(), 2u);  // cells 1 and 3 are empty
  EXPECT_NEAR(s[0].y, -0.015, 1e-12);
  EXPECT_NEAR(s[0].z, -0.010 + r, 1e-7);
  EXPECT_NEAR(s[1].y, 0.005, 1e-12);
  EXPECT_NEAR(s[1].z, -0.040 + r, 1e-7);
}

TEST(FurrowProfile, AWallSteeperThanTheCellsIsTheLineAcrossIt) {
  // A box furrow 50 mm deep, its floor from y = -0.06 to 0.06 m and the surface from
  // |y| = 0.072 m, cells of 12 mm: no point inside either wall's 20-80 % band; each wall is the
  // line from its last floor point to its first point on the surface, atan(0.05 / 0.012) =
  // 76.504 deg, and the top width 0.144 m.
  std::vector<SurfacePoint> box;
  for (int i = -6; i <= 6; ++i) box.push_back({0.012 * i, std::abs(i) == 6 ? 0.0 : -0.05});
  const FurrowProfile f = furrow_profile(box, 0.0, 0.1);
  EXPECT_TRUE(f.valid) << f.note;
  EXPECT_NEAR(f.left_slope, std::atan(0.05 / 0.012) * 180 / M_PI, 1e-9);
  EXPECT_NEAR(f.right_slope, std::atan(0.05 / 0.012) * 180 / M_PI, 1e-9);
  EXPECT_NEAR(f.top_width, 0.144, 1e-12);
  EXPECT_NEAR(f.floor_depth, 0.05, 1e-12);
}

TEST(FurrowProfile, FloorBumpsAreNotWall) {
  // A floor at -50 mm with a deeper cell (-70 mm, the bottom) and bumps. Left of the bottom the
  // climb to the surface starts at the -65 mm cell (the -42 mm bump before it is floor): its
  // only point in the band [-56, -14] mm is -50 mm, so the wall is the line from -65 mm at
  // y = 0.012 to the surface at 0.036, atan(0.065 / 0.024). Right of it the climb starts at the
  // last -50 mm cell: atan(0.05 / 0.012).
  const std::vector<SurfacePoint> s{{-0.060, 0.0},    {-0.048, -0.050}, {-0.036, -0.050},
                                    {-0.024, -0.070}, {-0.012, -0.040}, {0.000, -0.042},
                                    {0.012, -0.065},  {0.024, -0.050},  {0.036, 0.0}};
  const FurrowProfile f = furrow_profile(s, 0.0, 0.1);
  EXPECT_TRUE(f.valid) << f.note;
  EXPECT_NEAR(f.depth, 0.07, 1e-12);
  // The floor: the seven points below -35 mm (-70, -65, three of -50, -42, -40 mm), 52.4 mm
  // deep on average where the lowest point makes 70 mm.
  EXPECT_NEAR(f.floor_depth, 0.367 / 7, 1e-12);
  EXPECT_NEAR(f.left_slope, std::atan(0.065 / 0.024) * 180 / M_PI, 1e-9);
  EXPECT_NEAR(f.right_slope, std::atan(0.05 / 0.012) * 180 / M_PI, 1e-9);
}

TEST(FurrowProfile, TheFloorEndsAtItsWalls) {
  // Four floor points (-50, -60, -52, -58 mm: 55 mm deep on average); a -45 mm point beyond a
  // wall point above half the depth (-20 mm) is not floor (with it: 53 mm).
  const std::vector<SurfacePoint> s{{-0.036, 0.0},   {-0.024, -0.050}, {-0.012, -0.060},
                                    {0.000, -0.052}, {0.012, -0.058},  {0.024, -0.020},
                                    {0.036, -0.045}, {0.048, 0.0}};
  const FurrowProfile f = furrow_profile(s, 0.0, 0.1);
  EXPECT_TRUE(f.valid) << f.note;
  EXPECT_NEAR(f.depth, 0.06, 1e-12);
  EXPECT_NEAR(f.floor_depth, 0.055, 1e-12);
}
