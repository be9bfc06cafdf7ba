// A localizer's map as a SLAM system would have made it (scenarios/corridor70_mapped.yaml): a
// separate simulated mapping drive through the world, its scans inserted by log-odds
// (mapping::build_from_scans, the real-log maps' rules) at poses with the error a SLAM
// trajectory has. Walls come out slightly bent and doubled where the heading error drifts, cells
// are missing where no beam reached and extra where the noise put hits, so a simulated run no
// longer localizes against the exact geometry it is simulated in.
//
// The pose error is a stationary Gauss-Markov (Ornstein-Uhlenbeck) process along the distance
// travelled, independently in x, y and heading, zero at the start (the map's frame is the
// mapping drive's start, which is the world frame): over a step of ds,
//   e ← a e + σ √(1 − a²) n,  a = exp(−ds / correlation_m),  n ~ N(0, 1),
// so neighbouring scans agree (a SLAM system's local consistency) while the error wanders by σ
// over tens of metres (its global drift).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "localizer/occupancy_grid.h"
#include "localizer/pose2.h"
#include "sim/simulation.h"
#include "sim/world.h"

namespace hallway::sim {

struct MappingDrive {
  localizer::Pose2 start;                  // T_world_base at the drive's start
  std::vector<Eigen::Vector2d> waypoints;  // the drive's route
  double speed_mps = 0.5;
  std::uint64_t seed = 1000;                               // the drive's own seed, apart from the run's seeds
  double scan_spacing_m = 0.2;                             // a scan is inserted every this far travelled
  double translation_sigma_m = 0.03;                       // σ of the x and y error
  double rotation_sigma_rad = localizer::deg_to_rad(0.3);  // σ of the heading error
  double correlation_m = 10.0;
};

// Drives the robot and lidar of `robot` (its robot, encoders, lidar and tracker; no people,
// faults, clutter or kidnaps) along the drive through world and returns the log-odds map at
// resolution_m.
localizer::OccupancyGrid map_from_mapping_drive(const WorldDef& world, const SimConfig& robot,
                                                const MappingDrive& drive, double resolution_m);

}  // namespace hallway::sim
