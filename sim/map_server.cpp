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

#include "config/input_file.h"
#include "sim/world_keys.h"
#include "sim/world_limits.h"

namespace hallway::sim {

std::uint8_t map_cell_of_value(double value, bool negate, double occupied_thresh, double free_thresh) {
  const double p = negate ? value : 1.0 - value;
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

// What a PGM (P2/P5) or PNG header says: the size, and the brightest value (a PGM's maxval; 255
// for PNG, which OpenCV reads as 8 bits). Read before OpenCV decodes a byte, so the cell limit
// holds whatever the image claims; nullopt for any other format or a truncated header.
struct ImageHeader {
  std::uint64_t width = 0, height = 0, maxval = 255;
  bool pgm = false;
};

// The next whole number of a PGM header (after whitespace and '#' comments); nullopt if none.
std::optional<std::uint64_t> pgm_header_number(std::istream& in) {
  int c = in.get();
  while (c != EOF && (std::isspace(c) || c == '#')) {
    if (c == '#')
      while (c != EOF && c != '\n') c = in.get();
    c = in.get();
  }
  if (c == EOF || !std::isdigit(c)) return std::nullopt;
  std::uint64_t value = 0;
  while (c != EOF && std::isdigit(c) && value < (std::uint64_t(1) << 40)) {
    value = value * 10 + std::uint64_t(c - '0');
    c = in.get();
  }
  // Whitespace ends a number ("255abc" or "0xff" is no maxval: OpenCV read such a header its own way).
  if (!std::isspace(c)) return std::nullopt;
  return value;
}

std::optional<ImageHeader> image_header(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[24] = {};
  in.read(head, sizeof head);
  const std::streamsize got = in.gcount();
  const auto* u = reinterpret_cast<const unsigned char*>(head);
  if (got == 24 && u[0] == 0x89 && head[1] == 'P' && head[2] == 'N' && head[3] == 'G') {  // IHDR, big-endian
    auto be32 = [&](int i) {
      return (std::uint64_t(u[i]) << 24) | (std::uint64_t(u[i + 1]) << 16) | (std::uint64_t(u[i + 2]) << 8) | u[i + 3];
    };
    return ImageHeader{be32(16), be32(20), 255, false};
  }
  if (got < 3 || head[0] != 'P' || (head[1] != '5' && head[1] != '2')) return std::nullopt;
  in.clear();
  in.seekg(2);
  const auto w = pgm_header_number(in), h = pgm_header_number(in), maxval = pgm_header_number(in);
  if (!w || !h || !maxval) return std::nullopt;
  return ImageHeader{*w, *h, *maxval, true};
}

// The image's header, checked: PGM or PNG, at most kMaxMapCells cells within the world's span,
// a PGM's maxval in [1, 65535].
ImageHeader checked_image_header(config::YamlMap& y, const fs::path& image_path, double resolution) {
  if (const std::string problem = config::input_file_problem(image_path, std::uintmax_t(1) << 30, "a map image");
      !problem.empty())
    y.fail("image", problem);
  const std::optional<ImageHeader> header = image_header(image_path);
  if (!header)
    y.fail("image", "'" + image_path.string() + "' is not a PGM (P2/P5) or PNG image (or its header is cut short)");
  const auto [w, h, maxval, pgm] = *header;
  if (w == 0 || h == 0 || w > kMaxMapCells || h > kMaxMapCells || w * h > kMaxMapCells)
    y.fail("image", "'" + image_path.string() + "' is " + std::to_string(w) + " x " + std::to_string(h) +
                        " pixels; a map may hold at most 100,000,000 cells (e.g. 10000 x 10000)");
  if (double(std::max(w, h)) * resolution > 2.0 * kMaxExtent)
    y.fail("image", "'" + image_path.string() + "' at " + std::to_string(resolution) +
                        " m per cell reaches beyond the ±10000 m a world may span");
  if (pgm && (maxval == 0 || maxval > 65535))
    y.fail("image", "'" + image_path.string() + "' has maxval " + std::to_string(maxval) + "; expected 1 to 65535");
  return *header;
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
  const ImageHeader header = checked_image_header(y, image_path, resolution);
  // A PGM as stored (8 or 16 bits), each value over its maxval as ROS's map_server reads it; a
  // PNG as 8-bit grey.
  const cv::Mat img = cv::imread(image_path.string(), header.pgm ? cv::IMREAD_UNCHANGED : cv::IMREAD_GRAYSCALE);
  if (img.empty() || img.channels() != 1 || (img.depth() != CV_8U && img.depth() != CV_16U))
    y.fail("image", "cannot read image '" + image_path.string() + "' (a grey PGM or a PNG expected)");
  const int maxval = header.pgm ? int(header.maxval) : 255;
  std::vector<std::uint8_t> cell_of(std::size_t(img.depth() == CV_16U ? 65536 : 256));  // by stored value
  for (std::size_t v = 0; v < cell_of.size(); ++v)
    cell_of[v] = map_cell_of_value(std::min(1.0, double(v) / maxval), negate, occupied_thresh, free_thresh);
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
          cell_of[img.depth() == CV_16U ? img.at<std::uint16_t>(r, c) : img.at<std::uint8_t>(r, c)];
  return grid;
}

localizer::OccupancyGrid load_ros_map(const std::string& yaml_path) {
  return ros_map_from_yaml(config::load_yaml_file(yaml_path), yaml_path);
}

localizer::OccupancyGrid ros_map_from_yaml(const YAML::Node& root, const std::string& yaml_path) {
  config::YamlMap y(root, yaml_path, "", &map_server_keys());
  auto grid = read_map_server(y, yaml_path);
  y.finish();
  return grid;
}

}  // namespace hallway::sim
