#include "localizer/correlative_scan_matcher.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <tuple>

#include "localizer/csm_search.h"
#include "localizer/pose_refinement.h"

namespace hallway::localizer {

double csm_window_poses(const CsmConfig& config, double linear_window_m, double angular_window_rad,
                        double resolution_m) {
  const double step = config.angular_step_rad > 0.0 ? config.angular_step_rad : config.min_angular_step_rad;
  const double cells = 2.0 * std::floor(linear_window_m / resolution_m) + 1.0;
  const double headings = 2.0 * std::floor(angular_window_rad / step) + 1.0;
  return cells * cells * headings;
}

// One pose of the window, or a block of poses: rotation index k (0 is the predicted heading) and
// cell offsets (i, j) of the block's lower corner. sum is an integer sum of table values.
struct CorrelativeScanMatcher::Candidate {
  std::int64_t sum = std::numeric_limits<std::int64_t>::min();  // table sum − prior penalty (eq 2)
  int k = 0, i = 0, j = 0;
};

namespace {

using Candidate = CorrelativeScanMatcher::Candidate;

// Among equal scores: closest to the prediction, then the smaller indices. A total order, so the
// exhaustive and the multi-resolution search agree even on the flat scores of a bare corridor.
bool better(const Candidate& a, const Candidate& b) {
  if (a.sum != b.sum) return a.sum > b.sum;
  return std::make_tuple(a.i * a.i + a.j * a.j, std::abs(a.k), a.k, a.i, a.j) <
         std::make_tuple(b.i * b.i + b.j * b.j, std::abs(b.k), b.k, b.i, b.j);
}

bool by_sum(const Candidate& a, const Candidate& b) { return a.sum > b.sum; }

}  // namespace

namespace {

// How many cells a point within the field moves per heading step, at most: with the automatic
// step (one cell at the farthest endpoint) one cell, unless the step is clamped at its minimum.
double cells_per_step(const LikelihoodField& field, const CsmConfig& config) {
  const double diagonal_cells = std::hypot(double(field.width), double(field.height));
  if (config.angular_step_rad > 0.0) return diagonal_cells * config.angular_step_rad;
  return std::max(1.0, diagonal_cells * config.min_angular_step_rad);
}

}  // namespace

CorrelativeScanMatcher::CorrelativeScanMatcher(const LikelihoodField& field, const CsmConfig& config)
    : field_(field), config_(config) {
  while ((1 << top_level_) < config_.coarse_cells) ++top_level_;
  // Every level a rotation-group read of an endpoint inside the field can ask for (farther ones
  // read the pyramid's saturated level).
  const int deepest = RotationGroupBound::deepest_level(cells_per_step(field_, config_), 1 << top_level_,
                                                        std::max(1, config_.rotation_group));
  pyramid_ = ScorePyramid(quantize(field_.likelihood), field_.width, field_.height, std::max(top_level_, deepest));
}

CsmResult CorrelativeScanMatcher::match(const LaserScan& scan, const Pose2& T_map_base_predicted,
                                        const MatchOptions& options) const {
  return run(scan_points_in_base(scan), T_map_base_predicted, options, false);
}

CsmResult CorrelativeScanMatcher::match_points(const std::vector<Eigen::Vector2d>& points_base,
                                               const Pose2& T_map_base_predicted, const MatchOptions& options) const {
  return run(points_base, T_map_base_predicted, options, false);
}

CsmResult CorrelativeScanMatcher::match_exhaustive(const LaserScan& scan, const Pose2& T_map_base_predicted,
                                                   const MatchOptions& options) const {
  return run(scan_points_in_base(scan), T_map_base_predicted, options, true);
}

namespace {

// Eq 2's prior, block-diagonal, as information (Σ⁻¹) of the translation and the rotation.
struct PriorInformation {
  Eigen::Matrix2d xy = Eigen::Matrix2d::Zero();
  double theta = 0.0;
};

// A prediction the search can use: finite, and with every cell index it can form (prediction ±
// window ± 100 m of reading, in cells) far inside the ±2^24 of the index arithmetic in
// Search::ensure. A log line with odometry of 1e15 or nan gives "no match", not overflow.
bool prediction_usable(const Pose2& predicted, const MatchOptions& options) {
  if (!std::isfinite(predicted.x) || !std::isfinite(predicted.y) || !std::isfinite(predicted.theta)) return false;
  const double reach_m = std::abs(predicted.x) + std::abs(predicted.y) + std::abs(options.linear_window_m) + 1e3;
  return reach_m < 1e5;
}

PriorInformation prior_information(const Eigen::Matrix3d& covariance) {
  PriorInformation info;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(covariance.topLeftCorner<2, 2>());
  const Eigen::Vector2d var = eig.eigenvalues().cwiseMax(1e-12);
  info.xy = eig.eigenvectors() * var.cwiseInverse().asDiagonal() * eig.eigenvectors().transpose();
  info.theta = 1.0 / std::max(covariance(2, 2), 1e-12);
  return info;
}

// The window of Algorithm 1 in cells and rotation steps, and the angular step: the
// farthest endpoint moves about one cell per step unless the configuration fixes the step.
void set_window(CorrelativeScanMatcher::Search& s, const std::vector<Eigen::Vector2d>& points, const CsmConfig& config,
                const MatchOptions& options, double res) {
  const double linear_window_m = options.linear_window_m > 0.0 ? options.linear_window_m : config.linear_window_m;
  const double angular_window_rad =
      options.angular_window_rad > 0.0 ? options.angular_window_rad : config.angular_window_rad;
  s.half_window_cells = std::max(0, int(std::ceil(linear_window_m / res - 1e-9)));
  double r_max = 0.0;
  for (const auto& p : points) r_max = std::max(r_max, p.norm());
  s.step_rad = config.angular_step_rad > 0.0
                   ? config.angular_step_rad
                   : std::clamp(res / std::max(r_max, 1e-6), config.min_angular_step_rad, config.max_angular_step_rad);
  s.half_window_steps = std::max(0, int(std::ceil(angular_window_rad / s.step_rad - 1e-9)));
}

// Eq 2's prior as the search's penalty coefficients, in table-sum units:
// kScoreScale · n · w / (2β) · ‖Δ‖²_Σ⁻¹, Δ = (i·res, j·res, k·step). None without a usable prior.
std::optional<PriorInformation> set_prior(CorrelativeScanMatcher::Search& s, const CsmConfig& config,
                                          const MatchOptions& options, double res) {
  if (options.prior_covariance == nullptr || !(config.prior_weight > 0.0) || !options.prior_covariance->allFinite())
    return std::nullopt;
  const PriorInformation info = prior_information(*options.prior_covariance);
  const double c = kScoreScale * s.endpoints * config.prior_weight / (2.0 * config.score_to_log_likelihood);
  PriorPenalty& q = s.prior;
  q.active = true;
  q.xx = c * res * res * info.xy(0, 0);
  q.xy = c * res * res * info.xy(0, 1);
  q.yy = c * res * res * info.xy(1, 1);
  q.min_xy = c * res * res * std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(info.xy).eigenvalues()(0));
  q.heading = c * s.step_rad * s.step_rad * info.theta;
  if (config.prior_cap_sigma > 0.0) q.cap = c * config.prior_cap_sigma * config.prior_cap_sigma;
  return info;
}

// The continuous refinement of the best lattice pose (pose_refinement.h), with eq 2's prior when given.
void refine_lattice_pose(const LikelihoodField& field, const CsmConfig& config,
                         const std::vector<Eigen::Vector2d>& points, const Pose2& predicted,
                         const std::optional<PriorInformation>& prior, double step_rad, CsmResult& result) {
  RefinementProblem problem;
  problem.lattice_pose = result.lattice_pose;
  problem.predicted = predicted;
  if (prior) {
    const double w = config.prior_weight / config.score_to_log_likelihood;
    problem.prior_information.topLeftCorner<2, 2>() = w * prior->xy;
    problem.prior_information(2, 2) = w * prior->theta;
    if (config.prior_cap_sigma > 0.0) problem.prior_cap = w * config.prior_cap_sigma * config.prior_cap_sigma;
  }
  problem.reach_m = config.refinement_reach_cells * field.resolution_m;
  problem.reach_rad = config.refinement_reach_steps * step_rad;
  const RefinementResult refined = refine_pose(field, points, problem);
  result.pose = refined.pose;
  result.refined = refined.improved;
}

// The mean likelihood of every endpoint at the search's winner, when the search scored a voxel
// filter's subset: the rotation and the cells by the search's own arithmetic (Search::strided_sum).
double score_every_endpoint(const std::vector<Eigen::Vector2d>& points, const Pose2& predicted,
                            const CorrelativeScanMatcher::Search& searched, const LikelihoodField& field,
                            const ScoreTable& table, int k, int i, int j) {
  CorrelativeScanMatcher::Search all(points, predicted, field);
  all.half_window_steps = searched.half_window_steps;
  all.step_rad = searched.step_rad;
  return double(all.strided_sum(table, k, i, j, 1)) / (kScoreScale * all.endpoints);
}

// Step 1 of a match: the window, eq 2's prior, the rotation-group bounds (or, for the oracle,
// every rotation of the window).
std::optional<PriorInformation> prepare(CorrelativeScanMatcher::Search& s, const std::vector<Eigen::Vector2d>& points,
                                        const CsmConfig& config, const MatchOptions& options, double res,
                                        const ScorePyramid& pyramid, int top_level, bool exhaustive) {
  set_window(s, points, config, options, res);
  std::optional<PriorInformation> prior = set_prior(s, config, options, res);
  s.margin_cells = s.half_window_cells + (1 << top_level);
  if (!exhaustive) {
    s.groups.emplace(pyramid, s.ranges_cells(), 1 << top_level, std::max(1, config.rotation_group), s.step_rad);
    s.group_margin_cells = s.half_window_cells + (1 << top_level) + s.groups->reach_cells();
  }
  s.allocate();
  if (exhaustive)
    for (int k = -s.half_window_steps; k <= s.half_window_steps; ++k) s.ensure(k);
  return prior;
}

}  // namespace

