// Multibody (multibody.hpp) against theory: pendulum period, spring equilibrium, constant
// force and torque, one-step wrenches, wrenches about the link origin, the prescribed drive,
// end stops, and every kind of bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "virtual_planter/mbd/multibody.hpp"

using vp::mbd::JointSpring;
using vp::mbd::JointUnits;
using vp::mbd::MbdError;
using vp::mbd::Multibody;
using vp::mbd::MultibodySettings;

namespace {

constexpr double kG = 9.81;

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream os;
  os.precision(17);
  os << v.x() << " " << v.y() << " " << v.z();
  return os.str();
}

// <inertial> with mass m, centre xyz, frame rpy and the tensor (ixx iyy izz ixy ixz iyz).
std::string inertial(double m, const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy,
                     const Eigen::Vector3d& diag, const Eigen::Vector3d& off = {0, 0, 0}) {
  std::ostringstream os;
  os.precision(17);
  os << "<inertial><origin xyz='" << vec(xyz) << "' rpy='" << vec(rpy) << "'/><mass value='" << m
     << "'/><inertia ixx='" << diag.x() << "' iyy='" << diag.y() << "' izz='" << diag.z()
     << "' ixy='" << off.x() << "' ixz='" << off.y() << "' iyz='" << off.z() << "'/></inertial>";
  return os.str();
}

std::string link(const std::string& name, const std::string& body = "") {
  return "<link name='" + name + "'>" + body + "</link>";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& extra = "") {
  return "<joint name='" + name + "' type='" + type + "'><parent link='" + parent +
         "'/><child link='" + child + "'/>" + extra + "</joint>";
}

std::string robot(const std::string& body) {
  return "<robot name='test'>" + body + "</robot>";
}

// Inertia tensor of an <inertial> in the link frame: R(rpy) I R(rpy)^T.
Eigen::Matrix3d link_tensor(const Eigen::Vector3d& rpy, const Eigen::Vector3d& diag,
                            const Eigen::Vector3d& off = {0, 0, 0}) {
  Eigen::Matrix3d t;
  t << diag.x(), off.x(), off.y(), off.x(), diag.y(), off.z(), off.y(), off.z(), diag.z();
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return r * t * r.transpose();
}

MultibodySettings no_gravity() {
  MultibodySettings s;
  s.gravity.setZero();
  return s;
}

std::string error_of(const std::string& urdf, const MultibodySettings& s = {},
                     const std::string& mesh_root = "") {
  try {
    Multibody mb(urdf, "test.urdf", mesh_root, s);
  } catch (const MbdError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << urdf;
  return "";
}

// A compound pendulum swinging about y: bob COM at 0.8 m below the pivot, its inertia given
// in a rotated frame with products of inertia; a massless tip frame 0.8 m below the pivot.
const Eigen::Vector3d kBobRpy(0.4, -0.3, 1.1), kBobDiag(0.006, 0.004, 0.005),
    kBobOff(0.0005, -0.0003, 0.0002);
const double kBobMass = 1.5, kBobDist = 0.8;

std::string pendulum_urdf() {
  return robot(
      link("world") +
      link("bob", inertial(kBobMass, {0, 0, -kBobDist}, kBobRpy, kBobDiag, kBobOff)) + link("tip") +
      joint("pivot", "continuous", "world", "bob", "<origin xyz='0 0 2'/><axis xyz='0 1 0'/>") +
      joint("tip_mount", "fixed", "bob", "tip", "<origin xyz='0 0 -0.8'/>"));
}

}  // namespace

TEST(Multibody, PendulumKeepsItsAnalyticPeriod) {
  Multibody mb(pendulum_urdf(), "pendulum.urdf", "", MultibodySettings{});
  EXPECT_EQ(mb.link_names(), (std::vector<std::string>{"world", "bob", "tip"}));
  EXPECT_EQ(mb.joint_names(), (std::vector<std::string>{"pivot"}));
  const double theta0 = 0.01;
  mb.set_joint_position("pivot", theta0);
  // T = 2 pi sqrt(I_pivot / (m g d)) (1 + theta0^2 / 16), I_pivot = I_yy + m d^2.
  const double i_pivot =
      link_tensor(kBobRpy, kBobDiag, kBobOff)(1, 1) + kBobMass * kBobDist * kBobDist;
  const double period =
      2 * M_PI * std::sqrt(i_pivot / (kBobMass * kG * kBobDist)) * (1 + theta0 * theta0 / 16);
  const int tip = mb.link_index("tip");
  std::vector<double> crossings;  // downward zero crossings, linearly interpolated
  double q_prev = theta0, max_kin_error = 0.0;
  const double h = mb.time_step();
  while (mb.time() < 10.5 * period) {
    mb.step();
    const auto js = mb.joint_states().at(0);
    if (q_prev > 0 && js.position <= 0)
      crossings.push_back(mb.time() - h * js.position / (js.position - q_prev));
    q_prev = js.position;
    // The tip frame: R_y(q) (0, 0, -0.8) + (0, 0, 2), velocity qdot (-0.8 cos q, 0, 0.8 sin q).
    const auto s = mb.link_state(tip);
    const double q = js.position, qd = js.velocity;
    const Eigen::Vector3d p(-0.8 * std::sin(q), 0, 2 - 0.8 * std::cos(q));
    const Eigen::Vector3d v(-0.8 * std::cos(q) * qd, 0, 0.8 * std::sin(q) * qd);
    max_kin_error =
        std::max({max_kin_error, (s.position - p).norm(), (s.linear_velocity - v).norm(),
                  (s.angular_velocity - Eigen::Vector3d(0, qd, 0)).norm(),
                  s.orientation.angularDistance(
                      Eigen::Quaterniond(Eigen::AngleAxisd(q, Eigen::Vector3d::UnitY())))});
  }
  ASSERT_GE(crossings.size(), 10u);
  const double measured = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double rel = std::abs(measured / period - 1);
  std::printf("pendulum: T theory %.9f s, measured %.9f s, relative error %.2e\n", period, measured,
              rel);
  EXPECT_LT(rel, 5e-3);
  EXPECT_LT(rel, 2e-4);  // what a double-precision btMultiBody keeps
  EXPECT_LT(max_kin_error, 1e-12);
}

