#include "virtual_planter/sowing/part_meshes.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vp::sowing {

using dem::TriangleMesh;

namespace {

void add_quad(TriangleMesh& m, int a, int b, int c, int d) {
  m.triangles.push_back({a, b, c});
  m.triangles.push_back({a, c, d});
}

int add_vertex(TriangleMesh& m, const Eigen::Vector3d& p) {
  m.vertices.push_back(p);
  return static_cast<int>(m.vertices.size()) - 1;
}

// x snapped to the grid of 2^-24 m (60 nm) and then to the nearest float. On the grid, a
// coordinate below 1 m in size is an integer < 2^24 times 2^-24, exact in float; differences
// of two are < 2^25 units and the products in a cross product < 2^50, exact in double, so the
// facet normals write_stl_binary computes are the same with or without FMA contraction
// (-march=native) and the STL bytes do not depend on the compiler flags. The volatile store
// keeps the float rounding: GCC 12.2 at -O2 vectorises a loop of double -> float -> double
// casts over a Vector3d into a no-op for two of the three coordinates (Debian g++ 12.2.0-14).
double stl_precision(double x) {
  const double grid = 1.0 / 16777216.0;  // 2^-24 m
  volatile float f = static_cast<float>(std::nearbyint(x / grid) * grid);
  return f;
}

// Rounds every coordinate as above, to what write_stl_binary stores.
TriangleMesh rounded_for_stl(TriangleMesh m) {
  for (Eigen::Vector3d& v : m.vertices)
    for (int k = 0; k < 3; ++k) v[k] = stl_precision(v[k]);
  return m;
}

}  // namespace

TriangleMesh prism_mesh(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector3d& origin,
                        const Eigen::Vector3d& u, const Eigen::Vector3d& v, double depth) {
  const int n = static_cast<int>(polygon.size());
  if (n < 3) throw std::invalid_argument("prism_mesh: a polygon needs at least 3 vertices");
  const Eigen::Vector3d w = u.cross(v);
  TriangleMesh m;
  for (double side : {-0.5, 0.5})
    for (const Eigen::Vector2d& p : polygon)
      add_vertex(m, origin + p.x() * u + p.y() * v + side * depth * w);
  for (int k = 1; k + 1 < n; ++k) {
    m.triangles.push_back({0, k + 1, k});          // bottom cap, facing -w
    m.triangles.push_back({n, n + k, n + k + 1});  // top cap, facing +w
  }
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    add_quad(m, k, k1, n + k1, n + k);  // side, facing outward of the CCW polygon
  }
  return m;
}

TriangleMesh box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const std::vector<Eigen::Vector2d> rect{
      {lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
  return prism_mesh(rect, {0.0, 0.0, 0.5 * (lo.z() + hi.z())}, Eigen::Vector3d::UnitX(),
                    Eigen::Vector3d::UnitY(), hi.z() - lo.z());
}

TriangleMesh oriented_box_mesh(const Eigen::Vector3d& center, const Eigen::Vector3d& axis_x,
                               const Eigen::Vector3d& axis_y, const Eigen::Vector3d& size) {
  const double a = 0.5 * size.x(), b = 0.5 * size.y();
  const std::vector<Eigen::Vector2d> rect{{-a, -b}, {a, -b}, {a, b}, {-a, b}};
  return prism_mesh(rect, center, axis_x, axis_y, size.z());
}

TriangleMesh disc_mesh(double diameter, double thickness, int segments,
                       const Eigen::Vector3d& center) {
  if (segments < 3) throw std::invalid_argument("disc_mesh: at least 3 segments");
  const double r = 0.5 * diameter;
  std::vector<Eigen::Vector2d> polygon;
  for (int k = 0; k < segments; ++k) {
    const double phi = 2.0 * M_PI * k / segments;
    polygon.emplace_back(r * std::cos(phi), r * std::sin(phi));
  }
  // (u, v) = (z, x): u x v = y, the disc's axis.
  return prism_mesh(polygon, center, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), thickness);
}

TriangleMesh merge_meshes(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m = a;
  const int offset = static_cast<int>(a.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& t : b.triangles)
    m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return m;
}

