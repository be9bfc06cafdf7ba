// What the two branch-and-bound searches of Olson's multi-resolution matching (the paper's
// Algorithm 1) share: the tracking matcher (correlative_scan_matcher.cpp) and the whole-map search
// (global_search.cpp) both bound a block of positions by a max-pooled score table, and a group of
// headings by reading, per point, a table coarse enough to hold every cell the point reaches
// within the group. Scores are integer sums of 16-bit tables, so every bound is exact.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hallway::localizer {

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

// Level l of a score table is its max over the blocks [x, x+2^l) x [y, y+2^l) (cells beyond the
// grid count 0). Levels 0..top are built at construction; levels stop changing once 2^l covers
// the grid, so none is built beyond that. With `saturate`, a level above top is a table of the
// base's maximum everywhere: it bounds every block too, so a search reading it stays exact and
// only prunes less; without, asking for one is a logic_error.
class ScorePyramid {
 public:
  ScorePyramid() = default;
  ScorePyramid(ScoreTable base, int width, int height, int top, bool saturate = true);

  const ScoreTable& level(int l) const { return l < int(levels_.size()) ? levels_[std::size_t(l)] : beyond(l); }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  bool complete() const;  // every level above the last built equals it
  const ScoreTable& beyond(int l) const;

  int width_ = 0, height_ = 0;
  std::vector<ScoreTable> levels_;
  ScoreTable saturated_;  // the base's maximum in every cell
};

// The rotation-group bound. Headings [k0, k0 + group) share one bound, read with the points
// rotated to the group's centre heading (group_centre). A point at range ρ moves at most ρ·h·step
// (h = group / 2 steps from the centre), so at most d = ceil(ρ·h·step / res) + 1 cells (one more
// for the rounding of cells); a block of `block_cells` offsets then reaches a window of
// block_cells + 2d cells, which two reads per axis of the 2^m table cover when 2^(m+1) ≥ that.
// Near points keep tight windows; only far ones read coarse tables.
class RotationGroupBound {
 public:
  // ranges_cells: each point's distance from the rotation centre, in cells.
  RotationGroupBound(const ScorePyramid& pyramid, const std::vector<double>& ranges_cells, int block_cells, int group,
                     double step_rad);
  // The level read by a point that moves cells_per_step cells per heading step (ρ·step / res).
  static int deepest_level(double cells_per_step, int block_cells, int group);
  static int group_centre(int k0, int group, int last) { return k0 + group / 2 < last ? k0 + group / 2 : last; }

  // Cells around a point's cell that its reads reach (the largest d, plus one).
  int reach_cells() const { return reach_cells_; }

  // The bound of point p at cell (x, y) (its cell under the centre heading, shifted to the block's
  // corner) on a table with rows of `stride` cells: every read must be inside the table.
  std::uint16_t read(std::size_t p, std::ptrdiff_t x, std::ptrdiff_t y, std::ptrdiff_t stride) const {
    const std::uint16_t* t = table_[p];
    const std::ptrdiff_t lo = lo_[p], hi = hi_[p], y_lo = (y + lo) * stride, y_hi = (y + hi) * stride;
    const std::uint16_t a = t[y_lo + x + lo] > t[y_lo + x + hi] ? t[y_lo + x + lo] : t[y_lo + x + hi];
    const std::uint16_t b = t[y_hi + x + lo] > t[y_hi + x + hi] ? t[y_hi + x + lo] : t[y_hi + x + hi];
    return a > b ? a : b;
  }
  // The same on a width x height table where reads outside it count 0.
  std::uint16_t read_clipped(std::size_t p, int x, int y, int width, int height) const;

 private:
  std::vector<const std::uint16_t*> table_;
  std::vector<int> lo_, hi_;
  int reach_cells_ = 0;
};

}  // namespace hallway::localizer
