#include "virtual_planter/coupling/coupled_case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "virtual_planter/dem/step_ratio.hpp"
#include "virtual_planter/sowing/seed_templates.hpp"

namespace vp::coupling {

namespace {

using config::ConfigNode;
using config::Dimension;
using config::Range;

std::string resolve_path(const ConfigNode& n, const std::string& key,
                         const std::string& package_root, const std::string& base_dir) {
  const std::string text = n.get_string(key);
  if (text.empty()) throw n.error(key, "is empty; give a file name");
  const std::string ours = "package://virtual_planter/";
  if (text.rfind(ours, 0) == 0) return package_root + "/" + text.substr(ours.size());
  if (text.rfind("package://", 0) == 0)
    throw n.error(key, "'" + text +
                           "' is in another package; use package://virtual_planter/, "
                           "an absolute path or a path relative to " +
                           base_dir);
  if (text[0] == '/') return text;
  return (std::filesystem::path(base_dir) / text).lexically_normal().string();
}

MbdCase load_mbd(const ConfigNode& n) {
  MbdCase c;
  c.settings = mbd::load_multibody_settings(n);
  c.contact_bodies = n.get_names("contact_bodies");
  if (c.contact_bodies.empty())
    throw n.error("contact_bodies", "is empty; list the links that touch the soil");
  std::set<std::string> seen;
  for (const auto& b : c.contact_bodies)
    if (!seen.insert(b).second) throw n.error("contact_bodies", "lists '" + b + "' twice");
  if (n.has("initial_joints")) {
    for (const ConfigNode& j : n.children("initial_joints")) {
      InitialJoint ij;
      ij.joint = j.get_string("joint");
      ij.position = mbd::read_joint_quantity(
          j, {"position", Dimension::kAngle, Dimension::kLength, Range::closed(-1e3, 1e3)},
          ij.units);
      if (j.has("velocity") && j.get_string("velocity") == "drive") {
        if (!c.settings.drive || c.settings.drive->joint != ij.joint)
          throw j.error("velocity", "is 'drive', but mbd.drive does not drive joint '" + ij.joint +
                                        "'; give a velocity, or name the drive's joint");
        ij.velocity = c.settings.drive->speed;
      } else if (j.has("velocity")) {
        ij.velocity = mbd::read_joint_quantity(j,
                                               {"velocity", Dimension::kAngularVelocity,
                                                Dimension::kVelocity, Range::closed(-1e3, 1e3)},
                                               ij.units);
      }
      c.initial_joints.push_back(ij);
    }
  }
  if (n.has("seed_meter")) {
    const ConfigNode m = n.child("seed_meter");
    MeterCase meter;
    meter.cells = int(m.get_int("cells", 1, 1000));
    meter.spacing = m.get_quantity("spacing", Dimension::kLength, Range::left_open(0.0, 10.0));
    meter.shape = m.get_string("shape");
    meter.release_link = m.get_string("release_link");
    const std::vector<double> point =
        m.get_quantity_list("release_point", Dimension::kLength, Range::closed(-10, 10), 3);
    meter.release_point = Eigen::Vector3d(point[0], point[1], point[2]);
    if (m.has("joint")) meter.joint = m.get_string("joint");
    if (m.has("seeds")) meter.max_seeds = m.get_int("seeds", 0, 1000000);
    if (!c.settings.drive)
      throw n.error("seed_meter", "needs a drive (the meter turns with the ground speed)");
    c.seed_meter = meter;
  }
  return c;
}

DemCase load_dem(const ConfigNode& n, const std::string& package_root,
                 const std::string& base_dir) {
  DemCase c;
  c.materials_file = resolve_path(n, "materials", package_root, base_dir);
  c.time_step = n.get_quantity("time_step", Dimension::kTime, Range::left_open(0.0, 1e-3));
  c.threads = int(n.get_int("threads", 1, 256));
  c.skin = n.get_quantity("skin", Dimension::kLength, Range::left_open(0.0, 0.1));
  c.domain_margin = n.get_quantity("domain_margin", Dimension::kLength, Range::closed(0.0, 100.0));
  // Not in the package by default: an installed package's share folder is no place to write.
  c.cache_dir = n.has("cache") ? resolve_path(n, "cache", package_root, base_dir)
                               : (std::filesystem::current_path() / "output/beds").string();
  const ConfigNode b = n.child("bed");
  const Range size = Range::left_open(0.0, 100.0);
  c.bed.length = b.get_quantity("length", Dimension::kLength, size);
  c.bed.width = b.get_quantity("width", Dimension::kLength, size);
  c.bed.depth = b.get_quantity("depth", Dimension::kLength, size);
  c.bed.size.mean_radius = b.get_quantity("radius", Dimension::kLength, Range::left_open(0, 1));
  c.bed.size.spread = b.get_number("radius_spread", Range::right_open(0.0, 1.0));
  c.bed_material = b.get_string("material");
  c.bed.seed = std::uint64_t(b.get_int("seed", 0, 2147483647L));
  c.bed.settle_time = b.get_quantity("settle_time", Dimension::kTime, Range::left_open(0, 100));
  c.bed.relax_time = b.get_quantity("relax_time", Dimension::kTime, Range::closed(0, 100));
  c.bed.threads = c.threads;
  c.wall_height = b.get_quantity("wall_height", Dimension::kLength, Range::closed(0.0, 100.0));
  std::set<std::string> seen;
  for (const ConfigNode& body : n.children("bodies")) {
    DemBody d{body.get_string("link"), body.get_string("material")};
    if (!seen.insert(d.link).second) throw n.error("bodies", "lists link '" + d.link + "' twice");
    c.bodies.push_back(d);
  }
  if (n.has("seeds")) c.seeds_file = resolve_path(n, "seeds", package_root, base_dir);
  if (n.has("seed_material")) {
    if (c.seeds_file.empty()) throw n.error("seed_material", "needs dem.seeds (the seed shapes)");
    c.seed_material = n.get_string("seed_material");
  }
  const ConfigNode o = n.child("output");
  c.seed_state_rate =
      o.get_quantity("seed_state_rate", Dimension::kFrequency, Range::left_open(0.0, 1e5));
  c.cloud_rate = o.get_quantity("cloud_rate", Dimension::kFrequency, Range::left_open(0.0, 1e5));
  c.cloud_stride = int(o.get_int("cloud_stride", 1, 1000000));
  if (o.has("surface_rate")) {
    c.surface_rate =
        o.get_quantity("surface_rate", Dimension::kFrequency, Range::left_open(0.0, 1e5));
    c.surface_cell = o.has("surface_cell") ? o.get_quantity("surface_cell", Dimension::kLength,
                                                            Range::left_open(0.0, 1.0))
                                           : 2.0 * c.bed.size.mean_radius;
  }
  if (n.has("pairs")) c.pairs = dem::read_pairs(n, "pairs");
  if (n.has("sleep")) {
    const ConfigNode z = n.child("sleep");
    dem::SleepSettings& s = c.sleep;
    s.enabled = true;
    s.distance = z.get_quantity("distance", Dimension::kLength, Range::left_open(0.0, 1.0));
    s.time = z.get_quantity("time", Dimension::kTime, Range::closed(0.0, 100.0));
    s.wake_distance =
        z.get_quantity("wake_distance", Dimension::kLength, Range::closed(0.0, 100.0));
    s.wake_speed = z.get_quantity("wake_speed", Dimension::kVelocity, Range::left_open(0.0, 10.0));
    s.check_interval = int(z.get_int("check_interval", 1, 1000000));
  }
  if (n.has("stream")) {
    if (!c.sleep.enabled)
      throw n.error("stream", "needs dem.sleep (only sleeping soil leaves the DEM)");
    const ConfigNode z = n.child("stream");
    StreamSettings& s = c.stream;
    s.enabled = true;
    s.ahead = z.get_quantity("ahead", Dimension::kLength, Range::closed(0.0, 100.0));
    s.behind = z.get_quantity("behind", Dimension::kLength, Range::closed(0.0, 100.0));
    s.slab = z.get_quantity("slab", Dimension::kLength, Range::left_open(0.0, 100.0));
  }
  if (n.has("guard")) {  // each key optional: the defaults of blow_up_guard.hpp
    const ConfigNode z = n.child("guard");
    dem::GuardSettings& g = c.guard;
    for (auto [key, value] :
         {std::pair{"max_speed", &g.max_speed}, std::pair{"max_rms_speed", &g.max_rms_speed},
          std::pair{"max_body_speed", &g.max_body_speed}})
      if (z.has(key))
        *value = z.get_quantity(key, Dimension::kVelocity, Range::left_open(0.0, 1e4));
    if (z.has("max_overlap"))
      g.max_overlap = z.get_number("max_overlap", Range::left_open(0.0, 1.0));
  }
  return c;
}

}  // namespace

CoupledCase load_case(const ConfigNode& root, const std::string& package_root,
                      const std::string& base_dir) {
  CoupledCase c;
  c.urdf_file = resolve_path(root, "urdf", package_root, base_dir);
  c.mbd = load_mbd(root.child("mbd"));
  if (!root.has("travel") && !root.has("duration"))
    throw root.error("duration", "is missing (or give travel: the distance driven)");
  if (root.has("travel")) {
    const double travel =
        root.get_quantity("travel", Dimension::kLength, Range::left_open(0.0, 1000.0));
    if (!c.mbd.settings.drive || !(c.mbd.settings.drive->speed > 0))
      throw root.error("travel",
                       "needs mbd.drive with a speed above 0 (duration = travel / speed)");
    c.duration = travel / c.mbd.settings.drive->speed;
    if (!(c.duration <= 1000.0))
      throw root.error("travel",
                       "at the drive's speed lasts over 1000 s; drive faster or less far");
  }
  if (root.has("duration"))  // beside travel too: the launch's duration:= wins
    c.duration = root.get_quantity("duration", Dimension::kTime, Range::left_open(0.0, 1000.0));
  if (root.has("checkpoint_interval"))
    c.checkpoint_interval =
        root.get_quantity("checkpoint_interval", Dimension::kTime, Range::left_open(0.0, 1000.0));
  c.dem = load_dem(root.child("dem"), package_root, base_dir);
  if (root.has("metrics")) c.metrics = metrics::load_metrics_settings(root.child("metrics"));
  c.dem.requested_time_step = c.dem.time_step;
  try {
    c.dem.steps_per_mbd_step =
        dem::dem_steps_per_mbd_step(c.mbd.settings.time_step, c.dem.time_step);
  } catch (const std::invalid_argument& e) {
    throw root.error("dem.time_step", e.what());
  }
  c.dem.time_step = c.mbd.settings.time_step / c.dem.steps_per_mbd_step;
  if (c.mbd.seed_meter) {  // the shapes it releases, in turn: one, or "mix" (every shape)
    MeterCase& m = *c.mbd.seed_meter;
    if (m.shape != "mix") {
      m.shapes = {m.shape};
    } else {
      if (c.dem.seeds_file.empty())
        throw root.error("mbd.seed_meter.shape", "'mix' needs dem.seeds (the shapes to mix)");
      for (const auto& t : sowing::load_seed_templates_file(c.dem.seeds_file))
        m.shapes.push_back(t.shape);
    }
  }
  const std::set<std::string> contact(c.mbd.contact_bodies.begin(), c.mbd.contact_bodies.end());
  std::set<std::string> meshed;
  for (const DemBody& b : c.dem.bodies) meshed.insert(b.link);
  for (const auto& name : contact)
    if (!meshed.count(name))
      throw root.error("dem.bodies",
                       "has no entry for contact body '" + name + "' of mbd.contact_bodies");
  for (const auto& name : meshed)
    if (!contact.count(name))
      throw root.error("mbd.contact_bodies",
                       "does not list '" + name + "', which dem.bodies meshes");
  root.check_all_used();
  return c;
}

CoupledCase load_case_file(const std::string& path, const std::string& package_root) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return load_case(ConfigNode::load_file(path), package_root, dir.empty() ? "." : dir);
}

std::int64_t step_count(const CoupledCase& c) {
  return std::max<std::int64_t>(1, std::llround(c.duration / c.mbd.settings.time_step));
}

std::string time_step_line(const CoupledCase& c) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "DEM time step %.5g s = MBD step %.5g s / %d (requested %.5g s)",
                c.dem.time_step, c.mbd.settings.time_step, c.dem.steps_per_mbd_step,
                c.dem.requested_time_step);
  return buf;
}

}  // namespace vp::coupling
