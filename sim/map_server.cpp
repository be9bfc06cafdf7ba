#include "sim/map_server.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <utility>

#include "sim/world_keys.h"
#include "sim/world_limits.h"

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

namespace {

namespace fs = std::filesystem;

// Width and height from a PGM (P2/P5) or PNG header; nullopt for another format or a short file
// (then OpenCV's own reader decides, within its own pixel limit).
std::optional<std::pair<std::uint64_t, std::uint64_t>> image_header_size(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[24] = {};
  in.read(head, sizeof head);
  const std::streamsize got = in.gcount();
  const auto* u = reinterpret_cast<const unsigned char*>(head);
  if (got == 24 && u[0] == 0x89 && head[1] == 'P' && head[2] == 'N' &&
      head[3] == 'G') {  // IHDR: width, height (big-endian)
    auto be32 = [&](int i) {
      return (std::uint64_t(u[i]) << 24) | (std::uint64_t(u[i + 1]) << 16) | (std::uint64_t(u[i + 2]) << 8) | u[i + 3];
    };
    return std::make_pair(be32(16), be32(20));
  }
  if (got < 3 || head[0] != 'P' || (head[1] != '5' && head[1] != '2')) return std::nullopt;
  in.clear();
  in.seekg(2);
  std::uint64_t v[2] = {};
  for (auto& value : v) {
    int c = in.get();
    while (c != EOF && (std::isspace(c) || c == '#')) {
      if (c == '#')
        while (c != EOF && c != '\n') c = in.get();
      c = in.get();
    }
    if (c == EOF || !std::isdigit(c)) return std::nullopt;
    value = 0;
    while (c != EOF && std::isdigit(c) && value < (std::uint64_t(1) << 40)) {
      value = value * 10 + std::uint64_t(c - '0');
      c = in.get();
    }
  }
  return std::make_pair(v[0], v[1]);
}

}  // namespace

localizer::OccupancyGrid read_map_server(config::YamlMap& y, const std::string& yaml_path) {
  const std::string image = y.required_string("image");
  const double resolution = y.required_number("resolution");
  if (resolution < kMinFeature)
    y.fail("resolution", "occupied cells become Box2D boxes, so a cell must be at least " + kMinFeatureText + "; got " +
                             std::to_string(resolution));
  const std::vector<double> origin = y.numbers("origin", 3);
  if (std::abs(origin[0]) > kMaxExtent || std::abs(origin[1]) > kMaxExtent)
    y.fail("origin", "coordinates must be within ±10000 m");
  const double occupied_thresh = y.number("occupied_thresh");
  const double free_thresh = y.number("free_thresh");
  const bool negate = y.integer("negate") == 1;
  y.choice("mode");
  if (free_thresh > occupied_thresh) y.fail("free_thresh", "must not exceed occupied_thresh");
  if (origin[2] != 0.0)
    y.fail("origin", "a rotated map origin (yaw != 0) is not supported; got yaw " + std::to_string(origin[2]));
  const fs::path image_path = fs::path(yaml_path).parent_path() / image;
  if (const auto size = image_header_size(image_path)) {
    const auto [w, h] = *size;
    if (w == 0 || h == 0 || w > kMaxMapCells || h > kMaxMapCells || w * h > kMaxMapCells)
      y.fail("image", "'" + image_path.string() + "' is " + std::to_string(w) + " x " + std::to_string(h) +
                          " pixels; a map may hold at most 100,000,000 cells (e.g. 10000 x 10000)");
    if (double(std::max(w, h)) * resolution > 2.0 * kMaxExtent)
      y.fail("image", "'" + image_path.string() + "' at " + std::to_string(resolution) +
                          " m per cell reaches beyond the ±10000 m a world may span");
  }
  const cv::Mat img = cv::imread(image_path.string(), cv::IMREAD_GRAYSCALE);
  if (img.empty()) y.fail("image", "cannot read image '" + image_path.string() + "' (PGM or PNG expected)");
  localizer::OccupancyGrid grid;
  grid.width = img.cols;
  grid.height = img.rows;
  grid.resolution_m = resolution;
  grid.origin_m = {origin[0], origin[1]};
  grid.cells.resize(std::size_t(img.cols) * img.rows);
  // map_server's trinary rule (sim/map_server.h); image row 0 is the top.
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c)
      grid.at(c, img.rows - 1 - r) =
          map_cell_of_pixel(img.at<std::uint8_t>(r, c), negate, occupied_thresh, free_thresh);
  return grid;
}

localizer::OccupancyGrid load_ros_map(const std::string& yaml_path) {
  config::YamlMap y(config::load_yaml_file(yaml_path), yaml_path, "", &map_server_keys());
  auto grid = read_map_server(y, yaml_path);
  y.finish();
  return grid;
}

}  // namespace hallway::sim
