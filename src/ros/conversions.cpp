#include "virtual_planter/ros/conversions.hpp"

#include <sensor_msgs/point_cloud2_iterator.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>

namespace vp::ros_io {

namespace {

geometry_msgs::Pose pose_msg(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  geometry_msgs::Pose m;
  m.position.x = p.x();
  m.position.y = p.y();
  m.position.z = p.z();
  m.orientation.w = q.w();
  m.orientation.x = q.x();
  m.orientation.y = q.y();
  m.orientation.z = q.z();
  return m;
}

geometry_msgs::Twist twist_msg(const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  geometry_msgs::Twist m;
  m.linear.x = v.x();
  m.linear.y = v.y();
  m.linear.z = v.z();
  m.angular.x = w.x();
  m.angular.y = w.y();
  m.angular.z = w.z();
  return m;
}

Eigen::Vector3d vec(const geometry_msgs::Vector3& m) {
  return {m.x, m.y, m.z};
}
Eigen::Vector3d vec(const geometry_msgs::Point& m) {
  return {m.x, m.y, m.z};
}
Eigen::Quaterniond quat(const geometry_msgs::Quaternion& m) {
  return Eigen::Quaterniond(m.w, m.x, m.y, m.z);
}

void emit(YAML::Emitter& out, const XmlRpc::XmlRpcValue& v) {
  XmlRpc::XmlRpcValue& m = const_cast<XmlRpc::XmlRpcValue&>(v);  // XmlRpc's getters are non-const
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeStruct:
      out << YAML::BeginMap;
      for (auto& [key, value] : m) out << YAML::Key << key << YAML::Value, emit(out, value);
      out << YAML::EndMap;
      break;
    case XmlRpc::XmlRpcValue::TypeArray:
      out << YAML::Flow << YAML::BeginSeq;
      for (int i = 0; i < m.size(); ++i) emit(out, m[i]);
      out << YAML::EndSeq;
      break;
    case XmlRpc::XmlRpcValue::TypeBoolean:
      out << (static_cast<bool>(m) ? "true" : "false");
      break;
    case XmlRpc::XmlRpcValue::TypeInt:
      out << static_cast<int>(m);
      break;
    case XmlRpc::XmlRpcValue::TypeDouble: {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(m));
      out << buf;
      break;
    }
    case XmlRpc::XmlRpcValue::TypeString:
      out << static_cast<std::string>(m);
      break;
    default:
      out << YAML::Null;
  }
}

}  // namespace

geometry_msgs::Vector3 vector_msg(const Eigen::Vector3d& v) {
  geometry_msgs::Vector3 m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}

geometry_msgs::Point point_msg(const Eigen::Vector3d& v) {
  geometry_msgs::Point m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}

std_msgs::Header world_header(double time) {
  std_msgs::Header h;
  h.stamp = ros::Time(time);
  h.frame_id = "world";
  return h;
}

virtual_planter::BodyStates to_msg(const coupling::StepStates& s) {
  virtual_planter::BodyStates m;
  m.header = world_header(s.time);
  m.step = std::uint64_t(s.step);
  m.time = s.time;
  m.duration = s.duration;
  for (const auto& b : s.bodies) {
    virtual_planter::BodyState bm;
    bm.name = b.name;
    bm.pose = pose_msg(b.position, b.orientation);
    bm.twist = twist_msg(b.linear_velocity, b.angular_velocity);
    m.bodies.push_back(bm);
  }
  for (const auto& r : s.releases) {
    virtual_planter::SeedRelease rm;
    rm.time = r.time;
    rm.seed = r.seed;
    rm.shape = r.shape;
    rm.pose = pose_msg(r.position, r.orientation);
    rm.twist = twist_msg(r.linear_velocity, r.angular_velocity);
    m.releases.push_back(rm);
  }
  return m;
}

coupling::StepStates from_msg(const virtual_planter::BodyStates& m) {
  coupling::StepStates s;
  s.step = std::int64_t(m.step);
  s.time = m.time;
  s.duration = m.duration;
  for (const auto& b : m.bodies)
    s.bodies.push_back({b.name, vec(b.pose.position), quat(b.pose.orientation), vec(b.twist.linear),
                        vec(b.twist.angular)});
  for (const auto& r : m.releases)
    s.releases.push_back({r.time, r.seed, r.shape, vec(r.pose.position), quat(r.pose.orientation),
                          vec(r.twist.linear), vec(r.twist.angular)});
  return s;
}

