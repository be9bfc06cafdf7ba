#include "harness/formats/carmen_log.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <memory>
#include <string_view>
#include <system_error>

#include "config/input_file.h"

namespace hallway::harness {
namespace {

using localizer::LaserScan;
using localizer::Pose2;
using Tokens = std::vector<std::string_view>;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

void tokenize(std::string_view line, Tokens& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t begin = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > begin) out.push_back(line.substr(begin, i - begin));
  }
}

// The tokens of one line with what is needed to report a problem with them.
class LineFields {
 public:
  LineFields(const Tokens& tokens, const std::string& path, std::size_t line)
      : tokens_(tokens), path_(path), line_(line) {}

  std::size_t size() const { return tokens_.size(); }
  std::string_view type() const { return tokens_[0]; }
  std::string_view token(std::size_t i) const { return tokens_[i]; }

  [[noreturn]] void fail(const std::string& what) const {
    throw LogError(path_ + ":" + std::to_string(line_) + ": " + what);
  }

  double number(std::size_t i) const {
    const std::string_view t = tokens_[i];
    double value = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc() || end != t.data() + t.size()) {
      fail(std::string(type()) + " token " + std::to_string(i + 1) + " is not a number: '" + std::string(t) + "'");
    }
    // nan and inf parse as numbers, but no reading, pose or stamp of a log is either: a nan stamp
    // would break the sorted stamp index, a nan range or pose every match.
    if (!std::isfinite(value)) {
      fail(std::string(type()) + " token " + std::to_string(i + 1) + " is not finite: '" + std::string(t) + "'");
    }
    return value;
  }

  // A non-negative integer count at token i, named `what` in messages.
  std::size_t count(std::size_t i, const char* what) const {
    const std::string_view t = tokens_[i];
    long long value = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc() || end != t.data() + t.size()) {
      fail(std::string(type()) + " " + what + " is not an integer: '" + std::string(t) + "'");
    }
    if (value < 0) fail(std::string(type()) + " " + what + " is negative: " + std::string(t));
    return static_cast<std::size_t>(value);
  }

  void expect_at_least(std::size_t n) const {
    if (size() < n) {
      fail(std::string(type()) + " expects at least " + std::to_string(n) + " tokens, got " + std::to_string(size()));
    }
  }

  void expect_size(std::size_t n, const std::string& why) const {
    if (size() != n) {
      fail(std::string(type()) + " expects " + std::to_string(n) + " tokens" + why + ", got " + std::to_string(size()));
    }
  }

  // A pose (x, y, theta) within ±kMaxLogPositionM and ±kMaxLogHeadingRad: finite but 1e300
  // odometry would overflow every cell index downstream.
  Pose2 pose(std::size_t i) const {
    const Pose2 p{number(i), number(i + 1), number(i + 2)};
    if (std::abs(p.x) > kMaxLogPositionM || std::abs(p.y) > kMaxLogPositionM)
      fail(std::string(type()) + " tokens " + std::to_string(i + 1) + "-" + std::to_string(i + 2) +
           ": a position beyond ±1e6 m");
    if (std::abs(p.theta) > kMaxLogHeadingRad)
      fail(std::string(type()) + " token " + std::to_string(i + 3) + ": a heading beyond ±1e4 rad");
    return p;
  }

  // Readings: finite (number()) and not negative; a reading beyond the sensor's range stays as
  // written and is a no-return by LaserScan::range_max_m.
  std::vector<float> ranges(std::size_t first, std::size_t n) const {
    std::vector<float> r(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double v = number(first + k);
      if (v < 0.0)
        fail(std::string(type()) + " reading " + std::to_string(k + 1) + " is negative: " + std::to_string(v));
      r[k] = static_cast<float>(std::min(v, double(std::numeric_limits<float>::max())));
    }
    return r;
  }

 private:
  const Tokens& tokens_;
  const std::string& path_;
  std::size_t line_;
};

constexpr double kUnstated = -1.0;  // range_max_m marker until the no-return value is assigned

// FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_timestamp host logger_timestamp
CarmenScan parse_flaser(const LineFields& f) {
  f.expect_at_least(2);
  const std::size_t n = f.count(1, "beam count");
  // FLASER's beams span 180 deg from the first to the last: one beam has no angular step.
  if (n < 2) f.fail("FLASER beam count " + std::to_string(n) + ": at least 2 beams are needed");
  f.expect_size(n + 11, " for " + std::to_string(n) + " beams");
  CarmenScan s;
  s.type = CarmenMessage::kFlaser;
  const BeamGeometry g = flaser_beam_geometry(n);
  s.scan.angle_min_rad = g.angle_min_rad;
  s.scan.angle_increment_rad = g.angle_increment_rad;
  s.scan.range_max_m = kUnstated;
  s.scan.ranges_m = f.ranges(2, n);
  s.estimate = f.pose(n + 2);
  s.odom = f.pose(n + 5);
  s.ipc_stamp_s = f.number(n + 8);
  s.logger_stamp_s = f.number(n + 10);
  return s;
}

// The laser block shared by ROBOTLASER1 and RAWLASER: laser_type start_angle field_of_view
// angular_resolution maximum_range accuracy remission_mode num_readings r.. num_remissions rem..
// followed by `tail` tokens. Returns the index of the first tail token.
std::size_t parse_laser_block(const LineFields& f, std::size_t tail, CarmenScan& s) {
  f.expect_at_least(10);
  const std::size_t n = f.count(8, "num_readings");
  if (n == 0) f.fail(std::string(f.type()) + " num_readings 0: a scan needs at least one reading");
  if (n > f.size() - 10) {
    f.expect_size(n + 10 + tail, " for " + std::to_string(n) + " readings");
  }
  const std::size_t k = f.count(9 + n, "num_remissions");
  f.expect_size(n + k + 10 + tail, " for " + std::to_string(n) + " readings and " + std::to_string(k) + " remissions");
  for (std::size_t i : {1, 3, 6, 7}) f.number(i);  // laser_type fov accuracy remission_mode
  s.scan.angle_min_rad = f.number(2);
  s.scan.angle_increment_rad = f.number(4);
  // The beams' bearings come from these two: a resolution of 0 would put every beam on one
  // bearing (a scan of nonsense that still matches somewhere).
  if (!(std::abs(s.scan.angle_min_rad) <= 2.0 * localizer::kPi))
    f.fail(std::string(f.type()) + " start_angle " + std::to_string(s.scan.angle_min_rad) +
           " rad; expected a bearing within ±2π");
  if (!(std::abs(s.scan.angle_increment_rad) >= kMinAngularStepRad &&
        std::abs(s.scan.angle_increment_rad) * double(n - 1) <= 2.0 * localizer::kPi * (1.0 + 1e-6)))
    f.fail(std::string(f.type()) + " angular_resolution " + std::to_string(s.scan.angle_increment_rad) + " rad for " +
           std::to_string(n) +
           " readings; expected a step of at least 1e-4 rad (0.006 deg) whose readings span at most 2π");
  const double max_range = f.number(5);
  s.scan.range_max_m = (std::isfinite(max_range) && max_range > 0.0) ? max_range : kUnstated;
  s.scan.ranges_m = f.ranges(9, n);
  for (std::size_t i = 10 + n; i < 10 + n + k; ++i) f.number(i);  // remissions: checked, unused
  return 10 + n + k;
}

