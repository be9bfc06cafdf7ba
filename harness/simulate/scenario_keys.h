// The key table (config/yaml_keys.h) of scenario files: the top level and every sub-map, the
// `localizer:` block included (localizer_settings.h). harness/simulate/scenario.cpp and
// scenario_disturbances.cpp read their keys through it; tools/gen_docs.cpp prints it.
#pragma once

#include <vector>

#include "config/yaml_keys.h"

namespace hallway::harness {

const config::KeyBlock& scenario_keys();

// Shared by the rows of scenario_keys.cpp and scenario_disturbance_keys.cpp.
inline constexpr double kDay = 86400.0;  // s; no run, fault or person is timed later than a day
inline constexpr const char* kInWorld = "inside the world's extent and not inside an obstacle";

// The robot's blocks (scenario_robot_keys.cpp): robot, encoders, gyro, lidar.
const config::KeyBlock& robot_keys();
const config::KeyBlock& encoder_keys();
const config::KeyBlock& gyro_keys();
const config::KeyBlock& lidar_keys();

// people, faults, clutter and map (scenario_disturbance_keys.cpp), rows of scenario_keys().
std::vector<config::KeySpec> disturbance_rows();

}  // namespace hallway::harness
