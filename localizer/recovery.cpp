// Recovery (tracking.h): a lost variant's whole-map search and the challenge of a tracking one.
#include <algorithm>

#include "localizer/global_localization.h"
#include "localizer/tracking.h"

namespace hallway::localizer {

bool Recovery::step(const LaserScan& scan, const Pose2& odom, Tracker& tracker) {
  ambiguous_ = false;
  if (global_ == nullptr || !config_.enabled) return false;
  scans_.push_back(scan);
  odom_.push_back(odom);
  doubted_.push_back(tracker.odometry_suspect() ? 1 : 0);
  if (int(scans_.size()) > config_.history_scans + 1) {
    scans_.erase(scans_.begin());
    odom_.erase(odom_.begin());
    doubted_.erase(doubted_.begin());
  }
  return tracker.lost() ? search_while_lost(odom, tracker) : challenge(odom, tracker);
}

GlobalResult Recovery::search() {
  // The trusted history: the scans after the last one that arrived with the odometry suspect (the
  // current scan always; alone when it arrived so).
  std::size_t first = 0;
  for (std::size_t i = 0; i < scans_.size(); ++i)
    if (doubted_[i]) first = std::min(i + 1, scans_.size() - 1);
  std::vector<const LaserScan*> scans;
  const std::vector<Pose2> odom(odom_.begin() + std::ptrdiff_t(first), odom_.end());
  for (std::size_t i = first; i < scans_.size(); ++i) scans.push_back(&scans_[i]);
  GlobalResult g = global_->locate(query_cloud(scans, odom, scans.size() - 1), &scans_.back());
  ambiguous_ = g.verdict == GlobalVerdict::kAmbiguous;
  return g;
}

void Recovery::relocalize(const Pose2& pose, const Pose2& odom, Tracker& tracker) {
  const double st = config_.fix_translation_sigma_m, sr = config_.fix_rotation_sigma_rad;
  tracker.relocalize(pose, odom, Eigen::Vector3d(st * st, st * st, sr * sr).asDiagonal());
  ++relocalizations_;
}

// The challenge while tracking: a found fix far from the prediction, confirmed by the next check
// through the odometry, means the belief is a confident wrong pose (a kidnapping).
bool Recovery::challenge(const Pose2& odom, Tracker& tracker) {
  lost_scans_ = 0;
  if (config_.check_every_scans <= 0 || ++tracking_scans_ % config_.check_every_scans != 0) return false;
  const GlobalResult g = search();
  const Pose2 predicted = tracker.prediction_at(odom);
  const bool distinct = g.verdict == GlobalVerdict::kFound &&
                        !within(g.pose, predicted, global_->config().distinct_m, global_->config().distinct_rad);
  // ... and that explains this scan clearly better than the tracked pose does (a twin place, or
  // a coarse lattice that missed the tracked peak, must not move a variant that tracks well).
  const bool better =
      distinct && global_->clearly_better(g.refined_score, global_->refined_score_at(scans_.back(), predicted),
                                          double(g.decision_points));
  if (!better) {
    has_challenger_ = false;
    return false;
  }
  const Pose2 expected = challenger_ * between(challenger_odom_, odom);
  const bool confirmed = has_challenger_ && within(g.pose, expected, config_.confirm_m, config_.confirm_rad);
  challenger_ = g.pose;
  challenger_odom_ = odom;
  has_challenger_ = !confirmed;
  if (!confirmed) return false;
  relocalize(g.pose, odom, tracker);
  return true;
}

// While lost: one whole-map search every every_scans scans; a found verdict re-initialises.
bool Recovery::search_while_lost(const Pose2& odom, Tracker& tracker) {
  has_challenger_ = false;
  tracking_scans_ = 0;
  if (lost_scans_++ % std::max(1, config_.every_scans) != 0) return false;
  const GlobalResult g = search();
  if (g.verdict != GlobalVerdict::kFound) {
    has_candidate_ = false;
    return false;
  }
  // A variant that was tracking (it has a pose to lose) takes a fix only when the next search
  // confirms it through the odometry: one confidently wrong verdict (a short scan that fits many
  // places) must not move it across the building. A variant started without a pose takes the
  // first fix, as before.
  if (!tracker.unknown() && config_.confirm_lost_fixes) {
    const Pose2 expected = candidate_ * between(candidate_odom_, odom);
    const bool confirmed = has_candidate_ && within(g.pose, expected, config_.confirm_m, config_.confirm_rad);
    candidate_ = g.pose;
    candidate_odom_ = odom;
    has_candidate_ = !confirmed;
    if (!confirmed) {
      lost_scans_ = 1;  // the confirming search comes every_scans later
      return false;
    }
  }
  relocalize(g.pose, odom, tracker);
  lost_scans_ = 0;
  return true;
}

void Recovery::clear() {
  has_candidate_ = false;
  scans_.clear();
  odom_.clear();
  doubted_.clear();
  lost_scans_ = 0;
  tracking_scans_ = 0;
  has_challenger_ = false;
  relocalizations_ = 0;
  ambiguous_ = false;
}

}  // namespace hallway::localizer
