// PlanterModel: the whole config/planter.yaml is checked, the metering wheel turns at
// 2 pi v / (cells s) and one seed is released per plant spacing of travel.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "virtual_planter/config/config_error.hpp"
#include "virtual_planter/sowing/planter_model.hpp"

#include "temp_files.hpp"

TEST(PlanterModel, MeterReleasesOneSeedPerSpacingOfTravel) {
  const std::string root = VP_SOURCE_DIR;
  vp::sowing::PlanterModel m(root + "/config/planter.yaml", root + "/urdf/planter.urdf", root,
                             0.24);
  std::vector<double> times;
  for (int k = 0; k < 6000; ++k)  // 1.8 s: 0.2 s ramp to 1.11 m/s, then constant
    for (const auto& r : m.step()) times.push_back(r.time);
  const double travel = m.multibody().joint_state("traction_x").position;
  EXPECT_NEAR(m.ground_speed(), 1.11, 1e-9);
  EXPECT_EQ(int(times.size()), int(travel / 0.24));
  // At constant speed the releases are 0.24 / 1.11 s apart.
  ASSERT_GT(times.size(), 4u);
  for (std::size_t k = times.size() - 3; k < times.size(); ++k)
    EXPECT_NEAR(times[k] - times[k - 1], 0.24 / 1.11, 1e-9);
  EXPECT_NEAR(m.multibody().joint_state("metering_wheel_shaft").velocity,
              2 * M_PI * 1.11 / (18 * 0.24), 1e-6);
}

TEST(PlanterModel, UnknownKeyAnywhereInThePlanterFileIsAnError) {
  const std::string root = VP_SOURCE_DIR;
  std::stringstream text;
  text << std::ifstream(root + "/config/planter.yaml").rdbuf();
  const std::string path = vp::test::temp_path("planter", "bad.yaml");
  std::ofstream(path) << text.str() << "\nseed_meter_typo: 1\n";
  try {
    vp::sowing::PlanterModel m(path, root + "/urdf/planter.urdf", root, 0.24);
    ADD_FAILURE() << "accepted";
  } catch (const vp::config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": key 'seed_meter_typo' is not known here (misspelt or misplaced?)");
  }
}
