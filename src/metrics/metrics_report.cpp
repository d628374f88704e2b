#include "virtual_planter/metrics/metrics_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace vp::metrics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ComponentStats component_stats(const std::vector<Eigen::Vector3d>& d) {
  ComponentStats s;
  s.seeds = static_cast<int>(d.size());
  if (d.empty()) {
    s.mean = s.sd = s.mean_abs = Eigen::Vector3d::Constant(kNaN);
    return s;
  }
  for (const auto& v : d) {
    s.mean += v;
    s.mean_abs += v.cwiseAbs();
  }
  s.mean /= static_cast<double>(d.size());
  s.mean_abs /= static_cast<double>(d.size());
  if (d.size() < 2) {
    s.sd = Eigen::Vector3d::Constant(kNaN);
    return s;
  }
  for (const auto& v : d) s.sd += (v - s.mean).cwiseAbs2();
  s.sd = (s.sd / static_cast<double>(d.size() - 1)).cwiseSqrt();
  return s;
}

// JSON number (null for NaN / inf: JSON has no NaN).
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string vec(const Eigen::Vector3d& v) {
  return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]";
}

std::string spacing_json(const SpacingStats& s) {
  std::ostringstream o;
  o << "{\"seeds\": " << s.seeds << ", \"spacings\": " << s.spacings
    << ", \"target\": " << num(s.target) << ", \"mean\": " << num(s.mean)
    << ", \"sd\": " << num(s.sd) << ", \"cv\": " << num(s.cv)
    << ", \"uniformity\": " << num(s.uniformity) << ", \"multiples\": " << num(s.multiples)
    << ", \"misses\": " << num(s.misses) << ", \"quality_of_feed\": " << num(s.quality_of_feed)
    << ", \"precision\": " << num(s.precision) << ", \"values\": [";
  for (std::size_t i = 0; i < s.values.size(); ++i) o << (i ? ", " : "") << num(s.values[i]);
  o << "], \"valid\": " << (s.valid ? "true" : "false") << ", \"note\": " << quoted(s.note) << "}";
  return o.str();
}

std::string stats_json(const ComponentStats& c) {
  return "{\"seeds\": " + std::to_string(c.seeds) + ", \"mean\": " + vec(c.mean) +
         ", \"sd\": " + vec(c.sd) + ", \"mean_abs\": " + vec(c.mean_abs) + "}";
}

const char* kEventNames[4] = {"t1", "t2", "t3", "t4"};

}  // namespace

MetricsReport make_report(const std::vector<SeedEvents>& seeds, double speed, double target,
                          const std::vector<FurrowProfile>& furrow) {
  MetricsReport r;
  r.speed = speed;
  r.target = target;
  r.seeds = seeds;
  r.furrow = furrow;
  // Per shape and for all seeds: the cover and the compaction displacements.
  using Displacements = std::pair<std::vector<Eigen::Vector3d>, std::vector<Eigen::Vector3d>>;
  std::map<std::string, Displacements> by;
  Displacements all;
  std::vector<double> final_x, t1_x;
  for (const SeedEvents& e : seeds) {
    if (e.complete()) ++r.complete;
    for (Displacements* d : {&by[e.shape], &all}) {
      if (e.has_cover()) d->first.push_back(e.cover());
      if (e.has_compaction()) d->second.push_back(e.compaction());
    }
    if (e.ever_at_rest) final_x.push_back(e.last_position.x());
    if (e.reached[kT1]) t1_x.push_back(e.position[kT1].x());
  }
  for (const auto& [shape, d] : by)
    r.displacements.push_back({shape, component_stats(d.first), component_stats(d.second)});
  if (!seeds.empty())
    r.displacements.push_back({"all", component_stats(all.first), component_stats(all.second)});
  r.final_spacing = spacing_stats(final_x, target);
  r.t1_spacing = spacing_stats(t1_x, target);
  const int incomplete = static_cast<int>(seeds.size()) - r.complete;
  if (seeds.empty()) r.note = "no seeds";
  if (incomplete > 0)
    r.note = std::to_string(incomplete) + " of " + std::to_string(seeds.size()) +
             " seeds incomplete (see each seed's reason)";
  if (!r.final_spacing.valid)
    r.note += std::string(r.note.empty() ? "" : "; ") + "final spacing: " + r.final_spacing.note;
  r.partial = !r.note.empty();
  return r;
}

