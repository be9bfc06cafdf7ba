// ROS 1 bags out (ros_bag_writer.h): rosbag::Bag in write mode, one message type per method.
#include "harness/formats/ros_bag_writer.h"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "harness/formats/errors.h"

namespace hallway::harness {

using localizer::Pose2;

namespace {

ros::Time stamp_of(double s) { return ros::Time(std::max(s, 0.0)); }
// A bag's times start at ros::TIME_MIN (1 ns); the header keeps the stamp itself.
ros::Time bag_time(double s) { return std::max(stamp_of(s), ros::TIME_MIN); }

geometry_msgs::Quaternion yaw_quaternion(double theta) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(theta / 2.0);
  q.w = std::cos(theta / 2.0);
  return q;
}

geometry_msgs::Pose pose_msg(const Pose2& p) {
  geometry_msgs::Pose m;
  m.position.x = p.x;
  m.position.y = p.y;
  m.orientation = yaw_quaternion(p.theta);
  return m;
}

std_msgs::Header header(double stamp_s, const std::string& frame_id) {
  std_msgs::Header h;
  h.stamp = stamp_of(stamp_s);
  h.frame_id = frame_id;
  return h;
}

// LaserScan's range_max must be finite (REP 117; hallway's reader and RViz refuse +Inf), but a log
// that states no no-return value has range_max_m = +inf: then just above the scan's farthest
// reading (at least range_min), so that every reading stays a return when read back.
float finite_range_max(const localizer::LaserScan& scan) {
  const float stated = float(scan.range_max_m);
  if (std::isfinite(stated)) return stated;
  float farthest = float(scan.range_min_m);
  for (const float r : scan.ranges_m)
    if (std::isfinite(r)) farthest = std::max(farthest, r);
  return std::nextafter(farthest, std::numeric_limits<float>::infinity());
}

}  // namespace

struct BagWriter::Impl {
  std::filesystem::path path;
  rosbag::Bag bag;
  bool open = false;

  // rosbag's errors (a full disk, a closed bag) as hallway's I/O error naming the bag.
  template <typename Write>
  void guarded(const Write& write) {
    try {
      write();
    } catch (const rosbag::BagException& e) {
      throw IoError(path.string() + ": cannot write the bag: " + e.what());
    }
  }
};

BagWriter::BagWriter(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->guarded([&] {
    impl_->bag.open(path.string(), rosbag::bagmode::Write);
    impl_->bag.setCompression(rosbag::compression::Uncompressed);
  });
  impl_->open = true;
}

BagWriter::~BagWriter() {
  if (!impl_->open) return;
  try {
    impl_->bag.close();
  } catch (...) {  // a destructor that unwinds a failed run: the staging folder goes anyway
  }
}

void BagWriter::close() {
  if (!impl_->open) return;
  impl_->open = false;
  impl_->guarded([&] { impl_->bag.close(); });
}

void BagWriter::scan(const std::string& topic, const localizer::LaserScan& scan, const std::string& frame_id) {
  sensor_msgs::LaserScan m;
  m.header = header(scan.stamp_s, frame_id);
  const std::size_t n = scan.ranges_m.size();
  m.angle_min = float(scan.angle_min_rad);
  m.angle_increment = float(scan.angle_increment_rad);
  m.angle_max = float(scan.angle_min_rad + scan.angle_increment_rad * double(n == 0 ? 0 : n - 1));
  m.range_min = float(scan.range_min_m);
  m.range_max = finite_range_max(scan);
  m.ranges.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float r = scan.ranges_m[i];
    // REP 117: a no-return is +Inf; -Inf (too close) and NaN (an error) stay as they are.
    const bool no_return = r > 0.0f && (std::isinf(r) || double(r) >= scan.range_max_m);
    m.ranges[i] = no_return ? std::numeric_limits<float>::infinity() : r;
  }
  impl_->guarded([&] { impl_->bag.write(topic, bag_time(scan.stamp_s), m); });
}

void BagWriter::odometry(const std::string& topic, double stamp_s, const Pose2& pose, const std::string& frame_id,
                         const std::string& child_frame_id, double tv_mps, double rv_radps) {
  nav_msgs::Odometry m;
  m.header = header(stamp_s, frame_id);
  m.child_frame_id = child_frame_id;
  m.pose.pose = pose_msg(pose);
  m.twist.twist.linear.x = tv_mps;
  m.twist.twist.angular.z = rv_radps;
  impl_->guarded([&] { impl_->bag.write(topic, bag_time(stamp_s), m); });
}

void BagWriter::pose(const std::string& topic, double stamp_s, const Pose2& pose, const std::string& frame_id) {
  geometry_msgs::PoseStamped m;
  m.header = header(stamp_s, frame_id);
  m.pose = pose_msg(pose);
  impl_->guarded([&] { impl_->bag.write(topic, bag_time(stamp_s), m); });
}

void BagWriter::static_transform(double stamp_s, const std::string& parent, const std::string& child,
                                 const Pose2& T_parent_child) {
  geometry_msgs::TransformStamped t;
  t.header = header(stamp_s, parent);
  t.child_frame_id = child;
  t.transform.translation.x = T_parent_child.x;
  t.transform.translation.y = T_parent_child.y;
  t.transform.rotation = yaw_quaternion(T_parent_child.theta);
  tf2_msgs::TFMessage m;
  m.transforms.push_back(t);
  // Latched, as tf2_ros's StaticTransformBroadcaster publishes it: `rosbag play` then latches it too.
  auto connection = boost::make_shared<ros::M_string>();
  (*connection)["topic"] = "/tf_static";
  (*connection)["type"] = ros::message_traits::datatype<tf2_msgs::TFMessage>();
  (*connection)["md5sum"] = ros::message_traits::md5sum<tf2_msgs::TFMessage>();
  (*connection)["message_definition"] = ros::message_traits::definition<tf2_msgs::TFMessage>();
  (*connection)["latching"] = "1";
  (*connection)["callerid"] = "/hallway";
  impl_->guarded([&] { impl_->bag.write("/tf_static", bag_time(stamp_s), m, connection); });
}

}  // namespace hallway::harness
