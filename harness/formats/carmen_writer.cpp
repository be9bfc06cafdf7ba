// The CARMEN lines hallway writes (sensors.clf, the external-localizer protocol, csm.clf): ODOM,
// ROBOTLASER1 and PARAM, in the format carmen_log.cpp reads back.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

#include "harness/formats/carmen_log.h"

namespace hallway::harness {
namespace {

void append_fixed(std::string& out, double v, int decimals) {
  if (v == 0.0) v = 0.0;  // no "-0.000"
  char buffer[512];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, decimals);
  out.append(buffer, result.ptr);
}

void append_fields(std::string& out, std::initializer_list<double> values, int decimals) {
  for (double v : values) {
    out += ' ';
    append_fixed(out, v, decimals);
  }
}

void append_stamp_tail(std::string& out, double stamp_s) {
  append_fields(out, {stamp_s}, 6);
  out += " hallway";
  append_fields(out, {stamp_s}, 6);
  out += '\n';
}

}  // namespace

OdomVelocity odometry_velocity(const localizer::Pose2& from, double from_s, const localizer::Pose2& to, double to_s) {
  const double dt = to_s - from_s;
  if (!(dt > 0.0)) return {};
  const localizer::Pose2 d = localizer::between(from, to);
  return {std::copysign(std::hypot(d.x, d.y), d.x) / dt, localizer::wrap_angle(to.theta - from.theta) / dt};
}

void write_carmen_odom_line(std::string& out, const localizer::Pose2& pose, double stamp_s, double tv_mps,
                            double rv_radps) {
  out += "ODOM";
  append_fields(out, {pose.x, pose.y, pose.theta}, 9);  // 9 decimals: metricEvaluator agrees to the last digit
  append_fields(out, {tv_mps, rv_radps, 0.0}, 6);
  append_stamp_tail(out, stamp_s);
}

void write_carmen_robotlaser1_line(std::string& out, const localizer::LaserScan& scan, const localizer::Pose2& pose) {
  const std::size_t n = scan.ranges_m.size();
  const double max_range = std::isfinite(scan.range_max_m) ? scan.range_max_m : 0.0;
  const double fov = n > 1 ? double(n - 1) * scan.angle_increment_rad : 0.0;
  out += "ROBOTLASER1 0";
  append_fields(out, {scan.angle_min_rad, fov, scan.angle_increment_rad}, 9);
  append_fields(out, {max_range}, 3);
  out += " 0 0 ";
  out += std::to_string(n);
  for (float r : scan.ranges_m) append_fields(out, {std::isfinite(r) ? double(r) : max_range}, 3);
  out += " 0";
  const localizer::Pose2 laser = pose * scan.T_base_laser;  // CARMEN's laser pose: the laser's centre
  append_fields(out, {laser.x, laser.y, laser.theta, pose.x, pose.y, pose.theta}, 9);
  append_fields(out, {0.0, 0.0, 0.0, 0.0, 0.0}, 6);
  append_stamp_tail(out, scan.stamp_s);
}

void write_carmen_param_line(std::string& out, const std::string& name, double value, double stamp_s) {
  out += "PARAM " + name;
  append_fields(out, {value}, 6);
  append_stamp_tail(out, stamp_s);
}

}  // namespace hallway::harness
