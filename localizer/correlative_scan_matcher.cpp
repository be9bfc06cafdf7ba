#include "localizer/correlative_scan_matcher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <tuple>

namespace hallway::localizer {

std::vector<float> max_pool_forward(const std::vector<float>& fine, int width, int height, int k) {
  // Separable: a running max along x over [x, x+k), then along y.
  std::vector<float> rows(fine.size(), 0.0f), out(fine.size(), 0.0f);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float m = 0.0f;
      for (int a = 0; a < k && x + a < width; ++a) m = std::max(m, fine[std::size_t(y) * width + x + a]);
      rows[std::size_t(y) * width + x] = m;
    }
  }
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float m = 0.0f;
      for (int b = 0; b < k && y + b < height; ++b) m = std::max(m, rows[std::size_t(y + b) * width + x]);
      out[std::size_t(y) * width + x] = m;
    }
  }
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;

// One pose of the window: rotation index k (0 is the predicted heading) and cell offsets (i, j).
struct Candidate {
  float sum = -std::numeric_limits<float>::infinity();
  int k = 0, i = 0, j = 0;
};

// Among equal scores: closest to the prediction, then the smaller indices. A total order, so the
// exhaustive and the multi-resolution search agree even on the flat scores of a bare corridor.
bool better(const Candidate& a, const Candidate& b) {
  if (a.sum != b.sum) return a.sum > b.sum;
  return std::make_tuple(a.i * a.i + a.j * a.j, std::abs(a.k), a.k, a.i, a.j) <
         std::make_tuple(b.i * b.i + b.j * b.j, std::abs(b.k), b.k, b.i, b.j);
}

}  // namespace

// The scan rotated to every heading of the window, as cell indices at zero offset.
struct CorrelativeScanMatcher::Search {
  int w = 0;   // linear half-window in cells
  int nk = 0;  // angular half-window in steps
  double step = 0.0;
  int n = 0;   // endpoints
  std::vector<std::vector<int>> cx, cy, lin;  // per rotation index k + nk
  std::vector<char> inside;                   // every lookup of that rotation is inside the grid

  // Sum of table over the endpoints of rotation k shifted by (i, j) cells; out-of-grid counts 0.
  float sum(const std::vector<float>& table, int width, int height, int k, int i, int j) const {
    const std::size_t r = std::size_t(k + nk);
    const float* t = table.data();
    float s = 0.0f;
    if (inside[r]) {
      const std::ptrdiff_t off = std::ptrdiff_t(j) * width + i;
      const int* l = lin[r].data();
      for (int p = 0; p < n; ++p) s += t[l[p] + off];
      return s;
    }
    for (int p = 0; p < n; ++p) {
      const int x = cx[r][p] + i, y = cy[r][p] + j;
      if (x >= 0 && y >= 0 && x < width && y < height) s += t[std::size_t(y) * width + x];
    }
    return s;
  }
};

CorrelativeScanMatcher::CorrelativeScanMatcher(const LikelihoodField& field, const CsmConfig& config)
    : field_(field), config_(config) {
  config_.coarse_cells = std::max(1, config_.coarse_cells);
  coarse_ = max_pool_forward(field_.likelihood, field_.width, field_.height, config_.coarse_cells);
}

CsmResult CorrelativeScanMatcher::match(const LaserScan& scan, const Pose2& predicted) const {
  return run(scan, predicted, false);
}

CsmResult CorrelativeScanMatcher::match_exhaustive(const LaserScan& scan, const Pose2& predicted) const {
  return run(scan, predicted, true);
}

