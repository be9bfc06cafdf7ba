// The occupancy grid as grey texels (ROS convention: 0 free .. 100 occupied, 255 unknown).
#pragma once

#include <string>

#include "render/figures.h"
#include "render/gl_canvas.h"

namespace hallway::render {

bool has_map(const GridLayer& map);
// Empty when the grid can be drawn (or is empty), else what is wrong with it.
std::string check_map(const GridLayer& map);

// One texel per `pool` x `pool` cells, the darkest of them, so that one-cell walls survive when
// the map has more cells than the figure has pixels (plain nearest sampling would drop them).
RgbImage map_image(const GridLayer& map, const FigureOptions& opt, int pool);

}  // namespace hallway::render
