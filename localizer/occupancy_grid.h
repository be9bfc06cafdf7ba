// The known map m_grid of Algorithm 1: an occupancy grid, from rasterized world geometry, from a
// ROS map_server image (loaded by the harness into this struct), or built from scans at known poses.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "localizer/geometry.h"
#include "localizer/laser_scan.h"
#include "localizer/pose2.h"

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

// Marks every cell whose square overlaps a shape (positive area) as occupied; all else free.
OccupancyGrid rasterize(const Geometry& geometry, double resolution_m, double margin_m = 1.0);

struct LogOddsConfig {
  double hit_log_odds = 0.85;   // added to the endpoint cell of a beam
  double miss_log_odds = -0.4;  // added to every cell a beam passes through
  double clamp = 5.0;           // |log-odds| never exceeds this
  double occupied_above = 0.5;  // log-odds above: occupied; below free_below: free; else unknown
  double free_below = -0.5;
  double max_ray_m = 30.0;  // no-returns and longer beams clear free space only this far
};

struct ScanAtPose {
  const LaserScan* scan = nullptr;
  Pose2 T_map_base;
};

// Log-odds occupancy from scans at known poses (the real-log maps): every beam clears the cells it
// crosses (Bresenham) and marks its endpoint; no-returns only clear, up to max_ray_m.
OccupancyGrid build_from_scans(const std::vector<ScanAtPose>& scans, double resolution_m,
                               const LogOddsConfig& config = {}, double margin_m = 1.0);

}  // namespace hallway::localizer
