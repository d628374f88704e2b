// urdf/planter.urdf and urdf/meshes/*.stl are what vp_generate_planter makes of
// config/planter.yaml (byte for byte), the URDF parses with the expected tree, its inertials are
// the meshes' mass properties in steel, the hanger's lower limit puts the share tip at
// z = -sowing_depth, and bad planter YAML is a ConfigError naming the key.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "virtual_planter/config/config_node.hpp"
#include "virtual_planter/dem/triangle_mesh.hpp"
#include "virtual_planter/sowing/part_meshes.hpp"
#include "virtual_planter/sowing/planter_geometry.hpp"
#include "virtual_planter/sowing/planter_urdf.hpp"

#include "temp_files.hpp"

#if __has_include(<urdf_parser/urdf_parser.h>)
#include <urdf_parser/urdf_parser.h>
#define VP_HAVE_URDFDOM 1
#endif

namespace fs = std::filesystem;
using vp::config::ConfigError;
using vp::config::ConfigNode;
using namespace vp::sowing;

namespace {

const fs::path kSource(VP_SOURCE_DIR);
const fs::path kConfig = kSource / "config" / "planter.yaml";
const fs::path kUrdfDir = kSource / "urdf";

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::set<std::string> stl_names(const fs::path& dir) {
  std::set<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".stl") out.insert(e.path().filename().string());
  return out;
}

