// A planar laser scan in the laser frame, the way the localizer sees it from any source.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "pose2.h"

namespace hallway::localizer {

struct LaserScan {
  double stamp_s = 0.0;
  double angle_min_rad = 0.0;        // bearing of ranges[0] in the laser frame
  double angle_increment_rad = 0.0;  // counter-clockwise step between beams
  double range_min_m = 0.0;          // readings below are invalid
  double range_max_m = 0.0;          // readings at or above are no-returns
  std::vector<float> ranges_m;
  Pose2 T_base_laser;  // mount pose of the laser on the robot

  bool valid(std::size_t i) const {
    const double r = ranges_m[i];
    return std::isfinite(r) && r >= range_min_m && r < range_max_m;
  }
  double bearing(std::size_t i) const { return angle_min_rad + angle_increment_rad * double(i); }
};

// Endpoints of the valid beams in the robot base frame, ordered by beam index.
std::vector<Eigen::Vector2d> scan_points_in_base(const LaserScan& scan);

// One point per square voxel of edge edge_m (axis-aligned in the points' frame): the first of each
// voxel in the given order, so the order of what is kept is theirs. Points that are not finite are
// dropped. edge_m <= 0 keeps every finite point.
std::vector<Eigen::Vector2d> voxel_filter(const std::vector<Eigen::Vector2d>& points, double edge_m);

}  // namespace hallway::localizer
