// ROS 1 bags into the replay's log (ros_bag.h): rosbag_storage's View in time order, one pass for
// /tf_static (the mount) and one for the scans and the odometry.
#include "harness/formats/ros_bag.h"

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <boost/make_shared.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <new>
#include <set>
#include <string>
#include <vector>

#include "harness/formats/ros_bag_records.h"
#include "localizer/pose2.h"

namespace hallway::harness {

using localizer::Pose2;

namespace {

// The planar part of a 3D transform, and how far it tilts the plane.
struct PlanarTf {
  Pose2 pose;
  double tilt_rad = 0.0;  // the larger of |roll| and |pitch|
};

PlanarTf planar(const geometry_msgs::Transform& t) {
  const auto& q = t.rotation;
  const double roll = std::atan2(2.0 * (q.w * q.x + q.y * q.z), 1.0 - 2.0 * (q.x * q.x + q.y * q.y));
  const double pitch = std::asin(std::clamp(2.0 * (q.w * q.y - q.z * q.x), -1.0, 1.0));
  const double yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  return {{t.translation.x, t.translation.y, yaw}, std::max(std::abs(roll), std::abs(pitch))};
}

// A message's serialized bytes walked before rosbag deserializes it: ROS's deserializer sizes a
// vector or string by its length field before it checks that the bytes are there, so a hostile
// `ranges` length of 2^30 allocated 4.3 GB before "Buffer Overrun". Each length must fit in what
// is left of the message (which is at most kMaxBagMessageBytes).
class SerializedWalk {
 public:
  explicit SerializedWalk(const rosbag::MessageInstance& m) {
    const std::uint32_t size = m.size();
    if (size > kMaxBagMessageBytes) {
      problem_ = std::to_string(size) + " bytes, more than a replay reads in one message";
      return;
    }
    bytes_.resize(size);
    ros::serialization::OStream out(bytes_.data(), size);
    m.write(out);
  }
  // The walked bytes deserialized as T (call after the walk found no problem): the message is
  // read from the bag once, not again by MessageInstance::instantiate.
  template <typename T>
  boost::shared_ptr<T> message() const {
    auto msg = boost::make_shared<T>();
    ros::serialization::IStream in(const_cast<std::uint8_t*>(bytes_.data()), std::uint32_t(bytes_.size()));
    ros::serialization::deserialize(in, *msg);
    return msg;
  }

  // "" when every length of the message fits, else why not.
  std::string laser_scan() {
    header();
    skip(7 * 4);  // angle_min, angle_max, angle_increment, time_increment, scan_time, range_min, range_max
    array(4);     // ranges
    array(4);     // intensities
    return end();
  }
  std::string odometry() {
    header();
    string();            // child_frame_id
    skip((7 + 36) * 8);  // pose, covariance
    skip((6 + 36) * 8);  // twist, covariance
    return end();
  }
  std::string tf_message() {
    const std::uint32_t n = u32();
    for (std::uint32_t i = 0; i < n && problem_.empty(); ++i) {
      header();
      string();     // child_frame_id
      skip(7 * 8);  // translation, rotation
    }
    return end();
  }

 private:
  std::uint32_t u32() {
    std::uint32_t v = 0;
    if (need(4)) std::memcpy(&v, bytes_.data() + at_, 4);
    at_ += 4;
    return v;
  }
  bool need(std::uint64_t n) {
    if (problem_.empty() && at_ + n > bytes_.size())
      problem_ = "a length field asks for more bytes than the message holds (" + std::to_string(bytes_.size()) + ")";
    return problem_.empty();
  }
  void skip(std::uint64_t n) {
    if (need(n)) at_ += n;
  }
  void string() { skip(u32()); }
  void array(std::uint64_t element) { skip(std::uint64_t(u32()) * element); }
  void header() {
    skip(3 * 4);  // seq, stamp
    string();     // frame_id
  }
  std::string end() const {
    if (!problem_.empty()) return problem_;
    return at_ == bytes_.size() ? "" : "the message has bytes its type does not account for";
  }

  std::vector<std::uint8_t> bytes_;
  std::uint64_t at_ = 0;
  std::string problem_;
};

struct OdometryReading {
  double stamp_s = 0.0;
  double received_s = 0.0;
  Pose2 pose;
  double tv_mps = 0.0;
  double rv_radps = 0.0;
};

class BagLoader {
 public:
  BagLoader(std::string path, BagReaderConfig config) : path_(std::move(path)), config_(std::move(config)) {}

