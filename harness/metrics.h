// Scoring (paper section IV.A): eq 11 translation RMSE (m), eq 12 rotation RMSE (deg, differences
// wrapped to (-180, 180]), eq 13 the sum of a variant's per-pose errors over a baseline's (percent),
// time per pose (mean and median ms) and average matching rate (Table 5); and the scenario's
// expect bounds.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/run_record.h"
#include "harness/scenario.h"
#include "localizer/pose2.h"

namespace hallway::harness {

struct PoseErrors {
  std::vector<double> translation_m;  // per pose
  std::vector<double> rotation_deg;   // per pose, absolute, wrapped
};

PoseErrors pose_errors(const std::vector<localizer::Pose2>& estimate, const std::vector<localizer::Pose2>& truth);
double rmse(const std::vector<double>& errors);
double median(std::vector<double> values);
double mean(const std::vector<double>& values);

// Tracking health of a variant over its scans (localizer/tracking.h): scans whose match failed the
// gate, episodes of being lost (entries into the lost state) and scans spent lost. Means over seeds
// where several seeds ran.
struct TrackingHealth {
  double rejected_scans = 0.0;
  double lost_episodes = 0.0;
  double lost_scans = 0.0;
};
TrackingHealth tracking_health(const VariantTrack& track);

struct VariantMetrics {
  double rmse_translation_m = 0.0;  // eq 11
  double rmse_rotation_deg = 0.0;   // eq 12
  double mean_ms_per_scan = 0.0;
  double median_ms_per_scan = 0.0;
  double matching_rate = 0.0;       // mean over scans
  double long_straight_rate = 0.0;  // fraction of scans judged long straight
  TrackingHealth tracking;
  // eq 13 against the baseline ("csm"): Σ errors of this variant / Σ errors of the baseline, %.
  std::optional<double> eq13_translation_percent;
  std::optional<double> eq13_rotation_percent;
};

struct SeedMetrics {
  std::uint64_t seed = 0;
  std::size_t scans = 0;
  std::map<std::string, VariantMetrics> variants;
};

SeedMetrics score_run(const RunRecord& run, const std::string& baseline = "csm");

// Means over seeds of every figure (the design's `variants` block with several seeds).
std::map<std::string, VariantMetrics> mean_over_seeds(const std::vector<SeedMetrics>& seeds,
                                                      const std::vector<std::string>& order);

struct Check {
  std::string what;  // e.g. "csm rmse_translation_m"
  double value = 0.0;
  double bound = 0.0;
  bool passed = false;
  bool ran = true;  // false when the variant was not run (then the check is skipped)
};

std::vector<Check> check_expectations(const Expectations& expect, const std::map<std::string, VariantMetrics>& mean);

}  // namespace hallway::harness
