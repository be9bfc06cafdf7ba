// Kobuki wheel encoders and the odometry integrated from their ticks, with the yaw gyro.
//
// Encoders count the wheels' own rotation (the commanded surface speed), so a robot pushing a wall
// keeps counting. Errors: a per-wheel scale factor drawn once per run, N(1, scale_sigma), and a
// slip that grows like a random walk with distance: each step adds N(0, slip² · |ds|) metres to
// what the wheel reports. Odometry integrates the integer tick increments at the odometry rate,
// translation from the wheels, heading from the gyro (as the Kobuki driver does by default) or
// from the wheels.
//
// On top of that, what a fitted model of a real base states (EncoderDef's increment terms, 0 by
// default): each odometry increment (Δs, Δθ) is reported as Δs · (1 + slip) + N(0, α3|Δs| + α4|Δθ|)
// and Δθ + N(0, α1|Δθ| + α2|Δs|). These are the four parameters of the odometry motion model of
// Thrun, Burgard and Fox, Probabilistic Robotics (2005), ch. 5.4 (rotation per rotation, rotation
// per metre, translation per metre, translation per rotation), read as variances that grow in
// proportion to the motion rather than to its square: the error of a run is then a random walk
// whose spread does not depend on the odometry rate (with squared increments it would shrink as
// the rate grows). `slip` is the systematic part: the odometry reports 1 + slip times the distance
// (positive: the wheels turn more than the body moves).
#pragma once

#include <cstdint>
#include <random>

#include "localizer/pose2.h"
#include "sim/kobuki.h"

namespace hallway::sim {

struct EncoderDef {
  double ticks_per_revolution = 2578.33;
  double scale_sigma = 0.002;        // per-wheel scale error, drawn once per run
  double slip_sigma_sqrt_m = 0.005;  // random-walk slip, metres per sqrt(metre travelled)
  double rot_var_per_rad = 0.0;      // α1, rad² per rad turned
  double rot_var_per_m = 0.0;        // α2, rad² per m driven
  double trans_var_per_m = 0.0;      // α3, m² per m driven
  double trans_var_per_rad = 0.0;    // α4, m² per rad turned
  double slip = 0.0;                 // systematic distance error, a fraction of the distance

  bool increment_noise() const {
    return rot_var_per_rad > 0.0 || rot_var_per_m > 0.0 || trans_var_per_m > 0.0 || trans_var_per_rad > 0.0;
  }
};

struct GyroDef {
  double noise_sigma_rad_s = 0.0017;  // white noise of each rate sample (about 0.1 deg/s)
  double bias_rad_s = 0.0;            // constant bias
  double bias_sigma_rad_s = 0.0002;   // run-to-run bias, drawn once per run
};

enum class HeadingSource { kGyro, kWheels };

class WheelOdometry {
 public:
  WheelOdometry(const KobukiDef& robot, const EncoderDef& encoders, const GyroDef& gyro, HeadingSource heading,
                std::mt19937_64& rng);

  // One physics step: the wheels turned at these surface speeds, the body at this true yaw rate.
  void step(const WheelSpeeds& wheels, double true_yaw_rate_rad_s, double dt_s);
  // Integrates the ticks and gyro samples since the last call into the odometry pose.
  const localizer::Pose2& sample();

  const localizer::Pose2& pose() const { return pose_; }
  std::int64_t left_ticks() const { return ticks_[0]; }
  std::int64_t right_ticks() const { return ticks_[1]; }
  double last_gyro_rate_rad_s() const { return gyro_rate_; }

 private:
  // The fitted increment terms (the file comment) applied to one odometry increment.
  void perturb(double& ds, double& dtheta);

  KobukiDef robot_;
  EncoderDef encoders_;
  GyroDef gyro_;
  HeadingSource heading_;
  std::mt19937_64& rng_;
  double scale_[2] = {1.0, 1.0};
  double bias_ = 0.0;
  double angle_[2] = {0.0, 0.0};  // wheel rotation, rad (what the encoder disc turned)
  std::int64_t ticks_[2] = {0, 0};
  std::int64_t sampled_ticks_[2] = {0, 0};
  double gyro_yaw_ = 0.0;  // integrated gyro since the last sample
  double gyro_rate_ = 0.0;
  localizer::Pose2 pose_;
};

}  // namespace hallway::sim
