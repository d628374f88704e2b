// load_multibody_settings (multibody_settings.hpp): values in SI, unit families per spring,
// optional sections, and every kind of bad entry a ConfigError naming the file and key path.
#include <gtest/gtest.h>

#include <cmath>

#include "virtual_planter/mbd/multibody.hpp"
#include "virtual_planter/mbd/multibody_settings.hpp"

using vp::config::ConfigError;
using vp::config::ConfigNode;
using vp::mbd::JointUnits;
using vp::mbd::load_multibody_settings;
using vp::mbd::MbdError;
using vp::mbd::MultibodySettings;

namespace {

const std::string kFull = R"(
simulation:
  time_step: 0.3 ms
  gravity: [0, 0, -9.81 m/s^2]
joints:
  - joint: coverer_pivot
    spring: {stiffness: 40 N*m/deg, preload: 12 N*m, damping: 2 N*m*s/rad, rest: 10 deg}
  - joint: press_slide
    spring: {stiffness: 2 N/mm, preload: 50 N, damping: 30 N*s/m, rest: 10 mm}
  - joint: bare
    spring: {stiffness: 5}
stops: {stiffness: 1e5, damping: 100}
drive: {joint: traction, speed: 4 km/h, ramp_time: 200 ms}
loops:
  - {joint: arm_coverer, link: press_wheel_arm, frame: coverer_link_pin, axis: [0, 2e-1, 0]}
other_section: {anything: 1}
)";

std::string error_of(const std::string& yaml) {
  try {
    load_multibody_settings(ConfigNode::load_string(yaml, "s.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << yaml;
  return "";
}

const std::string kHead = R"(
simulation: {time_step: 3e-4, gravity: [0, 0, -9.81]}
stops: {stiffness: 0, damping: 0}
)";

}  // namespace

TEST(MultibodySettings, FullFileReadsInSi) {
  const ConfigNode root = ConfigNode::load_string(kFull, "s.yaml");
  const MultibodySettings s = load_multibody_settings(root);
  EXPECT_DOUBLE_EQ(s.time_step, 3e-4);
  EXPECT_EQ(s.gravity, Eigen::Vector3d(0, 0, -9.81));
  ASSERT_EQ(s.springs.size(), 3u);
  EXPECT_EQ(s.springs[0].joint, "coverer_pivot");
  EXPECT_DOUBLE_EQ(s.springs[0].stiffness, 40 * 180 / M_PI);
  EXPECT_DOUBLE_EQ(s.springs[0].preload, 12);
  EXPECT_DOUBLE_EQ(s.springs[0].damping, 2);
  EXPECT_DOUBLE_EQ(s.springs[0].rest, 10 * M_PI / 180);
  EXPECT_EQ(s.springs[0].units, JointUnits::kAngular);
  EXPECT_DOUBLE_EQ(s.springs[1].stiffness, 2000);
  EXPECT_DOUBLE_EQ(s.springs[1].preload, 50);
  EXPECT_DOUBLE_EQ(s.springs[1].damping, 30);
  EXPECT_DOUBLE_EQ(s.springs[1].rest, 0.01);
  EXPECT_EQ(s.springs[1].units, JointUnits::kLinear);
  EXPECT_DOUBLE_EQ(s.springs[2].stiffness, 5);
  EXPECT_EQ(s.springs[2].preload, 0);  // optional keys default to 0
  EXPECT_EQ(s.springs[2].units, JointUnits::kUnspecified);
  EXPECT_DOUBLE_EQ(s.stops.stiffness, 1e5);
  EXPECT_DOUBLE_EQ(s.stops.damping, 100);
  ASSERT_TRUE(s.drive.has_value());
  EXPECT_EQ(s.drive->joint, "traction");
  EXPECT_DOUBLE_EQ(s.drive->speed, 4 / 3.6);
  EXPECT_DOUBLE_EQ(s.drive->ramp_time, 0.2);
  ASSERT_EQ(s.loops.size(), 1u);
  EXPECT_EQ(s.loops[0].joint, "arm_coverer");
  EXPECT_EQ(s.loops[0].link, "press_wheel_arm");
  EXPECT_EQ(s.loops[0].frame, "coverer_link_pin");
  EXPECT_EQ(s.loops[0].axis, Eigen::Vector3d(0, 1, 0));  // normalised
  // The loader leaves the rest of the file to its caller's check_all_used.
  try {
    root.check_all_used();
    ADD_FAILURE() << "other_section was not reported";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("other_section"), std::string::npos) << e.what();
  }
}

TEST(MultibodySettings, OptionalSections) {
  const MultibodySettings s = load_multibody_settings(ConfigNode::load_string(kHead, "s.yaml"));
  EXPECT_TRUE(s.springs.empty());
  EXPECT_FALSE(s.drive.has_value());
  EXPECT_TRUE(s.loops.empty());
  EXPECT_EQ(s.stops.stiffness, 0.0);
}

TEST(MultibodySettings, DriveProfileRampsThenHolds) {
  const vp::mbd::DriveProfile d{"traction", 1.11, 0.2};
  EXPECT_DOUBLE_EQ(d.velocity(0.0), 0.0);
  EXPECT_DOUBLE_EQ(d.velocity(0.1), 0.555);
  EXPECT_DOUBLE_EQ(d.velocity(0.2), 1.11);
  EXPECT_DOUBLE_EQ(d.velocity(3.0), 1.11);
  EXPECT_DOUBLE_EQ((vp::mbd::DriveProfile{"t", 1.47, 0.0}).velocity(0.0), 1.47);
}

