#include "sim/world_loader.h"

#include <box2d/b2_settings.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <utility>

#include "config/yaml_reader.h"
#include "localizer/pose2.h"
#include "sim/map_server.h"
#include "sim/world_keys.h"

namespace hallway::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kMaxExtent = 10000.0;  // metres; keeps a typo from allocating a huge map
// The smallest edge Box2D keeps: polygon vertices closer than about 2 · b2_linearSlop (5 mm) are
// welded, and a polygon left with fewer than three vertices fails Box2D's assertions. Every wall,
// box, polygon edge and map cell is checked against this before it reaches Box2D (issue 12, item 1).
constexpr double kMinFeature = 4.0 * b2_linearSlop;  // 0.02 m
const std::string kMinFeatureText = "0.02 m (Box2D welds shorter edges)";

// A map_server image may hold at most this many cells (10000 x 10000): its header is read first,
// so a header that claims 100000 x 100000 is refused by name before OpenCV allocates (issue 12,
// items 3 and 5).
constexpr std::uint64_t kMaxMapCells = 100000000;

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

localizer::OccupancyGrid read_ros_map(config::YamlMap& y, const std::string& yaml_path) {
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

Eigen::Vector2d checked_point(config::YamlMap& y, const std::string& key) {
  const Eigen::Vector2d p = y.vec2(key);
  if (p.cwiseAbs().maxCoeff() > kMaxExtent) y.fail(key, "coordinates must be within ±10000 m");
  return p;
}

WallDef read_wall(config::YamlMap& y) {
  WallDef w;
  w.from = checked_point(y, "from");
  w.to = checked_point(y, "to");
  if ((w.to - w.from).norm() < kMinFeature) y.fail("to", "a wall must be at least " + kMinFeatureText + " long");
  w.thickness_m = y.number("thickness", w.thickness_m);
  if (w.thickness_m < kMinFeature) y.fail("thickness", "must be at least " + kMinFeatureText);
  const std::string side = y.choice("side");
  w.side = side == "left" ? WallDef::Side::kLeft : side == "right" ? WallDef::Side::kRight : WallDef::Side::kCenter;
  const double length = (w.to - w.from).norm();
  for (auto& o : y.maps("openings")) {
    OpeningDef d;
    d.at_m = o.required_number("at", 0.0, length);
    d.width_m = o.number("width", d.width_m, 0.0, length, true);
    d.recess_m = o.number("recess", d.recess_m);
    d.leaf_thickness_m = o.number("leaf_thickness", d.leaf_thickness_m);
    if (d.at_m - 0.5 * d.width_m < -1e-9 || d.at_m + 0.5 * d.width_m > length + 1e-9)
      o.fail("at", "the opening must lie within the wall (length " + std::to_string(length) + " m)");
    if (d.recess_m > 0.0 && w.side == WallDef::Side::kCenter)
      o.fail("recess", "a recessed door needs the wall's side (left or right) to know which way is back");
    o.finish();
    w.openings.push_back(d);
  }
  std::vector<OpeningDef> sorted = w.openings;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.at_m < b.at_m; });
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i].at_m - 0.5 * sorted[i].width_m < sorted[i - 1].at_m + 0.5 * sorted[i - 1].width_m)
      y.fail("openings", "openings overlap near " + std::to_string(sorted[i].at_m) + " m");
  }
  // The pieces of wall the openings leave (and each leaf and recess) become Box2D boxes too.
  double from_m = 0.0;
  for (std::size_t i = 0; i <= sorted.size(); ++i) {
    const double to_m = i < sorted.size() ? sorted[i].at_m - 0.5 * sorted[i].width_m : length;
    const double piece_m = to_m - from_m;
    if (piece_m > 1e-9 && piece_m < kMinFeature)
      y.fail("openings", "the wall left between openings near " + std::to_string(from_m) + " m is " +
                             std::to_string(piece_m) + " m; it must be 0 or at least " + kMinFeatureText);
    if (i < sorted.size()) {
      if (sorted[i].width_m < kMinFeature || sorted[i].leaf_thickness_m < kMinFeature ||
          (sorted[i].recess_m > 0.0 && sorted[i].recess_m < kMinFeature))
        y.fail("openings",
               "an opening's width, leaf_thickness and recess (when set) must be at least " + kMinFeatureText);
      from_m = sorted[i].at_m + 0.5 * sorted[i].width_m;
    }
  }
  y.finish();
  return w;
}

