// Correlative scan matching against a known map (the paper's Algorithm 1; Olson, "Real-time
// correlative scan matching", ICRA 2009).
//
// The scan's endpoints are scored on the likelihood field (Algorithm 1 line 3) for every pose of a
// window around the prediction: translations on the map's cell lattice (offsets of whole cells
// from the predicted pose) and rotations in steps small enough that the farthest endpoint moves
// about one cell. The score of a pose is the mean likelihood of its endpoints (eq 4 with the
// smeared field as p(z_i | x, m)).
//
// Algorithm 1 draws a low- and a high-resolution pass. We read it as Olson's exact multi-resolution
// search: the low-resolution table is the max-pool of the high-resolution one over blocks of
// coarse_cells x coarse_cells offsets, so a low-resolution score is an upper bound of every
// high-resolution score in its block; blocks are refined best-first until no remaining bound can
// reach the best high-resolution score. Between the two, intermediate tables (blocks of 2^l cells,
// as in the branch and bound of Hess et al. 2016, the paper's ref [27]) split each block into four,
// which prunes far more than refining a coarse block cell by cell. The result therefore equals the exhaustive search at
// the finest resolution (match_exhaustive, kept as the test oracle), ties included: among equal scores both prefer the
// candidate closest to the prediction (then the smaller indices). The tables hold the likelihood quantized to 16 bits
// and scores are integer sums, so every bound is exact (no rounding) and the tables stay small enough for the cache.
//
// Eq 2, not only eq 4. The paper writes the posterior p(x|z,m,u) ∝ p(z|x,m)·p(x|x_{t-1},u) (eq 2)
// and then maximises the likelihood alone (eq 4); in a bare corridor that likelihood has several
// near-equal peaks along the axis and the matcher takes whichever is marginally higher. With a
// motion prior (MatchOptions::prior_covariance, a Gaussian around the prediction) the search
// maximises the log-posterior instead (Olson 2009 sec. III):
//   J(x) = score(x) − prior_weight / (2 β) · ‖x − x_pred‖²_Σ⁻¹,
// in the score's units (β = score_to_log_likelihood reads a score difference as log-likelihood, as
// for the covariance below, so the two terms are in one currency). The prior is taken
// block-diagonal (translation 2x2, rotation 1x1): the x-y/θ cross terms of a propagated odometry
// covariance are small at one scan's motion, and the split keeps the bound of a block simple.
// Exactness: the bound of a block subtracts the smallest prior penalty over the block, λ_min(Σ_xy⁻¹)
// times the squared distance from the prediction to the block's nearest point (plus the same for
// the rotations), floored; a pose's exact penalty is rounded. Bound ≤ exact, so pruning stays exact
// and the exhaustive oracle, which scores the same objective, gives the same answer. prior_weight
// 0, or no prior covariance, gives eq 4.
// A prior that yields (prior_cap_sigma > 0): the Gaussian's penalty is capped at the penalty of a
// pose prior_cap_sigma σ (Mahalanobis) from the prediction, the max-mixture of the Gaussian and a
// uniform over the window. Within the cap it is eq 2's Gaussian; beyond it every pose costs the
// same, so a peak the scan prefers by more than the cap wins wherever the odometry put the
// prediction (odometry that lies), while among peaks of equal score (a bare corridor) the nearest
// to the prediction still wins. The cap is applied to both the exact penalty and the block bound,
// so the bound stays an upper bound of the new objective and the search stays exact.
//
// Sub-cell poses (pose_refinement.h): the lattice winner is refined continuously on the
// interpolated field within its cell and rotation step; the result carries both poses.
//
// Covariance (Olson 2009, sec. IV-C): the score distribution over the window is read as a
// likelihood, p ∝ exp(score_to_log_likelihood · (score − best)); its second moments over the x-y
// lattice at the best rotation give the translation block, over the rotations at the best
// translation the rotation variance. Each is floored by the lattice's quantization variance.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "localizer/laser_scan.h"
#include "localizer/likelihood_field.h"
#include "localizer/pose2.h"