TEST(MultibodySettings, BadEntriesNameTheKeyPath) {
  const auto contains = [](const std::string& e, const std::string& part) {
    EXPECT_NE(e.find(part), std::string::npos) << "'" << part << "' not in: " << e;
  };
  {
    const std::string e =
        error_of(kHead + "joints:\n  - {joint: a, spring: {stiffness: -3 N*m/rad}}\n");
    contains(e, "s.yaml");
    contains(e, "joints[0].spring.stiffness");
    contains(e, "[0, 1e+12]");
  }
  contains(error_of(kHead + "joints:\n  - {joint: a, spring: {stiffness: 3, damping: -1}}\n"),
           "joints[0].spring.damping");
  contains(error_of(kHead + "joints:\n  - {joint: a, spring: {stiffness: 3 kg}}\n"),
           "joints[0].spring.stiffness");
  contains(error_of(kHead + "joints:\n  - {joint: a, spring: {stiffness: 3 N/m, rest: 1 deg}}\n"),
           "mixes angular and linear units");
  contains(error_of(kHead + "joints:\n  - {joint: a, sprng: {stiffness: 3}}\n"),
           "joints[0].spring");
  contains(error_of(kHead + "joints:\n  - {joint: a, spring: {stiffness: 3}}\n"
                            "  - {joint: a, spring: {stiffness: 4}}\n"),
           "listed twice");
  contains(error_of("simulation: {time_step: 0.02 s, gravity: [0, 0, -9.81]}\n"
                    "stops: {stiffness: 0, damping: 0}\n"),
           "simulation.time_step");
  contains(error_of("simulation: {time_step: 0.02 s, gravity: [0, 0, -9.81]}\n"
                    "stops: {stiffness: 0, damping: 0}\n"),
           "(0, 0.01]");
  contains(error_of("simulation: {time_step: 3e-4}\nstops: {stiffness: 0, damping: 0}\n"),
           "simulation.gravity");
  contains(error_of("simulation: {time_step: 3e-4, gravity: [0, 0, -9.81]}\n"), "stops");
  contains(
      error_of(kHead + "stops_extra: 1\n" + "drive: {joint: t, speed: 12 m/s, ramp_time: 1}\n"),
      "drive.speed");
  contains(error_of(kHead + "drive: {joint: t, speed: 1, ramp_time: -1 s}\n"), "drive.ramp_time");
  contains(error_of(kHead + "joints:\n  - {joint: t, spring: {stiffness: 3}}\n" +
                    "drive: {joint: t, speed: 1, ramp_time: 1}\n"),
           "drive.joint");
  const std::string loop = kHead + "loops:\n  - {joint: j, link: a, frame: ";
  contains(error_of(loop + "a, axis: [0, 1, 0]}\n"), "loops[0].frame");
  contains(error_of(loop + "b, axis: [0, 0, 0]}\n"), "has no direction");
  contains(error_of(loop + "b, axis: [0, 2, 0]}\n"), "loops[0].axis");
  contains(error_of(loop + "b, axis: [0, 1]}\n"), "loops[0].axis");
  contains(error_of(loop + "'', axis: [0, 1, 0]}\n"), "loops[0].frame");
  contains(
      error_of(loop + "b, axis: [0, 1, 0]}\n  - {joint: j, link: c, frame: d, axis: [1, 0, 0]}\n"),
      "listed twice");
}

TEST(MultibodySettings, UnknownKeysAreLeftToCheckAllUsed) {
  // A misspelt optional key is not read by the loader; the caller's check_all_used names it.
  const ConfigNode root = ConfigNode::load_string(
      kHead + "joints:\n  - {joint: a, spring: {stiffness: 3, dampng: 1}}\n", "s.yaml");
  load_multibody_settings(root);
  try {
    root.check_all_used();
    ADD_FAILURE() << "the misspelt key was not reported";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("joints[0].spring.dampng"), std::string::npos) << e.what();
  }
}

TEST(MultibodySettings, SpringOnAJointTheUrdfLacksIsAnMbdError) {
  const std::string urdf =
      "<robot name='r'><link name='frame'/><link name='arm'><inertial><mass value='1'/>"
      "<inertia ixx='0.01' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'/></inertial></link>"
      "<joint name='pivot' type='continuous'><parent link='frame'/><child link='arm'/>"
      "<axis xyz='0 1 0'/></joint></robot>";
  const MultibodySettings s = load_multibody_settings(ConfigNode::load_string(
      kHead + "joints:\n  - {joint: pivit, spring: {stiffness: 3 N*m/rad}}\n", "s.yaml"));
  try {
    vp::mbd::Multibody mb(urdf, "r.urdf", "", s);
    ADD_FAILURE() << "accepted";
  } catch (const MbdError& e) {
    EXPECT_NE(std::string(e.what()).find("'pivit'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("movable joints: pivot"), std::string::npos) << e.what();
  }
  // Linear units on a revolute joint.
  const MultibodySettings lin = load_multibody_settings(ConfigNode::load_string(
      kHead + "joints:\n  - {joint: pivot, spring: {stiffness: 3 N/m}}\n", "s.yaml"));
  EXPECT_THROW(vp::mbd::Multibody(urdf, "r.urdf", "", lin), MbdError);
}
