// Scoring of a simulated run (paper section IV.A) with the equations of trajectory_error.h: eqs
// 11-12 per variant, eq 13 against the baseline, time per pose (mean and median ms) and average
// matching rate (Table 5), tracking health. Their bounds: bounds.h.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/eval/trajectory_error.h"
#include "harness/run/run_record.h"
#include "localizer/pose2.h"

namespace hallway::harness {

// Tracking health of a variant over its scans (localizer/tracking.h): scans whose match failed the
// gate, episodes of being lost (entries into the lost state) and scans spent lost. Means over seeds
// where several seeds ran.
struct TrackingHealth {
  double rejected_scans = 0.0;
  double lost_episodes = 0.0;
  double lost_scans = 0.0;
  double relocalizations = 0.0;  // whole-map fixes (tracking.h, Recovery)
  // 1 when the run's last scan is lost (over seeds: the fraction of seeds that end lost).
  double ended_lost = 0.0;
  // A run without a start pose: time from the first scan to the first fix, s (+inf: never, which
  // metrics.json writes as null).
  std::optional<double> first_fix_s;
  // The odometry check (localizer/tracking.h): scans with the odometry suspect, entries into that
  // state, and the time of the first entry from the first scan (s; none: never suspect).
  double odometry_suspect_scans = 0.0;
  double odometry_suspect_episodes = 0.0;
  std::optional<double> first_odometry_suspect_s;
};
TrackingHealth tracking_health(const RunRecord& run, const VariantTrack& track);
// The first scan (index into the track) from which a run without a start pose is scored: the
// variant's first fix (0 when the run had a start pose, or the variant never fixed).
std::size_t first_scored_scan(const RunRecord& run, const VariantTrack& track);

// The kidnapped robot (sim/simulation.h, Kidnap), per variant over the kidnap events of a run (pooled
// over seeds by mean_over_seeds). An event lasts until the next one (or the end of the run).
//   detected: the variant reports lost, or relocalizes, within the event; detection time = that
//     scan − kidnap.
//   recovered: the estimate comes back within 0.10 m and 1 deg of the truth and stays there for
//     2 s within the event; recovery time = the start of that stretch − kidnap.
//   longest_confident_wrong_s: over the whole run, the longest stretch of scans reported as
//     tracking while more than 0.5 m or 5 deg off the truth (a confident wrong pose);
//   longest_wrong_fix_s: the same for stretches that begin with a relocalization (a fix to a
//     wrong place), so an undetected kidnap does not count here.
//   ambiguous: the whole-map search answered ambiguous within the event before its first
//     relocalization (twin places); time spent ambiguous = from that first answer to the
//     relocalization (the place told apart), or to the event's last scan without one; 0 for an
//     event not ambiguous.
struct KidnapMetrics {
  double events = 0.0, detected = 0.0, recovered = 0.0;
  double recovered_in_2s = 0.0;                 // recovered with recovery time ≤ 2 s
  std::vector<double> detection_s, recovery_s;  // per detected / recovered event
  double longest_confident_wrong_s = 0.0;
  double longest_wrong_fix_s = 0.0;
  double ambiguous_events = 0.0;
  std::vector<double> ambiguous_s;  // per event
  // Per event, in order: when it was detected and recovered (stamp, s), NaN when it was not.
  std::vector<double> event_detected_at_s, event_recovered_at_s;
  std::optional<double> median_detection_s() const;
  std::optional<double> median_recovery_s() const;
  std::optional<double> median_ambiguous_s() const;
};

struct VariantMetrics {
  double rmse_translation_m = 0.0;  // eq 11
  double rmse_rotation_deg = 0.0;   // eq 12
  double mean_ms_per_scan = 0.0;
  double median_ms_per_scan = 0.0;
  double matching_rate = 0.0;       // mean over scans
  double long_straight_rate = 0.0;  // fraction of scans judged long straight
  double startup_wall_s = 0.0;      // the variant's start (an external's start-up), apart from the time per pose
  TrackingHealth tracking;
  // Variants that report a covariance (an external of protocol 2): its NEES against the truth.
  std::optional<CovarianceConsistency> covariance;
  // Kidnap runs only: the kidnap figures, and eqs 11-12 over the scans reported as tracking.
  std::optional<KidnapMetrics> kidnap;
  std::optional<double> rmse_tracking_translation_m;
  std::optional<double> rmse_tracking_rotation_deg;
  // eq 13 against the baseline ("csm"): Σ errors of this variant / Σ errors of the baseline, %.
  std::optional<double> eq13_translation_percent;
  std::optional<double> eq13_rotation_percent;
};

struct SeedMetrics {
  std::uint64_t seed = 0;
  std::size_t scans = 0;
  std::map<std::string, VariantMetrics> variants;
};

// What every source has, truth or not: per variant time per pose, matching rate, long-straight
// rate and tracking health (a replay's per-scan figures).
SeedMetrics score_scans(const RunRecord& run);
// A simulated run: score_scans, then eqs 11-13 against run.truth (one pose per scan: a variant
// whose scans and the truth differ in number is std::invalid_argument, never truncated) and the
// kidnap figures.
SeedMetrics score_run(const RunRecord& run, const std::string& baseline = "csm");
// The kidnap figures of one variant of a run with kidnaps (run.kidnap_times_s, run.truth).
KidnapMetrics kidnap_metrics(const RunRecord& run, const VariantTrack& track);

// Means over seeds of every figure (the design's `variants` block with several seeds).
std::map<std::string, VariantMetrics> mean_over_seeds(const std::vector<SeedMetrics>& seeds,
                                                      const std::vector<std::string>& order);

}  // namespace hallway::harness
