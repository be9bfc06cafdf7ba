#include "sim/lidar.h"

#include <cmath>

#include "sim/kobuki.h"

namespace hallway::sim {
namespace {

class ClosestHit final : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (fixture->GetFilterData().categoryBits & kRobotCategory) return -1.0f;  // ignore, continue
    fraction_ = fraction;
    return fraction;  // clip the ray here: only closer hits are reported after this
  }
  float fraction_ = -1.0f;
};

}  // namespace

double cast_ray(const b2World& world, const Eigen::Vector2d& from, double angle_rad, double max_m) {
  const b2Vec2 p1(float(from.x()), float(from.y()));
  const b2Vec2 p2(float(from.x() + max_m * std::cos(angle_rad)), float(from.y() + max_m * std::sin(angle_rad)));
  ClosestHit hit;
  world.RayCast(&hit, p1, p2);
  if (hit.fraction_ < 0.0f) return -1.0;
  // Measure the distance in double from the float end points Box2D used.
  const double dx = double(p2.x) - double(p1.x), dy = double(p2.y) - double(p1.y);
  return double(hit.fraction_) * std::sqrt(dx * dx + dy * dy);
}

Lidar::Lidar(const LidarDef& def, std::mt19937_64& rng) : def_(def), rng_(rng) {
  std::uniform_real_distribution<double> u(-def_.systematic_m, def_.systematic_m);
  bias_.assign(std::size_t(def_.beams()), 0.0);
  if (def_.systematic_m > 0.0)
    for (auto& b : bias_) b = u(rng_);
}

localizer::LaserScan Lidar::scan(const b2World& world, const localizer::Pose2& T_world_base, double stamp_s) {
  localizer::LaserScan s;
  s.stamp_s = stamp_s;
  s.angle_min_rad = -0.5 * def_.fov_rad;
  s.angle_increment_rad = def_.resolution_rad;
  s.range_min_m = def_.range_min_m;
  s.range_max_m = def_.range_max_m;
  s.T_base_laser = def_.T_base_laser;
  const localizer::Pose2 T_world_laser = T_world_base * def_.T_base_laser;
  const int n = def_.beams();
  s.ranges_m.resize(std::size_t(n));
  std::normal_distribution<double> n01(0.0, 1.0);
  // Casting a little beyond the maximum lets noise push a far return either way of the limit.
  const double cast_m = def_.range_max_m + 5.0 * def_.range_sigma_m + 0.1;
  for (int i = 0; i < n; ++i) {
    const double bearing = s.angle_min_rad + i * def_.resolution_rad;
    const double e_beta = def_.bearing_sigma_rad * n01(rng_);
    const double e_rho = def_.range_sigma_m * n01(rng_);
    const double hit = cast_ray(world, T_world_laser.translation(), T_world_laser.theta + bearing + e_beta, cast_m);
    double r = hit < 0.0 ? def_.range_max_m : hit + e_rho + bias_[std::size_t(i)];
    if (r < def_.range_min_m || r >= def_.range_max_m) r = def_.range_max_m;
    s.ranges_m[std::size_t(i)] = float(r);
  }
  return s;
}

}  // namespace hallway::sim
