#include "sim/disturbances.h"

#include <cmath>

namespace hallway::sim {

localizer::Pose2 LyingOdometry::report(const localizer::Pose2& raw, double t_s) {
  if (!any()) return raw;  // bit for bit the true odometry
  if (!have_) {
    have_ = true;
    raw_prev_ = reported_ = raw;
    return raw;
  }
  localizer::Pose2 u = between(raw_prev_, raw);
  for (const OdometryLie& lie : lies_) {
    if (!lie.window.contains(t_s)) continue;
    u = lie.mode == OdometryLie::Mode::kFreeze ? localizer::Pose2{} : localizer::Pose2{-u.x, -u.y, u.theta};
  }
  for (std::size_t j = 0; j < jumps_.size(); ++j) {
    if (jumped_[j] || t_s < jumps_[j].at_s) continue;
    u = u * jumps_[j].step;
    jumped_[j] = true;
  }
  raw_prev_ = raw;
  reported_ = reported_ * u;
  return reported_;
}

double traction_at(const Faults& faults, double t_s) {
  double traction = 1.0;
  for (const auto& s : faults.wheel_slip)
    if (s.window.contains(t_s)) traction = std::min(traction, 1.0 - s.slip);
  return traction;
}

const Push* push_at(const Faults& faults, double t_s) {
  for (const auto& p : faults.push)
    if (p.window.contains(t_s)) return &p;
  return nullptr;
}

void apply_scan_faults(const Faults& faults, double t_s, localizer::LaserScan& scan, std::mt19937_64& rng) {
  const float no_return = float(scan.range_max_m);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  if (faults.beam_dropout > 0.0)
    for (auto& r : scan.ranges_m)
      if (u01(rng) < faults.beam_dropout) r = no_return;
  for (const auto& d : faults.dust) {
    if (!d.window.contains(t_s)) continue;
    std::uniform_real_distribution<double> range(scan.range_min_m, std::max(scan.range_min_m, d.max_range_m));
    for (auto& r : scan.ranges_m)
      if (u01(rng) < d.fraction) r = float(range(rng));
  }
  for (const auto& w : faults.lidar_blind)
    if (w.contains(t_s))
      for (auto& r : scan.ranges_m) r = no_return;
}

Crowd::Crowd(b2World& world, const std::vector<Pedestrian>& people) {
  for (const Pedestrian& p : people) {
    Walker w;
    w.def = p;
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(float(p.from.x()), float(p.from.y()));
    bd.fixedRotation = true;
    w.body = world.CreateBody(&bd);
    b2CircleShape shape;
    shape.m_radius = float(p.radius_m);
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.density = float(p.mass_kg / (localizer::kPi * p.radius_m * p.radius_m));
    fd.friction = 0.3f;
    // People pass through one another (they would step around each other, which is not
    // modelled): two bodies pushed apart would shove one of them into the robot.
    fd.filter.categoryBits = kPersonCategory;
    fd.filter.maskBits = std::uint16_t(0xffff & ~kPersonCategory);
    w.body->CreateFixture(&fd);
    walkers_.push_back(w);
  }
}

void Crowd::steer(double t_s, double dt_s, const localizer::Pose2& T_world_base, double robot_radius_m) {
  constexpr double kArrive_m = 0.05;
  constexpr double kMaxWait_s = 2.0;  // then a person walks on, as people do
  for (Walker& w : walkers_) {
    const b2Vec2 bp = w.body->GetPosition();
    const Eigen::Vector2d p(bp.x, bp.y);
    b2Vec2 velocity(0.0f, 0.0f);
    if (t_s >= w.def.start_s && t_s >= w.pause_until_s) {
      const Eigen::Vector2d target = w.outbound ? w.def.to : w.def.from;
      const Eigen::Vector2d d = target - p;
      if (d.norm() < kArrive_m) {
        w.outbound = !w.outbound;
        w.pause_until_s = t_s + w.def.pause_s;
      } else {
        const Eigen::Vector2d dir = d.normalized();
        const Eigen::Vector2d rel = T_world_base.translation() - p;
        const double along = rel.dot(dir);
        const double lateral = std::abs(dir.x() * rel.y() - dir.y() * rel.x());
        const double reach = w.def.radius_m + robot_radius_m;
        // A person stops 1 m short of the robot, out of the robot's own stop zone, so the two do
        // not wait for each other.
        const bool robot_in_way = along > 0.0 && along < reach + 1.0 && lateral < reach + 0.1;
        w.waited_s = robot_in_way ? w.waited_s + dt_s : 0.0;
        if (!robot_in_way || w.waited_s > kMaxWait_s) {
          const double v = std::min(w.def.speed_mps, d.norm() / dt_s);
          velocity.Set(float(v * dir.x()), float(v * dir.y()));
        }
      }
    }
    w.body->SetLinearVelocity(velocity);
  }
}

bool Crowd::blocks(const localizer::Pose2& T_world_base, double robot_radius_m, double stop_distance_m) const {
  const localizer::Pose2 T_base_world = T_world_base.inverse();
  for (const Walker& w : walkers_) {
    const b2Vec2 bp = w.body->GetPosition();
    const Eigen::Vector2d q = T_base_world.transform(Eigen::Vector2d(bp.x, bp.y));
    const double gap = q.x() - w.def.radius_m - robot_radius_m;  // between the two bodies, ahead
    if (q.x() > 0.0 && gap < stop_distance_m && std::abs(q.y()) < w.def.radius_m + robot_radius_m + 0.1) return true;
  }
  return false;
}

}  // namespace hallway::sim
