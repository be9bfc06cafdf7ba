// Correlative scan matching against a known map (the paper's Algorithm 1; Olson, "Real-time
// correlative scan matching", ICRA 2009). Every pose of a window around the prediction (whole
// cells of the map, headings in steps that move the farthest endpoint about one cell) is scored by
// the mean likelihood of the scan's endpoints on the smeared field (line 3, eq 4).
//
// Readings of the paper:
// - Algorithm 1's low- and high-resolution passes are Olson's exact multi-resolution search, with
//   the intermediate levels of Hess et al. 2016 (ref [27]) between them (branch_and_bound.h): the
//   result equals the exhaustive search (match_exhaustive, the test oracle), ties included, which
//   prefer the pose nearest the prediction.
// - Eq 2, not only eq 4: with a motion prior the search maximises the log-posterior, score minus
//   prior_weight / (2β) · ‖x − x_pred‖²_Σ⁻¹ (Olson 2009 sec. III), so that a bare corridor's
//   near-equal peaks along its axis resolve to the one odometry predicts. The prior is capped
//   (prior_cap_sigma) so that a peak the scan clearly prefers still wins when odometry lies.
// - The covariance is Olson's (sec. IV-C): the window's scores read as a likelihood.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "branch_and_bound.h"
#include "laser_scan.h"
#include "likelihood_field.h"
#include "pose2.h"

namespace hallway::localizer {

struct CsmConfig {
  double linear_window_m = 0.30;                // ± in x and in y around the prediction
  double angular_window_rad = deg_to_rad(6.0);  // ± around the predicted heading
  // The heading lattice. Automatic: one cell at the farthest endpoint, but no finer than
  // min_angular_step_rad: the headings between lattice steps are the continuous refinement's
  // (pose_refinement.h, within ± refinement_reach_steps), so the discrete search does not grow with the
  // longest reading (docs/measured-notes.md has the figures behind 0.15 deg).
  double angular_step_rad = 0.0;                   // 0: resolution / farthest endpoint range, clamped
  double min_angular_step_rad = deg_to_rad(0.15);  // clamp of the automatic step
  double max_angular_step_rad = deg_to_rad(1.0);
  int coarse_cells = 8;  // block edge of the lowest-resolution table, in cells (rounded up to 2^n)
  // Rotations sharing one lowest-resolution bound (1: none). Exactness does not depend on it, only
  // speed (docs/measured-notes.md).
  int rotation_group = 16;
  double score_to_log_likelihood = 50.0;  // covariance: log p = this · (mean score − best)
  int covariance_points = 96;             // endpoints (evenly spaced) scored for the covariance
  // The search scores one endpoint per square voxel of this edge (in cells of the field, in the
  // base frame; the first in scan order); 0: every endpoint. The heading step, the refinement and
  // the reported score keep every endpoint. Near walls a scan holds many endpoints per cell that
  // move together, so the filter cuts the search's work; it is off by default because it moves
  // tracking results past CI bounds (docs/algorithm.md, "Measurements behind the defaults").
  double search_voxel_cells = 0.0;
  // Eq 2: weight of the motion prior's log-density against β · score; 0 gives eq 4 (likelihood only).
  // β = score_to_log_likelihood reads a score difference as a log-likelihood, so the two terms are
  // in one currency. The prior is block-diagonal (translation 2x2, rotation 1x1): the cross terms
  // of one scan's propagated odometry are small, and the split keeps a block's bound simple.
  double prior_weight = 1.0;
  // The robust prior: the penalty is capped at that of a pose this many σ from the prediction
  // (Mahalanobis over x, y, θ), the max-mixture of the Gaussian and a uniform over the window;
  // 0: the Gaussian, uncapped. Among peaks of equal score the nearest still wins; the cap enters
  // both the exact penalty and the block bound, so the search stays exact.
  double prior_cap_sigma = 4.0;
  bool refine = true;  // sub-cell refinement of the lattice winner (pose_refinement.h)
  // How far the refinement may move from the lattice winner, in cells per axis and heading steps
  // (pose_refinement.h: the refinement's sharper field may peak in the neighbouring cell or step).
  double refinement_reach_cells = 1.0;
  double refinement_reach_steps = 1.5;
};

// The poses of a window's finest level (what the exhaustive oracle scores), with the smallest
// heading step the matcher may take (angular_step_rad when set, else min_angular_step_rad): the
// work of one search when the field is too flat for the bounds to prune anything.
double csm_window_poses(const CsmConfig& config, double linear_window_m, double angular_window_rad,
                        double resolution_m);
// The most a configured window may hold: a 5 m window on a 5 mm map would be
// 10^10 poses per scan, hours for a few seconds of driving. The defaults are far below (tracking
// ±0.3 m, ±6 deg at 0.05 m and the 0.15 deg step: 1.4·10^4; lost ±2 m, ±45 deg: 3.9·10^6).
inline constexpr double kMaxCsmWindowPoses = 2e7;

// Per call: the motion prior and an optional wider window (a lost tracker's search).
struct MatchOptions {
  const Eigen::Matrix3d* prior_covariance = nullptr;  // (x, y, θ) around the prediction; null: no prior (eq 4)
  double linear_window_m = 0.0;                       // > 0 replaces CsmConfig::linear_window_m
  double angular_window_rad = 0.0;                    // > 0 replaces CsmConfig::angular_window_rad
  // false: the refinement maximises the likelihood alone within its reach, so the result can
  // be fused with the prior by a filter without counting the prior twice (csm_info).
  bool prior_in_refinement = true;
  // Fill CsmResult::timings (benches): a few clock reads per call, and two per rotation computed.
  bool profile = false;
};

// Where a match's time went (MatchOptions::profile, for `hallway bench`), in ms: the scan's
// endpoints and the search's set-up, rotating the scan to the headings searched, the branch and
// bound's bounds and scores (the rotations excluded), the sub-cell refinement, the covariance.
struct CsmTimings {
  double setup_ms = 0.0;
  double rotation_ms = 0.0;
  double search_ms = 0.0;
  double refinement_ms = 0.0;
  double covariance_ms = 0.0;
};

// What a match found. Nothing here is measured for the harness: the time per pose and the matching
// rate (design's Table 5 figures) are measured by the run loop around and after every variant's
// update, the same way for CSM, ICP and external localizers (harness/run/run_loop.cpp).

struct CsmResult {
  bool ok = false;     // false when the scan has no valid endpoint
  Pose2 pose;          // best pose, T_map_base (refined when config.refine)
  Pose2 lattice_pose;  // the discrete search's winner (cell lattice, rotation step)
  double score = 0.0;  // mean likelihood of every endpoint at lattice_pose, in [0, 1]
  // What the search maximised at lattice_pose (eq 2): the searched endpoints' mean likelihood less
  // the prior penalty; = score when no endpoint is filtered (search_voxel_cells) and no prior.
  double objective = 0.0;
  double prior_penalty = 0.0;                            // the prior's part of objective, in score units
  bool refined = false;                                  // pose moved off the lattice by the refinement
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // (x, y, θ), m² and rad²
  std::int64_t candidates = 0;                           // poses scored at the finest resolution
  std::int64_t bounds = 0;                               // low-resolution blocks scored
  int points = 0;                                        // endpoints used
  int searched_points = 0;                               // ... of which the search scored (search_voxel_cells)
  double angular_step_rad = 0.0;
  CsmTimings timings;  // zero unless MatchOptions::profile
};

// Const after construction: one matcher may serve several threads.
class CorrelativeScanMatcher {
 public:
  // Keeps a reference to field: it must outlive the matcher.
  CorrelativeScanMatcher(const LikelihoodField& field, const CsmConfig& config);

