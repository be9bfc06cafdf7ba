#include "harness/eval/metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace hallway::harness {

namespace {

std::vector<localizer::Pose2> poses_of(const VariantTrack& track) {
  std::vector<localizer::Pose2> poses;
  for (const auto& s : track.scans) poses.push_back(s.estimate.pose);
  return poses;
}

}  // namespace

std::size_t first_scored_scan(const RunRecord& run, const VariantTrack& track) {
  if (!run.unknown_start) return 0;
  for (std::size_t i = 0; i < track.scans.size(); ++i)
    if (track.scans[i].estimate.relocalized) return i;
  return 0;
}

TrackingHealth tracking_health(const RunRecord& run, const VariantTrack& track) {
  TrackingHealth h;
  bool was_lost = false, was_suspect = false;
  for (std::size_t i = 0; i < track.scans.size(); ++i) {
    const ScanRecord& s = track.scans[i];
    if (s.estimate.relocalized) {
      h.relocalizations += 1.0;
      if (run.unknown_start && !h.first_fix_s && i < run.stamps_s.size())
        h.first_fix_s = run.stamps_s[i] - run.stamps_s.front();
    }
    const bool lost = s.estimate.state == localizer::TrackState::kLost;
    h.rejected_scans += s.estimate.state == localizer::TrackState::kRejected ? 1.0 : 0.0;
    h.lost_scans += lost ? 1.0 : 0.0;
    h.lost_episodes += lost && !was_lost ? 1.0 : 0.0;
    was_lost = lost;
    const bool suspect = s.estimate.odometry_suspect;
    h.odometry_suspect_scans += suspect ? 1.0 : 0.0;
    h.odometry_suspect_episodes += suspect && !was_suspect ? 1.0 : 0.0;
    if (suspect && !was_suspect && !h.first_odometry_suspect_s && i < run.stamps_s.size())
      h.first_odometry_suspect_s = run.stamps_s[i] - run.stamps_s.front();
    was_suspect = suspect;
  }
  h.ended_lost = was_lost ? 1.0 : 0.0;
  if (run.unknown_start && !h.first_fix_s) h.first_fix_s = INFINITY;  // never fixed: fails any bound
  return h;
}

std::optional<double> KidnapMetrics::median_detection_s() const {
  return detection_s.empty() ? std::nullopt : std::optional<double>(median(detection_s));
}
std::optional<double> KidnapMetrics::median_recovery_s() const {
  return recovery_s.empty() ? std::nullopt : std::optional<double>(median(recovery_s));
}
std::optional<double> KidnapMetrics::median_ambiguous_s() const {
  return ambiguous_s.empty() ? std::nullopt : std::optional<double>(median(ambiguous_s));
}

