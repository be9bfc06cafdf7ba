#include "localizer/tracking.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hallway::localizer {

const char* track_state_name(TrackState state) {
  switch (state) {
    case TrackState::kTracking:
      return "tracking";
    case TrackState::kOdometrySuspect:
      return "odometry_suspect";
    case TrackState::kRejected:
      return "rejected";
    case TrackState::kLost:
      return "lost";
  }
  return "tracking";
}

double max_translation_sigma(const Eigen::Matrix3d& covariance) {
  const Eigen::Matrix2d c = 0.5 * (covariance.topLeftCorner<2, 2>() + covariance.topLeftCorner<2, 2>().transpose());
  return std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(c).eigenvalues()(1)));
}

GateVerdict gate_match(const MatchEvidence& match, const GaussianPose& predicted, bool lost, const GateConfig& config) {
  GateVerdict v;
  const double margin = lost ? config.found_margin : 0.0;
  if (!match.ok || !match.covariance.allFinite()) {
    v.reason = "no match";
    return v;
  }
  const Eigen::Vector3d nu(match.pose.x - predicted.pose.x, match.pose.y - predicted.pose.y,
                           wrap_angle(match.pose.theta - predicted.pose.theta));
  const Eigen::Matrix3d S = predicted.covariance + match.covariance;
  v.mahalanobis = std::sqrt(std::max(0.0, nu.dot(S.inverse() * nu)));
  if (match.score < config.min_score + margin) {
    v.reason = "score";
  } else if (match.matching_rate < config.min_matching_rate + margin) {
    v.reason = "matching rate";
  } else if (match.spread_matters &&
             max_translation_sigma(match.covariance) >
                 (lost ? std::min(config.max_translation_sigma_m, 0.8 * config.lost_translation_sigma_m)
                       : config.max_translation_sigma_m)) {
    // A candidate must leave room below the lost bound, or the next prediction is lost again.
    v.reason = "spread";
  } else if (!lost && !(v.mahalanobis <= config.max_mahalanobis)) {
    v.reason = "jump";
  } else {
    v.accepted = true;
  }
  return v;
}

void Tracker::reset(const Pose2& T_map_base, const Pose2& odom, const Eigen::Matrix3d& covariance) {
  belief_ = {T_map_base, covariance};
  predicted_ = nominal_ = belief_;
  odom_ = odom;
  state_ = TrackState::kTracking;
  consecutive_rejections_ = 0;
  candidate_hits_ = 0;
  phase_ = Phase::kIdle;
  suspect_ = false;
  history_ = 0;
  agreeing_ = 0;
  rate_norm_ = std::numeric_limits<double>::quiet_NaN();
  reach_.reset();
}

void Tracker::require(Phase phase, const char* call) const {
  if (phase_ != phase)
    throw std::logic_error(std::string("Tracker::") + call +
                           " called out of order (per scan: predict, match_options, gate, then accept or reject)");
}

void Tracker::reset_unknown(const Pose2& odom) {
  reset(Pose2{}, odom, Eigen::Vector3d(1e6, 1e6, 10.0).asDiagonal());
  state_ = TrackState::kLost;
  unknown_ = true;
}

void Tracker::relocalize(const Pose2& pose, const Pose2& odom, const Eigen::Matrix3d& covariance) {
  reset(pose, odom, covariance);
  unknown_ = false;
}

namespace {
bool finite(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }
}  // namespace

// A non-finite odometry reading (a corrupt log line) must not poison the belief for good: it is
// taken as no motion, and the next finite reading is the increment's start.
Pose2 Tracker::increment_to(const Pose2& odom) const {
  const Pose2 u = finite(odom) ? between(odom_, odom) : Pose2{};
  return finite(u) ? u : Pose2{};
}

Pose2 Tracker::prediction_at(const Pose2& odom) const { return belief_.pose * increment_to(odom); }

void ReachCheck::reset() { stamp_s_ = period_s_ = std::numeric_limits<double>::quiet_NaN(); }

void ReachCheck::saw(double stamp_s) {
  if (std::isfinite(stamp_s)) stamp_s_ = stamp_s;
}

bool ReachCheck::out_of_reach(const Pose2& increment, double stamp_s) {
  if (!std::isfinite(stamp_s) || !std::isfinite(stamp_s_)) return false;
  const double step = stamp_s - stamp_s_;
  if (step > 0.0) period_s_ = std::isfinite(period_s_) ? 0.95 * period_s_ + 0.05 * step : step;
  if (!std::isfinite(period_s_)) return false;
  const double dt = std::max(step, period_s_);
  return std::hypot(increment.x, increment.y) > config_.max_speed_mps * dt + config_.reach_floor_m ||
         std::abs(increment.theta) > config_.max_turn_rate_rad_s * dt + config_.reach_floor_rad;
}

