#include "virtual_planter/sowing/planter_urdf.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vp::sowing {

namespace {

std::string vec(const Eigen::Vector3d& v) {
  return format_number(v.x()) + " " + format_number(v.y()) + " " + format_number(v.z());
}

std::string origin(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  return "<origin xyz=\"" + vec(xyz) + "\" rpy=\"" + vec(rpy) + "\"/>";
}

const Eigen::Vector3d kZero = Eigen::Vector3d::Zero();
const Eigen::Vector3d kAxisX = Eigen::Vector3d::UnitX();
const Eigen::Vector3d kAxisY = Eigen::Vector3d::UnitY();

void write_link(std::ostringstream& out, const PartMesh& part, double density) {
  const dem::TriangleMesh& solid = part.solid.triangles.empty() ? part.mesh : part.solid;
  const double mass = density * dem::mesh_volume(solid);
  // Round-off residue (a symmetric part's zero centroid offsets and products of inertia come
  // out near 1e-17) is written as 0: below 1e-12 m, or 1e-12 of the inertia's trace.
  Eigen::Vector3d com = dem::mesh_centroid(solid);
  Eigen::Matrix3d inertia = dem::mesh_inertia_about_centroid(solid, density);
  for (int i = 0; i < 3; ++i)
    if (std::abs(com[i]) < 1e-12) com[i] = 0.0;
  const double small = 1e-12 * inertia.trace();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::abs(inertia(i, j)) < small) inertia(i, j) = 0.0;
  const std::string file = "package://virtual_planter/urdf/meshes/" + part.name + ".stl";
  out << "  <link name=\"" << part.name << "\">\n"
      << "    <inertial>\n"
      << "      " << origin(com, kZero) << "\n"
      << "      <mass value=\"" << format_number(mass) << "\"/>\n"
      << "      <inertia ixx=\"" << format_number(inertia(0, 0)) << "\" ixy=\""
      << format_number(inertia(0, 1)) << "\" ixz=\"" << format_number(inertia(0, 2)) << "\" iyy=\""
      << format_number(inertia(1, 1)) << "\" iyz=\"" << format_number(inertia(1, 2)) << "\" izz=\""
      << format_number(inertia(2, 2)) << "\"/>\n"
      << "    </inertial>\n";
  for (const char* tag : {"visual", "collision"}) {
    out << "    <" << tag << ">\n"
        << "      " << origin(kZero, kZero) << "\n"
        << "      <geometry><mesh filename=\"" << file << "\"/></geometry>\n";
    if (std::string(tag) == "visual") out << "      <material name=\"steel\"/>\n";
    out << "    </" << tag << ">\n";
  }
  out << "  </link>\n";
}

struct Limit {
  double lower, upper, effort, velocity;
};

void write_joint(std::ostringstream& out, const std::string& name, const std::string& type,
                 const std::string& parent, const std::string& child, const Eigen::Vector3d& xyz,
                 const Eigen::Vector3d& rpy, const Eigen::Vector3d* axis, const Limit* limit) {
  out << "  <joint name=\"" << name << "\" type=\"" << type << "\">\n"
      << "    <parent link=\"" << parent << "\"/>\n"
      << "    <child link=\"" << child << "\"/>\n"
      << "    " << origin(xyz, rpy) << "\n";
  if (axis) out << "    <axis xyz=\"" << vec(*axis) << "\"/>\n";
  if (limit)
    out << "    <limit lower=\"" << format_number(limit->lower) << "\" upper=\""
        << format_number(limit->upper) << "\" effort=\"" << format_number(limit->effort)
        << "\" velocity=\"" << format_number(limit->velocity) << "\"/>\n";
  out << "  </joint>\n";
}

const PartMesh& part_named(const std::vector<PartMesh>& parts, const std::string& name) {
  for (const PartMesh& p : parts)
    if (p.name == name) return p;
  throw std::invalid_argument("planter_urdf_text: no mesh for link " + name);
}

}  // namespace

const std::vector<std::string>& planter_joint_names() {
  static const std::vector<std::string> names{"traction_x",
                                              "hanger",
                                              "furrower_mount",
                                              "meter_mount",
                                              "metering_wheel_shaft",
                                              "rear_beam_mount",
                                              "coverer_pivot",
                                              "left_disc_axle",
                                              "right_disc_axle",
                                              "press_wheel_arm_pivot",
                                              "press_wheel_axle",
                                              "coverer_link_front",
                                              "coverer_link_pin_mount",
                                              "seed_tube_mount"};
  return names;
}

