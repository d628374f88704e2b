// vp_bag_metrics BAG OUTPUT_DIR [--package-root DIR]: the seed metrics of a recorded sowing run
// (sowing.launch record:=true) recomputed from its bag by ros_io::MetricsFeed, the code
// metrics_node runs live, so the numbers equal the live run's. Reads the case from
// /metrics/case, /tf and /tf_static into a tf2 buffer, then every /dem/seed_states message up
// to the run's last and every /dem/soil_cloud message up to that time, in the bag's order (each
// topic has one publisher, so it is the stamps' order). Writes, into OUTPUT_DIR (created):
//   report.json, metrics.csv  as metrics_node's metrics.json and metrics.csv (metrics_report.hpp)
//   draught.csv               time (s), then per contact body the draught -F_x (N) of
//                             /coupling/body_wrenches (world frame: the soil pushes back, -x)
// ROS layer (rosbag, tf2); the Python `vp_report` wraps it with the plots and report.md.
// Exit 0; 1 with one line "vp_bag_metrics: ..." naming the bag and the missing topic (an empty
// bag, one without the run's topics, a truncated or unindexed one), nothing written.
#include <ros/package.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_msgs/String.h>
#include <tf2/buffer_core.h>
#include <tf2_msgs/TFMessage.h>
#include <virtual_planter/BodyWrenches.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "virtual_planter/config/config_node.hpp"
#include "virtual_planter/metrics/metrics_report.hpp"
#include "virtual_planter/ros/metrics_feed.hpp"

namespace {

struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The messages of `topic` as M; Failure naming the bag and topic when there are none or they are
// of another type.
template <class M>
std::vector<typename M::ConstPtr> messages(const rosbag::Bag& bag, const std::string& topic,
                                           const std::string& why, bool required = true) {
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  std::vector<typename M::ConstPtr> out;
  for (const rosbag::MessageInstance& m : view) {
    typename M::ConstPtr p = m.instantiate<M>();
    if (!p)
      throw Failure(bag.getFileName() + ": " + topic + " holds " + m.getDataType() + ", not " +
                    ros::message_traits::DataType<M>::value());
    out.push_back(p);
  }
  if (out.empty() && required)
    throw Failure(bag.getFileName() + ": no message on " + topic + " (" + why +
                  "; sowing.launch record:=true records it)");
  return out;
}

void write_draught(const std::string& path,
                   const std::vector<virtual_planter::BodyWrenches::ConstPtr>& wrenches) {
  std::ofstream out(path);
  out << "time";
  for (const auto& b : wrenches.front()->bodies) out << "," << b.name;
  out << "\n" << std::setprecision(9);
  for (const auto& w : wrenches) {
    out << w->header.stamp.toSec();
    for (const auto& b : w->bodies) out << "," << -b.force.x;
    out << "\n";
  }
  if (!out) throw Failure("cannot write " + path);
}

int run(const std::string& bag_path, const std::string& output, const std::string& root) {
  rosbag::Bag bag;
  try {
    bag.open(bag_path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw Failure(bag_path + ": not a readable bag (" + e.what() +
                  "; a bag cut short by a killed recorder may be recovered with `rosbag reindex`)");
  }
  const auto cases = messages<std_msgs::String>(bag, "/metrics/case", "the case of the run");
  const auto case_node =
      vp::config::ConfigNode::load_string(cases.front()->data, bag_path + ":/metrics/case");
  const vp::coupling::CoupledCase c = vp::coupling::load_case(case_node, root, root);
  vp::ros_io::MetricsFeed feed(c, bag_path + ":/metrics/case");
  const auto states =
      messages<virtual_planter::SeedStates>(bag, "/dem/seed_states", "the seeds' states");
  const auto wrenches =
      messages<virtual_planter::BodyWrenches>(bag, "/coupling/body_wrenches", "the parts' draught");
  const auto tf_moving = messages<tf2_msgs::TFMessage>(bag, "/tf", "the machine's parts");
  const auto tf_static = messages<tf2_msgs::TFMessage>(bag, "/tf_static", "", false);

  const ros::Time end_stamp = states.back()->header.stamp;
  tf2::BufferCore tf(ros::Duration(end_stamp.toSec() + 60.0));
  for (const auto* list : {&tf_static, &tf_moving})
    for (const auto& m : *list)
      for (const auto& t : m->transforms) tf.setTransform(t, "bag", list == &tf_static);

  ros::Time last_stamp;
  for (const auto& m : states) {
    auto part_x = [&](const std::string& frame) -> std::optional<double> {
      vp::ros_io::FrameX f = vp::ros_io::frame_x(tf, frame, m->header.stamp, false);
      if (!f.x && !f.before_first)  // past the last transform, as metrics_node at the end
        f = vp::ros_io::frame_x(tf, frame, m->header.stamp, true);
      if (!f.x && !f.before_first)
        throw Failure(bag_path + ": /tf has no transform world -> " + frame +
                      " (metrics.parts of the case names the frames)");
      return f.x;
    };
    if (const auto skipped = feed.add_seed_states(*m, part_x))
      std::cerr << "vp_bag_metrics: " << *skipped << ": sample skipped\n";
    last_stamp = m->header.stamp;
    if (feed.last(m->header.stamp)) break;
  }
  if (feed.wants_clouds())
    for (const auto& m : messages<sensor_msgs::PointCloud2>(
             bag, "/dem/soil_cloud",
             "the soil, for the furrow profiles at metrics.furrow.stations")) {
      if (m->header.stamp > last_stamp) break;
      const auto share = vp::ros_io::frame_x(tf, feed.furrower(), m->header.stamp, false);
      if (share.x) feed.add_cloud(*m, *share.x);
    }
  const vp::metrics::MetricsReport r = feed.finish();

  std::filesystem::create_directories(output);
  vp::metrics::write_metrics_json(output + "/report.json", r);
  vp::metrics::write_metrics_csv(output + "/metrics.csv", r);
  write_draught(output + "/draught.csv", wrenches);
  std::cout << vp::metrics::headline(r) << "\n"
            << "vp_bag_metrics: " << states.size() << " seed states, " << wrenches.size()
            << " wrenches from " << bag_path << "; wrote " << output
            << "/report.json, metrics.csv, draught.csv\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string root;
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--package-root") {
      root = args[i + 1];
      args.erase(args.begin() + i, args.begin() + i + 2);
      break;
    }
  if (args.size() != 2) {
    std::cerr << "usage: vp_bag_metrics BAG OUTPUT_DIR [--package-root DIR]\n";
    return 2;
  }
  if (root.empty()) root = ros::package::getPath("virtual_planter");
  if (root.empty()) {
    std::cerr << "vp_bag_metrics: rospack cannot find virtual_planter (source the workspace's "
                 "devel/setup.bash, or give --package-root)\n";
    return 1;
  }
  try {
    return run(args[0], args[1], root);
  } catch (const std::exception& e) {
    std::cerr << "vp_bag_metrics: " << e.what() << "\n";
    return 1;
  }
}
