// The whole-map search of GlobalLocalizer (global_localization.h): its search grid (Tables) and
// the branch and bound over every position and heading of it (Olson's multi-resolution search,
// as in the tracking matcher, over the whole map). An implementation header of
// global_localization.cpp and global_search.cpp, kept apart so that each file reads as one step.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "branch_and_bound.h"
#include "correlative_scan_matcher.h"
#include "global_localization.h"
#include "pose2.h"

namespace hallway::localizer {

// The search grid: the field quantized (padded by pad cells on every side, so that every read of
// a point within reach of a position on the grid stays inside), its max-pool levels, and the
// free-space pyramid of the positions (unpadded).
struct GlobalLocalizer::Tables {
  int width = 0, height = 0;  // the search grid
  int pad = 0, padded_width = 0, padded_height = 0;
  int reach = 0;  // cells: the farthest point offset plus one
  double res = 0.1;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  ScorePyramid scores;  // padded; level l(x, y) = max over [x, x+2^l) x [y, y+2^l)
  ScorePyramid free;    // unpadded; level l(i, j) = 1 when some cell of the block from (i, j) is free
  int rotations = 0;    // headings of the lattice, k · step for k in [0, rotations)
  double step = 0.0;

  bool free_block(int l, int i, int j) const { return free.level(l)[std::size_t(j) * width + i] != 0; }
  Pose2 pose(int k, int i, int j) const {
    return {origin.x() + (i + 0.5) * res, origin.y() + (j + 0.5) * res, wrap_angle(k * step)};
  }
};

// A lattice pose (heading k, cell (i, j)) and its table sum.
struct Leaf {
  std::int64_t sum = 0;
  int k = 0, i = 0, j = 0;
};

// What the search collected: the poses that scored at or above the threshold when they were
// scored (the final threshold is the best sum less the candidate margin, floored), the best sum.
struct LeafSearch {
  std::vector<Leaf> leaves;
  std::int64_t best = 0;
  std::int64_t threshold = 0;
  // When GlobalSearchConfig::max_search_nodes stopped the search: the largest bound it left, an
  // upper bound of every pose not scored. The lowest int64 when the search ran to its end.
  std::int64_t unsearched_bound = std::numeric_limits<std::int64_t>::min();
};

// Every heading and free position of the grid (exhaustive), or the branch and bound that finds the
// same leaves above the threshold; counts nodes and leaves into result.
LeafSearch search_leaves(const GlobalLocalizer::Tables& t, const std::vector<Eigen::Vector2d>& points,
                         const GlobalSearchConfig& config, bool exhaustive, GlobalResult& result);

}  // namespace hallway::localizer
