// The search state of one CorrelativeScanMatcher call (Algorithm 1): the scan rotated to the
// window's headings as cell indices, eq 2's prior as integer penalties, and the table sums that the
// exhaustive search and the branch and bound read. An implementation header of
// correlative_scan_matcher.cpp, kept apart so that the matcher's file reads as the algorithm.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "branch_and_bound.h"
#include "correlative_scan_matcher.h"
#include "likelihood_field.h"
#include "pose2.h"

namespace hallway::localizer {

// Adds the time of its scope to *into_ms, less what *excluded_ms grew meanwhile (the time a nested
// timer claimed). Nothing at all when into_ms is null (not profiling).
class ScopedTimer {
 public:
  using Clock = std::chrono::steady_clock;
  explicit ScopedTimer(double* into_ms, const double* excluded_ms = nullptr)
      : into_(into_ms), excluded_(excluded_ms), excluded_start_(excluded_ms ? *excluded_ms : 0.0) {
    if (into_) start_ = Clock::now();
  }
  ~ScopedTimer() {
    if (!into_) return;
    *into_ += std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
    if (excluded_) *into_ -= *excluded_ - excluded_start_;
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double* into_;
  const double* excluded_;
  double excluded_start_;
  Clock::time_point start_;
};

// Eq 2's prior in the units of a table sum, offsets in cells and rotation steps:
// penalty(k, i, j) = xx i² + 2 xy i j + yy j² + heading k²; min_xy = λ_min of the x-y part.
// The robust prior (CsmConfig::prior_cap_sigma): every penalty is capped at `cap`, the penalty of
// a pose cap_sigma prior σ (Mahalanobis) from the prediction; 1e15 is no cap.
struct PriorPenalty {
  bool active = false;
  double xx = 0.0, xy = 0.0, yy = 0.0, heading = 0.0, min_xy = 0.0, cap = 1e15;

  std::int64_t at(int k, int i, int j) const {
    if (!active) return 0;
    const double v = xx * i * i + 2.0 * xy * i * j + yy * j * j + heading * double(k) * k;
    return std::llround(std::min({std::max(v, 0.0), cap, 1e15}));
  }
  // A lower bound of `at` over rotations [k0, k1] and offsets [i0, i1] x [j0, j1]: λ_min times the
  // squared distance from the prediction (offset 0) to the block's nearest offset, capped as `at`
  // is and floored. min(·, cap) is monotone, so the capped bound stays below every capped penalty
  // of the block and the branch and bound stays exact.
  std::int64_t bound(int k0, int k1, int i0, int i1, int j0, int j1) const {
    if (!active) return 0;
    auto d = [](int a, int b) { return double(a > 0 ? a : (b < 0 ? -b : 0)); };
    const double di = d(i0, i1), dj = d(j0, j1), dk = d(k0, k1);
    const double v = std::min({min_xy * (di * di + dj * dj) + heading * dk * dk, cap, 1e15});
    return std::max<std::int64_t>(0, std::int64_t(std::floor(v * (1.0 - 1e-9) - 1e-6)));
  }
};

// The scan rotated to the headings of the window, as cell indices at zero offset. Rotations are
// computed when first needed (ensure), so headings that the search prunes as a group cost nothing.
struct CorrelativeScanMatcher::Search {
  int half_window_cells = 0;  // the linear window, ± in x and y
  int half_window_steps = 0;  // the angular window, ± in heading steps
  double step_rad = 0.0;
  int endpoints = 0;
  int width = 0, height = 0;                    // the field's
  int margin_cells = 0;                         // table reads reach this many cells around the rotated scan
  int group_margin_cells = 0;                   // ... and this many for rotation-group bounds
  double predicted_heading = 0.0;               // rad
  double predicted_x = 0.0, predicted_y = 0.0;  // in cells of the field
  std::vector<double> x_cells, y_cells;         // endpoints in the base frame, in cells
  PriorPenalty prior;
  std::optional<RotationGroupBound> groups;  // the branch and bound's top-level bounds
  double* rotation_ms = nullptr;             // MatchOptions::profile: time spent in ensure

  Search(const std::vector<Eigen::Vector2d>& points, const Pose2& predicted, const LikelihoodField& field)
      : endpoints(int(points.size())), width(field.width), height(field.height), predicted_heading(predicted.theta) {
    const double inv_res = 1.0 / field.resolution_m;
    predicted_x = (predicted.x - field.origin_m.x()) * inv_res;
    predicted_y = (predicted.y - field.origin_m.y()) * inv_res;
    for (const auto& p : points) {
      x_cells.push_back(p.x() * inv_res);
      y_cells.push_back(p.y() * inv_res);
    }
  }

  std::vector<double> ranges_cells() const {
    std::vector<double> r(x_cells.size());
    for (std::size_t p = 0; p < r.size(); ++p) r[p] = std::hypot(x_cells[p], y_cells[p]);
    return r;
  }

  // The rotated cells of every heading of the window, not yet computed. Left uninitialised:
  // zeroing them per call cost more than the search itself.
  void allocate() {
    const std::size_t rotations = std::size_t(2 * half_window_steps + 1);
    stride_ = rotations * std::size_t(endpoints);
    cells_.reset(new int[3 * stride_]);
    ready_.assign(rotations, 0);
    inside_.assign(rotations, 0);
    group_inside_.assign(rotations, 0);
  }

