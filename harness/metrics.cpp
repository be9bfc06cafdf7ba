#include "harness/metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hallway::harness {

PoseErrors pose_errors(const std::vector<localizer::Pose2>& estimate, const std::vector<localizer::Pose2>& truth) {
  PoseErrors e;
  const std::size_t n = std::min(estimate.size(), truth.size());
  for (std::size_t i = 0; i < n; ++i) {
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

namespace {

std::vector<localizer::Pose2> poses_of(const VariantTrack& track) {
  std::vector<localizer::Pose2> poses;
  for (const auto& s : track.scans) poses.push_back(s.estimate.pose);
  return poses;
}

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

}  // namespace

TrackingHealth tracking_health(const VariantTrack& track) {
  TrackingHealth h;
  bool was_lost = false;
  for (const auto& s : track.scans) {
    const bool lost = s.estimate.state == localizer::TrackState::kLost;
    h.rejected_scans += s.estimate.state == localizer::TrackState::kRejected ? 1.0 : 0.0;
    h.lost_scans += lost ? 1.0 : 0.0;
    h.lost_episodes += lost && !was_lost ? 1.0 : 0.0;
    was_lost = lost;
  }
  return h;
}

SeedMetrics score_run(const RunRecord& run, const std::string& baseline) {
  SeedMetrics out;
  out.seed = run.seed;
  out.scans = run.stamps_s.size();
  std::map<std::string, PoseErrors> errors;
  for (const auto& track : run.variants) {
    VariantMetrics m;
    const PoseErrors e = pose_errors(poses_of(track), run.truth);
    m.rmse_translation_m = rmse(e.translation_m);
    m.rmse_rotation_deg = rmse(e.rotation_deg);
    std::vector<double> ms, rate;
    std::size_t straight = 0;
    for (const auto& s : track.scans) {
      ms.push_back(s.ms);
      rate.push_back(s.matching_rate);
      straight += s.estimate.long_straight ? 1 : 0;
    }
    m.mean_ms_per_scan = mean(ms);
    m.median_ms_per_scan = median(ms);
    m.matching_rate = mean(rate);
    m.long_straight_rate = track.scans.empty() ? 0.0 : double(straight) / double(track.scans.size());
    m.tracking = tracking_health(track);
    errors[track.name] = e;
    out.variants[track.name] = m;
  }
  if (const auto base = errors.find(baseline); base != errors.end()) {
    const double bt = sum(base->second.translation_m), br = sum(base->second.rotation_deg);
    for (auto& [name, m] : out.variants) {
      if (bt > 0.0) m.eq13_translation_percent = 100.0 * sum(errors[name].translation_m) / bt;
      if (br > 0.0) m.eq13_rotation_percent = 100.0 * sum(errors[name].rotation_deg) / br;
    }
  }
  return out;
}

std::map<std::string, VariantMetrics> mean_over_seeds(const std::vector<SeedMetrics>& seeds,
                                                      const std::vector<std::string>& order) {
  std::map<std::string, VariantMetrics> out;
  for (const auto& name : order) {
    VariantMetrics m;
    std::vector<double> t13, r13;
    double n = 0.0;
    for (const auto& s : seeds) {
      const auto it = s.variants.find(name);
      if (it == s.variants.end()) continue;
      const VariantMetrics& v = it->second;
      m.rmse_translation_m += v.rmse_translation_m;
      m.rmse_rotation_deg += v.rmse_rotation_deg;
      m.mean_ms_per_scan += v.mean_ms_per_scan;
      m.median_ms_per_scan += v.median_ms_per_scan;
      m.matching_rate += v.matching_rate;
      m.long_straight_rate += v.long_straight_rate;
      m.tracking.rejected_scans += v.tracking.rejected_scans;
      m.tracking.lost_episodes += v.tracking.lost_episodes;
      m.tracking.lost_scans += v.tracking.lost_scans;
      if (v.eq13_translation_percent) t13.push_back(*v.eq13_translation_percent);
      if (v.eq13_rotation_percent) r13.push_back(*v.eq13_rotation_percent);
      n += 1.0;
    }
    if (n == 0.0) continue;
    m.rmse_translation_m /= n;
    m.rmse_rotation_deg /= n;
    m.mean_ms_per_scan /= n;
    m.median_ms_per_scan /= n;
    m.matching_rate /= n;
    m.long_straight_rate /= n;
    m.tracking.rejected_scans /= n;
    m.tracking.lost_episodes /= n;
    m.tracking.lost_scans /= n;
    if (!t13.empty()) m.eq13_translation_percent = mean(t13);
    if (!r13.empty()) m.eq13_rotation_percent = mean(r13);
    out[name] = m;
  }
  return out;
}

std::vector<Check> check_expectations(const Expectations& expect,
                                      const std::map<std::string, VariantMetrics>& mean_metrics) {
  std::vector<Check> checks;
  auto add = [&](const std::string& what, bool ran, double value, double bound) {
    checks.push_back({what, value, bound, !ran || value <= bound, ran});
  };
  for (const auto& b : expect.variants) {
    const auto it = mean_metrics.find(b.variant);
    const bool ran = it != mean_metrics.end();
    if (b.max_rmse_translation_m)
      add(b.variant + " rmse_translation_m", ran, ran ? it->second.rmse_translation_m : 0.0, *b.max_rmse_translation_m);
    if (b.max_rmse_rotation_deg)
      add(b.variant + " rmse_rotation_deg", ran, ran ? it->second.rmse_rotation_deg : 0.0, *b.max_rmse_rotation_deg);
  }
  for (const auto& r : expect.ratios) {
    const auto a = mean_metrics.find(r.variant), b = mean_metrics.find(r.over);
    const bool ran = a != mean_metrics.end() && b != mean_metrics.end();
    auto ratio = [](double x, double y) { return y > 0.0 ? x / y : (x > 0.0 ? INFINITY : 0.0); };
    if (r.max_translation)
      add(r.variant + "/" + r.over + " rmse_translation ratio", ran,
          ran ? ratio(a->second.rmse_translation_m, b->second.rmse_translation_m) : 0.0, *r.max_translation);
    if (r.max_rotation)
      add(r.variant + "/" + r.over + " rmse_rotation ratio", ran,
          ran ? ratio(a->second.rmse_rotation_deg, b->second.rmse_rotation_deg) : 0.0, *r.max_rotation);
  }
  return checks;
}

}  // namespace hallway::harness