const GaussianPose& Tracker::predict(const Pose2& odom, double stamp_s) {
  require(Phase::kIdle, "predict");
  const Pose2 u = increment_to(odom);
  // Out of reach, the increment is kept (real logs have true increments whose stamps lie) but
  // suspect: the widening below, proportional to the increment, covers it being wrong by its size.
  out_of_reach_ = check_.enabled && !lost() && reach_.out_of_reach(u, stamp_s);
  if (out_of_reach_) {
    suspect_ = true;
    agreeing_ = 0;
  }
  reach_.saw(stamp_s);
  nominal_ = propagate(belief_, u, odometry_increment_covariance(u, odometry_));
  predicted_ = nominal_;
  if (suspect_) {
    const double st = check_.sigma_per_m * std::hypot(u.x, u.y) + check_.translation_sigma_m;
    const double sr = check_.rotation_sigma_per_rad * std::abs(u.theta) + check_.rotation_sigma_rad;
    predicted_.covariance += Eigen::Vector3d(st * st, st * st, sr * sr).asDiagonal();
  }
  if (finite(odom)) odom_ = odom;
  // Lost by σ is judged on the nominal prediction: this scan's widening is a deliberate doubt about
  // the odometry, not uncertainty the belief has accumulated (what it leaves in the belief counts
  // from the next scan on).
  if (!lost() && max_translation_sigma(nominal_.covariance) > gate_.lost_translation_sigma_m) {
    state_ = TrackState::kLost;
  }
  prior_ = predicted_.covariance;
  if (lost()) {
    const double l = gate_.lost_linear_window_m, a = gate_.lost_angular_window_rad;
    prior_ += Eigen::Vector3d(l * l, l * l, a * a).asDiagonal();
  }
  phase_ = Phase::kPredicted;
  return predicted_;
}

MatchOptions Tracker::match_options() const {
  require(Phase::kPredicted, "match_options");
  MatchOptions o;
  o.prior_covariance = &prior_;
  if (lost()) {
    o.linear_window_m = gate_.lost_linear_window_m;
    o.angular_window_rad = gate_.lost_angular_window_rad;
  } else if (suspect_) {  // 0 keeps the matcher's own window; the suspect window only widens it
    o.linear_window_m = check_.linear_window_m;
    o.angular_window_rad = check_.angular_window_rad;
  }
  return o;
}

bool Tracker::wants_likelihood_match(const MatchEvidence& match) const {
  require(Phase::kPredicted, "wants_likelihood_match");
  if (!check_.enabled || lost() || !match.ok) return false;
  const double m = gate_match(match, nominal_, false, gate_).mahalanobis;
  return (m > check_.screen_mahalanobis && m <= check_.mahalanobis) ||
         fit_dropped(match.matching_rate, match.endpoints);
}

GateVerdict Tracker::gate(const MatchEvidence& match) {
  require(Phase::kPredicted, "gate");
  // Rule 3 against P⁻, which while the odometry is suspect carries the widening D.
  const GateVerdict v = gate_match(match, predicted_, lost(), gate_);
  accepted_ = v.accepted;
  // Check 2, against the nominal prediction: an accepted match that the odometry's own noise model
  // does not explain disagrees, and so does a rejected scan (it does not fit where the odometry
  // put it: a blinded lidar too, for which the wider window is harmless); a lost variant is not
  // checked.
  verdict_ = Check::kNone;
  elsewhere_ = proof_ = false;
  if (check_.enabled && !lost()) {
    if (out_of_reach_ || !v.accepted) {
      verdict_ = Check::kDisagree;
    } else {
      MatchEvidence judged = match;
      if (match.likelihood.ok) {
        judged.pose = match.likelihood.pose;
        judged.covariance = match.likelihood.covariance;
      }
      const GateVerdict nominal = gate_match(judged, nominal_, false, gate_);
      const bool fits_prediction = suspect_ && match.matching_rate_at_prediction >= 0.0 &&
                                   match.matching_rate_at_prediction >= match.matching_rate - check_.clear_rate_margin;
      const bool far = nominal.mahalanobis > check_.mahalanobis && !fits_prediction;
      const double here = match.map_matching_rate >= 0.0 ? match.map_matching_rate : match.matching_rate;
      // Elsewhere in the window the scan fits as it usually does, and clearly better than here.
      const bool fits_elsewhere =
          fit_dropped(match.matching_rate, match.endpoints) && match.likelihood.ok &&
          fits_as_usual(match.likelihood.matching_rate, match.endpoints) &&
          match.likelihood.matching_rate >= here + check_.fit_sigmas * fit_sigma(match.endpoints);
      // While suspect, a scan that fits worse than usual cannot end the suspicion.
      const bool poor = suspect_ && fit_dropped(match.matching_rate, match.endpoints);
      verdict_ = far || fits_elsewhere || poor ? Check::kDisagree : Check::kAgree;
      // A scan that fits as usual where the odometry says it cannot be is proof enough alone.
      const double judged_rate = match.likelihood.ok ? match.likelihood.matching_rate : match.matching_rate;
      proof_ = fits_elsewhere || (far && fits_as_usual(judged_rate, match.endpoints));
      if (fits_elsewhere) {
        elsewhere_ = true;
        elsewhere_match_ = {match.likelihood.pose, match.likelihood.covariance};
      }
    }
  }
  match_rate_ = match.matching_rate;
  phase_ = Phase::kGated;
  return v;
}

