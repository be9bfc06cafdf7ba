#include "localizer/pose_fusion.h"

#include <Eigen/LU>
#include <cmath>

namespace hallway::localizer {

double circular_mean(double a_rad, double b_rad, double weight_a) {
  const double s = weight_a * std::sin(a_rad) + (1.0 - weight_a) * std::sin(b_rad);
  const double c = weight_a * std::cos(a_rad) + (1.0 - weight_a) * std::cos(b_rad);
  if (std::hypot(s, c) < 1e-12) return wrap_angle(b_rad);
  return std::atan2(s, c);
}

Pose2 fuse_eq10(const Pose2& T_map_base_csm, const Pose2& T_map_base_predicted, double p) {
  const Pose2& csm = T_map_base_csm;
  const Pose2& predicted = T_map_base_predicted;
  return {p * csm.x + (1.0 - p) * predicted.x, p * csm.y + (1.0 - p) * predicted.y,
          circular_mean(csm.theta, predicted.theta, p)};
}

Eigen::Matrix3d odometry_increment_covariance(const Pose2& increment, const OdometryNoiseModel& model) {
  const double d = std::hypot(increment.x, increment.y), turn = std::abs(increment.theta);
  const double var_t = model.translation_sigma_per_sqrt_m * model.translation_sigma_per_sqrt_m * d +
                       model.translation_floor_m * model.translation_floor_m;
  const double var_r = model.rotation_sigma_per_sqrt_m * model.rotation_sigma_per_sqrt_m * d +
                       model.rotation_sigma_per_sqrt_rad * model.rotation_sigma_per_sqrt_rad * turn +
                       model.rotation_floor_rad * model.rotation_floor_rad;
  return Eigen::Vector3d(var_t, var_t, var_r).asDiagonal();
}

GaussianPose propagate(const GaussianPose& from, const Pose2& increment, const Eigen::Matrix3d& increment_covariance) {
  const double c = std::cos(from.pose.theta), s = std::sin(from.pose.theta);
  Eigen::Matrix3d J_pose = Eigen::Matrix3d::Identity();
  J_pose(0, 2) = -s * increment.x - c * increment.y;
  J_pose(1, 2) = c * increment.x - s * increment.y;
  Eigen::Matrix3d J_inc = Eigen::Matrix3d::Identity();
  J_inc.topLeftCorner<2, 2>() << c, -s, s, c;
  GaussianPose to;
  to.pose = from.pose * increment;
  to.covariance = J_pose * from.covariance * J_pose.transpose() + J_inc * increment_covariance * J_inc.transpose();
  return to;
}

InformationFusionResult fuse_information(const GaussianPose& predicted, const Pose2& measured,
                                         const Eigen::Matrix3d& measurement_covariance) {
  const Eigen::Matrix3d& R = measurement_covariance;
  InformationFusionResult out;
  const Eigen::Matrix3d& P = predicted.covariance;
  out.innovation = {measured.x - predicted.pose.x, measured.y - predicted.pose.y,
                    wrap_angle(measured.theta - predicted.pose.theta)};
  out.gain = P * (P + R).inverse();
  const Eigen::Vector3d dx = out.gain * out.innovation;
  out.fused.pose = {predicted.pose.x + dx.x(), predicted.pose.y + dx.y(), wrap_angle(predicted.pose.theta + dx.z())};
  const Eigen::Matrix3d I_K = Eigen::Matrix3d::Identity() - out.gain;
  out.fused.covariance = I_K * P * I_K.transpose() + out.gain * R * out.gain.transpose();
  out.fused.covariance = 0.5 * (out.fused.covariance + out.fused.covariance.transpose());
  return out;
}

Eigen::Matrix3d csm_measurement_covariance(const Eigen::Matrix3d& csm_covariance, const FusionConfig& config) {
  Eigen::Matrix3d R = config.csm_covariance_scale * csm_covariance;
  R(0, 0) += config.csm_translation_floor_m * config.csm_translation_floor_m;
  R(1, 1) += config.csm_translation_floor_m * config.csm_translation_floor_m;
  R(2, 2) += config.csm_rotation_floor_rad * config.csm_rotation_floor_rad;
  return R;
}

}  // namespace hallway::localizer
