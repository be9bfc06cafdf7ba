#include "sim/path_tracker.h"

#include <algorithm>
#include <cmath>

namespace hallway::sim {

PathTracker::PathTracker(std::vector<Eigen::Vector2d> waypoints, const TrackerDef& def)
    : waypoints_(std::move(waypoints)), def_(def) {}

PathTracker::PathTracker(std::vector<VelocityCommand> commands) : commands_(std::move(commands)) {}

Command PathTracker::update(const localizer::Pose2& pose, double t_s) {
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
