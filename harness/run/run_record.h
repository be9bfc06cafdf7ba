// What one run of a source records: per scan, the ground truth (where known), the odometry and
// every variant's estimate with its cost. Plain data; metrics and writers read it.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "localizer/localizer.h"
#include "localizer/pose2.h"

namespace hallway::harness {

struct ScanRecord {
  localizer::Estimate estimate;
  double ms = 0.0;             // wall time of update()
  double matching_rate = 0.0;  // at the estimate, on the localizer's map
};

struct VariantTrack {
  std::string name;
  std::vector<ScanRecord> scans;
  // An external localizer that failed (external_localizer.h): why; its scans are then incomplete
  // and the variant is left out of the scores (take_failures in run_loop.h).
  std::string failure;
  double startup_wall_s = 0.0;  // wall time of the start (reset): an external's until it is ready
};

struct RunRecord {
  std::uint64_t seed = 0;
  std::size_t first_scan = 0;              // source index of the first scan recorded (a log
                                           // replay starts at its first keyframe); 0 for a simulation
  std::vector<double> stamps_s;            // per scan
  std::vector<localizer::Pose2> truth;     // per scan, T_map_base (empty when unknown)
  std::vector<localizer::Pose2> odometry;  // per scan, odometry frame
  std::vector<VariantTrack> variants;      // in the order they ran
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double source_wall_time_s = 0.0;  // spent producing readings (simulation)
  std::size_t waypoints_reached = 0;
  std::size_t waypoint_count = 0;
  bool route_finished = false;         // the route was done (not ended by time or lack of progress)
  std::string ended_by;                // sim::run_end_name of the simulation's end; empty for a replay
  bool unknown_start = false;          // the variants began without a pose (reset_unknown)
  std::vector<double> kidnap_times_s;  // when the robot was kidnapped (simulation)
};

}  // namespace hallway::harness
