// mbd_node: the multibody side of the lock-step coupling over topics (../shared/design.md).
// Reads the URDF from robot_description and the case from parameters (node_params.hpp); for
// each step k publishes coupling/body_states, waits for coupling/body_wrenches of step k,
// applies them and steps; publishes /clock (use_sim_time) and joint_states at ~frame_rate Hz
// of sim time (default 200; robot_state_publisher turns joint_states into /tf) and at the end.
// Services ~pause_physics and ~unpause_physics (std_srvs/Empty, as Gazebo's): the run holds
// before its next step, /clock stops, and coupling/paused (std_msgs/Bool, latched) tells
// dem_node, whose step timeout then does not run. A paused mbd_node whose master has been gone
// for ~step_timeout stops with an error (nobody can resume it).
// Writes <output_dir>/coupling.csv, joints.csv (coupled_run.hpp) and <output_dir>/inputs/; with
// the case's checkpoint_interval its checkpoints (part "mbd", run_checkpoint.hpp: the multibody,
// the seed meter and the records' sizes) and joint_states at every checkpoint's time (so that a
// resumed run's /tf, which starts there, interpolates as the uninterrupted one's); with ~resume
// it continues from the newest complete checkpoint (node_params.hpp). Exit 0
// at the end of the run, 1 with a message naming the topic or parameter on any error (a wrong step,
// a missing body, a peer that is gone or silent past ~step_timeout).
#include <ros/master.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <std_srvs/Empty.h>

#include <atomic>

#include <cmath>

#include "virtual_planter/coupling/coupled_run.hpp"
#include "virtual_planter/ros/conversions.hpp"
#include "virtual_planter/ros/inbox.hpp"
#include "virtual_planter/ros/node_params.hpp"

