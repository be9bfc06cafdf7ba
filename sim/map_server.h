// The ROS map_server format, both ways: the YAML + PGM pair hallway writes (the localizer's map in
// every results folder) and the pixel rule it reads map worlds with (sim/world_loader.cpp), so a
// map written and read back is the same grid (tests/test_sim.cpp). Only map_server's `trinary`
// mode exists here: occupancy p = (255 − v) / 255 (v / 255 when negate), occupied above
// occupied_thresh, free below free_thresh, unknown between; `scale` and `raw` are refused by the
// key table (sim/world_keys.cpp).
#pragma once

#include <cstdint>
#include <string>

#include "localizer/occupancy_grid.h"

namespace hallway::sim {

// What hallway writes, and the key table's defaults when a map YAML leaves them out.
inline constexpr double kMapOccupiedThresh = 0.65;
inline constexpr double kMapFreeThresh = 0.196;

// The cell of one image pixel (0..255) under map_server's trinary rule.
std::uint8_t map_cell_of_pixel(int pixel, bool negate, double occupied_thresh, double free_thresh);

// The P5 PGM of a grid (row 0 at the top): occupied 0, free 254, unknown 205.
std::string map_server_pgm(const localizer::OccupancyGrid& grid);
// Its YAML, naming image_file (beside it), with the thresholds above, negate 0, mode trinary.
std::string map_server_yaml(const localizer::OccupancyGrid& grid, const std::string& image_file);

}  // namespace hallway::sim
