#include "localizer/laser_scan.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>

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

std::vector<Eigen::Vector2d> voxel_filter(const std::vector<Eigen::Vector2d>& points, double edge_m) {
  std::vector<Eigen::Vector2d> kept;
  kept.reserve(points.size());
  if (!(edge_m > 0.0)) {
    std::copy_if(points.begin(), points.end(), std::back_inserter(kept),
                 [](const Eigen::Vector2d& p) { return p.allFinite(); });
    return kept;
  }
  // An open-addressing set of the voxels seen, at most half full, in one allocation: a match may
  // filter every scan, so no node-based set with an allocation per voxel.
  struct Slot {
    std::int64_t x = 0, y = 0;
    bool used = false;
  };
  std::size_t size = 16;
  while (size < 2 * points.size()) size *= 2;
  std::vector<Slot> slots(size);
  // Indices clamped to ±2^52, where a double still holds every integer: a reading of 1e30 m is
  // one more voxel, not an overflow.
  const auto cell = [edge_m](double c) { return std::int64_t(std::clamp(std::floor(c / edge_m), -0x1p52, 0x1p52)); };
  for (const Eigen::Vector2d& p : points) {
    if (!p.allFinite()) continue;
    const std::int64_t x = cell(p.x()), y = cell(p.y());
    std::uint64_t h = std::uint64_t(x) * 0x9E3779B97F4A7C15ull ^ std::uint64_t(y) * 0xC2B2AE3D27D4EB4Full;
    for (h ^= h >> 29;; ++h) {
      Slot& s = slots[h & (size - 1)];
      if (!s.used) {
        s = {x, y, true};
        kept.push_back(p);
        break;
      }
      if (s.x == x && s.y == y) break;
    }
  }
  return kept;
}

}  // namespace hallway::localizer
