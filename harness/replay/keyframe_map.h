// The real-log protocol's use of the corrected keyframes (docs/replay.md "Protocol for real logs" and
// ../shared/docs/keyframe-protocol.md): the even-numbered keyframes (the 0th, 2nd, 4th ... line of
// the keyframes file) build the map, log-odds occupancy from their scans at their corrected poses
// (in keyframe order, with the surface-keeping insertion of mapping::LogOddsConfig); the
// odd-numbered ones are held out, their scans never touch the map, and scores are taken there.
//
// The logs state no laser mount, so the laser sits at the robot pose (the reader gives FLASER scans
// T_base_laser = identity); readings at or above the log's no-return value only clear free space
// (LaserScan::range_max_m, set by the reader).
#pragma once

#include <string>
#include <vector>

#include "harness/formats/carmen_log.h"
#include "harness/formats/dataset.h"
#include "localizer/occupancy_grid.h"
#include "mapping/log_odds_map.h"

namespace hallway::harness {

struct KeyframeMapConfig {
  double resolution_m = 0.05;
  mapping::LogOddsConfig log_odds;  // mapping::build_from_scans defaults
  double margin_m = 1.0;            // free border around the scanned extent
};

// Log-odds occupancy from the scans of `keyframes` (log.scans[k.scan_index]) at k.pose. A map of
// more than sim::kMaxMapCells cells is refused (LogError naming keyframes_file) before allocation.
localizer::OccupancyGrid keyframe_map(const CarmenLog& log, const std::vector<Keyframe>& keyframes,
                                      const KeyframeMapConfig& config, const std::string& keyframes_file);

}  // namespace hallway::harness
