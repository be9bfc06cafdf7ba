#include "localizer/branch_and_bound.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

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
    for (int x = 0; x < width; ++x)
      rows[std::size_t(y) * width + x] = std::max(at(table, x, y), at(table, x + half, y));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) out[std::size_t(y) * width + x] = std::max(at(rows, x, y), at(rows, x, y + half));
  return out;
}

ScorePyramid::ScorePyramid(ScoreTable base, int width, int height, int top, bool saturate)
    : width_(width), height_(height) {
  levels_.push_back(std::move(base));
  // Level l + 1 equals level l once 2^l is at least the grid's larger side.
  for (int l = 0; l < top && (1 << l) < std::max(width, height); ++l)
    levels_.push_back(max_pool_step(levels_.back(), width, height, 1 << l));
  if (saturate && !complete()) {
    const ScoreTable& last = levels_.back();
    saturated_.assign(last.size(), last.empty() ? 0 : *std::max_element(last.begin(), last.end()));
  }
}

bool ScorePyramid::complete() const {
  return (std::size_t(1) << (levels_.size() - 1)) >= std::size_t(std::max(width_, height_));
}

const ScoreTable& ScorePyramid::beyond(int l) const {
  if (complete()) return levels_.back();
  if (saturated_.empty()) throw std::logic_error("ScorePyramid: level " + std::to_string(l) + " was not built");
  return saturated_;
}

namespace {

// d of the class comment, for a point that moves cells_per_step cells per heading step.
int group_reach(double cells_per_step, int group) {
  const int h = std::max(1, group / 2);
  return int(std::ceil(cells_per_step * h - 1e-9)) + 1;
}

// The smallest m with 2^(m+1) >= size.
int cover_level(int size) {
  int m = 0;
  while ((2 << m) < size) ++m;
  return m;
}

}  // namespace

int RotationGroupBound::deepest_level(double cells_per_step, int block_cells, int group) {
  return cover_level(block_cells + 2 * group_reach(cells_per_step, group));
}

RotationGroupBound::RotationGroupBound(const ScorePyramid& pyramid, const std::vector<double>& ranges_cells,
                                       int block_cells, int group, double step_rad) {
  const std::size_t n = ranges_cells.size();
  table_.resize(n);
  lo_.resize(n);
  hi_.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    const int d = group_reach(ranges_cells[p] * step_rad, group), m = cover_level(block_cells + 2 * d);
    table_[p] = pyramid.level(m).data();
    lo_[p] = -d;
    hi_[p] = block_cells + d - (1 << m);
    reach_cells_ = std::max(reach_cells_, d + 1);
  }
}

std::uint16_t RotationGroupBound::read_clipped(std::size_t p, int x, int y, int width, int height) const {
  const std::uint16_t* t = table_[p];
  std::uint16_t m = 0;
  for (const int dy : {lo_[p], hi_[p]})
    for (const int dx : {lo_[p], hi_[p]})
      if (x + dx >= 0 && y + dy >= 0 && x + dx < width && y + dy < height)
        m = std::max(m, t[std::size_t(y + dy) * std::size_t(width) + std::size_t(x + dx)]);
  return m;
}

}  // namespace hallway::localizer
