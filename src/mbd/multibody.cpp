#include "virtual_planter/mbd/multibody.hpp"

#include "urdf_parse.hpp"
#include "urdf_pose.hpp"
#include "virtual_planter/mbd/urdf_collisions.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLink.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#ifndef BT_USE_DOUBLE_PRECISION
#error "virtual_planter needs Bullet in double precision (pkg-config bullet-float64)"
#endif

namespace vp::mbd {

std::string bullet_version() {
  const int v = btGetVersion();
  return std::to_string(v / 100) + "." + std::to_string(v % 100);
}

namespace {

enum class JointKind { kFixed, kRevolute, kPrismatic };

// One URDF link and the joint that carries it, in the multibody's link order.
struct LinkInfo {
  std::string name;
  int parent = -1;  // index of the parent link (-1: the root)
  std::string joint;
  JointKind kind = JointKind::kFixed;
  bool continuous = false;
  bool limited = false;
  double lower = 0.0, upper = 0.0;                  // rad or m
  double joint_damping = 0.0;                       // URDF <dynamics damping>
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // joint axis in the link frame
  Eigen::Isometry3d parent_to_joint = Eigen::Isometry3d::Identity();  // joint origin in parent
  double mass = 0.0;                                                  // kg
  Eigen::Vector3d principal = Eigen::Vector3d::Zero();                // principal moments, kg*m^2
  Eigen::Matrix3d com_rotation = Eigen::Matrix3d::Identity();  // principal frame in link frame
  Eigen::Vector3d com = Eigen::Vector3d::Zero();               // centre of mass in link frame, m
  int dof = -1;                                                // Bullet dof index (movable only)
};

// Joint force terms of one movable joint (multibody_settings.hpp): f = a - k q - c qdot plus
// the stop, or the prescribed velocity of the drive.
struct JointTerm {
  int link = 0;
  double a = 0.0, k = 0.0, c = 0.0;  // spring constant part P + k q0, stiffness, damping
  bool driven = false;
};

// A loop joint (multibody_settings.hpp) resolved to links: the pin and the axis in the COM
// (principal) frames of `frame` and `link`, and two normals to the axis on `link`.
struct LoopTerm {
  std::string joint;
  int link = 0, frame = 0;
  Eigen::Vector3d pin_on_link, pin_on_frame;  // m, COM frames
  Eigen::Vector3d axis_on_link, axis_on_frame, normal1, normal2;
  Eigen::Matrix<double, 5, 1> impulse = Eigen::Matrix<double, 5, 1>::Zero();  // last step
};

// Fraction of a loop's position error removed per step (Baumgarte stabilisation at the velocity
// level: J v' = -beta C / h, so C decays as (1 - beta)^n to first order).
constexpr double kLoopCorrection = 0.5;

btVector3 to_bt(const Eigen::Vector3d& v) {
  return btVector3(v.x(), v.y(), v.z());
}
Eigen::Vector3d to_eigen(const btVector3& v) {
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}
Eigen::Matrix3d to_eigen(const btQuaternion& q) {
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
}

std::string quote(const std::string& s) {
  return "'" + s + "'";
}

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& item : items) s += (s.empty() ? "" : ", ") + item;
  return s.empty() ? "(none)" : s;
}

std::string num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

void check_meshes(const std::string& origin, const urdf::Link& link, const std::string& mesh_root) {
  if (mesh_root.empty()) return;
  std::vector<urdf::GeometrySharedPtr> geometries;
  for (const auto& v : link.visual_array)
    if (v) geometries.push_back(v->geometry);
  for (const auto& c : link.collision_array)
    if (c) geometries.push_back(c->geometry);
  for (const auto& g : geometries) {
    if (!g || g->type != urdf::Geometry::MESH) continue;
    const auto* mesh = dynamic_cast<const urdf::Mesh*>(g.get());
    if (!mesh) continue;
    const std::string path = resolve_mesh(origin, link.name, mesh->filename, mesh_root);
    if (!std::filesystem::is_regular_file(path))
      throw MbdError(origin + ": link " + quote(link.name) + ": mesh file " +
                     quote(mesh->filename) + " not found (looked for " + path + ")");
  }
}

