#include "localizer/laser_scan.h"

namespace hallway::localizer {

std::vector<Eigen::Vector2d> scan_points_in_base(const LaserScan& scan) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(scan.ranges_m.size());
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    if (!scan.valid(i)) continue;
    const double r = scan.ranges_m[i], b = scan.bearing(i);
    points.push_back(scan.T_base_laser.transform({r * std::cos(b), r * std::sin(b)}));
  }
  return points;
}

}  // namespace hallway::localizer
