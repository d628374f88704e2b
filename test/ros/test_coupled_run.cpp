// rostest: the coupled run over topics (launch/coupled.launch with the case of the .test file).
// Waits until mbd_node's /clock reaches the end of the case, reads its coupling record
// (<output_dir>/coupling.csv: every step's body state and DEM wrench, 17 digits) and checks
//   - PlateOnSlider: the plate comes to rest where the DEM force equals its weight (2 %), and
//     the ROS run equals the in-process run of the same case byte for byte;
//   - TowedWheel: the free wheel spins up to v/r (5 %) and sinks a non-zero, bounded depth; its
//     dem/wrench/wheel (geometry_msgs/WrenchStamped) is the record's world-frame wrench in the
//     spinning wheel's own frame, and /diagnostics carries dem_node's progress.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/WrenchStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <virtual_planter/SeedStates.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "virtual_planter/coupling/coupled_run.hpp"
#include "virtual_planter/ros/node_params.hpp"

namespace {

// One row of the record: step, time, body, then 19 numbers (x..z, qw..qz, v, w, f, t).
struct Row {
  long step = 0;
  double time = 0.0;
  std::string body;
  std::vector<double> v;
};

std::vector<Row> read_record(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    Row r;
    std::getline(ss, cell, ',');
    r.step = std::stol(cell);
    std::getline(ss, cell, ',');
    r.time = std::stod(cell);
    std::getline(ss, r.body, ',');
    while (std::getline(ss, cell, ',')) r.v.push_back(std::stod(cell));
    rows.push_back(r);
  }
  return rows;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Column indices of Row::v.
enum { kZ = 2, kVx = 7, kVz = 9, kWy = 11, kFz = 15 };

class CoupledRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ros::NodeHandle nh, pnh("~");
    params_ = new vp::ros_io::NodeParams(vp::ros_io::load_node_params(nh, pnh));
    const double end = params_->coupled.duration;
    double last = -1.0;
    ros::Subscriber sub = nh.subscribe<rosgraph_msgs::Clock>(
        "/clock", 100, [&](const rosgraph_msgs::Clock::ConstPtr& m) { last = m->clock.toSec(); });
    ros::Subscriber cloud_sub = nh.subscribe<sensor_msgs::PointCloud2>(
        "dem/soil_cloud", 10, [&](const sensor_msgs::PointCloud2::ConstPtr& m) { cloud_ = *m; });
    ros::Subscriber seeds_sub = nh.subscribe<virtual_planter::SeedStates>(
        "dem/seed_states", 1000, [&](const virtual_planter::SeedStates::ConstPtr& m) {
          seed_stamps_.push_back(m->header.stamp.toSec());
        });
    ros::Subscriber wrench_sub = nh.subscribe<geometry_msgs::WrenchStamped>(
        "dem/wrench/" + params_->coupled.dem.bodies[0].link, 1000,
        [&](const geometry_msgs::WrenchStamped::ConstPtr& m) { wrenches_.push_back(*m); });
    ros::Subscriber status_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
          for (const auto& st : m->status)
            if (st.name == "virtual_planter: dem_node") status_ = st;
        });
    ros::Subscriber joints_sub = nh.subscribe<sensor_msgs::JointState>(
        "joint_states", 1000, [&](const sensor_msgs::JointState::ConstPtr& m) { joints_ = *m; });
    const double h = params_->coupled.mbd.settings.time_step;
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(600.0);
    while (ros::ok() && last < end - 0.5 * h && ros::WallTime::now() < deadline) {
      ros::spinOnce();
      ros::WallDuration(0.05).sleep();
    }
    finished_ = last >= end - 0.5 * h;
    for (int k = 0; k < 20; ++k) {  // the last messages after the last /clock
      ros::spinOnce();
      ros::WallDuration(0.05).sleep();
    }
    rows_ = new std::vector<Row>(read_record(params_->output_dir + "/coupling.csv"));
  }
  static void TearDownTestSuite() {
    delete params_;
    delete rows_;
  }
  // Rows of the last `seconds` of the run.
  std::vector<Row> tail(double seconds) const {
    std::vector<Row> out;
    for (const Row& r : *rows_)
      if (r.time >= params_->coupled.duration - seconds) out.push_back(r);
    return out;
  }
  static double mean(const std::vector<Row>& rows, int column) {
    double s = 0.0;
    for (const Row& r : rows) s += r.v[column];
    return rows.empty() ? NAN : s / rows.size();
  }

  static vp::ros_io::NodeParams* params_;
  static std::vector<Row>* rows_;
  static bool finished_;
  static sensor_msgs::PointCloud2 cloud_;
  static std::vector<double> seed_stamps_;
  static sensor_msgs::JointState joints_;
  static std::vector<geometry_msgs::WrenchStamped> wrenches_;
  static diagnostic_msgs::DiagnosticStatus status_;
};

