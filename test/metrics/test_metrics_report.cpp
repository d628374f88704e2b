// make_report, the metrics files and the settings loader (metrics_report.hpp,
// metrics_settings.hpp): statistics per shape from known displacements, which seeds each
// spacing uses, metrics.json read back (as YAML, a superset of this JSON), metrics.csv rows,
// partial results marked, and settings keys with their errors.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "virtual_planter/config/config_error.hpp"
#include "virtual_planter/config/config_node.hpp"
#include "virtual_planter/metrics/metrics_report.hpp"
#include "virtual_planter/metrics/metrics_settings.hpp"

using vp::metrics::make_report;
using vp::metrics::MetricsReport;
using vp::metrics::SeedEvents;

namespace {

// A seed with all four events: t1 at x, covering moves it by `cover`, compaction by
// `compaction`.
SeedEvents complete_seed(std::int64_t id, const std::string& shape, double x,
                         const Eigen::Vector3d& cover, const Eigen::Vector3d& compaction) {
  SeedEvents e;
  e.id = id;
  e.shape = shape;
  e.reached = {true, true, true, true};
  e.time = {0.5, 1.0, 1.1, 1.6};
  e.position[0] = {x, 0.0, -0.05};
  e.position[1] = e.position[0] + cover;
  e.position[2] = e.position[1];
  e.position[3] = e.position[2] + compaction;
  e.last_position = e.position[3];
  e.last_time = 2.0;
  e.ever_at_rest = true;
  return e;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  return {std::istreambuf_iterator<char>(f), {}};
}

}  // namespace

