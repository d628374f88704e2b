// metrics_node: the seed metrics of a sowing run, live (../shared/design.md, "Measurements";
// metrics/*.hpp). Follows dem/seed_states and the machine's parts on /tf (the case's
// metrics.parts frames: the discs, the press wheel, the furrower), takes the furrow profile at
// the case's metrics.furrow.stations from dem/soil_cloud once the share has passed each, and
// publishes, latched and updated with every seed state: metrics/seed_events (SeedEvents),
// metrics/displacements (Displacements), metrics/spacing (Spacing), metrics/furrow
// (FurrowProfiles) and metrics/markers (visualization_msgs/MarkerArray). The case comes from
// parameters as for the coupling nodes (node_params.hpp; the target spacing is
// mbd.seed_meter.spacing). It ends after the run's last seed state (within one seed-state
// period of the run's end, step count x MBD step): writes <~output_dir>/metrics.json and
// metrics.csv (metrics_report.hpp), prints the headline figures and exits 0; exit 1 with a
// message naming the topic or parameter when the seed states stop (dem_node gone or silent
// past ~step_timeout) or the case has no seed meter.
#include <ros/ros.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <virtual_planter/SeedStates.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "virtual_planter/coupling/coupled_run.hpp"
#include "virtual_planter/metrics/metrics_recorder.hpp"
#include "virtual_planter/ros/inbox.hpp"
#include "virtual_planter/ros/metrics_conversions.hpp"
#include "virtual_planter/ros/node_params.hpp"

namespace {

using vp::coupling::CouplingError;

// World x of `frame` at `stamp`: the transform at that time once tf has it; `latest` takes the
// newest one instead (the run's end, when no later transform will come). nullopt: not yet.
std::optional<double> frame_x(const tf2_ros::Buffer& tf, const std::string& frame,
                              const ros::Time& stamp, bool latest) {
  try {
    return tf.lookupTransform("world", frame, latest ? ros::Time(0) : stamp)
        .transform.translation.x;
  } catch (const tf2::ExtrapolationException&) {
    // Before the earliest transform kept (robot_state_publisher started after that time):
    // the earliest there is.
    try {
      const auto newest = tf.lookupTransform("world", frame, ros::Time(0));
      if (newest.header.stamp > stamp) return newest.transform.translation.x;
    } catch (const tf2::TransformException&) {
    }
    return std::nullopt;
  } catch (const tf2::TransformException&) {
    return std::nullopt;
  }
}

std::vector<Eigen::Vector3f> cloud_points(const sensor_msgs::PointCloud2& m) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(m.width * m.height);
  sensor_msgs::PointCloud2ConstIterator<float> x(m, "x"), y(m, "y"), z(m, "z");
  for (; x != x.end(); ++x, ++y, ++z) out.emplace_back(*x, *y, *z);
  return out;
}