vp::ros_io::NodeParams* CoupledRun::params_ = nullptr;
std::vector<Row>* CoupledRun::rows_ = nullptr;
bool CoupledRun::finished_ = false;
sensor_msgs::PointCloud2 CoupledRun::cloud_;
std::vector<double> CoupledRun::seed_stamps_;
sensor_msgs::JointState CoupledRun::joints_;
std::vector<geometry_msgs::WrenchStamped> CoupledRun::wrenches_;
diagnostic_msgs::DiagnosticStatus CoupledRun::status_;

using PlateOnSlider = CoupledRun;
using TowedWheel = CoupledRun;

TEST_F(PlateOnSlider, RestsWhereTheDemForceEqualsItsWeight) {
  ASSERT_TRUE(finished_) << "mbd_node's /clock did not reach the end of the case";
  ASSERT_EQ(std::int64_t(rows_->size()), vp::coupling::step_count(params_->coupled));
  const double weight = 4.0 * 9.81;  // urdf/cases/plate_on_slider.urdf: 4 kg
  // It fell: it touched the bed and sank below its start.
  EXPECT_LT(rows_->back().v[kZ], 0.01 - 0.005);
  const std::vector<Row> last = tail(0.1);
  EXPECT_NEAR(mean(last, kFz), weight, 0.02 * weight);
  // At rest: the mean speed over the last 0.1 s is below 1 cm/s.
  double speed = 0.0;
  for (const Row& r : last) speed += std::abs(r.v[kVz]) / last.size();
  EXPECT_LT(speed, 0.01);
}

TEST_F(PlateOnSlider, RosRunEqualsTheInProcessRun) {
  ASSERT_TRUE(finished_);
  const auto& p = *params_;
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("vp_in_process_" + std::to_string(getpid())))
          .string();
  std::filesystem::create_directories(dir);
  {
    vp::coupling::MbdSide mbd(p.coupled, p.robot_description, "robot_description", p.package_root);
    vp::coupling::DemSide dem(
        p.coupled,
        vp::mbd::collision_shapes(p.robot_description, "robot_description", p.package_root));
    vp::coupling::CouplingRecord record(dir + "/coupling.csv");
    vp::coupling::run_in_process(mbd, dem,
                                 [&](const auto& s, const auto& w) { record.write(s, w); });
  }
  const std::string ros_text = read_text(p.output_dir + "/coupling.csv");
  const std::string local_text = read_text(dir + "/coupling.csv");
  EXPECT_GT(ros_text.size(), 1000u);
  EXPECT_TRUE(ros_text == local_text) << "the ROS record differs from the in-process record";
  std::filesystem::remove_all(dir);
}

TEST_F(PlateOnSlider, PublishesTheSoilCloudSeedStatesAndJointStates) {
  ASSERT_TRUE(finished_);
  const auto& c = params_->coupled;
  // dem/soil_cloud: x, y, z float32, one row, frame world, every point inside the bin.
  ASSERT_EQ(cloud_.fields.size(), 3u);
  EXPECT_EQ(cloud_.fields[0].name, "x");
  EXPECT_EQ(cloud_.fields[2].name, "z");
  EXPECT_EQ(cloud_.fields[1].datatype, sensor_msgs::PointField::FLOAT32);
  EXPECT_EQ(cloud_.height, 1u);
  EXPECT_EQ(cloud_.header.frame_id, "world");
  EXPECT_GT(cloud_.width, 1000u);  // about 3400 spheres, stride 1
  ASSERT_EQ(cloud_.data.size(), std::size_t(cloud_.width) * cloud_.point_step);
  const double r = c.dem.bed.size.mean_radius * (1 + c.dem.bed.size.spread);
  sensor_msgs::PointCloud2ConstIterator<float> x(cloud_, "x"), z(cloud_, "z");
  for (; x != x.end(); ++x, ++z) {
    EXPECT_GE(*x, -r);
    EXPECT_LE(*x, c.dem.bed.length + r);
    EXPECT_GE(*z, -c.dem.bed.depth - r);
    EXPECT_LE(*z, c.dem.wall_height);
  }
  // dem/seed_states at 50 Hz of sim time: one message per 20 ms boundary crossed in 0.4 s (the
  // last boundary falls on the end, where the summed MBD time may stop just short of it).
  EXPECT_NEAR(double(seed_stamps_.size()), c.duration * c.dem.seed_state_rate, 1.0);
  for (std::size_t i = 1; i < seed_stamps_.size(); ++i)
    EXPECT_NEAR(seed_stamps_[i] - seed_stamps_[i - 1], 1.0 / c.dem.seed_state_rate, 1e-3);
  // joint_states: the slider, and the last message is the end of the run.
  ASSERT_EQ(joints_.name, std::vector<std::string>{"slider"});
  EXPECT_NEAR(joints_.header.stamp.toSec(), c.duration, 1e-6);
}

