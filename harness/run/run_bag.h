// A results folder's bag (--write-bag, formats/ros_bag_writer.h): what its TUM and CARMEN files
// hold, as ROS topics, so that RViz and rosbag users read a run or a replay (docs/replay.md "Bags out").
//
//   /scan                  sensor_msgs/LaserScan   frame laser      every scan the variants saw
//   /odom                  nav_msgs/Odometry       odom -> base_link the odometry
//   /tf_static             tf2_msgs/TFMessage      base_link -> laser, the mount
//   /ground_truth          geometry_msgs/PoseStamped  map       per scan (a simulation)
//   /reference             geometry_msgs/PoseStamped  map       the held-out keyframes (a replay)
//   /estimate/<variant>    geometry_msgs/PoseStamped  map       per scan, each variant's estimate;
//                          /estimate/odometry is the dead reckoning from the start (odometry.tum)
//
// "map" is the frame of the TUM files (a simulation's world, a replay's keyframes); a bag of
// /scan, /odom and /tf_static replays with `hallway replay --bag` as it is.
#pragma once

#include <vector>

#include "harness/formats/ros_bag_writer.h"
#include "harness/run/run_record.h"

namespace hallway::harness {

inline constexpr const char* kBagMapFrame = "map";
inline constexpr const char* kBagOdomFrame = "odom";
inline constexpr const char* kBagBaseFrame = "base_link";
inline constexpr const char* kBagLaserFrame = "laser";

// Writes ROS's readings: the mount on /tf_static (at stamp_s), and the readings one call each.
void write_bag_mount(BagWriter& bag, double stamp_s, const localizer::Pose2& T_base_laser);
void write_bag_scan(BagWriter& bag, const localizer::LaserScan& scan);
void write_bag_odometry(BagWriter& bag, double stamp_s, const localizer::Pose2& odom, double tv_mps, double rv_radps);

// /estimate/<variant> of every variant that ran (not `odometry`, whose track is dead_reckoning),
// /estimate/odometry from dead_reckoning, and /ground_truth when run.truth is known; each at the
// run's stamps.
void write_bag_estimates(BagWriter& bag, const RunRecord& run, const std::vector<localizer::Pose2>& dead_reckoning);

}  // namespace hallway::harness
