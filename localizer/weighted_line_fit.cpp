#include "localizer/weighted_line_fit.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace hallway::localizer {

double normal_variance(const ScanPoint& point, double alpha_rad, const LineFitConfig& config) {
  const double c = std::cos(alpha_rad - point.bearing_rad), s = std::sin(alpha_rad - point.bearing_rad);
  const double sr = config.range_sigma_m, sb = point.range_m * config.bearing_sigma_rad;
  return std::max(sr * sr * c * c + sb * sb * s * s, 1e-12);
}

void fit_normal_form(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& weights, double& alpha_rad,
                     double& r_m) {
  double sw = 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    sw += weights[i];
    mean += weights[i] * points[i];
  }
  mean /= sw;
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d d = points[i] - mean;
    sxx += weights[i] * d.x() * d.x();
    syy += weights[i] * d.y() * d.y();
    sxy += weights[i] * d.x() * d.y();
  }
  alpha_rad = 0.5 * std::atan2(-2.0 * sxy, syy - sxx);
  r_m = mean.x() * std::cos(alpha_rad) + mean.y() * std::sin(alpha_rad);
  if (r_m < 0.0) {
    r_m = -r_m;
    alpha_rad += kPi;
  }
  alpha_rad = wrap_angle(alpha_rad);
}

void finish_line(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& weights, LineSegment& line) {
  const Eigen::Vector2d n = line.normal(), t = line.direction();
  const Eigen::Vector2d foot = line.r_m * n;
  line.start = foot + t * t.dot(points.front());
  line.end = foot + t * t.dot(points.back());
  line.points = int(points.size());
  double sq = 0.0;
  for (const auto& p : points) sq += line.distance(p) * line.distance(p);
  line.rms_residual_m = std::sqrt(sq / double(points.size()));
  // Without a noise model: unit weights scaled by the residual variance (n − 2 degrees of freedom).
  const double unit = points.size() > 2 ? sq / double(points.size() - 2) : 1.0;
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double w = weights.empty() ? 1.0 / std::max(unit, 1e-12) : weights[i];
    const Eigen::Vector2d g(t.dot(points[i]), -1.0);  // ∂(residual)/∂(α, r)
    information += w * g * g.transpose();
  }
  line.covariance =
      information.determinant() > 0.0 ? Eigen::Matrix2d(information.inverse()) : Eigen::Matrix2d::Identity() * 1e6;
}

LineSegment fit_weighted_line(const std::vector<ScanPoint>& points, const Segment& segment,
                              const LineFitConfig& config) {
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(std::size_t(segment.size()));
  for (int k = segment.first; k <= segment.last; ++k) xy.push_back(points[k].p);
  std::vector<double> w(xy.size(), 1.0);
  LineSegment line;
  line.first_beam = points[segment.first].beam;
  line.last_beam = points[segment.last].beam;
  fit_normal_form(xy, w, line.alpha_rad, line.r_m);  // unweighted start
  for (line.iterations = 1; line.iterations <= config.max_iterations; ++line.iterations) {
    for (int k = segment.first; k <= segment.last; ++k)
      w[std::size_t(k - segment.first)] = 1.0 / normal_variance(points[k], line.alpha_rad, config);
    const double previous = line.alpha_rad;
    fit_normal_form(xy, w, line.alpha_rad, line.r_m);
    // Compare directions modulo π: a line through the origin may flip its normal.
    const double change = std::abs(wrap_angle(2.0 * (line.alpha_rad - previous))) / 2.0;
    if (change < config.tolerance_rad) {
      line.converged = true;
      break;
    }
  }
  line.iterations = std::min(line.iterations, config.max_iterations);
  for (int k = segment.first; k <= segment.last; ++k)
    w[std::size_t(k - segment.first)] = 1.0 / normal_variance(points[k], line.alpha_rad, config);
  finish_line(xy, w, line);
  return line;
}

std::vector<LineSegment> fit_weighted_lines(const std::vector<ScanPoint>& points, const std::vector<Segment>& segments,
                                            const LineFitConfig& config) {
  std::vector<LineSegment> lines;
  lines.reserve(segments.size());
  for (const Segment& s : segments) lines.push_back(fit_weighted_line(points, s, config));
  return lines;
}

}  // namespace hallway::localizer
