<?xml version="1.0"?>
<package format="3">
  <name>virtual_planter</name>
  <version>0.1.0</version>
  <description>
    A virtual single-row maize seeding unit running through discrete-element soil:
    a DEM core (Hertz-Mindlin, EEPA, mesh walls), a Bullet multibody planter, their
    lock-step coupling over ROS topics, and sowing-uniformity metrics.
  </description>
  <maintainer email="founders@virtual-planter.org">virtual_planter founders</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>roslib</depend>
  <depend>sensor_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>std_srvs</depend>
  <depend>yaml-cpp</depend>
  <depend>eigen</depend>
  <depend>bullet</depend>
  <depend>urdfdom</depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <depend>tf2_msgs</depend>
  <depend>rosbag</depend>
  <depend>tf2_ros</depend>
  <exec_depend>tf2_tools</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
</package>
