// The known map m_grid of Algorithm 1: an occupancy grid. The localizer is given one; it is made
// elsewhere: from a world's geometry or from scans at known poses (mapping/), or read from a ROS
// map_server image (sim/map_server.h).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

namespace hallway::localizer {

// Cell values follow the ROS OccupancyGrid convention.
constexpr std::uint8_t kFree = 0;
constexpr std::uint8_t kOccupied = 100;
constexpr std::uint8_t kUnknown = 255;

struct OccupancyGrid {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();  // lower-left corner of cell (0, 0)
  std::vector<std::uint8_t> cells;                     // row-major, row 0 at the lowest y

  bool empty() const { return width <= 0 || height <= 0; }
  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  std::uint8_t at(int ix, int iy) const { return cells[std::size_t(iy) * width + ix]; }
  std::uint8_t& at(int ix, int iy) { return cells[std::size_t(iy) * width + ix]; }
  Eigen::Vector2i cell_of(const Eigen::Vector2d& p) const {
    return {int(std::floor((p.x() - origin_m.x()) / resolution_m)),
            int(std::floor((p.y() - origin_m.y()) / resolution_m))};
  }
  Eigen::Vector2d center_of(int ix, int iy) const {
    return origin_m + resolution_m * Eigen::Vector2d(ix + 0.5, iy + 0.5);
  }
  std::size_t occupied_count() const;
};

// An empty (free) grid covering [lo, hi] plus a margin, with cell centres on multiples of the
// resolution.
OccupancyGrid make_grid(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double resolution_m, double margin_m);

}  // namespace hallway::localizer
