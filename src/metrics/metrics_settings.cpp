#include "virtual_planter/metrics/metrics_settings.hpp"

namespace vp::metrics {

using config::ConfigNode;
using config::Dimension;
using config::Range;

PartsX parts_x(const MetricsSettings& s, const std::function<double(const std::string&)>& frame_x) {
  PartsX p;
  for (const std::string& disc : s.discs) p.discs += frame_x(disc);
  p.discs /= static_cast<double>(s.discs.size());
  p.press_wheel = frame_x(s.press_wheel);
  return p;
}

MetricsSettings load_metrics_settings(const ConfigNode& n) {
  MetricsSettings s;
  const Range distance = Range::closed(-1.0, 1.0);
  if (n.has("events")) {
    const ConfigNode e = n.child("events");
    EventSettings& v = s.events;
    if (e.has("rest_distance"))
      v.rest_distance =
          e.get_quantity("rest_distance", Dimension::kLength, Range::left_open(0.0, 0.1));
    if (e.has("rest_time"))
      v.rest_time = e.get_quantity("rest_time", Dimension::kTime, Range::left_open(0.0, 10.0));
    if (e.has("discs_reach"))
      v.discs_reach = e.get_quantity("discs_reach", Dimension::kLength, distance);
    if (e.has("discs_passed"))
      v.discs_passed = e.get_quantity("discs_passed", Dimension::kLength, distance);
    if (e.has("press_wheel_passed"))
      v.press_wheel_passed = e.get_quantity("press_wheel_passed", Dimension::kLength, distance);
    if (v.discs_passed < v.discs_reach)
      throw e.error("discs_passed",
                    "must be at least discs_reach (the discs pass after they reach)");
  }
  if (n.has("parts")) {
    const ConfigNode p = n.child("parts");
    if (p.has("discs")) {
      s.discs = p.get_names("discs");
      if (s.discs.empty()) throw p.error("discs", "must name at least one disc frame");
    }
    if (p.has("press_wheel")) s.press_wheel = p.get_string("press_wheel");
    if (p.has("furrower")) s.furrower = p.get_string("furrower");
  }
  if (n.has("furrow")) {
    const ConfigNode f = n.child("furrow");
    FurrowSettings& v = s.furrow;
    if (f.has("stations"))
      v.stations = f.get_quantity_list("stations", Dimension::kLength, Range::closed(-100, 100),
                                       f.get_names("stations").size());
    if (f.has("after_share"))
      v.after_share = f.get_quantity("after_share", Dimension::kLength, Range::closed(0.0, 2.0));
    if (f.has("window"))
      v.window = f.get_quantity("window", Dimension::kLength, Range::left_open(0.0, 0.2));
    if (f.has("cell"))
      v.cell = f.get_quantity("cell", Dimension::kLength, Range::left_open(0.0, 0.2));
    if (f.has("search_half_width"))
      v.search_half_width =
          f.get_quantity("search_half_width", Dimension::kLength, Range::left_open(0.0, 1.0));
  }
  return s;
}

}  // namespace vp::metrics