CsmResult CorrelativeScanMatcher::run(const LaserScan& scan, const Pose2& predicted, bool exhaustive) const {
  const auto t0 = Clock::now();
  CsmResult result;
  result.pose = predicted;
  const std::vector<Eigen::Vector2d> points = scan_points_in_base(scan);
  const double res = field_.resolution_m;
  if (points.empty() || field_.width == 0) {
    result.elapsed_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return result;
  }

  // Window and angular step (the farthest endpoint moves about one cell per step).
  Search s;
  s.n = int(points.size());
  s.w = std::max(0, int(std::ceil(config_.linear_window_m / res - 1e-9)));
  double r_max = 0.0;
  for (const auto& p : points) r_max = std::max(r_max, p.norm());
  s.step = config_.angular_step_rad > 0.0
               ? config_.angular_step_rad
               : std::clamp(res / std::max(r_max, 1e-6), config_.min_angular_step_rad,
                            config_.max_angular_step_rad);
  s.nk = std::max(0, int(std::ceil(config_.angular_window_rad / s.step - 1e-9)));
  const int margin = s.w + config_.coarse_cells;
  const int rotations = 2 * s.nk + 1;
  s.cx.resize(rotations);
  s.cy.resize(rotations);
  s.lin.resize(rotations);
  s.inside.resize(rotations);
  for (int r = 0; r < rotations; ++r) {
    const double th = predicted.theta + (r - s.nk) * s.step;
    const double c = std::cos(th), sn = std::sin(th);
    int x0 = std::numeric_limits<int>::max(), x1 = std::numeric_limits<int>::min(), y0 = x0, y1 = x1;
    for (const auto& p : points) {
      const int x = int(std::floor((predicted.x + c * p.x() - sn * p.y() - field_.origin_m.x()) / res));
      const int y = int(std::floor((predicted.y + sn * p.x() + c * p.y() - field_.origin_m.y()) / res));
      s.cx[r].push_back(x);
      s.cy[r].push_back(y);
      s.lin[r].push_back(y * field_.width + x);
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    s.inside[r] = x0 - margin >= 0 && y0 - margin >= 0 && x1 + margin < field_.width &&
                  y1 + margin < field_.height;
  }

  const int W = field_.width, H = field_.height;
  Candidate best;
  auto consider = [&](int k, int i, int j) {
    Candidate cand{s.sum(field_.likelihood, W, H, k, i, j), k, i, j};
    ++result.candidates;
    if (better(cand, best)) best = cand;
  };
  if (exhaustive) {
    for (int k = -s.nk; k <= s.nk; ++k)
      for (int j = -s.w; j <= s.w; ++j)
        for (int i = -s.w; i <= s.w; ++i) consider(k, i, j);
  } else {
    // Low resolution: one bound per block of offsets and rotation (Algorithm 1 lines 4-9).
    const int K = config_.coarse_cells;
    std::vector<Candidate> blocks;
    for (int k = -s.nk; k <= s.nk; ++k)
      for (int j0 = -s.w; j0 <= s.w; j0 += K)
        for (int i0 = -s.w; i0 <= s.w; i0 += K) blocks.push_back({s.sum(coarse_, W, H, k, i0, j0), k, i0, j0});
    result.bounds = std::int64_t(blocks.size());
    std::sort(blocks.begin(), blocks.end(), [](const Candidate& a, const Candidate& b) { return a.sum > b.sum; });
    // High resolution, best-first (lines 10-15); a bound below the best cannot contain a better
    // pose, and equal bounds are still refined so that ties resolve as in the oracle.
    for (const Candidate& b : blocks) {
      if (b.sum < best.sum) break;
      for (int j = b.j; j <= std::min(b.j + K - 1, s.w); ++j)
        for (int i = b.i; i <= std::min(b.i + K - 1, s.w); ++i) consider(b.k, i, j);
    }
  }

  result.ok = true;
  result.points = s.n;
  result.angular_step_rad = s.step;
  result.score = double(best.sum) / s.n;
  result.pose = {predicted.x + best.i * res, predicted.y + best.j * res,
                 wrap_angle(predicted.theta + best.k * s.step)};

  // Covariance from the score distribution (Olson 2009, IV-C), around the best pose.
  const double beta = config_.score_to_log_likelihood;
  Eigen::Vector2d mean_xy = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second_xy = Eigen::Matrix2d::Zero();
  double weight_xy = 0.0;
  for (int j = -s.w; j <= s.w; ++j) {
    for (int i = -s.w; i <= s.w; ++i) {
      const double score = s.sum(field_.likelihood, W, H, best.k, i, j) / s.n;
      const double wgt = std::exp(beta * (score - result.score));
      const Eigen::Vector2d d((i - best.i) * res, (j - best.j) * res);
      mean_xy += wgt * d;
      second_xy += wgt * d * d.transpose();
      weight_xy += wgt;
    }
  }
  double mean_t = 0.0, second_t = 0.0, weight_t = 0.0;
  for (int k = -s.nk; k <= s.nk; ++k) {
    const double score = s.sum(field_.likelihood, W, H, k, best.i, best.j) / s.n;
    const double wgt = std::exp(beta * (score - result.score));
    const double d = (k - best.k) * s.step;
    mean_t += wgt * d;
    second_t += wgt * d * d;
    weight_t += wgt;
  }
  mean_xy /= weight_xy;
  const Eigen::Matrix2d cov_xy = second_xy / weight_xy - mean_xy * mean_xy.transpose();
  mean_t /= weight_t;
  result.covariance.topLeftCorner<2, 2>() = cov_xy + Eigen::Matrix2d::Identity() * (res * res / 12.0);
  result.covariance(2, 2) = second_t / weight_t - mean_t * mean_t + s.step * s.step / 12.0;

  result.matching_rate = localizer::matching_rate(field_, scan, result.pose);
  result.elapsed_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return result;
}

}  // namespace hallway::localizer
