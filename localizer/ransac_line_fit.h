// RANSAC line extraction, the line finder of the paper's ICP-based comparison (Table 5).
//
// Sequential RANSAC over the scan's points: draw two points from those not yet explained, count the
// points within inlier_distance_m of their line, keep the best of max_trials draws; refit the
// winner by (unweighted) least squares on its inliers and recount. A RANSAC line is infinite, but
// the environment measure needs segments with ends and a scan order, so the inliers are split into
// runs wherever consecutive inliers (in beam order) lie more than max_point_gap_m apart, and only
// the run with the most points becomes a segment; its points leave the pool. A hypothesis whose
// best run is too small or too short removes its inliers without a segment (scattered collinear
// points), so every round makes progress. Stops when fewer than min_inliers points remain, after
// max_lines lines, or when the best draw has fewer than min_inliers inliers.
//
// Deterministic for a given generator state: the caller passes the generator (no global state).
// The covariance of each segment is the unweighted least-squares one (residual variance), since
// RANSAC, unlike the weighted fit, uses no sensor model.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "scan_segmentation.h"
#include "weighted_line_fit.h"

namespace hallway::localizer {

struct RansacLineConfig {
  int max_trials = 100;             // two-point draws per extracted line
  double inlier_distance_m = 0.03;  // a point this close to a line is an inlier, m
  int min_inliers = 5;              // a segment needs at least this many points
  double max_point_gap_m = 0.30;    // consecutive inliers farther apart start a new run, m
  double min_length_m = 0.10;       // shorter runs are not segments, m
  int max_lines = 30;
  std::uint32_t seed = 1;  // the variant seeds one generator per scan from (seed, scan index)
};

struct RansacResult {
  std::vector<LineSegment> lines;  // sorted by first beam (scan order)
  int trials = 0;                  // draws over all rounds
  int rounds = 0;                  // hypotheses accepted (with or without a segment)
  int unexplained = 0;             // points left over
};

RansacResult extract_lines_ransac(const std::vector<ScanPoint>& points, const RansacLineConfig& config,
                                  std::mt19937& rng);

}  // namespace hallway::localizer
