// The lidar's ray casts. Box2D's b2World::RayCast walks its broad-phase tree and clips whole
// polygons in float for every beam; the world's static fixtures (walls, map cells, clutter) never
// move, so RayCaster copies them once, in double, into a uniform grid of cells that lists the
// edges and circles each cell overlaps, and walks a ray through the cells it crosses (Amanatides
// and Woo, "A Fast Voxel Traversal Algorithm for Ray Tracing", Eurographics 1987), stopping at the
// first cell that holds the nearest hit. Moving bodies (people) are few: each of their fixtures is
// cast by Box2D directly. The robot's own fixtures are never seen.
//
// A hit has Box2D's meaning: a ray enters a shape from outside (a polygon's edge whose outward
// normal faces the ray, a circle whose centre is farther than its radius); a shape the ray starts
// inside is not hit. The polygons are Box2D's (the convex hull it made of the given vertices), so
// the lidar sees exactly the shapes the robot collides with.
#pragma once

#include <box2d/box2d.h>

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace hallway::sim {

class RayCaster {
 public:
  // Copies every fixture of world's static bodies; remembers its other bodies (all bodies are
  // made before: a body added later is not seen).
  explicit RayCaster(const b2World& world);

  // The nearest hit along from + t·direction (direction a unit vector), t in [0, max_m], of any
  // fixture but the robot's; negative when there is none. normal (when given) receives the
  // surface's outward unit normal at the hit. Not for concurrent calls (it marks what it tested).
  double cast(const Eigen::Vector2d& from, const Eigen::Vector2d& direction, double max_m,
              Eigen::Vector2d* normal = nullptr);

 private:
  struct Edge {
    Eigen::Vector2d a, b, outward;
  };
  struct Circle {
    Eigen::Vector2d center;
    double radius;
  };
  // The grid: cells [0, nx) x [0, ny) of side cell_m_ from origin_; cell c lists items
  // items_[begin_[c] .. begin_[c + 1]), an item being an edge (index < edges_.size()) or a circle.
  Eigen::Vector2d origin_{0.0, 0.0};
  double cell_m_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> begin_, items_;
  std::vector<Edge> edges_;
  std::vector<Circle> circles_;
  std::vector<std::uint32_t> tested_;  // the cast that last tested each item
  std::uint32_t cast_id_ = 0;
  std::vector<const b2Body*> moving_;

  void build_grid();
  double cast_static(const Eigen::Vector2d& from, const Eigen::Vector2d& d, double max_m, Eigen::Vector2d* normal);
  // The nearest entering hit of item i along the ray within (.., best]: updates best and normal.
  void test_item(std::uint32_t i, const Eigen::Vector2d& from, const Eigen::Vector2d& d, double& best,
                 Eigen::Vector2d& normal) const;
  double cast_moving(const Eigen::Vector2d& from, const Eigen::Vector2d& d, double max_m,
                     Eigen::Vector2d* normal) const;
};

}  // namespace hallway::sim
