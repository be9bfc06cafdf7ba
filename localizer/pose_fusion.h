// Pose fusion of Algorithm 3: what the localizer outputs once it has the CSM pose and the odometry
// prediction.
//
// Eq 10 (the paper): in a long straight scene (X, Y, θ) = p (X, Y, θ)_csm + (1 − p) (X, Y, θ)_inter.
// We read (X, Y, θ)_inter, the pose "from the odometer and internal sensors", as the odometry
// prediction of this scan: the previous output composed with the odometry increment since then
// (OdometryPredictor), so eq 10 is a constant-gain filter between CSM and dead reckoning. X and Y
// are averaged linearly; θ on the circle, as the direction of p (cos, sin)_csm + (1 − p)(cos, sin)_inter
// (a linear mean of −179 deg and 179 deg would point the wrong way).
//
// Information-weighted fusion (ours, beyond the paper). One scalar p trusts CSM equally in every
// direction, although in a corridor CSM is exact across the axis and in heading and blind only
// along the axis. CsmResult::covariance (Olson's estimate from the score distribution) says which
// direction is which, so we fuse as a Kalman filter whose measurement is the CSM pose: the
// prediction carries a covariance P, propagated through the odometry increment with a simple
// noise model (variance growing with distance travelled and angle turned, plus a floor per
// increment); the CSM pose has covariance R = scale · CsmResult::covariance + floor²; the gain
// K = P (P + R)⁻¹ takes CSM where R is small and keeps the odometry where the scan is degenerate
// (a flat score along the corridor gives R of about the window's variance along that axis only).
#pragma once

#include <Eigen/Core>

#include "pose2.h"

namespace hallway::localizer {

// Odometry increment noise, in the robot frame of the increment's start.
// The defaults are those of a wheeled robot's odometry at its worst plausible, not of the simulator:
// they are also eq 2's prior (tracking.h), and a prior more confident than the odometry makes the
// matcher refuse true corrections. Checked against the raw odometry of the ACES and Intel logs
// (between consecutive corrected keyframes), whose errors the previous, far smaller defaults
// understated: that model described a gyro-aided Kobuki in simulation, not a robot in a building
// (docs/measured-notes.md).
struct OdometryNoiseModel {
  double translation_sigma_per_sqrt_m = 0.10;  // along and across, m per √(m travelled)
  double rotation_sigma_per_sqrt_m = 0.05;     // rad per √(m travelled)
  double rotation_sigma_per_sqrt_rad = 0.20;   // rad per √(rad turned)
  double translation_floor_m = 0.005;          // per increment (a scan), m
  double rotation_floor_rad = 0.002;           // per increment, rad
};

// p = 0.3: the paper calls p "an empirical threshold, considered to be variable"; 0.3 was the best
// of a sweep over p on corridor70, confirmed on more seeds (docs/measured-notes.md). In simulation
// eq 10 works mostly on CSM's lattice: its poses are whole cells (5 cm) from the prediction, so
// odometry drift is corrected in 5 cm jumps, and p < 1 shrinks the jumps.
struct FusionConfig {
  double p = 0.3;  // eq 10: weight of the CSM pose in a long straight scene, [0, 1]
  // Information-weighted fusion:
  OdometryNoiseModel odometry;
  double csm_covariance_scale = 1.0;          // R = scale · CsmResult::covariance + floor²
  double csm_translation_floor_m = 0.005;     // added to R's translation σ, m
  double csm_rotation_floor_rad = 0.001;      // added to R's rotation σ, rad
  double initial_translation_sigma_m = 0.02;  // P at reset (a known start pose), m
  double initial_rotation_sigma_rad = 0.005;  // rad
};

// Weighted mean of two angles on the circle: the direction of w·e^{ia} + (1 − w)·e^{ib}. When
// the two cancel (opposite angles, w = ½) returns b.
double circular_mean(double a_rad, double b_rad, double weight_a);

// Eq 10: p · csm + (1 − p) · predicted, θ by circular_mean.
Pose2 fuse_eq10(const Pose2& T_map_base_csm, const Pose2& T_map_base_predicted, double p);

struct GaussianPose {
  Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // (x, y, θ) in the map frame
};

// Covariance of an odometry increment (robot frame at its start).
Eigen::Matrix3d odometry_increment_covariance(const Pose2& increment, const OdometryNoiseModel& model);

// pose ⊕ increment with first-order covariance propagation (J_pose P J_poseᵀ + J_inc Q J_incᵀ).
GaussianPose propagate(const GaussianPose& from, const Pose2& increment, const Eigen::Matrix3d& increment_covariance);

struct InformationFusionResult {
  GaussianPose fused;
  Eigen::Matrix3d gain = Eigen::Matrix3d::Zero();        // K
  Eigen::Vector3d innovation = Eigen::Vector3d::Zero();  // measured ⊖ predicted (x, y, wrapped θ)
};

// One Kalman update with the CSM pose as a direct measurement of the pose (Joseph form).
InformationFusionResult fuse_information(const GaussianPose& predicted, const Pose2& measured,
                                         const Eigen::Matrix3d& measurement_covariance);

// R of the CSM pose from CsmResult::covariance and the config (scale and floors).
Eigen::Matrix3d csm_measurement_covariance(const Eigen::Matrix3d& csm_covariance, const FusionConfig& config);

}  // namespace hallway::localizer
