// The ROS map_server format, both ways: the YAML + PGM pair hallway writes (the localizer's map in
// every results folder) and the reader of map worlds (sim/world_loader.cpp), a map alone and the
// results folders' map.yaml, one pixel rule for both, so a map written and read back is the same
// grid (tests/localizer/test_localizer.cpp). Only map_server's `trinary`
// mode exists here: occupancy p = 1 − v / maxval (v / maxval when negate; maxval 255 for PNG), occupied above
// occupied_thresh, free below free_thresh, unknown between; `scale` and `raw` are refused by the
// key table (sim/world_keys.cpp).
#pragma once

#include <cstdint>
#include <string>

#include "config/yaml_reader.h"
#include "localizer/occupancy_grid.h"

namespace hallway::sim {

// What hallway writes, and the key table's defaults when a map YAML leaves them out.
inline constexpr double kMapOccupiedThresh = 0.65;
inline constexpr double kMapFreeThresh = 0.196;

// The cell of one image value (0 black to 1 white: the pixel over the image's maxval) under
// map_server's trinary rule.
std::uint8_t map_cell_of_value(double value, bool negate, double occupied_thresh, double free_thresh);

// The P5 PGM of a grid (row 0 at the top): occupied 0, free 254, unknown 205.
std::string map_server_pgm(const localizer::OccupancyGrid& grid);
// Its YAML, naming image_file (beside it), with the thresholds above, negate 0, mode trinary.
std::string map_server_yaml(const localizer::OccupancyGrid& grid, const std::string& image_file);

// The map of a map_server YAML read through y (its keys: sim/world_keys.h map_server_keys; a map
// world's YAML holds them beside `name`): the image (PGM or PNG, relative to the YAML's folder)
// under the trinary rule, within the limits of sim/world_limits.h. Throws config::ConfigError
// naming the file and key.
localizer::OccupancyGrid read_map_server(config::YamlMap& y, const std::string& yaml_path);
// A map_server YAML alone (no other key allowed).
localizer::OccupancyGrid load_ros_map(const std::string& yaml_path);
// The same for a parsed document (config::load_yaml_text), its image relative to yaml_path.
localizer::OccupancyGrid ros_map_from_yaml(const YAML::Node& root, const std::string& yaml_path);

}  // namespace hallway::sim
