#include "sim/path_tracker.h"

#include <algorithm>
#include <cmath>

namespace hallway::sim {

PathTracker::PathTracker(std::vector<Eigen::Vector2d> waypoints, const TrackerDef& def)
    : waypoints_(std::move(waypoints)), def_(def) {}

PathTracker::PathTracker(std::vector<VelocityCommand> commands) : commands_(std::move(commands)) {}

PathTracker::PathTracker(std::vector<TimedPose> trajectory, const TrackerDef& def)
    : trajectory_(std::move(trajectory)), def_(def) {}

namespace {

// The index k of the segment [k, k + 1] that holds t (clamped to the first and the last).
std::size_t segment_at(const std::vector<TimedPose>& trajectory, double t_s) {
  const auto it = std::upper_bound(trajectory.begin(), trajectory.end(), t_s,
                                   [](double t, const TimedPose& p) { return t < p.t_s; });
  const std::size_t after = std::size_t(it - trajectory.begin());
  return std::min(after == 0 ? 0 : after - 1, trajectory.size() - 2);
}

}  // namespace

localizer::Pose2 PathTracker::reference(double t_s) const {
  if (trajectory_.empty()) return {};
  if (trajectory_.size() == 1 || t_s >= trajectory_.back().t_s) return trajectory_.back().pose;
  const std::size_t k = segment_at(trajectory_, t_s);
  const TimedPose& a = trajectory_[k];
  const TimedPose& b = trajectory_[k + 1];
  const double f = std::clamp((t_s - a.t_s) / (b.t_s - a.t_s), 0.0, 1.0);
  return {a.pose.x + f * (b.pose.x - a.pose.x), a.pose.y + f * (b.pose.y - a.pose.y),
          localizer::wrap_angle(a.pose.theta + f * localizer::wrap_angle(b.pose.theta - a.pose.theta))};
}

Command PathTracker::follow(const localizer::Pose2& pose, double t_s) {
  if (trajectory_.size() < 2 || t_s >= trajectory_.back().t_s) return {0.0, 0.0, true};
  const std::size_t k = segment_at(trajectory_, t_s);
  next_ = k + 1;
  const TimedPose& a = trajectory_[k];
  const TimedPose& b = trajectory_[k + 1];
  const double dt = b.t_s - a.t_s;
  // Reference velocities of the segment: the chord along the mid heading (negative: reversing).
  const double mid = a.pose.theta + 0.5 * localizer::wrap_angle(b.pose.theta - a.pose.theta);
  const double v_r = ((b.pose.x - a.pose.x) * std::cos(mid) + (b.pose.y - a.pose.y) * std::sin(mid)) / dt;
  const double w_r = localizer::wrap_angle(b.pose.theta - a.pose.theta) / dt;
  const localizer::Pose2 e = pose.inverse() * reference(t_s);
  const double v = v_r * std::cos(e.theta) + def_.trajectory_k_x * e.x;
  const double w = w_r + v_r * (def_.trajectory_k_y * e.y + def_.trajectory_k_theta * std::sin(e.theta));
  return {v, w, false};
}

Command PathTracker::update(const localizer::Pose2& pose, double t_s) {
  if (!trajectory_.empty()) return follow(pose, t_s);
  if (!commands_.empty() || waypoints_.empty()) {
    double t0 = 0.0;
    for (const auto& c : commands_) {
      if (t_s < t0 + c.duration_s) return {c.v_mps, c.w_rad_s, false};
      t0 += c.duration_s;
    }
    return {0.0, 0.0, true};
  }
  while (next_ < waypoints_.size() && (waypoints_[next_] - pose.translation()).norm() < def_.reach_tolerance_m) ++next_;
  if (next_ >= waypoints_.size()) return {0.0, 0.0, true};
  const Eigen::Vector2d to = waypoints_[next_] - pose.translation();
  const double error = localizer::wrap_angle(std::atan2(to.y(), to.x()) - pose.theta);
  if (std::abs(error) > def_.turn_in_place_above_rad) {
    return {0.0, std::copysign(std::min(def_.turn_rate_rad_s, 2.0 * std::abs(error)), error), false};
  }
  double v = def_.cruise_speed_mps;
  if (next_ + 1 == waypoints_.size())
    v = std::min(v, std::max(0.05, def_.cruise_speed_mps * to.norm() / def_.slow_down_m));
  // Slow down while the heading is still off, so the path stays close to the straight line.
  v *= std::max(0.2, std::cos(error));
  return {v, std::clamp(def_.heading_gain * error, -def_.turn_rate_rad_s, def_.turn_rate_rad_s), false};
}

}  // namespace hallway::sim
