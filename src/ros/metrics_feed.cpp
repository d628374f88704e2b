#include "virtual_planter/ros/metrics_feed.hpp"

#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2/exceptions.h>

#include <stdexcept>

#include "virtual_planter/coupling/coupled_run.hpp"
#include "virtual_planter/coupling/coupling_error.hpp"

namespace vp::ros_io {

FrameX frame_x(const tf2::BufferCore& tf, const std::string& frame, const ros::Time& stamp,
               bool latest) {
  // To tf2 a zero stamp asks for the newest transform; a message of the run's first instant
  // (the soil cloud at t = 0) precedes every transform of the run.
  if (!latest && stamp.isZero()) return {std::nullopt, true};
  const ros::Time at = latest ? ros::Time(0) : stamp;
  try {
    return {tf.lookupTransform("world", frame, at).transform.translation.x};
  } catch (const tf2::ExtrapolationException&) {
    // Into the future (not yet) or into the past (before the first): the newest one tells. The
    // listener's thread may have added the stamp's transforms between the two lookups, so once
    // the newest is past the stamp the stamp is looked up again: only then is a failure final.
    try {
      if (tf.lookupTransform("world", frame, ros::Time(0)).header.stamp <= stamp) return {};
      return {tf.lookupTransform("world", frame, at).transform.translation.x};
    } catch (const tf2::ExtrapolationException&) {
      return {std::nullopt, true};
    } catch (const tf2::TransformException&) {
    }
    return {};
  } catch (const tf2::TransformException&) {
    return {};
  }
}

std::vector<Eigen::Vector3f> cloud_points(const sensor_msgs::PointCloud2& m) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(m.width * m.height);
  sensor_msgs::PointCloud2ConstIterator<float> x(m, "x"), y(m, "y"), z(m, "z");
  for (; x != x.end(); ++x, ++y, ++z) out.emplace_back(*x, *y, *z);
  return out;
}

namespace {

const coupling::CoupledCase& with_seeds(const coupling::CoupledCase& c, const std::string& where) {
  if (!c.mbd.seed_meter)
    throw coupling::CouplingError(where +
                                  "/mbd/seed_meter: the case has no seed meter, so there are no "
                                  "seeds to follow");
  if (!c.mbd.settings.drive)
    throw coupling::CouplingError(where + "/mbd/drive: the case has no drive, so no forward speed");
  return c;
}

}  // namespace

MetricsFeed::MetricsFeed(const coupling::CoupledCase& c, const std::string& where)
    : settings_(with_seeds(c, where).metrics),
      target_(c.mbd.seed_meter->spacing),
      end_(static_cast<double>(coupling::step_count(c)) * c.mbd.settings.time_step),
      period_(1.0 / c.dem.seed_state_rate),
      recorder_(settings_, c.mbd.settings.drive->speed, target_, c.dem.bed.size.mean_radius,
                c.dem.bed.width, c.dem.cloud_stride) {}

std::optional<std::string> MetricsFeed::add_seed_states(
    const virtual_planter::SeedStates& m,
    const std::function<std::optional<double>(const std::string&)>& part_x) {
  std::optional<std::string> missing;
  const metrics::PartsX parts = m.seeds.empty()
                                    ? metrics::PartsX{}
                                    : metrics::parts_x(settings_, [&](const std::string& frame) {
                                        const std::optional<double> x = part_x(frame);
                                        if (!x && !missing) missing = frame;
                                        return x.value_or(0.0);
                                      });
  if (missing)
    return "no /tf world -> " + *missing + " at t = " + std::to_string(m.header.stamp.toSec()) +
           " s (before its first transform)";
  std::vector<metrics::SeedSample> samples;
  samples.reserve(m.seeds.size());
  for (const auto& s : m.seeds)
    samples.push_back(
        {s.id, s.shape, Eigen::Vector3d(s.pose.position.x, s.pose.position.y, s.pose.position.z)});
  try {
    recorder_.add_seeds(m.header.stamp.toSec(), parts, samples);
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

bool MetricsFeed::last(const ros::Time& stamp) const {
  return stamp.toSec() + period_ > end_ - 1e-9;
}

std::vector<metrics::FurrowProfile> MetricsFeed::add_cloud(const sensor_msgs::PointCloud2& m,
                                                           double furrower_x) {
  if (!recorder_.wants_cloud(furrower_x)) return {};
  return recorder_.add_cloud(m.header.stamp.toSec(), furrower_x, cloud_points(m));
}

metrics::MetricsReport MetricsFeed::finish() {
  recorder_.finish();
  return recorder_.report();
}

}  // namespace vp::ros_io