CsmResult CorrelativeScanMatcher::run(const std::vector<Eigen::Vector2d>& points, const Pose2& predicted,
                                      const MatchOptions& options, bool exhaustive) const {
  CsmResult result;
  result.pose = predicted;
  if (points.empty() || field_.width == 0 || points.size() > 65536 || !prediction_usable(predicted, options))
    return result;
  const double res = field_.resolution_m;
  CsmTimings& timings = result.timings;
  auto profiled = [&](double& into) { return options.profile ? &into : nullptr; };

  // 1. The endpoints searched (CsmConfig::search_voxel_cells), the window (its heading step from
  // every endpoint), eq 2's prior, and the rotation-group bounds.
  const bool filtered = config_.search_voxel_cells > 0.0;
  std::vector<Eigen::Vector2d> voxels;
  if (filtered) {
    const ScopedTimer timer(profiled(timings.setup_ms));
    voxels = voxel_filter(points, config_.search_voxel_cells * res);
  }
  Search s(filtered ? voxels : points, predicted, field_);
  std::optional<PriorInformation> prior;
  {
    const ScopedTimer timer(profiled(timings.setup_ms), &timings.rotation_ms);
    s.rotation_ms = profiled(timings.rotation_ms);
    prior = prepare(s, points, config_, options, res, pyramid_, top_level_, exhaustive);
  }
  // 2. The best lattice pose (Algorithm 1).
  Candidate best;
  {
    const ScopedTimer timer(profiled(timings.search_ms), &timings.rotation_ms);
    best = search(s, exhaustive, result);
  }
  s.rotation_ms = nullptr;
  const double to_score = 1.0 / (kScoreScale * s.endpoints);
  result.ok = true;
  result.points = int(points.size());
  result.searched_points = s.endpoints;
  result.angular_step_rad = s.step_rad;
  result.score = filtered
                     ? score_every_endpoint(points, predicted, s, field_, pyramid_.level(0), best.k, best.i, best.j)
                     : double(s.sum(pyramid_.level(0), best.k, best.i, best.j)) * to_score;
  result.objective = double(best.sum) * to_score;
  result.prior_penalty = double(s.prior.at(best.k, best.i, best.j)) * to_score;
  result.lattice_pose = {predicted.x + best.i * res, predicted.y + best.j * res,
                         wrap_angle(predicted.theta + best.k * s.step_rad)};
  result.pose = result.lattice_pose;
  // 3. The sub-cell refinement.
  if (config_.refine) {
    const ScopedTimer timer(profiled(timings.refinement_ms));
    refine_lattice_pose(field_, config_, points, predicted, options.prior_in_refinement ? prior : std::nullopt,
                        s.step_rad, result);
  }
  // 4. The covariance.
  const ScopedTimer timer(profiled(timings.covariance_ms));
  result.covariance = covariance(s, best);
  return result;
}

