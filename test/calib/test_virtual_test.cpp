// Shared parts of the virtual tests: the reference configs load (virtual_test.hpp and each
// test's section, every key used), a too-large time step is refused by key, the pair overrides
// parse, apply and refuse bad input by name (pair_overrides.hpp), the cylinder meshes are
// closed where they should be (cylinder_mesh.hpp), and curves are written with 17 digits.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "virtual_planter/calib/csv_table.hpp"
#include "virtual_planter/calib/cylinder_mesh.hpp"
#include "virtual_planter/calib/pair_overrides.hpp"
#include "virtual_planter/calib/probe_test.hpp"
#include "virtual_planter/calib/repose_test.hpp"
#include "virtual_planter/calib/slip_test.hpp"

using namespace vp::calib;
using vp::config::ConfigError;
using vp::config::ConfigNode;

namespace {

std::string config_path(const std::string& name) {
  return std::string(VP_SOURCE_DIR) + "/config/calib/" + name;
}

std::string expect_invalid(const std::string& text) {
  try {
    parse_pair_override(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted " << text;
  return "";
}

}  // namespace

TEST(VirtualTest, ReferenceConfigsLoadWithEveryKeyUsed) {
  const ConfigNode slip = ConfigNode::load_file(config_path("slip_test.yaml"));
  const VirtualTestSoil soil = load_virtual_test_soil(slip);
  EXPECT_EQ(soil.materials.material(soil.soil).name, "soil");
  EXPECT_EQ(soil.materials.material(soil.steel).name, "steel");
  EXPECT_EQ(soil.materials_file, std::string(VP_SOURCE_DIR) + "/config/materials.yaml");
  EXPECT_DOUBLE_EQ(soil.radius, 0.004);
  EXPECT_EQ(soil.threads, 2);
  const SlipTestParams sp = load_slip_test_params(slip.child("slip"));
  EXPECT_NEAR(sp.tilt_rate, 8.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(sp.amount.count, 200);
  EXPECT_NO_THROW(slip.check_all_used());

  const ConfigNode repose = ConfigNode::load_file(config_path("repose_test.yaml"));
  load_virtual_test_soil(repose);
  const ReposeTestParams rp = load_repose_test_params(repose.child("repose"));
  EXPECT_DOUBLE_EQ(rp.amount.mass, 0.4);
  EXPECT_NO_THROW(repose.check_all_used());

  const ConfigNode probe = ConfigNode::load_file(config_path("probe_test.yaml"));
  load_virtual_test_soil(probe);
  const ProbeTestParams pp = load_probe_test_params(probe.child("probe"));
  EXPECT_DOUBLE_EQ(pp.probe_speed, 1e-3);
  EXPECT_DOUBLE_EQ(pp.probe_diameter, 0.03);
  EXPECT_DOUBLE_EQ(pp.compression, 0.3);
  EXPECT_NO_THROW(probe.check_all_used());
}

TEST(VirtualTest, TimeStepAboveTheRayleighLimitIsRefusedByKey) {
  const ConfigNode root =
      ConfigNode::load_string("materials: " + std::string(VP_SOURCE_DIR) +
                                  "/config/materials.yaml\nsoil: soil\nsteel: steel\nradius: 4 mm\n"
                                  "radius_spread: 0.1\ntime_step: 5e-4 s\nthreads: 1\nseed: 1\n",
                              "inline.yaml");
  try {
    load_virtual_test_soil(root);
    ADD_FAILURE() << "accepted dt 5e-4 s";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("inline.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("time_step"), std::string::npos) << what;
    EXPECT_NE(what.find("Rayleigh"), std::string::npos) << what;
  }
}

TEST(VirtualTest, PairOverridesParseApplyAndRefuseBadInput) {
  VirtualTestSoil soil =
      load_virtual_test_soil(ConfigNode::load_file(config_path("slip_test.yaml")));
  EXPECT_EQ(pair_override_fields().size(), 7u);
  std::vector<PairOverride> o;
  for (const char* text :
       {"soil_steel.static_friction=0.6", "soil_steel.surface_energy=1.5",
        "soil_steel.restitution=0.3", "soil_steel.rolling_friction=0.2",
        "soil_steel.plasticity_ratio=0.4", "soil_steel.adhesion_exponent=2",
        "soil_steel.tangential_stiffness_multiplier=0.9", "soil_soil.static_friction=0.1"})
    o.push_back(parse_pair_override(text));
  apply_pair_overrides(soil, o);
  const vp::dem::MaterialPair& p = soil.materials.pair(soil.steel, soil.soil);
  EXPECT_EQ(p.static_friction, 0.6);
  EXPECT_EQ(p.eepa.surface_energy, 1.5);
  EXPECT_EQ(p.restitution, 0.3);
  EXPECT_EQ(p.rolling_friction, 0.2);
  EXPECT_EQ(p.eepa.plasticity_ratio, 0.4);
  EXPECT_EQ(p.eepa.adhesion_exponent, 2.0);
  EXPECT_EQ(p.eepa.tangential_stiffness_multiplier, 0.9);
  EXPECT_EQ(p.eepa.loading_exponent, 1.5);  // untouched
  EXPECT_EQ(soil.materials.pair(soil.soil, soil.soil).static_friction, 0.1);
  EXPECT_EQ(pair_override_value(soil, "soil_steel", "surface_energy"), 1.5);

  EXPECT_NE(expect_invalid("soil_steel.friction=0.6").find("allowed: restitution"),
            std::string::npos);
  EXPECT_NE(expect_invalid("steel_steel.restitution=0.5").find("allowed: soil_steel, soil_soil"),
            std::string::npos);
  EXPECT_NE(expect_invalid("soil_steel.restitution=0").find("outside the allowed range (0, 1]"),
            std::string::npos);
  EXPECT_NE(expect_invalid("soil_steel.static_friction=abc").find("not a finite number"),
            std::string::npos);
  EXPECT_NE(expect_invalid("static_friction=0.5").find("PAIR.FIELD=VALUE"), std::string::npos);

  // An EEPA field on a Hertz-Mindlin pair.
  vp::dem::MaterialPair hm = soil.materials.pair(soil.soil, soil.steel);
  hm.model = vp::dem::ContactModel::kHertzMindlin;
  soil.materials.set_pair(soil.soil, soil.steel, hm);
  EXPECT_TRUE(std::isnan(pair_override_value(soil, "soil_steel", "surface_energy")));
  try {
    apply_pair_override(soil, parse_pair_override("soil_steel.surface_energy=1"));
    ADD_FAILURE() << "accepted an EEPA field on a Hertz-Mindlin pair";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("needs model eepa"), std::string::npos) << e.what();
  }
}

TEST(VirtualTest, CylinderMeshes) {
  const vp::dem::TriangleMesh closed = cylinder_mesh(0.015, 0.01, 48, true);
  EXPECT_EQ(vp::dem::mesh_closed_and_oriented_problem(closed), "");
  EXPECT_NEAR(vp::dem::mesh_volume(closed), 48 * std::tan(M_PI / 48) * 0.015 * 0.015 * 0.01, 1e-15);
  const vp::dem::TriangleMesh tube = cylinder_mesh(0.05, 0.15, 48, false);
  EXPECT_EQ(tube.triangles.size(), 96u);
  EXPECT_NE(vp::dem::mesh_closed_and_oriented_problem(tube), "");
  for (const Eigen::Vector3d& v : tube.vertices)
    EXPECT_NEAR(std::hypot(v.x(), v.y()), 0.05 / std::cos(M_PI / 48), 1e-15);
  EXPECT_THROW(cylinder_mesh(0.0, 0.1, 48, false), std::invalid_argument);
  EXPECT_THROW(cylinder_mesh(0.1, 0.1, 4, false), std::invalid_argument);
}

TEST(VirtualTest, CurveCsvRoundTrips) {
  const std::string path = testing::TempDir() + "/vp_curve_" + std::to_string(getpid()) + ".csv";
  const Curve c{{"time", "force"}, {{0.1, 1.0 / 3.0}, {0.2, -2.5e-7}}};
  write_curve_csv(path, c);
  const CsvTable t = read_numeric_csv(path, {"time", "force"});
  EXPECT_EQ(t.header, c.header);
  EXPECT_EQ(t.rows, c.rows);
  std::filesystem::remove(path);
  EXPECT_THROW(write_curve_csv(path, Curve{{"a"}, {{1.0, 2.0}}}), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));  // a curve that does not fit leaves no file
}
