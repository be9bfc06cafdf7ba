#include "harness/bench/per_query.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hallway::harness {

double farthest_range_m(const localizer::LaserScan& scan) {
  double far = 0.0;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i)
    if (scan.valid(i)) far = std::max(far, double(scan.ranges_m[i]));
  return far;
}

namespace {

double translation_m(const localizer::Pose2& a, const localizer::Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }
double rotation_deg(const localizer::Pose2& a, const localizer::Pose2& b) {
  return localizer::rad_to_deg(std::abs(localizer::wrap_angle(a.theta - b.theta)));
}

}  // namespace

std::string per_query_csv(const std::vector<QueryRecord>& records) {
  std::string out =
      "run,keyframe,scan_index,stamp_s,start_translation_m,start_rotation_deg,x,y,theta_deg,translation_error_m,"
      "rotation_error_deg,score,verdict,outcome,farthest_range_m,ms\n";
  char line[512];
  for (const QueryRecord& q : records) {
    char start[64] = ",";
    if (q.has_start)
      std::snprintf(start, sizeof start, "%.6f,%.4f", translation_m(q.start, q.reference),
                    rotation_deg(q.start, q.reference));
    std::snprintf(line, sizeof line, "%s,%zu,%zu,%.6f,%s,%.6f,%.6f,%.4f,%.6f,%.4f,%.6f,%s,%s,%.3f,%.4f\n",
                  q.run.c_str(), q.keyframe, q.scan_index, q.stamp_s, start, q.result.x, q.result.y,
                  localizer::rad_to_deg(q.result.theta), translation_m(q.result, q.reference),
                  rotation_deg(q.result, q.reference), q.score, q.verdict.c_str(), q.outcome.c_str(),
                  q.farthest_range_m, q.ms);
    out += line;
  }
  return out;
}

}  // namespace hallway::harness
