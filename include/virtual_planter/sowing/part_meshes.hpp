// Closed, outward-oriented triangle meshes of the planter's parts, each in its own link frame
// (m; frames as in planter_geometry.hpp). Every mesh bounds a solid whose mass properties
// (triangle_mesh.hpp: volume, centroid, inertia) give the link's URDF <inertial>, or the part's
// `solid` does where it is hollow.
//
// Builders:
//  - prism_mesh: a convex polygon (counter-clockwise in the (u, v) plane) extruded along
//    w = u x v over [-depth/2, depth/2]; caps are fans from the polygon's first vertex, sides
//    one quad (two triangles) per polygon edge. Volume = polygon area x depth.
//  - box_mesh: an axis-aligned prism of a rectangle; volume = a b c.
//  - oriented_box_mesh: a box centred at `center` with edges along axis_x, axis_y (unit, at
//    right angles) and axis_x x axis_y.
//  - disc_mesh / cylinder: a prism of the regular n-gon inscribed in radius r, axis y; volume
//    = pi r^2 h n sin(2 pi / n) / (2 pi) (polygon area (n/2) r^2 sin(2 pi / n)).
//  - tube_mesh: a straight thick-walled tube from a to b, the annulus between the n-gons
//    inscribed in inner and outer radius (vertices at angle 2 pi k / n from the axis' normal
//    along y, or along x when the axis is y); walls and both end rings. Volume =
//    (n/2) sin(2 pi / n) (r_out^2 - r_in^2) |b - a|.
//  - share_mesh: the core share lofted through cross-sections at stations u (distance behind
//    the tip): at each station a rectangle y in [-w(u), w(u)], z in [z_lo(u), z_hi(u)], with
//    two extra top vertices at y = +-s(u), s = w shank_thickness / share_width. Stations: the
//    tip, side_segments chords of each curved side, the ends of the prong face and of the
//    oblique cut edge, the shank's front and rear and the rear end; between stations w, z_lo
//    and z_hi are linear, so every face is planar (trapezoids) and the volume is exactly
//      sum over segments of  integral 2 w(u) (z_hi(u) - z_lo(u)) du  (Simpson on each segment).
//    The middle top quad between the shank's stations is left open and the shank (a box
//    shank_length x shank_thickness up to the front beam's underside, z = shank_top_z) is
//    stitched into it, so the furrower is one closed 2-manifold.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "virtual_planter/dem/triangle_mesh.hpp"
#include "virtual_planter/sowing/planter_geometry.hpp"

namespace vp::sowing {

dem::TriangleMesh prism_mesh(const std::vector<Eigen::Vector2d>& polygon,
                             const Eigen::Vector3d& origin, const Eigen::Vector3d& u,
                             const Eigen::Vector3d& v, double depth);

// Box spanning [lo, hi] (m) along x, y, z.
dem::TriangleMesh box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

dem::TriangleMesh oriented_box_mesh(const Eigen::Vector3d& center, const Eigen::Vector3d& axis_x,
                                    const Eigen::Vector3d& axis_y, const Eigen::Vector3d& size);

// Disc (or cylinder) of `diameter` and `thickness` along y, centred at `center`, n-gon.
dem::TriangleMesh disc_mesh(double diameter, double thickness, int segments,
                            const Eigen::Vector3d& center = Eigen::Vector3d::Zero());

// Tube of inner radius r_in < outer radius r_out along a -> b (m), n-gon sections.
dem::TriangleMesh tube_mesh(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r_in,
                            double r_out, int segments);
// Two disjoint closed meshes as one (indices of b shifted).
dem::TriangleMesh merge_meshes(const dem::TriangleMesh& a, const dem::TriangleMesh& b);
// The mesh with every triangle's winding reversed (its normals inward): a cavity's surface.
dem::TriangleMesh inverted_mesh(dem::TriangleMesh m);

// The furrower (share + shank) in the share frame; shank_top_z and the shank stations from the
// layout.
dem::TriangleMesh share_mesh(const FurrowerGeometry& f, const PlanterLayout& layout);

// Half width w(u) and the side profile z_lo(u), z_hi(u) of the share at distance u behind the
// tip (the analytic curves the mesh is lofted through), m.
double share_half_width(const FurrowerGeometry& f, double u);
double share_bottom_z(const FurrowerGeometry& f, double u);
double share_top_z(const FurrowerGeometry& f, const PlanterLayout& layout, double u);

struct PartMesh {
  std::string name;  // link name, also the STL file stem
  dem::TriangleMesh mesh;
  // The solid of the link's mass properties where the part is hollow (`mesh` and its cavity's
  // surface turned inward: the divergence theorem over both gives the shell); empty: `mesh`.
  dem::TriangleMesh solid;
};

// Every part with a mesh, in URDF link order: traction_frame, front_beam, furrower,
// meter_housing, metering_wheel, rear_beam, coverer_linkage, left_disc, right_disc,
// press_wheel_arm, press_wheel, coverer_link, seed_tube. Coordinates are snapped to a 2^-24 m grid
// and rounded to float (as stored in STL), so mass properties computed from these meshes equal
// those of the written files, and the STL normals are exact cross products (flag-independent
// bytes). The press wheel is a drum: its solid is the cylinder less the one inside its rim and
// side plates (rim_thickness), and its mesh (the contact surface) the outer cylinder.
std::vector<PartMesh> planter_part_meshes(const PlanterGeometry& g, const PlanterLayout& layout);

}  // namespace vp::sowing
