// Settings of the planter multibody (multibody.hpp): time step, gravity, joint springs, end
// stops and the forward drive, read from the scenario YAML (config_node.hpp).
//
// Joint generalized force per movable joint (q its position, qdot its velocity):
//   spring      tau = P - k (q - q0) - c qdot                       (always)
//   end stop    tau = -k_s (q - lower) - c_s qdot   while q < lower, only while it pushes up
//               tau = -k_s (q - upper) - c_s qdot   while q > upper, only while it pushes down
// Units follow the joint: revolute/continuous k N*m/rad, P N*m, c N*m*s/rad, q0 rad; prismatic
// k N/m, P N, c N*s/m, q0 m. The stop stiffness/damping pair is one for all limited joints,
// read in the units of the joint it acts on (lower/upper: the URDF <limit>).
// Drive: the driven prismatic joint's velocity is prescribed, v(t) = speed * min(1, t / t_ramp)
// (t_ramp = 0: full speed from the start).
//
// YAML, sections of the scenario file (the caller runs check_all_used on the whole file):
//   simulation: {time_step: 3e-4 s, gravity: [0, 0, -9.81]}
//   joints:                                   # optional
//     - joint: coverer_pivot
//       spring: {stiffness: 40 N*m/rad, preload: 12 N*m, damping: 2 N*m*s/rad, rest: 0 rad}
//   stops: {stiffness: 1e5, damping: 100}
//   drive: {joint: traction, speed: 1.11 m/s, ramp_time: 0.2 s}   # optional
//   loops:                                    # optional: revolute pairs closing the URDF tree
//     - {joint: press_wheel_arm_coverer, link: press_wheel_arm, frame: coverer_link_pin,
//        axis: [0, 1, 0]}
// In a spring only `stiffness` is required; preload, damping and rest default to 0. A spring
// whose values carry units must use one family throughout (angular or linear); bare numbers
// fit either and are taken in the SI unit of the joint they end up on.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "virtual_planter/config/config_node.hpp"

namespace vp::mbd {

// Which joint family a value's units were written for (bare numbers: unspecified).
enum class JointUnits { kUnspecified, kAngular, kLinear };

// One key whose dimension depends on the joint: angular (revolute) or linear (prismatic).
struct JointQuantity {
  const char* key;
  config::Dimension angular;
  config::Dimension linear;
  config::Range range;
};

// Reads `q.key` of `n` in whichever family its unit belongs to (a bare number fits both and is
// SI); range checking happens after the family is known, so a range error names the right unit.
// `units` is set to the family found; a family other than one already in `units` is a
// ConfigError ("mixes angular and linear units").
double read_joint_quantity(const config::ConfigNode& n, const JointQuantity& q, JointUnits& units);

struct JointSpring {
  std::string joint;
  double stiffness = 0.0;  // k >= 0, N*m/rad (prismatic N/m)
  double preload = 0.0;    // P, N*m (prismatic N); the force at q = rest
  double damping = 0.0;    // c >= 0, N*m*s/rad (prismatic N*s/m)
  double rest = 0.0;       // q0, rad (prismatic m)
  JointUnits units = JointUnits::kUnspecified;
};

// Penalty end stops at every URDF <limit lower upper> of a revolute or prismatic joint.
// stiffness = 0 turns the stops off.
struct StopSettings {
  double stiffness = 0.0;  // k_s >= 0, N*m/rad (prismatic N/m)
  double damping = 0.0;    // c_s >= 0, N*m*s/rad (prismatic N*s/m)
};

// A revolute pair that URDF (a tree) cannot hold: the origin of link `frame` (usually a
// massless frame on a fixed joint) stays pinned to link `link` where it is in the URDF's zero
// configuration, and the two turn relative to each other only about `axis` (in `frame`'s
// coordinates, normalised). Five constraints: three on the pin's position, two on the relative
// rotation about the directions normal to the axis (multibody.hpp, step 3).
struct LoopJoint {
  std::string joint;
  std::string link;
  std::string frame;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();
};

// A prescribed-velocity prismatic joint (the traction carriage along +x).
struct DriveProfile {
  std::string joint;
  double speed = 0.0;      // m/s, in [0, 10]
  double ramp_time = 0.0;  // s, in [0, 60]; linear ramp from rest to `speed`

  // Prescribed joint velocity at time t (m/s): speed * min(1, t / ramp_time).
  double velocity(double t) const;
};

struct MultibodySettings {
  double time_step = 3e-4;                   // s, in (0, 0.01]; the study's MBD step
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  // m/s^2, world frame
  std::vector<JointSpring> springs;
  StopSettings stops;
  std::optional<DriveProfile> drive;
  std::vector<LoopJoint> loops;
};

// Reads the sections `simulation`, `joints` (optional), `stops`, `drive` and `loops` (optional)
// of `root`, checking presence, units and ranges (time_step (0, 0.01] s, gravity components
// [-100, 100] m/s^2, stiffness and damping >= 0, speed [0, 10] m/s, ramp_time [0, 60] s, a
// joint listed once, a loop's link and frame named and distinct, its axis components in
// [-1, 1] and not all zero). Throws config::ConfigError naming the file and key path. Does not call
// check_all_used (the file has other sections).
MultibodySettings load_multibody_settings(const config::ConfigNode& root);

}  // namespace vp::mbd
