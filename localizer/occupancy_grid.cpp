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

}  // namespace hallway::localizer