TEST(Multibody, SpringPreloadedArmSettlesAtTheAnalyticAngle) {
  // Arm along +x, axis -y (q > 0 lifts it): equilibrium P - k q = m g d cos q.
  const double m = 2.0, d = 0.5, k = 20.0, preload = 20.0;
  const std::string urdf =
      robot(link("frame") + link("arm", inertial(m, {d, 0, 0}, {0, 0, 0}, {0.01, 0.01, 0.01})) +
            joint("arm_pivot", "revolute", "frame", "arm",
                  "<axis xyz='0 -1 0'/><limit lower='-1.5' upper='1.5' effort='0' velocity='0'/>"));
  MultibodySettings s;
  s.springs.push_back({"arm_pivot", k, preload, 3.0, 0.0, JointUnits::kAngular});
  s.stops = {1e4, 10};
  Multibody mb(urdf, "arm.urdf", "", s);
  while (mb.time() < 8.0) mb.step();
  double q = 0.5;  // Newton on f(q) = P - k q - m g d cos q
  for (int it = 0; it < 50; ++it)
    q -= (preload - k * q - m * kG * d * std::cos(q)) / (-k + m * kG * d * std::sin(q));
  const auto js = mb.joint_state("arm_pivot");
  std::printf("spring arm: theory %.9f rad, settled %.9f rad, effort %.6f N*m (m g d cos q %.6f)\n",
              q, js.position, js.effort, m * kG * d * std::cos(q));
  EXPECT_NEAR(js.position, q, 1e-3);
  EXPECT_NEAR(js.position, q, 1e-6);
  EXPECT_NEAR(js.velocity, 0.0, 1e-6);
  EXPECT_NEAR(js.effort, m * kG * d * std::cos(q), 1e-4);
}

TEST(Multibody, ConstantForceOnAPrismaticLinkGivesUniformAcceleration) {
  // Joint axis x in a joint frame yawed by 0.5 rad; COM offset from the link origin.
  const double m = 3.0, f = 6.0, yaw = 0.5;
  const std::string urdf =
      robot(link("base") +
            link("slider", inertial(m, {0.2, -0.1, 0.3}, {0.1, 0.2, 0.3}, {0.1, 0.2, 0.25})) +
            joint("slide", "prismatic", "base", "slider",
                  "<origin xyz='1 2 3' rpy='0 0 0.5'/><axis xyz='1 0 0'/>"
                  "<limit lower='-100' upper='100' effort='0' velocity='0'/>"));
  Multibody mb(urdf, "slider.urdf", "", no_gravity());
  const Eigen::Vector3d axis(std::cos(yaw), std::sin(yaw), 0);
  const Eigen::Vector3d normal(-std::sin(yaw), std::cos(yaw), 0);
  const int slider = mb.link_index("slider");
  const double h = mb.time_step(), a = f / m;
  const int n = 3334;  // t = 1.0002 s
  for (int k = 0; k < n; ++k) {
    // The axial part accelerates it; a normal force and any torque are taken by the joint.
    mb.apply_wrench(slider, f * axis + 50.0 * normal + Eigen::Vector3d(0, 0, 7), {1, 2, 3});
    mb.step();
  }
  const double t = mb.time();
  const auto js = mb.joint_state("slide");
  // Semi-implicit Euler: v_n = a t_n exactly, x_n = a h^2 n (n + 1) / 2 = a t^2 / 2 + a h t / 2.
  const double x_discrete = a * h * h * n * (n + 1) / 2.0, x_theory = a * t * t / 2.0;
  std::printf("prismatic force: x %.12f m, F t^2/(2m) %.12f m (rel %.2e = h/t), v rel error %.2e\n",
              js.position, x_theory, js.position / x_theory - 1, js.velocity / (a * t) - 1);
  EXPECT_NEAR(js.velocity / (a * t), 1.0, 1e-12);
  EXPECT_NEAR(js.position / x_discrete, 1.0, 1e-12);
  EXPECT_NEAR(js.position / x_theory, 1.0, 1.01 * h / t);       // first order in h
  EXPECT_NEAR(js.position - x_theory, a * h * t / 2.0, 1e-12);  // the whole difference
  const auto s = mb.link_state(slider);
  EXPECT_LT((s.position - (Eigen::Vector3d(1, 2, 3) + js.position * axis)).norm(), 1e-12);
  EXPECT_LT((s.linear_velocity - js.velocity * axis).norm(), 1e-12);
  EXPECT_LT(s.angular_velocity.norm(), 1e-15);
}

