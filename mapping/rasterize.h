// Maps of a world's geometry: the grid a simulated run's localizer is given (sim/world.cpp) and the
// reference the mapping tests compare with.
#pragma once

#include "localizer/geometry.h"
#include "localizer/occupancy_grid.h"

namespace hallway::mapping {

// Marks every cell whose square overlaps a shape (positive area) as occupied; all else free.
localizer::OccupancyGrid rasterize(const localizer::Geometry& geometry, double resolution_m, double margin_m = 1.0);

}  // namespace hallway::mapping
