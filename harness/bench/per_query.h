// `--per-query FILE.csv` of `bench keyframes` and `bench relocalize`: one row per query and run, so
// that a miss can be explained (a short scan, a far start, a low score) without a driver of one's
// own. Times are wall times of one call and differ between calls; every other column is
// deterministic.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "localizer/laser_scan.h"
#include "localizer/pose2.h"

namespace hallway::harness {

struct QueryRecord {
  std::string run;             // the matcher (bench keyframes), "history K" (bench relocalize)
  std::size_t keyframe = 0;    // its number in the keyframes file
  std::size_t scan_index = 0;  // in the log
  double stamp_s = 0.0;
  bool has_start = false;  // bench keyframes: the prediction the match starts from
  localizer::Pose2 start;
  localizer::Pose2 reference;  // the corrected pose C(k)
  localizer::Pose2 result;
  double score = 0.0;   // csm: mean likelihood; icp: inlier rate; relocalize: decision score
  std::string verdict;  // the matcher's: ok / failed (keyframes); found / ambiguous / none
  std::string outcome;  // success / miss (keyframes); success / wrong / off / not_found
  double farthest_range_m = 0.0;
  double ms = 0.0;
};

// The largest valid reading of the scan (0 without one): short scans are where matchers miss.
double farthest_range_m(const localizer::LaserScan& scan);

// Header run,keyframe,scan_index,stamp_s,start_translation_m,start_rotation_deg,x,y,theta_deg,
// translation_error_m,rotation_error_deg,score,verdict,outcome,farthest_range_m,ms; the start
// offsets are the start's distance from the reference (empty without a start).
std::string per_query_csv(const std::vector<QueryRecord>& records);

}  // namespace hallway::harness
