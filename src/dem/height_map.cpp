#include "virtual_planter/dem/height_map.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "virtual_planter/dem/dem_error.hpp"

namespace vp::dem {

HeightMap height_map(const std::vector<Vec3>& centres, const std::vector<double>& radii, double x0,
                     double x1, double y0, double y1, double cell) {
  if (!(std::isfinite(cell) && cell > 0))
    throw DemError("height map: cell " + std::to_string(cell) + " m must be in (0, inf)");
  if (!(std::isfinite(x0) && std::isfinite(x1) && std::isfinite(y0) && std::isfinite(y1) &&
        x1 > x0 && y1 > y0))
    throw DemError("height map: the rectangle must be finite with x1 > x0 and y1 > y0");
  HeightMap m;
  m.x0 = x0;
  m.y0 = y0;
  m.cell = cell;
  const double nx = std::ceil((x1 - x0) / cell), ny = std::ceil((y1 - y0) / cell);
  if (nx * ny > 1e8)
    throw DemError("height map: " + std::to_string(nx * ny) + " cells, more than 1e8");
  m.nx = int(nx);
  m.ny = int(ny);
  m.height.assign(std::size_t(m.nx) * m.ny, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Vec3& c = centres[i];
    const double fx = std::floor((c.x() - x0) / cell), fy = std::floor((c.y() - y0) / cell);
    if (!(fx >= 0 && fx < m.nx && fy >= 0 && fy < m.ny)) continue;
    double& h = m.height[std::size_t(fx) * m.ny + std::size_t(fy)];
    const double top = c.z() + radii[i];
    if (!(h >= top)) h = top;  // NaN (empty) or lower
  }
  return m;
}

void write_height_map(const std::string& path, const HeightMap& map) {
  std::ofstream out(path);
  out << "x,y,height\n";
  char buf[96];
  for (int ix = 0; ix < map.nx; ++ix)
    for (int iy = 0; iy < map.ny; ++iy) {
      std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g\n", map.x(ix), map.y(iy), map.at(ix, iy));
      out << buf;
    }
  if (!out) throw DemError(path + ": cannot write the height map");
}

}  // namespace vp::dem
