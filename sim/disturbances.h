// A world that fights back: what a real corridor does to a robot that the map does not show,
// simulated so that a localizer can be tested under it.
// - People: dynamic Box2D bodies (circles of a person's size and mass) walking back and forth
//   along a path. The lidar sees them and the map does not; the robot waits for a person in its
//   way (a stop zone ahead of it), and a person waits a moment for the robot before walking on.
// - Faults, each over a time window: the lidar blinded (every beam a no-return), a burst of dust
//   (spurious short returns), a wheel-slip burst (the wheels turn, the body moves only by a
//   fraction, so the encoders over-count), and a push (the robot is driven against whatever is
//   there, e.g. a door frame, while its wheels keep turning). `beam_dropout` (the replay fault of
//   the same name) makes each reading a no-return with a probability, for the whole run.
// - Odometry that lies (the replay's --odometry-reverse, --odometry-freeze, --odometry-jump): the
//   reported odometry pose is re-integrated from the true odometry's increments, each changed
//   inside its window: `reverse` reports the translation with the wrong sign, `freeze` reports
//   no motion; a jump adds one step (robot frame) to the first increment at or after its time.
// - Clutter: boxes and other shapes in the simulated world but not in the localizer's map
//   (SimConfig::clutter, read by the scenario like world primitives).
// Faults draw from their own generator (seeded from the run's seed), so switching a fault on
// leaves the sensor noise of every other reading unchanged.
#pragma once

#include <box2d/box2d.h>

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "localizer/laser_scan.h"
#include "localizer/pose2.h"

namespace hallway::sim {

// The collision category of people (they collide with walls and the robot, not with each other).
inline constexpr std::uint16_t kPersonCategory = 0x0004;

struct Pedestrian {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();  // walks from → to → from → ... for the whole run
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
  double speed_mps = 1.2;  // a typical walking pace
  double radius_m = 0.25;  // a person seen at lidar height (shoulders), as a circle
  double start_s = 0.0;    // stands at `from` until then
  double pause_s = 1.0;    // at each end of the path
  double mass_kg = 70.0;
};

struct TimeWindow {
  double at_s = 0.0;
  double duration_s = 0.0;
  bool contains(double t_s) const { return t_s >= at_s && t_s < at_s + duration_s; }
};

struct DustBurst {
  TimeWindow window;
  double fraction = 0.3;     // of the beams, per scan
  double max_range_m = 1.5;  // a spurious return lies uniformly between the lidar's minimum and this
};

struct WheelSlip {
  TimeWindow window;
  double slip = 0.5;  // the body moves (1 - slip) of what the wheels turn
};

struct Push {
  TimeWindow window;
  double v_mps = 0.3;  // the command during the window, replacing the route's
  double w_rad_s = 0.0;
};

struct OdometryLie {
  enum class Mode { kReverse, kFreeze };
  TimeWindow window;
  Mode mode = Mode::kReverse;
};

struct OdometryJump {
  double at_s = 0.0;
  localizer::Pose2 step;  // in the robot frame
};

struct Faults {
  std::vector<OdometryLie> odometry_lie;
  std::vector<OdometryJump> odometry_jump;
  std::vector<TimeWindow> lidar_blind;
  std::vector<DustBurst> dust;
  std::vector<WheelSlip> wheel_slip;
  std::vector<Push> push;
  double beam_dropout = 0.0;  // probability, [0, 1)
  bool any_scan_fault() const { return !lidar_blind.empty() || !dust.empty() || beam_dropout > 0.0; }
};

// The odometry as reported under the lies of Faults: fed every odometry pose in time order.
class LyingOdometry {
 public:
  explicit LyingOdometry(const Faults& faults)
      : lies_(faults.odometry_lie), jumps_(faults.odometry_jump), jumped_(faults.odometry_jump.size(), false) {}
  bool any() const { return !lies_.empty() || !jumps_.empty(); }
  localizer::Pose2 report(const localizer::Pose2& raw, double t_s);

 private:
  std::vector<OdometryLie> lies_;
  std::vector<OdometryJump> jumps_;
  std::vector<bool> jumped_;
  bool have_ = false;
  localizer::Pose2 raw_prev_, reported_;
};

// The fraction of the wheels' motion the body makes at t (1 without slip).
double traction_at(const Faults& faults, double t_s);
// The push active at t, or nullptr.
const Push* push_at(const Faults& faults, double t_s);
// Applies the scan faults active at t to a scan (no-returns are range_max, as the lidar reports).
void apply_scan_faults(const Faults& faults, double t_s, localizer::LaserScan& scan, std::mt19937_64& rng);

// The people of a run as bodies of the Box2D world.
class Crowd {
 public:
  Crowd(b2World& world, const std::vector<Pedestrian>& people);
  // Sets each person's velocity for the next step: walking, pausing at an end, or waiting while
  // the robot (at T_world_base, body radius robot_radius_m) stands in its way.
  void steer(double t_s, double dt_s, const localizer::Pose2& T_world_base, double robot_radius_m);
  // True when a person stands in the stop zone ahead of the robot: within stop_distance_m of its
  // front and within its width (plus the person and a margin) of its centre line.
  bool blocks(const localizer::Pose2& T_world_base, double robot_radius_m, double stop_distance_m) const;

 private:
  struct Walker {
    Pedestrian def;
    b2Body* body = nullptr;
    bool outbound = true;  // heading to `to`
    double pause_until_s = 0.0;
    double waited_s = 0.0;  // for the robot, in a row
  };
  std::vector<Walker> walkers_;
};

}  // namespace hallway::sim
