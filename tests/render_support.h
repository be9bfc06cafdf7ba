// Helpers shared by the render tests: synthetic maps, pixel colour checks (temporary folders: temp_dir.h).
#pragma once

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <string>

#include "render/figures.h"
#include "temp_dir.h"

namespace render_test {

namespace fs = std::filesystem;
using namespace hallway::render;

constexpr Color kRed{200, 30, 30};
constexpr Color kBlue{30, 60, 200};
constexpr Color kGreen{20, 150, 60};

using hallway::test::TempDir;

// A rectangular room of free cells with walls of `wall_cells` around it and an unknown band
// along the top of the map.
inline GridLayer room_map(double width_m, double height_m, double res, int wall_cells, int unknown_rows) {
  GridLayer g;
  g.resolution_m = res;
  g.width = int(std::lround(width_m / res));
  g.height = int(std::lround(height_m / res));
  g.cells.assign(size_t(g.width) * size_t(g.height), 0);
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) {
      const bool wall = r < wall_cells || c < wall_cells || c >= g.width - wall_cells ||
                        (r >= g.height - unknown_rows - wall_cells && r < g.height - unknown_rows);
      std::uint8_t& cell = g.cells[size_t(r) * size_t(g.width) + size_t(c)];
      if (wall) cell = 100;
      if (r >= g.height - unknown_rows) cell = 255;
    }
  }
  return g;
}

inline cv::Vec3b pixel_at(const cv::Mat& img, const std::array<double, 2>& p) {
  return img.at<cv::Vec3b>(int(std::floor(p[1])), int(std::floor(p[0])));
}

inline bool near_color(const cv::Vec3b& bgr, Color c, int tol = 12) {
  return std::abs(bgr[2] - c.r) <= tol && std::abs(bgr[1] - c.g) <= tol && std::abs(bgr[0] - c.b) <= tol;
}

inline int non_background_pixels(const cv::Mat& img, const PixelRect& r, Color bg) {
  int n = 0;
  for (int y = r.y; y < r.y + r.h; ++y) {
    for (int x = r.x; x < r.x + r.w; ++x) n += near_color(img.at<cv::Vec3b>(y, x), bg, 30) ? 0 : 1;
  }
  return n;
}

inline std::string file_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

}  // namespace render_test
