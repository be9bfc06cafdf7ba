#include "sim/lidar.h"

#include <algorithm>
#include <cmath>

#include "sim/kobuki.h"

namespace hallway::sim {
namespace {

class ClosestHit final : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2& normal, float fraction) override {
    if (fixture->GetFilterData().categoryBits & kRobotCategory) return -1.0f;  // ignore, continue
    fraction_ = fraction;
    normal_ = normal;
    return fraction;  // clip the ray here: only closer hits are reported after this
  }
  float fraction_ = -1.0f;
  b2Vec2 normal_{0.0f, 0.0f};
};

}  // namespace

double BeamModel::dropout_probability(double r, double range_max, double cos_incidence) const {
  const double p =
      dropout + dropout_per_range * (r / range_max) + dropout_per_incidence * (1.0 - std::abs(cos_incidence));
  return std::clamp(p, 0.0, 1.0);
}

double cast_ray(const b2World& world, const Eigen::Vector2d& from, double angle_rad, double max_m,
                Eigen::Vector2d* normal) {
  const b2Vec2 p1(float(from.x()), float(from.y()));
  const b2Vec2 p2(float(from.x() + max_m * std::cos(angle_rad)), float(from.y() + max_m * std::sin(angle_rad)));
  ClosestHit hit;
  world.RayCast(&hit, p1, p2);
  if (hit.fraction_ < 0.0f) return -1.0;
  if (normal) *normal = Eigen::Vector2d(double(hit.normal_.x), double(hit.normal_.y));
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
  s.angle_min_rad = def_.angle_min_rad();
  s.angle_increment_rad = def_.resolution_rad;
  s.range_min_m = def_.range_min_m;
  s.range_max_m = def_.range_max_m;
  s.T_base_laser = def_.T_base_laser;
  const localizer::Pose2 T_world_laser = T_world_base * def_.T_base_laser;
  const int n = def_.beams();
  s.ranges_m.resize(std::size_t(n));
  std::normal_distribution<double> n01(0.0, 1.0);
  // Casting a little beyond the maximum lets noise push a far return either way of the limit.
  const double sigma_max = def_.range_sigma_m + def_.beam_model.range_sigma_per_m * def_.range_max_m;
  const double cast_m = def_.range_max_m + 5.0 * sigma_max + 0.1;
  const bool incidence = def_.beam_model.dropout_per_incidence > 0.0;
  for (int i = 0; i < n; ++i) {
    const double bearing = s.angle_min_rad + i * def_.resolution_rad;
    const double e_beta = def_.bearing_sigma_rad * n01(rng_);
    const double z = n01(rng_);
    const double angle = T_world_laser.theta + bearing + e_beta;
    Eigen::Vector2d normal(0.0, 0.0);
    const double hit = cast_ray(world, T_world_laser.translation(), angle, cast_m, incidence ? &normal : nullptr);
    const double cos_incidence = std::cos(angle) * normal.x() + std::sin(angle) * normal.y();
    s.ranges_m[std::size_t(i)] = float(reading(i, hit, cos_incidence, z));
  }
  return s;
}

double Lidar::reading(int i, double hit, double cos_incidence, double z) {
  const BeamModel& m = def_.beam_model;
  const double r_max = def_.range_max_m;
  double r = -1.0;  // a no-return
  if (hit >= 0.0) {
    const double sigma = def_.range_sigma_m + m.range_sigma_per_m * hit;
    r = hit + sigma * z + bias_[std::size_t(i)];
  }
  if (m.draws()) {
    // One uniform draw picks the reading's kind (Probabilistic Robotics' mixture), in the order
    // no-return, short, random; the rest is a hit.
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double u = u01(rng_);
    const double p_drop = hit >= 0.0 ? m.dropout_probability(hit, r_max, cos_incidence) : 0.0;
    const double p_short = hit >= 0.0 ? m.short_rate : 0.0;
    if (u < p_drop) {
      r = -1.0;
    } else if (u < p_drop + p_short) {
      // Truncated exponential on [0, hit) by inversion.
      const double v = u01(rng_);
      r = -std::log(1.0 - v * (1.0 - std::exp(-m.short_lambda_per_m * hit))) / m.short_lambda_per_m;
    } else if (u < p_drop + p_short + m.random_rate) {
      r = r_max * u01(rng_);
    }
  }
  if (r < def_.range_min_m || r >= r_max) r = r_max;
  return r;
}

}  // namespace hallway::sim