TEST(Multibody, ConstantTorqueOnARevoluteLinkGivesAlphaTorqueOverInertia) {
  // Axis z through the link origin; COM offset and a rotated, full inertia tensor; gravity
  // along the axis exerts no torque about it. I_axis = I_zz + m (cx^2 + cy^2).
  const double m = 2.5, torque = 0.7;
  const Eigen::Vector3d c(0.3, 0.1, -0.2), rpy(0.3, -0.2, 0.7), diag(0.02, 0.05, 0.04),
      off(0.002, -0.001, 0.003);
  const std::string urdf =
      robot(link("base") + link("rotor", inertial(m, c, rpy, diag, off)) +
            joint("spin", "continuous", "base", "rotor", "<axis xyz='0 0 1'/>"));
  Multibody mb(urdf, "rotor.urdf", "", MultibodySettings{});
  const double i_axis = link_tensor(rpy, diag, off)(2, 2) + m * (c.x() * c.x() + c.y() * c.y());
  const int rotor = mb.link_index("rotor");
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    mb.apply_wrench(rotor, {0, 0, 0}, {0, 0, torque});
    mb.step();
  }
  const auto js = mb.joint_state("spin");
  const double alpha = torque / i_axis, t = mb.time();
  std::printf("revolute torque: omega %.12f rad/s, T t / I %.12f rad/s (rel %.2e)\n", js.velocity,
              alpha * t, js.velocity / (alpha * t) - 1);
  EXPECT_NEAR(js.velocity / (alpha * t), 1.0, 1e-10);
  const double h = mb.time_step();
  EXPECT_NEAR(js.position / (alpha * h * h * n * (n + 1) / 2.0), 1.0, 1e-10);
  EXPECT_LT((mb.link_state(rotor).angular_velocity - Eigen::Vector3d(0, 0, js.velocity)).norm(),
            1e-12);
}

TEST(Multibody, WrenchActsForExactlyOneStep) {
  const double m = 4.0;
  const std::string urdf =
      robot(link("base") + link("slider", inertial(m, {0, 0, 0}, {0, 0, 0}, {1, 1, 1})) +
            joint("slide", "prismatic", "base", "slider",
                  "<axis xyz='0 1 0'/><limit lower='-1' upper='1' effort='0' velocity='0'/>"));
  Multibody mb(urdf, "slider.urdf", "", no_gravity());
  const int slider = mb.link_index("slider");
  mb.apply_wrench(slider, {0, 10, 0}, {0, 0, 0});
  mb.apply_wrench(slider, {0, 2, 0}, {0, 0, 0});  // calls before one step add up
  mb.step();
  mb.step();
  const double expected = 12.0 * mb.time_step() / m;
  std::printf("one-step wrench: v %.17g m/s, F dt / m %.17g m/s\n",
              mb.joint_state("slide").velocity, expected);
  EXPECT_NEAR(mb.joint_state("slide").velocity, expected, 1e-15);
  EXPECT_NEAR(mb.link_state(slider).linear_velocity.y(), expected, 1e-15);
}

TEST(Multibody, WrenchIsAboutTheLinkOriginNotTheCentreOfMass) {
  // Link A turns about z at its origin (COM at 0.2 m); link B is fixed to A 1 m out, its COM
  // 0.3 m further. A force F_y at B's origin: tau = 1 m * F_y about the axis (it would be
  // 1.3 m * F_y if applied at B's COM). A torque about B's origin adds directly.
  const double ma = 1.0, mb_mass = 2.0, iz_a = 0.01, iz_b = 0.02, fy = 10.0, tz = 3.0;
  const std::string urdf =
      robot(link("base") + link("a", inertial(ma, {0.2, 0, 0}, {0, 0, 0}, {0.01, 0.01, iz_a})) +
            link("b", inertial(mb_mass, {0.3, 0, 0}, {0, 0, 0}, {0.02, 0.02, iz_b})) +
            joint("hinge", "continuous", "base", "a", "<axis xyz='0 0 1'/>") +
            joint("weld", "fixed", "a", "b", "<origin xyz='1 0 0'/>"));
  const double i_axis = iz_a + ma * 0.2 * 0.2 + iz_b + mb_mass * 1.3 * 1.3;
  {
    Multibody mb(urdf, "lever.urdf", "", no_gravity());
    mb.apply_wrench(mb.link_index("b"), {0, fy, 0}, {0, 0, 0});
    mb.step();
    const double omega = mb.joint_state("hinge").velocity;
    const double expected = 1.0 * fy / i_axis * mb.time_step();
    std::printf("origin force: omega %.15g, Newton-Euler %.15g (at the COM it would be %.15g)\n",
                omega, expected, expected * 1.3);
    EXPECT_NEAR(omega / expected, 1.0, 1e-12);
    // B's origin moves on a 1 m circle: v = omega x (1, 0, 0).
    const auto s = mb.link_state(mb.link_index("b"));
    EXPECT_LT((s.angular_velocity - Eigen::Vector3d(0, 0, omega)).norm(), 1e-15);
    EXPECT_NEAR(s.linear_velocity.y(), omega * std::cos(mb.joint_state("hinge").position), 1e-15);
  }
  {
    Multibody mb(urdf, "lever.urdf", "", no_gravity());
    mb.apply_wrench(mb.link_index("b"), {0, 0, 0}, {0, 0, tz});
    mb.step();
    EXPECT_NEAR(mb.joint_state("hinge").velocity / (tz / i_axis * mb.time_step()), 1.0, 1e-12);
  }
  {  // force through the hinge axis: no turning, however far the COM sits
    Multibody mb(urdf, "lever.urdf", "", no_gravity());
    mb.apply_wrench(mb.link_index("a"), {0, 50, 0}, {0, 0, 0});
    mb.step();
    EXPECT_NEAR(mb.joint_state("hinge").velocity, 0.0, 1e-15);
  }
}

