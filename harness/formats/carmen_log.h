// CARMEN log files (.clf): a reader for the laser and odometry messages and a writer for ODOM and
// ROBOTLASER1 lines. The message layouts follow CARMEN's logger (carmen/src/logger,
// "carmen_logfile"), one message per line (CarmenMessage below lists them). Lines starting with
// '#' and blank lines are skipped; any other message type (PARAM, SYNC, TRUEPOS, NMEA, ...) is
// skipped and counted in CarmenLog::ignored_lines. A PARAM line's name and value ("PARAM name
// value ...") are also kept in CarmenLog::params; the replay does not apply them (a FLASER scan's
// mount stays the identity).
//
// Interpretation chosen where the format leaves it open:
// - Records keep file order. Timestamps are never used to reorder (a real log has stamps earlier
//   than the line before).
// - Odometry at a scan: FLASER's odom triple; ROBOTLASER1's robot pose; for RAWLASER the pose of
//   the latest ODOM line before it (CarmenScan::has_odom is false when there is none yet).
// - Estimate triple: FLASER's x y theta; ROBOTLASER1 and RAWLASER have none, so it repeats the
//   odometry pose.
// - Laser mount: FLASER and RAWLASER state none, T_base_laser is the identity; for ROBOTLASER1
//   it is robot_pose⁻¹ ⊕ laser_pose.
// - FLASER beam geometry (not stated in the line): see flaser_beam_geometry().
// - No-return value (range_max_m): see CarmenReaderConfig::no_return_m.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/formats/errors.h"
#include "localizer/laser_scan.h"
#include "localizer/pose2.h"

namespace hallway::harness {

// Any problem with an input file, unreadable or a malformed line, is a LogError (errors.h).

// The largest position and heading a log's pose may hold (odometry, laser poses).
inline constexpr double kMaxLogPositionM = 1e6;
inline constexpr double kMaxLogHeadingRad = 1e4;
// A laser line's angular step is at least this (the finest real scanners step 0.0625 deg), and its
// laser pose within kMaxLaserOffsetM of its robot pose.
inline constexpr double kMinAngularStepRad = 1e-4;
inline constexpr double kMaxLaserOffsetM = 10.0;

struct CarmenReaderConfig {
  // Readings at or above this value are no-returns (it becomes LaserScan::range_max_m). If set, it
  // applies to every scan. If unset (the default), a scan whose line states a maximum_range > 0
  // (ROBOTLASER1, RAWLASER) uses that, and the other scans (FLASER, or a stated range of 0) use a
  // value detected from the file: the largest reading among those scans, provided it occurs in at
  // least no_return_min_fraction of their readings (a sensor's no-return code repeats; a genuine
  // far reading does not), else +infinity (no reading is a no-return).
  // Ranges are stored as float; the threshold is rounded to float too, so that a reading equal
  // to the no-return value in the file compares equal.
  std::optional<double> no_return_m;
  double no_return_min_fraction = 0.001;  // 0.1 %

  double range_min_m = 0.0;  // LaserScan::range_min_m of every scan; the logs do not state it

  // false: the first malformed line throws LogError. true: malformed lines are skipped and
  // counted in CarmenLog::skipped_lines, and the first max_kept_messages messages are kept.
  bool skip_bad_lines = false;
  std::size_t max_kept_messages = 10;
};

// The messages read, tokens separated by white space:
//
//   ODOM x y theta tv rv accel ipc_timestamp host logger_timestamp                (10 tokens)
//   FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_timestamp host
//       logger_timestamp                                                     (n + 11 tokens)
//   ROBOTLASER1 laser_type start_angle field_of_view angular_resolution maximum_range
//       accuracy remission_mode num_readings r1..rn num_remissions rem1..remk laser_x laser_y
//       laser_theta robot_x robot_y robot_theta laser_tv laser_rv forward_safety_dist
//       side_safty_dist turn_axis ipc_timestamp host logger_timestamp    (n + k + 24 tokens)
//   RAWLASER[1-4] laser_type start_angle field_of_view angular_resolution maximum_range
//       accuracy remission_mode num_readings r1..rn num_remissions rem1..remk ipc_timestamp
//       host logger_timestamp                                            (n + k + 13 tokens)
enum class CarmenMessage { kFlaser, kRobotLaser1, kRawLaser, kOdom };

// One laser message.
struct CarmenScan {
  CarmenMessage type = CarmenMessage::kFlaser;
  localizer::LaserScan scan;  // scan.stamp_s = ipc_stamp_s
  localizer::Pose2 odom;      // T_odom_base at the scan (see the file comment for the source)
  bool has_odom = true;       // false only for a RAWLASER before the first ODOM line
  localizer::Pose2 estimate;  // the log's pose estimate (FLASER x y theta), else = odom
  double ipc_stamp_s = 0.0;   // parsed as double: Intel needs 15 significant digits
  double logger_stamp_s = 0.0;
  std::size_t scan_index = 0;  // 0-based position among the scans of the file
  std::size_t line = 0;        // 1-based line number in the file
};

// One ODOM message.
struct CarmenOdom {
  localizer::Pose2 pose;  // T_odom_base
  double tv_mps = 0.0;
  double rv_radps = 0.0;
  double accel_mps2 = 0.0;
  double ipc_stamp_s = 0.0;
  double logger_stamp_s = 0.0;
  std::size_t line = 0;  // 1-based line number in the file
};

// A message in file order: an index into CarmenLog::scans or CarmenLog::odoms.
struct CarmenRecord {
  enum class Kind { kScan, kOdom };
  Kind kind = Kind::kScan;
  std::size_t index = 0;
};

struct CarmenLog {
  std::string path;
  std::vector<CarmenRecord> records;  // every parsed message, in file order
  std::vector<CarmenScan> scans;      // file order; scans[i].scan_index == i
  std::vector<CarmenOdom> odoms;      // file order