CorrelativeScanMatcher::Candidate CorrelativeScanMatcher::search(Search& s, bool exhaustive, CsmResult& result) const {
  Candidate best;
  auto consider = [&](int k, int i, int j) {
    const Candidate cand{s.sum(pyramid_.level(0), k, i, j) - s.prior.at(k, i, j), k, i, j};
    ++result.candidates;
    if (better(cand, best)) best = cand;
  };
  if (exhaustive) {
    const int w = s.half_window_cells;
    for (int k = -s.half_window_steps; k <= s.half_window_steps; ++k)
      for (int j = -w; j <= w; ++j)
        for (int i = -w; i <= w; ++i) consider(k, i, j);
  } else {
    branch_and_bound(s, consider, best, result);
  }
  return best;
}

template <typename Consider>
void CorrelativeScanMatcher::branch_and_bound(Search& s, Consider& consider, const Candidate& best,
                                              CsmResult& result) const {
  // Lowest resolution (Algorithm 1 lines 4-9): one bound per block of offsets and rotation group.
  const int top = top_level_;
  const int K = 1 << top, G = std::max(1, config_.rotation_group);
  const int w = s.half_window_cells, nk = s.half_window_steps;
  // Warm start: the poses next to the prediction are usually near the best, and a good exact score
  // from the outset lets the bounds below prune from the first block on.
  for (int k = -std::min(1, nk); k <= std::min(1, nk); ++k) {
    s.ensure(k);
    for (int j = -std::min(1, w); j <= std::min(1, w); ++j)
      for (int i = -std::min(1, w); i <= std::min(1, w); ++i) consider(k, i, j);
  }
  std::vector<Candidate> groups;
  for (int k0 = -nk; k0 <= nk; k0 += G) {
    const int kc = RotationGroupBound::group_centre(k0, G, nk);
    s.ensure(kc);
    for (int j0 = -w; j0 <= w; j0 += K)
      for (int i0 = -w; i0 <= w; i0 += K)
        groups.push_back({s.group_sum(kc, i0, j0) - s.prior.bound(k0, std::min(k0 + G - 1, nk), i0,
                                                                  std::min(i0 + K - 1, w), j0, std::min(j0 + K - 1, w)),
                          k0, i0, j0});
  }
  result.bounds += std::int64_t(groups.size());
  std::sort(groups.begin(), groups.end(), by_sum);
  // Higher resolutions, best-first (lines 10-15): a group splits into its rotations, a block into
  // its four children on the next finer table; a bound below the best exact score cannot hold a
  // better pose. Equal bounds are still refined, so that ties resolve as in the oracle.
  std::vector<Candidate> rotations;
  for (const Candidate& g : groups) {
    if (g.sum < best.sum) break;
    rotations.clear();
    for (int k = g.k; k < g.k + G && k <= nk; ++k) {
      s.ensure(k);
      rotations.push_back({s.sum(pyramid_.level(top), k, g.i, g.j) -
                               s.prior.bound(k, k, g.i, std::min(g.i + K - 1, w), g.j, std::min(g.j + K - 1, w)),
                           k, g.i, g.j});
    }
    result.bounds += std::int64_t(rotations.size());
    std::sort(rotations.begin(), rotations.end(), by_sum);
    for (const Candidate& b : rotations) {
      if (b.sum < best.sum) break;
      refine(s, b, top, consider, best, result);
    }
  }
}

