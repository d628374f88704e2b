#include "virtual_planter/ros/metrics_conversions.hpp"

#include <cstdio>

#include "virtual_planter/ros/conversions.hpp"

namespace vp::ros_io {

namespace {

virtual_planter::SpacingStats spacing(const metrics::SpacingStats& s) {
  virtual_planter::SpacingStats m;
  m.seeds = static_cast<std::uint32_t>(s.seeds);
  m.spacings = static_cast<std::uint32_t>(s.spacings);
  m.target = s.target;
  m.mean = s.mean;
  m.sd = s.sd;
  m.cv = s.cv;
  m.uniformity = s.uniformity;
  m.multiples = s.multiples;
  m.misses = s.misses;
  m.quality_of_feed = s.quality_of_feed;
  m.precision = s.precision;
  m.values = s.values;
  m.valid = s.valid;
  m.note = s.note;
  return m;
}

// A colour per seed shape of config/seeds.yaml (others grey).
std_msgs::ColorRGBA shape_colour(const std::string& shape) {
  static const std::map<std::string, std::array<float, 3>> colours{
      {"horse_tooth", {0.95f, 0.80f, 0.20f}},
      {"spherical", {0.90f, 0.45f, 0.10f}},
      {"wedge", {0.30f, 0.75f, 0.30f}},
      {"irregular", {0.60f, 0.40f, 0.85f}}};
  const auto it = colours.find(shape);
  const std::array<float, 3> c =
      it == colours.end() ? std::array<float, 3>{0.7f, 0.7f, 0.7f} : it->second;
  std_msgs::ColorRGBA out;
  out.r = c[0];
  out.g = c[1];
  out.b = c[2];
  out.a = 1.0f;
  return out;
}

visualization_msgs::Marker marker(const std::string& ns, int id, int type, double time) {
  visualization_msgs::Marker m;
  m.header = world_header(time);
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.color.a = 1.0f;
  return m;
}

}  // namespace

virtual_planter::SeedEvents seed_events_msg(const metrics::MetricsReport& r, double time) {
  virtual_planter::SeedEvents m;
  m.header = world_header(time);
  for (const metrics::SeedEvents& e : r.seeds) {
    virtual_planter::SeedEvent s;
    s.id = e.id;
    s.shape = e.shape;
    s.complete = e.complete();
    for (int k = 0; k < 4; ++k) {
      s.reached[k] = e.reached[k];
      s.time[k] = e.reached[k] ? e.time[k] : 0.0;
      s.position[k] = point_msg(e.reached[k] ? e.position[k] : Eigen::Vector3d::Zero());
    }
    s.cover = vector_msg(e.has_cover() ? e.cover() : Eigen::Vector3d::Zero());
    s.compaction = vector_msg(e.has_compaction() ? e.compaction() : Eigen::Vector3d::Zero());
    s.last_position = point_msg(e.last_position);
    s.sown = e.ever_at_rest;
    s.incomplete = e.incomplete;
    m.seeds.push_back(s);
  }
  return m;
}

virtual_planter::Displacements displacements_msg(const metrics::MetricsReport& r, double time) {
  virtual_planter::Displacements m;
  m.header = world_header(time);
  m.speed = r.speed;
  for (const metrics::DisplacementStats& d : r.displacements) {
    virtual_planter::DisplacementStats s;
    s.shape = d.shape;
    s.cover_seeds = static_cast<std::uint32_t>(d.cover.seeds);
    s.cover_mean = vector_msg(d.cover.mean);
    s.cover_sd = vector_msg(d.cover.sd);
    s.cover_mean_abs = vector_msg(d.cover.mean_abs);
    s.compaction_seeds = static_cast<std::uint32_t>(d.compaction.seeds);
    s.compaction_mean = vector_msg(d.compaction.mean);
    s.compaction_sd = vector_msg(d.compaction.sd);
    s.compaction_mean_abs = vector_msg(d.compaction.mean_abs);
    m.shapes.push_back(s);
  }
  return m;
}

virtual_planter::Spacing spacing_msg(const metrics::MetricsReport& r, double time) {
  virtual_planter::Spacing m;
  m.header = world_header(time);
  m.final_positions = spacing(r.final_spacing);
  m.t1_positions = spacing(r.t1_spacing);
  return m;
}

virtual_planter::FurrowProfiles furrow_msg(const metrics::MetricsReport& r, double time) {
  virtual_planter::FurrowProfiles m;
  m.header = world_header(time);
  for (const metrics::FurrowProfile& f : r.furrow) {
    virtual_planter::FurrowProfile p;
    p.station = f.station;
    p.time = f.time;
    for (const metrics::SurfacePoint& q : f.section) {
      p.y.push_back(q.y);
      p.z.push_back(q.z);
    }
    p.depth = f.depth;
    p.floor_depth = f.floor_depth;
    p.bottom_y = f.bottom_y;
    p.top_width = f.top_width;
    p.left_slope = f.left_slope;
    p.right_slope = f.right_slope;
    p.valid = f.valid;
    p.note = f.note;
    m.profiles.push_back(p);
  }
  return m;
}

visualization_msgs::MarkerArray metrics_markers(
    const metrics::MetricsReport& r,
    const std::map<std::int64_t, std::vector<Eigen::Vector3d>>& paths, double time) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray a;
  for (const metrics::SeedEvents& e : r.seeds) {
    const int id = static_cast<int>(e.id);
    Marker seed = marker("seed", id, Marker::SPHERE, time);
    seed.pose.position = point_msg(e.last_position);
    seed.scale.x = seed.scale.y = seed.scale.z = 0.01;
    seed.color = shape_colour(e.shape);
    a.markers.push_back(seed);
    const auto path = paths.find(e.id);
    if (path != paths.end() && path->second.size() >= 2) {
      Marker line = marker("path", id, Marker::LINE_STRIP, time);
      line.scale.x = 0.002;
      line.color = shape_colour(e.shape);
      line.color.a = 0.6f;
      for (const Eigen::Vector3d& p : path->second) line.points.push_back(point_msg(p));
      a.markers.push_back(line);
    }
    if (e.reached[metrics::kT1] && e.reached[metrics::kT4]) {
      Marker join = marker("t1_t4", id, Marker::LINE_LIST, time);
      join.scale.x = 0.003;
      join.color.r = 1.0f;
      join.points = {point_msg(e.position[metrics::kT1]), point_msg(e.position[metrics::kT4])};
      a.markers.push_back(join);
    }
    Marker label = marker("label", id, Marker::TEXT_VIEW_FACING, time);
    label.pose.position = point_msg(e.last_position + Eigen::Vector3d(0, 0, 0.06));
    label.scale.z = 0.02;
    label.color.r = label.color.g = label.color.b = 1.0f;
    char text[160];
    if (e.has_cover() && e.has_compaction())
      std::snprintf(text, sizeof text, "%lld: cover %+.0f %+.0f %+.0f, press %+.0f %+.0f %+.0f mm",
                    static_cast<long long>(e.id), 1e3 * e.cover().x(), 1e3 * e.cover().y(),
                    1e3 * e.cover().z(), 1e3 * e.compaction().x(), 1e3 * e.compaction().y(),
                    1e3 * e.compaction().z());
    else
      std::snprintf(text, sizeof text, "%lld: %d of 4 events", static_cast<long long>(e.id),
                    int(e.reached[0]) + e.reached[1] + e.reached[2] + e.reached[3]);
    label.text = text;
    a.markers.push_back(label);
  }
  for (std::size_t i = 0; i < r.furrow.size(); ++i) {
    const metrics::FurrowProfile& f = r.furrow[i];
    Marker contour = marker("furrow", static_cast<int>(i), Marker::LINE_STRIP, time);
    contour.scale.x = 0.003;
    contour.color.r = 0.2f;
    contour.color.g = 0.6f;
    contour.color.b = 1.0f;
    for (const metrics::SurfacePoint& q : f.section)
      contour.points.push_back(point_msg({f.station, q.y, q.z}));
    if (contour.points.size() >= 2) a.markers.push_back(contour);
  }
  return a;
}

}  // namespace vp::ros_io
