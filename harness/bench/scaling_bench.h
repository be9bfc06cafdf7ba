// `hallway bench scaling`: what a scan costs as the world grows. Straight corridors like corridor70
// (2 m wide, doors every ~7 m) from 70 m to 7 km, a 60 m drive in each: time per tracked scan,
// matching rate and RMSE of csm, map size and precompute, and simulation throughput; then time per
// scan against the beam count (180, 541, 1081) on the 70 m corridor.
#pragma once

#include <string>
#include <vector>

#include "harness/formats/json.h"
#include "sim/world.h"

namespace hallway::harness {

struct ScalingConfig {
  std::string base_scenario = "scenarios/corridor70.yaml";  // robot, lidar and localizer settings
  std::vector<double> lengths_m = {70.0, 700.0, 1700.0, 2800.0, 7000.0};
  std::vector<int> beams = {180, 541, 1081};
  double drive_m = 60.0;
};

struct ScalingRow {
  double length_m = 0.0;
  int beams = 0;
  int map_width = 0, map_height = 0;
  double map_ms = 0.0;       // rasterizing the world
  double field_ms = 0.0;     // likelihood field and the matcher's tables
  double scans_per_s = 0.0;  // simulation alone (odometry only)
  std::size_t scans = 0;
  double median_ms_per_scan = 0.0;  // csm
  double mean_ms_per_scan = 0.0;
  double matching_rate = 0.0;
  double rmse_translation_m = 0.0;
};

struct ScalingResult {
  std::vector<ScalingRow> lengths;  // at the base scenario's beam count
  std::vector<ScalingRow> beams;    // on the shortest corridor
};

// A corridor `length_m` long along x from 0, faces at y = ±1 m, closed ends; doors (recessed, some
// open) every ~7 m on alternating sides and extinguishers every ~17 m, spaced by a fixed sequence.
sim::WorldDef long_corridor(double length_m);

ScalingResult run_scaling_bench(const ScalingConfig& config);
std::string scaling_table(const ScalingResult& result);
Json scaling_json(const ScalingResult& result);

}  // namespace hallway::harness