std::string format_number(double v) {
  if (v == 0.0) v = 0.0;  // -0 -> 0
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string planter_urdf_text(const PlanterGeometry& g, const PlanterLayout& l,
                              const std::vector<PartMesh>& parts) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<!-- Single-row maize seeding unit. Generated by vp_generate_planter from\n"
      << "     config/planter.yaml (section planter); do not edit, regenerate. SI units.\n"
      << "     Working pose: hanger on its lower limit (share tip at z = -"
      << format_number(g.sowing_depth) << " m), other joints at 0.\n"
      << "     The study's pair press-wheel arm - coverer closes a loop (not a tree): the frame\n"
      << "     coverer_link_pin is pinned to press_wheel_arm by config/planter.yaml's `loops`. "
         "-->\n"
      << "<robot name=\"virtual_planter\">\n"
      << "  <material name=\"steel\"><color rgba=\"0.6 0.62 0.65 1\"/></material>\n"
      << "  <link name=\"world\"/>\n";
  auto link = [&](const std::string& name) { write_link(out, part_named(parts, name), g.density); };
  const double mp = l.mount_pitch;
  const Limit traction{-100.0, 100.0, 1e6, 10.0};
  const Limit hanger{l.hanger_lower, l.hanger_upper, 1e4, 10.0};
  const Limit coverer{g.coverer.lower_limit, g.coverer.upper_limit, 1e4, 10.0};
  const Limit arm{g.press_wheel.lower_limit, g.press_wheel.upper_limit, 1e4, 10.0};

  write_joint(out, "traction_x", "prismatic", "world", "traction_frame",
              {0.0, 0.0, g.traction_frame.height}, kZero, &kAxisX, &traction);
  link("traction_frame");
  write_joint(out, "hanger", "revolute", "traction_frame", "front_beam", l.hanger_pivot, kZero,
              &kAxisY, &hanger);
  link("front_beam");
  write_joint(out, "furrower_mount", "fixed", "front_beam", "furrower",
              {g.furrower.mount_x, 0.0, g.furrower.mount_z}, {0.0, mp, 0.0}, nullptr, nullptr);
  link("furrower");
  write_joint(out, "meter_mount", "fixed", "front_beam", "meter_housing", l.meter_mount, kZero,
              nullptr, nullptr);
  link("meter_housing");
  write_joint(out, "metering_wheel_shaft", "continuous", "meter_housing", "metering_wheel",
              l.meter_shaft, kZero, &kAxisY, nullptr);
  link("metering_wheel");
  write_joint(out, "rear_beam_mount", "fixed", "front_beam", "rear_beam", l.rear_beam_mount, kZero,
              nullptr, nullptr);
  link("rear_beam");
  write_joint(out, "coverer_pivot", "revolute", "front_beam", "coverer_linkage", l.coverer_pivot,
              {0.0, mp, 0.0}, &kAxisY, &coverer);
  link("coverer_linkage");
  const double tilt = g.coverer.tilt_angle;
  write_joint(out, "left_disc_axle", "continuous", "coverer_linkage", "left_disc",
              l.left_disc_center, {tilt, 0.0, l.disc_yaw}, &kAxisY, nullptr);
  link("left_disc");
  write_joint(out, "right_disc_axle", "continuous", "coverer_linkage", "right_disc",
              l.right_disc_center, {-tilt, 0.0, -l.disc_yaw}, &kAxisY, nullptr);
  link("right_disc");
  write_joint(out, "press_wheel_arm_pivot", "revolute", "rear_beam", "press_wheel_arm",
              l.press_arm_pivot, {0.0, mp, 0.0}, &kAxisY, &arm);
  link("press_wheel_arm");
  write_joint(out, "press_wheel_axle", "continuous", "press_wheel_arm", "press_wheel",
              l.press_wheel_center, kZero, &kAxisY, nullptr);
  link("press_wheel");
  write_joint(out, "coverer_link_front", "continuous", "coverer_linkage", "coverer_link",
              l.coverer_hub, {0.0, l.coverer_link_pitch, 0.0}, &kAxisY, nullptr);
  link("coverer_link");
  write_joint(out, "coverer_link_pin_mount", "fixed", "coverer_link", "coverer_link_pin",
              {-l.coverer_link_length, 0.0, 0.0}, kZero, nullptr, nullptr);
  out << "  <link name=\"coverer_link_pin\"/>\n";
  write_joint(out, "seed_tube_mount", "fixed", "furrower", "seed_tube", kZero, kZero, nullptr,
              nullptr);
  link("seed_tube");
  out << "</robot>\n";
  return out.str();
}

void generate_planter(const PlanterGeometry& g, const std::string& out_dir) {
  namespace fs = std::filesystem;
  const PlanterLayout layout = planter_layout(g);
  const std::vector<PartMesh> parts = planter_part_meshes(g, layout);
  const fs::path dir(out_dir);
  fs::create_directories(dir / "meshes");
  for (const PartMesh& p : parts)
    dem::write_stl_binary((dir / "meshes" / (p.name + ".stl")).string(), p.mesh,
                          "virtual_planter " + p.name);
  const fs::path urdf = dir / "planter.urdf";
  std::ofstream f(urdf, std::ios::binary | std::ios::trunc);
  f << planter_urdf_text(g, layout, parts);
  f.close();
  if (!f) throw std::runtime_error(urdf.string() + ": cannot write");
}

}  // namespace vp::sowing
