// The laser scanner by ray casting: one ray cast per beam (sim/ray_caster.h), closest hit. The defaults are a
// SICK LMS111; any planar scanner is a LidarDef too (beam count from the field of view and the
// resolution, the first beam's angle, range limits, rate).
//
// Noise follows eq 6 of the paper: the beam leaves at β_i + ε_β and the sensor reports range
// ρ_i + ε_ρ at the nominal bearing β_i, with ε_ρ ~ N(0, σ_ρ²) and ε_β ~ N(0, σ_β²). Datasheet
// defaults: statistical range error 12 mm (1σ); the datasheet states no angular error, so σ_β
// defaults to a small 0.01 deg (an encoder jitter well below the 0.5 deg step). An optional
// systematic error draws one fixed range bias per beam, uniform in ±systematic, once per run
// (the datasheet's "up to 30 mm"; off by default).
// Returns outside [range_min, range_max] are no-returns, reported as range_max.
// The beam model (BeamModel below, off by default) adds what a real scanner does beyond eq 6.
// The scan is taken at one instant (the robot pose at the scan stamp): at 0.7 m/s and 25 Hz the
// robot moves 2.8 cm during a sweep, which this model ignores.
#pragma once

#include <boost/random/normal_distribution.hpp>
#include <optional>
#include <random>
#include <vector>

#include "localizer/laser_scan.h"
#include "localizer/pose2.h"
#include "sim/ray_caster.h"

namespace hallway::sim {

// The beam model of Thrun, Burgard and Fox, Probabilistic Robotics (2005), ch. 6.3: a reading is
// a hit (the true range plus Gaussian noise, here with a σ that grows with range), a short return
// (something unmapped in front of the surface: truncated exponential on [0, true range)), a
// maximum-range reading (a no-return), or a random reading (uniform on [0, range_max)).
// The no-return probability depends on the true range and the incidence angle (a far or grazing
// surface returns too little light): dropout + dropout_per_range · r/range_max + dropout_per_incidence
// · (1 − cos incidence), clamped to [0, 1]. A beam that hits nothing is a no-return unless it is a
// random reading. Every term is 0 by default, and then no random number is drawn for it, so
// scenarios without them keep their noise bit for bit.
struct BeamModel {
  double range_sigma_per_m = 0.0;      // σ_ρ(r) = LidarDef::range_sigma_m + this · r
  double short_rate = 0.0;             // z_short: probability of a short return
  double short_lambda_per_m = 1.0;     // λ_short of the exponential
  double random_rate = 0.0;            // z_rand: probability of a random reading
  double dropout = 0.0;                // no-return probability at range 0, normal incidence
  double dropout_per_range = 0.0;      // added per unit of r / range_max
  double dropout_per_incidence = 0.0;  // added per unit of 1 − cos(incidence)

  // Whether a reading's kind is drawn at all (any rate above 0).
  bool draws() const {
    return short_rate > 0.0 || random_rate > 0.0 || dropout > 0.0 || dropout_per_range > 0.0 ||
           dropout_per_incidence > 0.0;
  }
  // The no-return probability of a hit at range r of a scanner reaching range_max.
  double dropout_probability(double r, double range_max, double cos_incidence) const;
};

struct LidarDef {
  double fov_rad = localizer::deg_to_rad(270.0);
  // 0.5 deg (541 beams; or 0.25 deg, 1081) rounded to 14 digits, 950 ulps off deg_to_rad(0.5): every
  // scenario without a `lidar:` block has scanned with this value, so it stays (the exact value
  // changes the localizers' bearings in the last digits, and so every run's poses).
  double resolution_rad = localizer::deg_to_rad(0.5);
  double rate_hz = 25.0;  // 25 or 50
  double range_min_m = 0.5;
  double range_max_m = 20.0;
  double range_sigma_m = 0.012;  // ε_ρ
  // ε_β, 0.01 deg rounded to 6 digits: the exact deg_to_rad(0.01) would change every run's noise.
  double bearing_sigma_rad = localizer::deg_to_rad(0.01);
  double systematic_m = 0.0;  // per-beam fixed bias bound
  localizer::Pose2 T_base_laser{0.10, 0.0, 0.0};
  // The first beam's bearing; absent: the field of view is centred ahead (-fov/2). A real
  // scanner's is often not: CARMEN's 180-beam logs start at -90 deg and end at +89 deg.
  std::optional<double> first_angle_rad;
  BeamModel beam_model;

  double angle_min_rad() const { return first_angle_rad ? *first_angle_rad : -0.5 * fov_rad; }
  int beams() const { return int(std::lround(fov_rad / resolution_rad)) + 1; }
};

class Lidar {
 public:
  Lidar(const LidarDef& def, std::mt19937_64& rng);
  // Casts every beam from the laser at T_world_base; every fixture but the robot's (walls, clutter,
  // people) is seen.
  localizer::LaserScan scan(RayCaster& caster, const localizer::Pose2& T_world_base, double stamp_s);
  const LidarDef& def() const { return def_; }

 private:
  LidarDef def_;
  std::mt19937_64& rng_;
  std::vector<double> bias_;
  // N(0, 1) by Boost's ziggurat (Marsaglia and Tsang 2000): twice as fast as libstdc++'s polar
  // method, which spends a log and a sqrt per pair, and the same draws with any standard library.
  boost::random::normal_distribution<double> n01_{0.0, 1.0};

  // One reading of beam i whose noiseless ray hit at `hit` m (negative: nothing) at incidence
  // cos_incidence; z is the beam's N(0, 1) range draw.
  double reading(int i, double hit, double cos_incidence, double z);
};

}  // namespace hallway::sim
