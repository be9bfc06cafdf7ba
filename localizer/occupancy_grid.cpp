#include "localizer/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace hallway::localizer {

std::size_t OccupancyGrid::occupied_count() const {
  return std::size_t(std::count(cells.begin(), cells.end(), kOccupied));
}

OccupancyGrid make_grid(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double resolution_m, double margin_m) {
  OccupancyGrid grid;
  grid.resolution_m = resolution_m;
  const Eigen::Vector2d a = lo - Eigen::Vector2d::Constant(margin_m);
  const Eigen::Vector2d b = hi + Eigen::Vector2d::Constant(margin_m);
  // Cell centres on multiples of the resolution: a wall face authored on round coordinates then
  // runs through the centres of the cells that hold it, and those cells are an unbiased image of
  // the surface (a face on a cell boundary would put its cells half a cell behind it).
  grid.origin_m = {(std::floor(a.x() / resolution_m + 0.5) - 0.5) * resolution_m,
                   (std::floor(a.y() / resolution_m + 0.5) - 0.5) * resolution_m};
  grid.width = int(std::ceil((b.x() - grid.origin_m.x()) / resolution_m));
  grid.height = int(std::ceil((b.y() - grid.origin_m.y()) / resolution_m));
  grid.cells.assign(std::size_t(grid.width) * grid.height, kFree);
  return grid;
}

namespace {

template <typename Shape>
void rasterize_shape(const Shape& shape, const Bounds& box, OccupancyGrid& grid) {
  const Eigen::Vector2i c0 = grid.cell_of(box.min), c1 = grid.cell_of(box.max);
  for (int iy = std::max(0, c0.y()); iy <= std::min(grid.height - 1, c1.y()); ++iy) {
    for (int ix = std::max(0, c0.x()); ix <= std::min(grid.width - 1, c1.x()); ++ix) {
      const Eigen::Vector2d lo = grid.origin_m + grid.resolution_m * Eigen::Vector2d(ix, iy);
      const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(grid.resolution_m);
      if (overlaps_box(shape, lo, hi)) grid.at(ix, iy) = kOccupied;
    }
  }
}

}  // namespace

OccupancyGrid rasterize(const Geometry& geometry, double resolution_m, double margin_m) {
  const Bounds all = bounds_of(geometry);
  OccupancyGrid grid = make_grid(all.min, all.max, resolution_m, margin_m);
  for (const auto& poly : geometry.polygons) {
    Geometry one;
    one.polygons.push_back(poly);
    rasterize_shape(poly, bounds_of(one), grid);
  }
  for (const auto& circle : geometry.circles) {
    Geometry one;
    one.circles.push_back(circle);
    rasterize_shape(circle, bounds_of(one), grid);
  }
  return grid;
}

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

OccupancyGrid build_from_scans(const std::vector<ScanAtPose>& scans, double resolution_m, const LogOddsConfig& config,
                               double margin_m) {
  // Extent: every pose and every endpoint (no-returns up to max_ray_m).
  Bounds box;
  std::vector<std::vector<std::pair<Eigen::Vector2d, bool>>> rays(scans.size());
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const LaserScan& scan = *scans[k].scan;
    const Pose2 T_map_laser = scans[k].T_map_base * scan.T_base_laser;
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
      const double r = scan.ranges_m[i];
      if (!std::isfinite(r) || r < scan.range_min_m) continue;
      const bool hit = r < scan.range_max_m && r <= config.max_ray_m;
      const double len = hit ? r : config.max_ray_m;
      const double b = scan.bearing(i);
      rays[k].push_back({T_map_laser.transform({len * std::cos(b), len * std::sin(b)}), hit});
    }
    Geometry g;
    g.circles.push_back({T_map_laser.translation(), 0.0});
    for (const auto& [p, hit] : rays[k]) g.circles.push_back({p, 0.0});
    const Bounds b = bounds_of(g);
    if (box.empty) {
      box = b;
    } else {
      box.min = box.min.cwiseMin(b.min);
      box.max = box.max.cwiseMax(b.max);
    }
  }
  if (box.empty) return {};
  OccupancyGrid grid = make_grid(box.min, box.max, resolution_m, margin_m);
  std::vector<float> log_odds(grid.cells.size(), 0.0f);
  auto add = [&](const Eigen::Vector2i& c, double v) {
    if (!grid.inside(c.x(), c.y())) return;
    float& l = log_odds[std::size_t(c.y()) * grid.width + c.x()];
    l = float(std::clamp(l + v, -config.clamp, config.clamp));
  };
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const LaserScan& scan = *scans[k].scan;
    const Eigen::Vector2i origin = grid.cell_of((scans[k].T_map_base * scan.T_base_laser).translation());
    for (const auto& [p, hit] : rays[k]) {
      const Eigen::Vector2i end = grid.cell_of(p);
      trace_cells(origin, end, [&](const Eigen::Vector2i& c) { add(c, config.miss_log_odds); });
      add(end, hit ? config.hit_log_odds : config.miss_log_odds);
    }
  }
  for (std::size_t i = 0; i < grid.cells.size(); ++i) {
    grid.cells[i] = log_odds[i] > config.occupied_above ? kOccupied
                    : log_odds[i] < config.free_below   ? kFree
                                                        : kUnknown;
  }
  return grid;
}

}  // namespace hallway::localizer
