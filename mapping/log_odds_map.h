// Maps built from scans at known poses: the real logs' keyframe maps (harness/replay/keyframe_map)
// and the simulated mapping drive's (sim/mapping_drive). The localizer is only ever given the grid.
#pragma once

#include <cstdint>
#include <vector>

#include "localizer/laser_scan.h"
#include "localizer/occupancy_grid.h"
#include "localizer/pose2.h"

namespace hallway::mapping {

// Log-odds insertion of scans that keeps surfaces (the mapping step of Cartographer's probability
// grid, mapping/2d/range_data_inserter_2d.cc, in log-odds). Three rules keep a wall that the rays
// run along at grazing angles:
// - Hits outweigh misses, 4.25:1. Cartographer's hit 0.55 / miss 0.49 is +0.20 / -0.04 (5:1) in
//   log-odds; here the hit is p = 0.70 (+0.85), so that one hit makes a cell occupied, which the
//   sparse keyframe maps of real logs need, and the miss p = 0.45 (-0.20), so that three misses
//   make a cell free. Why the ratio: a ray that ends on a wall 1 m across and u m along runs inside
//   the row of the wall's cells for its last 0.025 u m (half a 0.05 m cell at slope 1/u), and the
//   ends of 0.5 deg beams lie 0.0087 u^2 m apart there, so one scan crosses about 2.9/u of the row.
//   Scans every 0.25 m from 5 to 20 m ahead of a cell that was last hit (at the clamp, 5) give it
//   about 4 * 2.9 * ln 4 = 16 misses (counted in tests/mapping/test_mapping.cpp's drive, for cells 5 to
//   10 m ahead of its last pose: 12 to 25 misses, 1 to 4 hits): at -0.2 a cell keeps about 2 of
//   its 5, at -0.4 it is cleared.
// - One update per cell per scan (Cartographer's update markers): the scan's hit cells are found
//   first and take one hit each; every other cell its rays cross takes one miss. A miss never
//   clears a cell that the same scan hits, and the beam count does not weigh a scan.
// - A ray's free part stops end_guard_cells (Chebyshev) before its end cell. Bresenham steps are
//   8-connected and each comes one cell (Chebyshev) closer to the end, so with 1 exactly the cell
//   before the end is spared: the ray stops one cell short, and no cell of the end cell's
//   8-neighbourhood on the ray is cleared. That is the cell a grazing ray crosses just in front of
//   the surface it ends on, which nearer beams hit.
// No-returns (and readings beyond max_ray_m) have no surface: they clear up to
// min(max_ray_m, LaserScan::range_max_m), end cell included, since a no-return says only that
// nothing lies within the sensor's range.
struct LogOddsConfig {
  double hit_log_odds = 0.85;   // log(0.70 / 0.30): added once per scan to each cell a beam ends in
  double miss_log_odds = -0.2;  // log(0.45 / 0.55): added once per scan to each other cell crossed
  double clamp = 5.0;           // |log-odds| never exceeds this
  double occupied_above = 0.5;  // log-odds above: occupied; below free_below: free; else unknown
  double free_below = -0.5;
  double max_ray_m = 30.0;           // hits count up to this range, m; no-returns clear only this far
  int end_guard_cells = 1;           // cells (Chebyshev) before a hit's end cell that its ray leaves alone
  bool update_once_per_scan = true;  // false: every beam updates every cell it crosses (legacy)
};

// The earlier insertion rules (hit +0.85, miss -0.4, every beam clearing up to its end cell, a
// cell updated once per beam), kept to measure what the rules above change. One difference stays:
// no-returns stop at the sensor's range (before, at max_ray_m even past it; no real log's no-return
// value is below 30 m, so on the shared logs the legacy map is the old one).
LogOddsConfig legacy_log_odds();

struct ScanAtPose {
  const localizer::LaserScan* scan = nullptr;
  localizer::Pose2 T_map_base;
};

// Log-odds occupancy from scans at known poses (the real-log maps), inserted scan by scan in order
// with the rules of LogOddsConfig; rays are traced cell by cell (Bresenham) from the laser's cell.
// A map of more than max_cells cells is refused before it is allocated: std::length_error saying
// its size and extent (a pose far from the others would otherwise ask for gigabytes).
localizer::OccupancyGrid build_from_scans(const std::vector<ScanAtPose>& scans, double resolution_m,
                                          const LogOddsConfig& config = {}, double margin_m = 1.0,
                                          std::uint64_t max_cells = std::uint64_t(1) << 40);

}  // namespace hallway::mapping