void write_metrics_json(const std::string& path, const MetricsReport& r) {
  std::ofstream o(path);
  if (!o) throw std::runtime_error(path + ": cannot write the metrics");
  o << "{\n  \"speed\": " << num(r.speed) << ",\n  \"target_spacing\": " << num(r.target)
    << ",\n  \"seeds_total\": " << r.seeds.size() << ",\n  \"seeds_complete\": " << r.complete
    << ",\n  \"partial\": " << (r.partial ? "true" : "false") << ",\n  \"note\": " << quoted(r.note)
    << ",\n  \"final_spacing\": " << spacing_json(r.final_spacing)
    << ",\n  \"t1_spacing\": " << spacing_json(r.t1_spacing) << ",\n  \"displacements\": [";
  for (std::size_t i = 0; i < r.displacements.size(); ++i) {
    const DisplacementStats& d = r.displacements[i];
    o << (i ? "," : "") << "\n    {\"shape\": " << quoted(d.shape)
      << ", \"cover\": " << stats_json(d.cover) << ", \"compaction\": " << stats_json(d.compaction)
      << "}";
  }
  o << "\n  ],\n  \"seeds\": [";
  for (std::size_t i = 0; i < r.seeds.size(); ++i) {
    const SeedEvents& e = r.seeds[i];
    o << (i ? "," : "") << "\n    {\"id\": " << e.id << ", \"shape\": " << quoted(e.shape)
      << ", \"complete\": " << (e.complete() ? "true" : "false");
    for (int k = 0; k < 4; ++k)
      o << ", \"" << kEventNames[k] << "\": "
        << (e.reached[k]
                ? "{\"time\": " + num(e.time[k]) + ", \"position\": " + vec(e.position[k]) + "}"
                : std::string("null"));
    o << ", \"cover\": " << (e.has_cover() ? vec(e.cover()) : "null")
      << ", \"compaction\": " << (e.has_compaction() ? vec(e.compaction()) : "null")
      << ", \"last_time\": " << num(e.last_time) << ", \"last_position\": " << vec(e.last_position)
      << ", \"sown\": " << (e.ever_at_rest ? "true" : "false")
      << ", \"incomplete\": " << quoted(e.incomplete) << "}";
  }
  o << "\n  ],\n  \"furrow\": [";
  for (std::size_t i = 0; i < r.furrow.size(); ++i) {
    const FurrowProfile& f = r.furrow[i];
    o << (i ? "," : "") << "\n    {\"station\": " << num(f.station) << ", \"time\": " << num(f.time)
      << ", \"depth\": " << num(f.depth) << ", \"floor_depth\": " << num(f.floor_depth)
      << ", \"bottom_y\": " << num(f.bottom_y) << ", \"top_width\": " << num(f.top_width)
      << ", \"left_slope_deg\": " << num(f.left_slope)
      << ", \"right_slope_deg\": " << num(f.right_slope)
      << ", \"valid\": " << (f.valid ? "true" : "false") << ", \"note\": " << quoted(f.note)
      << ", \"section\": [";
    for (std::size_t k = 0; k < f.section.size(); ++k)
      o << (k ? ", " : "") << "[" << num(f.section[k].y) << ", " << num(f.section[k].z) << "]";
    o << "]}";
  }
  o << "\n  ]\n}\n";
  if (!o) throw std::runtime_error(path + ": writing the metrics failed");
}

void write_metrics_csv(const std::string& path, const MetricsReport& r) {
  std::ofstream o(path);
  if (!o) throw std::runtime_error(path + ": cannot write the metrics");
  o << "seed,shape,complete";
  for (const char* ev : kEventNames)
    o << "," << ev << "," << ev << "_x," << ev << "_y," << ev << "_z";
  o << ",cover_dx,cover_dy,cover_dz,compact_dx,compact_dy,compact_dz,final_x,final_y,final_z,"
       "incomplete\n";
  auto cell = [&](bool ok, double v) { o << "," << (ok ? num(v) : ""); };
  for (const SeedEvents& e : r.seeds) {
    o << e.id << "," << e.shape << "," << (e.complete() ? 1 : 0);
    for (int k = 0; k < 4; ++k) {
      cell(e.reached[k], e.time[k]);
      for (int c = 0; c < 3; ++c) cell(e.reached[k], e.position[k][c]);
    }
    for (int c = 0; c < 3; ++c) cell(e.has_cover(), e.has_cover() ? e.cover()[c] : 0.0);
    for (int c = 0; c < 3; ++c)
      cell(e.has_compaction(), e.has_compaction() ? e.compaction()[c] : 0.0);
    for (int c = 0; c < 3; ++c) cell(true, e.last_position[c]);
    std::string why = e.incomplete;
    for (char& ch : why)
      if (ch == ',' || ch == '"') ch = ';';
    o << "," << why << "\n";
  }
  if (!o) throw std::runtime_error(path + ": writing the metrics failed");
}

std::string headline(const MetricsReport& r) {
  char buf[512];
  const SpacingStats& s = r.final_spacing;
  std::string out = "metrics: " + std::to_string(r.complete) + " of " +
                    std::to_string(r.seeds.size()) + " seeds complete";
  if (s.valid) {
    std::snprintf(buf, sizeof buf,
                  "; final spacing of %d seeds: mean %.3f m, sd %.3f m, CV %.1f %%, multiples "
                  "%.1f %%, misses %.1f %%, quality of feed %.1f %%, precision %.1f %%",
                  s.seeds, s.mean, s.sd, s.cv, s.multiples, s.misses, s.quality_of_feed,
                  s.precision);
    out += buf;
  } else {
    out += "; final spacing: " + s.note;
  }
  const DisplacementStats& all =
      r.displacements.empty() ? DisplacementStats{} : r.displacements.back();
  for (const auto& [name, c] : {std::pair{"covering", all.cover}, {"compaction", all.compaction}}) {
    if (c.seeds == 0) continue;
    std::snprintf(buf, sizeof buf,
                  "; %s moved %d seeds by |dx| %.1f mm, |dy| %.1f mm, |dz| %.1f mm", name, c.seeds,
                  1e3 * c.mean_abs.x(), 1e3 * c.mean_abs.y(), 1e3 * c.mean_abs.z());
    out += buf;
  }
  int stations = 0;
  double floor = 0.0, width = 0.0;
  for (const FurrowProfile& f : r.furrow)
    if (f.valid) {
      ++stations;
      floor += f.floor_depth;
      width += f.top_width;
    }
  if (stations > 0) {
    std::snprintf(buf, sizeof buf, "; furrow floor %.1f mm deep, %.0f mm wide at the top (%d %s)",
                  1e3 * floor / stations, 1e3 * width / stations, stations,
                  stations == 1 ? "station" : "stations, mean");
    out += buf;
  }
  return out;
}

}  // namespace vp::metrics
