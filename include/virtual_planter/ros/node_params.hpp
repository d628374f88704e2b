// Parameters both coupling nodes read: the case (a parameter tree, by default /coupling, as
// `rosparam load CASE.yaml coupling` makes it), the robot description, the package root and the
// wall-time limits. Thin: the core loaders check the values.
#pragma once

#include <ros/ros.h>

#include <string>
#include <vector>

#include "virtual_planter/coupling/coupled_case.hpp"
#include "virtual_planter/coupling/run_checkpoint.hpp"

namespace vp::ros_io {

struct NodeParams {
  std::string package_root;       // ~package_root, default: rospack's path of virtual_planter
  std::string case_namespace;     // ~case, default "/coupling"
  std::string case_yaml;          // the case parameters as YAML text
  coupling::CoupledCase coupled;  // loaded and checked
  std::string robot_description;  // URDF text
  double startup_timeout = 600;   // ~startup_timeout, s of wall time to wait for the peer
  double step_timeout = 60;       // ~step_timeout, s of wall time to wait for one reply
  std::string output_dir;         // ~output_dir, default ./output/coupled (cwd)
  // ~resume (default false): continue from the newest complete checkpoint of the run in
  // output_dir (coupling/run_checkpoint.hpp); ~checkpoint_parts (default "mbd dem"; a sowing run
  // adds "metrics"): the nodes whose checkpoints make one complete.
  bool resume = false;
  std::vector<std::string> checkpoint_parts;
};

// The run's checkpoints (output_dir/checkpoints) for the node of checkpoint part `part`;
// CouplingError when ~checkpoint_parts does not list it.
coupling::CheckpointStore checkpoint_store(const NodeParams& p, const std::string& part);

// Throws config::ConfigError or coupling::CouplingError naming the parameter.
NodeParams load_node_params(ros::NodeHandle& nh, ros::NodeHandle& pnh);

}  // namespace vp::ros_io
