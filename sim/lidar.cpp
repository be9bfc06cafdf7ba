#include "sim/lidar.h"

#include <algorithm>
#include <cmath>

namespace hallway::sim {
namespace {

// cos and sin of a bearing error ε_β: Taylor polynomials where |ε| < 0.01 rad (their remainders,
// ε⁸/8! and ε⁷/7!, are below 1e-20), libm beyond.
void sincos_small(double e, double& s, double& c) {
  if (std::abs(e) >= 0.01) {
    s = std::sin(e);
    c = std::cos(e);
    return;
  }
  const double e2 = e * e;
  s = e * (1.0 - e2 / 6.0 * (1.0 - e2 / 20.0 * (1.0 - e2 / 42.0)));
  c = 1.0 - e2 / 2.0 * (1.0 - e2 / 12.0 * (1.0 - e2 / 30.0));
}

// The beams' nominal directions are rotated from one to the next by the angular step (a rotation
// recurrence instead of a sincos per beam); every kAnchorBeams beams the direction is computed
// afresh, so the recurrence's rounding (an ulp or two per step) never accumulates.
constexpr int kAnchorBeams = 64;

}  // namespace

double BeamModel::dropout_probability(double r, double range_max, double cos_incidence) const {
  const double p =
      dropout + dropout_per_range * (r / range_max) + dropout_per_incidence * (1.0 - std::abs(cos_incidence));
  return std::clamp(p, 0.0, 1.0);
}

Lidar::Lidar(const LidarDef& def, std::mt19937_64& rng) : def_(def), rng_(rng) {
  std::uniform_real_distribution<double> u(-def_.systematic_m, def_.systematic_m);
  bias_.assign(std::size_t(def_.beams()), 0.0);
  if (def_.systematic_m > 0.0)
    for (auto& b : bias_) b = u(rng_);
}

localizer::LaserScan Lidar::scan(RayCaster& caster, const localizer::Pose2& T_world_base, double stamp_s) {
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
  // Casting a little beyond the maximum lets noise push a far return either way of the limit.
  const double sigma_max = def_.range_sigma_m + def_.beam_model.range_sigma_per_m * def_.range_max_m;
  const double cast_m = def_.range_max_m + 5.0 * sigma_max + 0.1;
  const bool incidence = def_.beam_model.dropout_per_incidence > 0.0;
  const double step_c = std::cos(def_.resolution_rad), step_s = std::sin(def_.resolution_rad);
  double c = 0.0, sn = 0.0;  // the nominal direction of beam i
  for (int i = 0; i < n; ++i) {
    if (i % kAnchorBeams == 0) {
      const double nominal = T_world_laser.theta + (s.angle_min_rad + i * def_.resolution_rad);
      c = std::cos(nominal);
      sn = std::sin(nominal);
    }
    const double e_beta = def_.bearing_sigma_rad * n01_(rng_);
    const double z = n01_(rng_);
    double se = 0.0, ce = 1.0;
    sincos_small(e_beta, se, ce);
    const Eigen::Vector2d direction(c * ce - sn * se, sn * ce + c * se);  // the beam leaves at β_i + ε_β
    Eigen::Vector2d normal(0.0, 0.0);
    const double hit = caster.cast(T_world_laser.translation(), direction, cast_m, incidence ? &normal : nullptr);
    s.ranges_m[std::size_t(i)] = float(reading(i, hit, direction.dot(normal), z));
    const double c_next = c * step_c - sn * step_s;
    sn = sn * step_c + c * step_s;
    c = c_next;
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