// Mass, centre of mass and principal frame of a link's <inertial>.
void read_inertial(const std::string& origin, const urdf::Link& link, bool moves, LinkInfo& info) {
  const std::string where = origin + ": link " + quote(link.name) + ": ";
  if (!link.inertial) {
    if (moves)
      throw MbdError(where + "has no <inertial> but moves on joint " + quote(info.joint) +
                     "; a moving link needs mass > 0 and a positive definite inertia");
    return;  // a massless frame on a fixed joint
  }
  const urdf::Inertial& in = *link.inertial;
  if (!std::isfinite(in.mass) || in.mass < 0.0 || (moves && in.mass == 0.0))
    throw MbdError(where + "mass " + num(in.mass) + " kg is not allowed; allowed: (0, inf)" +
                   (moves ? "" : " ([0, inf) on a fixed joint)"));
  Eigen::Matrix3d tensor;
  tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!tensor.allFinite()) throw MbdError(where + "inertia has a non-finite entry");
  const Eigen::Isometry3d frame = to_isometry(in.origin);
  // Tensor in the link frame: I_L = R I_I R^T (R: inertial frame -> link frame).
  const Eigen::Matrix3d link_tensor = frame.linear() * tensor * frame.linear().transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(link_tensor);
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  const double scale = std::max(std::abs(lambda.maxCoeff()), 1e-300);
  const std::string values = "(ixx " + num(in.ixx) + ", iyy " + num(in.iyy) + ", izz " +
                             num(in.izz) + ", ixy " + num(in.ixy) + ", ixz " + num(in.ixz) +
                             ", iyz " + num(in.iyz) + " kg*m^2)";
  if (moves && (lambda.minCoeff() <= 1e-12 * scale || lambda.maxCoeff() <= 0.0))
    throw MbdError(where + "inertia " + values + " is not positive definite (principal moments " +
                   num(lambda[0]) + ", " + num(lambda[1]) + ", " + num(lambda[2]) + ")");
  if (!moves && lambda.minCoeff() < -1e-12 * scale)
    throw MbdError(where + "inertia " + values + " has a negative principal moment");
  if (lambda[0] + lambda[1] < lambda[2] * (1.0 - 1e-6) - 1e-12 * scale)
    throw MbdError(where + "inertia " + values + " breaks the triangle inequality I1 + I2 >= I3 " +
                   "of a physical body (principal moments " + num(lambda[0]) + ", " +
                   num(lambda[1]) + ", " + num(lambda[2]) + ")");
  Eigen::Matrix3d v = eig.eigenvectors();
  if (v.determinant() < 0.0) v.col(2) = -v.col(2);
  info.mass = in.mass;
  info.principal = lambda.cwiseMax(0.0);
  info.com_rotation = v;
  info.com = frame.translation();
}

}  // namespace

struct Multibody::Impl {
  std::string origin;
  MultibodySettings settings;
  std::vector<LinkInfo> links;  // index 0: root
  std::map<std::string, int> link_by_name;
  std::map<std::string, int> joint_by_name;  // movable joint -> link index
  std::vector<JointTerm> terms;              // joints with springs, stops, damping or drive
  std::vector<LoopTerm> loops;
  std::unique_ptr<btMultiBody> body;
  int dofs = 0;
  double time = 0.0;

  // Per link: pending wrench (about the link origin), last effort, kinematics cache.
  std::vector<Eigen::Vector3d> force, torque;
  std::vector<double> effort;
  std::vector<Eigen::Matrix3d> rot;              // principal (COM) frame -> world
  std::vector<Eigen::Vector3d> pos, omega, vel;  // COM position and velocity, world

  btAlignedObjectArray<btScalar> scratch_r, delta_r;
  btAlignedObjectArray<btVector3> scratch_v, delta_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;

  void build(const urdf::ModelInterface& model, const std::string& mesh_root);
  void setup_bullet();
  void setup_terms();
  void setup_loops();
  void validate_settings() const;
  // Loop rows: J (5 per loop, dofs columns: relative velocity of the pin and relative angular
  // velocity about the two normals) and the position error C (pin gap, axis misalignment).
  void loop_rows(Eigen::MatrixXd& j, Eigen::VectorXd& c) const;
  // Velocity of a point p (world) on link b per unit joint rate: columns of the linear and
  // angular Jacobians (dofs columns).
  void point_jacobian(int b, const Eigen::Vector3d& p, Eigen::MatrixXd& lin,
                      Eigen::MatrixXd& ang) const;
  Eigen::Vector3d origin_world(int i) const { return pos[i] + origin_offset(i); }
  void update_kinematics();
  void solve_joint_forces();
  int movable_link(const std::string& joint) const;
  // The link's index; MbdError "<where>no link 'name'; links: ..." for an unknown name.
  int link_index(const std::string& name, const std::string& where) const;
  std::vector<std::string> movable_names() const;
  // Link origin minus centre of mass, world frame: R_wc (-R_LC^T c).
  Eigen::Vector3d origin_offset(int i) const {
    return rot[i] * -(links[i].com_rotation.transpose() * links[i].com);
  }
};

