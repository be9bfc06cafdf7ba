// The simulator as a source of readings: a fixed-step Box2D world with the robot, its wheel
// odometry and gyro, and the lidar, driven along a route. Seeded and deterministic: the same
// world, config and seed give the same readings, bit for bit.
#pragma once

#include <box2d/box2d.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "localizer/laser_scan.h"
#include "localizer/pose2.h"
#include "sim/disturbances.h"
#include "sim/kobuki.h"
#include "sim/lidar.h"
#include "sim/path_tracker.h"
#include "sim/wheel_odometry.h"
#include "sim/world.h"

namespace hallway::sim {

// The kidnapped robot: at at_s the body is moved to pose, at rest, with no
// wheel motion (odometry and gyro do not see it); the route resumes at waypoint resume_waypoint
// (0-based; the current one when absent).
struct Kidnap {
  double at_s = 0.0;
  localizer::Pose2 pose;  // T_world_base after the kidnap
  std::optional<std::size_t> resume_waypoint;
};

struct SimConfig {
  KobukiDef robot;
  EncoderDef encoders;
  GyroDef gyro;
  HeadingSource heading = HeadingSource::kGyro;
  LidarDef lidar;
  TrackerDef tracker;
  double physics_rate_hz = 100.0;  // Box2D steps per second
  double odometry_rate_hz = 50.0;  // odometry and gyro samples per second
  double max_duration_s = 1800.0;  // the run stops here even if the route is not finished
  // A waypoint route ends when the robot has come no closer (by kProgressStepM) to the waypoint it
  // drives to, nor reached one, for this long: blocked, stuck or circling. A trajectory route ends
  // when the robot has been more than kOffRouteM off the trajectory for this long, and is not done
  // when it ends more than kOffRouteM from the trajectory's last pose.
  double no_progress_s = 60.0;
  localizer::Pose2 start;  // T_world_base at t = 0
  std::vector<Eigen::Vector2d> waypoints;
  std::vector<VelocityCommand> commands;  // used when there are no waypoints
  std::vector<TimedPose> trajectory;      // used when given (waypoints and commands are then empty)
  std::vector<Kidnap> kidnaps;            // in time order
  // The world that fights back (sim/disturbances.h): none of it is in the localizer's map.
  std::vector<Pedestrian> people;
  Faults faults;
  localizer::Geometry clutter;          // static shapes added to the world only
  double people_stop_distance_m = 0.6;  // the robot waits while a person is this close ahead
};

// Why a run ended: its route was done, max_duration_s was reached, or the robot made no progress.
enum class RunEnd { kRunning, kRouteDone, kTimeUp, kNoProgress };
const char* run_end_name(RunEnd end);  // "route_done", "max_duration", "no_progress" ("running")

// Coming this much closer to the current waypoint counts as progress (SimConfig::no_progress_s).
inline constexpr double kProgressStepM = 0.05;
inline constexpr double kOffRouteM = 1.0;

struct Reading {
  enum class Kind { kOdometry, kScan } kind = Kind::kOdometry;
  double stamp_s = 0.0;
  localizer::Pose2 odom;   // odometry pose (odometry frame, starts at the origin)
  localizer::Pose2 truth;  // ground truth T_world_base
  double gyro_rate_rad_s = 0.0;
  std::optional<localizer::LaserScan> scan;
};

// Adds the world's shapes as static fixtures of one static body, each point minus origin (the
// Box2D frame's origin in world coordinates).
void add_static_geometry(b2World& world, const localizer::Geometry& geometry,
                         const Eigen::Vector2d& origin = Eigen::Vector2d::Zero());

// Where the Box2D frame of a run sits: the robot's start, rounded to a multiple of 512 m. Box2D
// holds positions in float32 (a 0.5 mm step at 5 km: a world shifted to +5000 m had 2x the
// odometry error and 25x csm's), so a run far from the origin is simulated about where the robot
// is (not the world's centre: one far-off box would move it away); every start within ±256 m of
// the origin keeps origin 0 and its readings bit for bit.
Eigen::Vector2d box2d_origin(const Eigen::Vector2d& start);

class Simulation {
 public:
  Simulation(const WorldDef& world, const SimConfig& config, std::uint64_t seed);

  // The next reading in time order; false when the route is finished or time is up.
  bool next(Reading& out);

  bool route_finished() const { return end_ == RunEnd::kRouteDone; }
  RunEnd end() const { return end_; }
  std::size_t kidnaps_done() const { return next_kidnap_; }
  std::size_t waypoints_reached() const { return config_.waypoints.empty() ? 0 : tracker_.reached(); }
  double time_s() const { return double(step_) / config_.physics_rate_hz; }
  localizer::Pose2 truth() const { return to_world(robot_->pose()); }
  const WheelOdometry& odometry() const { return *odometry_; }

 private:
  void step();
  localizer::Pose2 to_world(const localizer::Pose2& box2d) const;
  localizer::Pose2 to_box2d(const localizer::Pose2& world) const;
  // Ends a waypoint route that has made no progress for config_.no_progress_s (at time t).
  void watch_progress(double t);

  SimConfig config_;
  Eigen::Vector2d origin_;  // box2d_origin of the world: Box2D's frame is the world's minus this
  std::mt19937_64 rng_;
  b2World world_;
  std::unique_ptr<Kobuki> robot_;
  std::unique_ptr<WheelOdometry> odometry_;
  std::unique_ptr<Lidar> lidar_;
  std::unique_ptr<RayCaster> caster_;    // made after every body: it copies the static ones
  std::unique_ptr<Crowd> crowd_;         // null without people
  std::mt19937_64 fault_rng_;            // the faults' own draws, so the sensor noise stays the same
  std::unique_ptr<LyingOdometry> liar_;  // the odometry's lies (Faults::odometry_lie, odometry_jump)
  PathTracker tracker_;
  std::int64_t step_ = 0;
  int odom_every_ = 2;
  int scan_every_ = 4;
  bool finished_ = false;
  RunEnd end_ = RunEnd::kRunning;
  std::size_t next_kidnap_ = 0;
  // watch_progress: the waypoint watched, the closest the robot came to it, and when.
  std::size_t watched_waypoint_ = SIZE_MAX;
  double closest_m_ = 0.0;
  double progress_t_s_ = 0.0;
  std::deque<Reading> queue_;
};

}  // namespace hallway::sim