// ROBOTLASER1 <laser block> laser_x laser_y laser_theta robot_x robot_y robot_theta laser_tv
// laser_rv forward_safety_dist side_safty_dist turn_axis ipc_timestamp host logger_timestamp
CarmenScan parse_robotlaser1(const LineFields& f) {
  CarmenScan s;
  s.type = CarmenMessage::kRobotLaser1;
  const std::size_t t = parse_laser_block(f, 14, s);
  const Pose2 laser = f.pose(t);
  s.odom = f.pose(t + 3);
  for (std::size_t i = t + 6; i < t + 11; ++i) f.number(i);
  s.estimate = s.odom;
  s.scan.T_base_laser = localizer::between(s.odom, laser);
  if (s.scan.T_base_laser.translation().norm() > kMaxLaserOffsetM)
    f.fail("ROBOTLASER1 laser pose " + std::to_string(s.scan.T_base_laser.translation().norm()) +
           " m from the robot pose; a laser is mounted on its robot (at most 10 m)");
  s.ipc_stamp_s = f.number(t + 11);
  s.logger_stamp_s = f.number(t + 13);
  return s;
}

// RAWLASER[1-4] <laser block> ipc_timestamp host logger_timestamp
CarmenScan parse_rawlaser(const LineFields& f, const std::optional<Pose2>& last_odom) {
  CarmenScan s;
  s.type = CarmenMessage::kRawLaser;
  const std::size_t t = parse_laser_block(f, 3, s);
  s.has_odom = last_odom.has_value();
  s.odom = last_odom.value_or(Pose2{});
  s.estimate = s.odom;
  s.ipc_stamp_s = f.number(t);
  s.logger_stamp_s = f.number(t + 2);
  return s;
}

// ODOM x y theta tv rv accel ipc_timestamp host logger_timestamp
CarmenOdom parse_odom(const LineFields& f) {
  f.expect_size(10, "");
  CarmenOdom o;
  o.pose = f.pose(1);
  o.tv_mps = f.number(4);
  o.rv_radps = f.number(5);
  o.accel_mps2 = f.number(6);
  o.ipc_stamp_s = f.number(7);
  o.logger_stamp_s = f.number(9);
  return o;
}

bool is_rawlaser(std::string_view type) {
  return type == "RAWLASER" || type == "RAWLASER1" || type == "RAWLASER2" || type == "RAWLASER3" || type == "RAWLASER4";
}

// Parser state across the lines of one file.
class LogParser {
 public:
  LogParser(CarmenLog& log, const CarmenReaderConfig& config) : log_(log), config_(config) {}

  void line(std::string_view text, std::size_t line_no) {
    tokenize(text, tokens_);
    if (tokens_.empty() || tokens_[0][0] == '#') {
      ++log_.comment_lines;
      return;
    }
    const LineFields f(tokens_, log_.path, line_no);
    try {
      message(f, line_no);
    } catch (const LogError& e) {
      if (!config_.skip_bad_lines) throw;
      ++log_.skipped_lines;
      if (log_.skipped_messages.size() < config_.max_kept_messages) {
        log_.skipped_messages.push_back(e.what());
      }
    }
  }

 private:
  void message(const LineFields& f, std::size_t line_no) {
    const std::string_view type = f.type();
    if (type == "ODOM") {
      CarmenOdom o = parse_odom(f);
      o.line = line_no;
      last_odom_ = o.pose;
      log_.records.push_back({CarmenRecord::Kind::kOdom, log_.odoms.size()});
      log_.odoms.push_back(o);
    } else if (type == "FLASER") {
      add_scan(parse_flaser(f), line_no);
    } else if (type == "ROBOTLASER1") {
      add_scan(parse_robotlaser1(f), line_no);
    } else if (is_rawlaser(type)) {
      add_scan(parse_rawlaser(f, last_odom_), line_no);
    } else {
      ++log_.ignored_lines;
      // At most 64 characters of a name kept: a 250 MB "word" (a file of NULs) was copied whole.
      ++log_.ignored_types[std::string(type.substr(0, 64))];
      if (type == "PARAM" && f.size() >= 3) log_.params[std::string(f.token(1))] = std::string(f.token(2));
    }
  }

  void add_scan(CarmenScan s, std::size_t line_no) {
    s.line = line_no;
    s.scan_index = log_.scans.size();
    s.scan.stamp_s = s.ipc_stamp_s;
    s.scan.range_min_m = config_.range_min_m;
    log_.records.push_back({CarmenRecord::Kind::kScan, log_.scans.size()});
    log_.scans.push_back(std::move(s));
  }