void Multibody::Impl::validate_settings() const {
  const MultibodySettings& s = settings;
  const std::string where = origin + ": multibody settings: ";
  if (!(s.time_step > 0.0 && s.time_step <= 0.01))
    throw MbdError(where + "time_step " + num(s.time_step) +
                   " s is out of range; allowed (0, 0.01]");
  if (!s.gravity.allFinite()) throw MbdError(where + "gravity must be finite");
  for (const JointSpring& sp : s.springs) {
    const std::string w = where + "spring on joint " + quote(sp.joint) + ": ";
    if (!(sp.stiffness >= 0.0 && std::isfinite(sp.stiffness)))
      throw MbdError(w + "stiffness " + num(sp.stiffness) + " is out of range; allowed [0, inf)");
    if (!(sp.damping >= 0.0 && std::isfinite(sp.damping)))
      throw MbdError(w + "damping " + num(sp.damping) + " is out of range; allowed [0, inf)");
    if (!std::isfinite(sp.preload) || !std::isfinite(sp.rest))
      throw MbdError(w + "preload and rest must be finite");
  }
  if (!(s.stops.stiffness >= 0.0 && std::isfinite(s.stops.stiffness)) ||
      !(s.stops.damping >= 0.0 && std::isfinite(s.stops.damping)))
    throw MbdError(where + "stop stiffness and damping must be in [0, inf)");
  if (s.drive) {
    if (!(s.drive->speed >= 0.0 && s.drive->speed <= 10.0))
      throw MbdError(where + "drive speed " + num(s.drive->speed) +
                     " m/s is out of range; allowed [0, 10]");
    if (!(s.drive->ramp_time >= 0.0 && s.drive->ramp_time <= 60.0))
      throw MbdError(where + "drive ramp_time " + num(s.drive->ramp_time) +
                     " s is out of range; allowed [0, 60]");
  }
}

void Multibody::Impl::build(const urdf::ModelInterface& model, const std::string& mesh_root) {
  const urdf::LinkConstSharedPtr root = model.getRoot();
  if (!root) throw MbdError(origin + ": malformed URDF (no root link)");
  // Depth-first order: every parent before its children (Bullet needs parent index < index).
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> stack{{root, -1}};
  while (!stack.empty()) {
    const auto [link, parent] = stack.back();
    stack.pop_back();
    LinkInfo info;
    info.name = link->name;
    info.parent = parent;
    bool moves = false;
    if (parent >= 0) {
      const urdf::Joint& j = *link->parent_joint;
      info.joint = j.name;
      const std::string where = origin + ": joint " + quote(j.name) + ": ";
      switch (j.type) {
        case urdf::Joint::FIXED:
          info.kind = JointKind::kFixed;
          break;
        case urdf::Joint::REVOLUTE:
          info.kind = JointKind::kRevolute;
          break;
        case urdf::Joint::CONTINUOUS:
          info.kind = JointKind::kRevolute;
          info.continuous = true;
          break;
        case urdf::Joint::PRISMATIC:
          info.kind = JointKind::kPrismatic;
          break;
        default: {
          const std::string type = j.type == urdf::Joint::FLOATING ? "floating"
                                   : j.type == urdf::Joint::PLANAR ? "planar"
                                                                   : "unknown";
          throw MbdError(where + "type '" + type +
                         "' is not supported; supported types: fixed, revolute, continuous, "
                         "prismatic");
        }
      }
      if (j.mimic) throw MbdError(where + "<mimic> is not supported");
      moves = info.kind != JointKind::kFixed;
      info.parent_to_joint = to_isometry(j.parent_to_joint_origin_transform);
      if (moves) {
        const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
        if (!(axis.norm() > 1e-12))
          throw MbdError(where + "axis (" + num(axis.x()) + " " + num(axis.y()) + " " +
                         num(axis.z()) + ") has no direction");
        info.axis = axis.normalized();
        if (!info.continuous && j.limits && j.limits->lower < j.limits->upper) {
          info.limited = true;
          info.lower = j.limits->lower;
          info.upper = j.limits->upper;
        }
        if (j.dynamics) {
          if (!(j.dynamics->damping >= 0.0))
            throw MbdError(where + "<dynamics damping> " + num(j.dynamics->damping) +
                           " is out of range; allowed [0, inf)");
          info.joint_damping = j.dynamics->damping;
        }
      }
    }
    read_inertial(origin, *link, moves, info);
    check_meshes(origin, *link, mesh_root);
    const int index = static_cast<int>(links.size());
    link_by_name[info.name] = index;
    if (moves) joint_by_name[info.joint] = index;
    links.push_back(info);
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it)
      stack.push_back({*it, index});
  }
}

