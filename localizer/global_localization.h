// Global localization: where in the whole map, at any heading, does a scan (or a short sequence of
// scans joined by their odometry) fit best, and is that answer unique? The paper's title promise,
// which Algorithm 1 alone cannot keep: it searches a window around a prediction.
//
// Search: the branch and bound of Hess et al. 2016 (the paper's ref [27]) over the whole map, on a
// coarser lattice (the map max-pooled to resolution_m) and a likelihood field smeared by sigma_m,
// over positions the map knows to be free (a robot stands in free space; poses outside the
// building would otherwise compete). It shares the bounds of the tracking matcher
// (branch_and_bound.h) and is exact for what it searches: every lattice pose scoring at least the
// final threshold is scored, as in locate_exhaustive, the test oracle.
//
// Verdict: the poses within candidate_margin of the best become hypotheses more than distinct_m or
// distinct_rad apart. With a scan, each is refined by the tracking matcher on the full-resolution
// field, with the scan alone (a history cloud is rigid only as far as its odometry is right) and
// no prior, and they are re-ranked there, where the map is sharpest. *found* when the best clearly
// beats every rival (found_margin, or found_misfit_ratio where the best fits almost perfectly) and
// the search agrees (no rival clearly above it there, and the scan confirms the cloud's score),
// *ambiguous* when one rival is close or the two readings conflict, *none* below min_score.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "correlative_scan_matcher.h"
#include "laser_scan.h"
#include "likelihood_field.h"
#include "occupancy_grid.h"
#include "pose2.h"

namespace hallway::localizer {

struct GlobalSearchConfig {
  double resolution_m = 0.15;                    // search lattice (the map is max-pooled to a multiple of its cell)
  double sigma_m = 0.15;                         // smear of the search's likelihood field
  double step_range_m = 8.0;                     // heading step = resolution / this, rounded to divide 2π
  double max_range_m = 30.0;                     // endpoints farther from the query's origin are left out
  double voxel_m = 0.20;                         // the query cloud keeps one point per voxel ...
  int max_points = 120;                          // ... and at most this many (evenly spaced)
  int rotation_group = 8;                        // headings sharing one top-level bound
  int top_level = 6;                             // top blocks of 2^top_level search cells
  double candidate_margin = 0.05;                // search-score margin within which places become hypotheses
  double found_margin = 0.015;                   // (refined) score margin of the best over every distinct rival
  double found_misfit_ratio = 3.0;               // ... or: the rival's misfit (1 − score) this many times the best's
  double found_misfit_beams = 3.0;               // ... and the gap worth this many endpoints
  double found_max_refined_drop = 0.10;          // ... and the scan refined scores at most this below the search
  double min_score = 0.35;                       // a best below this is no fix at all
  double distinct_m = 1.0;                       // hypotheses farther apart than this ...
  double distinct_rad = deg_to_rad(15.0);        // ... or than this are distinct
  int max_hypotheses = 5;                        // hypotheses returned at most (the best included)
  bool free_space_only = true;                   // positions on free cells of the map only
  double refine_window_m = 0.30;                 // refinement window around the lattice winner, ± in x and y
  double refine_window_rad = deg_to_rad(10.0);   // ±; 0: two heading steps of the search
  double refine_min_step_rad = deg_to_rad(0.2);  // the refinement's heading step is at least this
  // The work of one query, past the top level: bounds and lattice poses scored at most. A search
  // stopped there counts the best bound it left as a rival place (GlobalResult::search_complete),
  // so a query on a map that prunes badly ends ambiguous, not slow; the runs are deterministic.
  int max_search_nodes = 2000000;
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
  // false: max_search_nodes stopped the search; unlisted_bound then covers the places it left.
  bool search_complete = true;
};

// The query's points in the base frame of scans[query]: every scan's endpoints moved by the
// odometry between it and the query scan (odom[i] the odometry pose at scans[i]).
std::vector<Eigen::Vector2d> query_cloud(const std::vector<const LaserScan*>& scans, const std::vector<Pose2>& odom,
                                         std::size_t query);

// Const after construction, like the tracking matcher: one may serve several threads.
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
  // The refined hypotheses (best first) contradict the search: a rival found_margin above the best
  // there, or the best's refined score found_max_refined_drop below its search score.
  bool evidence_conflicts(const std::vector<Hypothesis>& hypotheses) const;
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
  double precompute_ms_ = 0.0;
};

}  // namespace hallway::localizer
