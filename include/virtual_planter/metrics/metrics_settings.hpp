// Settings of the seed metrics (seed_events.hpp, furrow_profile.hpp), read from a scenario's
// optional `metrics:` section; every key optional, defaults below (SI units):
//   metrics:
//     events: {rest_distance: 2 mm, rest_time: 0.1 s, discs_reach: 0.14 m,
//              discs_passed: 0.25 m, press_wheel_passed: 0.15 m}
//     parts: {discs: [left_disc, right_disc], press_wheel: press_wheel, furrower: furrower}
//     furrow: {stations: [1.0 m, 2.0 m], after_share: 0.27 m, window: 24 mm, cell: 12 mm,
//              search_half_width: 0.1 m}
// parts: the tf frames (URDF links) whose x the events use; furrow: the stations (x along the
// bin) where the cross-section is taken, once the share's tip (the furrower frame) is
// after_share past the station (its 0.25 m length plus 20 mm: the share has passed), from
// the soil within window / 2 of the station, in cells of `cell` across the row.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "virtual_planter/config/config_node.hpp"
#include "virtual_planter/metrics/seed_events.hpp"

namespace vp::metrics {

struct FurrowSettings {
  std::vector<double> stations;    // m
  double after_share = 0.27;       // m
  double window = 0.024;           // m
  double cell = 0.012;             // m
  double search_half_width = 0.1;  // m
};

struct MetricsSettings {
  EventSettings events;
  std::vector<std::string> discs{"left_disc", "right_disc"};
  std::string press_wheel = "press_wheel";
  std::string furrower = "furrower";
  FurrowSettings furrow;
};

// The parts' x (PartsX: the discs' mean, the press wheel) from the world x of each frame,
// frame_x(name) in m, asked for the discs in order, then the press wheel.
PartsX parts_x(const MetricsSettings& s, const std::function<double(const std::string&)>& frame_x);

// Reads the `metrics` node `n` (ranges: rest_distance (0, 0.1] m, times (0, 10] s, distances
// [-1, 1] m, window and cell (0, 0.2] m, stations [-100, 100] m); ConfigError naming the key.
MetricsSettings load_metrics_settings(const config::ConfigNode& n);

}  // namespace vp::metrics
