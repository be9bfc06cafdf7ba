#include "localizer/environment_measure.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace hallway::localizer {

double sin_angle_between(const LineSegment& a, const LineSegment& b) {
  const Eigen::Vector2d da = a.direction(), db = b.direction();
  return std::min(1.0, std::abs(da.x() * db.y() - da.y() * db.x()));
}

double eq7_from_slopes(double k1, double k2) {
  const double tan_psi = (k1 - k2) / (1.0 + k1 * k2);
  return std::abs(tan_psi) * std::sqrt(1.0 / (1.0 + tan_psi * tan_psi));
}

LinePair evaluate_pair(const std::vector<LineSegment>& lines, int i, int j) {
  LinePair pair;
  pair.first = i;
  pair.second = j;
  pair.sin_psi = sin_angle_between(lines[std::size_t(i)], lines[std::size_t(j)]);
  pair.s_m = std::min(lines[std::size_t(i)].length_m(), lines[std::size_t(j)].length_m());
  pair.d_m = pair.s_m * pair.sin_psi;
  return pair;
}

namespace {

std::vector<std::pair<int, int>> candidate_pairs(const std::vector<LineSegment>& lines, LinePairing pairing,
                                                 int longest) {
  std::vector<std::pair<int, int>> pairs;
  const int n = int(lines.size());
  if (pairing == LinePairing::kAllAdjacent) {
    for (int i = 0; i + 1 < n; ++i) pairs.emplace_back(i, i + 1);
  } else if (longest >= 0) {
    if (longest > 0) pairs.emplace_back(longest, longest - 1);
    if (longest + 1 < n) pairs.emplace_back(longest, longest + 1);
  }
  return pairs;
}

// The salient pair: largest D among pairs with ℑ > ς, else largest ℑ.
bool more_salient(const LinePair& a, const LinePair& b, double varsigma) {
  const bool a_angled = a.sin_psi > varsigma, b_angled = b.sin_psi > varsigma;
  if (a_angled != b_angled) return a_angled;
  return a_angled ? a.d_m > b.d_m : a.sin_psi > b.sin_psi;
}

}  // namespace

EnvironmentMeasure measure_environment(const std::vector<LineSegment>& lines, const EnvironmentConfig& config) {
  EnvironmentMeasure m;
  m.lines = int(lines.size());
  for (int i = 0; i < m.lines; ++i)
    if (m.longest < 0 || lines[std::size_t(i)].length_m() > lines[std::size_t(m.longest)].length_m()) m.longest = i;
  for (const auto& [i, j] : candidate_pairs(lines, config.pairing, m.longest)) {
    const LinePair pair = evaluate_pair(lines, i, j);
    ++m.pairs;
    if (pair.sin_psi > config.varsigma && pair.d_m > config.d_m) ++m.feature_pairs;
    if (m.salient.first < 0 || more_salient(pair, m.salient, config.varsigma)) m.salient = pair;
  }
  m.env_measure = m.salient.sin_psi;
  m.env_distance_m = m.salient.d_m;
  m.long_straight = m.feature_pairs == 0;  // Algorithm 3 line 4: [ℑ, D] > [ς, d] element-wise
  return m;
}

EnvironmentMeasure evaluate_scene_weighted(const LaserScan& scan, const SegmentationConfig& segmentation,
                                           const LineFitConfig& linefit, const EnvironmentConfig& config,
                                           std::vector<LineSegment>* lines) {
  const std::vector<ScanPoint> points = scan_points_in_laser(scan, config.max_range_m);
  const SegmentationResult segments = segment_scan(points, segmentation);
  const std::vector<LineSegment> fitted = fit_weighted_lines(points, segments.segments, linefit);
  const EnvironmentMeasure m = measure_environment(fitted, config);
  if (lines) *lines = fitted;
  return m;
}

EnvironmentMeasure evaluate_scene_ransac(const LaserScan& scan, const RansacLineConfig& ransac,
                                         const EnvironmentConfig& config, std::mt19937& rng,
                                         std::vector<LineSegment>* lines) {
  const std::vector<ScanPoint> points = scan_points_in_laser(scan, config.max_range_m);
  RansacResult fitted = extract_lines_ransac(points, ransac, rng);
  const EnvironmentMeasure m = measure_environment(fitted.lines, config);
  if (lines) *lines = std::move(fitted.lines);
  return m;
}

}  // namespace hallway::localizer
