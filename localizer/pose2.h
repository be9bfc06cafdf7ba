// SE(2) poses. REP-103 axes: x forward, y left, yaw counter-clockwise, radians.
// Naming: T_a_b maps coordinates in frame b into frame a, so T_map_base * T_base_laser = T_map_laser.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace hallway::localizer {

constexpr double kPi = 3.14159265358979323846;

// constexpr, so a default member can say `deg_to_rad(270.0)` instead of a decimal literal.
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::fmod(a, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  if (a > kPi) a -= 2.0 * kPi;
  return a;
}

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // rad

  Eigen::Vector2d translation() const { return {x, y}; }

  // Maps a point given in this pose's frame into the parent frame.
  Eigen::Vector2d transform(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
  }

  Pose2 inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-c * x - s * y, s * x - c * y, wrap_angle(-theta)};
  }
};

// Composition a ⊕ b (the paper's ⊗ in fig 2): b expressed in a's frame, result in a's parent frame.
inline Pose2 operator*(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrap_angle(a.theta + b.theta)};
}

// The relative motion from a to b: a⁻¹ ⊕ b.
inline Pose2 between(const Pose2& a, const Pose2& b) { return a.inverse() * b; }

// a and b within max_m of each other in translation and max_rad in heading (wrapped).
inline bool within(const Pose2& a, const Pose2& b, double max_m, double max_rad) {
  return std::hypot(a.x - b.x, a.y - b.y) <= max_m && std::abs(wrap_angle(a.theta - b.theta)) <= max_rad;
}

}  // namespace hallway::localizer