void Multibody::Impl::setup_bullet() {
  const int n = static_cast<int>(links.size()) - 1;
  // Fixed base at the world origin; its inertia never enters a fixed-base ABA.
  body = std::make_unique<btMultiBody>(n, 0.0, btVector3(0, 0, 0), true, false);
  body->setBasePos(btVector3(0, 0, 0));
  body->setWorldToBaseRot(btQuaternion(0, 0, 0, 1));
  for (int i = 1; i <= n; ++i) {
    const LinkInfo& L = links[i];
    const LinkInfo& P = links[L.parent];
    // Parent principal frame C_P, joint frame J (= child link frame at q = 0), child C_L.
    const Eigen::Matrix3d& r_pc = P.com_rotation;
    const Eigen::Matrix3d& r_lc = L.com_rotation;
    const Eigen::Matrix3d r_pj = L.parent_to_joint.linear();
    // Rotates vectors in C_P to vectors in C_L at q = 0: R_LC^T R_PJ^T R_PC.
    const Eigen::Quaterniond rot(r_lc.transpose() * r_pj.transpose() * r_pc);
    const btQuaternion rot_bt(rot.x(), rot.y(), rot.z(), rot.w());
    // Parent COM -> pivot (in C_P) and pivot -> child COM (in C_L).
    const Eigen::Vector3d e = r_pc.transpose() * (L.parent_to_joint.translation() - P.com);
    const Eigen::Vector3d d = r_lc.transpose() * L.com;
    const Eigen::Vector3d axis = r_lc.transpose() * L.axis;
    const btVector3 inertia = to_bt(L.principal);
    switch (L.kind) {
      case JointKind::kFixed:
        body->setupFixed(i - 1, L.mass, inertia, L.parent - 1, rot_bt, to_bt(e), to_bt(d));
        break;
      case JointKind::kRevolute:
        body->setupRevolute(i - 1, L.mass, inertia, L.parent - 1, rot_bt, to_bt(axis), to_bt(e),
                            to_bt(d), true);
        break;
      case JointKind::kPrismatic:
        body->setupPrismatic(i - 1, L.mass, inertia, L.parent - 1, rot_bt, to_bt(axis), to_bt(e),
                             to_bt(d), true);
        break;
    }
  }
  body->finalizeMultiDof();
  body->setLinearDamping(0.0);  // Bullet's default 0.04 would be an unphysical drag
  body->setAngularDamping(0.0);
  body->setMaxCoordinateVelocity(1e12);  // default clamps joint speeds to 100
  body->setUseGyroTerm(true);
  body->setCanSleep(false);
  dofs = body->getNumDofs();
  for (int i = 1; i <= n; ++i)
    if (links[i].kind != JointKind::kFixed) links[i].dof = body->getLink(i - 1).m_dofOffset;
  force.assign(links.size(), Eigen::Vector3d::Zero());
  torque.assign(links.size(), Eigen::Vector3d::Zero());
  effort.assign(links.size(), 0.0);
  rot.assign(links.size(), Eigen::Matrix3d::Identity());
  pos.assign(links.size(), Eigen::Vector3d::Zero());
  omega.assign(links.size(), Eigen::Vector3d::Zero());
  vel.assign(links.size(), Eigen::Vector3d::Zero());
}

std::vector<std::string> Multibody::Impl::movable_names() const {
  std::vector<std::string> names;
  for (const LinkInfo& L : links)
    if (L.dof >= 0) names.push_back(L.joint);
  return names;
}

int Multibody::Impl::movable_link(const std::string& joint) const {
  const auto it = joint_by_name.find(joint);
  if (it == joint_by_name.end()) {
    for (const LinkInfo& L : links)
      if (L.joint == joint && L.kind == JointKind::kFixed)
        throw MbdError(origin + ": joint " + quote(joint) +
                       " is fixed; movable joints: " + join(movable_names()));
    throw MbdError(origin + ": no movable joint " + quote(joint) +
                   "; movable joints: " + join(movable_names()));
  }
  return it->second;
}

void Multibody::Impl::setup_terms() {
  std::map<int, JointTerm> by_link;
  for (const JointSpring& sp : settings.springs) {
    const int i = movable_link(sp.joint);
    const LinkInfo& L = links[i];
    const bool prismatic = L.kind == JointKind::kPrismatic;
    if ((prismatic && sp.units == JointUnits::kAngular) ||
        (!prismatic && sp.units == JointUnits::kLinear))
      throw MbdError(
          origin + ": spring on joint " + quote(sp.joint) + ": given in " +
          (prismatic ? "angular" : "linear") + " units but the joint is " +
          (prismatic ? "prismatic (N/m, N, N*s/m, m)" : "revolute (N*m/rad, N*m, N*m*s/rad, rad)"));
    if (by_link.count(i))
      throw MbdError(origin + ": joint " + quote(sp.joint) + " has two springs");
    JointTerm& t = by_link[i];
    t.link = i;
    t.a = sp.preload + sp.stiffness * sp.rest;
    t.k = sp.stiffness;
    t.c = sp.damping;
  }
  if (settings.drive) {
    const int i = movable_link(settings.drive->joint);
    if (links[i].kind != JointKind::kPrismatic)
      throw MbdError(origin + ": drive joint " + quote(settings.drive->joint) +
                     " must be prismatic (it is revolute)");
    if (by_link.count(i))
      throw MbdError(origin + ": drive joint " + quote(settings.drive->joint) +
                     " also has a spring; a driven joint cannot have one");
    by_link[i].link = i;
    by_link[i].driven = true;
  }
  const bool stops = settings.stops.stiffness > 0.0 || settings.stops.damping > 0.0;
  for (std::size_t i = 1; i < links.size(); ++i) {
    const LinkInfo& L = links[i];
    if (L.dof < 0) continue;
    if (L.joint_damping > 0.0 || (stops && L.limited)) {
      JointTerm& t = by_link[static_cast<int>(i)];
      t.link = static_cast<int>(i);
      if (!t.driven) t.c += L.joint_damping;
    }
  }
  for (const auto& [i, t] : by_link) terms.push_back(t);
}

