// SICK LMS111 by ray casting: one Box2D ray cast per beam, closest hit.
//
// Noise follows eq 6 of the paper: the beam leaves at β_i + ε_β and the sensor reports range
// ρ_i + ε_ρ at the nominal bearing β_i, with ε_ρ ~ N(0, σ_ρ²) and ε_β ~ N(0, σ_β²). Datasheet
// defaults: statistical range error 12 mm (1σ); the datasheet states no angular error, so σ_β
// defaults to a small 0.01 deg (an encoder jitter well below the 0.5 deg step). An optional
// systematic error draws one fixed range bias per beam, uniform in ±systematic, once per run
// (the datasheet's "up to 30 mm"; off by default).
// Returns outside [range_min, range_max] are no-returns, reported as range_max.
// The scan is taken at one instant (the robot pose at the scan stamp): at 0.7 m/s and 25 Hz the
// robot moves 2.8 cm during a sweep, which this model ignores.
#pragma once

#include <box2d/box2d.h>

#include <random>
#include <vector>

#include "localizer/laser_scan.h"
#include "localizer/pose2.h"

namespace hallway::sim {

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

  int beams() const { return int(std::lround(fov_rad / resolution_rad)) + 1; }
};

class Lidar {
 public:
  Lidar(const LidarDef& def, std::mt19937_64& rng);
  // Casts every beam from the laser at T_world_base; every fixture but the robot's (walls, clutter,
  // people) is seen.
  localizer::LaserScan scan(const b2World& world, const localizer::Pose2& T_world_base, double stamp_s);
  const LidarDef& def() const { return def_; }

 private:
  LidarDef def_;
  std::mt19937_64& rng_;
  std::vector<double> bias_;
};

// The closest hit along a ray of any fixture but the robot's, or a negative value when nothing is
// within max_m.
double cast_ray(const b2World& world, const Eigen::Vector2d& from, double angle_rad, double max_m);

}  // namespace hallway::sim
