#include "localizer/correlative_scan_matcher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <tuple>

namespace hallway::localizer {

ScoreTable quantize(const std::vector<float>& likelihood) {
  ScoreTable out(likelihood.size());
  for (std::size_t i = 0; i < likelihood.size(); ++i)
    out[i] = std::uint16_t(std::lround(std::clamp(double(likelihood[i]), 0.0, 1.0) * kScoreScale));
  return out;
}

ScoreTable max_pool_forward(const ScoreTable& fine, int width, int height, int k) {
  ScoreTable out(fine.size(), 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint16_t m = 0;
      for (int b = 0; b < k && y + b < height; ++b)
        for (int a = 0; a < k && x + a < width; ++a) m = std::max(m, fine[std::size_t(y + b) * width + x + a]);
      out[std::size_t(y) * width + x] = m;
    }
  }
  return out;
}

ScoreTable max_pool_step(const ScoreTable& table, int width, int height, int half) {
  ScoreTable rows(table.size()), out(table.size());
  auto at = [&](const ScoreTable& t, int x, int y) -> std::uint16_t {
    return x < width && y < height ? t[std::size_t(y) * width + x] : 0;
  };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) rows[std::size_t(y) * width + x] = std::max(at(table, x, y), at(table, x + half, y));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) out[std::size_t(y) * width + x] = std::max(at(rows, x, y), at(rows, x, y + half));
  return out;
}

// One pose of the window, or a block of poses: rotation index k (0 is the predicted heading) and
// cell offsets (i, j) of the block's lower corner. sum is an integer sum of table values.
struct CorrelativeScanMatcher::Candidate {
  std::int64_t sum = -1;
  int k = 0, i = 0, j = 0;
};