double Tracker::fit_sigma(int endpoints) const {
  const double n = std::max(1.0, double(endpoints)), p = std::clamp(rate_norm_, 0.0, 1.0);
  return std::max(std::sqrt(p * (1.0 - p) / n), 1.0 / n);
}

bool Tracker::fits_as_usual(double matching_rate, int endpoints) const {
  return check_.fit_sigmas > 0.0 && std::isfinite(rate_norm_) && matching_rate >= rate_norm_ - fit_sigma(endpoints);
}

bool Tracker::fit_dropped(double matching_rate, int endpoints) const {
  if (check_.fit_sigmas <= 0.0 || !std::isfinite(rate_norm_)) return false;
  return matching_rate < rate_norm_ - check_.fit_sigmas * fit_sigma(endpoints);
}

// The norm follows the agreeing matches, and a fifth as fast the rest: where the scan fits worse
// for good (clutter, glass, people), the norm comes down and the suspicion can end.
void Tracker::note_fit() {
  if (verdict_ == Check::kNone) return;
  const double gain = verdict_ == Check::kAgree ? check_.fit_norm_gain : 0.2 * check_.fit_norm_gain;
  rate_norm_ = std::isfinite(rate_norm_) ? rate_norm_ + gain * (match_rate_ - rate_norm_) : match_rate_;
}

void Tracker::note_check() {
  if (verdict_ == Check::kNone) return;
  const bool disagrees = verdict_ == Check::kDisagree;
  const unsigned mask = (1u << std::clamp(check_.window_scans, 1, 31)) - 1u;
  history_ = ((history_ << 1) | (disagrees ? 1u : 0u)) & mask;
  if (suspect_) {
    agreeing_ = disagrees ? 0 : agreeing_ + 1;
    if (agreeing_ >= check_.clear_after) {
      suspect_ = false;
      history_ = 0;
      agreeing_ = 0;
    }
  } else if (proof_ || __builtin_popcount(history_) >= check_.suspect_after) {
    suspect_ = true;
    agreeing_ = 0;
  }
}

void Tracker::accept_map(const Pose2& pose, const Eigen::Matrix3d& R) {
  if (elsewhere_) {  // the scan said where it fits: there, not where the lied-to prior held the match
    accept(elsewhere_match_);
    return;
  }
  const Eigen::Matrix3d P = (predicted_.covariance.inverse() + R.inverse()).inverse();
  accept({pose, 0.5 * (P + P.transpose())});
}

void Tracker::accept(const GaussianPose& posterior) {
  require(Phase::kGated, "accept");
  if (!accepted_) throw std::logic_error("Tracker::accept called after a gate that rejected the match");
  phase_ = Phase::kIdle;
  note_check();
  note_fit();
  if (unknown_) {  // no local candidate counts without a pose to start from: only relocalize ends it
    belief_ = predicted_;
    return;
  }
  if (lost()) {
    const Pose2 expected = candidate_ * between(candidate_odom_, odom_);
    const bool agrees =
        candidate_hits_ > 0 && within(posterior.pose, expected, gate_.found_agreement_m, gate_.found_agreement_rad);
    candidate_hits_ = agrees ? candidate_hits_ + 1 : 1;
    candidate_ = posterior.pose;
    candidate_odom_ = odom_;
    if (candidate_hits_ < gate_.found_after_scans) {
      belief_ = predicted_;
      return;
    }
  }
  belief_ = posterior;
  state_ = TrackState::kTracking;
  consecutive_rejections_ = 0;
  candidate_hits_ = 0;
}

void Tracker::reject() {
  if (phase_ == Phase::kIdle) require(Phase::kGated, "reject");
  if (phase_ == Phase::kPredicted) verdict_ = Check::kNone;  // rejected without a match
  phase_ = Phase::kIdle;
  note_check();
  candidate_hits_ = 0;
  belief_ = predicted_;
  ++consecutive_rejections_;
  if (lost()) return;
  state_ = consecutive_rejections_ >= gate_.lost_after_rejections ? TrackState::kLost : TrackState::kRejected;
}

}  // namespace hallway::localizer
