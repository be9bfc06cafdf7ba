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
#include <vector>

#include "localizer/correlative_scan_matcher.h"
#include "localizer/likelihood_field.h"
#include "localizer/pose2.h"

namespace hallway::localizer {

// The scan rotated to the headings of the window, as cell indices at zero offset. Rotations are
// computed when first needed (ensure), so headings that the search prunes as a group cost nothing.
struct CorrelativeScanMatcher::Search {
  int w = 0;   // linear half-window in cells
  int nk = 0;  // angular half-window in steps
  double step = 0.0;
  int n = 0;  // endpoints
  int width = 0, height = 0;
  int margin = 0;                           // lookups reach this many cells around the rotated scan
  int group_margin = 0;                     // ... and this many for rotation-group bounds
  double theta0 = 0.0, ox = 0.0, oy = 0.0;  // predicted heading; predicted position in cells
  std::vector<double> px, py;               // endpoints in the base frame, in cells
  // Cell of endpoint p under rotation index r = k + nk, at offset (0, 0): flat arrays [r * n + p],
  // in buffers the matcher keeps between calls (allocating and zeroing them per call cost more
  // than the search itself).
  int* cx = nullptr;
  int* cy = nullptr;
  int* lin = nullptr;
  std::vector<char> ready, inside, group_inside;
  double* rotation_ms = nullptr;  // MatchOptions::profile: time spent in ensure
  // Rotation-group bounds: per endpoint, the table it is read from and the two corners of the
  // window (relative to its cell) that cover every cell it reaches within the group.
  std::vector<const std::uint16_t*> group_table;
  std::vector<int> group_lo, group_hi;
  // Eq 2's prior in the units of a table sum, offsets in cells and rotation steps:
  // penalty(k, i, j) = qxx i² + 2 qxy i j + qyy j² + qk k²; qmin = λ_min of the x-y part.
  // The robust prior (CsmConfig::prior_cap_sigma): every penalty is capped at `cap`, the penalty
  // of a pose cap_sigma prior σ (Mahalanobis) from the prediction; 1e15 is no cap.
  bool has_prior = false;
  double qxx = 0.0, qxy = 0.0, qyy = 0.0, qk = 0.0, qmin = 0.0, cap = 1e15;

  std::int64_t penalty(int k, int i, int j) const {
    if (!has_prior) return 0;
    const double v = qxx * i * i + 2.0 * qxy * i * j + qyy * j * j + qk * double(k) * k;
    return std::llround(std::min({std::max(v, 0.0), cap, 1e15}));
  }
  // A lower bound of penalty over rotations [k0, k1] and offsets [i0, i1] x [j0, j1]: λ_min times
  // the squared distance from the prediction (offset 0) to the block's nearest offset, capped as
  // penalty is and floored. min(·, cap) is monotone, so the capped bound stays below every capped
  // penalty of the block and the branch and bound stays exact.
  std::int64_t penalty_bound(int k0, int k1, int i0, int i1, int j0, int j1) const {
    if (!has_prior) return 0;
    auto d = [](int a, int b) { return double(a > 0 ? a : (b < 0 ? -b : 0)); };
    const double di = d(i0, i1), dj = d(j0, j1), dk = d(k0, k1);
    const double v = std::min({qmin * (di * di + dj * dj) + qk * dk * dk, cap, 1e15});
    return std::max<std::int64_t>(0, std::int64_t(std::floor(v * (1.0 - 1e-9) - 1e-6)));
  }

  Search(const std::vector<Eigen::Vector2d>& points, const Pose2& predicted, const LikelihoodField& field) {
    n = int(points.size());
    width = field.width;
    height = field.height;
    theta0 = predicted.theta;
    const double inv_res = 1.0 / field.resolution_m;
    ox = (predicted.x - field.origin_m.x()) * inv_res;
    oy = (predicted.y - field.origin_m.y()) * inv_res;
    for (const auto& p : points) {
      px.push_back(p.x() * inv_res);
      py.push_back(p.y() * inv_res);
    }
  }