  std::size_t comment_lines = 0;                     // '#' lines and blank lines
  std::size_t ignored_lines = 0;                     // messages of other types
  std::map<std::string, std::size_t> ignored_types;  // type -> count
  std::map<std::string, std::string> params;         // PARAM name -> value (the last one given)
  std::size_t skipped_lines = 0;                     // malformed lines skipped (skip_bad_lines only)
  std::vector<std::string> skipped_messages;         // the first few of them

  // The no-return value given to the scans that do not state one, or to every scan when it is
  // configured (+infinity when none was detected), and how many of their readings equal or
  // exceed it.
  double no_return_m = 0.0;
  std::size_t no_return_readings = 0;

  // Scans whose ipc stamp is before (backward) or equal to (repeated) the previous scan's. Real
  // logs have them, so they are counted and reported, not refused; the replay keeps file order,
  // and a reference stamp that then matches two scans is an error.
  std::size_t backward_stamps = 0;
  std::size_t repeated_stamps = 0;
};

// Reads a CARMEN log. Throws LogError for a missing or unreadable file and, unless
// config.skip_bad_lines, for the first malformed line.
CarmenLog read_carmen_log(const std::string& path, const CarmenReaderConfig& config = {});

// Parses log text already in memory; `path` only names the source in messages.
CarmenLog parse_carmen_log(const std::string& text, const std::string& path, const CarmenReaderConfig& config = {});

struct BeamGeometry {
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
};

// FLASER lines do not state their beam geometry. CARMEN's convention (its log reader): 180 or
// 181 beams are 1 deg apart, 360 or 361 beams 0.5 deg apart, the first beam at -90 deg (so 180
// beams span -90 to +89 deg). Any other count n >= 2 is spread evenly over 180 deg, from -90 to
// +90 deg (increment 180 deg / (n - 1)); n <= 1 gives one beam at -90 deg and increment 0.
BeamGeometry flaser_beam_geometry(std::size_t num_beams);

// Writers. Each appends one line, terminated by '\n', to `out`. Numbers are formatted with
// std::to_chars, so the output is independent of the C locale and deterministic. Poses and
// velocities get 6 decimals, ranges 3, ipc_timestamp 6, angles of the laser configuration 9; host
// is "hallway" and logger_timestamp repeats ipc_timestamp.

// ODOM pose.x pose.y pose.theta tv rv 0 stamp hallway stamp
// ODOM's tv and rv (m/s, rad/s): the finite difference of two consecutive odometry readings over
// their stamps. tv = ±|Δxy| / Δt, the chord from the earlier pose to the later, negative when it
// points behind the earlier pose (reversing); rv = wrap(θ₂ − θ₁) / Δt. No earlier reading, or a
// stamp not after it, gives 0.
struct OdomVelocity {
  double tv_mps = 0.0;
  double rv_radps = 0.0;
};

OdomVelocity odometry_velocity(const localizer::Pose2& from, double from_s, const localizer::Pose2& to, double to_s);

void write_carmen_odom_line(std::string& out, const localizer::Pose2& pose, double stamp_s, double tv_mps = 0.0,
                            double rv_radps = 0.0);

// ROBOTLASER1 with laser_type 0, start_angle = scan.angle_min_rad, field_of_view = (n - 1) ·
// increment, angular_resolution = increment, maximum_range = scan.range_max_m (0 if that is not
// finite, which the reader takes as "not stated"), accuracy 0, remission_mode 0, no remissions;
// robot pose = `pose` (T_odom_base or T_map_base) and laser pose = pose ⊕ scan.T_base_laser, the
// laser's centre as CARMEN states it (so the mount reads back as scan.T_base_laser; with the
// identity mount of a FLASER log both poses are `pose`); velocities, safety distances and turn
// axis 0; ipc_timestamp = scan.stamp_s. A reading that is not finite is written as maximum_range.
void write_carmen_robotlaser1_line(std::string& out, const localizer::LaserScan& scan, const localizer::Pose2& pose);

// PARAM name value ipc_timestamp hallway logger_timestamp, as CARMEN's logger writes its
// parameters (carmen_logwrite_write_param: "PARAM module_variable value ipc_time host time");
// value with 6 decimals.
void write_carmen_param_line(std::string& out, const std::string& name, double value, double stamp_s = 0.0);

}  // namespace hallway::harness
