// The twin of a real log (`hallway twin DATASET_DIR`): a simulation calibrated from the log itself.
// What is taken from the data, and from which part of it (the held-out keyframes are the scoring
// reference, never fitting data, so only the even-numbered keyframes are read here):
// - world: the map of the even keyframes (replay/keyframe_map.h, the replay's own map), with the
//   occupied cells within the body radius of the trajectory cleared (the robot drove there, so
//   what the map holds there was a person or noise, and a simulated body would stick on it);
// - route: the corrected poses of the even keyframes, densified with the log's odometry between
//   two of them (the odometry increment, with the keyframes' correction spread linearly in time);
// - lidar: the first scan's beam count, first angle and resolution, the median scan interval, the
//   log's no-return value as the maximum range, the mount of the log's scans;
// - base: the route's 99th-percentile speed and turn rate times 1.5 (turn rate at least 60 deg/s,
//   at or above the route's default turn-in-place rate) as a generic differential base;
// - noise: twin_sensor_fit.cpp (the beam model) and twin_odometry_fit.cpp (the odometry model),
//   each value with its bootstrap spread (σ over resamples of the scans or keyframe pairs).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "harness/formats/dataset.h"
#include "localizer/occupancy_grid.h"
#include "localizer/pose2.h"
#include "sim/path_tracker.h"

namespace hallway::harness {

// A fitted value and its spread: the standard deviation of the estimate over bootstrap resamples.
struct Fitted {
  double value = 0.0;
  double spread = 0.0;
};

// The beam model of sim/lidar.h fitted from the even keyframes' scans at their corrected poses:
// each reading against the range a noiseless ray cast in the twin world gives (r*), classified as
// Probabilistic Robotics' beam model does (ch. 6.3): a hit within a gate of r* (4 σ of its range
// bin, at least 0.1 m), a short return before it, a no-return where r* exists, a random reading
// (beyond the gate, or where the ray hits nothing). Hits give σ per range bin and σ(r) = σ₀ + σ₁ r by
// weighted least squares; short returns z_short and λ_short (the maximum-likelihood λ of the
// exponential truncated at each reading's r*); no-returns a linear probability model in
// r*/range_max and 1 − cos(incidence).
struct SensorFit {
  int beams = 0;
  double first_angle_rad = 0.0;
  double resolution_rad = 0.0;
  double rate_hz = 0.0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  localizer::Pose2 T_base_laser;
  Fitted range_sigma_m, range_sigma_per_m, short_rate, short_lambda_per_m, random_rate, dropout, dropout_per_range,
      dropout_per_incidence;
  double mean_hit_residual_m = 0.0;  // reported, not simulated (the map's walls sit at cell edges)
  std::size_t scans = 0, readings = 0, hits = 0, shorts = 0, randoms = 0, no_returns = 0;
};

// The odometry model of sim/wheel_odometry.h fitted from consecutive even keyframes: the log's raw
// odometry increment against the corrected one. slip = Σ(chord_odom − chord_true) / Σ chord_true;
// α1, α2 by least squares of the heading error² on (|Δθ| turned, |Δs| driven), α3, α4 of the
// distance error² (less the slip's part) on (|Δs|, |Δθ|), each without intercept and ≥ 0.
struct OdometryFit {
  Fitted rot_var_per_rad, rot_var_per_m, trans_var_per_m, trans_var_per_rad, slip;
  std::size_t pairs = 0;
};

struct TwinConfig {
  double map_resolution_m = 0.05;
  double body_radius_m = 0.15;      // the twin base's body; cells within it of the route are cleared
  int bootstrap = 100;              // resamples for the spreads
  std::size_t max_fit_scans = 400;  // even keyframes whose scans fit the beam model (evenly spaced)
};

struct TwinFit {
  std::string dataset;
  localizer::OccupancyGrid world;
  std::size_t cleared_cells = 0;
  std::vector<sim::TimedPose> trajectory;  // map frame; t = 0 at the first keyframe's scan
  double t0_stamp_s = 0.0;                 // that scan's stamp
  double max_speed_mps = 0.0;
  double max_turn_rate_rad_s = 0.0;
  SensorFit sensor;
  OdometryFit odometry;
};

// Throws LogError (naming the dataset) when it has fewer than 4 even keyframes or no scans.
TwinFit fit_twin(const Dataset& dataset, const TwinConfig& config = {});

// The parts, for tests.
std::vector<sim::TimedPose> twin_trajectory(const Dataset& dataset, double& t0_stamp_s);
OdometryFit fit_odometry(const Dataset& dataset, int bootstrap_resamples);
SensorFit fit_sensor(const Dataset& dataset, const localizer::OccupancyGrid& world, const TwinConfig& config);

}  // namespace hallway::harness
