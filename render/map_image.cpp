#include "render/map_image.h"

#include <algorithm>
#include <cmath>

namespace hallway::render {

namespace {

// Grey value ordering: larger = darker, so "darkest wins" pooling keeps walls, then unknown.
int darkness(std::uint8_t cell) { return cell <= 100 ? 2 * cell : 101; }

Color cell_color(std::uint8_t cell, const FigureOptions& opt) {
  if (cell > 100) return opt.map_unknown;
  const double t = cell / 100.0;
  auto mix = [t](std::uint8_t a, std::uint8_t b) { return std::uint8_t(std::lround(a + t * (double(b) - double(a)))); };
  const Color f = opt.map_free, o = opt.map_occupied;
  return {mix(f.r, o.r), mix(f.g, o.g), mix(f.b, o.b)};
}

}  // namespace

bool has_map(const GridLayer& map) { return map.width > 0 && map.height > 0; }

std::string check_map(const GridLayer& map) {
  if (map.width < 0 || map.height < 0) return "map has a negative size";
  if (!has_map(map)) return "";
  if (!(map.resolution_m > 0.0) || !std::isfinite(map.resolution_m)) {
    return "map resolution_m must be positive";
  }
  if (!std::isfinite(map.origin_x_m) || !std::isfinite(map.origin_y_m)) {
    return "map origin is not finite";
  }
  const size_t expected = size_t(map.width) * size_t(map.height);
  if (map.cells.size() != expected) {
    return "map has " + std::to_string(map.cells.size()) +
           " cells, expected width x height = " + std::to_string(expected);
  }
  return "";
}

RgbImage map_image(const GridLayer& map, const FigureOptions& opt, int pool) {
  RgbImage img;
  if (!has_map(map) || !check_map(map).empty()) return img;
  pool = std::max(1, pool);
  img.width = (map.width + pool - 1) / pool;
  img.height = (map.height + pool - 1) / pool;
  img.rgb.resize(size_t(img.width) * size_t(img.height) * 3);
  for (int r = 0; r < img.height; ++r) {
    for (int c = 0; c < img.width; ++c) {
      std::uint8_t darkest = 0;
      int best = -1;
      for (int y = r * pool; y < std::min(map.height, (r + 1) * pool); ++y) {
        for (int x = c * pool; x < std::min(map.width, (c + 1) * pool); ++x) {
          const std::uint8_t cell = map.cells[size_t(y) * size_t(map.width) + size_t(x)];
          if (darkness(cell) > best) best = darkness(cell), darkest = cell;
        }
      }
      const Color col = cell_color(darkest, opt);
      std::uint8_t* px = &img.rgb[(size_t(r) * size_t(img.width) + size_t(c)) * 3];
      px[0] = col.r, px[1] = col.g, px[2] = col.b;
    }
  }
  return img;
}

}  // namespace hallway::render
