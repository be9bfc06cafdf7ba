// Segmentation of an ordered scan into runs of points that lie on one straight line: the first
// step of the line extraction of Algorithm 2 (section III.B).
//
// Two stages, both on the points in beam order:
//  1. Breakpoints. A missing beam (no-return or invalid) or a range jump breaks the scan into
//     clusters. The jump threshold is the adaptive breakpoint detector of Borges & Aldon (2004):
//     consecutive points farther apart than r·sin(Δφ)/sin(λ − Δφ) + 3σ_ρ, with r the range of the
//     earlier point, Δφ the angle between the two beams and λ the most grazing incidence on a
//     surface that still counts as continuous, are not on one surface.
//  2. Split and merge (iterative end-point fit) inside each cluster: a run is split at the point
//     farthest from the chord of its end points while that distance exceeds split_distance_m;
//     then neighbouring runs of the same cluster are merged while the total-least-squares line of
//     their union stays within split_distance_m of every point (this undoes splits caused by noisy
//     chord end points). The split point belongs to both halves, so a corner is shared.
// Runs with fewer than min_points points or shorter than min_length_m are dropped (clutter,
// cylinders seen edge-on, mixed pixels).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "laser_scan.h"
#include "pose2.h"

namespace hallway::localizer {

// A valid scan endpoint in the laser frame, with its polar reading (eq 6's ρ_i and β_i).
struct ScanPoint {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  // laser frame, m
  double range_m = 0.0;                         // ρ_i
  double bearing_rad = 0.0;                     // β_i
  int beam = 0;                                 // index into LaserScan::ranges_m
};

// The valid endpoints of the scan with range below max_range_m, in beam order, in the laser frame.
std::vector<ScanPoint> scan_points_in_laser(const LaserScan& scan,
                                            double max_range_m = std::numeric_limits<double>::infinity());

struct SegmentationConfig {
  int max_missing_beams = 0;                       // more missing beams in a row break a cluster
  double breakpoint_lambda_rad = deg_to_rad(5.0);  // λ of the adaptive breakpoint
  double breakpoint_sigma_m = 0.012;               // σ_ρ of the adaptive breakpoint (LMS111), m
  double split_distance_m = 0.04;                  // split/merge tolerance of a point from the line, m
  int min_points = 5;                              // shorter runs are dropped
  double min_length_m = 0.10;                      // distance between a run's end points, m
};

// A run of points [first, last] (inclusive indices into the ScanPoint vector).
struct Segment {
  int first = 0;
  int last = 0;
  int size() const { return last - first + 1; }
};

struct SegmentationResult {
  std::vector<Segment> segments;  // in beam order
  int clusters = 0;               // after the breakpoint stage
  int splits = 0;
  int merges = 0;
  int dropped = 0;  // runs below min_points or min_length_m
};

// Stage 1 alone: clusters between breakpoints, in beam order (no minimum size applied).
std::vector<Segment> split_at_breakpoints(const std::vector<ScanPoint>& points, const SegmentationConfig& config);

// Both stages.
SegmentationResult segment_scan(const std::vector<ScanPoint>& points, const SegmentationConfig& config);

}  // namespace hallway::localizer
