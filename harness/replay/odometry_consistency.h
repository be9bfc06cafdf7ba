// The log says what it is: before a replay scores any localizer, the log's own
// odometry is checked for self-consistency, so that a reader sees "this log's odometry lies
// between t = … and t = …" before the localizers' figures.
//   reverse: an ODOM line whose tv has the opposite sign of the pose increment along the heading
//            since the line before (|tv| ≥ min_tv_mps, the increment ≥ min_motion_m); checked only
//            where the log carries velocities (ACES and Intel carry tv = 0 throughout);
//   jump:    a step of the scans' odometry pose beyond the robot's reach, judged by the
//            tracker's own reach check (localizer::ReachCheck, with the odometry check's limits).
// Marks of one kind closer than merge_gap_s are one stretch. Times are seconds from the log's
// first scan, as the --odometry-* faults count them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "harness/formats/carmen_log.h"
#include "harness/formats/json.h"
#include "localizer/pose2.h"
#include "localizer/tracking.h"

namespace hallway::harness {

struct OdometryConsistencyConfig {
  double min_tv_mps = 0.02;
  double min_motion_m = 0.002;
  localizer::OdometryCheckConfig reach;  // its max speed, turn rate and floors
  double merge_gap_s = 1.0;
};

struct OdometryStretch {
  double from_s = 0.0, to_s = 0.0;  // from the log's first scan
  std::string kind;                 // "reverse" or "jump"
  std::size_t line = 0;             // the first line of the stretch in the log
  std::size_t marks = 0;            // increments marked in it
};

struct OdometryConsistency {
  bool velocities = false;                 // some ODOM line carries tv ≠ 0 (the reverse check ran)
  double inconsistent_s = 0.0;             // the stretches' total duration
  std::vector<OdometryStretch> stretches;  // in time order
  // The n longest stretches, longest first.
  std::vector<OdometryStretch> worst(std::size_t n) const;
};

OdometryConsistency check_odometry_consistency(const CarmenLog& log, const OdometryConsistencyConfig& config = {});

// metrics.json: `odometry_velocities`, `odometry_inconsistent_s`, `odometry_inconsistent_stretches`
// (the five worst: from_s, to_s, kind, line, marks), added to the `log` object.
void add_odometry_consistency_json(Json& log_json, const OdometryConsistency& c);
// One sentence for stdout and report.md: "the log's odometry lies between t = … s and t = … s
// (jump), …" or that it is consistent.
std::string odometry_consistency_text(const OdometryConsistency& c);

}  // namespace hallway::harness
