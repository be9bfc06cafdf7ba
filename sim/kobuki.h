// TurtleBot2 (Kobuki base) as a dynamic Box2D body: a velocity command becomes wheel speeds
// (within the wheel and turn-rate limits), the wheel speeds become the body velocity, integrated
// with the mid-step heading. Being dynamic, the body stops at a wall while the wheels keep turning.
#pragma once

#include <box2d/box2d.h>

#include <cstdint>

#include "localizer/pose2.h"

namespace hallway::sim {

struct KobukiDef {
  double wheel_separation_m = 0.230;
  double wheel_radius_m = 0.035;
  double body_radius_m = 0.178;
  double mass_kg = 2.4;
  double max_speed_mps = 0.7;  // per wheel and for the body
  // 180 deg/s rounded to 15 digits (7 ulps below kPi): every scenario without a `robot:` block has
  // driven with this value, so it stays.
  double max_turn_rate_rad_s = localizer::kPi;
  double max_accel_mps2 = 1.0;         // body acceleration limit
  double max_turn_accel_rad_s2 = 6.0;  // angular acceleration limit
};

struct WheelSpeeds {
  double left_mps = 0.0;
  double right_mps = 0.0;
};

// The collision category of the robot's fixture; every other body (walls, people) keeps Box2D's
// default category 1.
inline constexpr std::uint16_t kRobotCategory = 0x0002;

class Kobuki {
 public:
  Kobuki(b2World& world, const KobukiDef& def, const localizer::Pose2& start);

  // Applies the command for one step of dt seconds (limits, wheel speeds, body velocity).
  // Returns the wheel surface speeds, which the encoders integrate whatever the body does.
  // traction < 1 is wheel slip: the body makes only that fraction of the wheels' motion.
  WheelSpeeds command(double v_mps, double w_rad_s, double dt_s, double traction = 1.0);

  localizer::Pose2 pose() const;  // ground truth T_world_base
  // Moves the body to pose at rest (a kidnapping: the wheels do not turn, so odometry does not see it).
  void teleport(const localizer::Pose2& pose);
  const KobukiDef& def() const { return def_; }

 private:
  KobukiDef def_;
  b2Body* body_ = nullptr;
  double v_ = 0.0;  // the current (rate-limited) command
  double w_ = 0.0;
};

}  // namespace hallway::sim
