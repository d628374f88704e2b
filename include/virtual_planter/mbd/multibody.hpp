// The planter as a multibody: a URDF tree on a fixed root, integrated with Bullet's
// Featherstone articulated-body algorithm in double precision (btMultiBody, no collision
// world). Link states come out, external wrenches (the DEM contact forces) go in.
//
// Model (URDF 1.0 via urdfdom). The root link (a link named "world" or the URDF root) is fixed
// to the world and its frame is the world frame. Joints: fixed, revolute, continuous,
// prismatic; floating and planar are refused. Every link whose parent joint moves needs an
// <inertial> with mass > 0 and a positive definite inertia obeying the triangle inequality
// (I1 + I2 >= I3 for the principal moments); the inertial origin (xyz, rpy) is honoured: Bullet
// works in each link's principal frame at its centre of mass, found by diagonalising the
// URDF tensor. Links on fixed joints may be massless frames. <dynamics damping> adds viscous
// joint damping (N*m*s/rad or N*s/m); friction, <limit effort velocity> and mimic are not
// modelled (mimic: an error).
// Mesh files named by visual/collision geometry must exist: "package://virtual_planter/" and
// relative names resolve against mesh_root, "file://" names are absolute (empty mesh_root:
// no check).
//
// One step of h = settings.time_step (semi-implicit Euler, as btMultiBodyDynamicsWorld):
//   1. Featherstone ABA (Featherstone, Rigid Body Dynamics Algorithms, 2008, ch. 7; Mirtich
//      1996) with gravity m g at each centre of mass, the applied wrenches and the velocity
//      terms gives the unconstrained velocity v* = v + h M^-1 (f_ext - C(q, v)).
//   2. Joint forces of springs, stops and <dynamics> damping are linear in (q, qdot) per
//      joint: f_j = b_j - k_j q_j - c_j qdot_j. They are taken backward-Euler, at the end of
//      the step (q_j + h v'_j, v'_j), so stiff stops stay stable at any h. With A = M^-1 on
//      those joints (columns from Bullet's calcAccelerationDeltasMultiDof) the impulses
//      lambda = h f solve (I + h G A) lambda = h (b - k q) - h G v*, G = diag(c + h k).
//      v' = v* + A lambda. A stop that would pull (the clamp in multibody_settings.hpp) is
//      released and the system solved again.
//   3. The drive joint d is one more row of the same system, the equality v'_d = v(t + h):
//      its impulse is exactly the force that keeps the prescribed speed (no force limit).
//   3b. Loop joints (settings.loops) add five rows each, J v' = -beta C / h: J the relative
//      velocity of the pin (3 rows) and the relative angular velocity about two normals to
//      the hinge axis (2 rows), from the joints' spatial axes; C the pin's gap and the axes'
//      misalignment; beta = 0.5 (Baumgarte stabilisation, Baumgarte 1972; the error halves each
//      step). Their impulses mu enter as generalized impulses J^T mu, solved with the joint
//      rows in one system; a planar loop's out-of-plane rows are redundant and the
//      rank-revealing (complete orthogonal decomposition) solve takes the least-norm impulses.
//   4. Positions: q' = q + h v' (Bullet stepPositionsMultiDof).
// Reported effort (joint_states) = lambda / h: the spring + stop + damping force of the last
// step, or the drive force on the driven joint (N*m or N).
//
// Indices: link 0 is the root, then the other links in depth-first order (siblings by joint
// name, as urdfdom stores them). Velocities, forces and torques are in the world frame; link poses
// are of the URDF link frame (not the centre of mass).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

#include "virtual_planter/mbd/mbd_error.hpp"
#include "virtual_planter/mbd/multibody_settings.hpp"

namespace vp::mbd {

// The Bullet library's version, e.g. "3.24" (btGetVersion).
std::string bullet_version();

// Pose and twist of a link's URDF frame origin, world frame.
struct LinkState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // link -> world
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();        // m/s, of the origin
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       // rad/s
};

struct JointState {
  std::string name;
  double position = 0.0;  // rad or m
  double velocity = 0.0;  // rad/s or m/s
  double effort = 0.0;    // N*m or N: spring + stop + damping (or drive) force of the last step
};

// A loop joint (multibody_settings.hpp) after the last step.
struct LoopState {
  std::string joint;
  double gap = 0.0;           // m, distance between the pin on `frame` and the pin on `link`
  double misalignment = 0.0;  // rad, angle between the two links' hinge axes
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N, world, on `frame` (on `link`: -force)
};

class Multibody {
 public:
  // urdf_xml: the URDF text; origin: its file name for messages. Throws MbdError for a
  // malformed URDF, an unsupported joint, a bad inertial, a missing mesh, a spring or drive on
  // an unknown or unfit joint, or settings out of range.
  Multibody(const std::string& urdf_xml, const std::string& origin, const std::string& mesh_root,
            const MultibodySettings& settings);
  // Reads the URDF file; MbdError if unreadable or malformed.
  static Multibody from_file(const std::string& urdf_path, const std::string& mesh_root,
                             const MultibodySettings& settings);

  Multibody(Multibody&&) noexcept;
  Multibody& operator=(Multibody&&) noexcept;
  Multibody(const Multibody&) = delete;
  Multibody& operator=(const Multibody&) = delete;
  ~Multibody();

  // All links, index 0 the (fixed) root.
  std::vector<std::string> link_names() const;
  int link_index(const std::string& name) const;  // MbdError for an unknown name
  // Movable joints, in link order.
  std::vector<std::string> joint_names() const;

  // Force (N) and torque (N*m) in the world frame, the torque about the link's URDF origin,
  // for the next step() only; several calls before one step add up. Wrenches on the root go
  // to the world (they are dropped).
  void apply_wrench(int link, const Eigen::Vector3d& force, const Eigen::Vector3d& torque);

  // One step of settings.time_step (see above).
  void step();
  double time() const;       // s, time of the current state
  double time_step() const;  // s

  LinkState link_state(int link) const;
  std::vector<JointState> joint_states() const;
  JointState joint_state(const std::string& joint) const;  // MbdError for an unknown name
  // Loop joints in settings order.
  std::vector<LoopState> loop_states() const;

  // Initial configuration (rad or m; velocity rad/s or m/s); MbdError for an unknown joint.
  void set_joint_position(const std::string& joint, double q);
  // Whether a movable joint is prismatic (else revolute or continuous); MbdError when unknown.
  bool is_prismatic(const std::string& joint) const;
  void set_joint_velocity(const std::string& joint, double qdot);

  // The whole dynamic state (a coupled run's checkpoint, coupling/run_checkpoint.hpp): the
  // time, every movable joint's position and velocity (link order), every link's last joint
  // effort and every loop joint's last impulses. set_state(state()) on a multibody of the same
  // description continues bitwise as the original; MbdError for other sizes or non-finite
  // values (the multibody unchanged).
  struct State {
    double time = 0.0;                 // s
    std::vector<double> q, qd;         // rad or m, rad/s or m/s
    std::vector<double> effort;        // N*m or N, per link (root included)
    std::vector<double> loop_impulse;  // 5 per loop joint (multibody.cpp: LoopTerm)
  };
  State state() const;
  void set_state(const State& s);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vp::mbd