TriangleMesh inverted_mesh(TriangleMesh m) {
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

double share_half_width(const FurrowerGeometry& f, double u) {
  const double half = 0.5 * f.share_width;
  if (u >= f.side_length) return half;
  const double c = 0.5 * (f.share_width - f.tip_width);
  const double r = (f.side_length * f.side_length + c * c) / (2.0 * c);
  const double d = f.side_length - u;
  return half - r + std::sqrt(r * r - d * d);
}

double share_bottom_z(const FurrowerGeometry& f, double u) {
  return u * std::tan(f.clearance_angle);
}

double share_top_z(const FurrowerGeometry& f, const PlanterLayout& layout, double u) {
  if (u <= f.prong_length) return f.tip_height + u * std::tan(f.entry_angle);
  return std::min(f.share_height,
                  layout.prong_top_z + (u - f.prong_length) * std::tan(f.oblique_cut_angle));
}

TriangleMesh share_mesh(const FurrowerGeometry& f, const PlanterLayout& layout) {
  // Stations behind the tip, sorted, near-duplicates merged.
  std::vector<double> u{0.0,
                        f.prong_length,
                        layout.oblique_end_u,
                        layout.shank_front_u,
                        layout.shank_rear_u,
                        f.share_length};
  for (int k = 1; k <= f.side_segments; ++k) u.push_back(f.side_length * k / f.side_segments);
  std::sort(u.begin(), u.end());
  std::vector<double> stations;
  for (double x : u)
    if (stations.empty() || x - stations.back() > 1e-9) stations.push_back(x);

  TriangleMesh m;
  const double s_ratio = f.shank_thickness / f.share_width;
  for (double x : stations) {
    const double w = share_half_width(f, x), s = w * s_ratio;
    const double zl = share_bottom_z(f, x), zh = share_top_z(f, layout, x);
    // Cross-section, counter-clockwise seen from the front (+x): 0 bottom right, 1 bottom left,
    // 2 top left, 3 and 4 the shank's edges on the top, 5 top right.
    add_vertex(m, {-x, -w, zl});
    add_vertex(m, {-x, w, zl});
    add_vertex(m, {-x, w, zh});
    add_vertex(m, {-x, s, zh});
    add_vertex(m, {-x, -s, zh});
    add_vertex(m, {-x, -w, zh});
  }
  const int n = static_cast<int>(stations.size());
  int shank = -1;  // station index of the shank's front
  for (int i = 0; i < n; ++i)
    if (std::abs(stations[i] - layout.shank_front_u) <= 1e-9) shank = i;
  if (shank < 0 || shank + 1 >= n || std::abs(stations[shank + 1] - layout.shank_rear_u) > 1e-9)
    throw std::invalid_argument("share_mesh: the shank's stations are not consecutive");

  // Front cap (facing +x) and rear cap (facing -x): fans from vertex 0.
  const int back = 6 * (n - 1);
  for (int k = 1; k < 5; ++k) {
    m.triangles.push_back({0, k, k + 1});
    m.triangles.push_back({back, back + k + 1, back + k});
  }
  for (int i = 0; i + 1 < n; ++i) {
    const int a = 6 * i, b = 6 * (i + 1);
    for (int k = 0; k < 6; ++k) {
      const int k1 = (k + 1) % 6;
      if (i == shank && k == 3) continue;  // the shank's footprint
      add_quad(m, a + k, b + k, b + k1, a + k1);
    }
  }
  // Shank: walls over the footprint's boundary (directed as the open quad), then its top.
  const int a = 6 * shank, b = 6 * (shank + 1);
  const int loop[4] = {a + 3, b + 3, b + 4, a + 4};
  int top[4];
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector3d p = m.vertices[loop[k]];
    p.z() = layout.shank_top_z;
    top[k] = add_vertex(m, p);
  }
  for (int k = 0; k < 4; ++k) {
    const int k1 = (k + 1) % 4;
    add_quad(m, loop[k], loop[k1], top[k1], top[k]);
  }
  add_quad(m, top[0], top[1], top[2], top[3]);
  return m;
}

