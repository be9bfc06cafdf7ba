#include "sim/wheel_odometry.h"

#include <boost/random/normal_distribution.hpp>
#include <cmath>

namespace hallway::sim {

WheelOdometry::WheelOdometry(const KobukiDef& robot, const EncoderDef& encoders, const GyroDef& gyro,
                             HeadingSource heading, std::mt19937_64& rng)
    : robot_(robot), encoders_(encoders), gyro_(gyro), heading_(heading), rng_(rng) {
  boost::random::normal_distribution<double> n01(0.0, 1.0);  // the lidar's generator (sim/lidar.h)
  scale_[0] = 1.0 + encoders_.scale_sigma * n01(rng_);
  scale_[1] = 1.0 + encoders_.scale_sigma * n01(rng_);
  bias_ = gyro_.bias_rad_s + gyro_.bias_sigma_rad_s * n01(rng_);
}

void WheelOdometry::step(const WheelSpeeds& wheels, double true_yaw_rate_rad_s, double dt_s) {
  boost::random::normal_distribution<double> n01(0.0, 1.0);
  const double speed[2] = {wheels.left_mps, wheels.right_mps};
  const double ticks_per_rad = encoders_.ticks_per_revolution / (2.0 * localizer::kPi);
  for (int i = 0; i < 2; ++i) {
    const double ds = speed[i] * dt_s;
    const double slip = encoders_.slip_sigma_sqrt_m * std::sqrt(std::abs(ds)) * n01(rng_);
    angle_[i] += (scale_[i] * ds + slip) / robot_.wheel_radius_m;
    ticks_[i] = std::int64_t(std::floor(angle_[i] * ticks_per_rad));
  }
  gyro_rate_ = true_yaw_rate_rad_s + bias_ + gyro_.noise_sigma_rad_s * n01(rng_);
  gyro_yaw_ += gyro_rate_ * dt_s;
}

void WheelOdometry::perturb(double& ds, double& dtheta) {
  const EncoderDef& e = encoders_;
  const double s = std::abs(ds), a = std::abs(dtheta);
  ds *= 1.0 + e.slip;
  if (!e.increment_noise()) return;  // no draw: runs without these terms keep their noise
  boost::random::normal_distribution<double> n01(0.0, 1.0);
  ds += std::sqrt(e.trans_var_per_m * s + e.trans_var_per_rad * a) * n01(rng_);
  dtheta += std::sqrt(e.rot_var_per_rad * a + e.rot_var_per_m * s) * n01(rng_);
}

const localizer::Pose2& WheelOdometry::sample() {
  const double metres_per_tick = 2.0 * localizer::kPi * robot_.wheel_radius_m / encoders_.ticks_per_revolution;
  const double dl = double(ticks_[0] - sampled_ticks_[0]) * metres_per_tick;
  const double dr = double(ticks_[1] - sampled_ticks_[1]) * metres_per_tick;
  sampled_ticks_[0] = ticks_[0];
  sampled_ticks_[1] = ticks_[1];
  double ds = 0.5 * (dl + dr);
  double dtheta = heading_ == HeadingSource::kGyro ? gyro_yaw_ : (dr - dl) / robot_.wheel_separation_m;
  gyro_yaw_ = 0.0;
  perturb(ds, dtheta);
  const double mid = pose_.theta + 0.5 * dtheta;
  pose_.x += ds * std::cos(mid);
  pose_.y += ds * std::sin(mid);
  pose_.theta = localizer::wrap_angle(pose_.theta + dtheta);
  return pose_;
}

}  // namespace hallway::sim