namespace {

bool close_to(const localizer::Pose2& a, const localizer::Pose2& b, double m, double deg) {
  return localizer::within(a, b, m, localizer::deg_to_rad(deg));
}

constexpr double kHoldS = 2.0;  // a recovery holds the pose this long

// Kidnap e's event lasts from its time to the next kidnap's (or for ever).
double event_end_s(const RunRecord& run, std::size_t e) {
  return e + 1 < run.kidnap_times_s.size() ? run.kidnap_times_s[e + 1] : INFINITY;
}

// Kidnap e (from its time to the next's): when the variant noticed (lost, or relocalized) and when
// it was back within 0.1 m and 1 deg for kHoldS.
void score_kidnap(const RunRecord& run, const VariantTrack& track, std::size_t e, KidnapMetrics& k) {
  const double t0 = run.kidnap_times_s[e];
  const double t1 = event_end_s(run, e);
  k.events += 1.0;
  k.event_detected_at_s.push_back(NAN);
  k.event_recovered_at_s.push_back(NAN);
  bool detected = false;
  double close_since = -1.0;  // start of the current close stretch; < 0: none
  for (std::size_t i = 0; i < track.scans.size(); ++i) {
    const double t = run.stamps_s[i];
    if (t < t0 || t >= t1) continue;
    const localizer::Estimate& est = track.scans[i].estimate;
    if (!detected && (est.state == localizer::TrackState::kLost || est.relocalized)) {
      detected = true;
      k.detected += 1.0;
      k.detection_s.push_back(t - t0);
      k.event_detected_at_s.back() = t;
    }
    if (!close_to(est.pose, run.truth[i], 0.10, 1.0)) {
      close_since = -1.0;
      continue;
    }
    if (close_since < 0.0) close_since = t;
    if (t - close_since >= kHoldS) {
      k.recovered += 1.0;
      k.recovery_s.push_back(close_since - t0);
      k.recovered_in_2s += close_since - t0 <= kHoldS ? 1.0 : 0.0;
      k.event_recovered_at_s.back() = close_since;
      return;
    }
  }
}

// Kidnap e's time spent ambiguous (metrics.h): from the search's first ambiguous answer in the
// event to the event's first relocalization, or to its last scan without one. Answers after the
// fix (the challenge of a variant tracking in one of twin corridors) are not the kidnap's.
void score_ambiguous(const RunRecord& run, const VariantTrack& track, std::size_t e, KidnapMetrics& k) {
  const double t0 = run.kidnap_times_s[e];
  const double t1 = event_end_s(run, e);
  double since = -1.0, last = t0;  // the first ambiguous answer (< 0: none yet); the event's last scan
  for (std::size_t i = 0; i < track.scans.size(); ++i) {
    const double t = run.stamps_s[i];
    if (t < t0 || t >= t1) continue;
    last = t;
    const localizer::Estimate& est = track.scans[i].estimate;
    if (since < 0.0 && est.ambiguous) since = t;
    if (est.relocalized) {
      k.ambiguous_events += since >= 0.0 ? 1.0 : 0.0;
      k.ambiguous_s.push_back(since >= 0.0 ? t - since : 0.0);
      return;
    }
  }
  k.ambiguous_events += since >= 0.0 ? 1.0 : 0.0;
  k.ambiguous_s.push_back(since >= 0.0 ? last - since : 0.0);
}

// The longest stretches of a confident wrong pose (tracking, but 0.5 m or 5 deg off), over the run
// and among those a relocalization began.
void score_confident_wrong(const RunRecord& run, const VariantTrack& track, KidnapMetrics& k) {
  double wrong_since = -1.0;
  bool from_fix = false;  // the current wrong stretch began with a relocalization
  for (std::size_t i = 0; i < track.scans.size(); ++i) {
    const localizer::Estimate& est = track.scans[i].estimate;
    const bool wrong = localizer::is_tracking(est.state) && !close_to(est.pose, run.truth[i], 0.5, 5.0);
    if (!wrong) {
      wrong_since = -1.0;
      continue;
    }
    if (wrong_since < 0.0) {
      wrong_since = run.stamps_s[i];
      from_fix = est.relocalized;
    }
    k.longest_confident_wrong_s = std::max(k.longest_confident_wrong_s, run.stamps_s[i] - wrong_since);
    if (from_fix) k.longest_wrong_fix_s = std::max(k.longest_wrong_fix_s, run.stamps_s[i] - wrong_since);
  }
}

}  // namespace

KidnapMetrics kidnap_metrics(const RunRecord& run, const VariantTrack& track) {
  KidnapMetrics k;
  const std::size_t n = track.scans.size();
  if (run.truth.size() != n || run.stamps_s.size() != n)
    throw std::invalid_argument("kidnap_metrics: " + track.name + " has " + std::to_string(n) + " scans, the run " +
                                std::to_string(run.truth.size()) + " true poses and " +
                                std::to_string(run.stamps_s.size()) + " stamps");
  for (std::size_t e = 0; e < run.kidnap_times_s.size(); ++e) {
    score_kidnap(run, track, e, k);
    score_ambiguous(run, track, e, k);
  }
  score_confident_wrong(run, track, k);
  return k;
}

