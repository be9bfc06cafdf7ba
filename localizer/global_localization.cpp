#include "localizer/global_localization.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>

#include "localizer/global_search.h"
#include "localizer/laser_scan.h"

namespace hallway::localizer {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// The map max-pooled to cells of factor x factor map cells: occupied if any is, else free if any
// is, else unknown.
OccupancyGrid pool_grid(const OccupancyGrid& map, int factor) {
  OccupancyGrid g;
  g.resolution_m = map.resolution_m * factor;
  g.origin_m = map.origin_m;
  g.width = (map.width + factor - 1) / factor;
  g.height = (map.height + factor - 1) / factor;
  g.cells.assign(std::size_t(g.width) * std::size_t(g.height), kUnknown);
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      std::uint8_t& c = g.at(x / factor, y / factor);
      const std::uint8_t v = map.at(x, y);
      if (v == kOccupied)
        c = kOccupied;
      else if (v == kFree && c == kUnknown)
        c = kFree;
    }
  }
  return g;
}

// Whether pose is a place apart from every one of others (their refined poses, or their lattice
// poses): farther than distinct_m or turned more than distinct_rad.
bool distinct_from(const Pose2& pose, const std::vector<Hypothesis>& others, bool refined,
                   const GlobalSearchConfig& config) {
  for (const Hypothesis& hyp : others) {
    const Pose2& o = refined ? hyp.refined_pose : hyp.pose;
    if (within(pose, o, config.distinct_m, config.distinct_rad)) return false;
  }
  return true;
}

}  // namespace

const char* global_verdict_name(GlobalVerdict verdict) {
  switch (verdict) {
    case GlobalVerdict::kFound:
      return "found";
    case GlobalVerdict::kAmbiguous:
      return "ambiguous";
    case GlobalVerdict::kNone:
      break;
  }
  return "none";
}

std::vector<Eigen::Vector2d> query_cloud(const std::vector<const LaserScan*>& scans, const std::vector<Pose2>& odom,
                                         std::size_t query) {
  std::vector<Eigen::Vector2d> cloud;
  if (query >= scans.size() || odom.size() != scans.size()) throw std::invalid_argument("query_cloud: sizes differ");
  for (std::size_t s = 0; s < scans.size(); ++s) {
    const Pose2 T_query_s = between(odom[query], odom[s]);
    for (const Eigen::Vector2d& p : scan_points_in_base(*scans[s])) cloud.push_back(T_query_s.transform(p));
  }
  return cloud;
}

