#include "virtual_planter/metrics/seed_events.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

namespace vp::metrics {

namespace {

constexpr double kTimeEps = 1e-9;  // s, round-off of sample times
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

SeedEventTracker::SeedEventTracker(const EventSettings& settings) : settings_(settings) {}

void SeedEventTracker::add(double time, const PartsX& parts, const std::vector<SeedSample>& seeds) {
  if (!std::isfinite(time) || !std::isfinite(parts.discs) || !std::isfinite(parts.press_wheel))
    throw std::invalid_argument(
        "seed events: a non-finite time or part position at t = " + std::to_string(time) + " s");
  if (time <= last_time_)
    throw std::invalid_argument("seed events: sample at t = " + std::to_string(time) +
                                " s is not after the previous one (" + std::to_string(last_time_) +
                                " s): samples out of order");
  std::set<std::int64_t> ids;
  for (const SeedSample& s : seeds) {
    if (!ids.insert(s.id).second)
      throw std::invalid_argument("seed events: seed " + std::to_string(s.id) +
                                  " appears twice in the sample at t = " + std::to_string(time) +
                                  " s");
    if (!s.position.allFinite())
      throw std::invalid_argument("seed events: seed " + std::to_string(s.id) +
                                  " has a non-finite position at t = " + std::to_string(time) +
                                  " s");
  }
  last_time_ = time;
  const EventSettings& c = settings_;
  for (const SeedSample& s : seeds) {
    auto [it, fresh] = tracks_.try_emplace(s.id);
    Track& tr = it->second;
    SeedEvents& e = tr.e;
    if (fresh) {
      e.id = s.id;
      e.shape = s.shape;
      tr.anchor = s.position;
      tr.rest_since = time;
    }
    e.last_position = s.position;
    e.last_time = time;
    if ((s.position - tr.anchor).norm() > c.rest_distance) {
      tr.anchor = s.position;
      tr.rest_since = time;
    }
    // At rest counting only the samples from `from` on.
    auto at_rest = [&](double from) {
      return time - std::max(tr.rest_since, from) >= c.rest_time - kTimeEps;
    };
    auto mark = [&](Event ev) {
      e.reached[ev] = true;
      e.time[ev] = time;
      e.position[ev] = s.position;
    };
    const double x = s.position.x();
    const bool resting = at_rest(-kInf);
    if (resting) e.ever_at_rest = true;
    if (tr.reached_time == kInf && parts.discs - c.discs_reach >= x) tr.reached_time = time;
    if (!e.reached[kT1] && resting && tr.rest_since < tr.reached_time) mark(kT1);
    if (!e.reached[kT2] && parts.discs - c.discs_passed >= x) mark(kT2);
    if (e.reached[kT2] && !e.reached[kT3] && at_rest(e.time[kT2])) mark(kT3);
    if (tr.wheel_since == kInf && parts.press_wheel - c.press_wheel_passed >= x)
      tr.wheel_since = time;
    if (!e.reached[kT4] && at_rest(tr.wheel_since)) mark(kT4);
  }
}

void SeedEventTracker::finish() {
  finished_ = true;
}

std::vector<SeedEvents> SeedEventTracker::seeds() const {
  std::vector<SeedEvents> out;
  for (const auto& [id, tr] : tracks_) {
    SeedEvents e = tr.e;
    std::string why;
    auto add = [&why](const std::string& s) { why += (why.empty() ? "" : "; ") + s; };
    if (!e.reached[kT1])
      add(tr.reached_time < kInf ? "t1 missing: the discs reached it before it came to rest"
                                 : "t1 missing: not at rest yet");
    if (!e.reached[kT2]) add("t2 missing: the discs have not passed it");
    if (e.reached[kT2] && !e.reached[kT3]) add("t3 missing: not at rest since it was covered");
    if (!e.reached[kT4])
      add(tr.wheel_since == kInf ? "t4 missing: the press wheel has not passed it"
                                 : "t4 missing: not at rest since the press wheel passed");
    if (!why.empty() && finished_)
      why += " (the run ended at t = " + std::to_string(last_time_) + " s)";
    e.incomplete = why;
    out.push_back(e);
  }
  return out;
}

}  // namespace vp::metrics