template <typename Consider>
void CorrelativeScanMatcher::refine(const Search& s, const Candidate& block, int level, Consider& consider,
                                    const Candidate& best, CsmResult& result) const {
  const int half = 1 << (level - 1);
  Candidate children[4];
  int n = 0;
  for (int dj = 0; dj <= half; dj += half) {
    for (int di = 0; di <= half; di += half) {
      const int i = block.i + di, j = block.j + dj;
      if (i > s.half_window_cells || j > s.half_window_cells) continue;
      if (level == 1) {
        consider(block.k, i, j);
      } else {
        const int w = s.half_window_cells;
        children[n++] = {
            s.sum(pyramid_.level(level - 1), block.k, i, j) -
                s.prior.bound(block.k, block.k, i, std::min(i + half - 1, w), j, std::min(j + half - 1, w)),
            block.k, i, j};
      }
    }
  }
  result.bounds += n;
  // Insertion sort of at most four children (std::sort here trips GCC 12's -Warray-bounds).
  for (int a = 1; a < n; ++a)
    for (int b = a; b > 0 && by_sum(children[b], children[b - 1]); --b) std::swap(children[b], children[b - 1]);
  for (int c = 0; c < n; ++c) {
    if (children[c].sum < best.sum) break;
    refine(s, children[c], level - 1, consider, best, result);
  }
}

