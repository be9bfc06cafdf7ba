// ROS 1 bags out (rosbag format 2.0, written with Debian's rosbag_storage): what a run or a replay
// wrote as TUM and CARMEN files, as a bag that `rosbag`, RViz and `hallway replay --bag` read.
// The interface names no ROS type, so the harness's rooms include it without ROS's headers.
//
// Readings chosen where ROS leaves them open (each what ROS's own drivers and REP 105/117 do):
// - Poses are planar: z 0, the heading as a rotation about z. Covariances are zero (unknown).
// - A scan's beams keep their geometry and range limits. A no-return (+Inf, or a positive reading
//   at or above range_max) is written +Inf (REP 117), so that RViz and AMCL skip it; the other
//   readings (-Inf "too close" and NaN included) are written as they are. hallway's own reader
//   (ros_bag.h) reads +Inf as a no-return. range_max must be finite: a log that states no
//   no-return value (range_max +inf) gets one just above the scan's farthest reading.
// - Every message's bag time is its header stamp; a bag cannot hold times before 1 ns, so a
//   stamp of 0 s (a simulation's first reading) is filed at 1 ns and keeps stamp 0 in its header.
// - The static transforms go to /tf_static, latched, as tf2's static broadcaster publishes them.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "localizer/laser_scan.h"
#include "localizer/pose2.h"

namespace hallway::harness {

class BagWriter {
 public:
  // Opens path for writing (uncompressed chunks). Throws IoError (errors.h) naming the path.
  explicit BagWriter(const std::filesystem::path& path);
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  // sensor_msgs/LaserScan stamped scan.stamp_s in frame_id.
  void scan(const std::string& topic, const localizer::LaserScan& scan, const std::string& frame_id);
  // nav_msgs/Odometry: pose in frame_id, twist (tv along x, rv about z) in child_frame_id.
  void odometry(const std::string& topic, double stamp_s, const localizer::Pose2& pose, const std::string& frame_id,
                const std::string& child_frame_id, double tv_mps, double rv_radps);
  // geometry_msgs/PoseStamped in frame_id.
  void pose(const std::string& topic, double stamp_s, const localizer::Pose2& pose, const std::string& frame_id);
  // A tf2_msgs/TFMessage on /tf_static: child in parent's frame (T_parent_child).
  void static_transform(double stamp_s, const std::string& parent, const std::string& child,
                        const localizer::Pose2& T_parent_child);
  // Writes the index and closes the file; throws IoError naming the path. The destructor closes too
  // (without throwing), so a failed run's bag is whole before its staging folder is removed.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hallway::harness
