// Loads a world YAML: either primitives (walls, boxes, cylinders, polygons) or a ROS map_server
// map (a YAML with image, resolution, origin, occupied_thresh, free_thresh, negate).
#pragma once

#include <string>

#include "config/yaml_reader.h"
#include "sim/world.h"

namespace hallway::sim {

// Throws ConfigError naming file, line and key on any bad input.
WorldDef load_world(const std::string& path);
// The world of a parsed document (config::load_yaml_text for text in memory); path names it in
// messages, and an image is read relative to it.
WorldDef world_from_yaml(const YAML::Node& root, const std::string& path);

// The primitives of a map (walls, boxes, cylinders, polygons), appended to geometry: a world's,
// or a scenario's `clutter:` (in the simulated world, not in the map).
void read_primitives(config::YamlMap& y, localizer::Geometry& geometry);

}  // namespace hallway::sim
