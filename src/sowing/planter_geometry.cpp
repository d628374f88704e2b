#include "virtual_planter/sowing/planter_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace vp::sowing {

using config::ConfigNode;
using config::Dimension;
using config::Range;

namespace {

// Reports a problem with `key` of the section `section` ("" for planter: itself) and throws.
using Fail = std::function<void(const std::string& section, const std::string& key,
                                const std::string& problem)>;

std::string mm(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v * 1e3 << " mm";
  return s.str();
}

// A rigid planar transform in the x-z plane: rotation by `pitch` about +y, then translation.
// R_y(t) (x, z) = (x cos t + z sin t, -x sin t + z cos t).
struct Pose2 {
  Eigen::Vector2d p{0.0, 0.0};
  double pitch = 0.0;

  Eigen::Vector2d rotate(const Eigen::Vector2d& v) const {
    const double c = std::cos(pitch), s = std::sin(pitch);
    return {v.x() * c + v.y() * s, -v.x() * s + v.y() * c};
  }
  Eigen::Vector2d apply(const Eigen::Vector2d& v) const { return p + rotate(v); }
  Pose2 then(const Eigen::Vector2d& offset, double child_pitch) const {
    return {apply(offset), pitch + child_pitch};
  }
};

Eigen::Vector2d xz(const Eigen::Vector3d& v) {
  return {v.x(), v.z()};
}

// An oriented rectangle in x-z: centre, unit axes and half extents.
struct Rect2 {
  Eigen::Vector2d c;
  Eigen::Vector2d a0, a1;
  double h0 = 0.0, h1 = 0.0;
};

// The box x in [x0, x1], z in [z0, z1] of a frame placed at `pose`.
Rect2 rect_in(const Pose2& pose, double x0, double x1, double z0, double z1) {
  Rect2 r;
  r.c = pose.apply({0.5 * (x0 + x1), 0.5 * (z0 + z1)});
  r.a0 = pose.rotate({1.0, 0.0});
  r.a1 = pose.rotate({0.0, 1.0});
  r.h0 = 0.5 * (x1 - x0);
  r.h1 = 0.5 * (z1 - z0);
  return r;
}

// Separating-axis test of two oriented rectangles.
bool overlap(const Rect2& a, const Rect2& b) {
  for (const Eigen::Vector2d& ax : {a.a0, a.a1, b.a0, b.a1}) {
    const double ra = a.h0 * std::abs(a.a0.dot(ax)) + a.h1 * std::abs(a.a1.dot(ax));
    const double rb = b.h0 * std::abs(b.a0.dot(ax)) + b.h1 * std::abs(b.a1.dot(ax));
    if (std::abs((b.c - a.c).dot(ax)) > ra + rb) return false;
  }
  return true;
}

// Distance from point p to the rectangle (0 inside).
double distance(const Rect2& r, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - r.c;
  const double u = std::max(std::abs(d.dot(r.a0)) - r.h0, 0.0);
  const double v = std::max(std::abs(d.dot(r.a1)) - r.h1, 0.0);
  return std::hypot(u, v);
}

double lowest_z(const Rect2& r) {
  return r.c.y() - r.h0 * std::abs(r.a0.y()) - r.h1 * std::abs(r.a1.y());
}

// Root of A cos q + B sin q = C of smallest |q|; false when none exists.
bool solve_pitch(double a, double b, double c, double& q) {
  const double r = std::hypot(a, b);
  if (r == 0.0 || std::abs(c) > r) return false;
  const double phi = std::atan2(b, a), delta = std::acos(c / r);
  auto wrap = [](double x) { return std::remainder(x, 2.0 * M_PI); };
  const double q1 = wrap(phi - delta), q2 = wrap(phi + delta);
  q = std::abs(q1) <= std::abs(q2) ? q1 : q2;
  return true;
}

// Half extents of a thin disc (radius r, thickness t) whose frame is Rz(yaw) Rx(roll) in a level
// frame: the circle is r (cos f u + sin f v), u = (cos y, sin y, 0), v = (sin y sin r, -cos y
// sin r, cos r), axle n = (-sin y cos r, cos y cos r, sin r); extent along e = r |(u.e, v.e)|
// + t/2 |n.e|.
Eigen::Vector3d disc_half_extents(double radius, double thickness, double yaw, double roll) {
  const double cy = std::cos(yaw), sy = std::sin(yaw), cr = std::cos(roll), sr = std::sin(roll);
  return {radius * std::hypot(cy, sy * sr) + 0.5 * thickness * std::abs(sy * cr),
          radius * std::hypot(sy, cy * sr) + 0.5 * thickness * std::abs(cy * cr),
          radius * cr + 0.5 * thickness * std::abs(sr)};
}

// Clearance left between parts that must not touch, m.
constexpr double kClearance = 0.005;

PlanterLayout compute_layout(const PlanterGeometry& g, const Fail& fail) {
  PlanterLayout l;
  const FurrowerGeometry& f = g.furrower;
  const TractionFrameGeometry& tf = g.traction_frame;

  // ---- plain consistency of single parts ----
  if (g.sowing_depth >= f.share_height)
    fail("", "sowing_depth",
         mm(g.sowing_depth) + " is not less than the share height furrower.share_height " +
             mm(f.share_height) + "; the whole share would be buried");
  if (f.tip_width >= f.share_width)
    fail("furrower", "tip_width",
         mm(f.tip_width) + " must be less than share_width " + mm(f.share_width));
  l.prong_top_z = f.tip_height + f.prong_length * std::tan(f.entry_angle);
  if (l.prong_top_z >= f.share_height)
    fail("furrower", "prong_length",
         "the prong face (entry angle) reaches z = " + mm(l.prong_top_z) +
             ", not below share_height " + mm(f.share_height));
  l.oblique_end_u =
      f.prong_length + (f.share_height - l.prong_top_z) / std::tan(f.oblique_cut_angle);
  const double flat_start = std::max(l.oblique_end_u, f.side_length);
  if (flat_start + f.shank_length + 2.0 * kClearance > f.share_length)
    fail("furrower", "share_length",
         mm(f.share_length) + " leaves no flat top for the shank: the oblique cut edge ends " +
             mm(l.oblique_end_u) + " and the curved sides " + mm(f.side_length) +
             " behind the tip, and shank_length is " + mm(f.shank_length));
  if (f.share_length * std::tan(f.clearance_angle) >= 0.5 * f.share_height)
    fail("furrower", "clearance_angle",
         "the sole rises more than half the share height over share_length");
  const double shank_centre = 0.5 * (flat_start + f.share_length);
  l.shank_front_u = shank_centre - 0.5 * f.shank_length;
  l.shank_rear_u = shank_centre + 0.5 * f.shank_length;

  // ---- hanger lower limit from the working depth ----
  l.hanger_pivot = {tf.hanger_x, 0.0, tf.hanger_z};
  if (tf.hanger_x > -0.5 * tf.box.length)
    fail("traction_frame", "hanger_x",
         mm(tf.hanger_x) + " lies inside the traction frame (rear face at " +
             mm(-0.5 * tf.box.length) + "); the front beam would cut it");
  const double pivot_z = tf.height + tf.hanger_z;
  double q_lo = 0.0;
  if (!solve_pitch(f.mount_z, -f.mount_x, -g.sowing_depth - pivot_z, q_lo))
    fail("furrower", "mount_z",
         "the share tip (mount_x, mount_z) cannot reach z = -sowing_depth from the hanger pivot "
         "at height " +
             mm(pivot_z) + " for any hanger angle");
  if (std::abs(q_lo) > 30.0 * kDeg)
    fail("furrower", "mount_z",
         "the hanger would rest at " + std::to_string(q_lo / kDeg) +
             " deg to reach the sowing depth; mount the share so that |angle| <= 30 deg");
  l.hanger_lower = q_lo;
  l.hanger_upper = q_lo + g.hanger_travel;
  l.mount_pitch = -q_lo;

  const Pose2 tf_pose{{0.0, tf.height}, 0.0};
  const Pose2 fb_pose = tf_pose.then({tf.hanger_x, tf.hanger_z}, q_lo);
  const Pose2 share_pose = fb_pose.then({f.mount_x, f.mount_z}, -q_lo);
  l.rear_beam_mount = {-g.front_beam.length, 0.0, 0.0};
  const Pose2 rb_pose = fb_pose.then({-g.front_beam.length, 0.0}, 0.0);

  // Shank top: the front beam's underside above the shank's centre, in the share frame.
  l.shank_top_z =
      (-g.front_beam.height - f.mount_z + shank_centre * std::sin(q_lo)) / std::cos(q_lo);
  if (l.shank_top_z < f.share_height + 0.01)
    fail("furrower", "mount_z",
         "the share top is less than 10 mm below the front beam's underside (shank " +
             mm(l.shank_top_z - f.share_height) + ")");

  // ---- beams above the soil ----
  const Rect2 tf_rect = rect_in(tf_pose, -0.5 * tf.box.length, 0.5 * tf.box.length,
                                -0.5 * tf.box.height, 0.5 * tf.box.height);
  const Rect2 fb_rect = rect_in(fb_pose, -g.front_beam.length, 0.0, -g.front_beam.height, 0.0);
  const Rect2 rb_rect = rect_in(rb_pose, -g.rear_beam.length, 0.0, -g.rear_beam.height, 0.0);
  for (const Rect2* r : {&tf_rect, &fb_rect, &rb_rect})
    if (lowest_z(*r) <= 0.0)
      fail("traction_frame", "origin_height",
           mm(tf.height) +
               " puts a beam or the frame into the soil in the working pose (lowest "
               "point z = " +
               mm(lowest_z(*r)) + ")");

  // ---- meter ----
  const MeterGeometry& m = g.meter;
  if (m.mount_x + 0.5 * m.housing.length > 0.0 ||
      m.mount_x - 0.5 * m.housing.length < -g.front_beam.length)
    fail("meter", "mount_x",
         "the housing overhangs the front beam (x in [" + mm(-g.front_beam.length) + ", 0])");
  if (m.shaft_height - 0.5 * m.wheel_diameter < kClearance)
    fail("meter", "wheel_diameter",
         mm(m.wheel_diameter) + " makes the metering wheel cut the front beam (shaft_height " +
             mm(m.shaft_height) + ")");
  l.meter_mount = {m.mount_x, 0.0, 0.0};
  l.meter_shaft = {0.0, 0.5 * m.housing.width + m.wheel_gap + 0.5 * m.wheel_thickness,
                   m.shaft_height};

  // ---- coverer: discs at the working depth ----
  const CovererGeometry& c = g.coverer;
  if (c.pivot_x > 0.0 || c.pivot_x < -g.front_beam.length)
    fail("coverer", "pivot_x",
         "must lie on the front beam, x in [" + mm(-g.front_beam.length) + ", 0]");
  if (c.lower_limit >= 0.0 || c.upper_limit <= 0.0)
    fail("coverer", "joint_range", "must contain 0 (the working pose) strictly inside");
  l.coverer_pivot = {c.pivot_x, 0.0, -g.front_beam.height};
  l.disc_yaw = 0.5 * c.opening_angle;
  const double r_disc = 0.5 * c.disc_diameter;
  const Eigen::Vector3d disc_half =
      disc_half_extents(r_disc, c.disc_thickness, l.disc_yaw, c.tilt_angle);
  const Pose2 cov_pose = fb_pose.then(xz(l.coverer_pivot), -q_lo);
  const double disc_centre_z = -c.working_depth + disc_half.z();
  const double cov_sin = (cov_pose.p.y() - disc_centre_z) / c.linkage_length;
  if (cov_sin <= 0.0 || cov_sin >= 1.0)
    fail("coverer", "linkage_length",
         mm(c.linkage_length) + " cannot put the disc centres at z = " + mm(disc_centre_z) +
             " (working depth) from the pivot at z = " + mm(cov_pose.p.y()) +
             " with the linkage pointing rearward and down");
  l.coverer_angle = std::asin(cov_sin);
  l.coverer_hub = {-c.linkage_length * std::cos(l.coverer_angle), 0.0, -c.linkage_length * cov_sin};
  l.left_disc_center = l.coverer_hub + Eigen::Vector3d(0.0, 0.5 * c.disc_spacing, 0.0);
  l.right_disc_center = l.coverer_hub - Eigen::Vector3d(0.0, 0.5 * c.disc_spacing, 0.0);
  const double disc_inner_y = 0.5 * c.disc_spacing - disc_half.y();
  if (disc_inner_y < 0.5 * c.linkage_width + kClearance)
    fail("coverer", "disc_spacing",
         mm(c.disc_spacing) + " brings each disc's inner edge to " + mm(disc_inner_y) +
             " from the centre line: the discs would cut each other or the linkage (half width " +
             mm(0.5 * c.linkage_width) + " plus " + mm(kClearance) + " clearance)");

  // ---- press wheel on the soil ----
  const PressWheelGeometry& p = g.press_wheel;
  if (p.pivot_x > 0.0 || p.pivot_x < -g.rear_beam.length)
    fail("press_wheel", "pivot_x",
         "must lie on the rear beam, x in [" + mm(-g.rear_beam.length) + ", 0]");
  if (p.lower_limit >= 0.0 || p.upper_limit <= 0.0)
    fail("press_wheel", "joint_range", "must contain 0 (the working pose) strictly inside");
  if (2.0 * p.rim_thickness >= std::min(p.width, 0.5 * p.diameter))
    fail("press_wheel", "rim_thickness",
         mm(p.rim_thickness) + " must be under half the width " + mm(p.width) +
             " and a quarter of the diameter " + mm(p.diameter) + " (the wheel is a drum)");
  if (0.5 * p.diameter + kClearance > p.arm_length)
    fail("press_wheel", "diameter",
         mm(p.diameter) + " is larger than twice arm_length " + mm(p.arm_length) + " (less " +
             mm(2.0 * kClearance) +
             " clearance): the press wheel would cut the rear beam at its pivot");
  l.press_arm_pivot = {p.pivot_x, 0.0, -g.rear_beam.height};
  const Pose2 arm_pose = rb_pose.then(xz(l.press_arm_pivot), -q_lo);
  const double r_wheel = 0.5 * p.diameter;
  const double wheel_centre_z = -p.sinkage + r_wheel;
  const double arm_sin = (arm_pose.p.y() - wheel_centre_z) / p.arm_length;
  if (arm_sin <= 0.0 || arm_sin >= 1.0)
    fail("press_wheel", "arm_length",
         mm(p.arm_length) + " cannot put the wheel axle at z = " + mm(wheel_centre_z) +
             " from the pivot at z = " + mm(arm_pose.p.y()) +
             " with the arm pointing rearward "
             "and down");
  l.press_arm_angle = std::asin(arm_sin);
  l.press_wheel_center = {-p.arm_length * std::cos(l.press_arm_angle), 0.0,
                          -p.arm_length * arm_sin};

  // ---- intersections in the working pose (x-z silhouettes, conservative) ----
  const Eigen::Vector2d wheel_c = arm_pose.apply(xz(l.press_wheel_center));
  for (const Rect2* r : {&rb_rect, &fb_rect})
    if (distance(*r, wheel_c) < r_wheel + kClearance)
      fail("press_wheel", "diameter",
           mm(p.diameter) + " makes the press wheel cut the " +
               (r == &rb_rect ? std::string("rear") : std::string("front")) + " beam (arm_length " +
               mm(p.arm_length) + ": the wheel must stay " + mm(kClearance) +
               " clear of the beam it hangs from; D < 2 arm_length at least)");
  const Rect2 wheel_rect{wheel_c, {1.0, 0.0}, {0.0, 1.0}, r_wheel, r_wheel};
  const Rect2 share_rect = rect_in(share_pose, -f.share_length, 0.0, 0.0, f.share_height);
  const Eigen::Vector2d disc_c = cov_pose.apply(xz(l.coverer_hub));
  const Rect2 disc_rect{disc_c, {1.0, 0.0}, {0.0, 1.0}, disc_half.x(), disc_half.z()};
  const double room_front = share_rect.c.x() - share_rect.h0;  // share's rear end, world x
  const double room_rear = wheel_c.x() + r_wheel;              // press wheel's front, world x
  const std::string room = "the room between the furrower's rear end (x = " + mm(room_front) +
                           ") and the press wheel's front (x = " + mm(room_rear) + ") is " +
                           mm(room_front - room_rear) + "; the discs span " +
                           mm(2.0 * disc_half.x()) + " along x at x = " + mm(disc_c.x());
  if (overlap(disc_rect, share_rect) || overlap(disc_rect, wheel_rect) ||
      disc_c.x() + disc_half.x() > room_front || disc_c.x() - disc_half.x() < room_rear)
    fail("coverer", "disc_diameter", mm(c.disc_diameter) + " does not fit: " + room);
  if (overlap(disc_rect, fb_rect) || overlap(disc_rect, rb_rect))
    fail("coverer", "disc_diameter",
         mm(c.disc_diameter) +
             " makes the discs cut a beam (disc top z = " + mm(disc_c.y() + disc_half.z()) + ")");
  if (overlap(wheel_rect, share_rect))
    fail("press_wheel", "arm_length", "puts the press wheel into the furrower");

  // ---- coverer link: the four-bar's coupler from the disc hub to the press-wheel arm ----
  const CovererLinkGeometry& k = g.coverer_link;
  if (k.arm_pin > p.arm_length)
    fail("coverer_link", "arm_pin",
         mm(k.arm_pin) + " is off the press-wheel arm (arm_length " + mm(p.arm_length) + ")");
  l.arm_pin = (k.arm_pin / p.arm_length) * l.press_wheel_center;
  const Eigen::Vector2d pin_arm = arm_pose.apply(xz(l.arm_pin));
  const Eigen::Vector2d d = pin_arm - disc_c;
  l.coverer_link_length = d.norm();
  l.coverer_link_pitch = std::atan2(d.y(), -d.x());
  const Eigen::Vector2d along = d / l.coverer_link_length;
  // sin of the angle between the link and a crank (pivot -> pin): 0 at a toggle position.
  auto transmission = [&along](const Eigen::Vector2d& crank) {
    return std::abs(along.x() * crank.y() - along.y() * crank.x()) / crank.norm();
  };
  const double toggle = std::sin(15.0 * kDeg);
  if (transmission(disc_c - cov_pose.p) < toggle || transmission(pin_arm - arm_pose.p) < toggle)
    fail("coverer_link", "arm_pin",
         mm(k.arm_pin) + " puts the coverer link within 15 deg of the line of the coverer " +
             "linkage or of the arm: the four-bar would be near a toggle position");
  if (0.5 * k.width + kClearance > disc_inner_y)
    fail("coverer_link", "width",
         mm(k.width) + " does not fit between the discs (inner edges " + mm(disc_inner_y) +
             " from the centre line, less " + mm(kClearance) + " clearance)");
  const Rect2 link_rect{0.5 * (disc_c + pin_arm),
                        along,
                        {-along.y(), along.x()},
                        0.5 * l.coverer_link_length,
                        0.5 * k.height};
  if (overlap(link_rect, rb_rect) || overlap(link_rect, fb_rect))
    fail("coverer_link", "arm_pin", mm(k.arm_pin) + " makes the coverer link cut a beam");
  // Distance from the wheel's centre to the link's axis segment.
  const double t = std::clamp((wheel_c - disc_c).dot(along), 0.0, l.coverer_link_length);
  if ((disc_c + t * along - wheel_c).norm() < r_wheel + 0.5 * k.height + kClearance)
    fail("coverer_link", "arm_pin",
         mm(k.arm_pin) + " makes the coverer link cut the press wheel (it must pass " +
             mm(kClearance) + " clear of the wheel's rim)");

  // ---- seed tube: behind the share and the shank, below the beam ----
  const SeedTubeGeometry& st = g.seed_tube;
  if (st.outlet_height >= f.share_height)
    fail("seed_tube", "outlet_height",
         mm(st.outlet_height) + " must be below the share's top (share_height " +
             mm(f.share_height) + ")");
  if (st.inlet_height <= f.share_height || st.inlet_height >= l.shank_top_z)
    fail("seed_tube", "inlet_height",
         mm(st.inlet_height) + " must lie between the share's top " + mm(f.share_height) +
             " and the front beam's underside " + mm(l.shank_top_z) + " (share frame)");
  // Horizontal half-extent of the tube's cross-section (its axis leans by atan(du / dz)).
  const double du = st.outlet_u - st.inlet_u, dz = st.inlet_height - st.outlet_height;
  const double half = (0.5 * st.inner_diameter + st.wall) * std::hypot(du, dz) / dz;
  const double u_at_top = st.outlet_u - du * (f.share_height - st.outlet_height) / dz;
  if (std::min(u_at_top, st.outlet_u) - half < f.share_length + kClearance)
    fail("seed_tube", "outlet_u",
         "the tube (outer half-width " + mm(half) + ") would cut the share: below its top it " +
             "must stay behind share_length " + mm(f.share_length));
  if (std::min(st.inlet_u, u_at_top) - half < l.shank_rear_u + kClearance)
    fail("seed_tube", "inlet_u",
         "the tube (outer half-width " + mm(half) + ") would cut the shank, whose rear is " +
             mm(l.shank_rear_u) + " behind the tip");
  return l;
}

// ---- YAML reading ----

const Range kLength = Range::left_open(0.0, 5.0);  // (0, 5 m]
const Range kSmall = Range::left_open(0.0, 1.0);   // (0, 1 m]
const Range kOffset = Range::closed(-5.0, 5.0);    // signed position, m

double length(const ConfigNode& n, const std::string& key, const Range& r = kSmall) {
  return n.get_quantity(key, Dimension::kLength, r);
}
double angle(const ConfigNode& n, const std::string& key, const Range& r) {
  return n.get_quantity(key, Dimension::kAngle, r);
}
int segments(const ConfigNode& n, const std::string& key) {
  return static_cast<int>(n.get_int(key, 8, 1024));
}

BoxSize read_box(const ConfigNode& n, const Range& r = kLength) {
  return {length(n, "length", r), length(n, "width", kSmall), length(n, "height", kSmall)};
}

PlanterGeometry read_geometry(const ConfigNode& pl) {
  PlanterGeometry g;
  g.density = pl.get_quantity("density", Dimension::kDensity, Range::closed(1000.0, 20000.0));
  g.sowing_depth = length(pl, "sowing_depth", Range::left_open(0.0, 0.2));

  const ConfigNode tf = pl.child("traction_frame");
  g.traction_frame.height = length(tf, "origin_height", Range::left_open(0.0, 2.0));
  g.traction_frame.box = read_box(tf);
  g.traction_frame.hanger_x = length(tf, "hanger_x", kOffset);
  g.traction_frame.hanger_z = length(tf, "hanger_z", kOffset);

  g.hanger_travel = angle(pl.child("hanger"), "travel", Range::left_open(0.0, 60.0 * kDeg));
  g.front_beam = read_box(pl.child("front_beam"));

  const ConfigNode f = pl.child("furrower");
  FurrowerGeometry& fg = g.furrower;
  fg.mount_x = length(f, "mount_x", kOffset);
  fg.mount_z = length(f, "mount_z", kOffset);
  fg.entry_angle = angle(f, "entry_angle", Range::closed(5.0 * kDeg, 60.0 * kDeg));
  fg.clearance_angle = angle(f, "clearance_angle", Range::closed(0.0, 20.0 * kDeg));
  fg.oblique_cut_angle = angle(f, "oblique_cut_angle", Range::closed(30.0 * kDeg, 90.0 * kDeg));
  fg.share_height = length(f, "share_height", Range::closed(0.02, 0.5));
  fg.share_width = length(f, "share_width", Range::closed(0.02, 0.5));
  fg.share_length = length(f, "share_length", Range::closed(0.05, 1.0));
  fg.prong_length = length(f, "prong_length", Range::left_open(0.0, 0.5));
  fg.tip_width = length(f, "tip_width", Range::closed(0.001, 0.1));
  fg.tip_height = length(f, "tip_height", Range::closed(0.001, 0.1));
  fg.side_length = length(f, "side_length", Range::left_open(0.0, 0.5));
  fg.side_segments = segments(f, "side_segments");
  fg.shank_length = length(f, "shank_length", Range::closed(0.005, 0.5));
  fg.shank_thickness = length(f, "shank_thickness", Range::closed(0.002, 0.1));
  if (fg.shank_thickness >= fg.share_width)
    throw f.error("shank_thickness", "must be less than share_width");

  const ConfigNode m = pl.child("meter");
  MeterGeometry& mg = g.meter;
  mg.mount_x = length(m, "mount_x", kOffset);
  mg.housing = {length(m, "housing_length"), length(m, "housing_width"),
                length(m, "housing_height")};
  mg.shaft_height = length(m, "shaft_height");
  mg.wheel_diameter = length(m, "wheel_diameter", Range::closed(0.02, 0.5));
  mg.wheel_thickness = length(m, "wheel_thickness", Range::closed(0.001, 0.1));
  mg.wheel_gap = length(m, "wheel_gap", Range::closed(0.0, 0.1));
  mg.wheel_segments = segments(m, "wheel_segments");

  g.rear_beam = read_box(pl.child("rear_beam"));

  const ConfigNode c = pl.child("coverer");
  CovererGeometry& cg = g.coverer;
  cg.pivot_x = length(c, "pivot_x", kOffset);
  cg.linkage_length = length(c, "linkage_length");
  cg.linkage_width = length(c, "linkage_width", Range::closed(0.002, 0.2));
  cg.linkage_height = length(c, "linkage_height", Range::closed(0.002, 0.2));
  const auto cr = c.get_quantity_list("joint_range", Dimension::kAngle,
                                      Range::closed(-90.0 * kDeg, 90.0 * kDeg), 2);
  cg.lower_limit = cr[0];
  cg.upper_limit = cr[1];
  cg.disc_diameter = length(c, "disc_diameter", Range::closed(0.05, 1.0));
  cg.disc_thickness = length(c, "disc_thickness", Range::closed(0.001, 0.05));
  cg.opening_angle = angle(c, "opening_angle", Range::closed(0.0, 90.0 * kDeg));
  cg.tilt_angle = angle(c, "tilt_angle", Range::closed(0.0, 45.0 * kDeg));
  cg.disc_spacing = length(c, "disc_spacing");
  cg.working_depth = length(c, "working_depth", Range::closed(0.0, 0.1));
  cg.disc_segments = segments(c, "disc_segments");

  const ConfigNode p = pl.child("press_wheel");
  PressWheelGeometry& pg = g.press_wheel;
  pg.pivot_x = length(p, "pivot_x", kOffset);
  pg.arm_length = length(p, "arm_length");
  pg.arm_thickness = length(p, "arm_thickness", Range::closed(0.002, 0.1));
  pg.arm_height = length(p, "arm_height", Range::closed(0.005, 0.2));
  pg.fork_gap = length(p, "fork_gap", Range::closed(0.0, 0.1));
  const auto pr = p.get_quantity_list("joint_range", Dimension::kAngle,
                                      Range::closed(-90.0 * kDeg, 90.0 * kDeg), 2);
  pg.lower_limit = pr[0];
  pg.upper_limit = pr[1];
  pg.diameter = length(p, "diameter", Range::closed(0.05, 1.5));
  pg.width = length(p, "width", Range::closed(0.005, 0.5));
  pg.rim_thickness = length(p, "rim_thickness", Range::closed(0.0005, 0.05));
  pg.sinkage = length(p, "sinkage", Range::closed(0.0, 0.1));
  pg.segments = segments(p, "segments");

  const ConfigNode k = pl.child("coverer_link");
  g.coverer_link.arm_pin = length(k, "arm_pin");
  g.coverer_link.width = length(k, "width", Range::closed(0.002, 0.2));
  g.coverer_link.height = length(k, "height", Range::closed(0.002, 0.2));

  const ConfigNode t = pl.child("seed_tube");
  SeedTubeGeometry& tg = g.seed_tube;
  tg.inlet_u = length(t, "inlet_u");
  tg.inlet_height = length(t, "inlet_height");
  tg.outlet_u = length(t, "outlet_u");
  tg.outlet_height = length(t, "outlet_height");
  tg.inner_diameter = length(t, "inner_diameter", Range::closed(0.005, 0.1));
  tg.wall = length(t, "wall", Range::closed(0.0005, 0.02));
  tg.segments = segments(t, "segments");
  return g;
}

}  // namespace

PlanterLayout planter_layout(const PlanterGeometry& g) {
  return compute_layout(
      g, [](const std::string& section, const std::string& key, const std::string& problem) {
        throw std::invalid_argument("planter." + (section.empty() ? "" : section + ".") + key +
                                    ": " + problem);
      });
}

PlanterGeometry load_planter_geometry(const ConfigNode& root) {
  const ConfigNode pl = root.child("planter");
  const PlanterGeometry g = read_geometry(pl);
  compute_layout(
      g, [&pl](const std::string& section, const std::string& key, const std::string& problem) {
        if (section.empty()) throw pl.error(key, problem);
        throw pl.child(section).error(key, problem);
      });
  return g;
}

PlanterGeometry load_planter_geometry_file(const std::string& path) {
  return load_planter_geometry(ConfigNode::load_file(path));
}

}  // namespace vp::sowing
