#include "sim/kobuki.h"

#include <algorithm>
#include <cmath>

namespace hallway::sim {

Kobuki::Kobuki(b2World& world, const KobukiDef& def, const localizer::Pose2& start) : def_(def) {
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position.Set(float(start.x), float(start.y));
  bd.angle = float(start.theta);
  bd.allowSleep = false;
  bd.bullet = true;
  body_ = world.CreateBody(&bd);
  b2CircleShape circle;
  circle.m_radius = float(def.body_radius_m);
  b2FixtureDef fd;
  fd.shape = &circle;
  fd.density = float(def.mass_kg / (localizer::kPi * def.body_radius_m * def.body_radius_m));
  fd.friction = 0.3f;
  fd.restitution = 0.0f;
  fd.filter.categoryBits = kRobotCategory;  // the lidar does not see its own robot
  body_->CreateFixture(&fd);
}

WheelSpeeds Kobuki::command(double v_mps, double w_rad_s, double dt_s, double traction) {
  // Acceleration limits, then the speed limits of the base.
  v_ += std::clamp(v_mps - v_, -def_.max_accel_mps2 * dt_s, def_.max_accel_mps2 * dt_s);
  w_ += std::clamp(w_rad_s - w_, -def_.max_turn_accel_rad_s2 * dt_s, def_.max_turn_accel_rad_s2 * dt_s);
  v_ = std::clamp(v_, -def_.max_speed_mps, def_.max_speed_mps);
  w_ = std::clamp(w_, -def_.max_turn_rate_rad_s, def_.max_turn_rate_rad_s);
  // Differential drive: wheel speeds, scaled together so neither wheel exceeds the top speed.
  const double half = 0.5 * def_.wheel_separation_m;
  WheelSpeeds wheels{v_ - w_ * half, v_ + w_ * half};
  const double peak = std::max(std::abs(wheels.left_mps), std::abs(wheels.right_mps));
  if (peak > def_.max_speed_mps) {
    const double k = def_.max_speed_mps / peak;
    wheels.left_mps *= k;
    wheels.right_mps *= k;
  }
  const double v = traction * 0.5 * (wheels.left_mps + wheels.right_mps);
  const double w = traction * (wheels.right_mps - wheels.left_mps) / def_.wheel_separation_m;
  // Body velocity along the mid-step heading; contacts with walls are left to the solver.
  const double heading = body_->GetAngle() + 0.5 * w * dt_s;
  body_->SetLinearVelocity(b2Vec2(float(v * std::cos(heading)), float(v * std::sin(heading))));
  body_->SetAngularVelocity(float(w));
  return wheels;
}

localizer::Pose2 Kobuki::pose() const {
  const b2Vec2 p = body_->GetPosition();
  return {double(p.x), double(p.y), localizer::wrap_angle(double(body_->GetAngle()))};
}

void Kobuki::teleport(const localizer::Pose2& pose) {
  body_->SetTransform(b2Vec2(float(pose.x), float(pose.y)), float(pose.theta));
  body_->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  body_->SetAngularVelocity(0.0f);
}

}  // namespace hallway::sim