TEST(MetricsReport, StatisticsPerShapeAndSpacingsOfTheRightSeeds) {
  std::vector<SeedEvents> seeds{
      complete_seed(0, "wedge", 0.00, {0.010, 0.002, -0.004}, {0.0, 0.0, -0.010}),
      complete_seed(1, "wedge", 0.24, {-0.006, 0.004, -0.002}, {0.002, 0.0, -0.006}),
      complete_seed(2, "horse_tooth", 0.50, {0.004, -0.002, 0.0}, {0.0, 0.001, -0.002})};
  SeedEvents falling;  // released, never at rest: in no spacing, no statistics
  falling.id = 3;
  falling.shape = "wedge";
  falling.last_position = {0.7, 0.0, 0.1};
  falling.incomplete = "t1 missing: not at rest yet";
  seeds.push_back(falling);
  const MetricsReport r = make_report(seeds, 1.11, 0.24, {});
  EXPECT_EQ(r.complete, 3);
  EXPECT_TRUE(r.partial);
  EXPECT_NE(r.note.find("1 of 4 seeds incomplete"), std::string::npos);
  ASSERT_EQ(r.displacements.size(), 3u);  // horse_tooth, wedge, all
  EXPECT_EQ(r.displacements[0].shape, "horse_tooth");
  EXPECT_EQ(r.displacements[1].shape, "wedge");
  EXPECT_EQ(r.displacements[2].shape, "all");
  const auto& wedge = r.displacements[1].cover;
  EXPECT_EQ(wedge.seeds, 2);
  EXPECT_LT((wedge.mean - Eigen::Vector3d(0.002, 0.003, -0.003)).norm(), 1e-15);
  // Sample SD of two values a, b: |a - b| / sqrt(2).
  EXPECT_LT((wedge.sd - Eigen::Vector3d(0.016, 0.002, 0.002) / std::sqrt(2.0)).norm(), 1e-15);
  EXPECT_LT((wedge.mean_abs - Eigen::Vector3d(0.008, 0.003, 0.003)).norm(), 1e-15);
  const auto& one = r.displacements[0].compaction;  // a single seed: no SD
  EXPECT_EQ(one.seeds, 1);
  EXPECT_TRUE(std::isnan(one.sd.x()));
  EXPECT_EQ(r.displacements[2].compaction.seeds, 3);
  // Final spacing: the three sown seeds' last positions (x 0.010, 0.236, 0.504);
  // t1 spacing: their t1 positions (0, 0.24, 0.5).
  ASSERT_EQ(r.final_spacing.seeds, 3);
  EXPECT_NEAR(r.final_spacing.values[0], 0.226, 1e-12);
  EXPECT_NEAR(r.final_spacing.values[1], 0.268, 1e-12);
  ASSERT_EQ(r.t1_spacing.seeds, 3);
  EXPECT_NEAR(r.t1_spacing.values[0], 0.24, 1e-12);
  EXPECT_NEAR(r.t1_spacing.values[1], 0.26, 1e-12);
  const std::string h = vp::metrics::headline(r);
  EXPECT_NE(h.find("metrics: 3 of 4 seeds complete; final spacing of 3 seeds: mean 0.247 m"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("covering moved 3 seeds by |dx| 6.7 mm"), std::string::npos) << h;
}

TEST(MetricsReport, FilesHoldEveryFigure) {
  const std::vector<SeedEvents> seeds{
      complete_seed(0, "wedge", 0.00, {0.010, 0.002, -0.004}, {0.0, 0.0, -0.010}),
      complete_seed(1, "wedge", 0.24, {-0.006, 0.004, -0.002}, {0.002, 0.0, -0.006})};
  vp::metrics::FurrowProfile f;
  f.station = 1.0;
  f.depth = 0.05;
  f.floor_depth = 0.046;
  f.top_width = 0.15;
  f.left_slope = 45.0;
  f.right_slope = std::nan("");
  f.section = {{-0.1, 0.0}, {0.0, -0.05}};
  f.note = "right wall has fewer than two points";
  vp::metrics::FurrowProfile g = f;  // a valid station: the headline's furrow
  g.valid = true;
  g.station = 2.0;
  const MetricsReport r = make_report(seeds, 0.75, 0.24, {f, g});
  EXPECT_NE(vp::metrics::headline(r).find(
                "; furrow floor 46.0 mm deep, 150 mm wide at the top (1 station)"),
            std::string::npos)
      << vp::metrics::headline(r);
  const auto dir = std::filesystem::temp_directory_path() / "vp_test_metrics_report";
  std::filesystem::create_directories(dir);
  vp::metrics::write_metrics_json((dir / "metrics.json").string(), r);
  vp::metrics::write_metrics_csv((dir / "metrics.csv").string(), r);
  const YAML::Node j = YAML::LoadFile((dir / "metrics.json").string());
  EXPECT_EQ(j["seeds_total"].as<int>(), 2);
  EXPECT_EQ(j["seeds_complete"].as<int>(), 2);
  EXPECT_FALSE(j["partial"].as<bool>());
  EXPECT_DOUBLE_EQ(j["speed"].as<double>(), 0.75);
  EXPECT_NEAR(j["final_spacing"]["mean"].as<double>(), r.final_spacing.mean, 1e-9);
  EXPECT_NEAR(j["t1_spacing"]["values"][0].as<double>(), 0.24, 1e-9);
  EXPECT_NEAR(j["seeds"][1]["cover"][0].as<double>(), -0.006, 1e-9);
  EXPECT_NEAR(j["seeds"][0]["t4"]["time"].as<double>(), 1.6, 1e-9);
  EXPECT_NEAR(j["displacements"][1]["compaction"]["mean"][2].as<double>(), -0.008, 1e-9);
  EXPECT_NEAR(j["furrow"][0]["floor_depth"].as<double>(), 0.046, 1e-12);
  EXPECT_TRUE(j["furrow"][0]["right_slope_deg"].IsNull());  // NaN is written as null
  EXPECT_NEAR(j["furrow"][0]["section"][1][1].as<double>(), -0.05, 1e-9);
  const std::string csv = slurp(dir / "metrics.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // header + 2 seeds
  EXPECT_EQ(csv.rfind("seed,shape,complete,t1,t1_x,t1_y,t1_z,t2,", 0), 0u);
  EXPECT_NE(csv.find("\n1,wedge,1,0.5,0.24,0,-0.05,1,"), std::string::npos) << csv;
  std::filesystem::remove_all(dir);
}

TEST(MetricsSettings, DefaultsAndKeysWithTheirErrors) {
  using vp::config::ConfigNode;
  const auto d = vp::metrics::load_metrics_settings(ConfigNode::load_string("{}", "m.yaml"));
  EXPECT_DOUBLE_EQ(d.events.rest_distance, 0.002);
  EXPECT_DOUBLE_EQ(d.events.discs_reach, 0.14);
  EXPECT_EQ(d.discs, (std::vector<std::string>{"left_disc", "right_disc"}));
  EXPECT_TRUE(d.furrow.stations.empty());
  const auto s = vp::metrics::load_metrics_settings(ConfigNode::load_string(
      "events: {rest_distance: 1 mm, rest_time: 50 ms, discs_passed: 0.2 m}\n"
      "parts: {discs: [disc], press_wheel: roller}\n"
      "furrow: {stations: [0.5 m, 1500 mm], window: 30 mm}\n",
      "m.yaml"));
  EXPECT_DOUBLE_EQ(s.events.rest_distance, 0.001);
  EXPECT_DOUBLE_EQ(s.events.rest_time, 0.05);
  EXPECT_DOUBLE_EQ(s.events.discs_passed, 0.2);
  EXPECT_EQ(s.discs, (std::vector<std::string>{"disc"}));
  EXPECT_EQ(s.press_wheel, "roller");
  EXPECT_EQ(s.furrow.stations, (std::vector<double>{0.5, 1.5}));
  EXPECT_DOUBLE_EQ(s.furrow.window, 0.03);
  auto error = [](const std::string& yaml) {
    try {
      vp::metrics::load_metrics_settings(ConfigNode::load_string(yaml, "m.yaml"));
    } catch (const vp::config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(error("events: {rest_distance: -1 mm}").find("events.rest_distance"),
            std::string::npos);
  EXPECT_NE(error("events: {discs_reach: 0.3 m, discs_passed: 0.2 m}").find("events.discs_passed"),
            std::string::npos);
  EXPECT_NE(error("furrow: {window: 0 m}").find("furrow.window"), std::string::npos);
  EXPECT_NE(error("parts: {discs: []}").find("parts.discs"), std::string::npos);
}
