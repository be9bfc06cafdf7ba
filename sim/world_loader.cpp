#include "sim/world_loader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "config/yaml_reader.h"
#include "localizer/pose2.h"
#include "sim/map_server.h"
#include "sim/world_keys.h"
#include "sim/world_limits.h"

namespace hallway::sim {
namespace {

namespace fs = std::filesystem;

WallDef read_wall(config::YamlMap& y) {
  WallDef w;
  w.from = y.vec2("from");
  w.to = y.vec2("to");
  if ((w.to - w.from).norm() < kMinFeature) y.fail("to", "a wall must be at least " + kMinFeatureText + " long");
  w.thickness_m = y.number("thickness", w.thickness_m);
  const std::string side = y.choice("side");
  w.side = side == "left" ? WallDef::Side::kLeft : side == "right" ? WallDef::Side::kRight : WallDef::Side::kCenter;
  const double length = (w.to - w.from).norm();
  for (auto& o : y.maps("openings")) {
    OpeningDef d;
    d.at_m = o.required_number("at", 0.0, length);
    d.width_m = o.number("width", d.width_m, kMinFeature, length);  // narrowed to the wall's length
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
      // Width and leaf thickness are at least kMinFeature by their rows; a recess is 0 or as much.
      if (sorted[i].recess_m > 0.0 && sorted[i].recess_m < kMinFeature)
        y.fail("openings", "an opening's recess (when set) must be at least " + kMinFeatureText);
      from_m = sorted[i].at_m + 0.5 * sorted[i].width_m;
    }
  }
  y.finish();
  return w;
}

// Convex and simple: every turn is to the left and the turns add up to one full turn (a star's
// left turns add up to two or more). Wide: at least kMinFeature in every direction (for a convex
// polygon, the least over its edges of the farthest vertex from the edge's line), so that Box2D's
// hull of the welded vertices keeps an area; an edge of 2 cm and a height of 1e-7 m aborted it.
void check_convex_and_wide(config::YamlMap& y, const std::vector<Eigen::Vector2d>& v) {
  const std::size_t n = v.size();
  double turning = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e1 = v[(i + 1) % n] - v[i], e2 = v[(i + 2) % n] - v[(i + 1) % n];
    const double cross = e1.x() * e2.y() - e1.y() * e2.x();
    if (cross < -1e-12) y.fail("points", "the polygon must be convex (split it into several)");
    turning += std::atan2(cross, e1.dot(e2));
  }
  if (std::abs(turning - 2.0 * localizer::kPi) > 1e-6)
    y.fail("points", "the polygon's edges cross each other (it winds " +
                         std::to_string(turning / (2.0 * localizer::kPi)) +
                         " times); list its corners in order around it");
  double width = INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = v[i], edge = (v[(i + 1) % n] - a).normalized();
    double far = 0.0;
    for (const Eigen::Vector2d& p : v) far = std::max(far, std::abs(edge.x() * (p - a).y() - edge.y() * (p - a).x()));
    width = std::min(width, far);
  }
  if (width < kMinFeature)
    y.fail("points", "the polygon is " + std::to_string(width) + " m wide; every obstacle must be at least " +
                         kMinFeatureText + " wide in every direction");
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
  check_convex_and_wide(y, poly.vertices);
  y.finish();
  return poly;
}

}  // namespace

WorldDef load_world(const std::string& path) { return world_from_yaml(config::load_yaml_file(path), path); }

WorldDef world_from_yaml(const YAML::Node& root, const std::string& path) {
  config::YamlMap y(root, path, "", root["image"] ? &world_map_server_keys() : &world_keys());
  WorldDef world;
  world.file = path;
  world.name = y.string("name", fs::path(path).stem().string());
  if (y.has("image")) {
    world.grid = read_map_server(y, path);
    if (world.grid->occupied_count() == 0) y.fail("image", "the map has no occupied cell");
    if (const std::size_t boxes = grid_box_count(*world.grid); boxes > kMaxMapBoxes)
      y.fail("image", "the map's occupied cells make " + std::to_string(boxes) +
                          " Box2D boxes (one per run of occupied cells along a row); a map may make at most " +
                          std::to_string(kMaxMapBoxes) + " (is it fragmented, e.g. noise or a dither?)");
    world.geometry = geometry_from_grid(*world.grid);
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
    const Eigen::Vector2d c = b.vec2("center");
    const Eigen::Vector2d size = b.vec2("size");
    const double yaw = localizer::deg_to_rad(b.number("yaw_deg"));
    b.finish();
    geometry.polygons.push_back(localizer::make_box(c, size, yaw));
  }
  for (auto& c : y.maps("cylinders")) {
    localizer::Circle circle;
    circle.center = c.vec2("center");
    circle.radius_m = c.required_number("radius");
    c.finish();
    geometry.circles.push_back(circle);
  }
  for (auto& p : y.maps("polygons")) geometry.polygons.push_back(read_polygon(p));
}

}  // namespace hallway::sim
