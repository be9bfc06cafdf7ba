// The rows of a scenario's robot: its base, wheel encoders, gyro and laser scanner (rows of
// scenario_keys(), split from scenario_keys.cpp by topic).
#include "harness/simulate/scenario_keys.h"
#include "localizer/pose2.h"
#include "sim/simulation.h"

namespace hallway::harness {
namespace {

using K = config::KeySpec;
using config::KeyBlock;
using localizer::rad_to_deg;

const sim::SimConfig& robot_defaults() {
  static const sim::SimConfig s;
  return s;
}

}  // namespace

const KeyBlock& robot_keys() {
  const sim::KobukiDef& r = robot_defaults().robot;
  static const KeyBlock b{
      "robot",
      "The base's limits: a TurtleBot2 (Kobuki) or any differential base",
      {
          K::choice("model", "turtlebot2", {"turtlebot2", "generic"})
              .about("turtlebot2: the Kobuki's limits (0.7 m/s, 180 deg/s); generic: any differential base")
              .eg("generic"),
          K::number("max_speed_mps", "m/s", r.max_speed_mps)
              .above(0.0, 5.0)
              .also("at most 0.7 for model turtlebot2")
              .about("top speed")
              .eg("0.5"),
          K::number("max_turn_rate_deg_s", "deg/s", rad_to_deg(r.max_turn_rate_rad_s))
              .above(0.0, 720.0)
              .also("at most 180 for model turtlebot2")
              .about("top turn rate")
              .eg("90"),
          K::number("max_accel_mps2", "m/s²", r.max_accel_mps2).above(0.0, 10.0).about("acceleration limit").eg("0.5"),
          K::number("max_turn_accel_deg_s2", "deg/s²", rad_to_deg(r.max_turn_accel_rad_s2))
              .above(0.0, 3600.0)
              .about("angular acceleration limit")
              .eg("180"),
          K::number("body_radius_m", "m", r.body_radius_m)
              .in(0.05, 1.0)
              .about("the round body's radius (collisions)")
              .eg("0.25"),
      }};
  return b;
}

const KeyBlock& encoder_keys() {
  const sim::EncoderDef& e = robot_defaults().encoders;
  static const KeyBlock b{"encoders",
                          "Wheel encoder errors",
                          {
                              K::number("scale_sigma", "", e.scale_sigma)
                                  .in(0.0, 0.2)
                                  .about("σ of each wheel's scale error, drawn once per run")
                                  .eg("0.005"),
                              K::number("slip_sigma_sqrt_m", "m/√m", e.slip_sigma_sqrt_m)
                                  .in(0.0, 0.5)
                                  .about("random-walk slip per square root of the distance travelled")
                                  .eg("0.01"),
                              K::number("rot_var_per_rad", "rad²/rad", e.rot_var_per_rad)
                                  .in(0.0, 1.0)
                                  .about("α1: heading variance per radian turned (an increment's noise)")
                                  .eg("0.002"),
                              K::number("rot_var_per_m", "rad²/m", e.rot_var_per_m)
                                  .in(0.0, 1.0)
                                  .about("α2: heading variance per metre driven")
                                  .eg("0.0005"),
                              K::number("trans_var_per_m", "m²/m", e.trans_var_per_m)
                                  .in(0.0, 1.0)
                                  .about("α3: distance variance per metre driven")
                                  .eg("0.0004"),
                              K::number("trans_var_per_rad", "m²/rad", e.trans_var_per_rad)
                                  .in(0.0, 1.0)
                                  .about("α4: distance variance per radian turned")
                                  .eg("0.0001"),
                              K::number("slip", "", e.slip)
                                  .in(-0.5, 0.5)
                                  .about("systematic distance error: odometry reports 1 + slip times the distance")
                                  .eg("0.01"),
                          }};
  return b;
}

const KeyBlock& gyro_keys() {
  const sim::GyroDef& g = robot_defaults().gyro;
  static const KeyBlock b{
      "gyro",
      "The base's yaw-rate gyro",
      {
          K::number("noise_sigma_deg_s", "deg/s", rad_to_deg(g.noise_sigma_rad_s))
              .in(0.0, 10.0)
              .about("white noise of each rate sample")
              .eg("0.2"),
          K::number("bias_deg_s", "deg/s", rad_to_deg(g.bias_rad_s)).in(-10.0, 10.0).about("constant bias").eg("0.05"),
          K::number("bias_sigma_deg_s", "deg/s", rad_to_deg(g.bias_sigma_rad_s))
              .in(0.0, 10.0)
              .about("σ of the run-to-run bias, drawn once per run")
              .eg("0.02"),
      }};
  return b;
}

namespace {

// The scanner: its model, geometry, rate, range and eq 6's noise, and its mount.
std::vector<K> scanner_rows() {
  const sim::LidarDef& l = robot_defaults().lidar;
  return {
      K::choice("model", "lms111", {"lms111", "generic"})
          .about("lms111: the LMS111's resolutions, rates and 20 m; generic: any scanner")
          .eg("generic"),
      K::number("resolution_deg", "deg", rad_to_deg(l.resolution_rad))
          .above(0.0, 10.0)
          .also("0.25 or 0.5 for model lms111")
          .about("angle between beams")
          .eg("0.25"),
      K::number("fov_deg", "deg", rad_to_deg(l.fov_rad))
          .in(1.0, 360.0)
          .also("at most 270 for model lms111")
          .about("field of view: the first beam to the last")
          .eg("180"),
      K::number("first_angle_deg", "deg", 0.0)
          .no_default()
          .in(-360.0, 360.0)
          .about("the first beam's bearing; absent: the field of view is centred ahead")
          .eg("-90"),
      K::number("rate_hz", "Hz", l.rate_hz)
          .in(1.0, 100.0)
          .also("25 or 50 for model lms111")
          .about("scans per second")
          .eg("50"),
      K::number("range_min_m", "m", l.range_min_m)
          .in(0.0, 300.0)
          .also("below range_max_m")
          .about("closer returns are no-returns")
          .eg("0.1"),
      K::number("range_max_m", "m", l.range_max_m)
          .above(0.0, 300.0)
          .also("at most 20 for model lms111")
          .about("farthest return; no-returns read this value")
          .eg("10"),
      K::number("range_sigma_m", "m", l.range_sigma_m)
          .in(0.0, 1.0)
          .about("σ of the range error ε_ρ (eq 6) at range 0")
          .eg("0.02"),
      K::number("bearing_sigma_deg", "deg", rad_to_deg(l.bearing_sigma_rad))
          .in(0.0, 5.0)
          .about("σ of the bearing error ε_β (eq 6)")
          .eg("0.05"),
      K::number("systematic_m", "m", l.systematic_m).in(0.0, 0.1).about("bound of a fixed per-beam bias").eg("0.01"),
      [&] {
        K k = K::numbers("mount", 3, "m, m, deg")
                  .about("the laser on the base [x, y, yaw]; |x|, |y| <= 2 m, |yaw| <= 360 deg")
                  .eg("[0.15, 0, 0]");
        k.default_text = "[" + config::number_text(l.T_base_laser.x) + ", " + config::number_text(l.T_base_laser.y) +
                         ", " + config::number_text(rad_to_deg(l.T_base_laser.theta)) + "]";
        return k;
      }(),
  };
}

// The beam model's terms (sim/lidar.h BeamModel), all 0 by default.
std::vector<K> beam_model_rows() {
  const sim::BeamModel& m = robot_defaults().lidar.beam_model;
  return {
      K::number("range_sigma_per_m", "m/m", m.range_sigma_per_m)
          .in(0.0, 0.1)
          .about("growth of that σ per metre of range")
          .eg("0.002"),
      K::number("short_rate", "", m.short_rate)
          .in(0.0, 1.0)
          .about("z_short: probability of a short return (beam model)")
          .eg("0.01"),
      K::number("short_lambda_per_m", "1/m", m.short_lambda_per_m)
          .above(0.0, 100.0)
          .about("λ_short: the short returns' exponential")
          .eg("0.5"),
      K::number("random_rate", "", m.random_rate)
          .in(0.0, 1.0)
          .also("short_rate + random_rate at most 1")
          .about("z_rand: probability of a reading uniform in [0, range_max_m)")
          .eg("0.005"),
      K::number("dropout", "", m.dropout)
          .in(0.0, 1.0)
          .about("no-return probability of a near surface at normal incidence")
          .eg("0.01"),
      K::number("dropout_per_range", "", m.dropout_per_range)
          .in(0.0, 1.0)
          .about("added no-return probability per unit of range / range_max_m")
          .eg("0.2"),
      K::number("dropout_per_incidence", "", m.dropout_per_incidence)
          .in(0.0, 1.0)
          .about("added no-return probability per unit of 1 - cos(incidence)")
          .eg("0.3"),
  };
}

}  // namespace

const KeyBlock& lidar_keys() {
  static const KeyBlock b{"lidar", "The laser scanner: a SICK LMS111 or any planar scanner, and its beam model", [] {
                            std::vector<K> rows = scanner_rows();
                            const std::vector<K> beam = beam_model_rows();
                            rows.insert(rows.end() - 1, beam.begin(), beam.end());  // the mount last
                            return rows;
                          }()};
  return b;
}

}  // namespace hallway::harness