int Multibody::Impl::link_index(const std::string& name, const std::string& where) const {
  const auto it = link_by_name.find(name);
  if (it == link_by_name.end()) {
    std::vector<std::string> names;
    for (const LinkInfo& L : links) names.push_back(L.name);
    throw MbdError(where + "no link " + quote(name) + "; links: " + join(names));
  }
  return it->second;
}

void Multibody::Impl::setup_loops() {
  for (const LoopJoint& spec : settings.loops) {
    const std::string where = origin + ": loop joint " + quote(spec.joint) + ": ";
    LoopTerm t;
    t.joint = spec.joint;
    t.link = link_index(spec.link, where);
    t.frame = link_index(spec.frame, where);
    // The movable joints between each link and the root; identical chains: nothing to close.
    auto chain = [&](int i) {
      std::vector<int> dofs_of;
      for (; i > 0; i = links[i].parent)
        if (links[i].dof >= 0) dofs_of.push_back(links[i].dof);
      return dofs_of;
    };
    if (chain(t.link) == chain(t.frame))
      throw MbdError(where + "links " + quote(spec.link) + " and " + quote(spec.frame) +
                     " move as one body (no movable joint between them); a loop joint must " +
                     "join two links that move relative to each other");
    const Eigen::Vector3d pin = origin_world(t.frame);
    const Eigen::Vector3d axis = rot[t.frame] * links[t.frame].com_rotation.transpose() * spec.axis;
    t.pin_on_frame = rot[t.frame].transpose() * (pin - pos[t.frame]);
    t.pin_on_link = rot[t.link].transpose() * (pin - pos[t.link]);
    t.axis_on_frame = rot[t.frame].transpose() * axis;
    t.axis_on_link = rot[t.link].transpose() * axis;
    const Eigen::Vector3d a = t.axis_on_link;
    t.normal1 = a.unitOrthogonal();
    t.normal2 = a.cross(t.normal1);
    loops.push_back(t);
  }
}

void Multibody::Impl::point_jacobian(int b, const Eigen::Vector3d& p, Eigen::MatrixXd& lin,
                                     Eigen::MatrixXd& ang) const {
  lin.setZero(3, dofs);
  ang.setZero(3, dofs);
  // A unit rate of the joint of ancestor j moves j's subtree rigidly: angular velocity
  // w_j = R_j s_top, COM velocity v_j = R_j s_bottom (update_kinematics).
  for (int j = b; j > 0; j = links[j].parent) {
    if (links[j].dof < 0) continue;
    const btMultibodyLink& link = body->getLink(j - 1);
    const Eigen::Vector3d w = rot[j] * to_eigen(link.getAxisTop(0));
    const Eigen::Vector3d v = rot[j] * to_eigen(link.getAxisBottom(0));
    lin.col(links[j].dof) = v + w.cross(p - pos[j]);
    ang.col(links[j].dof) = w;
  }
}

void Multibody::Impl::loop_rows(Eigen::MatrixXd& j, Eigen::VectorXd& c) const {
  const int rows = 5 * static_cast<int>(loops.size());
  j.setZero(rows, dofs);
  c.setZero(rows);
  Eigen::MatrixXd lin_f, ang_f, lin_l, ang_l;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const LoopTerm& t = loops[i];
    const int r = 5 * static_cast<int>(i);
    const Eigen::Vector3d pin_f = pos[t.frame] + rot[t.frame] * t.pin_on_frame;
    const Eigen::Vector3d pin_l = pos[t.link] + rot[t.link] * t.pin_on_link;
    point_jacobian(t.frame, pin_f, lin_f, ang_f);
    point_jacobian(t.link, pin_l, lin_l, ang_l);
    j.block(r, 0, 3, dofs) = lin_f - lin_l;
    c.segment<3>(r) = pin_f - pin_l;
    const Eigen::Vector3d axis_l = rot[t.link] * t.axis_on_link;
    const Eigen::Vector3d misalignment = axis_l.cross(rot[t.frame] * t.axis_on_frame);
    const Eigen::Vector3d n[2] = {rot[t.link] * t.normal1, rot[t.link] * t.normal2};
    for (int k = 0; k < 2; ++k) {
      j.row(r + 3 + k) = n[k].transpose() * (ang_f - ang_l);
      c[r + 3 + k] = n[k].dot(misalignment);
    }
  }
}

