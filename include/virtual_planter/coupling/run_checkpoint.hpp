// Checkpoints of a coupled run, so that a run killed at any moment (SIGKILL, a crash, a power
// cut) can be resumed and ends with the same outputs as an uninterrupted one.
//
// When: after MBD step n - 1, i.e. with n steps complete (state at t_n = n h), for every n that
// is a whole multiple of checkpoint_period(c) = max(1, round(checkpoint_interval / h)) and
// below the step count (coupled_case.hpp, checkpoint_interval). Whole steps, not sim time, so
// that every node of a ROS run picks the same n without comparing rounded times.
//
// Where: <run folder>/checkpoints/<part>_<n>.ckp, n with 12 digits. A part is what one program
// owns: "run" (vp_couple: everything), or "mbd", "dem" and "metrics" (the ROS nodes, each its
// own state and the byte counts of the records it writes). Each file is a binary_io.hpp file
// "VPRUNCKP" version 1, written atomically (temporary file, fsync, rename), whose payload
// starts with the run key (run_key(): a hash of the case and the robot description, so a
// checkpoint of another case, or of the same case with another speed, is refused). Checkpoint n
// is complete when every part of the run has its file n; a resumed run continues from the
// newest complete one. After writing its file n a program deletes its own files older than the
// newest complete checkpoint, so the newest complete one is never deleted (whatever the order
// the parts are written in or killed at) and a folder holds at most a few per part.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "virtual_planter/coupling/coupled_case.hpp"
#include "virtual_planter/dem/binary_io.hpp"
#include "virtual_planter/metrics/metrics_recorder.hpp"

namespace vp::coupling {

// MBD steps between checkpoints; 0 when the case has no checkpoint_interval.
std::int64_t checkpoint_period(const CoupledCase& c);
// Whether a checkpoint is due with `completed` MBD steps done (see above).
bool checkpoint_due(const CoupledCase& c, std::int64_t completed);

// FNV-1a (binary_io.hpp) of the case text and the robot description: what a checkpoint must
// match to be resumed.
std::uint64_t run_key(const std::string& case_text, const std::string& urdf_text);

class CheckpointStore {
 public:
  // run_dir: the run's output folder; parts: every part of the run (see above). The folder
  // <run_dir>/checkpoints is made when the first checkpoint is written.
  CheckpointStore(const std::string& run_dir, std::vector<std::string> parts, std::uint64_t key);

  // A writer whose payload starts with the key; fill it, then write() it.
  dem::BinaryWriter writer() const;
  // Saves `part`'s checkpoint n, then deletes its files older than the newest complete
  // checkpoint. DemError when it cannot be written.
  void write(const std::string& part, std::int64_t n, const dem::BinaryWriter& w) const;

  // The newest complete checkpoint (every part has its file), nullopt when none.
  std::optional<std::int64_t> latest_complete() const;
  // `part`'s file n, the key checked: DemError for a missing, foreign, truncated or corrupt
  // file, or one of another case (its key). The reader stands after the key.
  dem::BinaryReader read(const std::string& part, std::int64_t n) const;
  // The newest complete checkpoint's reader for `part`; CouplingError naming the folder when
  // there is none ("nothing to resume").
  dem::BinaryReader read_latest(const std::string& part, std::int64_t* n = nullptr) const;

  std::string path(const std::string& part, std::int64_t n) const;
  const std::string& dir() const { return dir_; }

 private:
  // Checkpoint numbers of `part` on disk, ascending.
  std::vector<std::int64_t> steps_of(const std::string& part) const;

  std::string dir_;
  std::vector<std::string> parts_;
  std::uint64_t key_;
};

// The seed metrics' state (metrics_recorder.hpp) in a checkpoint.
void write_metrics_state(dem::BinaryWriter& w, const metrics::MetricsRecorder::State& s);
metrics::MetricsRecorder::State read_metrics_state(dem::BinaryReader& r);

}  // namespace vp::coupling
