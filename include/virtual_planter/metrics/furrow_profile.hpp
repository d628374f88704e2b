// The furrow's cross-section at a station x along the row (m; angles in degrees), from the
// soil's spheres (centres and radius) after the share has passed.
//
// surface_section: the soil surface across the row, cells of width `cell` over y in
// [y_min, y_max]: z of a cell = the top (centre z + radius) of the highest sphere whose centre
// lies within `window` / 2 of the station along x and in the cell along y; an empty cell is
// NaN (left out of the profile).
// furrow_profile, relative to the original surface z = surface_z:
//   bottom    the lowest point z_b of the section within |y| <= search_half_width;
//   depth     surface_z - z_b;
//   floor depth  surface_z - the mean height of the floor: the unbroken run of points around
//             the bottom lower than z_b + depth / 2. The lowest point of a floor of spheres lies
//             in a gap between them, a few millimetres below where the share ran, and the floor's
//             cells fall in layers, which a median would jump between (docs/metrics.md); the
//             floor's mean is the furrow's working depth;
//   top width y_r - y_l, where the section, walked outward from the bottom on each side,
//             first reaches surface_z (linear interpolation between cells);
//   walls     on each side the run of points that climbs without a break (each higher than the
//             one inside it) from the furrow to that crossing, its points with heights in
//             [z_b + 0.2 depth, z_b + 0.8 depth] (the wall without its rounded foot and lip),
//             fitted by least squares z = a + b y; slope = atan |b| in degrees. The floor's
//             bumps are not wall. A wall too steep for two points in that band is the line from
//             the run's lowest point to its first point above the band.
// `valid` is false with `note` saying why when there is no furrow (depth <= 0), a side never
// reaches the surface (width and that wall NaN), or a wall has fewer than two points (NaN).
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace vp::metrics {

struct SurfacePoint {
  double y = 0.0;  // m
  double z = 0.0;  // m
};

std::vector<SurfacePoint> surface_section(const std::vector<Eigen::Vector3f>& centres,
                                          double radius, double station, double window, double cell,
                                          double y_min, double y_max);

struct FurrowProfile {
  double station = 0.0;  // m, x
  double time = 0.0;     // s, when the section was taken
  std::vector<SurfacePoint> section;
  double depth = 0.0;        // m
  double floor_depth = 0.0;  // m
  double bottom_y = 0.0;     // m
  double top_width = 0.0;    // m
  double left_slope = 0.0;   // deg, the wall at y > bottom_y (y is left, REP-103)
  double right_slope = 0.0;  // deg
  bool valid = false;
  std::string note;
};

FurrowProfile furrow_profile(const std::vector<SurfacePoint>& section, double surface_z,
                             double search_half_width);

}  // namespace vp::metrics