  CarmenLog load() {
    check_bag_records(path_);  // rosbag trusts the bag's lengths and positions (ros_bag_records.h)
    rosbag::Bag bag;
    bag.open(path_, rosbag::bagmode::Read);
    read_static(bag);
    read_stream(bag);
    bag.close();
    return assemble();
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw LogError(path_ + ": " + where + ": " + what);
  }

  static std::string nth(const std::string& topic, std::size_t k) {
    return topic + " message " + std::to_string(k + 1);
  }

  // The message as type T, its serialized lengths checked first (SerializedWalk); a message of
  // another type is an error naming the topic.
  template <typename T>
  boost::shared_ptr<T> checked(const rosbag::MessageInstance& m, const std::string& topic, const std::string& type,
                               const std::string& where) const {
    if (m.getDataType() != type) fail(topic, "is " + m.getDataType() + ", expected " + type);
    // instantiate's own check: the definition's MD5, "*" for any.
    const std::string md5 = m.getMD5Sum();
    if (md5 != "*" && md5 != ros::message_traits::MD5Sum<T>::value())
      fail(topic, "is " + m.getDataType() + " of another definition (MD5 " + md5 + "), expected " + type);
    SerializedWalk walk(m);
    const std::string problem = type == "sensor_msgs/LaserScan" ? walk.laser_scan()
                                : type == "nav_msgs/Odometry"   ? walk.odometry()
                                                                : walk.tf_message();
    if (!problem.empty()) fail(where.empty() ? topic : where, problem);
    return walk.message<T>();
  }

  void check_pose(const Pose2& p, const std::string& where) const {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) fail(where, "a pose that is not finite");
    if (std::abs(p.x) > kMaxLogPositionM || std::abs(p.y) > kMaxLogPositionM) fail(where, "a position beyond ±1e6 m");
  }

