// A world: the static geometry the simulator builds as Box2D fixtures and the map rasterizes.
// Either built from primitives (walls with door openings and recesses, boxes, cylinders, convex
// polygons) or from a ROS map_server map, whose occupied cells become boxes.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "localizer/geometry.h"
#include "localizer/occupancy_grid.h"

namespace hallway::sim {

// An opening in a wall, measured along the wall from its start point.
struct OpeningDef {
  double at_m = 0.0;  // distance of the opening's centre from the wall's start
  double width_m = 0.9;
  double recess_m = 0.0;  // > 0: a closed door set back this far behind the wall face; 0: open
  double leaf_thickness_m = 0.05;
};

// A straight wall: its face runs from `from` to `to`; its body lies on `side` of that line
// (left or right when walking from → to), so the face is exactly where the robot sees it.
struct WallDef {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
  double thickness_m = 0.2;
  enum class Side { kLeft, kRight, kCenter } side = Side::kCenter;
  std::vector<OpeningDef> openings;
};

struct WorldDef {
  std::string name;
  std::string file;  // where it was loaded from, for messages
  localizer::Geometry geometry;
  // Set for a map_server world: the map as given (the localizer's map is then this grid).
  std::optional<localizer::OccupancyGrid> grid;
};

// Appends the wall's boxes (segments between openings, door leaves and jambs) to geometry.
void add_wall(const WallDef& wall, localizer::Geometry& geometry);

// Occupied cells become boxes, merged along rows so a wall is a few long fixtures.
localizer::Geometry geometry_from_grid(const localizer::OccupancyGrid& grid);
// The boxes geometry_from_grid makes of grid (its rows' runs of occupied cells), counted without
// making them.
std::size_t grid_box_count(const localizer::OccupancyGrid& grid);

// The localizer's map of a world: the map_server grid itself, or the rasterized geometry.
localizer::OccupancyGrid world_map(const WorldDef& world, double resolution_m);

}  // namespace hallway::sim