  void allocate(std::vector<int>& buffer) {
    const std::size_t rotations = std::size_t(2 * nk + 1), total = rotations * std::size_t(n);
    if (buffer.size() < 3 * total) buffer.resize(3 * total);
    cx = buffer.data();
    cy = cx + total;
    lin = cy + total;
    ready.assign(rotations, 0);
    inside.assign(rotations, 0);
    group_inside.assign(rotations, 0);
  }

  // Computes the cells of rotation k (once).
  void ensure(int k) {
    const std::size_t r = std::size_t(k + nk), base = r * std::size_t(n);
    if (ready[r]) return;
    ready[r] = 1;
    using Clock = std::chrono::steady_clock;
    const auto t0 = rotation_ms ? Clock::now() : Clock::time_point();
    const double th = theta0 + k * step, c = std::cos(th), sn = std::sin(th);
    int* cxr = cx + base;
    int* cyr = cy + base;
    int* lr = lin + base;
    // floor(v) as the truncation of v + kShift: exact for |v| < kShift, and a loop that vectorizes.
    constexpr double kShift = 1 << 24;
    constexpr int kShiftInt = 1 << 24;
    for (int q = 0; q < n; ++q) {
      const int x = int(ox + kShift + c * px[std::size_t(q)] - sn * py[std::size_t(q)]) - kShiftInt;
      const int y = int(oy + kShift + sn * px[std::size_t(q)] + c * py[std::size_t(q)]) - kShiftInt;
      cxr[q] = x;
      cyr[q] = y;
      lr[q] = y * width + x;
    }
    const auto xs = std::minmax_element(cxr, cxr + n);
    const auto ys = std::minmax_element(cyr, cyr + n);
    auto fits = [&](int m) {
      return *xs.first - m >= 0 && *ys.first - m >= 0 && *xs.second + m < width && *ys.second + m < height;
    };
    inside[r] = fits(margin);
    group_inside[r] = fits(group_margin);
    if (rotation_ms) *rotation_ms += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  }

  // Sum of the table over the endpoints of rotation k shifted by (i, j); out-of-grid counts 0.
  std::int64_t sum(const ScoreTable& table, int k, int i, int j) const {
    const std::size_t r = std::size_t(k + nk), base = r * std::size_t(n);
    const std::uint16_t* t = table.data();
    if (inside[r]) {
      const std::ptrdiff_t off = std::ptrdiff_t(j) * width + i;
      const int* l = lin + base;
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
      const int x = cx[base + p] + i, y = cy[base + p] + j;
      if (x >= 0 && y >= 0 && x < width && y < height) s += t[std::size_t(y) * width + x];
    }
    return s;
  }

  // Upper bound of the top-level bound of every rotation of a group (centre kc) for the block at
  // (i, j): each endpoint reads the max over a window that holds every cell it reaches.
  std::int64_t group_sum(int kc, int i, int j) const {
    const std::size_t r = std::size_t(kc + nk), base = r * std::size_t(n);
    std::int64_t s = 0;
    for (int p = 0; p < n; ++p) {
      const int x = cx[base + p] + i, y = cy[base + p] + j;
      const int lo = group_lo[std::size_t(p)], hi = group_hi[std::size_t(p)];
      const std::uint16_t* t = group_table[std::size_t(p)];
      if (group_inside[r]) {
        const std::ptrdiff_t y_lo = std::ptrdiff_t(y + lo) * width, y_hi = std::ptrdiff_t(y + hi) * width;
        s += std::max(std::max(t[y_lo + x + lo], t[y_lo + x + hi]), std::max(t[y_hi + x + lo], t[y_hi + x + hi]));
        continue;
      }
      std::uint16_t m = 0;
      for (const int dy : {lo, hi})
        for (const int dx : {lo, hi})
          if (x + dx >= 0 && y + dy >= 0 && x + dx < width && y + dy < height)
            m = std::max(m, t[std::size_t(y + dy) * width + x + dx]);
      s += m;
    }
    return s;
  }
};

}  // namespace hallway::localizer
