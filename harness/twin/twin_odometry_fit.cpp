// The odometry model of the twin (twin_fit.h OdometryFit): consecutive even keyframes, the log's
// raw odometry increment against the corrected one.
#include <cmath>

#include "harness/formats/errors.h"
#include "harness/twin/least_squares.h"
#include "harness/twin/twin_fit.h"

namespace hallway::harness {
namespace {

// One keyframe pair's sums; the estimate reads them summed over pairs.
struct PairStats {
  double chord_true = 0.0;     // Σ |Δxy| of the corrected increments
  double chord_error = 0.0;    // Σ (|Δxy| odometry − |Δxy| corrected)
  NormalEquations<2> heading;  // e_θ² on (turned, driven)
  // e_s² on (driven, turned), e_s² = (chord error)², and the slip's part taken out after the sum:
  // (e − k c)² = e² − 2k e c + k² c², so Σ e c and Σ c² are kept per pair as well.
  NormalEquations<2> distance;
  Eigen::Vector2d ec = Eigen::Vector2d::Zero(), cc = Eigen::Vector2d::Zero();  // Σ e c x, Σ c² x

  PairStats& operator+=(const PairStats& o) {
    chord_true += o.chord_true;
    chord_error += o.chord_error;
    heading += o.heading;
    distance += o.distance;
    ec += o.ec;
    cc += o.cc;
    return *this;
  }
};

std::vector<double> estimate_odometry(const PairStats& s) {
  const double slip = s.chord_true > 0.0 ? s.chord_error / s.chord_true : 0.0;
  const Eigen::Vector2d h = s.heading.nonnegative();
  NormalEquations<2> d = s.distance;
  d.xty += -2.0 * slip * s.ec + slip * slip * s.cc;  // Σ x (e − slip c)²
  const Eigen::Vector2d t = d.nonnegative();
  return {h(0), h(1), t(0), t(1), slip};
}

}  // namespace

OdometryFit fit_odometry(const Dataset& dataset, int bootstrap_resamples) {
  const std::vector<Keyframe> even = split_keyframes(dataset.keyframes).map;
  const auto& scans = dataset.log.scans;
  std::vector<PairStats> pairs;
  for (std::size_t k = 0; k + 1 < even.size(); ++k) {
    const std::size_t a = even[k].scan_index, b = even[k + 1].scan_index;
    if (b <= a || !scans[a].has_odom || !scans[b].has_odom) continue;
    double driven = 0.0, turned = 0.0;
    for (std::size_t i = a + 1; i <= b; ++i) {
      if (!scans[i].has_odom || !scans[i - 1].has_odom) continue;
      driven += (scans[i].odom.translation() - scans[i - 1].odom.translation()).norm();
      turned += std::abs(localizer::wrap_angle(scans[i].odom.theta - scans[i - 1].odom.theta));
    }
    const localizer::Pose2 truth = localizer::between(even[k].pose, even[k + 1].pose);
    const localizer::Pose2 odom = localizer::between(scans[a].odom, scans[b].odom);
    const double c = truth.translation().norm();
    const double e = odom.translation().norm() - c;
    const double e_theta = localizer::wrap_angle(odom.theta - truth.theta);
    PairStats p;
    p.chord_true = c;
    p.chord_error = e;
    p.heading.add(Eigen::Vector2d(turned, driven), e_theta * e_theta);
    const Eigen::Vector2d x(driven, turned);
    p.distance.add(x, e * e);
    p.ec = e * c * x;
    p.cc = c * c * x;
    pairs.push_back(p);
  }
  if (pairs.size() < 3)
    throw LogError(dataset.folder + ": the twin's odometry fit needs at least 3 pairs of even keyframes with odometry");
  const auto r = bootstrap<PairStats>(pairs, bootstrap_resamples, estimate_odometry);
  OdometryFit fit;
  fit.rot_var_per_rad = {r[0].first, r[0].second};
  fit.rot_var_per_m = {r[1].first, r[1].second};
  fit.trans_var_per_m = {r[2].first, r[2].second};
  fit.trans_var_per_rad = {r[3].first, r[3].second};
  fit.slip = {r[4].first, r[4].second};
  fit.pairs = pairs.size();
  return fit;
}

}  // namespace hallway::harness