namespace {

sensor_msgs::JointState joint_message(const vp::mbd::Multibody& mb) {
  sensor_msgs::JointState m;
  m.header.stamp = ros::Time(mb.time());
  for (const auto& j : mb.joint_states()) {
    m.name.push_back(j.name);
    m.position.push_back(j.position);
    m.velocity.push_back(j.velocity);
    m.effort.push_back(j.effort);
  }
  return m;
}

int run(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  const vp::ros_io::NodeParams p = vp::ros_io::load_node_params(nh, pnh);
  double frame_rate = 200.0;
  pnh.param("frame_rate", frame_rate, frame_rate);
  if (!(frame_rate > 0 && frame_rate <= 1e5))
    throw vp::coupling::CouplingError(pnh.resolveName("frame_rate") + " = " +
                                      std::to_string(frame_rate) + " Hz must be in (0, 1e5]");
  vp::coupling::MbdSide mbd(p.coupled, p.robot_description, "robot_description", p.package_root);
  const vp::coupling::CheckpointStore store = vp::ros_io::checkpoint_store(p, "mbd");
  std::int64_t kept[2] = {-1, -1};  // bytes of coupling.csv and joints.csv to keep
  if (p.resume) {
    std::int64_t n = 0;
    vp::dem::BinaryReader r = store.read_latest("mbd", &n);
    mbd.restore(r);
    for (std::int64_t& k : kept) k = r.get<std::int64_t>();
    r.finish();
    ROS_INFO("mbd_node: resuming from %s at t = %g s (step %lld of %lld)",
             store.path("mbd", n).c_str(), mbd.multibody().time(), static_cast<long long>(n),
             static_cast<long long>(mbd.step_count()));
  }
  vp::coupling::save_inputs(p.output_dir, p.case_yaml, p.robot_description, p.coupled);
  vp::coupling::CouplingRecord record(p.output_dir + "/coupling.csv", kept[0]);
  vp::coupling::JointRecord joint_record(p.output_dir + "/joints.csv", kept[1]);

  ros::Publisher states_pub =
      nh.advertise<virtual_planter::BodyStates>("coupling/body_states", 10, /*latch=*/true);
  // Latched: a viewer opened after the run still learns the time at its end.
  ros::Publisher clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10, /*latch=*/true);
  ros::Publisher joints_pub = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  vp::ros_io::Inbox<virtual_planter::BodyWrenches> wrenches(nh, "coupling/body_wrenches",
                                                            "dem_node");
  ros::Publisher paused_pub = nh.advertise<std_msgs::Bool>("coupling/paused", 1, /*latch=*/true);
  std::atomic<bool> paused{false};
  auto set_paused = [&](bool value) {
    return [&, value](std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
      paused = value;
      ROS_INFO("mbd_node: %s at t = %g s", value ? "paused" : "resumed", mbd.multibody().time());
      return true;
    };
  };
  ros::ServiceServer pause_srv =
      pnh.advertiseService<std_srvs::Empty::Request, std_srvs::Empty::Response>("pause_physics",
                                                                                set_paused(true));
  ros::ServiceServer unpause_srv =
      pnh.advertiseService<std_srvs::Empty::Request, std_srvs::Empty::Response>("unpause_physics",
                                                                                set_paused(false));
  ros::AsyncSpinner services(1);  // the services' queue; the coupling topics have their own
  services.start();
  std_msgs::Bool paused_msg;
  paused_pub.publish(paused_msg);
  joints_pub.publish(joint_message(mbd.multibody()));
  ROS_INFO("mbd_node: %lld steps of %g s; waiting for dem_node (up to %g s)",
           static_cast<long long>(mbd.step_count()), mbd.multibody().time_step(),
           p.startup_timeout);
  wrenches.wait_for_publisher(p.startup_timeout);
  ROS_INFO("mbd_node: dem_node is up; coupling");
  const ros::WallTime start = ros::WallTime::now();
  auto frames = std::int64_t(std::floor(mbd.multibody().time() * frame_rate));
  while (!mbd.done()) {
    if (paused) {
      paused_msg.data = true;
      paused_pub.publish(paused_msg);
      // A paused run waits for unpause_physics, but not for a master that is gone (its
      // launch was killed): nobody could resume it.
      ros::WallTime master_seen = ros::WallTime::now();
      while (paused && ros::ok()) {
        ros::WallDuration(0.02).sleep();
        if ((ros::WallTime::now() - master_seen).toSec() < 1.0) continue;
        if (ros::master::check())
          master_seen = ros::WallTime::now();
        else if ((ros::WallTime::now() - master_seen).toSec() > p.step_timeout)
          throw vp::coupling::CouplingError("the ROS master is gone while paused (for over " +
                                            std::to_string(p.step_timeout) + " s); stopping");
      }
      if (!ros::ok()) throw vp::coupling::CouplingError("mbd_node: shut down while paused");
      paused_msg.data = false;
      paused_pub.publish(paused_msg);
    }
    const vp::coupling::StepStates s = mbd.states();
    states_pub.publish(vp::ros_io::to_msg(s));
    const auto reply = wrenches.wait(s.step == 0 ? p.startup_timeout : p.step_timeout);
    const vp::coupling::StepWrenches w = vp::ros_io::from_msg(*reply);
    mbd.apply(w);
    record.write(s, w);
    joint_record.write(s.step, mbd.multibody());
    // /clock and joint_states at ~frame_rate Hz of sim time: every node with use_sim_time
    // listens to /clock, so a message per step would wake dem_node's threads thousands of
    // times a second in the middle of its OpenMP work.
    const auto frame = std::int64_t(std::floor(mbd.multibody().time() * frame_rate));
    const bool checkpoint = vp::coupling::checkpoint_due(p.coupled, mbd.step());
    if (checkpoint) {
      vp::dem::BinaryWriter w = store.writer();
      mbd.save(w);
      w.put(record.bytes());
      w.put(joint_record.bytes());
      store.write("mbd", mbd.step(), w);
    }
    if (frame > frames || mbd.done() || checkpoint) {
      frames = frame;
      rosgraph_msgs::Clock clock;
      clock.clock = ros::Time(mbd.multibody().time());
      clock_pub.publish(clock);
      joints_pub.publish(joint_message(mbd.multibody()));
    }
  }
  ROS_INFO(
      "mbd_node: done, %lld steps to t = %g s, coupling loop %.3f s; wrote %s/coupling.csv, "
      "joints.csv and inputs/",
      static_cast<long long>(mbd.step_count()), mbd.multibody().time(),
      (ros::WallTime::now() - start).toSec(), p.output_dir.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "mbd_node");
  ros::NodeHandle nh, pnh("~");
  try {
    return run(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("mbd_node: %s", e.what());
    return 1;
  }
}
