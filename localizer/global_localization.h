// Global localization: where in the whole map, at any heading, does a scan (or a short sequence of
// scans joined by their odometry) fit best, and is that answer unique? (Issue 10, item 1; the
// paper's title promise, which Algorithm 1 alone cannot keep: it searches a window around a
// prediction.)
//
// Search. The branch and bound of Hess et al. 2016 (the paper's ref [27]) over the whole map:
// - Lattice. Positions are the cell centres of a search grid of GlobalSearchConfig::resolution_m
//   (the map max-pooled to it: a search cell is occupied if any map cell in it is, free if any is
//   free and none occupied), headings the multiples of a step 2π / n_rotations with the step about
//   resolution / step_range_m (an endpoint at step_range_m moves one search cell per step).
// - Score. The mean, over the query cloud's points, of a likelihood field smeared by sigma_m on
//   the search grid, quantized to 16 bits as in the tracking matcher (integer sums: bounds exact).
// - Positions are restricted to cells the map knows to be free (free_space_only): a robot stands
//   in free space, and poses in unknown space outside the building would otherwise compete.
// - Bounds. tables_[l] is the max of the field over blocks of 2^l x 2^l cells, padded by the
//   points' reach, so a block of positions at level l reads one value per point: an upper bound of
//   every pose in the block. Rotation groups (rotation_group consecutive headings) share one bound
//   at the top level, read from a coarser table over a window that covers every cell a point
//   reaches within the group (as in the tracking matcher). Nodes are expanded best-first from one
//   priority queue over all headings.
// - Exact for what it searches: every lattice pose whose score is at least the final threshold
//   (below) is scored, so the best pose and the hypotheses equal those of locate_exhaustive (the
//   test oracle, which scores every free lattice pose).
//
// Verdict. Every lattice pose within candidate_margin of the best score (and at least min_score −
// candidate_margin) is collected; they are grouped greedily, best first, into hypotheses that lie
// more than distinct_m or distinct_rad apart (at most max_hypotheses). With a scan to refine, each
// hypothesis is refined (below) and they are re-ranked by the refined score, the full-resolution
// likelihood, and merged where two converged onto one place: the search lattice is coarse and its
// smeared field forgiving (in office_loop a noiseless scan scores 0.99 at its place and 0.97 in
// another corridor), so the decision is taken where the map is sharpest. The best is *found* when
// its search score is at least min_score and every other hypothesis is clearly worse: its
// (refined) score found_margin below, or, where the best fits almost perfectly (simulation: 0.998
// against 0.989 in office_loop), a misfit 1 − score at least found_misfit_ratio times the best's
// with the gap worth found_misfit_beams endpoints. A twin place (0.998 against 0.997) stays
// ambiguous; real scans (ACES: 0.90 against 0.87) are judged by the margin; *ambiguous* when one is (the hypotheses are
// returned, best first); *none* when nothing reaches min_score. Without a scan to refine the search scores decide.
// Every distinct place not listed scores below unlisted_bound on the search lattice.
//
// Refinement. The found (or best) lattice pose is refined as in tracking: the tracking matcher
// (CorrelativeScanMatcher on the full-resolution field, with its sub-cell refinement) searches a
// window around it (±refine_window_m, ±refine_window_rad) with the query scan alone and no prior.
// The window is wider than the lattice needs because a history cloud is rigid only as far as the
// odometry is right: on ACES a history of 10 scans that turns puts the lattice heading 5-10 deg
// off while the position is right. Refining on the cloud instead inherits that bend (measured on
// ACES, history 10: 61 % success against 90 % with the scan alone), and tracking through the
// history from the fix did not beat the scan alone (90 %), so the scan alone it is.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "localizer/correlative_scan_matcher.h"
#include "localizer/laser_scan.h"
#include "localizer/likelihood_field.h"
#include "localizer/occupancy_grid.h"
#include "localizer/pose2.h"