virtual_planter::BodyWrenches to_msg(const coupling::StepWrenches& w) {
  virtual_planter::BodyWrenches m;
  m.header = world_header(w.end_time);
  m.step = std::uint64_t(w.step);
  for (const auto& b : w.bodies) {
    virtual_planter::BodyWrench bm;
    bm.name = b.name;
    bm.force = vector_msg(b.force);
    bm.torque = vector_msg(b.torque);
    m.bodies.push_back(bm);
  }
  return m;
}

coupling::StepWrenches from_msg(const virtual_planter::BodyWrenches& m) {
  coupling::StepWrenches w;
  w.step = std::int64_t(m.step);
  w.end_time = m.header.stamp.toSec();
  for (const auto& b : m.bodies) w.bodies.push_back({b.name, vec(b.force), vec(b.torque)});
  return w;
}

virtual_planter::SeedStates seeds_msg(const std::vector<coupling::SeedSnapshot>& seeds,
                                      double time) {
  virtual_planter::SeedStates m;
  m.header = world_header(time);
  for (const auto& s : seeds) {
    virtual_planter::SeedState sm;
    sm.id = s.id;
    sm.shape = s.shape;
    sm.pose = pose_msg(s.position, s.orientation);
    sm.twist = twist_msg(s.linear_velocity, s.angular_velocity);
    m.seeds.push_back(sm);
  }
  return m;
}

geometry_msgs::WrenchStamped wrench_msg(const coupling::BodyWrenchData& w,
                                        const Eigen::Quaterniond& link_to_world, double time) {
  geometry_msgs::WrenchStamped m;
  m.header = world_header(time);
  m.header.frame_id = w.name;
  const Eigen::Matrix3d to_link = link_to_world.toRotationMatrix().transpose();
  m.wrench.force = vector_msg(to_link * w.force);
  m.wrench.torque = vector_msg(to_link * w.torque);
  return m;
}

diagnostic_msgs::DiagnosticArray status_msg(
    const std::string& name, const coupling::RunProgress& p, const std::string& warning,
    const std::vector<std::pair<std::string, std::string>>& extra, double time) {
  diagnostic_msgs::DiagnosticStatus st;
  st.name = name;
  st.hardware_id = "virtual_planter";
  st.level = warning.empty() ? diagnostic_msgs::DiagnosticStatus::OK
                             : diagnostic_msgs::DiagnosticStatus::WARN;
  st.message = warning.empty() ? "running" : warning;
  auto add = [&](const std::string& key, const std::string& value) {
    diagnostic_msgs::KeyValue kv;
    kv.key = key;
    kv.value = value;
    st.values.push_back(kv);
  };
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return std::string(buf);
  };
  add("sim_time", num(p.sim_time));
  add("end_time", num(p.end_time));
  add("real_time_factor", num(p.real_time_factor));
  add("particle_steps_per_s", num(p.particle_steps_per_s));
  add("eta", num(p.eta));
  for (const auto& [k, v] : extra) add(k, v);
  diagnostic_msgs::DiagnosticArray a;
  a.header = world_header(time);
  a.status.push_back(st);
  return a;
}

visualization_msgs::MarkerArray seed_markers(const std::vector<coupling::SeedSnapshot>& seeds,
                                             double time) {
  visualization_msgs::Marker m;
  m.header = world_header(time);
  m.ns = "seeds";
  m.id = 0;
  m.type = visualization_msgs::Marker::SPHERE_LIST;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 0.008;
  m.color.r = 0.95f;
  m.color.g = 0.8f;
  m.color.b = 0.2f;
  m.color.a = 1.0f;
  for (const coupling::SeedSnapshot& s : seeds) m.points.push_back(point_msg(s.position));
  visualization_msgs::MarkerArray a;
  a.markers.push_back(m);
  return a;
}

sensor_msgs::PointCloud2 cloud_msg(const std::vector<Eigen::Vector3f>& points, double time) {
  sensor_msgs::PointCloud2 m;
  m.header = world_header(time);
  sensor_msgs::PointCloud2Modifier mod(m);
  mod.setPointCloud2FieldsByString(1, "xyz");
  mod.resize(points.size());
  sensor_msgs::PointCloud2Iterator<float> x(m, "x"), y(m, "y"), z(m, "z");
  for (const auto& p : points) {
    *x = p.x();
    *y = p.y();
    *z = p.z();
    ++x, ++y, ++z;
  }
  return m;
}

std::string to_yaml(const XmlRpc::XmlRpcValue& v) {
  YAML::Emitter out;
  emit(out, v);
  return out.c_str();
}

}  // namespace vp::ros_io