void Multibody::Impl::update_kinematics() {
  // Forward kinematics from Bullet's cached joint transforms (btMultiBody::forwardKinematics)
  // and the spatial velocity recursion w_i = w_p + R_i s_top qdot,
  // v_i = v_p + w_p x (p_i - p_p) + R_i s_bottom qdot (COM velocities, world frame).
  for (std::size_t i = 1; i < links.size(); ++i) {
    const int b = static_cast<int>(i) - 1;
    const int p = links[i].parent;
    const Eigen::Matrix3d parent_to_local = to_eigen(body->getParentToLocalRot(b));
    rot[i] = rot[p] * parent_to_local.transpose();
    pos[i] = pos[p] + rot[i] * to_eigen(body->getRVector(b));
    omega[i] = omega[p];
    vel[i] = vel[p] + omega[p].cross(pos[i] - pos[p]);
    if (links[i].dof >= 0) {
      const btMultibodyLink& link = body->getLink(b);
      const double qd = body->getJointVel(b);
      omega[i] += rot[i] * to_eigen(link.getAxisTop(0)) * qd;
      vel[i] += rot[i] * to_eigen(link.getAxisBottom(0)) * qd;
    }
  }
}

void Multibody::Impl::solve_joint_forces() {
  const int s = static_cast<int>(terms.size());
  for (double& e : effort) e = 0.0;
  if (s == 0 && loops.empty()) return;
  const double h = settings.time_step;
  // Loop rows J and errors C, and B = M^-1 J^T (generalized impulse J^T mu per unit mu).
  Eigen::MatrixXd jl;
  Eigen::VectorXd cl;
  loop_rows(jl, cl);
  const int nl = static_cast<int>(jl.rows());
  // Columns of M^-1 for the joints with terms, then B (valid for the configuration of this
  // step: the ABA just cached its articulated inertias).
  Eigen::MatrixXd a(dofs, s + nl);
  std::vector<btScalar> unit(6 + dofs, 0.0), out(6 + dofs, 0.0);
  for (int c = 0; c < s + nl; ++c) {
    if (c < s)
      unit[6 + links[terms[c].link].dof] = 1.0;
    else
      for (int r = 0; r < dofs; ++r) unit[6 + r] = jl(c - s, r);
    body->calcAccelerationDeltasMultiDof(unit.data(), out.data(), delta_r, delta_v);
    std::fill(unit.begin(), unit.end(), 0.0);
    for (int r = 0; r < dofs; ++r) a(r, c) = out[6 + r];
  }
  Eigen::VectorXd v_all(dofs);
  for (std::size_t i = 1; i < links.size(); ++i)
    if (links[i].dof >= 0) v_all[links[i].dof] = body->getJointVel(static_cast<int>(i) - 1);
  Eigen::VectorXd v_free(s), q(s);
  Eigen::MatrixXd a_ss(s, s + nl);
  std::vector<int> side(s, 0);  // active stop: -1 lower, +1 upper
  const StopSettings& st = settings.stops;
  const bool stops = st.stiffness > 0.0 || st.damping > 0.0;
  for (int r = 0; r < s; ++r) {
    const LinkInfo& L = links[terms[r].link];
    v_free[r] = v_all[L.dof];
    q[r] = body->getJointPos(terms[r].link - 1);
    a_ss.row(r) = a.row(L.dof);
    if (stops && L.limited && !terms[r].driven) side[r] = q[r] < L.lower ? -1 : q[r] > L.upper;
  }
  const double v_target = settings.drive ? settings.drive->velocity(time + h) : 0.0;
  const int n = s + nl;
  Eigen::VectorXd lambda(n);
  Eigen::MatrixXd m(n, n);
  Eigen::VectorXd rhs(n);
  // Loop rows: J (v_all + A lambda) = -beta C / h.
  if (nl > 0) {
    m.bottomRows(nl) = jl * a;
    rhs.tail(nl) = -kLoopCorrection * cl / h - jl * v_all;
  }
  for (int iteration = 0; iteration <= s; ++iteration) {
    for (int r = 0; r < s; ++r) {
      const JointTerm& t = terms[r];
      if (t.driven) {  // v'_d = v_target
        m.row(r) = a_ss.row(r);
        rhs[r] = v_target - v_free[r];
        continue;
      }
      double k = t.k, c = t.c, f0 = t.a;
      if (side[r] != 0) {
        const LinkInfo& L = links[t.link];
        k += st.stiffness;
        c += st.damping;
        f0 += st.stiffness * (side[r] < 0 ? L.lower : L.upper);
      }
      // lambda = h (f0 - k (q + h v') - c v'),  v' = v_free + A lambda.
      const double g = c + h * k;
      m.row(r) = h * g * a_ss.row(r);
      m(r, r) += 1.0;
      rhs[r] = h * (f0 - k * q[r]) - h * g * v_free[r];
    }
    // With loops the rows of a planar loop are redundant (its pin cannot leave the plane):
    // the rank-revealing solve takes the consistent least-norm impulses.
    if (nl > 0)
      lambda = m.completeOrthogonalDecomposition().solve(rhs);
    else
      lambda = m.partialPivLu().solve(rhs);
    const Eigen::VectorXd v_new = v_free + a_ss * lambda;
    bool changed = false;
    for (int r = 0; r < s; ++r) {
      if (side[r] == 0) continue;
      const LinkInfo& L = links[terms[r].link];
      const double limit = side[r] < 0 ? L.lower : L.upper;
      const double f_stop = -st.stiffness * (q[r] + h * v_new[r] - limit) - st.damping * v_new[r];
      if (f_stop * side[r] > 0.0) {  // the stop would pull: release it
        side[r] = 0;
        changed = true;
      }
    }
    if (!changed) break;
  }
  const Eigen::VectorXd dv = a * lambda;
  for (std::size_t i = 1; i < links.size(); ++i)
    if (links[i].dof >= 0) {
      const int b = static_cast<int>(i) - 1;
      body->setJointVel(b, body->getJointVel(b) + dv[links[i].dof]);
    }
  for (int r = 0; r < s; ++r) effort[terms[r].link] = lambda[r] / h;
  for (std::size_t i = 0; i < loops.size(); ++i) loops[i].impulse = lambda.segment<5>(s + 5 * i);
}

