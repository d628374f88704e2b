// The single-row maize seeding unit as data: every dimension of its parts (SI units: m, rad,
// kg/m^3), read from the `planter:` section of a YAML file (config/planter.yaml), checked for
// range, unit and for parts that would intersect, and the derived working pose (joint limits
// and mounting angles) that urdf/planter.urdf is generated from (planter_urdf.hpp).
//
// Source: ../shared/reference_study.md, "The machine": core-share furrower (entry angle 20 deg,
// clearance angle 5 deg, oblique cut angle 66 deg, share height H = 140 mm, width B = 120 mm,
// front prong and symmetric curved sides), spoon-wheel meter, double-disc coverer (discs
// 300 mm, opening angle 40 deg), press wheel cylinder 260 mm; all parts steel. Dimensions the
// study does not give are assumed values, marked so in config/planter.yaml.
//
// Frames (REP-103, ../shared/design.md): x forward = travel, y left, z up, soil surface z = 0.
// All joints of the linkage turn about y, so the working pose is planar in x-z.
//  - traction_frame: origin at (0, 0, traction_frame.origin_height) above the soil; the hanger
//  pivot
//    at (hanger_x, 0, hanger_z) in it.
//  - front_beam: origin at the hanger pivot; the beam box spans x in [-length, 0],
//    z in [-height, 0]. Hanger angle q > 0 lifts the rear (rotation about +y).
//  - Working pose: hanger on its lower limit q_lo, every other joint at 0. q_lo is the root of
//      z_pivot + [R_y(q) d]_z = -sowing_depth,  [R_y(q) d]_z = -d_x sin q + d_z cos q,
//    d = (furrower.mount_x, 0, furrower.mount_z) the share tip in the beam frame, i.e. of
//      A cos q + B sin q = C,  A = d_z, B = -d_x, C = -sowing_depth - z_pivot,
//      q = atan2(B, A) -/+ acos(C / sqrt(A^2 + B^2)), the root of smaller |q| taken.
//    The depth thus comes from the hanger's lower stop, against which the spring preload and
//    the weight push the beam; no link height is set to the depth directly.
//  - furrower, coverer_linkage, press_wheel_arm are mounted with pitch -q_lo, so their frames
//    are level (world-aligned) in the working pose: the share's sole keeps its clearance angle
//    to the furrow floor and the share tip (furrower origin) is its lowest point.
//  - coverer_linkage: a bar from its pivot (coverer.pivot_x on the front beam's underside) to
//    the disc hub at (-L cos b, 0, -L sin b), b solved so that the discs' lowest point is at
//    z = -coverer.working_depth; a disc of radius r, thickness t and vertical tilt rho (axle
//    raised by rho, disc top leaning inward) reaches r cos rho + (t/2) sin rho below its centre.
//    Discs at y = +-disc_spacing/2, yawed by +-opening_angle/2 about z (they converge rearward).
//  - press_wheel_arm: a fork from its pivot (press_wheel.pivot_x on the rear beam's underside) to
//    the wheel axle at (-L cos b, 0, -L sin b), b solved so that the wheel's bottom is at
//    z = -press_wheel.sinkage.
//  - coverer_link: the study's pair "press-wheel arm - coverer". Pinned straight to the arm, the
//    coverer linkage, the arm and the beams would form a triangle of three parallel revolutes,
//    which cannot move; so a link (the coupler of a four-bar: beams, coverer linkage,
//    coverer_link, press-wheel arm) joins them, as a real unit's drawbar does: its front pin
//    at the disc hub (joint coverer_link_front, in the tree), its rear pin on the arm at
//    arm_pin from the arm's pivot towards the axle, P_arm = (arm_pin / arm_length) axle. The
//    rear pin is the loop joint press_wheel_arm_coverer (URDF, a tree, cannot hold it: the
//    massless frame coverer_link_pin marks it, and config/planter.yaml's `loops` pins it to
//    the arm; multibody_settings.hpp). Length L = |P_arm - hub| and pitch atan2(d_z, -d_x),
//    d = P_arm - hub in the working pose, so the link's x axis runs from its rear pin to its
//    front pin (frame origin at the hub, rear pin at (-L, 0, 0)). Checked: the pin lies on the
//    arm, the link clears the discs (between them), the beams and the press wheel, and the
//    four-bar is at least 15 deg from a toggle (the link's angle to the coverer linkage and to
//    the arm).
// "Furrower - ground" is the soil contact (DEM), not a joint.
#pragma once

#include <Eigen/Core>

#include <string>

#include "virtual_planter/config/config_node.hpp"