  void read_static(rosbag::Bag& bag) {
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{"/tf_static"}));
    for (const rosbag::MessageInstance& m : view) {
      const auto tf = checked<tf2_msgs::TFMessage>(m, "/tf_static", "tf2_msgs/TFMessage", "");
      for (const auto& t : tf->transforms) static_[t.child_frame_id] = {t.header.frame_id, planar(t.transform)};
    }
  }

  void read_stream(rosbag::Bag& bag) {
    const bool tf_mode = !config_.odom_frame.empty();
    const std::string odom_topic = tf_mode ? "/tf" : config_.odom_topic;
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{config_.scan_topic, odom_topic}));
    std::size_t odom_messages = 0;
    for (const rosbag::MessageInstance& m : view) {
      if (m.getTopic() == config_.scan_topic) {
        add_scan(m);
      } else if (tf_mode) {
        add_tf(m, odom_messages++);
      } else {
        add_odometry(m, odom_messages++);
      }
    }
    if (scans_.empty()) fail(config_.scan_topic, "no sensor_msgs/LaserScan message on this topic" + topics_note(bag));
    if (odometry_.empty())
      fail(tf_mode ? "/tf" : odom_topic, tf_mode
                                             ? "no transform " + config_.odom_frame + " -> " + base_frame() + " on /tf"
                                             : "no nav_msgs/Odometry message on this topic" + topics_note(bag));
  }

  std::string topics_note(rosbag::Bag& bag) const {
    rosbag::View all(bag);
    std::set<std::string> topics;
    for (const rosbag::ConnectionInfo* c : all.getConnections()) topics.insert(c->topic + " (" + c->datatype + ")");
    std::string note = " (the bag has:";
    for (const auto& t : topics) note += " " + t;
    return note + ")";
  }

  std::string base_frame() const {
    if (!config_.base_frame.empty()) return config_.base_frame;
    return config_.odom_frame.empty() ? odom_child_ : "base_link";
  }

  void add_scan(const rosbag::MessageInstance& m) {
    const std::string where = nth(config_.scan_topic, scans_.size());
    const auto msg = checked<sensor_msgs::LaserScan>(m, config_.scan_topic, "sensor_msgs/LaserScan", where);
    const std::size_t n = msg->ranges.size();
    if (n == 0) fail(where, "no readings");
    if (n > kMaxBagBeams) fail(where, std::to_string(n) + " readings, more than " + std::to_string(kMaxBagBeams));
    readings_ += n;
    if (readings_ > kMaxBagReadings)
      fail(where, "more than " + std::to_string(kMaxBagReadings) + " readings in the bag, the most a replay reads");
    const double inc = msg->angle_increment, a0 = msg->angle_min;
    if (!std::isfinite(a0) || std::abs(a0) > 2.0 * M_PI) fail(where, "angle_min beyond ±2π");
    if (!std::isfinite(inc) || std::abs(inc) < kMinAngularStepRad || std::abs(inc) * double(n - 1) > 2.0 * M_PI + 1e-9)
      fail(where, "angle_increment " + std::to_string(inc) + " rad for " + std::to_string(n) +
                      " readings: the step must be at least 1e-4 rad and the readings span at most 2π");
    if (!(msg->range_min >= 0.0f) || !(msg->range_max > msg->range_min) || !std::isfinite(msg->range_max))
      fail(where, "range_min " + std::to_string(msg->range_min) + " and range_max " + std::to_string(msg->range_max) +
                      ": need 0 <= range_min < range_max, finite");
    CarmenScan s;
    s.type = CarmenMessage::kRobotLaser1;  // a laser that states its geometry, range and mount
    s.scan.angle_min_rad = a0;
    s.scan.angle_increment_rad = inc;
    s.scan.range_min_m = msg->range_min;
    s.scan.range_max_m = msg->range_max;
    s.scan.ranges_m = msg->ranges;
    s.ipc_stamp_s = s.scan.stamp_s = msg->header.stamp.toSec();
    s.logger_stamp_s = m.getTime().toSec();
    s.scan_index = scans_.size();
    s.line = scans_.size() + 1;  // the message number on the scan topic
    laser_frames_.insert(msg->header.frame_id);
    scan_frames_.push_back(msg->header.frame_id);
    records_.push_back({CarmenRecord::Kind::kScan, scans_.size()});
    scans_.push_back(std::move(s));
  }

  void add_reading(OdometryReading r, const std::string& where) {
    check_pose(r.pose, where);
    if (odometry_.size() >= kMaxBagOdometry)
      fail(where, "more than " + std::to_string(kMaxBagOdometry) + " odometry readings");
    records_.push_back({CarmenRecord::Kind::kOdom, odometry_.size()});
    odometry_.push_back(r);
  }

  void add_odometry(const rosbag::MessageInstance& m, std::size_t k) {
    const auto msg =
        checked<nav_msgs::Odometry>(m, config_.odom_topic, "nav_msgs/Odometry", nth(config_.odom_topic, k));
    if (odom_child_.empty()) odom_child_ = msg->child_frame_id.empty() ? "base_link" : msg->child_frame_id;
    geometry_msgs::Transform t;
    t.translation.x = msg->pose.pose.position.x;
    t.translation.y = msg->pose.pose.position.y;
    t.rotation = msg->pose.pose.orientation;
    add_reading({msg->header.stamp.toSec(), m.getTime().toSec(), planar(t).pose, msg->twist.twist.linear.x,
                 msg->twist.twist.angular.z},
                nth(config_.odom_topic, k));
  }

  void add_tf(const rosbag::MessageInstance& m, std::size_t k) {
    const auto msg = checked<tf2_msgs::TFMessage>(m, "/tf", "tf2_msgs/TFMessage", nth("/tf", k));
    for (const auto& t : msg->transforms)
      if (t.header.frame_id == config_.odom_frame && t.child_frame_id == base_frame())
        add_reading({t.header.stamp.toSec(), m.getTime().toSec(), planar(t.transform).pose, 0.0, 0.0}, nth("/tf", k));
  }

  // T_base_laser for frame: the /tf_static chain from base_frame() down to it.
  Pose2 mount_of(const std::string& frame) const {
    Pose2 T;  // T_parent_frame, composed upwards
    std::string at = frame;
    double tilt = 0.0;
    for (std::size_t hops = 0; at != base_frame(); ++hops) {
      const auto it = static_.find(at);
      if (it == static_.end() || hops > static_.size()) {
        std::string known;
        for (const auto& [child, tf] : static_) known += " " + tf.first + "->" + child;
        fail("/tf_static", "no chain of static transforms from " + base_frame() + " to the scans' frame '" + frame +
                               "' (it has:" + (known.empty() ? std::string(" none") : known) +
                               "); give the robot's frame with --base-frame");
      }
      T = it->second.second.pose * T;
      tilt = std::max(tilt, it->second.second.tilt_rad);
      at = it->second.first;
    }
    if (tilt > kMaxMountTiltRad)
      fail("/tf_static", "the mount of '" + frame + "' tilts the scan plane by " + std::to_string(tilt) +
                             " rad (at most " + std::to_string(kMaxMountTiltRad) +
                             "); only level lidars are read (an upside-down one is not)");
    if (T.translation().norm() > kMaxLaserOffsetM)
      fail("/tf_static", "the mount of '" + frame + "' is more than 10 m from " + base_frame());
    return T;
  }

  // The odometry at stamp t, the latest reading at or before it or interpolated (ros_bag.h).
  bool odometry_at(const std::vector<OdometryReading>& sorted, double t, Pose2& out) const {
    const auto after = std::upper_bound(sorted.begin(), sorted.end(), t,
                                        [](double s, const OdometryReading& r) { return s < r.stamp_s; });
    if (after == sorted.begin()) return false;
    const OdometryReading& a = *(after - 1);
    if (after == sorted.end() || a.stamp_s == t || config_.odometry_sample == OdometrySample::kLatest) {
      out = a.pose;
      return true;
    }
    const OdometryReading& b = *after;
    const double u = (t - a.stamp_s) / (b.stamp_s - a.stamp_s);
    const double dtheta = std::remainder(b.pose.theta - a.pose.theta, 2.0 * M_PI);
    out = {a.pose.x + u * (b.pose.x - a.pose.x), a.pose.y + u * (b.pose.y - a.pose.y), a.pose.theta + u * dtheta};
    return true;
  }

  CarmenLog assemble() {
    CarmenLog log;
    log.path = path_;
    std::vector<OdometryReading> sorted = odometry_;
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const OdometryReading& a, const OdometryReading& b) { return a.stamp_s < b.stamp_s; });
    std::map<std::string, Pose2> mounts;
    for (const auto& f : laser_frames_) mounts[f] = mount_of(f);
    double no_return = scans_.front().scan.range_max_m;
    for (std::size_t i = 0; i < scans_.size(); ++i) {
      CarmenScan& s = scans_[i];
      s.scan.T_base_laser = mounts.at(scan_frames_[i]);
      s.has_odom = odometry_at(sorted, s.ipc_stamp_s, s.odom);
      s.estimate = s.odom;
      if (s.scan.range_max_m != no_return) no_return = std::numeric_limits<double>::quiet_NaN();
      for (std::size_t k = 0; k < s.scan.ranges_m.size(); ++k) log.no_return_readings += s.scan.valid(k) ? 0 : 1;
      if (i > 0 && s.ipc_stamp_s < scans_[i - 1].ipc_stamp_s) ++log.backward_stamps;
      if (i > 0 && s.ipc_stamp_s == scans_[i - 1].ipc_stamp_s) ++log.repeated_stamps;
    }
    log.no_return_m = no_return;
    for (const OdometryReading& r : odometry_)
      log.odoms.push_back({r.pose, r.tv_mps, r.rv_radps, 0.0, r.stamp_s, r.received_s, log.odoms.size() + 1});
    log.scans = std::move(scans_);
    log.records = std::move(records_);
    return log;
  }

  std::string path_;
  BagReaderConfig config_;
  std::map<std::string, std::pair<std::string, PlanarTf>> static_;  // child -> (parent, transform)
  std::vector<CarmenScan> scans_;
  std::vector<std::string> scan_frames_;
  std::set<std::string> laser_frames_;
  std::vector<OdometryReading> odometry_;
  std::vector<CarmenRecord> records_;
  std::string odom_child_;
  std::size_t readings_ = 0;
};

}  // namespace

CarmenLog read_ros_bag(const std::string& path, const BagReaderConfig& config) {
  try {
    return BagLoader(path, config).load();
  } catch (const LogError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw LogError(path + ": not a readable ROS 1 bag (a record asks for more memory than there is)");
  } catch (const std::exception& e) {
    throw LogError(path + ": not a readable ROS 1 bag: " + e.what());
  }
}

}  // namespace hallway::harness