namespace {

void check_settings(const OccupancyGrid& map, const GlobalSearchConfig& config) {
  if (map.empty()) throw std::invalid_argument("global localization: the map is empty");
  if (!(config.resolution_m > 0.0) || !(config.step_range_m > 0.0) || !(config.max_range_m > 0.0) ||
      config.top_level < 1 || config.top_level > 12 || config.max_points < 1 || config.rotation_group < 1)
    throw std::invalid_argument("global localization: a search setting is out of range");
}

// The level a rotation-group read of the farthest point searched (max_range_m) asks for.
int deepest_level(const GlobalLocalizer::Tables& t, const GlobalSearchConfig& config) {
  return std::max(config.top_level + 1,
                  RotationGroupBound::deepest_level(t.reach * t.step, 1 << config.top_level, config.rotation_group));
}

// The search lattice over the pooled grid: positions, headings, and the padding that keeps every
// read of a point within max_range_m (rotation-group windows included) inside the tables.
// Refused, naming the sizes, when its tables would exceed max_table_bytes.
GlobalLocalizer::Tables search_lattice(const OccupancyGrid& grid, const GlobalSearchConfig& config) {
  GlobalLocalizer::Tables t;
  t.width = grid.width;
  t.height = grid.height;
  t.res = grid.resolution_m;
  t.origin = grid.origin_m;
  t.reach = int(std::ceil(config.max_range_m / t.res)) + 1;
  t.rotations = int(std::ceil(2.0 * kPi * config.step_range_m / t.res));
  t.step = 2.0 * kPi / t.rotations;
  const int d_max = int(std::ceil(t.reach * (config.rotation_group / 2 + 1) * t.step)) + 2;
  t.pad = t.reach + d_max + (1 << config.top_level) + 2;
  const std::int64_t pw = std::int64_t(t.width) + 2 * t.pad, ph = std::int64_t(t.height) + 2 * t.pad;
  const std::int64_t levels = deepest_level(t, config) + 1;
  const std::int64_t bytes = (pw * ph * levels + std::int64_t(t.width) * t.height * (config.top_level + 1)) * 2;
  if (bytes > config.max_table_bytes)
    throw std::invalid_argument("global localization: the map's search tables (" + std::to_string(t.width) + " x " +
                                std::to_string(t.height) + " cells of " + std::to_string(t.res) + " m, padded by " +
                                std::to_string(t.pad) + ") would take " + std::to_string(bytes >> 20) +
                                " MiB, above the limit of " + std::to_string(config.max_table_bytes >> 20) + " MiB");
  t.padded_width = int(pw);
  t.padded_height = int(ph);
  return t;
}

// The search's likelihood field, quantized and padded, and its max-pool pyramid.
void build_score_pyramid(GlobalLocalizer::Tables& t, const OccupancyGrid& grid, const GlobalSearchConfig& config) {
  const LikelihoodField coarse = make_likelihood_field(grid, {config.sigma_m});
  const ScoreTable q = quantize(coarse.likelihood);
  ScoreTable padded(std::size_t(t.padded_width) * std::size_t(t.padded_height), 0);
  for (int y = 0; y < t.height; ++y)
    std::copy_n(q.begin() + std::ptrdiff_t(y) * t.width, t.width,
                padded.begin() + (std::ptrdiff_t(y) + t.pad) * t.padded_width + t.pad);
  t.scores = ScorePyramid(std::move(padded), t.padded_width, t.padded_height, deepest_level(t, config), false);
}

// The free pyramid: a block holds a position to search when any of its cells is free (every cell
// counts when free_space_only is off).
void build_free_pyramid(GlobalLocalizer::Tables& t, const OccupancyGrid& grid, const GlobalSearchConfig& config) {
  ScoreTable free(grid.cells.size());
  for (std::size_t c = 0; c < free.size(); ++c) free[c] = !config.free_space_only || grid.cells[c] == kFree ? 1 : 0;
  t.free = ScorePyramid(std::move(free), t.width, t.height, config.top_level, false);
}

// The refinement's heading step is at least refine_min_step_rad: one cell at a 50 m reading is
// 0.057 deg, 350 steps over ±10 deg per hypothesis, while the sub-cell refinement places the
// heading inside a step anyway.
CsmConfig refinement_config(const CsmConfig& fine_csm, const GlobalSearchConfig& config) {
  CsmConfig refine_csm = fine_csm;
  refine_csm.min_angular_step_rad = std::max(refine_csm.min_angular_step_rad, config.refine_min_step_rad);
  refine_csm.max_angular_step_rad = std::max(refine_csm.max_angular_step_rad, refine_csm.min_angular_step_rad);
  // Every endpoint: the verdict weighs the refined scores of rival places, where the voxel filter
  // cost success (docs/algorithm.md, "Measurements behind the defaults").
  refine_csm.search_voxel_cells = 0.0;
  return refine_csm;
}

}  // namespace

GlobalLocalizer::GlobalLocalizer(const OccupancyGrid& map, const LikelihoodFieldConfig& fine_field,
                                 const CsmConfig& fine_csm, const GlobalSearchConfig& config)
    : config_(config) {
  const auto t0 = Clock::now();
  check_settings(map, config_);
  const int factor = std::max(1, int(std::lround(config_.resolution_m / map.resolution_m)));
  const OccupancyGrid grid = pool_grid(map, factor);
  tables_ = std::make_unique<Tables>(search_lattice(grid, config_));
  build_score_pyramid(*tables_, grid, config_);
  build_free_pyramid(*tables_, grid, config_);
  fine_field_ = make_likelihood_field(map, fine_field);
  fine_ = std::make_unique<CorrelativeScanMatcher>(fine_field_, refinement_config(fine_csm, config_));
  precompute_ms_ = ms_since(t0);
}

