// The paper's error equations, one home for runs, replays, figures and benches (section IV.A):
// eq 11 translation error |p.xy − g.xy| (m) and eq 12 rotation error |wrap(p.θ − g.θ)| (deg, wrapped to
// (-180, 180]) per pose, their RMSE, and eq 13, a variant's summed errors over a baseline's (percent).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "localizer/pose2.h"

namespace hallway::harness {

struct PoseErrors {
  std::vector<double> translation_m;  // per pose
  std::vector<double> rotation_deg;   // per pose, absolute, wrapped
};

// Eqs 11-12 per pose: pose i against reference i, in the frame both are given in (no alignment).
// Throws std::invalid_argument when the lists differ in length (never truncates).
PoseErrors pose_errors(const std::vector<localizer::Pose2>& estimate, const std::vector<localizer::Pose2>& truth);
double rmse(const std::vector<double>& errors);
double median(std::vector<double> values);
double mean(const std::vector<double>& values);

// Eq 13: a variant's per-pose errors summed, over the baseline's summed over the same poses (percent);
// nullopt where the baseline's sum is 0. Runs and replays both score with it.
struct Eq13Percent {
  std::optional<double> translation, rotation;
};
Eq13Percent eq13_percent(const PoseErrors& variant, const PoseErrors& baseline);

// Whether a variant's reported covariance (localizer::Estimate::covariance) is honest: the normalised
// estimation error squared NEES = eᵀ Σ⁻¹ e per pose, e = estimate − truth in x, y (m) and the wrapped
// θ (rad), whose mean is 3 (the state's dimension) for a consistent estimator, above 3 for one
// that is over-confident (Bar-Shalom, Li and Kirubarajan, Estimation with Applications to Tracking
// and Navigation, 2001, sec. 5.4.2). Not a paper equation: the paper's CSM reports no covariance.
struct CovarianceConsistency {
  std::size_t poses = 0;  // poses with an invertible covariance, scored
  double nees_mean = 0.0;
};
// Over the poses whose covariance is given (estimate i against truth i); a singular covariance is
// skipped. nullopt when no pose has one.
std::optional<CovarianceConsistency> covariance_consistency(
    const std::vector<localizer::Pose2>& estimate, const std::vector<std::optional<Eigen::Matrix3d>>& covariance,
    const std::vector<localizer::Pose2>& truth);

}  // namespace hallway::harness