localizer::ConvexPolygon read_polygon(config::YamlMap& y) {
  const YAML::Node pts = y.node("points");
  if (!pts || !pts.IsSequence() || pts.size() < 3 || pts.size() > std::size_t(b2_maxPolygonVertices))
    y.fail("points", "expected a list of 3 to " + std::to_string(b2_maxPolygonVertices) + " [x, y] points");
  localizer::ConvexPolygon poly;
  for (const auto& p : pts) {
    const auto v = config::read_numbers(y, p, "points", 2);
    poly.vertices.emplace_back(v[0], v[1]);
  }
  // Orient counter-clockwise and require convexity.
  double area = 0.0;
  const auto& v = poly.vertices;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto& a = v[i];
    const auto& b = v[(i + 1) % v.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  if (std::abs(area) < 1e-9) y.fail("points", "the polygon has no area");
  for (std::size_t i = 0; i < poly.vertices.size(); ++i) {
    const Eigen::Vector2d& a = poly.vertices[i];
    if (a.cwiseAbs().maxCoeff() > kMaxExtent) y.fail("points", "coordinates must be within ±10000 m");
    if ((poly.vertices[(i + 1) % poly.vertices.size()] - a).norm() < kMinFeature)
      y.fail("points", "every edge must be at least " + kMinFeatureText);
  }
  if (area < 0) std::reverse(poly.vertices.begin(), poly.vertices.end());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Eigen::Vector2d e1 = v[(i + 1) % v.size()] - v[i], e2 = v[(i + 2) % v.size()] - v[(i + 1) % v.size()];
    if (e1.x() * e2.y() - e1.y() * e2.x() < -1e-12)
      y.fail("points", "the polygon must be convex (split it into several)");
  }
  y.finish();
  return poly;
}

}  // namespace

localizer::OccupancyGrid load_ros_map(const std::string& yaml_path) {
  config::YamlMap y(config::load_yaml_file(yaml_path), yaml_path, "", &map_server_keys());
  auto grid = read_ros_map(y, yaml_path);
  y.finish();
  return grid;
}

WorldDef load_world(const std::string& path) {
  const YAML::Node root = config::load_yaml_file(path);
  config::YamlMap y(root, path, "", root["image"] ? &world_map_server_keys() : &world_keys());
  WorldDef world;
  world.file = path;
  world.name = y.string("name", fs::path(path).stem().string());
  if (y.has("image")) {
    world.grid = read_ros_map(y, path);
    world.geometry = geometry_from_grid(*world.grid);
    if (world.grid->occupied_count() == 0) y.fail("image", "the map has no occupied cell");
    y.finish();
    return world;
  }
  read_primitives(y, world.geometry);
  y.finish();
  if (world.geometry.polygons.empty() && world.geometry.circles.empty())
    throw config::ConfigError(path + ":1: the world has no geometry (walls, boxes, cylinders, polygons or image)");
  return world;
}

void read_primitives(config::YamlMap& y, localizer::Geometry& geometry) {
  for (auto& w : y.maps("walls")) add_wall(read_wall(w), geometry);
  for (auto& b : y.maps("boxes")) {
    const Eigen::Vector2d c = checked_point(b, "center");
    const Eigen::Vector2d size = b.vec2("size");
    if (!(size.minCoeff() >= kMinFeature)) b.fail("size", "both sides must be at least " + kMinFeatureText);
    const double yaw = localizer::deg_to_rad(b.number("yaw_deg"));
    b.finish();
    geometry.polygons.push_back(localizer::make_box(c, size, yaw));
  }
  for (auto& c : y.maps("cylinders")) {
    localizer::Circle circle;
    circle.center = checked_point(c, "center");
    circle.radius_m = c.required_number("radius");
    c.finish();
    geometry.circles.push_back(circle);
  }
  for (auto& p : y.maps("polygons")) geometry.polygons.push_back(read_polygon(p));
}

}  // namespace hallway::sim
