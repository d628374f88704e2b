// Translations between the coupling layer's plain data (coupling/step_data.hpp) and the ROS
// messages of msg/ (exact: float64 fields carry the doubles unchanged), the seed and soil
// outputs, and ROS parameters back to YAML text for the core loaders.
#pragma once

#include <XmlRpcValue.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/WrenchStamped.h>
#include <sensor_msgs/PointCloud2.h>
#include <virtual_planter/BodyStates.h>
#include <virtual_planter/BodyWrenches.h>
#include <virtual_planter/SeedStates.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "virtual_planter/coupling/coupled_run.hpp"
#include "virtual_planter/coupling/dem_side.hpp"
#include "virtual_planter/coupling/step_data.hpp"

namespace vp::ros_io {

// Stamp `time` (sim time, s), frame "world".
std_msgs::Header world_header(double time);
geometry_msgs::Vector3 vector_msg(const Eigen::Vector3d& v);
geometry_msgs::Point point_msg(const Eigen::Vector3d& v);

virtual_planter::BodyStates to_msg(const coupling::StepStates& s);
coupling::StepStates from_msg(const virtual_planter::BodyStates& m);
virtual_planter::BodyWrenches to_msg(const coupling::StepWrenches& w);
coupling::StepWrenches from_msg(const virtual_planter::BodyWrenches& m);

virtual_planter::SeedStates seeds_msg(const std::vector<coupling::SeedSnapshot>& seeds,
                                      double time);
// The seeds for rviz: one SPHERE_LIST marker (ns "seeds", frame "world") with a point per seed
// (centre of mass), 8 mm spheres in maize yellow; an empty list when there are none.
visualization_msgs::MarkerArray seed_markers(const std::vector<coupling::SeedSnapshot>& seeds,
                                             double time);
// x, y, z float32 points (m) in frame "world", one row.
sensor_msgs::PointCloud2 cloud_msg(const std::vector<Eigen::Vector3f>& points, double time);

// A contact body's wrench in its own link frame (frame_id = the link's name, as robot_state_
// publisher names the /tf frames) for rviz's WrenchStamped display and rqt_plot: the world-frame
// force and torque (about the link origin) rotated by the link's orientation R (link -> world):
//   f_link = R^T f_world,  tau_link = R^T tau_world.
geometry_msgs::WrenchStamped wrench_msg(const coupling::BodyWrenchData& w,
                                        const Eigen::Quaterniond& link_to_world, double time);

// /diagnostics of one node: one status `name` (level OK, or WARN when `warning` is not empty,
// which is then its message) with the run's progress as key-values in SI units: sim_time (s),
// end_time (s), real_time_factor, particle_steps_per_s, eta (s of wall time), then `extra`.
diagnostic_msgs::DiagnosticArray status_msg(
    const std::string& name, const coupling::RunProgress& p, const std::string& warning,
    const std::vector<std::pair<std::string, std::string>>& extra, double time);

// A parameter tree as YAML text: maps, lists, strings, booleans, integers, and doubles with 17
// significant digits (read back exactly).
std::string to_yaml(const XmlRpc::XmlRpcValue& v);

}  // namespace vp::ros_io
