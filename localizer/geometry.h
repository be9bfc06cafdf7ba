// Plain 2D geometry of a world: the shapes the simulator builds as static Box2D fixtures and the
// map rasterizes. No Box2D here: the simulator converts, the localizer only sees these.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hallway::localizer {

struct ConvexPolygon {
  std::vector<Eigen::Vector2d> vertices;  // counter-clockwise, at least 3
};

struct Circle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
};

struct Geometry {
  std::vector<ConvexPolygon> polygons;
  std::vector<Circle> circles;
};

struct Bounds {
  Eigen::Vector2d min{0.0, 0.0};
  Eigen::Vector2d max{0.0, 0.0};
  bool empty = true;
};

Bounds bounds_of(const Geometry& geometry);

// An axis-aligned box as a convex polygon, rotated by yaw about its centre.
ConvexPolygon make_box(const Eigen::Vector2d& center, const Eigen::Vector2d& size, double yaw_rad);

// True when the polygon and the axis-aligned square [lo, hi] share a region of positive area
// (separating axis test); touching along an edge does not count.
bool overlaps_box(const ConvexPolygon& polygon, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);
bool overlaps_box(const Circle& circle, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);

}  // namespace hallway::localizer