TEST(Multibody, DriveHoldsItsSpeedAgainstAResistingForce) {
  // Traction carriage on a prismatic x joint; a sprung, damped arm hangs from it and a 200 N
  // draught force acts on the arm against the travel.
  const std::string urdf =
      robot(link("world") + link("carriage", inertial(80, {0, 0, 0.1}, {0, 0, 0}, {5, 5, 5})) +
            link("arm", inertial(10, {-0.4, 0, -0.2}, {0, 0, 0}, {0.1, 0.3, 0.3})) +
            joint("traction", "prismatic", "world", "carriage",
                  "<axis xyz='1 0 0'/><limit lower='-1' upper='100' effort='0' velocity='0'/>") +
            joint("arm_pivot", "revolute", "carriage", "arm",
                  "<origin xyz='0 0 0.5'/><axis xyz='0 1 0'/>"
                  "<limit lower='-1' upper='1' effort='0' velocity='0'/>"));
  MultibodySettings s;
  s.springs.push_back({"arm_pivot", 500, 0, 50, 0, JointUnits::kUnspecified});
  s.stops = {1e5, 100};
  s.drive = vp::mbd::DriveProfile{"traction", 1.11, 0.2};
  Multibody mb(urdf, "cart.urdf", "", s);
  const int arm = mb.link_index("arm");
  double worst_after_ramp = 0.0, worst_ramp = 0.0;
  while (mb.time() < 3.0) {
    mb.apply_wrench(arm, {-200, 0, 0}, {0, 0, 0});
    mb.step();
    const double v = mb.joint_state("traction").velocity, t = mb.time();
    if (t > 0.2 + 1e-9)
      worst_after_ramp = std::max(worst_after_ramp, std::abs(v / 1.11 - 1));
    else
      worst_ramp = std::max(worst_ramp, std::abs(v - 1.11 * t / 0.2));
  }
  const auto js = mb.joint_state("traction");
  const double t = mb.time(), x_theory = 0.5 * 1.11 * 0.2 + 1.11 * (t - 0.2);
  std::printf(
      "drive: worst |v/1.11 - 1| after the ramp %.2e, worst ramp error %.2e m/s, "
      "x %.6f m (theory %.6f), drive force %.6f N\n",
      worst_after_ramp, worst_ramp, js.position, x_theory, js.effort);
  EXPECT_LT(worst_after_ramp, 5e-3);
  EXPECT_LT(worst_after_ramp, 1e-12);
  EXPECT_LT(worst_ramp, 1e-12);
  EXPECT_NEAR(js.position, x_theory, 1e-3);
  // Steady state, arm at rest on its spring: the drive pulls exactly the draught force.
  EXPECT_NEAR(js.effort, 200.0, 0.01);
  EXPECT_NEAR(mb.link_state(arm).linear_velocity.x(), 1.11, 1e-6);
}

TEST(Multibody, PrismaticLinkFallsOntoItsLowerStopAndRestsThere) {
  const double m = 1.0, k = 1e6, lower = -0.1, upper = 0.1;
  const std::string urdf =
      robot(link("post") + link("slider", inertial(m, {0, 0, 0}, {0, 0, 0}, {1e-3, 1e-3, 1e-3})) +
            joint("lift", "prismatic", "post", "slider",
                  "<axis xyz='0 0 1'/><limit lower='-0.1' upper='0.1' effort='0' velocity='0'/>"));
  MultibodySettings s;
  s.stops = {k, 1000};
  Multibody mb(urdf, "post.urdf", "", s);
  double lowest = 0.0;
  while (mb.time() < 1.0) {
    mb.step();
    lowest = std::min(lowest, mb.joint_state("lift").position);
  }
  const auto js = mb.joint_state("lift");
  const double range = upper - lower;
  std::printf(
      "prismatic stop: deepest %.3e m below the limit (%.3f %% of the range), rest %.3e m "
      "(m g / k %.3e), effort %.6f N\n",
      lower - lowest, 100 * (lower - lowest) / range, lower - js.position, m * kG / k, js.effort);
  EXPECT_GT(lowest, lower - 0.01 * range);
  EXPECT_NEAR(js.position, lower - m * kG / k, 1e-9);
  EXPECT_NEAR(js.effort, m * kG, 1e-6);
}

TEST(Multibody, RevoluteArmFallsOntoItsUpperStop) {
  // Horizontal arm, axis +y: gravity turns it to q > 0 until the 0.5 rad limit catches it.
  const double m = 2.0, d = 0.5, k = 1e5, upper = 0.5, lower = -1.0;
  const std::string urdf =
      robot(link("frame") + link("arm", inertial(m, {d, 0, 0}, {0, 0, 0}, {0.01, 0.01, 0.01})) +
            joint("arm_pivot", "revolute", "frame", "arm",
                  "<axis xyz='0 1 0'/><limit lower='-1' upper='0.5' effort='0' velocity='0'/>"));
  MultibodySettings s;
  s.stops = {k, 200};
  Multibody mb(urdf, "arm.urdf", "", s);
  double highest = 0.0;
  while (mb.time() < 2.0) {
    mb.step();
    highest = std::max(highest, mb.joint_state("arm_pivot").position);
  }
  const auto js = mb.joint_state("arm_pivot");
  double q = upper;  // rest: -k (q - upper) + m g d cos q = 0
  for (int it = 0; it < 20; ++it)
    q -= (-k * (q - upper) + m * kG * d * std::cos(q)) / (-k - m * kG * d * std::sin(q));
  const double range = upper - lower;
  std::printf(
      "revolute stop: deepest %.3e rad past the limit (%.3f %% of the range), rest %.9f "
      "(theory %.9f)\n",
      highest - upper, 100 * (highest - upper) / range, js.position, q);
  EXPECT_LT(highest, upper + 0.01 * range);
  EXPECT_NEAR(js.position, q, 1e-9);
  EXPECT_NEAR(js.effort, -m * kG * d * std::cos(q), 1e-4);
}

