// ros_io::frame_x on a tf2 buffer (no master needed): the x of a frame at a stamp is tf's
// interpolation between the transforms around it; a stamp before the first transform is marked
// so (it never will have one), one past the newest is not (it may still come); `latest` takes
// the newest.
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <tf2/buffer_core.h>

#include "virtual_planter/ros/metrics_feed.hpp"

namespace {

void add(tf2::BufferCore& tf, double t, double x) {
  geometry_msgs::TransformStamped m;
  m.header.frame_id = "world";
  m.header.stamp = ros::Time(t);
  m.child_frame_id = "press_wheel";
  m.transform.translation.x = x;
  m.transform.rotation.w = 1.0;
  tf.setTransform(m, "test");
}

}  // namespace

TEST(FrameX, InterpolatesBetweenTransformsAndTellsBeforeFromNotYet) {
  tf2::BufferCore tf;
  add(tf, 1.0, 0.5);
  add(tf, 2.0, 1.5);
  const auto mid = vp::ros_io::frame_x(tf, "press_wheel", ros::Time(1.25), false);
  ASSERT_TRUE(mid.x);
  EXPECT_DOUBLE_EQ(*mid.x, 0.75);
  const auto before = vp::ros_io::frame_x(tf, "press_wheel", ros::Time(0.5), false);
  EXPECT_FALSE(before.x);
  EXPECT_TRUE(before.before_first);
  const auto not_yet = vp::ros_io::frame_x(tf, "press_wheel", ros::Time(2.5), false);
  EXPECT_FALSE(not_yet.x);
  EXPECT_FALSE(not_yet.before_first);
  const auto latest = vp::ros_io::frame_x(tf, "press_wheel", ros::Time(2.5), true);
  ASSERT_TRUE(latest.x);
  EXPECT_DOUBLE_EQ(*latest.x, 1.5);
  // The run's first instant precedes every transform; an unknown frame is neither.
  EXPECT_TRUE(vp::ros_io::frame_x(tf, "press_wheel", ros::Time(), false).before_first);
  const auto unknown = vp::ros_io::frame_x(tf, "share", ros::Time(1.5), false);
  EXPECT_FALSE(unknown.x);
  EXPECT_FALSE(unknown.before_first);
}
