// The soil height map (height_map.hpp): each cell holds the top of its highest sphere, empty
// cells are NaN, spheres outside the rectangle are ignored, the CSV holds every cell centre, and
// bad grids are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "virtual_planter/dem/dem_error.hpp"
#include "virtual_planter/dem/height_map.hpp"

#include "temp_files.hpp"

namespace {

using vp::dem::Vec3;

TEST(HeightMap, EachCellHoldsTheTopOfItsHighestSphere) {
  // Cells of 10 mm over [0, 0.03] x [-0.01, 0.01]: 3 x 2.
  const std::vector<Vec3> x = {{0.005, -0.005, 0.010}, {0.004, -0.002, 0.020},
                               {0.006, -0.008, 0.015}, {0.025, 0.005, -0.030},
                               {0.015, 0.0, 0.0},      {0.05, 0.0, 0.5}};  // the last is outside
  const std::vector<double> r = {0.002, 0.003, 0.004, 0.005, 0.001, 0.001};
  const vp::dem::HeightMap m = vp::dem::height_map(x, r, 0.0, 0.03, -0.01, 0.01, 0.01);
  ASSERT_EQ(m.nx, 3);
  ASSERT_EQ(m.ny, 2);
  EXPECT_DOUBLE_EQ(m.at(0, 0), 0.023);  // the second sphere's top, above the third's 0.019
  EXPECT_TRUE(std::isnan(m.at(0, 1)));
  EXPECT_TRUE(std::isnan(m.at(1, 0)));
  EXPECT_DOUBLE_EQ(m.at(1, 1), 0.001);  // a centre on the cell border goes to the upper cell
  EXPECT_TRUE(std::isnan(m.at(2, 0)));
  EXPECT_DOUBLE_EQ(m.at(2, 1), -0.025);
  EXPECT_DOUBLE_EQ(m.x(2), 0.025);
  EXPECT_DOUBLE_EQ(m.y(0), -0.005);

  const std::string path = vp::test::temp_path("height", "csv");
  vp::dem::write_height_map(path, m);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(),
            "x,y,height\n0.005,-0.005,0.023\n0.005,0.005,nan\n0.015,-0.005,nan\n"
            "0.015,0.005,0.001\n0.025,-0.005,nan\n0.025,0.005,-0.025\n");
}

TEST(HeightMap, BadGridsAreRefused) {
  EXPECT_THROW(vp::dem::height_map({}, {}, 0.0, 1.0, 0.0, 1.0, 0.0), vp::dem::DemError);
  EXPECT_THROW(vp::dem::height_map({}, {}, 1.0, 1.0, 0.0, 1.0, 0.01), vp::dem::DemError);
  EXPECT_THROW(vp::dem::height_map({}, {}, 0.0, 1e3, 0.0, 1e3, 1e-3), vp::dem::DemError);
  EXPECT_THROW(vp::dem::write_height_map("/nonexistent/dir/h.csv",
                                         vp::dem::height_map({}, {}, 0.0, 1.0, 0.0, 1.0, 0.5)),
               vp::dem::DemError);
}

}  // namespace
