#include "virtual_planter/ros/node_params.hpp"

#include <ros/package.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "virtual_planter/coupling/coupling_error.hpp"
#include "virtual_planter/ros/conversions.hpp"

namespace vp::ros_io {

namespace {

double positive_param(ros::NodeHandle& pnh, const std::string& name, double fallback) {
  double v = fallback;
  pnh.param(name, v, fallback);
  if (!(v > 0 && v <= 1e6)) {
    char value[32];
    std::snprintf(value, sizeof value, "%g", v);
    throw coupling::CouplingError(pnh.resolveName(name) + " = " + value + " s must be in (0, 1e6]");
  }
  return v;
}

}  // namespace

NodeParams load_node_params(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  NodeParams p;
  pnh.param<std::string>("package_root", p.package_root, ros::package::getPath("virtual_planter"));
  if (p.package_root.empty())
    throw coupling::CouplingError(pnh.resolveName("package_root") +
                                  " is not set and rospack cannot find virtual_planter "
                                  "(source the workspace's devel/setup.bash)");
  pnh.param<std::string>("case", p.case_namespace, "/coupling");
  XmlRpc::XmlRpcValue tree;
  if (!nh.getParam(p.case_namespace, tree) || tree.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    throw coupling::CouplingError(
        "parameter " + p.case_namespace +
        " holds no case; load one with <rosparam command=\"load\" file=\"CASE.yaml\" ns=\"" +
        p.case_namespace + "\"/> (format: include/virtual_planter/coupling/coupled_case.hpp)");
  p.case_yaml = to_yaml(tree);
  p.coupled = coupling::load_case(
      config::ConfigNode::load_string(p.case_yaml, "rosparam " + p.case_namespace), p.package_root,
      p.package_root);
  if (!nh.getParam("robot_description", p.robot_description) || p.robot_description.empty())
    throw coupling::CouplingError(nh.resolveName("robot_description") +
                                  " is not set; load the URDF with <param "
                                  "name=\"robot_description\" textfile=\"...\"/>");
  p.startup_timeout = positive_param(pnh, "startup_timeout", 600.0);
  p.step_timeout = positive_param(pnh, "step_timeout", 60.0);
  // Never the package's own folder (read-only in an install space): the current directory,
  // which is ROS_HOME for nodes that roslaunch starts.
  pnh.param<std::string>("output_dir", p.output_dir,
                         (std::filesystem::current_path() / "output/coupled").string());
  pnh.param("resume", p.resume, false);
  std::string parts;
  pnh.param<std::string>("checkpoint_parts", parts, "mbd dem");
  std::istringstream words(parts);
  for (std::string w; words >> w;) {
    if (w != "mbd" && w != "dem" && w != "metrics")
      throw coupling::CouplingError(pnh.resolveName("checkpoint_parts") + ": '" + w +
                                    "' is not a checkpoint part; allowed: mbd, dem, metrics");
    p.checkpoint_parts.push_back(w);
  }
  return p;
}

coupling::CheckpointStore checkpoint_store(const NodeParams& p, const std::string& part) {
  if (std::find(p.checkpoint_parts.begin(), p.checkpoint_parts.end(), part) ==
      p.checkpoint_parts.end())
    throw coupling::CouplingError("~checkpoint_parts does not list '" + part +
                                  "', the part of this node");
  return coupling::CheckpointStore(p.output_dir, p.checkpoint_parts,
                                   coupling::run_key(p.case_yaml, p.robot_description));
}

}  // namespace vp::ros_io
