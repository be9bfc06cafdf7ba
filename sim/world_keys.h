// The key table (config/yaml_keys.h) of world files: a world of primitives, a map_server world, and the
// primitives alone (a scenario's `clutter:`). sim/world_loader.cpp reads its keys through these.
#pragma once

#include "config/yaml_keys.h"

namespace hallway::sim {

const config::KeyBlock& world_keys();             // walls, boxes, cylinders, polygons (and name)
const config::KeyBlock& world_map_server_keys();  // a world given as a ROS map_server map (and name)
const config::KeyBlock& map_server_keys();        // a map_server YAML alone (map_server.h load_ros_map)
const config::KeyBlock& primitive_keys();         // walls, boxes, cylinders, polygons

}  // namespace hallway::sim
