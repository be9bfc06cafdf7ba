// Drives the robot along a route within its limits: follow waypoints (turn in place towards the
// next waypoint when it lies far off the heading, otherwise drive with a proportional heading
// correction), or play a timed list of velocity commands.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "localizer/pose2.h"

namespace hallway::sim {

struct TrackerDef {
  double cruise_speed_mps = 0.5;
  double turn_rate_rad_s = localizer::deg_to_rad(57.3);  // turning in place (about 1 rad/s)
  double reach_tolerance_m = 0.10;                       // a waypoint counts as reached within this distance
  double turn_in_place_above_rad = 0.5;                  // heading error above which the robot stops and turns
  double heading_gain = 2.0;                             // rad/s per rad of heading error while driving
  double slow_down_m = 0.5;                              // approaching the final waypoint, slow down over this
};

struct VelocityCommand {
  double duration_s = 0.0;
  double v_mps = 0.0;
  double w_rad_s = 0.0;
};

struct Command {
  double v_mps = 0.0;
  double w_rad_s = 0.0;
  bool done = false;
};

class PathTracker {
 public:
  PathTracker(std::vector<Eigen::Vector2d> waypoints, const TrackerDef& def);
  explicit PathTracker(std::vector<VelocityCommand> commands);

  // The command for the current true pose at time t; done once the route is finished.
  Command update(const localizer::Pose2& pose, double t_s);
  std::size_t reached() const { return next_; }  // waypoints reached so far
  std::size_t waypoint_count() const { return waypoints_.size(); }
  // Drive to waypoint index next from now on (a kidnapped robot resumes its route there).
  void resume_at(std::size_t next) { next_ = std::min(next, waypoints_.size()); }

 private:
  std::vector<Eigen::Vector2d> waypoints_;
  std::vector<VelocityCommand> commands_;
  TrackerDef def_;
  std::size_t next_ = 0;
};

}  // namespace hallway::sim
