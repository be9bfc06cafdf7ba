// ROS 1 bags (rosbag format 2.0), read with Debian's rosbag_storage into the replay's in-memory log
// (CarmenLog, carmen_log.h), so that a bag replays, is scored and is faulted through exactly the
// pipeline of a CARMEN log. Messages read: sensor_msgs/LaserScan on the scan topic, the odometry as
// nav_msgs/Odometry on a topic or as the /tf transform odom_frame -> base_frame, and the laser's
// mount from /tf_static.
//
// Interpretation chosen where a bag leaves it open (each is what ROS's own consumers do):
// - Order: the bag's time order (rosbag::View), which is the order a `rosbag play` publishes in;
//   CarmenScan::scan_index counts the scans in that order. It may differ from a CARMEN log's file
//   order of the same recording (Intel's .clf steps back in time 631 times, its bag 6 times).
// - Stamps: a scan's and an odometry reading's stamp is its header.stamp (CarmenScan::ipc_stamp_s;
//   logger_stamp_s is the bag's receipt time).
// - Beam geometry and range limits: as the LaserScan states them (angle_min, angle_increment,
//   range_min, range_max). A reading that is NaN, infinite, or at or above range_max is a
//   no-return (LaserScan::valid), one below range_min is invalid.
// - Odometry at a scan (OdometrySample): by default the latest reading stamped at or before the
//   scan, which is what a CARMEN FLASER line records (the shared bags' .clf files agree with it at
//   98 % of their scans); or, with kInterpolate, the odometry interpolated at the scan's stamp
//   (position linearly, heading along the shorter arc) between the two readings that bracket it,
//   as tf2's lookupTransform gives it to AMCL. A scan before the first reading has none (has_odom
//   false: the replay holds the previous pose); one after the last holds the last.
// - Mount: the chain of /tf_static transforms from base_frame to the scan's header.frame_id,
//   composed and projected on the plane. A mount that tilts the scan plane (roll or pitch beyond
//   kMaxMountTiltRad, an upside-down lidar included) is refused: the beams would not be where a
//   planar reading puts them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "harness/formats/carmen_log.h"

namespace hallway::harness {

// Bounds on what a bag may hold, checked before the scans are kept: the readings of a bag are
// stored as floats, so kMaxBagReadings is 256 MB (the size of the largest CARMEN log read).
inline constexpr std::size_t kMaxBagReadings = 64'000'000;
inline constexpr std::size_t kMaxBagBeams = 100'000;        // in one scan (0.0036 deg over 360 deg)
inline constexpr std::size_t kMaxBagOdometry = 20'000'000;  // odometry readings
// One message's serialized size (a 100,000-beam scan with intensities is 0.8 MB); each length field
// inside it is checked against its bytes before rosbag deserializes it.
inline constexpr std::uint32_t kMaxBagMessageBytes = 64u << 20;
inline constexpr double kMaxMountTiltRad = 0.0175;  // 1 deg of roll or pitch

enum class OdometrySample { kLatest, kInterpolate };

struct BagReaderConfig {
  std::string scan_topic = "/scan";
  // The odometry: nav_msgs/Odometry on odom_topic, unless odom_frame is given; then the transform
  // odom_frame -> base_frame on /tf.
  std::string odom_topic = "/odom";
  std::string odom_frame;
  // The robot's frame, where the mount chain starts. Empty: the child_frame_id of the first
  // odometry message (topic mode), "base_link" in tf mode.
  std::string base_frame;
  OdometrySample odometry_sample = OdometrySample::kLatest;
};

// Reads the bag at path. Throws LogError naming the bag (and the topic and message number where
// one is at fault) for a file that is not a readable bag, a topic with no message or of another
// type, a mount that cannot be found or tilts the scan, a value that is not finite or beyond the
// CARMEN reader's ranges (kMaxLogPositionM, kMaxLogHeadingRad, kMinAngularStepRad), and a bag
// beyond the bounds above.
CarmenLog read_ros_bag(const std::string& path, const BagReaderConfig& config = {});

}  // namespace hallway::harness