// `text` with the first occurrence of `from` replaced by `to`.
std::string config_with(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

// planter.yaml with the first occurrence of `from` replaced by `to`.
std::string config_with(const std::string& from, const std::string& to) {
  return config_with(read_bytes(kConfig), from, to);
}

std::string error_of(const std::string& yaml) {
  try {
    load_planter_geometry(ConfigNode::load_string(yaml, "planter.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

}  // namespace

TEST(PlanterUrdf, CommittedFilesAreWhatTheGeneratorMakesOfTheConfig) {
  const PlanterGeometry g = load_planter_geometry_file(kConfig.string());
  const fs::path a = vp::test::temp_dir("planter_a"), b = vp::test::temp_dir("planter_b");
  generate_planter(g, a.string());
  generate_planter(g, b.string());
  // Deterministic: twice the same bytes.
  EXPECT_EQ(read_bytes(a / "planter.urdf"), read_bytes(b / "planter.urdf"));
  const std::set<std::string> generated = stl_names(a / "meshes");
  EXPECT_EQ(generated.size(), 13u);
  for (const std::string& name : generated)
    EXPECT_EQ(read_bytes(a / "meshes" / name), read_bytes(b / "meshes" / name)) << name;
  // Identical to the committed model; regenerate with
  //   vp_generate_planter config/planter.yaml urdf
  // after editing config/planter.yaml.
  ASSERT_TRUE(fs::exists(kUrdfDir / "planter.urdf"));
  EXPECT_TRUE(read_bytes(a / "planter.urdf") == read_bytes(kUrdfDir / "planter.urdf"))
      << "urdf/planter.urdf is stale: run vp_generate_planter config/planter.yaml urdf";
  EXPECT_EQ(stl_names(kUrdfDir / "meshes"), generated);
  for (const std::string& name : generated)
    EXPECT_TRUE(read_bytes(a / "meshes" / name) == read_bytes(kUrdfDir / "meshes" / name))
        << "urdf/meshes/" << name << " is stale";
}

TEST(PlanterUrdf, OtherSectionsNameJointsOfTheModel) {
  // The sections read by load_multibody_settings name joints that exist, with a spring on each
  // sprung revolute joint of the linkage and the drive on the prismatic traction joint.
  const YAML::Node root = YAML::LoadFile(kConfig.string());
  const std::string urdf = read_bytes(kUrdfDir / "planter.urdf");
  std::set<std::string> sprung;
  for (const YAML::Node& j : root["joints"]) {
    const std::string name = j["joint"].as<std::string>();
    sprung.insert(name);
    EXPECT_NE(urdf.find("<joint name=\"" + name + "\" type=\"revolute\">"), std::string::npos)
        << name;
    EXPECT_TRUE(j["spring"]["stiffness"]);
    EXPECT_TRUE(j["spring"]["preload"]);
  }
  EXPECT_EQ(sprung, (std::set<std::string>{"hanger", "coverer_pivot", "press_wheel_arm_pivot"}));
  const std::string drive = root["drive"]["joint"].as<std::string>();
  EXPECT_EQ(drive, "traction_x");
  EXPECT_NE(urdf.find("<joint name=\"traction_x\" type=\"prismatic\">"), std::string::npos);
  EXPECT_TRUE(root["simulation"]["time_step"]);
  EXPECT_TRUE(root["stops"]["stiffness"]);
}

#ifdef VP_HAVE_URDFDOM

namespace {

Eigen::Isometry3d to_eigen(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

// World pose of `link` by forward kinematics: each joint's origin, then its motion (rotation
// about the axis for revolute/continuous, translation along it for prismatic) by q[joint]
// (0 where not given).
Eigen::Isometry3d world_pose(const urdf::ModelInterface& model, const std::string& link,
                             const std::map<std::string, double>& q) {
  const urdf::LinkConstSharedPtr l = model.getLink(link);
  if (!l || !l->parent_joint) return Eigen::Isometry3d::Identity();
  const urdf::Joint& j = *l->parent_joint;
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  const double qj = q.count(j.name) ? q.at(j.name) : 0.0;
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS)
    motion.linear() = Eigen::AngleAxisd(qj, axis.normalized()).toRotationMatrix();
  if (j.type == urdf::Joint::PRISMATIC) motion.translation() = qj * axis;
  return world_pose(model, j.parent_link_name, q) * to_eigen(j.parent_to_joint_origin_transform) *
         motion;
}

urdf::ModelInterfaceSharedPtr parse_committed() {
  return urdf::parseURDF(read_bytes(kUrdfDir / "planter.urdf"));
}

double lowest_world_z(const urdf::ModelInterface& model, const std::string& link,
                      const std::map<std::string, double>& q) {
  const auto mesh = vp::dem::read_stl((kUrdfDir / "meshes" / (link + ".stl")).string());
  const Eigen::Isometry3d t = world_pose(model, link, q);
  double z = 1e9;
  for (const auto& v : mesh.vertices) z = std::min(z, (t * v).z());
  return z;
}

}  // namespace

TEST(PlanterUrdf, ParsesWithTheExpectedTree) {
  const auto model = parse_committed();
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getRoot()->name, "world");
  struct Expected {
    const char* joint;
    int type;
    const char* parent;
    const char* child;
  };
  const std::vector<Expected> expected{
      {"traction_x", urdf::Joint::PRISMATIC, "world", "traction_frame"},
      {"hanger", urdf::Joint::REVOLUTE, "traction_frame", "front_beam"},
      {"furrower_mount", urdf::Joint::FIXED, "front_beam", "furrower"},
      {"meter_mount", urdf::Joint::FIXED, "front_beam", "meter_housing"},
      {"metering_wheel_shaft", urdf::Joint::CONTINUOUS, "meter_housing", "metering_wheel"},
      {"rear_beam_mount", urdf::Joint::FIXED, "front_beam", "rear_beam"},
      {"coverer_pivot", urdf::Joint::REVOLUTE, "front_beam", "coverer_linkage"},
      {"left_disc_axle", urdf::Joint::CONTINUOUS, "coverer_linkage", "left_disc"},
      {"right_disc_axle", urdf::Joint::CONTINUOUS, "coverer_linkage", "right_disc"},
      {"press_wheel_arm_pivot", urdf::Joint::REVOLUTE, "rear_beam", "press_wheel_arm"},
      {"press_wheel_axle", urdf::Joint::CONTINUOUS, "press_wheel_arm", "press_wheel"},
      {"coverer_link_front", urdf::Joint::CONTINUOUS, "coverer_linkage", "coverer_link"},
      {"coverer_link_pin_mount", urdf::Joint::FIXED, "coverer_link", "coverer_link_pin"},
      {"seed_tube_mount", urdf::Joint::FIXED, "furrower", "seed_tube"}};
  EXPECT_EQ(model->joints_.size(), expected.size());
  ASSERT_EQ(planter_joint_names().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const Expected& e = expected[i];
    EXPECT_EQ(planter_joint_names()[i], e.joint);
    const auto j = model->getJoint(e.joint);
    ASSERT_TRUE(j) << e.joint;
    EXPECT_EQ(j->type, e.type) << e.joint;
    EXPECT_EQ(j->parent_link_name, e.parent) << e.joint;
    EXPECT_EQ(j->child_link_name, e.child) << e.joint;
    if (j->type != urdf::Joint::FIXED) {
      const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
      EXPECT_EQ(axis, e.type == urdf::Joint::PRISMATIC ? Eigen::Vector3d::UnitX()
                                                       : Eigen::Vector3d::UnitY())
          << e.joint;
    }
  }
  // Discs: each axle yawed by half the opening angle so that the discs converge rearward.
  const auto at = [&](const char* link) -> Eigen::Matrix3d {
    return world_pose(*model, link, {}).linear();  // a copy: the pose is a temporary
  };
  const Eigen::Vector3d left_axle = at("left_disc") * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d right_axle = at("right_disc") * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d left_plane = at("left_disc") * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d right_plane = at("right_disc") * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::acos(left_plane.dot(right_plane)), 40.0 * vp::sowing::kDeg, 1e-6);
  EXPECT_GT(left_plane.y(), 0.0);  // forward = outward: front apart, rear together
  EXPECT_LT(right_plane.y(), 0.0);
  EXPECT_NEAR(left_axle.y(), right_axle.y(), 1e-12);
}

TEST(PlanterUrdf, InertialsAreTheMeshesInSteel) {
  const auto model = parse_committed();
  ASSERT_TRUE(model);
  const PlanterGeometry g = load_planter_geometry_file(kConfig.string());
  EXPECT_EQ(g.density, 7850.0);
  const auto parts = vp::sowing::planter_part_meshes(g, vp::sowing::planter_layout(g));
  int links = 0;
  for (const auto& [name, link] : model->links_) {
    if (name == "world" || name == "coverer_link_pin") {  // frames
      EXPECT_FALSE(link->inertial || link->visual) << name;
      continue;
    }
    SCOPED_TRACE(name);
    ++links;
    const std::string file = "package://virtual_planter/urdf/meshes/" + name + ".stl";
    ASSERT_TRUE(link->visual && link->collision && link->inertial);
    for (const auto& geom : {link->visual->geometry, link->collision->geometry}) {
      const auto mesh = std::dynamic_pointer_cast<urdf::Mesh>(geom);
      ASSERT_TRUE(mesh);
      EXPECT_EQ(mesh->filename, file);
    }
    const auto stl = vp::dem::read_stl((kUrdfDir / "meshes" / (name + ".stl")).string());
    EXPECT_EQ(vp::dem::mesh_closed_and_oriented_problem(stl), "");
    // The press wheel is a drum: its inertial is its solid's (part_meshes.hpp), not the STL's.
    const auto part = std::find_if(
        parts.begin(), parts.end(),
        [&link_name = name](const vp::sowing::PartMesh& p) { return p.name == link_name; });
    ASSERT_NE(part, parts.end());
    EXPECT_EQ(part->solid.triangles.empty(), name != "press_wheel");
    const auto& m = part->solid.triangles.empty() ? stl : part->solid;
    const double volume = vp::dem::mesh_volume(m);
    ASSERT_GT(volume, 0.0);
    const urdf::Inertial& in = *link->inertial;
    EXPECT_NEAR(in.mass / (7850.0 * volume), 1.0, 1e-8);
    const Eigen::Vector3d c = vp::dem::mesh_centroid(m);
    EXPECT_NEAR(in.origin.position.x, c.x(), 1e-8);
    EXPECT_NEAR(in.origin.position.y, c.y(), 1e-8);
    EXPECT_NEAR(in.origin.position.z, c.z(), 1e-8);
    Eigen::Matrix3d inertia;
    inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d expected = vp::dem::mesh_inertia_about_centroid(m, 7850.0);
    EXPECT_LT((inertia - expected).norm(), 1e-8 * expected.norm());
    const Eigen::Vector3d eig =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
    EXPECT_GT(eig.minCoeff(), 0.0);
    // Triangle inequality of principal moments (a physical rigid body).
    EXPECT_LE(eig.maxCoeff(), eig.sum() - eig.maxCoeff() + 1e-12);
  }
  EXPECT_EQ(links, 13);
}

TEST(PlanterUrdf, HangerLowerLimitPutsTheShareTipAtSowingDepth) {
  const auto model = parse_committed();
  ASSERT_TRUE(model);
  const PlanterGeometry g = load_planter_geometry_file(kConfig.string());
  const PlanterLayout l = planter_layout(g);
  const auto hanger = model->getJoint("hanger");
  ASSERT_TRUE(hanger && hanger->limits);
  EXPECT_NEAR(hanger->limits->lower, l.hanger_lower, 1e-8);
  EXPECT_NEAR(hanger->limits->upper - hanger->limits->lower, g.hanger_travel, 1e-8);
  EXPECT_LT(hanger->limits->lower, 0.0);  // the stop is reached by the rear going down
  // Working pose: the share tip (furrower origin) and the furrower's lowest vertex at
  // z = -sowing_depth, for any traction position.
  for (double x : {0.0, 1.7}) {
    const std::map<std::string, double> q{{"traction_x", x}, {"hanger", hanger->limits->lower}};
    const Eigen::Isometry3d tip = world_pose(*model, "furrower", q);
    EXPECT_NEAR(tip.translation().z(), -g.sowing_depth, 1e-8);
    EXPECT_NEAR(tip.translation().y(), 0.0, 1e-12);
    EXPECT_TRUE(tip.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-8));  // share level
    EXPECT_NEAR(lowest_world_z(*model, "furrower", q), -g.sowing_depth, 1e-7);
    // Everything else above the soil, but the discs at their working depth and the press wheel
    // on the surface (polygonal rims: within a chord's sagitta).
    for (const auto& [name, link] : model->links_) {
      if (name == "world" || name == "furrower" || name == "coverer_link_pin") continue;
      const double z = lowest_world_z(*model, name, q);
      if (name == "left_disc" || name == "right_disc")
        EXPECT_NEAR(z, -g.coverer.working_depth, 1e-3) << name;
      else if (name == "press_wheel")
        EXPECT_NEAR(z, -g.press_wheel.sinkage, 1e-3) << name;
      else if (name == "seed_tube") {
        // The outlet trails in the opened furrow, outlet_height above its floor: the lowest
        // point of its outer ring, R sqrt(1 - d_z^2) below the axis (d: the unit axis).
        const vp::sowing::SeedTubeGeometry& t = g.seed_tube;
        const double du = t.outlet_u - t.inlet_u, dz = t.inlet_height - t.outlet_height;
        const double R = 0.5 * t.inner_diameter + t.wall, dz_unit = dz / std::hypot(du, dz);
        EXPECT_NEAR(z, -g.sowing_depth + t.outlet_height - R * std::sqrt(1.0 - dz_unit * dz_unit),
                    1e-6);
      } else
        EXPECT_GT(z, 0.0) << name;
    }
  }
  // The loop joint's two pins meet in the working pose: coverer_link_pin lies on the arm's line
  // from its pivot to the axle, arm_pin from the pivot.
  for (double hanger_q : {hanger->limits->lower, 0.1}) {
    const std::map<std::string, double> q{{"hanger", hanger_q}};
    const Eigen::Vector3d pivot = world_pose(*model, "press_wheel_arm", q).translation();
    const Eigen::Vector3d axle = world_pose(*model, "press_wheel", q).translation();
    const Eigen::Vector3d pin = world_pose(*model, "coverer_link_pin", q).translation();
    const Eigen::Vector3d on_arm =
        pivot + (g.coverer_link.arm_pin / g.press_wheel.arm_length) * (axle - pivot);
    EXPECT_LT((pin - on_arm).norm(), 1e-8);
  }
  // On the upper stop the share is lifted (shallower).
  const std::map<std::string, double> up{{"hanger", hanger->limits->upper}};
  EXPECT_GT(world_pose(*model, "furrower", up).translation().z(), 0.0);
}

#else
TEST(PlanterUrdf, ParsesWithTheExpectedTree) {
  GTEST_SKIP() << "urdfdom not available";
}
#endif

TEST(PlanterGeometryConfig, ShippedFileIsValid) {
  const PlanterGeometry g = load_planter_geometry_file(kConfig.string());
  EXPECT_NEAR(g.sowing_depth, 0.05, 1e-12);
  EXPECT_NEAR(g.coverer.disc_diameter, 0.300, 1e-12);
  EXPECT_NEAR(g.coverer.opening_angle, 40.0 * kDeg, 1e-12);
  EXPECT_NEAR(g.press_wheel.diameter, 0.260, 1e-12);
}

TEST(PlanterGeometryConfig, BadValuesNameTheKey) {
  // Wrong unit.
  std::string e = error_of(config_with("share_height: 140 mm", "share_height: 140 kg"));
  EXPECT_NE(e.find("planter.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("planter.furrower.share_height"), std::string::npos) << e;
  EXPECT_NE(e.find("unit"), std::string::npos) << e;
  // Out of range.
  e = error_of(config_with("disc_diameter: 300 mm", "disc_diameter: 3000 mm"));
  EXPECT_NE(e.find("planter.coverer.disc_diameter"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  e = error_of(config_with("entry_angle: 20 deg", "entry_angle: 80 deg"));
  EXPECT_NE(e.find("planter.furrower.entry_angle"), std::string::npos) << e;
  // Missing.
  e = error_of(config_with("    tip_height: 4 mm\n", ""));
  EXPECT_NE(e.find("planter.furrower.tip_height"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
}

TEST(PlanterGeometryConfig, IntersectingPartsNameTheKey) {
  // Press wheel larger than twice its arm: it would cut the rear beam.
  std::string e = error_of(config_with("diameter: 260 mm", "diameter: 700 mm"));
  EXPECT_NE(e.find("planter.press_wheel.diameter"), std::string::npos) << e;
  EXPECT_NE(e.find("rear beam"), std::string::npos) << e;
  // A press-wheel drum whose sheet would fill it.
  e = error_of(config_with(config_with("rim_thickness: 4 mm", "rim_thickness: 30 mm"),
                           "width: 150 mm", "width: 50 mm"));
  EXPECT_NE(e.find("planter.press_wheel.rim_thickness"), std::string::npos) << e;
  EXPECT_NE(e.find("drum"), std::string::npos) << e;
  // Sowing deeper than the share is high.
  e = error_of(config_with("sowing_depth: 50 mm", "sowing_depth: 150 mm"));
  EXPECT_NE(e.find("planter.sowing_depth"), std::string::npos) << e;
  EXPECT_NE(e.find("share_height"), std::string::npos) << e;
  // Discs too large for the room between the furrower and the press wheel (the press wheel's
  // pivot moved forward to the rear beam's front end, the coverer's pivot rearward).
  e = error_of(config_with(config_with("pivot_x: -300 mm", "pivot_x: -30 mm"), "pivot_x: -500 mm",
                           "pivot_x: -600 mm"));
  EXPECT_NE(e.find("planter.coverer.disc_diameter"), std::string::npos) << e;
  EXPECT_NE(e.find("room"), std::string::npos) << e;
  // Discs tall enough to cut the front beam.
  e = error_of(config_with(config_with("disc_diameter: 300 mm", "disc_diameter: 400 mm"),
                           "disc_spacing: 180 mm", "disc_spacing: 260 mm"));
  EXPECT_NE(e.find("planter.coverer.disc_diameter"), std::string::npos) << e;
  EXPECT_NE(e.find("beam"), std::string::npos) << e;
  // A seed tube that would cut the share, cut the shank, or end below the furrow floor.
  e = error_of(config_with("outlet_u: 290 mm", "outlet_u: 255 mm"));
  EXPECT_NE(e.find("planter.seed_tube.outlet_u"), std::string::npos) << e;
  EXPECT_NE(e.find("would cut the share"), std::string::npos) << e;
  e = error_of(config_with(config_with("inlet_u: 260 mm", "inlet_u: 200 mm"), "outlet_u: 290 mm",
                           "outlet_u: 400 mm"));
  EXPECT_NE(e.find("planter.seed_tube.inlet_u"), std::string::npos) << e;
  EXPECT_NE(e.find("would cut the shank"), std::string::npos) << e;
  e = error_of(config_with("inlet_height: 370 mm", "inlet_height: 500 mm"));
  EXPECT_NE(e.find("planter.seed_tube.inlet_height"), std::string::npos) << e;
  EXPECT_NE(e.find("front beam's underside"), std::string::npos) << e;
  e = error_of(config_with("outlet_height: 30 mm", "outlet_height: -5 mm"));
  EXPECT_NE(e.find("planter.seed_tube.outlet_height"), std::string::npos) << e;
  // Discs so close that they cut each other.
  e = error_of(config_with("disc_spacing: 180 mm", "disc_spacing: 100 mm"));
  EXPECT_NE(e.find("planter.coverer.disc_spacing"), std::string::npos) << e;
  // Metering wheel through the front beam.
  e = error_of(config_with("wheel_diameter: 140 mm", "wheel_diameter: 250 mm"));
  EXPECT_NE(e.find("planter.meter.wheel_diameter"), std::string::npos) << e;
  // Traction frame so low that the beams touch the soil.
  e = error_of(config_with("origin_height: 450 mm", "origin_height: 200 mm"));
  EXPECT_NE(e.find("planter."), std::string::npos) << e;
  // Coverer link: its pin off the arm, too wide for the gap between the discs, and near a
  // toggle (pinned next to the arm's pivot, the link nearly along the arm... or the linkage).
  e = error_of(config_with("arm_pin: 100 mm", "arm_pin: 350 mm"));
  EXPECT_NE(e.find("planter.coverer_link.arm_pin"), std::string::npos) << e;
  EXPECT_NE(e.find("off the press-wheel arm"), std::string::npos) << e;
  e = error_of(config_with("    width: 20 mm                # (pivot", "    width: 90 mm #"));
  EXPECT_NE(e.find("planter.coverer_link.width"), std::string::npos) << e;
  EXPECT_NE(e.find("between the discs"), std::string::npos) << e;
}