Multibody::Multibody(const std::string& urdf_xml, const std::string& origin,
                     const std::string& mesh_root, const MultibodySettings& settings)
    : impl_(std::make_unique<Impl>()) {
  impl_->origin = origin;
  impl_->settings = settings;
  impl_->validate_settings();
  const urdf::ModelInterfaceSharedPtr model = parse_urdf(urdf_xml, origin);
  impl_->build(*model, mesh_root);
  impl_->setup_bullet();
  impl_->setup_terms();
  impl_->update_kinematics();
  impl_->setup_loops();
}

Multibody Multibody::from_file(const std::string& urdf_path, const std::string& mesh_root,
                               const MultibodySettings& settings) {
  std::ifstream in(urdf_path);
  if (!in) throw MbdError(urdf_path + ": cannot open the URDF file (missing or unreadable)");
  std::stringstream text;
  text << in.rdbuf();
  return Multibody(text.str(), urdf_path, mesh_root, settings);
}

Multibody::Multibody(Multibody&&) noexcept = default;
Multibody& Multibody::operator=(Multibody&&) noexcept = default;
Multibody::~Multibody() = default;

std::vector<std::string> Multibody::link_names() const {
  std::vector<std::string> names;
  for (const LinkInfo& L : impl_->links) names.push_back(L.name);
  return names;
}

int Multibody::link_index(const std::string& name) const {
  return impl_->link_index(name, impl_->origin + ": ");
}

std::vector<std::string> Multibody::joint_names() const {
  return impl_->movable_names();
}

void Multibody::apply_wrench(int link, const Eigen::Vector3d& force,
                             const Eigen::Vector3d& torque) {
  if (link < 0 || link >= static_cast<int>(impl_->links.size()))
    throw MbdError(impl_->origin + ": apply_wrench: link index " + std::to_string(link) +
                   " is out of range; allowed [0, " + std::to_string(impl_->links.size() - 1) +
                   "]");
  if (!force.allFinite() || !torque.allFinite())
    throw MbdError(impl_->origin + ": apply_wrench on link " + quote(impl_->links[link].name) +
                   ": the force and torque must be finite");
  impl_->force[link] += force;
  impl_->torque[link] += torque;
}

void Multibody::step() {
  Impl& m = *impl_;
  btMultiBody& body = *m.body;
  const double h = m.settings.time_step;
  body.clearForcesAndTorques();
  for (std::size_t i = 1; i < m.links.size(); ++i) {
    const int b = static_cast<int>(i) - 1;
    // Gravity at the COM; the wrench moved from the link origin o to the COM c:
    // tau_c = tau_o + (o - c) x F.
    const Eigen::Vector3d f = m.links[i].mass * m.settings.gravity + m.force[i];
    const Eigen::Vector3d t = m.torque[i] + m.origin_offset(static_cast<int>(i)).cross(m.force[i]);
    body.addLinkForce(b, to_bt(f));
    body.addLinkTorque(b, to_bt(t));
  }
  body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(h, m.scratch_r, m.scratch_v,
                                                            m.scratch_m, false, false, false);
  m.solve_joint_forces();
  body.stepPositionsMultiDof(h);
  body.clearForcesAndTorques();
  for (std::size_t i = 0; i < m.links.size(); ++i) {
    m.force[i].setZero();
    m.torque[i].setZero();
  }
  m.time += h;
  m.update_kinematics();
}

double Multibody::time() const {
  return impl_->time;
}
double Multibody::time_step() const {
  return impl_->settings.time_step;
}

LinkState Multibody::link_state(int link) const {
  const Impl& m = *impl_;
  if (link < 0 || link >= static_cast<int>(m.links.size()))
    throw MbdError(m.origin + ": link_state: link index " + std::to_string(link) +
                   " is out of range; allowed [0, " + std::to_string(m.links.size() - 1) + "]");
  LinkState s;
  const Eigen::Vector3d r = m.origin_offset(link);
  s.position = m.pos[link] + r;
  s.orientation = Eigen::Quaterniond(m.rot[link] * m.links[link].com_rotation.transpose());
  s.orientation.normalize();
  s.angular_velocity = m.omega[link];
  s.linear_velocity = m.vel[link] + m.omega[link].cross(r);
  return s;
}

