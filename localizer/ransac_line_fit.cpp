#include "localizer/ransac_line_fit.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace hallway::localizer {
namespace {

struct LineHypothesis {
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
  double offset = 0.0;  // normal · p = offset on the line
  int count = 0;
};

int count_inliers(const std::vector<ScanPoint>& points, const std::vector<int>& pool, const LineHypothesis& h,
                  double tolerance) {
  int n = 0;
  for (int i : pool) n += std::abs(h.normal.dot(points[i].p) - h.offset) < tolerance;
  return n;
}

LineHypothesis best_of_draws(const std::vector<ScanPoint>& points, const std::vector<int>& pool,
                             const RansacLineConfig& config, std::mt19937& rng, int& trials) {
  LineHypothesis best;
  std::uniform_int_distribution<int> pick(0, int(pool.size()) - 1);
  for (int t = 0; t < config.max_trials; ++t) {
    ++trials;
    const Eigen::Vector2d a = points[pool[std::size_t(pick(rng))]].p;
    const Eigen::Vector2d b = points[pool[std::size_t(pick(rng))]].p;
    const Eigen::Vector2d ab = b - a;
    if (ab.norm() < 1e-3) continue;
    LineHypothesis h;
    h.normal = Eigen::Vector2d(-ab.y(), ab.x()).normalized();
    h.offset = h.normal.dot(a);
    h.count = count_inliers(points, pool, h, config.inlier_distance_m);
    if (h.count > best.count) best = h;
  }
  return best;
}

// Inliers of the hypothesis (pool positions, in beam order).
std::vector<int> inliers_of(const std::vector<ScanPoint>& points, const std::vector<int>& pool, const LineHypothesis& h,
                            double tolerance) {
  std::vector<int> in;
  for (int i : pool)
    if (std::abs(h.normal.dot(points[i].p) - h.offset) < tolerance) in.push_back(i);
  return in;
}

LineHypothesis refit(const std::vector<ScanPoint>& points, const std::vector<int>& in) {
  std::vector<Eigen::Vector2d> xy;
  for (int i : in) xy.push_back(points[i].p);
  double alpha = 0.0, r = 0.0;
  fit_normal_form(xy, std::vector<double>(xy.size(), 1.0), alpha, r);
  LineHypothesis h;
  h.normal = {std::cos(alpha), std::sin(alpha)};
  h.offset = r;
  return h;
}

// The run of inliers with the most points; consecutive inliers closer than max gap share a run.
std::vector<int> largest_run(const std::vector<ScanPoint>& points, const std::vector<int>& in, double max_gap) {
  std::vector<int> best, run;
  for (std::size_t k = 0; k < in.size(); ++k) {
    if (!run.empty() && (points[in[k]].p - points[run.back()].p).norm() > max_gap) {
      if (run.size() > best.size()) best = run;
      run.clear();
    }
    run.push_back(in[k]);
  }
  if (run.size() > best.size()) best = run;
  return best;
}

LineSegment make_segment(const std::vector<ScanPoint>& points, const std::vector<int>& run) {
  std::vector<Eigen::Vector2d> xy;
  for (int i : run) xy.push_back(points[i].p);
  LineSegment line;
  fit_normal_form(xy, std::vector<double>(xy.size(), 1.0), line.alpha_rad, line.r_m);
  line.first_beam = points[run.front()].beam;
  line.last_beam = points[run.back()].beam;
  line.iterations = 1;
  line.converged = true;
  finish_line(xy, {}, line);
  return line;
}

}  // namespace

RansacResult extract_lines_ransac(const std::vector<ScanPoint>& points, const RansacLineConfig& config,
                                  std::mt19937& rng) {
  RansacResult result;
  std::vector<int> pool(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) pool[i] = int(i);
  const int min_inliers = std::max(2, config.min_inliers);
  while (int(pool.size()) >= min_inliers && int(result.lines.size()) < config.max_lines) {
    const LineHypothesis h = best_of_draws(points, pool, config, rng, result.trials);
    if (h.count < min_inliers) break;
    std::vector<int> in = inliers_of(points, pool, h, config.inlier_distance_m);
    const std::vector<int> refined = inliers_of(points, pool, refit(points, in), config.inlier_distance_m);
    if (int(refined.size()) >= min_inliers) in = refined;
    ++result.rounds;
    const std::vector<int> run = largest_run(points, in, config.max_point_gap_m);
    const bool segment =
        int(run.size()) >= min_inliers && (points[run.back()].p - points[run.front()].p).norm() >= config.min_length_m;
    if (segment) result.lines.push_back(make_segment(points, run));
    const std::vector<int>& used = segment ? run : in;
    std::vector<int> rest;
    std::set_difference(pool.begin(), pool.end(), used.begin(), used.end(), std::back_inserter(rest));
    pool.swap(rest);
  }
  result.unexplained = int(pool.size());
  std::sort(result.lines.begin(), result.lines.end(),
            [](const LineSegment& a, const LineSegment& b) { return a.first_beam < b.first_beam; });
  return result;
}

}  // namespace hallway::localizer
