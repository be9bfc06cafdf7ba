// Drives the robot along a route within its limits: follow waypoints (turn in place towards the
// next waypoint when it lies far off the heading, otherwise drive with a proportional heading
// correction), play a timed list of velocity commands, or follow a trajectory of timed poses (a
// real log's, for its twin): the tracking law of Kanayama et al., "A stable tracking control
// method for an autonomous mobile robot" (ICRA 1990), with the reference pose and velocities
// interpolated linearly between the poses.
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
  // Kanayama's gains for a trajectory: v = v_r cos e_θ + k_x e_x, ω = ω_r + v_r (k_y e_y + k_θ sin e_θ),
  // e the reference pose in the robot's frame.
  double trajectory_k_x = 2.0;      // 1/s
  double trajectory_k_y = 8.0;      // 1/m²
  double trajectory_k_theta = 3.0;  // 1/m
};

// One pose of a trajectory route, t_s seconds after the start.
struct TimedPose {
  double t_s = 0.0;
  localizer::Pose2 pose;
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
  // times strictly increasing (the scenario reader checks it).
  PathTracker(std::vector<TimedPose> trajectory, const TrackerDef& def);

  // The command for the current true pose at time t; done once the route is finished.
  Command update(const localizer::Pose2& pose, double t_s);
  std::size_t reached() const { return next_; }  // waypoints reached so far
  std::size_t waypoint_count() const { return waypoints_.size(); }
  // The waypoint driven to now (null without waypoints or once all are reached).
  const Eigen::Vector2d* target() const { return next_ < waypoints_.size() ? &waypoints_[next_] : nullptr; }
  // Drive to waypoint index next from now on (a kidnapped robot resumes its route there).
  void resume_at(std::size_t next) { next_ = std::min(next, waypoints_.size()); }

  // The trajectory's pose at t (the last one after its end); the start pose without one.
  localizer::Pose2 reference(double t_s) const;

 private:
  Command follow(const localizer::Pose2& pose, double t_s);

  std::vector<Eigen::Vector2d> waypoints_;
  std::vector<VelocityCommand> commands_;
  std::vector<TimedPose> trajectory_;
  TrackerDef def_;
  std::size_t next_ = 0;
};

}  // namespace hallway::sim