namespace vp::sowing {

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;  // rad per degree

// A box, m: length along x, width along y, height along z.
struct BoxSize {
  double length = 0.0;
  double width = 0.0;
  double height = 0.0;
};

struct TractionFrameGeometry {
  double height = 0.45;  // m, origin_height: frame origin above the soil (no wheels modelled)
  BoxSize box{0.30, 0.40, 0.08};
  double hanger_x = -0.17;  // m, hanger pivot in the traction frame
  double hanger_z = -0.04;  // m
};

// Core-share furrower. Share frame: origin at the tip (the front prong's bottom edge, centre),
// the share extends to x < 0. Side profile (x-z), u = -x >= 0 the distance behind the tip:
//   sole (bottom)    z_lo(u) = u tan(clearance_angle)
//   prong face       z_hi(u) = tip_height + u tan(entry_angle),              u <= prong_length
//   oblique cut edge z_hi(u) = z_p + (u - prong_length) tan(oblique_cut_angle), until H
//                    (z_p = tip_height + prong_length tan(entry_angle))
//   top              z_hi(u) = share_height
// Plan view: half width from tip_width/2 at u = 0 growing along a circular arc (a cylinder
// with vertical axis: the curved sides) to share_width/2 at u = side_length, tangent there,
//   w(u) = B/2 - R + sqrt(R^2 - (side_length - u)^2),  R = (side_length^2 + c^2) / (2 c),
//   c = (share_width - tip_width)/2,
// then straight to u = share_length. The shank, a plate shank_length x shank_thickness,
// rises from the middle of the flat top (u from max(side_length, u_H) to share_length) to the
// front beam's underside.
struct FurrowerGeometry {
  double mount_x = -0.22;                  // m, share tip in the front-beam frame at hanger angle 0
  double mount_z = -0.45;                  // m
  double entry_angle = 20.0 * kDeg;        // rad (alpha, study 20 deg)
  double clearance_angle = 5.0 * kDeg;     // rad (epsilon, study 5 deg)
  double oblique_cut_angle = 66.0 * kDeg;  // rad (gamma, study 66 deg)
  double share_height = 0.14;              // m (H)
  double share_width = 0.12;               // m (B)
  double share_length = 0.25;              // m
  double prong_length = 0.05;              // m
  double tip_width = 0.01;                 // m
  double tip_height = 0.004;               // m
  double side_length = 0.10;               // m
  int side_segments = 16;                  // chords along each curved side
  double shank_length = 0.08;              // m, along x
  double shank_thickness = 0.016;          // m, along y
};

// Spoon-wheel seed meter: housing box standing on the front beam's top, metering wheel (a disc
// on the shaft, axis y) beside the housing's left face.
struct MeterGeometry {
  double mount_x = -0.33;  // m, housing centre along the front beam
  BoxSize housing{0.18, 0.06, 0.20};
  double shaft_height = 0.10;  // m, shaft above the beam's top
  double wheel_diameter = 0.14;
  double wheel_thickness = 0.01;
  double wheel_gap = 0.005;  // m, between housing face and wheel
  int wheel_segments = 48;
};

struct CovererGeometry {
  double pivot_x = -0.50;  // m, on the front beam's underside
  double linkage_length = 0.25;
  double linkage_width = 0.03;
  double linkage_height = 0.02;
  double lower_limit = -15.0 * kDeg;  // rad, linkage joint range about the working pose
  double upper_limit = 20.0 * kDeg;
  double disc_diameter = 0.30;
  double disc_thickness = 0.004;
  double opening_angle = 40.0 * kDeg;  // rad, between the discs (study 40 deg)
  double tilt_angle = 10.0 * kDeg;     // rad, vertical tilt of each disc (top inward)
  double disc_spacing = 0.18;          // m, between disc centres along y
  double working_depth = 0.02;         // m, discs' lowest point below the soil surface
  int disc_segments = 64;
};

struct PressWheelGeometry {
  double pivot_x = -0.30;       // m, on the rear beam's underside
  double arm_length = 0.30;     // m, pivot to axle
  double arm_thickness = 0.01;  // m, each fork plate along y
  double arm_height = 0.04;
  double fork_gap = 0.005;            // m, between wheel face and fork plate
  double lower_limit = -20.0 * kDeg;  // rad, arm joint range about the working pose
  double upper_limit = 25.0 * kDeg;
  double diameter = 0.26;
  double width = 0.15;
  double rim_thickness = 0.004;  // m, a drum: rim and two side plates of this steel sheet
  double sinkage = 0.0;          // m, wheel bottom below the soil surface in the working pose
  int segments = 64;
};

// The link from the coverer's disc hub to the press-wheel arm (the header comment).
struct CovererLinkGeometry {
  double arm_pin = 0.10;  // m, pin on the arm: distance from the arm's pivot towards the axle
  double width = 0.02;    // m, along y
  double height = 0.015;  // m
};

// The seed tube: a straight round tube of inner diameter d and wall t from its inlet (where the
// meter's seeds enter) down behind the share to its outlet above the furrow floor, fixed to the
// furrower and given in its frame (share tip at the origin, level in the working pose): axis
// points (-inlet_u, 0, inlet_height) and (-outlet_u, 0, outlet_height), u behind the tip,
// heights above the tip (the furrow floor). The meter's path down to the inlet is not modelled:
// seeds are released at the inlet with its velocity. Checked: the outlet lies above the furrow
// floor and below the share's top, the tube runs behind the share's rear (where it is below the
// share's top) and behind the shank (above it), and the inlet below the front beam.
struct SeedTubeGeometry {
  double inlet_u = 0.26;
  double inlet_height = 0.37;
  double outlet_u = 0.29;
  double outlet_height = 0.03;
  double inner_diameter = 0.03;
  double wall = 0.002;
  int segments = 12;
};

struct PlanterGeometry {
  double density = 7850.0;             // kg/m^3, steel, every part
  double sowing_depth = 0.05;          // m, share tip below the soil surface on the hanger stop
  double hanger_travel = 15.0 * kDeg;  // rad, hanger upper limit - lower limit
  TractionFrameGeometry traction_frame;
  BoxSize front_beam{0.70, 0.06, 0.06};
  FurrowerGeometry furrower;
  MeterGeometry meter;
  BoxSize rear_beam{0.30, 0.05, 0.05};
  CovererGeometry coverer;
  PressWheelGeometry press_wheel;
  CovererLinkGeometry coverer_link;
  SeedTubeGeometry seed_tube;
};

// Quantities derived from the geometry (see the header comment for the formulas). Positions
// in the named link's parent frame unless said otherwise, m; angles rad.
struct PlanterLayout {
  Eigen::Vector3d hanger_pivot;  // in traction_frame
  double hanger_lower = 0.0;     // q_lo
  double hanger_upper = 0.0;     // q_lo + hanger_travel
  double mount_pitch = 0.0;      // -q_lo: pitch of furrower, coverer and press-arm mounts
  // Share side-profile breakpoints (distance behind the tip) and shank placement, share frame.
  double prong_top_z = 0.0;    // z_p
  double oblique_end_u = 0.0;  // u_H, where the oblique cut edge reaches share_height
  double shank_front_u = 0.0, shank_rear_u = 0.0;
  double shank_top_z = 0.0;  // top of the shank (front beam's underside), share frame
  // Coverer: pivot in front_beam, hub in coverer_linkage (level in the working pose).
  Eigen::Vector3d coverer_pivot;
  double coverer_angle = 0.0;  // b, linkage below horizontal
  Eigen::Vector3d coverer_hub;
  Eigen::Vector3d left_disc_center, right_disc_center;  // in coverer_linkage
  double disc_yaw = 0.0;                                // opening_angle / 2 (left +, right -)
  // Press wheel: pivot in rear_beam, axle in press_wheel_arm.
  Eigen::Vector3d press_arm_pivot;
  double press_arm_angle = 0.0;  // b, arm below horizontal
  Eigen::Vector3d press_wheel_center;
  // Coverer link: front pin (origin) at coverer_hub in coverer_linkage, pitch there; rear pin
  // at (-length, 0, 0) in coverer_link and at arm_pin in press_wheel_arm.
  double coverer_link_length = 0.0;
  double coverer_link_pitch = 0.0;
  Eigen::Vector3d arm_pin;
  // Meter: housing origin in front_beam, shaft in meter_housing.
  Eigen::Vector3d meter_mount;
  Eigen::Vector3d meter_shaft;
  Eigen::Vector3d rear_beam_mount;  // in front_beam
};

// Derives the layout; throws std::invalid_argument when a root does not exist (the depth, the
// discs' or the wheel's height cannot be reached) or the share profile is inconsistent.
PlanterLayout planter_layout(const PlanterGeometry& g);

// Reads root's `planter:` section: every dimension with its unit and range, then the derived
// layout and the intersection checks. Throws config::ConfigError naming the file and key
// (e.g. "planter.press_wheel.diameter") for a missing key, a wrong unit, an out-of-range value
// or parts that would intersect (press wheel cutting the rear beam, discs with no room between
// furrower and press wheel or cutting a beam, sowing depth deeper than the share, ...). Does not
// call check_all_used: the file holds other sections (simulation, joints, stops, drive).
PlanterGeometry load_planter_geometry(const config::ConfigNode& root);

// load_planter_geometry(ConfigNode::load_file(path)).
PlanterGeometry load_planter_geometry_file(const std::string& path);

}  // namespace vp::sowing