TriangleMesh tube_mesh(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r_in,
                       double r_out, int segments) {
  const double len = (b - a).norm();
  if (!(len > 0.0) || !(r_in > 0.0) || !(r_out > r_in) || segments < 3)
    throw std::invalid_argument("tube_mesh: needs a != b, 0 < r_in < r_out, 3 segments or more");
  const Eigen::Vector3d d = (b - a) / len;
  const Eigen::Vector3d ref =
      std::abs(d.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d e1 = (ref - ref.dot(d) * d).normalized(), e2 = d.cross(e1);
  TriangleMesh m;
  const int n = segments;
  // Rings: outer at a, outer at b, inner at a, inner at b (n vertices each); e1 x e2 = d.
  for (double r : {r_out, r_in})
    for (const Eigen::Vector3d* end : {&a, &b})
      for (int k = 0; k < n; ++k) {
        const double t = 2.0 * M_PI * k / n;
        add_vertex(m, *end + r * (std::cos(t) * e1 + std::sin(t) * e2));
      }
  auto oa = [&](int k) { return k % n; };
  auto ob = [&](int k) { return n + k % n; };
  auto ia = [&](int k) { return 2 * n + k % n; };
  auto ib = [&](int k) { return 3 * n + k % n; };
  for (int k = 0; k < n; ++k) {
    add_quad(m, oa(k), oa(k + 1), ob(k + 1), ob(k));  // outer wall, facing away from the axis
    add_quad(m, ia(k), ib(k), ib(k + 1), ia(k + 1));  // inner wall, facing the axis
    add_quad(m, oa(k), ia(k), ia(k + 1), oa(k + 1));  // ring at a, facing -d
    add_quad(m, ob(k), ob(k + 1), ib(k + 1), ib(k));  // ring at b, facing +d
  }
  return m;
}

std::vector<PartMesh> planter_part_meshes(const PlanterGeometry& g, const PlanterLayout& layout) {
  std::vector<PartMesh> parts;
  const auto& tf = g.traction_frame.box;
  parts.push_back({"traction_frame", box_mesh({-0.5 * tf.length, -0.5 * tf.width, -0.5 * tf.height},
                                              {0.5 * tf.length, 0.5 * tf.width, 0.5 * tf.height})});
  auto beam = [](const BoxSize& b) {
    return box_mesh({-b.length, -0.5 * b.width, -b.height}, {0.0, 0.5 * b.width, 0.0});
  };
  parts.push_back({"front_beam", beam(g.front_beam)});
  parts.push_back({"furrower", share_mesh(g.furrower, layout)});
  const BoxSize& h = g.meter.housing;
  parts.push_back({"meter_housing", box_mesh({-0.5 * h.length, -0.5 * h.width, 0.0},
                                             {0.5 * h.length, 0.5 * h.width, h.height})});
  parts.push_back({"metering_wheel", disc_mesh(g.meter.wheel_diameter, g.meter.wheel_thickness,
                                               g.meter.wheel_segments)});
  parts.push_back({"rear_beam", beam(g.rear_beam)});
  const CovererGeometry& c = g.coverer;
  parts.push_back({"coverer_linkage",
                   oriented_box_mesh(0.5 * layout.coverer_hub, layout.coverer_hub.normalized(),
                                     Eigen::Vector3d::UnitY(),
                                     {c.linkage_length, c.linkage_width, c.linkage_height})});
  const TriangleMesh disc = disc_mesh(c.disc_diameter, c.disc_thickness, c.disc_segments);
  parts.push_back({"left_disc", disc});
  parts.push_back({"right_disc", disc});
  const PressWheelGeometry& p = g.press_wheel;
  const Eigen::Vector3d plate_y(0.0, 0.5 * p.width + p.fork_gap + 0.5 * p.arm_thickness, 0.0);
  auto plate = [&](double side) {
    return oriented_box_mesh(0.5 * layout.press_wheel_center + side * plate_y,
                             layout.press_wheel_center.normalized(), Eigen::Vector3d::UnitY(),
                             {p.arm_length, p.arm_thickness, p.arm_height});
  };
  parts.push_back({"press_wheel_arm", merge_meshes(plate(1.0), plate(-1.0))});
  const TriangleMesh wheel = disc_mesh(p.diameter, p.width, p.segments);
  parts.push_back(
      {"press_wheel", wheel,
       merge_meshes(wheel, inverted_mesh(disc_mesh(p.diameter - 2.0 * p.rim_thickness,
                                                   p.width - 2.0 * p.rim_thickness, p.segments)))});
  const CovererLinkGeometry& k = g.coverer_link;
  parts.push_back({"coverer_link", box_mesh({-layout.coverer_link_length - 0.5 * k.height,
                                             -0.5 * k.width, -0.5 * k.height},
                                            {0.5 * k.height, 0.5 * k.width, 0.5 * k.height})});
  const SeedTubeGeometry& t = g.seed_tube;
  parts.push_back({"seed_tube",
                   tube_mesh({-t.inlet_u, 0.0, t.inlet_height}, {-t.outlet_u, 0.0, t.outlet_height},
                             0.5 * t.inner_diameter, 0.5 * t.inner_diameter + t.wall, t.segments)});
  for (PartMesh& part : parts) {
    part.mesh = rounded_for_stl(part.mesh);
    part.solid = rounded_for_stl(part.solid);
  }
  return parts;
}

}  // namespace vp::sowing
