#include "virtual_planter/coupling/mbd_side.hpp"

#include <algorithm>
#include <cmath>

#include "virtual_planter/coupling/body_match.hpp"
#include "virtual_planter/coupling/coupling_error.hpp"

namespace vp::coupling {

namespace {

void put_release(dem::BinaryWriter& w, const SeedReleaseData& r) {
  w.put(r.time);
  w.put(r.seed);
  w.put_string(r.shape);
  w.put(r.position);
  w.put(r.orientation);
  w.put(r.linear_velocity);
  w.put(r.angular_velocity);
}

SeedReleaseData get_release(dem::BinaryReader& r) {
  SeedReleaseData d;
  d.time = r.get<double>();
  d.seed = r.get<std::int64_t>();
  d.shape = r.get_string();
  d.position = r.get<Eigen::Vector3d>();
  d.orientation = r.get<Eigen::Quaterniond>();
  d.linear_velocity = r.get<Eigen::Vector3d>();
  d.angular_velocity = r.get<Eigen::Vector3d>();
  return d;
}

}  // namespace

MbdSide::MbdSide(const CoupledCase& c, const std::string& urdf_xml, const std::string& origin,
                 const std::string& mesh_root)
    : multibody_(urdf_xml, origin, mesh_root, c.mbd.settings),
      meter_case_(c.mbd.seed_meter),
      names_(c.mbd.contact_bodies),
      steps_(coupling::step_count(c)) {
  const std::vector<std::string> links = multibody_.link_names();
  for (const auto& name : names_) {
    bool found = false;
    for (const auto& l : links) found = found || l == name;
    if (!found)
      throw CouplingError(origin + ": contact body '" + name + "' of mbd.contact_bodies is not " +
                          "a link of the robot description");
    links_.push_back(multibody_.link_index(name));
  }
  for (const InitialJoint& j : c.mbd.initial_joints) {
    const bool prismatic = multibody_.is_prismatic(j.joint);
    if ((prismatic && j.units == mbd::JointUnits::kAngular) ||
        (!prismatic && j.units == mbd::JointUnits::kLinear))
      throw CouplingError(origin + ": mbd.initial_joints: joint '" + j.joint + "' is " +
                          (prismatic ? "prismatic (m, mm, m/s)" : "revolute (rad, deg, rad/s)") +
                          " but its position or velocity is given in " +
                          (prismatic ? "angular" : "linear") + " units");
    multibody_.set_joint_position(j.joint, j.position);
    multibody_.set_joint_velocity(j.joint, j.velocity);
  }
  if (meter_case_) {
    drive_ = *c.mbd.settings.drive;  // load_case requires one with a seed meter
    meter_.emplace(meter_case_->cells, meter_case_->spacing);
    release_link_ = multibody_.link_index(meter_case_->release_link);
    if (!meter_case_->joint.empty()) multibody_.joint_state(meter_case_->joint);  // must exist
    advance_meter();
  }
}

void MbdSide::advance_meter() {
  pending_.clear();
  const mbd::DriveProfile& drive = drive_;
  const double t = multibody_.time(), h = multibody_.time_step();
  const double v0 = multibody_.joint_state(drive.joint).velocity;
  if (!meter_case_->joint.empty())
    multibody_.set_joint_velocity(meter_case_->joint, meter_->wheel_speed(v0));
  const mbd::LinkState ls = multibody_.link_state(release_link_);
  const Eigen::Vector3d arm = ls.orientation * meter_case_->release_point;
  const Eigen::Vector3d v = ls.linear_velocity + ls.angular_velocity.cross(arm);
  for (const mbd::SeedRelease& r : meter_->advance(t, h, v0, drive.velocity(t + h)))
    if (meter_case_->max_seeds < 0 || r.seed < meter_case_->max_seeds)
      pending_.push_back(
          {r.time, r.seed, meter_case_->shapes[std::size_t(r.seed) % meter_case_->shapes.size()],
           ls.position + arm + v * (r.time - t), ls.orientation, v, ls.angular_velocity});
}

StepStates MbdSide::states() const {
  StepStates s;
  s.step = step_;
  s.time = multibody_.time();
  s.duration = multibody_.time_step();
  for (std::size_t b = 0; b < links_.size(); ++b) {
    const mbd::LinkState ls = multibody_.link_state(links_[b]);
    s.bodies.push_back(
        {names_[b], ls.position, ls.orientation, ls.linear_velocity, ls.angular_velocity});
  }
  s.releases = pending_;
  return s;
}

void MbdSide::apply(const StepWrenches& w) {
  const std::string where = "body wrenches of step " + std::to_string(w.step) + ": ";
  if (w.step != step_)
    throw CouplingError(where + "expected step " + std::to_string(step_) +
                        " (a reply for another step is an error, not something to skip)");
  const double end = multibody_.time() + multibody_.time_step();
  if (!(std::abs(w.end_time - end) <= 1e-6 * std::max(1.0, end)))
    throw CouplingError(where + "end time " + std::to_string(w.end_time) +
                        " s is not the step's end " + std::to_string(end) + " s");
  std::vector<std::string> received;
  for (const BodyWrenchData& d : w.bodies) received.push_back(d.name);
  const std::vector<std::size_t> at = match_bodies(names_, received, where);
  for (std::size_t b = 0; b < names_.size(); ++b) {
    const BodyWrenchData& d = w.bodies[at[b]];
    if (!d.force.allFinite() || !d.torque.allFinite())
      throw CouplingError(where + "body '" + d.name + "' has a non-finite force or torque");
  }
  for (std::size_t b = 0; b < names_.size(); ++b)
    multibody_.apply_wrench(links_[b], w.bodies[at[b]].force, w.bodies[at[b]].torque);
  multibody_.step();
  ++step_;
  if (meter_) advance_meter();
}

void MbdSide::save(dem::BinaryWriter& w) const {
  const mbd::Multibody::State m = multibody_.state();
  w.put(step_);
  w.put(m.time);
  w.put_vector(m.q);
  w.put_vector(m.qd);
  w.put_vector(m.effort);
  w.put_vector(m.loop_impulse);
  w.put<std::uint8_t>(meter_.has_value());
  if (meter_) w.put(meter_->state());
  w.put<std::uint64_t>(pending_.size());
  for (const SeedReleaseData& r : pending_) put_release(w, r);
}

void MbdSide::restore(dem::BinaryReader& r) {
  const auto step = r.get<std::int64_t>();
  mbd::Multibody::State m;
  m.time = r.get<double>();
  m.q = r.get_vector<double>();
  m.qd = r.get_vector<double>();
  m.effort = r.get_vector<double>();
  m.loop_impulse = r.get_vector<double>();
  if ((r.get<std::uint8_t>() != 0) != meter_.has_value())
    r.fail("the seed meter of the checkpoint does not match the case's");
  std::optional<mbd::SeedMeter::State> meter;
  if (meter_) meter = r.get<mbd::SeedMeter::State>();
  std::vector<SeedReleaseData> pending;
  const auto releases = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < releases; ++k) pending.push_back(get_release(r));
  if (step < 0 || step > steps_) r.fail("step " + std::to_string(step) + " is not of this run");
  multibody_.set_state(m);
  if (meter_) meter_->set_state(*meter);
  pending_ = std::move(pending);
  step_ = step;
}

}  // namespace vp::coupling