TEST(Multibody, StopsOffLetTheJointPassItsLimit) {
  const std::string urdf =
      robot(link("post") + link("slider", inertial(1, {0, 0, 0}, {0, 0, 0}, {1, 1, 1})) +
            joint("lift", "prismatic", "post", "slider",
                  "<axis xyz='0 0 1'/><limit lower='-0.1' upper='0.1' effort='0' velocity='0'/>"));
  Multibody mb(urdf, "post.urdf", "", MultibodySettings{});  // stops.stiffness = 0
  while (mb.time() < 0.5) mb.step();
  EXPECT_LT(mb.joint_state("lift").position, -0.1);
  EXPECT_EQ(mb.joint_state("lift").effort, 0.0);
}

TEST(Multibody, LoadsFromFileAndChecksMeshes) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("vp_test_multibody_" +
                    std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::filesystem::create_directories(dir / "urdf/meshes");
  std::ofstream(dir / "urdf/meshes/arm.stl") << "solid arm\nendsolid arm\n";
  const std::string good = robot(
      link("frame") +
      link("arm", inertial(1, {0.1, 0, 0}, {0, 0, 0}, {0.01, 0.01, 0.01}) +
                      "<visual><geometry><mesh filename='package://virtual_planter/urdf/meshes/"
                      "arm.stl'/></geometry></visual><collision><geometry><mesh "
                      "filename='urdf/meshes/arm.stl'/></geometry></collision>") +
      joint("pivot", "continuous", "frame", "arm", "<axis xyz='0 1 0'/>"));
  const std::string path = (dir / "arm.urdf").string();
  std::ofstream(path) << good;
  Multibody mb = Multibody::from_file(path, dir.string(), MultibodySettings{});
  EXPECT_EQ(mb.link_names().size(), 2u);
  std::string bad = good;
  bad.replace(bad.find("arm.stl"), 7, "gone.stl");
  const std::string e = error_of(bad, {}, dir.string());
  EXPECT_NE(e.find("gone.stl"), std::string::npos) << e;
  EXPECT_NE(e.find("'arm'"), std::string::npos) << e;
  try {
    Multibody::from_file((dir / "missing.urdf").string(), dir.string(), {});
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const MbdError& ex) {
    EXPECT_NE(std::string(ex.what()).find("missing.urdf"), std::string::npos) << ex.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(Multibody, BadInputNamesTheItem) {
  const auto contains = [](const std::string& e, const std::string& part) {
    EXPECT_NE(e.find(part), std::string::npos) << "'" << part << "' not in: " << e;
  };
  const std::string arm_inertial = inertial(1, {0.1, 0, 0}, {0, 0, 0}, {0.01, 0.01, 0.01});
  const auto arm = [&](const std::string& inertial_xml, const std::string& type = "continuous") {
    return robot(link("frame") + link("arm", inertial_xml) +
                 joint("pivot", type, "frame", "arm", "<axis xyz='0 1 0'/>"));
  };
  contains(error_of("<robot name='x'><link name='a'>"), "malformed URDF");
  contains(error_of("<robot name='x'><link name='a'>"), "test.urdf");
  // urdfdom's own reasons are in the message, not only in its log.
  contains(error_of("<robot name='x'><link name='a'>"),
           "malformed URDF: Error reading Element value");
  contains(error_of("<robot><link name='a'/></robot>"),
           "malformed URDF: No name given for the robot.");
  contains(error_of(robot(link("a") + joint("j", "continuous", "a", "b", ""))),
           "Failed to build tree: child link [b] of joint [j] not found");
  {
    const std::string e = error_of(arm(arm_inertial, "floating"));
    contains(e, "'pivot'");
    contains(e, "floating");
    contains(e, "supported types: fixed, revolute, continuous, prismatic");
  }
  contains(error_of(arm(arm_inertial, "planar")), "planar");
  {
    const std::string e = error_of(arm(inertial(0, {0, 0, 0}, {0, 0, 0}, {0.01, 0.01, 0.01})));
    contains(e, "link 'arm'");
    contains(e, "mass 0");
  }
  contains(error_of(arm(inertial(-2, {0, 0, 0}, {0, 0, 0}, {0.01, 0.01, 0.01}))), "mass -2");
  {
    const std::string e = error_of(arm(inertial(1, {0, 0, 0}, {0, 0, 0}, {0.01, 0.01, -0.01})));
    contains(e, "link 'arm'");
    contains(e, "not positive definite");
  }
  contains(error_of(arm(inertial(1, {0, 0, 0}, {0, 0, 0}, {0.01, 0.01, 0.01}, {0.02, 0, 0}))),
           "not positive definite");
  contains(error_of(arm(inertial(1, {0, 0, 0}, {0, 0, 0}, {0.01, 0.01, 0.05}))),
           "triangle inequality");
  contains(error_of(arm("")), "has no <inertial>");
  {
    MultibodySettings s;
    s.springs.push_back({"pivto", 1, 0, 0, 0, JointUnits::kUnspecified});
    const std::string e = error_of(arm(arm_inertial), s);
    contains(e, "'pivto'");
    contains(e, "movable joints: pivot");
  }
  {
    MultibodySettings s;
    s.springs.push_back({"pivot", 1, 0, 0, 0, JointUnits::kLinear});
    contains(error_of(arm(arm_inertial), s), "given in linear units");
  }
  {
    MultibodySettings s;
    s.drive = vp::mbd::DriveProfile{"pivot", 1.11, 0.2};
    const std::string e = error_of(arm(arm_inertial), s);
    contains(e, "drive joint 'pivot'");
    contains(e, "must be prismatic");
  }
  {
    MultibodySettings s;
    s.drive = vp::mbd::DriveProfile{"traktion", 1.11, 0.2};
    contains(error_of(arm(arm_inertial), s), "'traktion'");
  }
  {
    MultibodySettings s;
    s.time_step = 0.05;
    contains(error_of(arm(arm_inertial), s), "allowed (0, 0.01]");
  }
  {
    MultibodySettings s;
    s.springs.push_back({"pivot", -5, 0, 0, 0, JointUnits::kUnspecified});
    contains(error_of(arm(arm_inertial), s), "stiffness -5");
  }
  Multibody mb(arm(arm_inertial), "ok.urdf", "", MultibodySettings{});
  try {
    mb.link_index("legs");
    ADD_FAILURE() << "unknown link accepted";
  } catch (const MbdError& e) {
    contains(e.what(), "'legs'");
    contains(e.what(), "links: frame, arm");
  }
  EXPECT_THROW(mb.set_joint_position("nope", 0.1), MbdError);
  EXPECT_THROW(mb.apply_wrench(5, {0, 0, 0}, {0, 0, 0}), MbdError);
}

namespace {

// An arbitrary chain: rotated joint origins, oblique axes, rotated and offset inertials.
struct ChainJoint {
  std::string name, type;
  Eigen::Vector3d xyz, rpy, axis;
};
const std::vector<ChainJoint> kChain = {
    {"j1", "revolute", {0.1, 0.2, 0.3}, {0.3, -0.5, 0.9}, {1, 2, 3}},
    {"j2", "prismatic", {0.5, -0.2, 0.1}, {-0.7, 0.2, 0.4}, {0, 1, 1}},
    {"j3", "continuous", {0, 0.4, -0.3}, {1.2, 0.1, -0.3}, {1, 0, 0}},
    {"j4", "fixed", {0.2, 0.1, 0}, {0, 0.5, 0}, {1, 0, 0}},
};
const std::vector<double> kChainMass = {1.2, 0.8, 0.5, 0.3};
const std::vector<Eigen::Vector3d> kChainCom = {
    {0.1, -0.05, 0.2}, {0.0, 0.3, -0.1}, {0.15, 0.0, 0.05}, {-0.1, 0.02, 0.0}};
const std::vector<Eigen::Vector3d> kChainRpy = {
    {0.2, 0.4, -0.6}, {-1.0, 0.3, 0.2}, {0.0, 0.0, 0.8}, {0.5, -0.5, 0.5}};
const std::vector<Eigen::Vector3d> kChainDiag = {
    {0.02, 0.03, 0.04}, {0.01, 0.012, 0.015}, {0.004, 0.005, 0.006}, {0.002, 0.002, 0.003}};

std::string chain_urdf() {
  std::string body = link("l0");
  for (std::size_t i = 0; i < kChain.size(); ++i) {
    const ChainJoint& j = kChain[i];
    const std::string child = "l" + std::to_string(i + 1);
    body += link(child, inertial(kChainMass[i], kChainCom[i], kChainRpy[i], kChainDiag[i],
                                 {0.0005, -0.0004, 0.0003}));
    body += joint(j.name, j.type, "l" + std::to_string(i), child,
                  "<origin xyz='" + vec(j.xyz) + "' rpy='" + vec(j.rpy) + "'/><axis xyz='" +
                      vec(j.axis) + "'/><limit lower='-5' upper='5' effort='0' velocity='0'/>");
  }
  return robot(body);
}

Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// URDF forward kinematics, written independently of the library: world pose of every link.
std::vector<Eigen::Isometry3d> chain_fk(const std::vector<double>& q) {
  std::vector<Eigen::Isometry3d> out{Eigen::Isometry3d::Identity()};
  int k = 0;
  for (const ChainJoint& j : kChain) {
    Eigen::Isometry3d t =
        out.back() * Eigen::Translation3d(j.xyz) * Eigen::Quaterniond(rpy_matrix(j.rpy));
    const Eigen::Vector3d axis = j.axis.normalized();
    if (j.type == "prismatic") t = t * Eigen::Translation3d(q[k++] * axis);
    if (j.type == "revolute" || j.type == "continuous") t = t * Eigen::AngleAxisd(q[k++], axis);
    out.push_back(t);
  }
  return out;
}

}  // namespace

TEST(Multibody, ChainStatesMatchUrdfForwardKinematics) {
  Multibody mb(chain_urdf(), "chain.urdf", "", no_gravity());
  ASSERT_EQ(mb.joint_names(), (std::vector<std::string>{"j1", "j2", "j3"}));
  const std::vector<double> q = {0.7, -0.15, 2.1}, qd = {1.3, 0.4, -2.2};
  for (int k = 0; k < 3; ++k) {
    mb.set_joint_position(mb.joint_names()[k], q[k]);
    mb.set_joint_velocity(mb.joint_names()[k], qd[k]);
  }
  const auto fk = chain_fk(q);
  const double eps = 1e-6;
  std::vector<double> qp = q, qm = q;
  for (int k = 0; k < 3; ++k) qp[k] += eps * qd[k], qm[k] -= eps * qd[k];
  const auto fkp = chain_fk(qp), fkm = chain_fk(qm);
  double worst_pose = 0.0, worst_twist = 0.0;
  for (int i = 0; i < 5; ++i) {
    const auto s = mb.link_state(i);
    worst_pose = std::max({worst_pose, (s.position - fk[i].translation()).norm(),
                           s.orientation.angularDistance(Eigen::Quaterniond(fk[i].linear()))});
    // Central differences: v = dp/dt, [w]x = dR/dt R^T.
    const Eigen::Vector3d v = (fkp[i].translation() - fkm[i].translation()) / (2 * eps);
    const Eigen::Matrix3d w =
        (fkp[i].linear() - fkm[i].linear()) / (2 * eps) * fk[i].linear().transpose();
    const Eigen::Vector3d omega(w(2, 1), w(0, 2), w(1, 0));
    worst_twist = std::max(
        {worst_twist, (s.linear_velocity - v).norm(), (s.angular_velocity - omega).norm()});
  }
  std::printf("chain kinematics: worst pose error %.2e, worst twist error %.2e\n", worst_pose,
              worst_twist);
  EXPECT_LT(worst_pose, 1e-12);
  EXPECT_LT(worst_twist, 1e-7);
}

TEST(Multibody, ChainUnderGravityConservesEnergyToFirstOrder) {
  // No damping anywhere: the total energy (translation and rotation of every link, m g z) is
  // kept up to the O(h) error of semi-implicit Euler, which halves with the step.
  const auto worst_drift = [](double h) {
    MultibodySettings settings;
    settings.time_step = h;
    Multibody mb(chain_urdf(), "chain.urdf", "", settings);
    mb.set_joint_position("j1", 1.0);
    mb.set_joint_position("j3", -0.5);
    const auto energy = [&]() {
      double e = 0.0;
      for (int i = 1; i < 5; ++i) {
        const auto s = mb.link_state(i);
        const Eigen::Matrix3d r = s.orientation.toRotationMatrix();
        const Eigen::Vector3d c = r * kChainCom[i - 1];
        const Eigen::Vector3d v = s.linear_velocity + s.angular_velocity.cross(c);
        const Eigen::Matrix3d inertia =
            r * link_tensor(kChainRpy[i - 1], kChainDiag[i - 1], {0.0005, -0.0004, 0.0003}) *
            r.transpose();
        e += 0.5 * kChainMass[i - 1] * v.squaredNorm() +
             0.5 * s.angular_velocity.dot(inertia * s.angular_velocity) +
             kChainMass[i - 1] * kG * (s.position + c).z();
      }
      return e;
    };
    const double e0 = energy();
    double worst = 0.0;
    while (mb.time() < 3.0) {
      mb.step();
      worst = std::max(worst, std::abs(energy() - e0));
    }
    return worst;
  };
  double scale = 0.0;  // m g (1 m), summed over the links
  for (double m : kChainMass) scale += m * kG;
  const double coarse = worst_drift(3e-4), fine = worst_drift(1.5e-4);
  std::printf(
      "chain energy: worst drift %.3e (h 3e-4 s), %.3e (h 1.5e-4 s) of %.3f J; ratio %.3f\n",
      coarse / scale, fine / scale, scale, coarse / fine);
  EXPECT_LT(coarse / scale, 2e-3);
  EXPECT_NEAR(coarse / fine, 2.0, 0.1);
}

namespace {

// A parallelogram four-bar in the x-z plane: two equal cranks hang from pivots 0.6 m apart,
// the coupler rides on crank_a's tip and its far end (the massless frame coupler_pin) is
// pinned to crank_b's tip by a loop joint about y.
const double kCrank = 0.5, kSpan = 0.6, kCrankMass = 1.0, kCouplerMass = 2.0, kCrankIyy = 1e-3;

std::string four_bar_urdf() {
  const std::string crank = inertial(kCrankMass, {0, 0, -kCrank}, {0, 0, 0}, {1e-3, 1e-3, 1e-3});
  return robot(
      link("world") + link("crank_a", crank) + link("crank_b", crank) +
      link("coupler", inertial(kCouplerMass, {kSpan / 2, 0, 0}, {0, 0, 0}, {1e-3, 0.06, 0.06})) +
      link("coupler_pin") +
      joint("pa", "continuous", "world", "crank_a", "<origin xyz='0 0 2'/><axis xyz='0 1 0'/>") +
      joint("pb", "continuous", "world", "crank_b",
            "<origin xyz='" + std::to_string(kSpan) + " 0 2'/><axis xyz='0 1 0'/>") +
      joint("pc", "continuous", "crank_a", "coupler",
            "<origin xyz='0 0 -" + std::to_string(kCrank) + "'/><axis xyz='0 1 0'/>") +
      joint("pin_mount", "fixed", "coupler", "coupler_pin",
            "<origin xyz='" + std::to_string(kSpan) + " 0 0'/>"));
}

MultibodySettings four_bar_settings() {
  MultibodySettings s;
  s.loops.push_back({"loop", "crank_b", "coupler_pin", Eigen::Vector3d::UnitY()});
  return s;
}

}  // namespace

TEST(Multibody, LoopJointClosesAParallelogramFourBar) {
  // The coupler translates on a circle of radius L without turning, so the linkage is one
  // pendulum: T = 2 pi sqrt(I_eff / (M g L)) (1 + theta0^2 / 16),
  //   I_eff = 2 (I_yy + m_crank L^2) + m_coupler L^2,  M = 2 m_crank + m_coupler.
  Multibody mb(four_bar_urdf(), "four_bar.urdf", "", four_bar_settings());
  const double theta0 = 0.02;
  mb.set_joint_position("pa", theta0);
  mb.set_joint_position("pb", theta0);
  mb.set_joint_position("pc", -theta0);
  const double i_eff =
      2 * (kCrankIyy + kCrankMass * kCrank * kCrank) + kCouplerMass * kCrank * kCrank;
  const double period = 2 * M_PI *
                        std::sqrt(i_eff / ((2 * kCrankMass + kCouplerMass) * kG * kCrank)) *
                        (1 + theta0 * theta0 / 16);
  std::vector<double> crossings;
  double q_prev = theta0, worst_gap = 0.0, worst_turn = 0.0, worst_split = 0.0;
  const double h = mb.time_step();
  while (mb.time() < 10.5 * period) {
    mb.step();
    const double qa = mb.joint_state("pa").position, qb = mb.joint_state("pb").position;
    if (q_prev > 0 && qa <= 0) crossings.push_back(mb.time() - h * qa / (qa - q_prev));
    q_prev = qa;
    const auto loop = mb.loop_states().at(0);
    worst_gap = std::max(worst_gap, loop.gap);
    worst_turn = std::max(worst_turn, std::abs(qa + mb.joint_state("pc").position));
    worst_split = std::max(worst_split, std::abs(qa - qb));
  }
  ASSERT_GE(crossings.size(), 10u);
  const double measured = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double rel = std::abs(measured / period - 1);
  std::printf(
      "four-bar: T theory %.6f s, measured %.6f s (%.1e); worst pin gap %.2e m, coupler turn "
      "%.2e rad, crank split %.2e rad\n",
      period, measured, rel, worst_gap, worst_turn, worst_split);
  EXPECT_LT(rel, 1e-3);
  EXPECT_LT(worst_gap, 1e-6);  // m
  EXPECT_LT(worst_turn, 1e-5);
  EXPECT_LT(worst_split, 1e-5);
  EXPECT_EQ(mb.loop_states().at(0).joint, "loop");
  EXPECT_LT(mb.loop_states().at(0).misalignment, 1e-9);
}

TEST(Multibody, LoopJointCarriesTheStaticLoad) {
  // A spring on pa holds the four-bar at rest: P - k q = M g L sin q (the tips sit at
  // z = 2 - L cos q). crank_b, free on its pivot, is held by the pin alone: the pin's force on
  // it (-force, at its tip r = (-L sin q, 0, -L cos q) from pb) balances its weight's moment,
  // (r x -F)_y = m g L sin q.
  MultibodySettings s = four_bar_settings();
  const double k = 40.0, preload = 10.0;
  const double m_total = 2 * kCrankMass + kCouplerMass;
  s.springs.push_back({"pa", k, preload, 4.0, 0.0, JointUnits::kAngular});
  Multibody mb(four_bar_urdf(), "four_bar.urdf", "", s);
  while (mb.time() < 8.0) mb.step();
  double q = 0.0;  // Newton on f(q) = P - k q - M g L sin q
  for (int it = 0; it < 50; ++it)
    q -= (preload - k * q - m_total * kG * kCrank * std::sin(q)) /
         (-k - m_total * kG * kCrank * std::cos(q));
  const auto loop = mb.loop_states().at(0);
  const Eigen::Vector3d r(-kCrank * std::sin(q), 0, -kCrank * std::cos(q));
  const double moment = r.cross(-loop.force).y();
  std::printf(
      "four-bar statics: theory %.6f rad, settled %.6f rad; pin moment on crank_b %.6f N*m "
      "(weight's %.6f)\n",
      q, mb.joint_state("pa").position, moment, kCrankMass * kG * kCrank * std::sin(q));
  EXPECT_NEAR(mb.joint_state("pa").position, q, 1e-5);
  EXPECT_NEAR(mb.joint_state("pb").position, q, 1e-5);
  EXPECT_LT(loop.gap, 1e-8);
  EXPECT_NEAR(moment, kCrankMass * kG * kCrank * std::sin(q), 1e-4);
}

TEST(Multibody, LoopJointBadInputNamesTheLoop) {
  MultibodySettings s;
  s.loops.push_back({"bad", "crank_b", "no_such_link", Eigen::Vector3d::UnitY()});
  EXPECT_NE(error_of(four_bar_urdf(), s).find("loop joint 'bad': no link 'no_such_link'"),
            std::string::npos);
  s.loops[0] = {"same", "coupler", "coupler_pin", Eigen::Vector3d::UnitY()};
  EXPECT_NE(error_of(four_bar_urdf(), s).find("move as one body"), std::string::npos);
}