int run(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  const vp::ros_io::NodeParams p = vp::ros_io::load_node_params(nh, pnh);
  const vp::coupling::CoupledCase& c = p.coupled;
  if (!c.mbd.seed_meter)
    throw CouplingError(p.case_namespace +
                        "/mbd/seed_meter: the case has no seed meter, so "
                        "there are no seeds to follow");
  const vp::metrics::MetricsSettings& ms = c.metrics;
  const double speed = c.mbd.settings.drive ? c.mbd.settings.drive->speed : 0.0;
  const double target = c.mbd.seed_meter->spacing;
  const double end = static_cast<double>(vp::coupling::step_count(c)) * c.mbd.settings.time_step;
  const double period = 1.0 / c.dem.seed_state_rate;

  tf2_ros::Buffer tf(ros::Duration(600.0));
  tf2_ros::TransformListener listener(tf);
  vp::ros_io::Inbox<virtual_planter::SeedStates> seeds_in(nh, "dem/seed_states", "dem_node");
  seeds_in.follow_pause(nh, "coupling/paused");
  sensor_msgs::PointCloud2::ConstPtr cloud;
  ros::Subscriber cloud_sub;
  if (!ms.furrow.stations.empty())
    cloud_sub = nh.subscribe<sensor_msgs::PointCloud2>(
        "dem/soil_cloud", 2, [&cloud](const sensor_msgs::PointCloud2::ConstPtr& m) { cloud = m; });
  auto events_pub = nh.advertise<virtual_planter::SeedEvents>("metrics/seed_events", 1, true);
  auto displacements_pub =
      nh.advertise<virtual_planter::Displacements>("metrics/displacements", 1, true);
  auto spacing_pub = nh.advertise<virtual_planter::Spacing>("metrics/spacing", 1, true);
  auto furrow_pub = nh.advertise<virtual_planter::FurrowProfiles>("metrics/furrow", 1, true);
  auto markers_pub = nh.advertise<visualization_msgs::MarkerArray>("metrics/markers", 1, true);

  vp::metrics::MetricsRecorder recorder(ms, speed, target, c.dem.bed.size.mean_radius,
                                        c.dem.bed.width, c.dem.cloud_stride);
  std::map<std::int64_t, std::vector<Eigen::Vector3d>> paths;
  auto publish = [&](const vp::metrics::MetricsReport& r, double t) {
    events_pub.publish(vp::ros_io::seed_events_msg(r, t));
    displacements_pub.publish(vp::ros_io::displacements_msg(r, t));
    spacing_pub.publish(vp::ros_io::spacing_msg(r, t));
    furrow_pub.publish(vp::ros_io::furrow_msg(r, t));
    markers_pub.publish(vp::ros_io::metrics_markers(r, paths, t));
  };
  // Furrow profiles from the newest soil cloud, for the stations the share has passed.
  auto take_profiles = [&]() {
    if (!cloud) return;
    const auto share = frame_x(tf, ms.furrower, cloud->header.stamp, false);
    if (share && recorder.wants_cloud(*share))
      for (const auto& f :
           recorder.add_cloud(cloud->header.stamp.toSec(), *share, cloud_points(*cloud)))
        ROS_INFO(
            "metrics_node: furrow at x = %.3f m (t = %.3f s): depth %.1f mm, top width "
            "%.1f mm, walls %.1f / %.1f deg%s%s",
            f.station, f.time, 1e3 * f.depth, 1e3 * f.top_width, f.left_slope, f.right_slope,
            f.valid ? "" : "; ", f.note.c_str());
    cloud.reset();
  };

  ROS_INFO("metrics_node: following %s until t = %g s (target spacing %g m)",
           nh.resolveName("dem/seed_states").c_str(), end, target);
  seeds_in.wait_for_publisher(p.startup_timeout);
  bool first = true;
  while (true) {
    const auto m = seeds_in.wait(first ? p.startup_timeout : p.step_timeout);
    first = false;
    const double t = m->header.stamp.toSec();
    const bool last = t + period > end - 1e-9;
    // The parts at this sample's time from tf (it may lag the seed states by a frame).
    const ros::WallTime give_up =
        ros::WallTime::now() + ros::WallDuration(last ? 2.0 : p.step_timeout);
    const vp::metrics::PartsX parts = vp::metrics::parts_x(ms, [&](const std::string& frame) {
      std::optional<double> v;
      while (!(v = frame_x(tf, frame, m->header.stamp, false))) {
        if (!ros::ok()) throw CouplingError("metrics_node: shut down while waiting for /tf");
        if (ros::WallTime::now() > give_up) {
          v = frame_x(tf, frame, m->header.stamp, true);
          if (!v)
            throw CouplingError(
                "/tf: no transform world -> " + frame + " near t = " + std::to_string(t) +
                " s (is robot_state_publisher running? " + "metrics.parts names the frames)");
          break;
        }
        ros::WallDuration(0.005).sleep();
      }
      return *v;
    });
    std::vector<vp::metrics::SeedSample> samples;
    for (const auto& s : m->seeds) {
      const Eigen::Vector3d pos(s.pose.position.x, s.pose.position.y, s.pose.position.z);
      samples.push_back({s.id, s.shape, pos});
      auto& path = paths[s.id];
      if (path.empty() || (path.back() - pos).norm() > 0.005) path.push_back(pos);
    }
    try {
      recorder.add_seeds(t, parts, samples);
    } catch (const std::invalid_argument& e) {
      ROS_WARN("metrics_node: %s: sample skipped", e.what());
    }
    ros::spinOnce();  // the soil cloud
    take_profiles();
    if (last) break;
    publish(recorder.report(), t);
  }
  recorder.finish();
  const vp::metrics::MetricsReport r = recorder.report();
  publish(r, recorder.last_time());
  std::filesystem::create_directories(p.output_dir);
  vp::metrics::write_metrics_json(p.output_dir + "/metrics.json", r);
  vp::metrics::write_metrics_csv(p.output_dir + "/metrics.csv", r);
  ROS_INFO("%s", vp::metrics::headline(r).c_str());
  for (const auto& e : r.seeds)
    if (!e.incomplete.empty())
      ROS_INFO("metrics_node: seed %lld (%s): %s", static_cast<long long>(e.id), e.shape.c_str(),
               e.incomplete.c_str());
  ROS_INFO("metrics_node: done; wrote %s/metrics.json and metrics.csv%s", p.output_dir.c_str(),
           r.partial ? " (partial results, marked so)" : "");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Line-buffered even into roslaunch's pipe: its few lines (the furrow profiles) show as they
  // come, not at exit.
  std::setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);
  ros::init(argc, argv, "metrics_node");
  ros::NodeHandle nh, pnh("~");
  try {
    return run(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("metrics_node: %s", e.what());
    return 1;
  }
}
