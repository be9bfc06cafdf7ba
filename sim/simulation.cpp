#include "sim/simulation.h"

#include <cmath>

namespace hallway::sim {

void add_static_geometry(b2World& world, const localizer::Geometry& geometry, const Eigen::Vector2d& origin) {
  b2BodyDef bd;
  bd.type = b2_staticBody;
  b2Body* body = world.CreateBody(&bd);
  for (const auto& poly : geometry.polygons) {
    std::vector<b2Vec2> v;
    for (const auto& p : poly.vertices) v.emplace_back(float(p.x() - origin.x()), float(p.y() - origin.y()));
    b2PolygonShape shape;
    shape.Set(v.data(), int(v.size()));
    body->CreateFixture(&shape, 0.0f);
  }
  for (const auto& c : geometry.circles) {
    b2CircleShape shape;
    shape.m_p.Set(float(c.center.x() - origin.x()), float(c.center.y() - origin.y()));
    shape.m_radius = float(c.radius_m);
    body->CreateFixture(&shape, 0.0f);
  }
}

Eigen::Vector2d box2d_origin(const Eigen::Vector2d& start) {
  return {512.0 * std::round(start.x() / 512.0), 512.0 * std::round(start.y() / 512.0)};
}

const char* run_end_name(RunEnd end) {
  switch (end) {
    case RunEnd::kRouteDone:
      return "route_done";
    case RunEnd::kTimeUp:
      return "max_duration";
    case RunEnd::kNoProgress:
      return "no_progress";
    case RunEnd::kRunning:
      break;
  }
  return "running";
}

namespace {

PathTracker make_tracker(const SimConfig& c) {
  if (!c.trajectory.empty()) return PathTracker(c.trajectory, c.tracker);
  return c.waypoints.empty() ? PathTracker(c.commands) : PathTracker(c.waypoints, c.tracker);
}

}  // namespace

Simulation::Simulation(const WorldDef& world, const SimConfig& config, std::uint64_t seed)
    : config_(config),
      origin_(box2d_origin(config.start.translation())),
      rng_(seed),
      world_(b2Vec2(0.0f, 0.0f)),
      fault_rng_(seed ^ 0x9e3779b97f4a7c15ULL),
      tracker_(make_tracker(config)) {
  add_static_geometry(world_, world.geometry, origin_);
  if (!config_.clutter.polygons.empty() || !config_.clutter.circles.empty())
    add_static_geometry(world_, config_.clutter, origin_);
  if (!config_.people.empty()) {
    std::vector<Pedestrian> people = config_.people;
    for (Pedestrian& p : people) p.from -= origin_, p.to -= origin_;
    crowd_ = std::make_unique<Crowd>(world_, people);
  }
  robot_ = std::make_unique<Kobuki>(world_, config_.robot, to_box2d(config_.start));
  odometry_ = std::make_unique<WheelOdometry>(config_.robot, config_.encoders, config_.gyro, config_.heading, rng_);
  liar_ = std::make_unique<LyingOdometry>(config_.faults);
  lidar_ = std::make_unique<Lidar>(config_.lidar, rng_);
  caster_ = std::make_unique<RayCaster>(world_);
  odom_every_ = std::max(1, int(std::lround(config_.physics_rate_hz / config_.odometry_rate_hz)));
  scan_every_ = std::max(1, int(std::lround(config_.physics_rate_hz / config_.lidar.rate_hz)));
}

void Simulation::step() {
  const double dt = 1.0 / config_.physics_rate_hz;
  const double t = time_s();
  while (next_kidnap_ < config_.kidnaps.size() && config_.kidnaps[next_kidnap_].at_s <= t) {
    const Kidnap& k = config_.kidnaps[next_kidnap_++];
    robot_->teleport(to_box2d(k.pose));
    if (k.resume_waypoint) tracker_.resume_at(*k.resume_waypoint);
    watched_waypoint_ = SIZE_MAX;  // a kidnapped robot starts its approach afresh
  }
  const Command cmd = tracker_.update(truth(), t);
  if (cmd.done) {
    const bool off = !config_.trajectory.empty() &&
                     (truth().translation() - config_.trajectory.back().pose.translation()).norm() > kOffRouteM;
    end_ = off ? RunEnd::kNoProgress : RunEnd::kRouteDone;
  } else if (t >= config_.max_duration_s) {
    end_ = RunEnd::kTimeUp;
  } else {
    watch_progress(t);
  }
  finished_ = end_ != RunEnd::kRunning;
  double v = cmd.done ? 0.0 : cmd.v_mps, w = cmd.done ? 0.0 : cmd.w_rad_s;
  if (crowd_) {
    crowd_->steer(t, dt, robot_->pose(), config_.robot.body_radius_m);  // all in Box2D's frame
    if (crowd_->blocks(robot_->pose(), config_.robot.body_radius_m, config_.people_stop_distance_m)) v = 0.0;
  }
  if (const Push* push = push_at(config_.faults, t)) {
    v = push->v_mps;
    w = push->w_rad_s;
  }
  const WheelSpeeds wheels = robot_->command(v, w, dt, traction_at(config_.faults, t));
  const double before = robot_->pose().theta;
  world_.Step(float(dt), 8, 3);
  const double yaw_rate = localizer::wrap_angle(robot_->pose().theta - before) / dt;
  odometry_->step(wheels, yaw_rate, dt);
  ++step_;
  const double stamp = time_s();
  if (step_ % odom_every_ == 0) {
    Reading r;
    r.kind = Reading::Kind::kOdometry;
    r.stamp_s = stamp;
    r.odom = liar_->report(odometry_->sample(), stamp);
    r.truth = truth();
    r.gyro_rate_rad_s = odometry_->last_gyro_rate_rad_s();
    queue_.push_back(r);
  }
  if (step_ % scan_every_ == 0) {
    Reading r;
    r.kind = Reading::Kind::kScan;
    r.stamp_s = stamp;
    r.odom = liar_->report(odometry_->pose(), stamp);
    r.truth = truth();
    r.scan = lidar_->scan(*caster_, robot_->pose(), stamp);
    if (config_.faults.any_scan_fault()) apply_scan_faults(config_.faults, stamp, *r.scan, fault_rng_);
    queue_.push_back(std::move(r));
  }
}

localizer::Pose2 Simulation::to_world(const localizer::Pose2& box2d) const {
  return {box2d.x + origin_.x(), box2d.y + origin_.y(), box2d.theta};
}

localizer::Pose2 Simulation::to_box2d(const localizer::Pose2& world) const {
  return {world.x - origin_.x(), world.y - origin_.y(), world.theta};
}

void Simulation::watch_progress(double t) {
  if (!config_.trajectory.empty()) {  // off the trajectory for no_progress_s: blocked or thrown off
    if ((truth().translation() - tracker_.reference(t).translation()).norm() <= kOffRouteM) progress_t_s_ = t;
    if (t - progress_t_s_ >= config_.no_progress_s) end_ = RunEnd::kNoProgress;
    return;
  }
  const Eigen::Vector2d* target = tracker_.target();
  if (target == nullptr) return;
  const double distance = (*target - truth().translation()).norm();
  if (tracker_.reached() != watched_waypoint_ || distance < closest_m_ - kProgressStepM) {
    watched_waypoint_ = tracker_.reached();
    closest_m_ = distance;
    progress_t_s_ = t;
  } else if (t - progress_t_s_ >= config_.no_progress_s) {
    end_ = RunEnd::kNoProgress;
  }
}

bool Simulation::next(Reading& out) {
  while (queue_.empty()) {
    if (finished_) return false;
    step();
  }
  out = std::move(queue_.front());
  queue_.pop_front();
  return true;
}

}  // namespace hallway::sim
