// The planter's part meshes (part_meshes.hpp) are closed, outward-oriented solids whose
// volumes match the analytic volume of each shape within 2 %, and the core share has the
// study's angles and dimensions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "virtual_planter/dem/triangle_mesh.hpp"
#include "virtual_planter/sowing/part_meshes.hpp"
#include "virtual_planter/sowing/planter_geometry.hpp"

using vp::dem::mesh_closed_and_oriented_problem;
using vp::dem::mesh_inertia_about_centroid;
using vp::dem::mesh_volume;
using vp::dem::TriangleMesh;
using namespace vp::sowing;

namespace {

const std::string kConfig = std::string(VP_SOURCE_DIR) + "/config/planter.yaml";

// Area factor of the regular n-gon inscribed in a circle: n sin(2 pi / n) / (2 pi).
double polygon_factor(int n) {
  return n * std::sin(2.0 * M_PI / n) / (2.0 * M_PI);
}

double cylinder_volume(double diameter, double length, int n) {
  return M_PI * 0.25 * diameter * diameter * length * polygon_factor(n);
}

// Analytic volume of the core share (without shank) from its construction
// (planter_geometry.hpp, FurrowerGeometry): V = integral_0^L 2 w(u) (z_hi(u) - z_lo(u)) du with
// z_lo = u tan(eps); z_hi = t_h + u tan(alpha) up to the prong length a, then
// z_p + (u - a) tan(gamma) up to H at u_H, then H; w(u) = B/2 - R + sqrt(R^2 - (s - u)^2) for
// u < s (the curved sides), B/2 after. On each interval between breakpoints the height is
// linear, h = p + q u; with v = s - u, P = p + q s, c0 = B/2 - R:
//   curved: integral 2 (c0 + S(v)) (P - q v) dv, S = sqrt(R^2 - v^2),
//           = 2 [c0 (P v - q v^2 / 2) + P F0(v) - q F1(v)],
//           F0 = (v S + R^2 asin(v / R)) / 2,  F1 = -(R^2 - v^2)^(3/2) / 3;
//   straight: B [p u + q u^2 / 2].
double share_volume(const FurrowerGeometry& f) {
  const double ta = std::tan(f.entry_angle), te = std::tan(f.clearance_angle);
  const double tg = std::tan(f.oblique_cut_angle);
  const double a = f.prong_length, H = f.share_height, B = f.share_width, s = f.side_length;
  const double zp = f.tip_height + a * ta;
  const double uh = a + (H - zp) / tg;
  const double c = 0.5 * (B - f.tip_width), R = (s * s + c * c) / (2.0 * c), c0 = 0.5 * B - R;
  std::vector<double> br{0.0, a, uh, s, f.share_length};
  std::sort(br.begin(), br.end());
  auto F0 = [R](double v) {
    return 0.5 * (v * std::sqrt(R * R - v * v) + R * R * std::asin(v / R));
  };
  auto F1 = [R](double v) { return -std::pow(R * R - v * v, 1.5) / 3.0; };
  double vol = 0.0;
  for (std::size_t i = 0; i + 1 < br.size(); ++i) {
    const double u0 = br[i], u1 = br[i + 1];
    if (u1 - u0 <= 0.0) continue;
    const double um = 0.5 * (u0 + u1);
    double p, q;  // z_hi - z_lo = p + q u on this interval
    if (um < a) {
      p = f.tip_height;
      q = ta - te;
    } else if (um < uh) {
      p = zp - a * tg;
      q = tg - te;
    } else {
      p = H;
      q = -te;
    }
    if (um < s) {
      const double P = p + q * s, v0 = s - u0, v1 = s - u1;
      auto G = [&](double v) { return c0 * (P * v - 0.5 * q * v * v) + P * F0(v) - q * F1(v); };
      vol += 2.0 * (G(v0) - G(v1));
    } else {
      vol += B * (p * (u1 - u0) + 0.5 * q * (u1 * u1 - u0 * u0));
    }
  }
  return vol;
}

void expect_solid(const TriangleMesh& m, const std::string& name) {
  EXPECT_EQ(mesh_closed_and_oriented_problem(m), "") << name;
  EXPECT_GT(mesh_volume(m), 0.0) << name;
}

}  // namespace

TEST(PartMeshes, BuildersAreClosedAndExact) {
  const TriangleMesh box = box_mesh({-1.0, -0.5, 0.0}, {2.0, 0.5, 0.25});
  expect_solid(box, "box");
  EXPECT_NEAR(mesh_volume(box), 3.0 * 1.0 * 0.25, 1e-12);
  for (int n : {8, 17, 64}) {
    const TriangleMesh d = disc_mesh(0.3, 0.004, n, {0.1, 0.2, 0.3});
    expect_solid(d, "disc");
    EXPECT_NEAR(mesh_volume(d) / cylinder_volume(0.3, 0.004, n), 1.0, 1e-12) << n;
    EXPECT_NEAR(vp::dem::mesh_centroid(d).y(), 0.2, 1e-12);
  }
  const Eigen::Vector3d ax = Eigen::Vector3d(-1.0, 0.0, -1.0).normalized();
  const TriangleMesh bar =
      oriented_box_mesh({1.0, 0.0, 2.0}, ax, Eigen::Vector3d::UnitY(), {0.5, 0.1, 0.2});
  expect_solid(bar, "bar");
  EXPECT_NEAR(mesh_volume(bar), 0.5 * 0.1 * 0.2, 1e-12);
  const TriangleMesh two = merge_meshes(box, bar);
  expect_solid(two, "merged");
  EXPECT_NEAR(mesh_volume(two), mesh_volume(box) + mesh_volume(bar), 1e-12);
}