namespace hallway::localizer {

struct CsmConfig {
  // Angles in radians here are degrees rounded to a few digits (0.10472 for 6 deg); every run so far has used
  // exactly these values (metrics.json records them), so they stay: deg_to_rad(6.0) would change
  // the outputs. New angles are written deg_to_rad(...).
  double linear_window_m = 0.30;        // ± in x and in y around the prediction
  double angular_window_rad = 0.10472;  // ± around the predicted heading (6 deg)
  // The heading lattice (issue 11, item 1). Automatic: one cell at the farthest endpoint, but no
  // finer than min_angular_step_rad: the headings between lattice steps are the continuous
  // refinement's (pose_refinement.h, within ± half a step), so the discrete search no longer grows
  // with the longest reading (a 50 m reading asked for 0.057 deg). Measured, seeds 1-5 of
  // corridor70_faults: 0.15 deg gives the RMSE of 0.05 deg (csm 0.0101 vs 0.0100 m, 0.030 deg
  // both), 0.25 deg lets rotation grow to 0.040 deg; on ACES's keyframe protocol 0.15 deg takes
  // 0.43 instead of 0.86 ms per match at the same 95.5 % success.
  double angular_step_rad = 0.0;                // 0: resolution / farthest endpoint range, clamped
  double min_angular_step_rad = 0.00261799388;  // clamp of the automatic step (0.15 deg)
  double max_angular_step_rad = 0.01745;        // (1 deg)
  int coarse_cells = 8;  // block edge of the lowest-resolution table, in cells (rounded up to 2^n)
  // Rotations sharing one lowest-resolution bound (1: none). Exactness does not depend on it, only
  // speed: 16 measured 0.43 ms per match on ACES's keyframe protocol where 8 took 0.62 and 4 0.62.
  int rotation_group = 16;
  double score_to_log_likelihood = 50.0;  // covariance: log p = this · (mean score − best)
  int covariance_points = 96;             // endpoints (evenly spaced) scored for the covariance
  // Eq 2: weight of the motion prior's log-density against β · score; 0 gives eq 4 (likelihood only).
  double prior_weight = 1.0;
  // The robust prior: the penalty is capped at that of a pose this many σ from the prediction
  // (Mahalanobis over x, y, θ); 0: the Gaussian, uncapped.
  double prior_cap_sigma = 4.0;
  bool refine = true;  // sub-cell refinement of the lattice winner (pose_refinement.h)
};

// The poses of a window's finest level (what the exhaustive oracle scores), with the smallest
// heading step the matcher may take (angular_step_rad when set, else min_angular_step_rad): the
// work of one search when the field is too flat for the bounds to prune anything.
double csm_window_poses(const CsmConfig& config, double linear_window_m, double angular_window_rad,
                        double resolution_m);
// The most a configured window may hold (issue 12, item 9): a 5 m window on a 5 mm map would be
// 10^10 poses per scan, hours for a few seconds of driving. The defaults are far below (tracking
// ±0.3 m, ±6 deg at 0.05 m and the 0.15 deg step: 1.4·10^4; lost ±2 m, ±45 deg: 3.9·10^6).
inline constexpr double kMaxCsmWindowPoses = 2e7;

// Per call: the motion prior and an optional wider window (a lost tracker's search).
struct MatchOptions {
  const Eigen::Matrix3d* prior_covariance = nullptr;  // (x, y, θ) around the prediction; null: no prior (eq 4)
  double linear_window_m = 0.0;                       // > 0 replaces CsmConfig::linear_window_m
  double angular_window_rad = 0.0;                    // > 0 replaces CsmConfig::angular_window_rad
  // false: the refinement maximises the likelihood alone inside the winning cell, so the result can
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
  bool ok = false;             // false when the scan has no valid endpoint
  Pose2 pose;                  // best pose, T_map_base (refined when config.refine)
  Pose2 lattice_pose;          // the discrete search's winner (cell lattice, rotation step)
  double score = 0.0;          // mean likelihood of the endpoints at lattice_pose, in [0, 1]
  double objective = 0.0;      // score − prior penalty at lattice_pose (eq 2); = score without prior
  double prior_penalty = 0.0;  // the prior's part of objective, in score units
  bool refined = false;        // pose moved off the lattice by the refinement
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // (x, y, θ), m² and rad²
  std::int64_t candidates = 0;                           // poses scored at the finest resolution
  std::int64_t bounds = 0;                               // low-resolution blocks scored
  int points = 0;                                        // endpoints used
  double angular_step_rad = 0.0;
  CsmTimings timings;  // zero unless MatchOptions::profile
};

// Not thread-safe: one matcher per thread (it keeps scratch buffers between calls).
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
  void prepare_groups(Search& s) const;
  const std::vector<std::uint16_t>& level_table(int level) const;  // builds levels up to it once
  template <typename Consider>
  void refine(const Search& s, const Candidate& block, int level, Consider& consider, const Candidate& best,
              CsmResult& result) const;
  Eigen::Matrix3d covariance(const std::vector<Eigen::Vector2d>& points, const Pose2& predicted, const Search& full,
                             const Candidate& best) const;

  const LikelihoodField& field_;
  CsmConfig config_;
  // tables_[0] is the quantized likelihood; tables_[l] its max over [x, x+2^l) x [y, y+2^l).
  // Levels above top_level_ serve the rotation-group bounds and are built when first needed.
  mutable std::vector<std::vector<std::uint16_t>> tables_;
  int top_level_ = 0;
  // Scratch of the rotated scans, reused between calls: a matcher is not thread-safe.
  mutable std::vector<int> buffer_;
  mutable std::vector<int> covariance_buffer_;
};

using ScoreTable = std::vector<std::uint16_t>;
constexpr double kScoreScale = 65535.0;  // likelihood 1 is stored as 65535

// The likelihood field quantized to 16 bits (rounded to nearest).
ScoreTable quantize(const std::vector<float>& likelihood);
// The low-resolution table: coarse(x, y) = max of fine over the k x k cells from (x, y) upward;
// cells beyond the grid count as 0. (Reference definition, used by the tests.)
ScoreTable max_pool_forward(const ScoreTable& fine, int width, int height, int k);
// One level up: max of table over {x, x+half} x {y, y+half}; applied to the 2^l table with half =
// 2^l it gives the 2^(l+1) table.
ScoreTable max_pool_step(const ScoreTable& table, int width, int height, int half);

}  // namespace hallway::localizer
