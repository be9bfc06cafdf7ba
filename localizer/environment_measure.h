// The environment measure of section III.B (eqs 7-9) and the decision of Algorithm 3 line 4:
// is the scene around the robot "long straight" (degenerate along the corridor) or feature-rich?
//
// Readings chosen where the paper is open (each told in full at its declaration below):
// - L1 and L2: consecutive segments in scan (beam) order, adjacent fitted lines as in fig 6, and
//   every adjacent pair is evaluated (LinePairing).
// - Eq 7 is computed from the unit directions, since slopes blow up (sin_angle_between).
// - Eq 8's s: P_i is the junction of L1 and L2, P_{i−1} and P_{i+1} their far ends, s the shorter
//   arm (evaluate_pair).
// - Line 4's "[ℑ, D] > [ς, d]": element-wise, both. The scene is feature-rich when some adjacent
//   pair has ℑ > ς AND D > d: the lines meet at a real angle and the angled structure is large
//   enough to pin the scan along the other line. ℑ alone would call the two half-faces of a fire
//   extinguisher or a 5 cm jamb feature-rich; D alone would call two long walls meeting at a
//   shallow angle feature-rich. Otherwise (including when fewer than two lines are found) the
//   scene is long straight.
// - Only the robot's surroundings are measured: endpoints within a horizon (EnvironmentConfig).
#pragma once

#include <random>
#include <vector>

#include "laser_scan.h"
#include "ransac_line_fit.h"
#include "scan_segmentation.h"
#include "weighted_line_fit.h"

namespace hallway::localizer {

// Which lines are L1 and L2 (the paper leaves it open). By default every adjacent pair is
// evaluated and the scan is summarised by its most salient pair, the one with the largest D among
// the pairs with ℑ > ς (or, when none has, the pair with the largest ℑ); ℑ and D are reported for
// that pair. Taking all pairs rather than only the longest line and its neighbour means a doorway
// or a corner anywhere in view counts, not only next to the dominant wall; the alternative is
// kept as kLongestAndNeighbours.
enum class LinePairing {
  kAllAdjacent,           // every pair of consecutive lines (default)
  kLongestAndNeighbours,  // the longest line as L1 and each of its two neighbours as L2
};

// Horizon. The measure describes the robot's surroundings: only endpoints within max_range_m of
// the laser are segmented and fitted (the paper's "long straight" lines in Tables 2-3 are 4-7 m
// long in corridors that are far longer, so its evaluation too sees only the neighbourhood). With
// the LMS111's full 20 m the end walls of a 70 m corridor are in view from 20 m away, and many
// scans well inside the corridor read feature-rich. evaluate_scene_weighted and
// evaluate_scene_ransac apply the horizon.
//
// Defaults, by reasoning: ς = 0.5 (sin 30 deg) separates "one direction" from "a corner"; in the
// rectilinear test worlds ℑ is near 0 or 1 and ς in [0.3, 0.9] changes nothing. d = 0.3 m lies
// above the depth of a closed door's recess (0.12-0.18 m in corridor70: the paper's long straight
// corridor "only contains doors, walls and some fire-fighting equipment") and the 0.2 m protrusion
// of a hose cabinet, and below a corridor's width (a corner or a crossing corridor, D of metres).
// An open doorway's own jambs (the wall thickness, 0.2 m) stay below d: a doorway is judged
// feature-rich through what its room shows (partitions, furniture).
struct EnvironmentConfig {
  double varsigma = 0.5;     // ς, threshold on ℑ = sin ψ; 0.5: lines more than 30 deg apart
  double d_m = 0.3;          // d, threshold on D = s ℑ, m
  double max_range_m = 6.0;  // horizon: endpoints farther from the laser are not fitted, m
  LinePairing pairing = LinePairing::kAllAdjacent;
};

// One (L1, L2) pair: indices into the line list, eqs 7-9.
struct LinePair {
  int first = -1;
  int second = -1;
  double sin_psi = 0.0;  // ℑ, eq 7
  double s_m = 0.0;      // eq 8, the shorter arm
  double d_m = 0.0;      // D, eq 9
};

struct EnvironmentMeasure {
  bool long_straight = true;
  double env_measure = 0.0;     // ℑ of the salient pair
  double env_distance_m = 0.0;  // D of the salient pair
  LinePair salient;             // first == -1 when there is no pair
  int lines = 0;
  int pairs = 0;          // pairs evaluated
  int feature_pairs = 0;  // pairs with ℑ > ς and D > d
  int longest = -1;       // index of the longest line (the corridor axis), -1 when none
};

// ℑ = |sin ψ| from the line directions (eq 7, robust form). Eq 7: for two fitted lines L1, L2 with
// slopes k1, k2, tan ψ = (k1 − k2)/(1 + k1 k2) and ℑ = |tan ψ|/√(1 + tan² ψ) = |sin ψ|. Slopes blow
// up for vertical lines (and 1 + k1 k2 = 0 for perpendicular ones), so the same quantity is
// computed from the unit directions: ℑ = |d1 × d2|.
double sin_angle_between(const LineSegment& a, const LineSegment& b);

// Eq 7 as printed, from slopes k1, k2 (undefined for vertical lines; the test oracle).
double eq7_from_slopes(double k1, double k2);

// Eqs 7-9 for lines i and j of the list. Eq 8: s is "the distance between a fixed point on the
// fitted lines (P_i) and either of the endpoints (P_{i−1} or P_{i+1})": P_i is read as the junction
// of L1 and L2 and P_{i−1}, P_{i+1} as their far ends, so s is the length of one of the two arms;
// the shorter arm is taken, since a corner constrains a scan only as far as its shorter arm
// reaches. Eq 9: D = s ℑ, the extent of the shorter arm across the other line, in metres.
LinePair evaluate_pair(const std::vector<LineSegment>& lines, int i, int j);

// Lines in scan order (as segment_scan and extract_lines_ransac return them).
EnvironmentMeasure measure_environment(const std::vector<LineSegment>& lines, const EnvironmentConfig& config);

// Algorithm 3 lines 2-3 for one scan: the endpoints within the horizon, segmented and fitted by
// the weighted fit (Algorithm 2), then eqs 7-9. lines, when given, receives the fitted lines
// (laser frame, scan order).
EnvironmentMeasure evaluate_scene_weighted(const LaserScan& scan, const SegmentationConfig& segmentation,
                                           const LineFitConfig& linefit, const EnvironmentConfig& config,
                                           std::vector<LineSegment>* lines = nullptr);

// The same with RANSAC line extraction (the ICP-based comparison).
EnvironmentMeasure evaluate_scene_ransac(const LaserScan& scan, const RansacLineConfig& ransac,
                                         const EnvironmentConfig& config, std::mt19937& rng,
                                         std::vector<LineSegment>* lines = nullptr);

}  // namespace hallway::localizer
