#include "localizer/global_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

namespace hallway::localizer {

namespace {

// The points under every heading: offsets as flat indices into the padded tables relative to the
// position's cell (lin), and as cells (ox, oy).
struct RotatedCloud {
  RotatedCloud(const GlobalLocalizer::Tables& t, const std::vector<Eigen::Vector2d>& points) : n(int(points.size())) {
    lin.resize(std::size_t(t.rotations) * std::size_t(n));
    ox.resize(lin.size());
    oy.resize(lin.size());
    const double inv = 1.0 / t.res;
    for (int k = 0; k < t.rotations; ++k) {
      const double c = std::cos(k * t.step), s = std::sin(k * t.step);
      for (int p = 0; p < n; ++p) {
        const Eigen::Vector2d& q = points[std::size_t(p)];
        const std::size_t idx = std::size_t(k) * n + p;
        ox[idx] = int(std::floor(0.5 + (c * q.x() - s * q.y()) * inv));
        oy[idx] = int(std::floor(0.5 + (s * q.x() + c * q.y()) * inv));
        lin[idx] = std::ptrdiff_t(oy[idx]) * t.padded_width + ox[idx];
      }
    }
  }
  // The sum of table over the points of heading k at position (i, j).
  std::int64_t read(const GlobalLocalizer::Tables& t, const ScoreTable& table, int k, int i, int j) const {
    const std::uint16_t* base = table.data() + (std::ptrdiff_t(j) + t.pad) * t.padded_width + (i + t.pad);
    const std::ptrdiff_t* l = lin.data() + std::size_t(k) * n;
    std::int64_t s = 0;
    for (int p = 0; p < n; ++p) s += base[l[p]];
    return s;
  }
  int n = 0;
  std::vector<std::ptrdiff_t> lin;
  std::vector<int> ox, oy;
};

// The points' ranges in cells, for the rotation-group bound.
std::vector<double> ranges_cells(const GlobalLocalizer::Tables& t, const std::vector<Eigen::Vector2d>& points) {
  std::vector<double> r;
  for (const Eigen::Vector2d& p : points) r.push_back(p.norm() / t.res);
  return r;
}

// An upper bound of the sum of every heading of the group around kc, block at (i, j).
std::int64_t group_bound(const GlobalLocalizer::Tables& t, const RotatedCloud& cloud, const RotationGroupBound& groups,
                         int kc, int i, int j) {
  std::int64_t s = 0;
  for (int p = 0; p < cloud.n; ++p) {
    const std::size_t idx = std::size_t(kc) * cloud.n + p;
    s += groups.read(std::size_t(p), i + t.pad + cloud.ox[idx], j + t.pad + cloud.oy[idx], t.padded_width);
  }
  return s;
}

// Collects the leaves at or above a threshold that follows the best sum down to the candidate margin.
struct Collector {
  Collector(const GlobalSearchConfig& config, int n) {
    const double scale = kScoreScale * n;
    floor_sum = std::int64_t(std::ceil((config.min_score - config.candidate_margin) * scale));
    margin_sum = std::int64_t(std::floor(config.candidate_margin * scale));
    found.best = std::numeric_limits<std::int64_t>::min();
    found.threshold = floor_sum;
  }
  void consider(std::int64_t s, int k, int i, int j) {
    if (s < found.threshold) return;
    found.leaves.push_back({s, k, i, j});
    if (s > found.best) {
      found.best = s;
      found.threshold = std::max(floor_sum, found.best - margin_sum);
    }
  }
  std::int64_t floor_sum = 0, margin_sum = 0;
  LeafSearch found;
};

// A block of positions at a level, for one heading or (group) a group of headings.
struct Node {
  std::int64_t bound = 0;
  int k = 0, i = 0, j = 0;
  int level = 0;
  bool group = false;
};

struct ByBound {
  bool operator()(const Node& a, const Node& b) const {
    if (a.bound != b.bound) return a.bound < b.bound;
    return std::tie(b.level, b.k, b.j, b.i) < std::tie(a.level, a.k, a.j, a.i);
  }
};

using NodeQueue = std::priority_queue<Node, std::vector<Node>, ByBound>;

// The top level: one bound per group of headings and top-level block of free positions.
void push_top_level(const GlobalLocalizer::Tables& t, const RotatedCloud& cloud, const RotationGroupBound& groups,
                    const GlobalSearchConfig& config, const Collector& collect, NodeQueue& queue,
                    GlobalResult& result) {
  const int top = config.top_level, K = 1 << top, G = config.rotation_group;
  for (int k0 = 0; k0 < t.rotations; k0 += G) {
    const int kc = RotationGroupBound::group_centre(k0, G, t.rotations - 1);
    for (int j0 = 0; j0 < t.height; j0 += K)
      for (int i0 = 0; i0 < t.width; i0 += K) {
        if (!t.free_block(top, i0, j0)) continue;
        const std::int64_t b = group_bound(t, cloud, groups, kc, i0, j0);
        ++result.nodes;
        if (b >= collect.found.threshold) queue.push({b, k0, i0, j0, top, true});
      }
  }
}

// Best first: a group splits into its headings, a block into its four sub-blocks, a level-1 block
// into its leaves; a node whose bound fell below the threshold ends the search, and so does the
// work limit (max_search_nodes), which leaves that node's bound as the unsearched places' bound.
void branch_and_bound(const GlobalLocalizer::Tables& t, const RotatedCloud& cloud, const GlobalSearchConfig& config,
                      Collector& collect, NodeQueue& queue, GlobalResult& result) {
  const int top = config.top_level, G = config.rotation_group;
  const std::int64_t work_limit = result.nodes + result.leaves + std::max(0, config.max_search_nodes);
  auto push = [&](const ScoreTable& table, int k, int i, int j, int level) {
    const std::int64_t b = cloud.read(t, table, k, i, j);
    ++result.nodes;
    if (b >= collect.found.threshold) queue.push({b, k, i, j, level, false});
  };
  while (!queue.empty()) {
    const Node node = queue.top();
    queue.pop();
    if (node.bound < collect.found.threshold) break;
    if (result.nodes + result.leaves >= work_limit) {
      collect.found.unsearched_bound = node.bound;
      result.search_complete = false;
      break;
    }
    if (node.group) {
      for (int k = node.k; k < std::min(node.k + G, t.rotations); ++k)
        push(t.scores.level(top), k, node.i, node.j, top);
      continue;
    }
    const int half = 1 << (node.level - 1);
    for (int dj = 0; dj <= half; dj += half) {
      for (int di = 0; di <= half; di += half) {
        const int i = node.i + di, j = node.j + dj;
        if (i >= t.width || j >= t.height || !t.free_block(node.level - 1, i, j)) continue;
        if (node.level == 1) {
          ++result.leaves;
          collect.consider(cloud.read(t, t.scores.level(0), node.k, i, j), node.k, i, j);
        } else {
          push(t.scores.level(node.level - 1), node.k, i, j, node.level - 1);
        }
      }
    }
  }
}

}  // namespace

LeafSearch search_leaves(const GlobalLocalizer::Tables& t, const std::vector<Eigen::Vector2d>& points,
                         const GlobalSearchConfig& config, bool exhaustive, GlobalResult& result) {
  const RotatedCloud cloud(t, points);
  Collector collect(config, cloud.n);
  if (exhaustive) {
    for (int k = 0; k < t.rotations; ++k)
      for (int j = 0; j < t.height; ++j)
        for (int i = 0; i < t.width; ++i)
          if (t.free_block(0, i, j)) {
            ++result.leaves;
            collect.consider(cloud.read(t, t.scores.level(0), k, i, j), k, i, j);
          }
    return collect.found;
  }
  const RotationGroupBound groups(t.scores, ranges_cells(t, points), 1 << config.top_level, config.rotation_group,
                                  t.step);
  NodeQueue queue;
  push_top_level(t, cloud, groups, config, collect, queue, result);
  branch_and_bound(t, cloud, config, collect, queue, result);
  return collect.found;
}

}  // namespace hallway::localizer
