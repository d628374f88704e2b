// The soil surface as a height map over a grid of square cells (SI units, world frame):
//   h(cell) = max over the spheres whose centre lies in the cell of (z_i + r_i)
// the top of the highest sphere, m; NaN where no sphere's centre lies (no soil there, or a cell
// narrower than the packing's gaps: cells of at least a sphere diameter see a sphere each).
// The grid covers [x0, x1] x [y0, y1]; cell (ix, iy) spans x0 + [ix, ix + 1] cell along x.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "virtual_planter/dem/particle_store.hpp"

namespace vp::dem {

struct HeightMap {
  double x0 = 0.0, y0 = 0.0;  // m, lower corner
  double cell = 0.01;         // m
  int nx = 0, ny = 0;
  std::vector<double> height;  // m, [ix * ny + iy]

  double at(int ix, int iy) const { return height[std::size_t(ix) * ny + iy]; }
  double x(int ix) const { return x0 + (ix + 0.5) * cell; }  // m, cell centre
  double y(int iy) const { return y0 + (iy + 0.5) * cell; }
};

// DemError for a cell that is not positive and finite, an empty or non-finite rectangle, or
// more than 1e8 cells; spheres outside the rectangle are ignored.
HeightMap height_map(const std::vector<Vec3>& centres, const std::vector<double>& radii, double x0,
                     double x1, double y0, double y1, double cell);

// CSV "x,y,height" (cell centres, m; "nan" where empty), 9 significant digits; DemError when
// the file cannot be written.
void write_height_map(const std::string& path, const HeightMap& map);

}  // namespace vp::dem
