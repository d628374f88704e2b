#include "virtual_planter/metrics/furrow_profile.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace vp::metrics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Least-squares slope b of z = a + b y; NaN for fewer than two points or no spread in y.
double fitted_slope(const std::vector<SurfacePoint>& p) {
  if (p.size() < 2) return kNaN;
  double my = 0.0, mz = 0.0;
  for (const auto& q : p) {
    my += q.y;
    mz += q.z;
  }
  my /= static_cast<double>(p.size());
  mz /= static_cast<double>(p.size());
  double syy = 0.0, syz = 0.0;
  for (const auto& q : p) {
    syy += (q.y - my) * (q.y - my);
    syz += (q.y - my) * (q.z - mz);
  }
  return syy > 0.0 ? syz / syy : kNaN;
}

}  // namespace

std::vector<SurfacePoint> surface_section(const std::vector<Eigen::Vector3f>& centres,
                                          double radius, double station, double window, double cell,
                                          double y_min, double y_max) {
  if (!(cell > 0.0) || !(window > 0.0) || !(y_max > y_min))
    throw std::invalid_argument("surface_section: cell and window must be > 0, y_max > y_min");
  const int n = static_cast<int>(std::ceil((y_max - y_min) / cell));
  std::vector<double> top(n, -std::numeric_limits<double>::infinity());
  for (const Eigen::Vector3f& c : centres) {
    if (std::abs(c.x() - station) > 0.5 * window) continue;
    const int i = static_cast<int>(std::floor((c.y() - y_min) / cell));
    if (i < 0 || i >= n || !std::isfinite(c.z())) continue;
    top[i] = std::max(top[i], static_cast<double>(c.z()) + radius);
  }
  std::vector<SurfacePoint> out;
  for (int i = 0; i < n; ++i)
    if (std::isfinite(top[i])) out.push_back({y_min + (i + 0.5) * cell, top[i]});
  return out;
}

FurrowProfile furrow_profile(const std::vector<SurfacePoint>& section, double surface_z,
                             double search_half_width) {
  FurrowProfile f;
  f.section = section;
  f.depth = f.floor_depth = f.bottom_y = f.top_width = f.left_slope = f.right_slope = kNaN;
  int b = -1;
  for (int i = 0; i < static_cast<int>(section.size()); ++i)
    if (std::abs(section[i].y) <= search_half_width && (b < 0 || section[i].z < section[b].z))
      b = i;
  if (b < 0) {
    f.note = "no soil surface within the search width";
    return f;
  }
  const double zb = section[b].z;
  f.bottom_y = section[b].y;
  f.depth = surface_z - zb;
  if (!(f.depth > 0.0)) {
    f.note = "no furrow: the lowest point is not below the original surface";
    return f;
  }
  f.valid = true;
  double floor_sum = zb;
  int floor_count = 1;
  for (int step : {1, -1})
    for (int i = b + step;
         i >= 0 && i < static_cast<int>(section.size()) && section[i].z < zb + 0.5 * f.depth;
         i += step, ++floor_count)
      floor_sum += section[i].z;
  f.floor_depth = surface_z - floor_sum / floor_count;
  const double lo = zb + 0.2 * f.depth, hi = zb + 0.8 * f.depth;
  double edge[2] = {kNaN, kNaN};
  double slope[2] = {kNaN, kNaN};
  for (int side = 0; side < 2; ++side) {
    const int step = side == 0 ? 1 : -1;  // 0: towards +y (left), 1: towards -y (right)
    int c = -1;                           // the first point at or above the surface
    for (int i = b + step; i >= 0 && i < static_cast<int>(section.size()); i += step)
      if (section[i].z >= surface_z) {
        c = i;
        break;
      }
    std::vector<SurfacePoint> wall;
    if (c >= 0) {
      const SurfacePoint &p = section[c], &q = section[c - step];
      edge[side] = q.y + (p.y - q.y) * (surface_z - q.z) / (p.z - q.z);
      // The wall: the run of points that climbs without a break from inside the furrow to the
      // crossing (the floor's bumps are not wall), its part in the band; a wall too steep for
      // two points in the band is the line from the run's lowest point to its first point
      // above the band.
      std::vector<SurfacePoint> run{p};
      for (int j = c - step; j != b - step && section[j].z < run.back().z; j -= step)
        run.push_back(section[j]);
      for (const SurfacePoint& r : run)
        if (r.z >= lo && r.z <= hi) wall.push_back(r);
      if (wall.size() < 2)
        for (auto r = run.rbegin(); r != run.rend(); ++r)
          if (r->z > hi) {
            wall = {run.back(), *r};
            break;
          }
    }
    slope[side] = std::atan(std::abs(fitted_slope(wall))) * 180.0 / M_PI;
    if (std::isnan(edge[side]) || std::isnan(slope[side])) {
      f.valid = false;
      f.note += std::string(f.note.empty() ? "" : "; ") + (side == 0 ? "left" : "right") +
                (std::isnan(edge[side]) ? " side never reaches the original surface"
                                        : " wall has fewer than two points");
    }
  }
  f.top_width = edge[0] - edge[1];
  f.left_slope = slope[0];
  f.right_slope = slope[1];
  return f;
}

}  // namespace vp::metrics