  CsmResult match(const LaserScan& scan, const Pose2& T_map_base_predicted, const MatchOptions& options = {}) const;
  // The same for endpoints in the base frame (a cloud of several scans, global_localization.h).
  CsmResult match_points(const std::vector<Eigen::Vector2d>& points_base, const Pose2& T_map_base_predicted,
                         const MatchOptions& options = {}) const;
  // The test oracle: every pose of the window scored on the same objective (refined the same way).
  CsmResult match_exhaustive(const LaserScan& scan, const Pose2& T_map_base_predicted,
                             const MatchOptions& options = {}) const;

  const CsmConfig& config() const { return config_; }
  const LikelihoodField& field() const { return field_; }

  struct Search;     // the rotated scan of one match call (defined in the .cpp)
  struct Candidate;  // a pose or a block of poses of the window (defined in the .cpp)

 private:
  CsmResult run(const std::vector<Eigen::Vector2d>& points, const Pose2& predicted, const MatchOptions& options,
                bool exhaustive) const;
  // The best candidate of the window: every pose (exhaustive) or branch and bound (Algorithm 1).
  Candidate search(Search& s, bool exhaustive, CsmResult& result) const;
  template <typename Consider>
  void branch_and_bound(Search& s, Consider& consider, const Candidate& best, CsmResult& result) const;
  template <typename Consider>
  void refine(const Search& s, const Candidate& block, int level, Consider& consider, const Candidate& best,
              CsmResult& result) const;
  Eigen::Matrix3d covariance(const Search& s, const Candidate& best) const;

  const LikelihoodField& field_;
  CsmConfig config_;
  int top_level_ = 0;  // the lowest resolution: blocks of 2^top_level_ cells, at least coarse_cells
  // Level l bounds blocks of 2^l x 2^l offsets; the levels above top_level_ serve the
  // rotation-group bounds.
  ScorePyramid pyramid_;
};

}  // namespace hallway::localizer
