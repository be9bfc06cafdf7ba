#include "harness/eval/trajectory_error.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace hallway::harness {
namespace {

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

}  // namespace

PoseErrors pose_errors(const std::vector<localizer::Pose2>& estimate, const std::vector<localizer::Pose2>& truth) {
  if (estimate.size() != truth.size())
    throw std::invalid_argument("pose_errors: " + std::to_string(estimate.size()) + " estimated poses against " +
                                std::to_string(truth.size()) + " reference poses");
  PoseErrors e;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    e.translation_m.push_back(std::hypot(estimate[i].x - truth[i].x, estimate[i].y - truth[i].y));
    e.rotation_deg.push_back(
        std::abs(localizer::rad_to_deg(localizer::wrap_angle(estimate[i].theta - truth[i].theta))));
  }
  return e;
}

double rmse(const std::vector<double>& errors) {
  if (errors.empty()) return 0.0;
  double s = 0.0;
  for (double e : errors) s += e * e;
  return std::sqrt(s / double(errors.size()));
}

double mean(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  return std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(mid), values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + std::ptrdiff_t(mid)));
}

Eq13Percent eq13_percent(const PoseErrors& variant, const PoseErrors& baseline) {
  Eq13Percent p;
  const double bt = sum(baseline.translation_m), br = sum(baseline.rotation_deg);
  if (bt > 0.0) p.translation = 100.0 * sum(variant.translation_m) / bt;
  if (br > 0.0) p.rotation = 100.0 * sum(variant.rotation_deg) / br;
  return p;
}

std::optional<CovarianceConsistency> covariance_consistency(
    const std::vector<localizer::Pose2>& estimate, const std::vector<std::optional<Eigen::Matrix3d>>& covariance,
    const std::vector<localizer::Pose2>& truth) {
  if (estimate.size() != truth.size() || covariance.size() != truth.size())
    throw std::invalid_argument("covariance_consistency: " + std::to_string(estimate.size()) + " poses, " +
                                std::to_string(covariance.size()) + " covariances, " + std::to_string(truth.size()) +
                                " reference poses");
  bool any = false;
  CovarianceConsistency c;
  double sum_nees = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!covariance[i]) continue;
    any = true;
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(*covariance[i]);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || ldlt.vectorD().minCoeff() <= 0.0) continue;
    const Eigen::Vector3d e(estimate[i].x - truth[i].x, estimate[i].y - truth[i].y,
                            localizer::wrap_angle(estimate[i].theta - truth[i].theta));
    sum_nees += e.dot(ldlt.solve(e));
    ++c.poses;
  }
  if (!any) return std::nullopt;
  c.nees_mean = c.poses ? sum_nees / double(c.poses) : 0.0;
  return c;
}

}  // namespace hallway::harness