// The tube's annulus of n-gons times its axis length (part_meshes.hpp).
double seed_tube_volume(const vp::sowing::SeedTubeGeometry& t) {
  const double r = 0.5 * t.inner_diameter, R = r + t.wall, n = t.segments;
  const double len = std::hypot(t.outlet_u - t.inlet_u, t.inlet_height - t.outlet_height);
  return 0.5 * n * std::sin(2.0 * M_PI / n) * (R * R - r * r) * len;
}

// A tube is a closed solid of the annulus' volume, its inner wall at r_in from the axis and its
// outer wall at r_out (vertices), for an axis along y too.
TEST(PartMeshes, TubeIsAClosedAnnulusAlongItsAxis) {
  for (const Eigen::Vector3d& b : {Eigen::Vector3d(0.1, 0.0, -0.4), Eigen::Vector3d(0, 0.3, 0)}) {
    const Eigen::Vector3d a(0.05, 0.0, 0.0);
    const TriangleMesh t = tube_mesh(a, a + b, 0.015, 0.017, 12);
    expect_solid(t, "tube");
    EXPECT_NEAR(mesh_volume(t),
                6.0 * std::sin(M_PI / 6.0) * (0.017 * 0.017 - 0.015 * 0.015) * b.norm(), 1e-12);
    const Eigen::Vector3d d = b.normalized();
    int inner = 0, outer = 0;
    for (const Eigen::Vector3d& v : t.vertices) {
      const Eigen::Vector3d rel = v - a;
      const double radial = (rel - rel.dot(d) * d).norm();
      inner += std::abs(radial - 0.015) < 1e-12;
      outer += std::abs(radial - 0.017) < 1e-12;
    }
    EXPECT_EQ(inner, 24);
    EXPECT_EQ(outer, 24);
  }
  EXPECT_THROW(tube_mesh({0, 0, 0}, {0, 0, 1}, 0.02, 0.01, 12), std::invalid_argument);
}

TEST(PartMeshes, EveryPartIsAClosedSolidOfItsAnalyticVolume) {
  const PlanterGeometry g = load_planter_geometry_file(kConfig);
  const PlanterLayout l = planter_layout(g);
  const std::vector<PartMesh> parts = planter_part_meshes(g, l);
  auto box = [](const BoxSize& b) { return b.length * b.width * b.height; };
  const FurrowerGeometry& f = g.furrower;
  const std::map<std::string, double> analytic{
      {"traction_frame", box(g.traction_frame.box)},
      {"front_beam", box(g.front_beam)},
      {"furrower",
       share_volume(f) + f.shank_length * f.shank_thickness * (l.shank_top_z - f.share_height)},
      {"meter_housing", box(g.meter.housing)},
      {"metering_wheel",
       cylinder_volume(g.meter.wheel_diameter, g.meter.wheel_thickness, g.meter.wheel_segments)},
      {"rear_beam", box(g.rear_beam)},
      {"coverer_linkage",
       g.coverer.linkage_length * g.coverer.linkage_width * g.coverer.linkage_height},
      {"left_disc",
       cylinder_volume(g.coverer.disc_diameter, g.coverer.disc_thickness, g.coverer.disc_segments)},
      {"right_disc",
       cylinder_volume(g.coverer.disc_diameter, g.coverer.disc_thickness, g.coverer.disc_segments)},
      {"press_wheel_arm",
       2.0 * g.press_wheel.arm_length * g.press_wheel.arm_thickness * g.press_wheel.arm_height},
      {"press_wheel",
       cylinder_volume(g.press_wheel.diameter, g.press_wheel.width, g.press_wheel.segments)},
      {"coverer_link", (l.coverer_link_length + g.coverer_link.height) * g.coverer_link.width *
                           g.coverer_link.height},
      {"seed_tube", seed_tube_volume(g.seed_tube)}};
  ASSERT_EQ(parts.size(), analytic.size());
  for (const PartMesh& p : parts) {
    SCOPED_TRACE(p.name);
    expect_solid(p.mesh, p.name);
    ASSERT_TRUE(analytic.count(p.name));
    EXPECT_NEAR(mesh_volume(p.mesh) / analytic.at(p.name), 1.0, 0.02);
    EXPECT_EQ(p.solid.triangles.empty(), p.name != "press_wheel");
  }
  // The press wheel is a drum: its solid is the cylinder less the cavity inside its rim and side
  // plates, and its moment about the axle (y) that of the two cylinders, 1/2 rho pi r^4 w each.
  const PressWheelGeometry& w = g.press_wheel;
  const PartMesh& wheel = parts[10];
  ASSERT_EQ(wheel.name, "press_wheel");
  const double t = w.rim_thickness, r_out = 0.5 * w.diameter, r_in = r_out - t;
  EXPECT_NEAR(mesh_volume(wheel.solid) /
                  (cylinder_volume(w.diameter, w.width, w.segments) -
                   cylinder_volume(w.diameter - 2.0 * t, w.width - 2.0 * t, w.segments)),
              1.0, 1e-6);
  const double i_drum = 0.5 * g.density * M_PI *
                        (std::pow(r_out, 4) * w.width - std::pow(r_in, 4) * (w.width - 2.0 * t));
  EXPECT_NEAR(mesh_inertia_about_centroid(wheel.solid, g.density)(1, 1) / i_drum, 1.0, 0.01);
  EXPECT_LT(mesh_volume(wheel.solid), 0.2 * mesh_volume(wheel.mesh));
  // The share alone: the lofted chords lie inside the curved sides, so the mesh is a little
  // smaller than the analytic solid, by far less than 2 %.
  const double v_share = share_volume(f);
  const double v_mesh = mesh_volume(share_mesh(f, l)) -
                        f.shank_length * f.shank_thickness * (l.shank_top_z - f.share_height);
  EXPECT_LT(v_mesh, v_share * (1.0 + 1e-6));
  EXPECT_GT(v_mesh, v_share * 0.995);
}

