#include "virtual_planter/mbd/multibody_settings.hpp"

#include <algorithm>
#include <limits>

namespace vp::mbd {

using config::ConfigError;
using config::ConfigNode;
using config::Dimension;
using config::Range;

double read_joint_quantity(const ConfigNode& n, const JointQuantity& k, JointUnits& units) {
  JointUnits found = JointUnits::kUnspecified;
  bool angular_ok = true, linear_ok = true;
  try {
    n.get_quantity(k.key, k.angular, Range::any());
  } catch (const ConfigError&) {
    angular_ok = false;
  }
  try {
    n.get_quantity(k.key, k.linear, Range::any());
  } catch (const ConfigError&) {
    linear_ok = false;
  }
  if (!angular_ok && !linear_ok) {
    // Neither family: let the angular read report the unit problem (it lists its units),
    // then add the linear ones.
    try {
      n.get_quantity(k.key, k.angular, k.range);
    } catch (const ConfigError& e) {
      std::string units;
      for (const auto& u : config::accepted_units(k.linear))
        units += (units.empty() ? "" : ", ") + u;
      throw ConfigError(std::string(e.what()) + " (or for a prismatic joint: " + units + ")");
    }
  }
  if (angular_ok && !linear_ok) found = JointUnits::kAngular;
  if (linear_ok && !angular_ok) found = JointUnits::kLinear;
  if (found != JointUnits::kUnspecified) {
    if (units != JointUnits::kUnspecified && units != found)
      throw n.error(k.key, "mixes angular and linear units within one joint; use one family");
    units = found;
  }
  const Dimension dim = found == JointUnits::kLinear ? k.linear : k.angular;
  return n.get_quantity(k.key, dim, k.range);
}

namespace {

JointSpring read_spring(const ConfigNode& entry) {
  JointSpring s;
  s.joint = entry.get_string("joint");
  if (s.joint.empty()) throw entry.error("joint", "must name a joint of the URDF");
  const ConfigNode n = entry.child("spring");
  const double inf = std::numeric_limits<double>::infinity();
  const Range finite = Range::open(-inf, inf);
  s.stiffness = read_joint_quantity(
      n,
      {"stiffness", Dimension::kTorsionalStiffness, Dimension::kStiffness, Range::closed(0, 1e12)},
      s.units);
  if (n.has("preload"))
    s.preload =
        read_joint_quantity(n, {"preload", Dimension::kTorque, Dimension::kForce, finite}, s.units);
  if (n.has("damping"))
    s.damping = read_joint_quantity(
        n, {"damping", Dimension::kTorsionalDamping, Dimension::kDamping, Range::closed(0, 1e9)},
        s.units);
  if (n.has("rest"))
    s.rest =
        read_joint_quantity(n, {"rest", Dimension::kAngle, Dimension::kLength, finite}, s.units);
  return s;
}

LoopJoint read_loop(const ConfigNode& entry) {
  LoopJoint loop;
  for (const char* key : {"joint", "link", "frame"})
    if (entry.get_string(key).empty()) throw entry.error(key, "must not be empty");
  loop.joint = entry.get_string("joint");
  loop.link = entry.get_string("link");
  loop.frame = entry.get_string("frame");
  if (loop.link == loop.frame)
    throw entry.error("frame", "is the loop's link '" + loop.link + "'; a loop joins two links");
  const auto a =
      entry.get_quantity_list("axis", Dimension::kDimensionless, Range::closed(-1.0, 1.0), 3);
  loop.axis = Eigen::Vector3d(a[0], a[1], a[2]);
  if (!(loop.axis.norm() > 1e-9)) throw entry.error("axis", "has no direction (all zero)");
  loop.axis.normalize();
  return loop;
}

}  // namespace

double DriveProfile::velocity(double t) const {
  if (ramp_time <= 0.0) return speed;
  return speed * std::min(1.0, std::max(0.0, t) / ramp_time);
}

MultibodySettings load_multibody_settings(const ConfigNode& root) {
  MultibodySettings s;
  const ConfigNode sim = root.child("simulation");
  s.time_step = sim.get_quantity("time_step", Dimension::kTime, Range::left_open(0.0, 0.01));
  const auto g =
      sim.get_quantity_list("gravity", Dimension::kAcceleration, Range::closed(-100, 100), 3);
  s.gravity = Eigen::Vector3d(g[0], g[1], g[2]);

  if (root.has("joints")) {
    for (const ConfigNode& entry : root.children("joints")) {
      JointSpring spring = read_spring(entry);
      for (const JointSpring& other : s.springs)
        if (other.joint == spring.joint)
          throw entry.error("joint", "joint '" + spring.joint + "' is listed twice");
      s.springs.push_back(spring);
    }
  }

  const ConfigNode stops = root.child("stops");
  // Bare numbers: the stops act on revolute and prismatic joints alike, each in its own unit.
  s.stops.stiffness = stops.get_number("stiffness", Range::closed(0.0, 1e12));
  s.stops.damping = stops.get_number("damping", Range::closed(0.0, 1e9));

  if (root.has("drive")) {
    const ConfigNode d = root.child("drive");
    DriveProfile drive;
    drive.joint = d.get_string("joint");
    if (drive.joint.empty()) throw d.error("joint", "must name a prismatic joint of the URDF");
    drive.speed = d.get_quantity("speed", Dimension::kVelocity, Range::closed(0.0, 10.0));
    drive.ramp_time = d.get_quantity("ramp_time", Dimension::kTime, Range::closed(0.0, 60.0));
    for (const JointSpring& spring : s.springs)
      if (spring.joint == drive.joint)
        throw d.error("joint", "joint '" + drive.joint +
                                   "' has a spring in `joints`; a driven joint cannot have one");
    s.drive = drive;
  }

  if (root.has("loops")) {
    for (const ConfigNode& entry : root.children("loops")) {
      LoopJoint loop = read_loop(entry);
      for (const LoopJoint& other : s.loops)
        if (other.joint == loop.joint)
          throw entry.error("joint", "loop joint '" + loop.joint + "' is listed twice");
      s.loops.push_back(loop);
    }
  }
  return s;
}

}  // namespace vp::mbd