  // Computes the cells of rotation k (once).
  void ensure(int k) {
    const std::size_t r = std::size_t(k + half_window_steps), base = r * std::size_t(endpoints);
    if (ready_[r]) return;
    ready_[r] = 1;
    const ScopedTimer timer(rotation_ms);
    const double th = predicted_heading + k * step_rad, c = std::cos(th), sn = std::sin(th);
    int* xr = cell_x(base);
    int* yr = cell_y(base);
    int* fr = flat(base);
    for (int q = 0; q < endpoints; ++q) {
      const int x = rotated_x(c, sn, q), y = rotated_y(c, sn, q);
      xr[q] = x;
      yr[q] = y;
      fr[q] = y * width + x;
    }
    const auto xs = std::minmax_element(xr, xr + endpoints);
    const auto ys = std::minmax_element(yr, yr + endpoints);
    auto fits = [&](int m) {
      return *xs.first - m >= 0 && *ys.first - m >= 0 && *xs.second + m < width && *ys.second + m < height;
    };
    inside_[r] = fits(margin_cells);
    group_inside_[r] = fits(group_margin_cells);
  }

  // Sum of the table over the endpoints of rotation k shifted by (i, j); out-of-grid counts 0.
  std::int64_t sum(const ScoreTable& table, int k, int i, int j) const {
    const std::size_t r = std::size_t(k + half_window_steps), base = r * std::size_t(endpoints);
    const std::uint16_t* t = table.data();
    const int n = endpoints;
    if (inside_[r]) {
      const std::ptrdiff_t off = std::ptrdiff_t(j) * width + i;
      const int* l = flat(base);
      std::uint32_t a = 0, b = 0;  // n <= 65536 endpoints keeps each half below 2^32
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
      const int x = cell_x(base)[p] + i, y = cell_y(base)[p] + j;
      if (x >= 0 && y >= 0 && x < width && y < height) s += t[std::size_t(y) * width + x];
    }
    return s;
  }

  // The sum of every stride-th endpoint (0, stride, 2 stride, ...): the covariance's subsample,
  // read from rotation k's cells when computed, else rotated here by the same arithmetic as
  // ensure, so the cells and the sum are those of a search over the subsample itself.
  std::int64_t strided_sum(const ScoreTable& table, int k, int i, int j, int stride) const {
    const std::size_t r = std::size_t(k + half_window_steps), base = r * std::size_t(endpoints);
    const std::uint16_t* t = table.data();
    std::int64_t s = 0;
    const bool cached = r < ready_.size() && ready_[r];  // a search never allocated has none
    if (cached && inside_[r]) {
      const std::ptrdiff_t off = std::ptrdiff_t(j) * width + i;
      const int* l = flat(base);
      for (int p = 0; p < endpoints; p += stride) s += t[l[p] + off];
      return s;
    }
    const double th = predicted_heading + k * step_rad, c = std::cos(th), sn = std::sin(th);
    for (int p = 0; p < endpoints; p += stride) {
      const int x = (cached ? cell_x(base)[p] : rotated_x(c, sn, p)) + i;
      const int y = (cached ? cell_y(base)[p] : rotated_y(c, sn, p)) + j;
      if (x >= 0 && y >= 0 && x < width && y < height) s += t[std::size_t(y) * width + x];
    }
    return s;
  }

  // Upper bound of the top-level bound of every rotation of a group (centre kc) for the block at
  // (i, j): each endpoint reads the max over a window that holds every cell it reaches.
  std::int64_t group_sum(int kc, int i, int j) const {
    const std::size_t r = std::size_t(kc + half_window_steps), base = r * std::size_t(endpoints);
    std::int64_t s = 0;
    for (int p = 0; p < endpoints; ++p) {
      const int x = cell_x(base)[p] + i, y = cell_y(base)[p] + j;
      s += group_inside_[r] ? groups->read(std::size_t(p), x, y, width)
                            : groups->read_clipped(std::size_t(p), x, y, width, height);
    }
    return s;
  }

 private:
  // The cell of endpoint q rotated by (c, sn) = (cos, sin) of a heading, at offset (0, 0).
  // floor(v) as the truncation of v + kShift: exact for |v| < kShift, and a loop that vectorizes.
  static constexpr double kShift = 1 << 24;
  static constexpr int kShiftInt = 1 << 24;
  int rotated_x(double c, double sn, int q) const {
    const std::size_t p = std::size_t(q);
    return int(predicted_x + kShift + c * x_cells[p] - sn * y_cells[p]) - kShiftInt;
  }
  int rotated_y(double c, double sn, int q) const {
    const std::size_t p = std::size_t(q);
    return int(predicted_y + kShift + sn * x_cells[p] + c * y_cells[p]) - kShiftInt;
  }

  int* cell_x(std::size_t base) const { return cells_.get() + base; }
  int* cell_y(std::size_t base) const { return cells_.get() + stride_ + base; }
  int* flat(std::size_t base) const { return cells_.get() + 2 * stride_ + base; }

  // Cell of endpoint p under rotation index r = k + half_window_steps, at offset (0, 0): three
  // arrays [r * endpoints + p] of x, y and the flat index y · width + x.
  std::unique_ptr<int[]> cells_;
  std::size_t stride_ = 0;
  std::vector<char> ready_, inside_, group_inside_;
};

}  // namespace hallway::localizer
