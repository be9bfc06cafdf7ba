#include "localizer/scan_segmentation.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace hallway::localizer {

std::vector<ScanPoint> scan_points_in_laser(const LaserScan& scan, double max_range_m) {
  std::vector<ScanPoint> points;
  points.reserve(scan.ranges_m.size());
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    if (!scan.valid(i) || scan.ranges_m[i] > max_range_m) continue;
    ScanPoint q;
    q.range_m = scan.ranges_m[i];
    q.bearing_rad = scan.bearing(i);
    q.p = {q.range_m * std::cos(q.bearing_rad), q.range_m * std::sin(q.bearing_rad)};
    q.beam = int(i);
    points.push_back(q);
  }
  return points;
}

namespace {

// Borges & Aldon's adaptive breakpoint test between consecutive points a and b.
bool is_breakpoint(const ScanPoint& a, const ScanPoint& b, const SegmentationConfig& config) {
  if (b.beam - a.beam - 1 > config.max_missing_beams) return true;
  const double dphi = std::abs(b.bearing_rad - a.bearing_rad);
  const double lambda = config.breakpoint_lambda_rad;
  if (dphi >= lambda) return true;
  const double d_max = a.range_m * std::sin(dphi) / std::sin(lambda - dphi) + 3.0 * config.breakpoint_sigma_m;
  return (b.p - a.p).norm() > d_max;
}

// Distance of p from the line through a and b (from a when a == b).
double distance_to_chord(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len = ab.norm();
  if (len < 1e-12) return (p - a).norm();
  return std::abs(ab.x() * (p.y() - a.y()) - ab.y() * (p.x() - a.x())) / len;
}

// Iterative end-point fit: appends the runs of [first, last] to out.
void split(const std::vector<ScanPoint>& pts, int first, int last, const SegmentationConfig& config,
           std::vector<Segment>& out, int& splits) {
  double worst = 0.0;
  int at = -1;
  for (int k = first + 1; k < last; ++k) {
    const double d = distance_to_chord(pts[k].p, pts[first].p, pts[last].p);
    if (d > worst) worst = d, at = k;
  }
  if (at < 0 || worst <= config.split_distance_m) {
    out.push_back({first, last});
    return;
  }
  ++splits;
  split(pts, first, at, config, out, splits);
  split(pts, at, last, config, out, splits);
}

// Largest distance of the points [first, last] from their total-least-squares line.
double tls_max_distance(const std::vector<ScanPoint>& pts, int first, int last) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int k = first; k <= last; ++k) mean += pts[k].p;
  mean /= double(last - first + 1);
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (int k = first; k <= last; ++k) scatter += (pts[k].p - mean) * (pts[k].p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  const Eigen::Vector2d normal = eig.eigenvectors().col(0);  // smallest eigenvalue first
  double worst = 0.0;
  for (int k = first; k <= last; ++k) worst = std::max(worst, std::abs(normal.dot(pts[k].p - mean)));
  return worst;
}

// Merges neighbouring runs (of one cluster) whose union is still one line.
std::vector<Segment> merge(const std::vector<ScanPoint>& pts, const std::vector<Segment>& runs,
                           const SegmentationConfig& config, int& merges) {
  std::vector<Segment> out;
  for (const Segment& r : runs) {
    if (!out.empty() && tls_max_distance(pts, out.back().first, r.last) <= config.split_distance_m) {
      out.back().last = r.last;
      ++merges;
      continue;
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace

std::vector<Segment> split_at_breakpoints(const std::vector<ScanPoint>& points, const SegmentationConfig& config) {
  std::vector<Segment> clusters;
  if (points.empty()) return clusters;
  int start = 0;
  for (int k = 1; k < int(points.size()); ++k) {
    if (!is_breakpoint(points[k - 1], points[k], config)) continue;
    clusters.push_back({start, k - 1});
    start = k;
  }
  clusters.push_back({start, int(points.size()) - 1});
  return clusters;
}

SegmentationResult segment_scan(const std::vector<ScanPoint>& points, const SegmentationConfig& config) {
  SegmentationResult result;
  const std::vector<Segment> clusters = split_at_breakpoints(points, config);
  result.clusters = int(clusters.size());
  for (const Segment& c : clusters) {
    if (c.size() < config.min_points) {
      ++result.dropped;
      continue;
    }
    std::vector<Segment> runs;
    split(points, c.first, c.last, config, runs, result.splits);
    for (const Segment& r : merge(points, runs, config, result.merges)) {
      const bool long_enough = (points[r.last].p - points[r.first].p).norm() >= config.min_length_m;
      if (r.size() < config.min_points || !long_enough) {
        ++result.dropped;
        continue;
      }
      result.segments.push_back(r);
    }
  }
  return result;
}

}  // namespace hallway::localizer