TEST_F(TowedWheel, SpinsUpToVOverRAndSinksABoundedDepth) {
  ASSERT_TRUE(finished_) << "mbd_node's /clock did not reach the end of the case";
  const double v = 0.3, r = 0.1;  // config/cases/towed_wheel.yaml, urdf/cases/towed_wheel.urdf
  const std::vector<Row> last = tail(0.2);
  EXPECT_NEAR(mean(last, kVx), v, 1e-9);
  EXPECT_NEAR(mean(last, kWy), v / r, 0.05 * v / r);
  // Sinkage: from the height at first contact to the mean height over the last 0.2 s.
  double contact_z = NAN;
  for (const Row& row : *rows_)
    if (row.v[kFz] > 0.0) {
      contact_z = row.v[kZ];
      break;
    }
  ASSERT_TRUE(std::isfinite(contact_z)) << "the wheel never touched the bed";
  const double sinkage = contact_z - mean(last, kZ);
  EXPECT_GT(sinkage, 0.5e-3);
  EXPECT_LT(sinkage, 0.25 * r);
  std::cout << "towed wheel: omega " << mean(last, kWy) << " rad/s (v/r = " << v / r
            << "), sinkage " << sinkage * 1e3 << " mm\n";
}

TEST_F(TowedWheel, PublishesWrenchStampedInTheLinkFrameAndDiagnostics) {
  ASSERT_TRUE(finished_);
  // At 200 Hz of sim time over 0.7 s; each is the record's wrench at its stamp (the state's
  // time t_k), rotated into the wheel's frame: f_link = R^T f_world.
  ASSERT_GT(wrenches_.size(), 100u);
  std::size_t checked = 0;
  for (const auto& m : wrenches_) {
    EXPECT_EQ(m.header.frame_id, "wheel");
    for (const Row& r : *rows_) {
      if (std::abs(r.time - m.header.stamp.toSec()) > 1e-7) continue;
      const Eigen::Matrix3d to_link =
          Eigen::Quaterniond(r.v[3], r.v[4], r.v[5], r.v[6]).toRotationMatrix().transpose();
      const Eigen::Vector3d f = to_link * Eigen::Vector3d(r.v[13], r.v[14], r.v[15]);
      const Eigen::Vector3d t = to_link * Eigen::Vector3d(r.v[16], r.v[17], r.v[18]);
      const double tol = 1e-9 * (1.0 + f.norm() + t.norm());
      EXPECT_NEAR(m.wrench.force.x, f.x(), tol);
      EXPECT_NEAR(m.wrench.force.z, f.z(), tol);
      EXPECT_NEAR(m.wrench.torque.y, t.y(), tol);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100u);
  // /diagnostics: dem_node's last status is the end of the run.
  std::map<std::string, std::string> kv;
  for (const auto& v : status_.values) kv[v.key] = v.value;
  EXPECT_EQ(status_.level, diagnostic_msgs::DiagnosticStatus::OK) << status_.message;
  EXPECT_NEAR(std::stod(kv["sim_time"]), params_->coupled.duration, 1e-6);
  EXPECT_EQ(kv["end_time"], "0.7");
  EXPECT_GT(std::stod(kv["particle_steps_per_s"]), 1e5);
  EXPECT_GT(std::stod(kv["real_time_factor"]), 0.0);
  EXPECT_NEAR(std::stod(kv["eta"]), 0.0, 1e-6);  // the summed MBD time may stop just short
  EXPECT_EQ(kv["lost_particles"], "0");
  EXPECT_EQ(kv["paused"], "false");
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_coupled_run");
  return RUN_ALL_TESTS();
}