SeedMetrics score_scans(const RunRecord& run) {
  SeedMetrics out;
  out.seed = run.seed;
  out.scans = run.stamps_s.size();
  for (const auto& track : run.variants) {
    VariantMetrics m;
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
    m.startup_wall_s = track.startup_wall_s;
    m.tracking = tracking_health(run, track);
    out.variants[track.name] = m;
  }
  return out;
}

SeedMetrics score_run(const RunRecord& run, const std::string& baseline) {
  SeedMetrics out = score_scans(run);
  std::map<std::string, PoseErrors> errors;
  for (const auto& track : run.variants) {
    VariantMetrics& m = out.variants.at(track.name);
    // Without a start pose a variant is scored from its first fix on (metrics.h).
    const std::size_t from = std::min(first_scored_scan(run, track), run.truth.size());
    const std::vector<localizer::Pose2> poses = poses_of(track);
    const PoseErrors e = pose_errors(
        std::vector<localizer::Pose2>(poses.begin() + std::ptrdiff_t(std::min(from, poses.size())), poses.end()),
        std::vector<localizer::Pose2>(run.truth.begin() + std::ptrdiff_t(from), run.truth.end()));
    m.rmse_translation_m = rmse(e.translation_m);
    m.rmse_rotation_deg = rmse(e.rotation_deg);
    std::vector<std::optional<Eigen::Matrix3d>> covariance;
    for (std::size_t i = std::min(from, poses.size()); i < track.scans.size(); ++i)
      covariance.push_back(track.scans[i].estimate.covariance);
    if (covariance.size() + std::min(from, poses.size()) == run.truth.size())
      m.covariance = covariance_consistency(
          std::vector<localizer::Pose2>(poses.begin() + std::ptrdiff_t(std::min(from, poses.size())), poses.end()),
          covariance, std::vector<localizer::Pose2>(run.truth.begin() + std::ptrdiff_t(from), run.truth.end()));
    if (!run.kidnap_times_s.empty()) {
      m.kidnap = kidnap_metrics(run, track);
      std::vector<localizer::Pose2> tracked, truth;
      for (std::size_t i = 0; i < track.scans.size(); ++i) {
        if (!localizer::is_tracking(track.scans[i].estimate.state)) continue;
        tracked.push_back(track.scans[i].estimate.pose);
        truth.push_back(run.truth[i]);
      }
      const PoseErrors te = pose_errors(tracked, truth);
      m.rmse_tracking_translation_m = rmse(te.translation_m);
      m.rmse_tracking_rotation_deg = rmse(te.rotation_deg);
    }
    errors[track.name] = e;
  }
  if (const auto base = errors.find(baseline); base != errors.end()) {
    for (auto& [name, m] : out.variants) {
      const Eq13Percent p = eq13_percent(errors[name], base->second);
      m.eq13_translation_percent = p.translation;
      m.eq13_rotation_percent = p.rotation;
    }
  }
  return out;
}