  CarmenLog& log_;
  const CarmenReaderConfig& config_;
  Tokens tokens_;
  std::optional<Pose2> last_odom_;
};

// The no-return value of the scans that do not state one (CarmenReaderConfig::no_return_m).
double detect_no_return(const std::vector<LaserScan*>& scans, double min_fraction) {
  float max_reading = -std::numeric_limits<float>::infinity();
  std::size_t total = 0;
  for (const LaserScan* s : scans) {
    total += s->ranges_m.size();
    for (float r : s->ranges_m) {
      if (std::isfinite(r)) max_reading = std::max(max_reading, r);
    }
  }
  std::size_t at_max = 0;
  for (const LaserScan* s : scans) {
    at_max += std::count(s->ranges_m.begin(), s->ranges_m.end(), max_reading);
  }
  if (at_max == 0 || double(at_max) < min_fraction * double(total)) {
    return std::numeric_limits<double>::infinity();
  }
  return max_reading;
}

// Rounded to float, the precision of LaserScan::ranges_m, so that equal readings compare equal.
double as_range_threshold(double v) { return std::isfinite(v) ? double(float(v)) : v; }

void assign_no_return(CarmenLog& log, const CarmenReaderConfig& config) {
  std::vector<LaserScan*> unstated;  // the scans that take the configured or detected value
  for (CarmenScan& s : log.scans) {
    if (config.no_return_m || s.scan.range_max_m == kUnstated) {
      unstated.push_back(&s.scan);
    } else {
      s.scan.range_max_m = as_range_threshold(s.scan.range_max_m);
    }
  }
  log.no_return_m = as_range_threshold(config.no_return_m ? *config.no_return_m
                                                          : detect_no_return(unstated, config.no_return_min_fraction));
  log.no_return_readings = 0;
  for (LaserScan* s : unstated) {
    s->range_max_m = log.no_return_m;
    log.no_return_readings +=
        std::count_if(s->ranges_m.begin(), s->ranges_m.end(), [&](float r) { return double(r) >= log.no_return_m; });
  }
}

std::string read_whole_file(const std::string& path) {
  // A log is parsed from memory (about 5 bytes resident per byte of log): bounded before reading.
  std::string problem;
  std::string text = config::read_input_file(path, config::kMaxInputFileBytes, "a log", problem);
  if (!problem.empty()) throw LogError(problem);
  return text;
}

}  // namespace

CarmenLog parse_carmen_log(const std::string& text, const std::string& path, const CarmenReaderConfig& config) {
  CarmenLog log;
  log.path = path;
  LogParser parser(log, config);
  const std::string_view all(text);
  std::size_t begin = 0, line_no = 0;
  while (begin < all.size()) {
    std::size_t end = all.find('\n', begin);
    if (end == std::string_view::npos) end = all.size();
    parser.line(all.substr(begin, end - begin), ++line_no);
    begin = end + 1;
  }
  assign_no_return(log, config);
  for (std::size_t i = 1; i < log.scans.size(); ++i) {
    log.backward_stamps += log.scans[i].ipc_stamp_s < log.scans[i - 1].ipc_stamp_s;
    log.repeated_stamps += log.scans[i].ipc_stamp_s == log.scans[i - 1].ipc_stamp_s;
  }
  return log;
}

CarmenLog read_carmen_log(const std::string& path, const CarmenReaderConfig& config) {
  return parse_carmen_log(read_whole_file(path), path, config);
}

BeamGeometry flaser_beam_geometry(std::size_t num_beams) {
  const double start = localizer::deg_to_rad(-90.0);
  if (num_beams == 180 || num_beams == 181) return {start, localizer::deg_to_rad(1.0)};
  if (num_beams == 360 || num_beams == 361) return {start, localizer::deg_to_rad(0.5)};
  if (num_beams <= 1) return {start, 0.0};
  return {start, localizer::kPi / double(num_beams - 1)};
}

}  // namespace hallway::harness