namespace hallway::localizer {

struct GlobalSearchConfig {
  // Angles in radians here are degrees rounded to a few digits (0.261799388 for 15 deg); every run so far has used
  // exactly these values (metrics.json records them), so they stay: deg_to_rad(15.0) would change
  // the outputs. New angles are written deg_to_rad(...).
  double resolution_m = 0.15;               // search lattice (the map is max-pooled to a multiple of its cell)
  double sigma_m = 0.15;                    // smear of the search's likelihood field
  double step_range_m = 8.0;                // heading step = resolution / this, rounded to divide 2π
  double max_range_m = 30.0;                // endpoints farther from the query's origin are left out
  double voxel_m = 0.20;                    // the query cloud keeps one point per voxel ...
  int max_points = 120;                     // ... and at most this many (evenly spaced)
  int rotation_group = 8;                   // headings sharing one top-level bound
  int top_level = 6;                        // top blocks of 2^top_level search cells
  double candidate_margin = 0.05;           // search-score margin within which places become hypotheses
  double found_margin = 0.015;              // (refined) score margin of the best over every distinct rival
  double found_misfit_ratio = 3.0;          // ... or: the rival's misfit (1 − score) this many times the best's
  double found_misfit_beams = 3.0;          // ... and the gap worth this many endpoints
  double min_score = 0.35;                  // a best below this is no fix at all
  double distinct_m = 1.0;                  // hypotheses farther apart than this ...
  double distinct_rad = 0.261799388;        // ... or than this (15 deg) are distinct
  int max_hypotheses = 5;                   // hypotheses returned at most (the best included)
  bool free_space_only = true;              // positions on free cells of the map only
  double refine_window_m = 0.30;            // refinement window around the lattice winner, ± in x and y
  double refine_window_rad = 0.174533;      // ± 10 deg; 0: two heading steps of the search
  double refine_min_step_rad = 0.00349066;  // the refinement's heading step is at least this (0.2 deg)
  std::int64_t max_table_bytes = std::int64_t(1) << 30;  // precomputed tables larger than this are refused
};

enum class GlobalVerdict { kFound, kAmbiguous, kNone };
const char* global_verdict_name(GlobalVerdict verdict);  // "found", "ambiguous", "none"

struct Hypothesis {
  Pose2 pose;                  // lattice pose, T_map_base
  double score = 0.0;          // search score, mean likelihood in [0, 1]
  Pose2 refined_pose;          // refined with the query scan (= pose without one)
  double refined_score = 0.0;  // the tracking matcher's score there (= score without a scan)
};

struct GlobalResult {
  GlobalVerdict verdict = GlobalVerdict::kNone;
  Pose2 pose;                          // the best pose, refined (lattice_pose if not refined)
  Pose2 lattice_pose;                  // the search's best
  double score = 0.0;                  // search score of lattice_pose (0 with verdict none)
  double refined_score = 0.0;          // the decision score of the best (refined, or the search's)
  double runner_up_score = 0.0;        // ... of the best distinct rival listed (0: none)
  std::vector<Hypothesis> hypotheses;  // distinct places, best first
  double unlisted_bound = 0.0;         // every distinct place not listed scores below this (search)
  int points = 0;                      // query points searched
  int decision_points = 0;             // endpoints behind the decision scores (the refined scan's)
  int rotations = 0;                   // headings of the lattice
  std::int64_t nodes = 0;              // bounds computed
  std::int64_t leaves = 0;             // lattice poses scored
};

// The query's points in the base frame of scans[query]: every scan's endpoints moved by the
// odometry between it and the query scan (odom[i] the odometry pose at scans[i]).
std::vector<Eigen::Vector2d> query_cloud(const std::vector<const LaserScan*>& scans, const std::vector<Pose2>& odom,
                                         std::size_t query);

// Not thread-safe (scratch buffers), like the tracking matcher: one per thread.
class GlobalLocalizer {
 public:
  // Precomputes the search grid, its tables and the refinement's matcher; throws
  // std::invalid_argument when they would exceed config.max_table_bytes (naming the sizes).
  GlobalLocalizer(const OccupancyGrid& map, const LikelihoodFieldConfig& fine_field, const CsmConfig& fine_csm,
                  const GlobalSearchConfig& config = {});
  ~GlobalLocalizer();
  GlobalLocalizer(const GlobalLocalizer&) = delete;
  GlobalLocalizer& operator=(const GlobalLocalizer&) = delete;

  // cloud: the query points in the base frame (query_cloud); refine_scan: the scan whose pose is
  // refined (null: no refinement).
  GlobalResult locate(const std::vector<Eigen::Vector2d>& cloud, const LaserScan* refine_scan) const;
  // The oracle: every free lattice pose scored (small maps only). No refinement.
  GlobalResult locate_exhaustive(const std::vector<Eigen::Vector2d>& cloud) const;

  const GlobalSearchConfig& config() const { return config_; }
  double precompute_ms() const { return precompute_ms_; }
  // The verdict's rule: a score of best is clearly better than one of rival for a scan of points
  // endpoints (the found margin, or the misfit ratio with enough endpoints).
  bool clearly_better(double best, double rival, double points) const;
  // The refinement's score of scan near pose (the tracking matcher in the refinement window).
  double refined_score_at(const LaserScan& scan, const Pose2& pose) const;
  // The cloud actually searched: voxel filter, range limit and max_points applied.
  std::vector<Eigen::Vector2d> search_points(const std::vector<Eigen::Vector2d>& cloud) const;

  struct Tables;  // the search grid and its pyramids (defined in the .cpp)

 private:
  GlobalResult run(const std::vector<Eigen::Vector2d>& cloud, const LaserScan* refine_scan, bool exhaustive) const;
  MatchOptions refine_options() const;  // the refinement's window, no prior
  // The decision at the finest resolution: each hypothesis refined with the scan and re-ranked.
  void refine_hypotheses(const LaserScan& refine_scan, std::vector<Hypothesis>& hypotheses, GlobalResult& result) const;

  GlobalSearchConfig config_;
  std::unique_ptr<Tables> tables_;
  LikelihoodField fine_field_;
  std::unique_ptr<CorrelativeScanMatcher> fine_;
  // fine_ keeps scratch buffers (not thread-safe), and one GlobalLocalizer serves every variant of
  // a run, which may run on several threads (harness --jobs): its uses take turns. The searches'
  // results do not depend on the buffers' history, so the order of turns changes nothing.
  mutable std::mutex fine_mutex_;
  double precompute_ms_ = 0.0;
};

}  // namespace hallway::localizer