GlobalLocalizer::~GlobalLocalizer() = default;

std::vector<Eigen::Vector2d> GlobalLocalizer::search_points(const std::vector<Eigen::Vector2d>& cloud) const {
  std::vector<Eigen::Vector2d> near;
  for (const Eigen::Vector2d& p : cloud)
    if (p.allFinite() && p.norm() <= config_.max_range_m) near.push_back(p);
  const std::vector<Eigen::Vector2d> kept = voxel_filter(near, std::max(config_.voxel_m, 1e-6));
  const std::size_t m = std::size_t(config_.max_points);
  if (kept.size() <= m) return kept;
  std::vector<Eigen::Vector2d> sample;
  for (std::size_t q = 0; q < m; ++q) sample.push_back(kept[q * kept.size() / m]);
  return sample;
}

bool GlobalLocalizer::clearly_better(double best, double rival, double points) const {
  const double gap = best - rival;
  return gap >= config_.found_margin ||
         (1.0 - rival >= config_.found_misfit_ratio * (1.0 - best) && gap * points >= config_.found_misfit_beams);
}

// The search (the query cloud, on the coarse smeared field) and the refinement (the scan alone, at
// full resolution) are two readings of the same places; a fix needs both to point at it:
// - no rival the search ranked clearly (found_margin) above the refined winner: the refinement
//   reversed a clear order of the search (typically a corridor turned 90 or 180 deg, which the scan
//   alone fits nearly as well). Within the margin the search's lattice cannot tell them apart,
//   and the sharper refinement decides;
// - the winner's scan, refined alone, scores at most found_max_refined_drop below what the search
//   gave the cloud there (a history cloud bent by its odometry can fit a place the scan does not).
// docs/measured-notes.md lists the shared logs' queries behind each.
bool GlobalLocalizer::evidence_conflicts(const std::vector<Hypothesis>& hypotheses) const {
  if (hypotheses.empty()) return false;
  const Hypothesis& best = hypotheses.front();
  if (best.refined_score < best.score - config_.found_max_refined_drop) return true;
  return std::any_of(hypotheses.begin() + 1, hypotheses.end(),
                     [&](const Hypothesis& h) { return h.score - best.score >= config_.found_margin; });
}

MatchOptions GlobalLocalizer::refine_options() const {
  MatchOptions options;
  options.linear_window_m = config_.refine_window_m;
  options.angular_window_rad = config_.refine_window_rad > 0.0 ? config_.refine_window_rad : 2.0 * tables_->step;
  return options;
}

double GlobalLocalizer::refined_score_at(const LaserScan& scan, const Pose2& pose) const {
  const CsmResult fine = fine_->match(scan, pose, refine_options());
  return fine.ok ? fine.score : 0.0;
}

GlobalResult GlobalLocalizer::locate(const std::vector<Eigen::Vector2d>& cloud, const LaserScan* refine_scan) const {
  return run(cloud, refine_scan, false);
}

GlobalResult GlobalLocalizer::locate_exhaustive(const std::vector<Eigen::Vector2d>& cloud) const {
  return run(cloud, nullptr, true);
}

namespace {

// The hypotheses of a search: the collected poses above the final threshold, best first (ties:
// smaller k, j, i), grouped greedily into distinct places; at most max_hypotheses.
std::vector<Hypothesis> hypotheses_of(const GlobalLocalizer::Tables& t, const LeafSearch& found,
                                      const GlobalSearchConfig& config, double to_score) {
  std::vector<Leaf> kept;
  for (const Leaf& l : found.leaves)
    if (l.sum >= found.threshold) kept.push_back(l);
  std::sort(kept.begin(), kept.end(), [](const Leaf& a, const Leaf& b) {
    if (a.sum != b.sum) return a.sum > b.sum;
    return std::tie(a.k, a.j, a.i) < std::tie(b.k, b.j, b.i);
  });
  std::vector<Hypothesis> hypotheses;
  for (const Leaf& l : kept) {
    const Pose2 pose = t.pose(l.k, l.i, l.j);
    if (!distinct_from(pose, hypotheses, false, config)) continue;
    const double score = double(l.sum) * to_score;
    hypotheses.push_back({pose, score, pose, score});
    if (int(hypotheses.size()) >= config.max_hypotheses) break;
  }
  return hypotheses;
}

}  // namespace

