// The scenario keys of a world that fights back (sim/disturbances.h, sim/mapping_drive.h), and
// the checks of positions in the world that every reader of robot or person positions shares.
//   people:  [{from: [x, y], to: [x, y], speed_mps, radius_m, start_s, pause_s}]
//   faults:  {lidar_blind: [{at_s, duration_s}], dust: [{at_s, duration_s, fraction, max_range_m}],
//             wheel_slip: [{at_s, duration_s, slip}], push: [{at_s, duration_s, v_mps, w_deg_s}],
//             beam_dropout: F}
//   clutter: {walls, boxes, cylinders, polygons} as in a world file; in the world, not the map
//   map:     {source: world | mapping_drive, start, waypoints, speed_mps, seed, scan_spacing_m,
//             translation_sigma_m, rotation_sigma_deg, correlation_m}
#pragma once

#include <Eigen/Core>
#include <string>

#include "config/yaml_reader.h"
#include "harness/simulate/scenario.h"
#include "localizer/geometry.h"
#include "sim/world.h"

namespace hallway::harness {

// The world's extent (its geometry's bounding box), for the checks below and their messages.
struct WorldExtent {
  localizer::Bounds b;
  std::string text;  // "[x0, x1] x [y0, y1] m"
  explicit WorldExtent(const sim::WorldDef& world);
  bool contains(const Eigen::Vector2d& p) const;
};

// A position a body is put at (the robot's start, a kidnap, a person's path): inside the extent
// and not inside an obstacle of the world (or of clutter, when given) within half_m of p (a box
// around the body's centre); otherwise a ConfigError naming key.
void check_body_position(config::YamlMap& y, const std::string& key, const Eigen::Vector2d& p,
                         const sim::WorldDef& world, const WorldExtent& extent, double half_m = 0.05,
                         const localizer::Geometry* clutter = nullptr);

// Reads people, faults, clutter and map (each optional) into the scenario; call after the
// world, the robot and the route are read; extent is the world's.
void read_disturbances(config::YamlMap& y, Scenario& sc, const WorldExtent& extent);

}  // namespace hallway::harness
