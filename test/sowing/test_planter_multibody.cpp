// The generated planter (urdf/planter.urdf with config/planter.yaml's springs, stops and drive)
// on the Bullet multibody: the hanger spring's preload holds the front beam on its depth stop
// (the working depth comes from stop and preload), and the traction frame holds the commanded
// 1.11 m/s within 0.5 % while a 500 N draught force acts on the furrower.
#include <gtest/gtest.h>

#include "virtual_planter/config/config_node.hpp"
#include "virtual_planter/mbd/multibody.hpp"
#include "virtual_planter/mbd/multibody_settings.hpp"
#include "virtual_planter/sowing/planter_geometry.hpp"

TEST(PlanterMultibody, RestsOnItsDepthStopAndHoldsSpeedUnderDraught) {
  const std::string root = VP_SOURCE_DIR;
  const auto yaml = vp::config::ConfigNode::load_file(root + "/config/planter.yaml");
  const vp::mbd::MultibodySettings settings = vp::mbd::load_multibody_settings(yaml);
  const auto layout = vp::sowing::planter_layout(vp::sowing::load_planter_geometry(yaml));
  auto mb = vp::mbd::Multibody::from_file(root + "/urdf/planter.urdf", root, settings);
  const int furrower = mb.link_index("furrower");
  const double speed = 1.11;
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {  // 1.5 s
    mb.apply_wrench(furrower, Eigen::Vector3d(-500.0, 0, 0), Eigen::Vector3d::Zero());
    mb.step();
    if (mb.time() > 0.5)
      worst = std::max(worst, std::abs(mb.joint_state("traction_x").velocity / speed - 1.0));
  }
  EXPECT_LT(worst, 0.005);
  const double hanger = mb.joint_state("hanger").position;
  // On the stop: within the penalty's small give of the lower limit (1e-3 rad is under 0.5 mm
  // at the share tip, 0.5 m from the hanger).
  EXPECT_NEAR(hanger, layout.hanger_lower, 1e-3);
  EXPECT_LT(std::abs(mb.joint_state("hanger").velocity), 1e-3);
}

TEST(PlanterMultibody, LoopMakesTheDiscsFollowThePressWheel) {
  // config/planter.yaml's loop joint closes the four-bar beams - coverer linkage - coverer
  // link - press-wheel arm (planter_geometry.hpp). Lifted by a vertical force on its axle, the
  // press wheel takes the discs with it at the four-bar's velocity ratio: with A, B the
  // coverer's and the arm's pivots and C, D the link's front and rear pins, the link's length
  // stays, (v_D - v_C) . (D - C) = 0 with v = w y x r, so
  //   w_coverer / w_arm = [(y x (D - B)) . (D - C)] / [(y x (C - A)) . (D - C)].
  // The loop stays closed (pin gap < 0.1 mm) throughout. 300 N and 350 N hold the linkage near
  // its working pose, off the stops.
  const std::string root = VP_SOURCE_DIR;
  const auto yaml = vp::config::ConfigNode::load_file(root + "/config/planter.yaml");
  const vp::mbd::MultibodySettings settings = vp::mbd::load_multibody_settings(yaml);
  ASSERT_EQ(settings.loops.size(), 1u);
  auto mb = vp::mbd::Multibody::from_file(root + "/urdf/planter.urdf", root, settings);
  const int wheel = mb.link_index("press_wheel");
  double worst_gap = 0.0;
  auto settle = [&](double lift) {
    for (int k = 0; k < 4000; ++k) {  // 1.2 s
      mb.apply_wrench(wheel, Eigen::Vector3d(0, 0, lift), Eigen::Vector3d::Zero());
      mb.step();
      worst_gap = std::max(worst_gap, mb.loop_states().at(0).gap);
    }
    return std::pair{mb.joint_state("press_wheel_arm_pivot").position,
                     mb.joint_state("coverer_pivot").position};
  };
  auto ratio = [&]() {
    const auto at = [&](const char* link) { return mb.link_state(mb.link_index(link)).position; };
    const Eigen::Vector3d a = at("coverer_linkage"), b = at("press_wheel_arm"),
                          c = at("coverer_link"), d = at("coverer_link_pin");
    const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
    return y.cross(d - b).dot(d - c) / y.cross(c - a).dot(d - c);
  };
  const auto [arm1, cov1] = settle(300.0);
  const double ratio1 = ratio();
  const auto [arm2, cov2] = settle(350.0);
  const double expected = 0.5 * (ratio1 + ratio());
  const double measured = (cov2 - cov1) / (arm2 - arm1);
  std::printf(
      "planter loop: arm %.5f -> %.5f rad, coverer %.5f -> %.5f rad; d(coverer)/d(arm) %.4f, "
      "four-bar %.4f; worst pin gap %.2e m\n",
      arm1, arm2, cov1, cov2, measured, expected, worst_gap);
  // Off the stops (the joint ranges of config/planter.yaml), lifted further by the larger force.
  for (double q : {arm1, arm2}) EXPECT_TRUE(q > -5 * M_PI / 180 && q < 25 * M_PI / 180) << q;
  for (double q : {cov1, cov2}) EXPECT_TRUE(q > -15 * M_PI / 180 && q < 20 * M_PI / 180) << q;
  EXPECT_GT(arm2 - arm1, 0.01);
  EXPECT_NEAR(measured / expected, 1.0, 0.01);
  EXPECT_LT(worst_gap, 1e-4);
}