GlobalResult GlobalLocalizer::run(const std::vector<Eigen::Vector2d>& cloud, const LaserScan* refine_scan,
                                  bool exhaustive) const {
  const Tables& t = *tables_;
  GlobalResult result;
  const std::vector<Eigen::Vector2d> points = search_points(cloud);
  const int n = int(points.size());
  result.points = n;
  result.rotations = t.rotations;
  if (n == 0) return result;
  const LeafSearch found = search_leaves(t, points, config_, exhaustive, result);
  const double scale = kScoreScale * n, to_score = 1.0 / scale;
  std::vector<Hypothesis> hypotheses = hypotheses_of(t, found, config_, to_score);
  result.unlisted_bound =
      int(hypotheses.size()) >= config_.max_hypotheses ? hypotheses.back().score : double(found.threshold) * to_score;
  // A search the work limit stopped: the poses it left score at most their bound.
  const double unsearched = double(found.unsearched_bound) * to_score;
  if (!result.search_complete) result.unlisted_bound = std::max(result.unlisted_bound, unsearched);
  if (hypotheses.empty()) return result;
  result.lattice_pose = result.pose = hypotheses.front().pose;
  result.score = hypotheses.front().score;
  result.decision_points = n;
  if (refine_scan != nullptr) refine_hypotheses(*refine_scan, hypotheses, result);
  result.refined_score = hypotheses.front().refined_score;
  result.runner_up_score = hypotheses.size() > 1 ? hypotheses[1].refined_score : 0.0;
  // Distinct when the gap reaches found_margin, or (a near-perfect fit, as in simulation, where
  // every score crowds below 1) when the rival misfits found_misfit_ratio times as much as the
  // best and the gap is worth found_misfit_beams endpoints.
  // A stopped search (max_search_nodes) adds the places it left as a rival, at their bound.
  const bool rival = (hypotheses.size() > 1 &&
                      !clearly_better(result.refined_score, result.runner_up_score, result.decision_points)) ||
                     (refine_scan != nullptr && evidence_conflicts(hypotheses)) ||
                     (!result.search_complete && unsearched > result.score - config_.found_margin);
  const auto min_sum = std::int64_t(std::ceil(config_.min_score * scale));
  result.verdict = found.best < min_sum ? GlobalVerdict::kNone
                   : rival              ? GlobalVerdict::kAmbiguous
                                        : GlobalVerdict::kFound;
  result.hypotheses = std::move(hypotheses);
  return result;
}

// The decision at the finest resolution: every candidate refined with the query scan, then
// re-ranked by the refined score; candidates that converged onto a better one are merged.
void GlobalLocalizer::refine_hypotheses(const LaserScan& refine_scan, std::vector<Hypothesis>& hypotheses,
                                        GlobalResult& result) const {
  result.decision_points = int(scan_points_in_base(refine_scan).size());
  const MatchOptions options = refine_options();
  for (Hypothesis& h : hypotheses) {
    const CsmResult fine = fine_->match(refine_scan, h.pose, options);
    h.refined_pose = fine.ok ? fine.pose : h.pose;
    h.refined_score = fine.ok ? fine.score : 0.0;
  }
  std::stable_sort(hypotheses.begin(), hypotheses.end(),
                   [](const Hypothesis& a, const Hypothesis& b) { return a.refined_score > b.refined_score; });
  std::vector<Hypothesis> merged;
  for (const Hypothesis& h : hypotheses)
    if (distinct_from(h.refined_pose, merged, true, config_)) merged.push_back(h);
  hypotheses = std::move(merged);
  result.lattice_pose = hypotheses.front().pose;
  result.score = hypotheses.front().score;
  result.pose = hypotheses.front().refined_pose;
}

}  // namespace hallway::localizer
