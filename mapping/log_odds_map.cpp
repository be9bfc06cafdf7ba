#include "mapping/log_odds_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "localizer/geometry.h"

namespace hallway::mapping {

using localizer::Bounds;
using localizer::Geometry;
using localizer::kFree;
using localizer::kOccupied;
using localizer::kUnknown;
using localizer::LaserScan;
using localizer::make_grid;
using localizer::OccupancyGrid;
using localizer::Pose2;

namespace {

// Walks the cells from a to b (Bresenham), calling visit on each cell before b.
template <typename Visit>
void trace_cells(Eigen::Vector2i a, const Eigen::Vector2i& b, Visit visit) {
  const int dx = std::abs(b.x() - a.x()), dy = -std::abs(b.y() - a.y());
  const int sx = a.x() < b.x() ? 1 : -1, sy = a.y() < b.y() ? 1 : -1;
  int err = dx + dy;
  while (a != b) {
    visit(a);
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      a.x() += sx;
    }
    if (e2 <= dx) {
      err += dx;
      a.y() += sy;
    }
  }
}

}  // namespace

LogOddsConfig legacy_log_odds() {
  LogOddsConfig config;
  config.miss_log_odds = -0.4;
  config.end_guard_cells = 0;
  config.update_once_per_scan = false;
  return config;
}

namespace {

struct Ray {
  Eigen::Vector2d end_m;  // in the map frame
  bool hit = false;       // false: a no-return (or a reading beyond max_ray_m), free space only
};

struct ScanRays {
  Eigen::Vector2d origin_m;  // the laser, in the map frame
  std::vector<Ray> rays;
};

ScanRays rays_of(const ScanAtPose& at, const LogOddsConfig& config) {
  const LaserScan& scan = *at.scan;
  const Pose2 T_map_laser = at.T_map_base * scan.T_base_laser;
  const double free_m = std::min(config.max_ray_m, scan.range_max_m);
  ScanRays out{T_map_laser.translation(), {}};
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!std::isfinite(r) || r < scan.range_min_m) continue;
    const bool hit = r < scan.range_max_m && r <= config.max_ray_m;
    const double len = hit ? r : free_m;
    const double b = scan.bearing(i);
    out.rays.push_back({T_map_laser.transform({len * std::cos(b), len * std::sin(b)}), hit});
  }
  return out;
}

// Every laser position and ray end.
Bounds extent_of(const std::vector<ScanRays>& scans) {
  Geometry g;
  for (const ScanRays& s : scans) {
    g.circles.push_back({s.origin_m, 0.0});
    for (const Ray& ray : s.rays) g.circles.push_back({ray.end_m, 0.0});
  }
  return bounds_of(g);
}

int chebyshev(const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
  return std::max(std::abs(a.x() - b.x()), std::abs(a.y() - b.y()));
}

// Log-odds per cell with Cartographer's update markers: marks[i] == stamp means cell i has had its
// one update of the current scan.
class LogOddsGrid {
 public:
  LogOddsGrid(OccupancyGrid& grid, const LogOddsConfig& config)
      : grid_(grid), config_(config), log_odds_(grid.cells.size(), 0.0f), marks_(grid.cells.size(), 0) {}

  // Adds v; with once set, only if the cell has not been updated by the current scan.
  void add(const Eigen::Vector2i& c, double v, bool once) {
    if (!grid_.inside(c.x(), c.y())) return;
    const std::size_t i = std::size_t(c.y()) * grid_.width + c.x();
    if (once && marks_[i] == stamp_) return;
    marks_[i] = stamp_;
    log_odds_[i] = float(std::clamp(log_odds_[i] + v, -config_.clamp, config_.clamp));
  }
  void next_scan() { ++stamp_; }

  void classify() const {
    for (std::size_t i = 0; i < grid_.cells.size(); ++i) {
      grid_.cells[i] = log_odds_[i] > config_.occupied_above ? kOccupied
                       : log_odds_[i] < config_.free_below   ? kFree
                                                             : kUnknown;
    }
  }

 private:
  OccupancyGrid& grid_;
  const LogOddsConfig& config_;
  std::vector<float> log_odds_;
  std::vector<std::uint32_t> marks_;
  std::uint32_t stamp_ = 1;
};

// One scan, one update per cell: hits first, then the misses of the rays' free parts.
void insert_once_per_scan(const ScanRays& scan, const LogOddsConfig& config, const OccupancyGrid& grid,
                          LogOddsGrid& log_odds) {
  log_odds.next_scan();
  for (const Ray& ray : scan.rays) {
    if (ray.hit) log_odds.add(grid.cell_of(ray.end_m), config.hit_log_odds, true);
  }
  const Eigen::Vector2i origin = grid.cell_of(scan.origin_m);
  for (const Ray& ray : scan.rays) {
    const Eigen::Vector2i end = grid.cell_of(ray.end_m);
    const int guard = ray.hit ? config.end_guard_cells : -1;
    trace_cells(origin, end, [&](const Eigen::Vector2i& c) {
      if (chebyshev(c, end) > guard) log_odds.add(c, config.miss_log_odds, true);
    });
    if (!ray.hit) log_odds.add(end, config.miss_log_odds, true);
  }
}

// The legacy insertion: beam by beam, every crossed cell a miss and the end cell a hit or a miss.
void insert_per_beam(const ScanRays& scan, const LogOddsConfig& config, const OccupancyGrid& grid,
                     LogOddsGrid& log_odds) {
  const Eigen::Vector2i origin = grid.cell_of(scan.origin_m);
  for (const Ray& ray : scan.rays) {
    const Eigen::Vector2i end = grid.cell_of(ray.end_m);
    trace_cells(origin, end, [&](const Eigen::Vector2i& c) {
      if (chebyshev(c, end) > config.end_guard_cells) log_odds.add(c, config.miss_log_odds, false);
    });
    log_odds.add(end, ray.hit ? config.hit_log_odds : config.miss_log_odds, false);
  }
}

}  // namespace

OccupancyGrid build_from_scans(const std::vector<ScanAtPose>& scans, double resolution_m, const LogOddsConfig& config,
                               double margin_m, std::uint64_t max_cells) {
  std::vector<ScanRays> rays;
  for (const ScanAtPose& at : scans) rays.push_back(rays_of(at, config));
  const Bounds box = extent_of(rays);
  if (box.empty) return {};
  const Eigen::Vector2d span = box.max - box.min + Eigen::Vector2d::Constant(2.0 * margin_m + 2.0 * resolution_m);
  const double cells = std::ceil(span.x() / resolution_m) * std::ceil(span.y() / resolution_m);
  if (!(cells <= double(max_cells))) {
    char what[300];
    std::snprintf(what, sizeof what,
                  "scans span %.1f x %.1f m, from (%.1f, %.1f) to (%.1f, %.1f): a map of %.3g cells at %g m; at "
                  "most %.3g",
                  box.max.x() - box.min.x(), box.max.y() - box.min.y(), box.min.x(), box.min.y(), box.max.x(),
                  box.max.y(), cells, resolution_m, double(max_cells));
    throw std::length_error(what);
  }
  OccupancyGrid grid = make_grid(box.min, box.max, resolution_m, margin_m);
  LogOddsGrid log_odds(grid, config);
  for (const ScanRays& scan : rays) {
    if (config.update_once_per_scan) {
      insert_once_per_scan(scan, config, grid, log_odds);
    } else {
      insert_per_beam(scan, config, grid, log_odds);
    }
  }
  log_odds.classify();
  return grid;
}

}  // namespace hallway::mapping
