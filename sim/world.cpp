#include "sim/world.h"

#include <algorithm>
#include <cmath>

#include "mapping/rasterize.h"

namespace hallway::sim {

using localizer::Geometry;
using localizer::make_box;

void add_wall(const WallDef& wall, Geometry& geometry) {
  const Eigen::Vector2d d = wall.to - wall.from;
  const double length = d.norm();
  if (length <= 0.0) return;
  const Eigen::Vector2d u = d / length;
  const Eigen::Vector2d left(-u.y(), u.x());
  // Unit normal pointing into the wall body (behind the face).
  const Eigen::Vector2d back = wall.side == WallDef::Side::kLeft    ? left
                               : wall.side == WallDef::Side::kRight ? Eigen::Vector2d(-left)
                                                                    : Eigen::Vector2d::Zero();
  const double yaw = std::atan2(u.y(), u.x());
  const double t = wall.thickness_m;
  // A box spanning [s0, s1] along the wall and [n0, n1] along `back` (or centred when kCenter).
  auto piece = [&](double s0, double s1, double n0, double n1) {
    if (s1 - s0 <= 1e-9 || n1 - n0 <= 1e-9) return;
    const Eigen::Vector2d c =
        wall.from + u * (0.5 * (s0 + s1)) +
        (wall.side == WallDef::Side::kCenter ? left * (0.5 * (n0 + n1) - 0.5 * t) : back * (0.5 * (n0 + n1)));
    geometry.polygons.push_back(make_box(c, {s1 - s0, n1 - n0}, yaw));
  };
  std::vector<OpeningDef> openings = wall.openings;
  std::sort(openings.begin(), openings.end(), [](const auto& a, const auto& b) { return a.at_m < b.at_m; });
  double s = 0.0;
  for (const auto& o : openings) {
    const double a = o.at_m - 0.5 * o.width_m, b = o.at_m + 0.5 * o.width_m;
    piece(s, a, 0.0, t);
    if (o.recess_m > 0.0) {
      // Door leaf set back by the recess, and jambs lining the recess where it is deeper than
      // the wall.
      piece(a, b, o.recess_m, o.recess_m + o.leaf_thickness_m);
      if (o.recess_m > t) {
        piece(a - 0.05, a, t, o.recess_m + o.leaf_thickness_m);
        piece(b, b + 0.05, t, o.recess_m + o.leaf_thickness_m);
      }
    }
    s = b;
  }
  piece(s, length, 0.0, t);
}

namespace {

// Calls run(iy, ix_begin, ix_end) for every row's run of occupied cells.
template <typename Run>
void for_each_occupied_run(const localizer::OccupancyGrid& grid, Run run) {
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width;) {
      if (grid.at(ix, iy) != localizer::kOccupied) {
        ++ix;
        continue;
      }
      int end = ix;
      while (end < grid.width && grid.at(end, iy) == localizer::kOccupied) ++end;
      run(iy, ix, end);
      ix = end;
    }
  }
}

}  // namespace

Geometry geometry_from_grid(const localizer::OccupancyGrid& grid) {
  Geometry g;
  for_each_occupied_run(grid, [&](int iy, int ix, int end) {
    const Eigen::Vector2d lo = grid.origin_m + grid.resolution_m * Eigen::Vector2d(ix, iy);
    const Eigen::Vector2d hi = grid.origin_m + grid.resolution_m * Eigen::Vector2d(end, iy + 1);
    g.polygons.push_back(make_box(0.5 * (lo + hi), hi - lo, 0.0));
  });
  return g;
}

std::size_t grid_box_count(const localizer::OccupancyGrid& grid) {
  std::size_t n = 0;
  for_each_occupied_run(grid, [&](int, int, int) { ++n; });
  return n;
}

localizer::OccupancyGrid world_map(const WorldDef& world, double resolution_m) {
  if (world.grid && std::abs(world.grid->resolution_m - resolution_m) < 1e-12) return *world.grid;
  return mapping::rasterize(world.geometry, resolution_m);
}

}  // namespace hallway::sim
