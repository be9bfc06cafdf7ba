#include "mapping/rasterize.h"

#include <algorithm>

namespace hallway::mapping {

using localizer::Bounds;
using localizer::Geometry;
using localizer::kOccupied;
using localizer::make_grid;
using localizer::OccupancyGrid;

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

}  // namespace hallway::mapping
