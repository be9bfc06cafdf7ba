#include "harness/eval/relation_metric.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "harness/eval/trajectory_error.h"

namespace hallway::harness {
namespace {

using localizer::Pose2;

struct MeanStd {
  double mean = 0.0;
  double stdev = 0.0;  // population
};

MeanStd mean_std(const std::vector<double>& v) {
  if (v.empty()) return {};
  double sum = 0.0;
  for (double x : v) sum += x;
  const double mean = sum / double(v.size());
  double sq = 0.0;
  for (double x : v) sq += (x - mean) * (x - mean);
  return {mean, std::sqrt(sq / double(v.size()))};
}

std::vector<double> squared(const std::vector<double>& v) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i] * v[i];
  return out;
}

const Pose2& pose_at(const std::vector<Pose2>& poses, std::size_t i) {
  if (i >= poses.size()) {
    throw std::invalid_argument("relation refers to scan " + std::to_string(i) + " but only " +
                                std::to_string(poses.size()) + " poses are given");
  }
  return poses[i];
}

}  // namespace

RelationMetric relation_metric(const std::vector<Pose2>& poses, const std::vector<Relation>& relations) {
  RelationMetric m;
  m.count = relations.size();
  m.translation_errors_m.reserve(relations.size());
  m.rotation_errors_deg.reserve(relations.size());
  for (const Relation& r : relations) {
    const Pose2 delta = localizer::between(pose_at(poses, r.from_scan), pose_at(poses, r.to_scan));
    m.translation_errors_m.push_back(std::hypot(delta.x - r.T_from_to.x, delta.y - r.T_from_to.y));
    m.rotation_errors_deg.push_back(
        localizer::rad_to_deg(std::abs(localizer::wrap_angle(delta.theta - r.T_from_to.theta))));
  }
  const MeanStd t = mean_std(m.translation_errors_m);
  const MeanStd t2 = mean_std(squared(m.translation_errors_m));
  const MeanStd a = mean_std(m.rotation_errors_deg);
  const MeanStd a2 = mean_std(squared(m.rotation_errors_deg));
  m.translation_mean_m = t.mean;
  m.translation_std_m = t.stdev;
  m.translation_sq_mean_m2 = t2.mean;
  m.translation_sq_std_m2 = t2.stdev;
  m.rotation_mean_deg = a.mean;
  m.rotation_std_deg = a.stdev;
  m.rotation_sq_mean_deg2 = a2.mean;
  m.rotation_sq_std_deg2 = a2.stdev;
  return m;
}

ApeResult absolute_pose_error(const std::vector<Pose2>& estimate, const std::vector<Pose2>& reference) {
  // Eqs 11-12 have one home, pose_errors and rmse (metrics.h), which runs score with too.
  const PoseErrors e = pose_errors(estimate, reference);
  ApeResult r;
  r.count = estimate.size();
  r.rmse_translation_m = rmse(e.translation_m);  // eq 11
  r.rmse_rotation_deg = rmse(e.rotation_deg);    // eq 12
  for (const double t : e.translation_m) r.max_translation_m = std::max(r.max_translation_m, t);
  return r;
}

}  // namespace hallway::harness