namespace {

using Clock = std::chrono::steady_clock;
using Candidate = CorrelativeScanMatcher::Candidate;

// Among equal scores: closest to the prediction, then the smaller indices. A total order, so the
// exhaustive and the multi-resolution search agree even on the flat scores of a bare corridor.
bool better(const Candidate& a, const Candidate& b) {
  if (a.sum != b.sum) return a.sum > b.sum;
  return std::make_tuple(a.i * a.i + a.j * a.j, std::abs(a.k), a.k, a.i, a.j) <
         std::make_tuple(b.i * b.i + b.j * b.j, std::abs(b.k), b.k, b.i, b.j);
}

bool by_sum(const Candidate& a, const Candidate& b) { return a.sum > b.sum; }

double elapsed_ms(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

// The scan rotated to every heading of the window, as cell indices at zero offset.
struct CorrelativeScanMatcher::Search {
  int w = 0;   // linear half-window in cells
  int nk = 0;  // angular half-window in steps
  double step = 0.0;
  int n = 0;   // endpoints
  int width = 0, height = 0;
  // Cell of endpoint p under rotation index r = k + nk, at offset (0, 0): flat arrays [r * n + p].
  std::vector<int> cx, cy, lin;
  std::vector<char> inside;  // every lookup of that rotation stays inside the grid

  // Sum of the table over the endpoints of rotation k shifted by (i, j); out-of-grid counts 0.
  std::int64_t sum(const ScoreTable& table, int k, int i, int j) const {
    const std::size_t r = std::size_t(k + nk), base = r * std::size_t(n);
    const std::uint16_t* t = table.data();
    if (inside[r]) {
      const std::ptrdiff_t off = std::ptrdiff_t(j) * width + i;
      const int* l = lin.data() + base;
      std::uint32_t a = 0, b = 0;  // n < 65537 endpoints keeps each half below 2^32
      int p = 0;
      for (; p + 2 <= n; p += 2) {
        a += t[l[p] + off];
        b += t[l[p + 1] + off];
      }
      if (p < n) a += t[l[p] + off];
      return std::int64_t(a) + b;
    }
    std::int64_t s = 0;
    for (int p = 0; p < n; ++p) {
      const int x = cx[base + p] + i, y = cy[base + p] + j;
      if (x >= 0 && y >= 0 && x < width && y < height) s += t[std::size_t(y) * width + x];
    }
    return s;
  }
};

CorrelativeScanMatcher::CorrelativeScanMatcher(const LikelihoodField& field, const CsmConfig& config)
    : field_(field), config_(config) {
  // tables_[l] bounds blocks of 2^l x 2^l offsets; the top block is at least coarse_cells wide.
  tables_.push_back(quantize(field_.likelihood));
  while ((1 << (tables_.size() - 1)) < config_.coarse_cells) {
    const int half = 1 << (tables_.size() - 1);
    tables_.push_back(max_pool_step(tables_.back(), field_.width, field_.height, half));
  }
}

CsmResult CorrelativeScanMatcher::match(const LaserScan& scan, const Pose2& predicted) const {
  return run(scan, predicted, false);
}

CsmResult CorrelativeScanMatcher::match_exhaustive(const LaserScan& scan, const Pose2& predicted) const {
  return run(scan, predicted, true);
}

namespace {

// Rotates the endpoints to every heading of the window and records their cells.
void rotate_points(const std::vector<Eigen::Vector2d>& points, const Pose2& predicted, const LikelihoodField& field,
                   int margin, CorrelativeScanMatcher::Search& s);

}  // namespace

CsmResult CorrelativeScanMatcher::run(const LaserScan& scan, const Pose2& predicted, bool exhaustive) const {
  const auto t0 = Clock::now();
  CsmResult result;
  result.pose = predicted;
  const std::vector<Eigen::Vector2d> points = scan_points_in_base(scan);
  const double res = field_.resolution_m;
  if (points.empty() || field_.width == 0 || points.size() > 65536) {
    result.elapsed_ms = elapsed_ms(t0);
    return result;
  }

  // Window and angular step (the farthest endpoint moves about one cell per step).
  Search s;
  s.n = int(points.size());
  s.width = field_.width;
  s.height = field_.height;
  s.w = std::max(0, int(std::ceil(config_.linear_window_m / res - 1e-9)));
  double r_max = 0.0;
  for (const auto& p : points) r_max = std::max(r_max, p.norm());
  s.step = config_.angular_step_rad > 0.0
               ? config_.angular_step_rad
               : std::clamp(res / std::max(r_max, 1e-6), config_.min_angular_step_rad, config_.max_angular_step_rad);
  s.nk = std::max(0, int(std::ceil(config_.angular_window_rad / s.step - 1e-9)));
  rotate_points(points, predicted, field_, s.w + (1 << (tables_.size() - 1)), s);

  Candidate best;
  auto consider = [&](int k, int i, int j) {
    const Candidate cand{s.sum(tables_[0], k, i, j), k, i, j};
    ++result.candidates;
    if (better(cand, best)) best = cand;
  };
  if (exhaustive) {
    for (int k = -s.nk; k <= s.nk; ++k)
      for (int j = -s.w; j <= s.w; ++j)
        for (int i = -s.w; i <= s.w; ++i) consider(k, i, j);
  } else {
    branch_and_bound(s, consider, best, result);
  }

  result.ok = true;
  result.points = s.n;
  result.angular_step_rad = s.step;
  result.score = double(best.sum) / (kScoreScale * s.n);
  result.pose = {predicted.x + best.i * res, predicted.y + best.j * res, wrap_angle(predicted.theta + best.k * s.step)};
  result.covariance = covariance(s, best.k, best.i, best.j, best.sum);
  result.matching_rate = localizer::matching_rate(field_, scan, result.pose);
  result.elapsed_ms = elapsed_ms(t0);
  return result;
}

namespace {

void rotate_points(const std::vector<Eigen::Vector2d>& points, const Pose2& predicted, const LikelihoodField& field,
                   int margin, CorrelativeScanMatcher::Search& s) {
  const int rotations = 2 * s.nk + 1;
  const std::size_t total = std::size_t(rotations) * std::size_t(s.n);
  s.cx.resize(total);
  s.cy.resize(total);
  s.lin.resize(total);
  s.inside.resize(std::size_t(rotations));
  const double inv_res = 1.0 / field.resolution_m;
  const double ox = (predicted.x - field.origin_m.x()) * inv_res, oy = (predicted.y - field.origin_m.y()) * inv_res;
  std::vector<double> px(std::size_t(s.n)), py(std::size_t(s.n));
  for (int q = 0; q < s.n; ++q) px[std::size_t(q)] = points[std::size_t(q)].x(), py[std::size_t(q)] = points[std::size_t(q)].y();
  // floor(v) as the truncation of v + kShift: exact for |v| < kShift, and a loop that vectorizes.
  constexpr double kShift = 1 << 24;
  constexpr int kShiftInt = 1 << 24;
  for (int r = 0; r < rotations; ++r) {
    const double th = predicted.theta + (r - s.nk) * s.step;
    const double c = std::cos(th) * inv_res, sn = std::sin(th) * inv_res;
    const std::size_t base = std::size_t(r) * std::size_t(s.n);
    int* cxr = s.cx.data() + base;
    int* cyr = s.cy.data() + base;
    int* lr = s.lin.data() + base;
    for (int q = 0; q < s.n; ++q) {
      const int x = int(ox + kShift + c * px[std::size_t(q)] - sn * py[std::size_t(q)]) - kShiftInt;
      const int y = int(oy + kShift + sn * px[std::size_t(q)] + c * py[std::size_t(q)]) - kShiftInt;
      cxr[q] = x;
      cyr[q] = y;
      lr[q] = y * s.width + x;
    }
    const auto [x0, x1] = std::minmax_element(cxr, cxr + s.n);
    const auto [y0, y1] = std::minmax_element(cyr, cyr + s.n);
    s.inside[std::size_t(r)] = *x0 - margin >= 0 && *y0 - margin >= 0 && *x1 + margin < s.width && *y1 + margin < s.height;
  }
}

}  // namespace

template <typename Consider>
void CorrelativeScanMatcher::branch_and_bound(const Search& s, Consider& consider, const Candidate& best,
                                              CsmResult& result) const {
  // Lowest resolution: one bound per block of offsets and rotation (Algorithm 1 lines 4-9).
  const int top = int(tables_.size()) - 1;
  const int K = 1 << top;
  std::vector<Candidate> blocks;
  for (int k = -s.nk; k <= s.nk; ++k)
    for (int j0 = -s.w; j0 <= s.w; j0 += K)
      for (int i0 = -s.w; i0 <= s.w; i0 += K) blocks.push_back({s.sum(tables_[std::size_t(top)], k, i0, j0), k, i0, j0});
  result.bounds += std::int64_t(blocks.size());
  std::sort(blocks.begin(), blocks.end(), by_sum);
  // Higher resolutions, best-first (lines 10-15): a block splits into its four children on the
  // next finer table, and a bound below the best exact score cannot hold a better pose. Equal
  // bounds are still refined, so that ties resolve as in the oracle.
  for (const Candidate& b : blocks) {
    if (b.sum < best.sum) break;
    refine(s, b, top, consider, best, result);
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
      if (i > s.w || j > s.w) continue;
      if (level == 1) {
        consider(block.k, i, j);
      } else {
        children[n++] = {s.sum(tables_[std::size_t(level - 1)], block.k, i, j), block.k, i, j};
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
// over the rotations at the best offset; each floored by the lattice's quantization variance.
Eigen::Matrix3d CorrelativeScanMatcher::covariance(const Search& s, int k, int i, int j, std::int64_t best_sum) const {
  const double res = field_.resolution_m;
  const double to_score = 1.0 / (kScoreScale * s.n), beta = config_.score_to_log_likelihood;
  auto weight = [&](std::int64_t sum) { return std::exp(beta * double(sum - best_sum) * to_score); };
  Eigen::Vector2d mean_xy = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second_xy = Eigen::Matrix2d::Zero();
  double weight_xy = 0.0;
  for (int jj = -s.w; jj <= s.w; ++jj) {
    for (int ii = -s.w; ii <= s.w; ++ii) {
      const double w = weight(s.sum(tables_[0], k, ii, jj));
      const Eigen::Vector2d d((ii - i) * res, (jj - j) * res);
      mean_xy += w * d;
      second_xy += w * d * d.transpose();
      weight_xy += w;
    }
  }
  double mean_t = 0.0, second_t = 0.0, weight_t = 0.0;
  for (int kk = -s.nk; kk <= s.nk; ++kk) {
    const double w = weight(s.sum(tables_[0], kk, i, j));
    const double d = (kk - k) * s.step;
    mean_t += w * d;
    second_t += w * d * d;
    weight_t += w;
  }
  mean_xy /= weight_xy;
  mean_t /= weight_t;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov.topLeftCorner<2, 2>() = second_xy / weight_xy - mean_xy * mean_xy.transpose() +
                              Eigen::Matrix2d::Identity() * (res * res / 12.0);
  cov(2, 2) = second_t / weight_t - mean_t * mean_t + s.step * s.step / 12.0;
  return cov;
}

}  // namespace hallway::localizer
