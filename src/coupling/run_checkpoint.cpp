#include "virtual_planter/coupling/run_checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "virtual_planter/coupling/coupled_run.hpp"
#include "virtual_planter/coupling/coupling_error.hpp"

namespace fs = std::filesystem;

namespace vp::coupling {

namespace {

constexpr char kMagic[9] = "VPRUNCKP";
constexpr std::uint32_t kVersion = 2;  // 2: the furrow profiles' floor depth

}  // namespace

std::int64_t checkpoint_period(const CoupledCase& c) {
  if (!(c.checkpoint_interval > 0)) return 0;
  return std::max<std::int64_t>(1, std::llround(c.checkpoint_interval / c.mbd.settings.time_step));
}

bool checkpoint_due(const CoupledCase& c, std::int64_t completed) {
  const std::int64_t period = checkpoint_period(c);
  return period > 0 && completed > 0 && completed % period == 0 && completed < step_count(c);
}

std::uint64_t run_key(const std::string& case_text, const std::string& urdf_text) {
  const std::string both = case_text + '\0' + urdf_text;
  return dem::fnv1a(both.data(), both.size());
}

CheckpointStore::CheckpointStore(const std::string& run_dir, std::vector<std::string> parts,
                                 std::uint64_t key)
    : dir_((fs::path(run_dir) / "checkpoints").string()), parts_(std::move(parts)), key_(key) {}

std::string CheckpointStore::path(const std::string& part, std::int64_t n) const {
  char name[64];
  std::snprintf(name, sizeof name, "_%012lld.ckp", static_cast<long long>(n));
  return (fs::path(dir_) / (part + name)).string();
}

std::vector<std::int64_t> CheckpointStore::steps_of(const std::string& part) const {
  std::vector<std::int64_t> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::string prefix = part + "_";
    if (name.size() != prefix.size() + 16 || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - 4, 4, ".ckp") != 0)
      continue;
    const std::string digits = name.substr(prefix.size(), 12);
    if (digits.find_first_not_of("0123456789") == std::string::npos)
      out.push_back(std::stoll(digits));
  }
  std::sort(out.begin(), out.end());
  return out;
}

dem::BinaryWriter CheckpointStore::writer() const {
  dem::BinaryWriter w;
  w.put(key_);
  return w;
}

void CheckpointStore::write(const std::string& part, std::int64_t n,
                            const dem::BinaryWriter& w) const {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw CouplingError(dir_ + ": cannot make the checkpoint folder: " + ec.message());
  w.save(path(part, n), kMagic, kVersion);
  const std::optional<std::int64_t> complete = latest_complete();
  if (!complete) return;
  for (std::int64_t old : steps_of(part))
    if (old < *complete) fs::remove(path(part, old), ec);
}

std::optional<std::int64_t> CheckpointStore::latest_complete() const {
  if (parts_.empty()) return std::nullopt;
  std::vector<std::int64_t> common = steps_of(parts_[0]);
  for (std::size_t p = 1; p < parts_.size(); ++p) {
    const std::vector<std::int64_t> other = steps_of(parts_[p]);
    std::vector<std::int64_t> both;
    std::set_intersection(common.begin(), common.end(), other.begin(), other.end(),
                          std::back_inserter(both));
    common = std::move(both);
  }
  if (common.empty()) return std::nullopt;
  return common.back();
}

dem::BinaryReader CheckpointStore::read(const std::string& part, std::int64_t n) const {
  dem::BinaryReader r(path(part, n), kMagic, kVersion, "checkpoint");
  if (r.get<std::uint64_t>() != key_)
    r.fail(
        "it is a checkpoint of another run (the case, an override such as speed:= or "
        "shape:=, or the robot description differ); resume with the same inputs, or start "
        "afresh without resume");
  return r;
}

dem::BinaryReader CheckpointStore::read_latest(const std::string& part, std::int64_t* n) const {
  const std::optional<std::int64_t> latest = latest_complete();
  if (!latest) {
    std::string names;
    for (const auto& p : parts_) names += (names.empty() ? "" : ", ") + p;
    throw CouplingError(dir_ + ": nothing to resume: no complete checkpoint (one file of each " +
                        "of " + names + " for the same step); the run had not reached its " +
                        "first checkpoint, or checkpoint_interval is not set");
  }
  if (n) *n = *latest;
  return read(part, *latest);
}

void write_metrics_state(dem::BinaryWriter& w, const metrics::MetricsRecorder::State& s) {
  w.put<std::uint64_t>(s.tracker.tracks.size());
  for (const auto& [id, t] : s.tracker.tracks) {
    const metrics::SeedEvents& e = t.e;
    w.put(id);
    w.put(e.id);
    w.put_string(e.shape);
    w.put(e.reached);
    w.put(e.time);
    w.put(e.position);
    w.put(e.last_position);
    w.put(e.last_time);
    w.put<std::uint8_t>(e.ever_at_rest);
    w.put_string(e.incomplete);
    w.put(t.anchor);
    w.put(t.rest_since);
    w.put(t.reached_time);
    w.put(t.wheel_since);
  }
  w.put(s.tracker.last_time);
  w.put<std::uint8_t>(s.tracker.finished);
  w.put<std::uint64_t>(s.furrow.size());
  for (const metrics::FurrowProfile& f : s.furrow) {
    w.put(f.station);
    w.put(f.time);
    w.put_vector(f.section);
    for (double v : {f.depth, f.floor_depth, f.bottom_y, f.top_width, f.left_slope, f.right_slope})
      w.put(v);
    w.put<std::uint8_t>(f.valid);
    w.put_string(f.note);
  }
  std::vector<std::uint8_t> done(s.done.begin(), s.done.end());
  w.put_vector(done);
}

metrics::MetricsRecorder::State read_metrics_state(dem::BinaryReader& r) {
  metrics::MetricsRecorder::State s;
  const auto tracks = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < tracks; ++k) {
    const auto id = r.get<std::int64_t>();
    metrics::SeedEventTracker::Track t;
    metrics::SeedEvents& e = t.e;
    e.id = r.get<std::int64_t>();
    e.shape = r.get_string();
    e.reached = r.get<std::array<bool, 4>>();
    e.time = r.get<std::array<double, 4>>();
    e.position = r.get<std::array<Eigen::Vector3d, 4>>();
    e.last_position = r.get<Eigen::Vector3d>();
    e.last_time = r.get<double>();
    e.ever_at_rest = r.get<std::uint8_t>() != 0;
    e.incomplete = r.get_string();
    t.anchor = r.get<Eigen::Vector3d>();
    t.rest_since = r.get<double>();
    t.reached_time = r.get<double>();
    t.wheel_since = r.get<double>();
    s.tracker.tracks.emplace(id, std::move(t));
  }
  s.tracker.last_time = r.get<double>();
  s.tracker.finished = r.get<std::uint8_t>() != 0;
  const auto profiles = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < profiles; ++k) {
    metrics::FurrowProfile f;
    f.station = r.get<double>();
    f.time = r.get<double>();
    f.section = r.get_vector<metrics::SurfacePoint>();
    for (double* v :
         {&f.depth, &f.floor_depth, &f.bottom_y, &f.top_width, &f.left_slope, &f.right_slope})
      *v = r.get<double>();
    f.valid = r.get<std::uint8_t>() != 0;
    f.note = r.get_string();
    s.furrow.push_back(std::move(f));
  }
  const auto done = r.get_vector<std::uint8_t>();
  s.done.assign(done.begin(), done.end());
  return s;
}

}  // namespace vp::coupling
