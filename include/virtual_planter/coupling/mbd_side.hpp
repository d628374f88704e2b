// The multibody side of the lock-step coupling (../shared/design.md): owns the time. For step k
// it reports the state of every contact body at t_k (states()), then takes the DEM's
// time-averaged wrenches of the same step, applies them for the step and integrates
// (apply()). Checks on every reply: the step index must be k and every contact body must be
// there exactly once, with no other body; anything else is a CouplingError naming the step and
// the body. SI units, world frame.
//
// Seed releases (case mbd.seed_meter): for step k the meter advances over [t_k, t_k + h] with
// the ground speed going from the drive joint's velocity at t_k to the drive's prescribed
// velocity at t_k + h (seed_meter.hpp: release times interpolated inside the step); a release at
// t_r leaves from the release point p = x + R c of the release link (pose x, R and twist v, w
// at t_k; c the point in the link frame) moved on to t_r, p + (v + w x R c)(t_r - t_k), with
// the velocity v + w x R c and the link's orientation. They travel with the states of step k.
// With mbd.seed_meter.seeds = N only seeds 0 .. N-1 are released (the meter turns on).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "virtual_planter/coupling/coupled_case.hpp"
#include "virtual_planter/coupling/step_data.hpp"
#include "virtual_planter/dem/binary_io.hpp"
#include "virtual_planter/mbd/multibody.hpp"
#include "virtual_planter/mbd/seed_meter.hpp"

namespace vp::coupling {

class MbdSide {
 public:
  // urdf_xml: the robot description (origin: its name for messages); throws mbd::MbdError or
  // CouplingError (a contact body that is not a link).
  MbdSide(const CoupledCase& c, const std::string& urdf_xml, const std::string& origin,
          const std::string& mesh_root);

  std::int64_t step() const { return step_; }  // the next step k
  std::int64_t step_count() const { return steps_; }
  bool done() const { return step_ >= steps_; }

  // The body states of step k (at t_k).
  StepStates states() const;
  // Applies the wrenches of step k and integrates to t_k + h; CouplingError for a wrong step,
  // a missing, repeated or unknown body, or a non-finite value.
  void apply(const StepWrenches& w);

  const mbd::Multibody& multibody() const { return multibody_; }

  // The whole state (a coupled run's checkpoint, run_checkpoint.hpp): the multibody, the seed
  // meter and the releases of the next step. restore() on an MbdSide made from the same case
  // continues bitwise as the saved one; DemError / MbdError for a file that does not fit.
  void save(dem::BinaryWriter& w) const;
  void restore(dem::BinaryReader& r);

 private:
  void advance_meter();

  mbd::Multibody multibody_;
  std::optional<MeterCase> meter_case_;
  std::optional<mbd::SeedMeter> meter_;
  mbd::DriveProfile drive_;
  int release_link_ = 0;
  std::vector<SeedReleaseData> pending_;  // releases of step k
  std::vector<std::string> names_;
  std::vector<int> links_;
  std::int64_t step_ = 0;
  std::int64_t steps_ = 0;
};

}  // namespace vp::coupling