TEST(PartMeshes, CoreShareHasTheStudysAnglesAndSize) {
  const PlanterGeometry g = load_planter_geometry_file(kConfig);
  const PlanterLayout l = planter_layout(g);
  const FurrowerGeometry& f = g.furrower;
  EXPECT_NEAR(f.entry_angle, 20.0 * kDeg, 1e-12);
  EXPECT_NEAR(f.clearance_angle, 5.0 * kDeg, 1e-12);
  EXPECT_NEAR(f.oblique_cut_angle, 66.0 * kDeg, 1e-12);
  EXPECT_NEAR(f.share_height, 0.140, 1e-12);
  EXPECT_NEAR(f.share_width, 0.120, 1e-12);

  // Profile slopes: prong face at the entry angle, oblique edge at the oblique cut angle, sole
  // at the clearance angle; the top reaches the share height, the sides the full width.
  const double a = f.prong_length;
  EXPECT_NEAR((share_top_z(f, l, a) - share_top_z(f, l, 0.0)) / a, std::tan(20.0 * kDeg), 1e-9);
  const double u1 = a + 0.01;
  EXPECT_NEAR((share_top_z(f, l, u1) - share_top_z(f, l, a)) / 0.01, std::tan(66.0 * kDeg), 1e-9);
  EXPECT_NEAR(share_bottom_z(f, 0.1) / 0.1, std::tan(5.0 * kDeg), 1e-12);
  EXPECT_NEAR(share_top_z(f, l, f.share_length), 0.140, 1e-12);
  EXPECT_NEAR(share_half_width(f, 0.0), 0.5 * f.tip_width, 1e-12);
  EXPECT_NEAR(share_half_width(f, f.side_length), 0.060, 1e-12);
  // Curved sides: convex (bulging), tangent to the straight part at side_length.
  const double s = f.side_length, h = 1e-6;
  EXPECT_GT(share_half_width(f, 0.5 * s),
            0.5 * (share_half_width(f, 0.0) + share_half_width(f, s)));
  EXPECT_NEAR((share_half_width(f, s) - share_half_width(f, s - h)) / h, 0.0, 1e-3);

  // The mesh: bounding box, the tip's bottom edge the only lowest vertices, every vertex of the
  // share part inside the profile.
  const TriangleMesh m = share_mesh(f, l);
  Eigen::Vector3d lo = m.vertices[0], hi = m.vertices[0];
  for (const auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_NEAR(lo.x(), -f.share_length, 1e-12);
  EXPECT_NEAR(hi.x(), 0.0, 1e-12);
  EXPECT_NEAR(hi.y(), 0.060, 1e-12);
  EXPECT_NEAR(lo.y(), -0.060, 1e-12);
  EXPECT_NEAR(lo.z(), 0.0, 1e-12);
  EXPECT_NEAR(hi.z(), l.shank_top_z, 1e-12);
  int lowest = 0;
  for (const auto& v : m.vertices) {
    if (v.z() < 1e-12) {
      ++lowest;
      EXPECT_NEAR(v.x(), 0.0, 1e-12);
    }
    const double u = -v.x();
    EXPECT_LE(std::abs(v.y()), share_half_width(f, u) + 1e-12);
    EXPECT_GE(v.z(), share_bottom_z(f, u) - 1e-12);
    if (v.z() <= f.share_height + 1e-12) {
      EXPECT_LE(v.z(), share_top_z(f, l, u) + 1e-12);
    }
  }
  EXPECT_EQ(lowest, 2);  // the two ends of the tip's bottom edge
}