// Olson 2009, IV-C: the score distribution over the window read as a likelihood,
// p ∝ exp(score_to_log_likelihood · (score − best)), over the x-y lattice at the best rotation and
// over the rotations at the best offset; each floored by the lattice's quantization variance. The
// scores are those of an evenly spaced subsample of at most covariance_points endpoints, which
// keeps the cost of the ~(2w+1)² + (2nk+1) evaluations small; its best is taken as the reference.
// The subsample's cells are the search's own where it computed them (Search::strided_sum).
Eigen::Matrix3d CorrelativeScanMatcher::covariance(const Search& s, const Candidate& best) const {
  const int limit = std::max(1, config_.covariance_points);
  const int stride = std::max(1, (s.endpoints + limit - 1) / limit);
  const int sampled = (s.endpoints + stride - 1) / stride;
  const ScoreTable& table = pyramid_.level(0);
  const double res = field_.resolution_m;
  const double to_score = 1.0 / (kScoreScale * sampled), beta = config_.score_to_log_likelihood;
  const std::int64_t ref = s.strided_sum(table, best.k, best.i, best.j, stride);
  auto weight = [&](std::int64_t sum) { return std::exp(beta * double(sum - ref) * to_score); };
  Eigen::Vector2d mean_xy = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second_xy = Eigen::Matrix2d::Zero();
  double weight_xy = 0.0;
  const int half = s.half_window_cells;
  for (int jj = -half; jj <= half; ++jj) {
    for (int ii = -half; ii <= half; ++ii) {
      const double w = weight(s.strided_sum(table, best.k, ii, jj, stride));
      const Eigen::Vector2d d((ii - best.i) * res, (jj - best.j) * res);
      mean_xy += w * d;
      second_xy += w * d * d.transpose();
      weight_xy += w;
    }
  }
  double mean_t = 0.0, second_t = 0.0, weight_t = 0.0;
  for (int kk = -s.half_window_steps; kk <= s.half_window_steps; ++kk) {
    const double w = weight(s.strided_sum(table, kk, best.i, best.j, stride));
    const double d = (kk - best.k) * s.step_rad;
    mean_t += w * d;
    second_t += w * d * d;
    weight_t += w;
  }
  mean_xy /= weight_xy;
  mean_t /= weight_t;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov.topLeftCorner<2, 2>() =
      second_xy / weight_xy - mean_xy * mean_xy.transpose() + Eigen::Matrix2d::Identity() * (res * res / 12.0);
  cov(2, 2) = second_t / weight_t - mean_t * mean_t + s.step_rad * s.step_rad / 12.0;
  return cov;
}

}  // namespace hallway::localizer