namespace {

// The figures averaged over seeds: v added to the sum m (divided by the seeds in divide_figures).
void add_figures(const VariantMetrics& v, VariantMetrics& m) {
  m.rmse_translation_m += v.rmse_translation_m;
  m.rmse_rotation_deg += v.rmse_rotation_deg;
  m.mean_ms_per_scan += v.mean_ms_per_scan;
  m.median_ms_per_scan += v.median_ms_per_scan;
  m.matching_rate += v.matching_rate;
  m.long_straight_rate += v.long_straight_rate;
  m.startup_wall_s += v.startup_wall_s;
  if (v.covariance) {  // pooled: poses summed, NEES weighted by them
    if (!m.covariance) m.covariance = CovarianceConsistency{};
    m.covariance->nees_mean += v.covariance->nees_mean * double(v.covariance->poses);
    m.covariance->poses += v.covariance->poses;
  }
  m.tracking.rejected_scans += v.tracking.rejected_scans;
  m.tracking.lost_episodes += v.tracking.lost_episodes;
  m.tracking.lost_scans += v.tracking.lost_scans;
  m.tracking.relocalizations += v.tracking.relocalizations;
  m.tracking.ended_lost += v.tracking.ended_lost;
  m.tracking.odometry_suspect_scans += v.tracking.odometry_suspect_scans;
  m.tracking.odometry_suspect_episodes += v.tracking.odometry_suspect_episodes;
}

void divide_figures(double n, VariantMetrics& m) {
  m.rmse_translation_m /= n;
  m.rmse_rotation_deg /= n;
  m.mean_ms_per_scan /= n;
  m.median_ms_per_scan /= n;
  m.matching_rate /= n;
  m.long_straight_rate /= n;
  m.startup_wall_s /= n;
  if (m.covariance && m.covariance->poses) m.covariance->nees_mean /= double(m.covariance->poses);
  m.tracking.rejected_scans /= n;
  m.tracking.lost_episodes /= n;
  m.tracking.odometry_suspect_scans /= n;
  m.tracking.odometry_suspect_episodes /= n;
  m.tracking.lost_scans /= n;
  m.tracking.relocalizations /= n;
  m.tracking.ended_lost /= n;
}

// One seed's kidnap figures pooled into k: counts summed, times concatenated, longest the max.
void pool_kidnap(const KidnapMetrics& v, KidnapMetrics& k) {
  k.events += v.events;
  k.detected += v.detected;
  k.recovered += v.recovered;
  k.recovered_in_2s += v.recovered_in_2s;
  k.detection_s.insert(k.detection_s.end(), v.detection_s.begin(), v.detection_s.end());
  k.recovery_s.insert(k.recovery_s.end(), v.recovery_s.begin(), v.recovery_s.end());
  k.longest_confident_wrong_s = std::max(k.longest_confident_wrong_s, v.longest_confident_wrong_s);
  k.longest_wrong_fix_s = std::max(k.longest_wrong_fix_s, v.longest_wrong_fix_s);
  k.ambiguous_events += v.ambiguous_events;
  k.ambiguous_s.insert(k.ambiguous_s.end(), v.ambiguous_s.begin(), v.ambiguous_s.end());
}

// The mean over the seeds that ran the variant (none: nullopt); optional figures are means over
// the seeds that have them.
std::optional<VariantMetrics> mean_of_variant(const std::vector<SeedMetrics>& seeds, const std::string& name) {
  VariantMetrics m;
  std::vector<double> t13, r13, fixes, tracking_t, tracking_r;
  double n = 0.0;
  for (const auto& s : seeds) {
    const auto it = s.variants.find(name);
    if (it == s.variants.end()) continue;
    const VariantMetrics& v = it->second;
    add_figures(v, m);
    if (v.kidnap) {
      if (!m.kidnap) m.kidnap = KidnapMetrics{};
      pool_kidnap(*v.kidnap, *m.kidnap);
      tracking_t.push_back(v.rmse_tracking_translation_m.value_or(0.0));
      tracking_r.push_back(v.rmse_tracking_rotation_deg.value_or(0.0));
    }
    if (v.tracking.first_fix_s) fixes.push_back(*v.tracking.first_fix_s);
    if (v.eq13_translation_percent) t13.push_back(*v.eq13_translation_percent);
    if (v.eq13_rotation_percent) r13.push_back(*v.eq13_rotation_percent);
    n += 1.0;
  }
  if (n == 0.0) return std::nullopt;
  divide_figures(n, m);
  if (!fixes.empty()) m.tracking.first_fix_s = mean(fixes);
  if (!tracking_t.empty()) {
    m.rmse_tracking_translation_m = mean(tracking_t);
    m.rmse_tracking_rotation_deg = mean(tracking_r);
  }
  if (!t13.empty()) m.eq13_translation_percent = mean(t13);
  if (!r13.empty()) m.eq13_rotation_percent = mean(r13);
  return m;
}

}  // namespace

std::map<std::string, VariantMetrics> mean_over_seeds(const std::vector<SeedMetrics>& seeds,
                                                      const std::vector<std::string>& order) {
  std::map<std::string, VariantMetrics> out;
  for (const auto& name : order)
    if (std::optional<VariantMetrics> m = mean_of_variant(seeds, name)) out[name] = std::move(*m);
  return out;
}

}  // namespace hallway::harness
