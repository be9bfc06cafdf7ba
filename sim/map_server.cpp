#include "sim/map_server.h"

#include <cstdio>

namespace hallway::sim {

std::uint8_t map_cell_of_pixel(int pixel, bool negate, double occupied_thresh, double free_thresh) {
  const double p = negate ? pixel / 255.0 : (255 - pixel) / 255.0;
  return p > occupied_thresh ? localizer::kOccupied : p < free_thresh ? localizer::kFree : localizer::kUnknown;
}

std::string map_server_pgm(const localizer::OccupancyGrid& grid) {
  std::string pgm = "P5\n" + std::to_string(grid.width) + " " + std::to_string(grid.height) + "\n255\n";
  pgm.reserve(pgm.size() + grid.cells.size());
  for (int iy = grid.height - 1; iy >= 0; --iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      const auto c = grid.at(ix, iy);
      pgm += char(c == localizer::kOccupied ? 0 : c == localizer::kFree ? 254 : 205);
    }
  }
  return pgm;
}

std::string map_server_yaml(const localizer::OccupancyGrid& grid, const std::string& image_file) {
  char yaml[512];
  std::snprintf(yaml, sizeof yaml,
                "image: %s\nresolution: %.6f\norigin: [%.6f, %.6f, 0.0]\nnegate: 0\n"
                "occupied_thresh: %g\nfree_thresh: %g\n",
                image_file.c_str(), grid.resolution_m, grid.origin_m.x(), grid.origin_m.y(), kMapOccupiedThresh,
                kMapFreeThresh);
  return yaml;
}

}  // namespace hallway::sim