std::vector<JointState> Multibody::joint_states() const {
  std::vector<JointState> out;
  for (std::size_t i = 1; i < impl_->links.size(); ++i) {
    const LinkInfo& L = impl_->links[i];
    if (L.dof < 0) continue;
    const int b = static_cast<int>(i) - 1;
    out.push_back(
        {L.joint, impl_->body->getJointPos(b), impl_->body->getJointVel(b), impl_->effort[i]});
  }
  return out;
}

JointState Multibody::joint_state(const std::string& joint) const {
  const int i = impl_->movable_link(joint);
  return {joint, impl_->body->getJointPos(i - 1), impl_->body->getJointVel(i - 1),
          impl_->effort[i]};
}

std::vector<LoopState> Multibody::loop_states() const {
  const Impl& m = *impl_;
  Eigen::MatrixXd j;
  Eigen::VectorXd c;
  m.loop_rows(j, c);
  std::vector<LoopState> out;
  for (std::size_t i = 0; i < m.loops.size(); ++i) {
    const int r = 5 * static_cast<int>(i);
    const LoopTerm& t = m.loops[i];
    const Eigen::Vector3d axis_l = m.rot[t.link] * t.axis_on_link;
    const Eigen::Vector3d axis_f = m.rot[t.frame] * t.axis_on_frame;
    LoopState s;
    s.joint = t.joint;
    s.gap = c.segment<3>(r).norm();
    s.misalignment = std::atan2(axis_l.cross(axis_f).norm(), axis_l.dot(axis_f));
    s.force = t.impulse.head<3>() / m.settings.time_step;
    out.push_back(s);
  }
  return out;
}

void Multibody::set_joint_position(const std::string& joint, double q) {
  const int i = impl_->movable_link(joint);
  if (!std::isfinite(q))
    throw MbdError(impl_->origin + ": joint " + quote(joint) + ": position must be finite");
  impl_->body->setJointPos(i - 1, q);
  impl_->update_kinematics();
}

bool Multibody::is_prismatic(const std::string& joint) const {
  return impl_->links[impl_->movable_link(joint)].kind == JointKind::kPrismatic;
}

void Multibody::set_joint_velocity(const std::string& joint, double qdot) {
  const int i = impl_->movable_link(joint);
  if (!std::isfinite(qdot))
    throw MbdError(impl_->origin + ": joint " + quote(joint) + ": velocity must be finite");
  impl_->body->setJointVel(i - 1, qdot);
  impl_->update_kinematics();
}

Multibody::State Multibody::state() const {
  const Impl& m = *impl_;
  State s;
  s.time = m.time;
  for (std::size_t i = 1; i < m.links.size(); ++i) {
    if (m.links[i].dof < 0) continue;
    s.q.push_back(m.body->getJointPos(int(i) - 1));
    s.qd.push_back(m.body->getJointVel(int(i) - 1));
  }
  s.effort = m.effort;
  for (const LoopTerm& l : m.loops)
    s.loop_impulse.insert(s.loop_impulse.end(), l.impulse.data(), l.impulse.data() + 5);
  return s;
}

void Multibody::set_state(const State& s) {
  Impl& m = *impl_;
  std::size_t movable = 0;
  for (std::size_t i = 1; i < m.links.size(); ++i) movable += m.links[i].dof >= 0;
  const std::string where = m.origin + ": multibody state: ";
  if (s.q.size() != movable || s.qd.size() != movable || s.effort.size() != m.effort.size() ||
      s.loop_impulse.size() != 5 * m.loops.size())
    throw MbdError(where + "sizes do not match the robot description (" + std::to_string(movable) +
                   " movable joints, " + std::to_string(m.effort.size()) + " links, " +
                   std::to_string(m.loops.size()) + " loop joints)");
  auto finite = [](const std::vector<double>& v) {
    for (double x : v)
      if (!std::isfinite(x)) return false;
    return true;
  };
  if (!std::isfinite(s.time) || !finite(s.q) || !finite(s.qd) || !finite(s.effort) ||
      !finite(s.loop_impulse))
    throw MbdError(where + "non-finite value");
  m.time = s.time;
  std::size_t k = 0;
  for (std::size_t i = 1; i < m.links.size(); ++i) {
    if (m.links[i].dof < 0) continue;
    m.body->setJointPos(int(i) - 1, s.q[k]);
    m.body->setJointVel(int(i) - 1, s.qd[k]);
    ++k;
  }
  m.effort = s.effort;
  for (std::size_t l = 0; l < m.loops.size(); ++l)
    for (int r = 0; r < 5; ++r) m.loops[l].impulse[r] = s.loop_impulse[5 * l + std::size_t(r)];
  m.update_kinematics();
}

}  // namespace vp::mbd
