#include "harness/eval/agreement.h"

#include <algorithm>
#include <cmath>

#include "harness/eval/metrics.h"

namespace hallway::harness {
namespace {

bool holds_pose(const RunRecord& run, const VariantTrack& track, std::size_t i) {
  return i >= first_scored_scan(run, track) && track.scans[i].estimate.state != localizer::TrackState::kLost;
}

TrackAgreement compare(const RunRecord& run, const VariantTrack& a, const VariantTrack& b) {
  TrackAgreement g;
  double sum_t2 = 0.0, sum_r2 = 0.0;
  const std::size_t n = std::min(a.scans.size(), b.scans.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!holds_pose(run, a, i) || !holds_pose(run, b, i)) continue;
    const localizer::Pose2& p = a.scans[i].estimate.pose;
    const localizer::Pose2& q = b.scans[i].estimate.pose;
    const double t = std::hypot(p.x - q.x, p.y - q.y);
    const double r = localizer::rad_to_deg(localizer::wrap_angle(p.theta - q.theta));
    sum_t2 += t * t;
    sum_r2 += r * r;
    g.max_translation_m = std::max(g.max_translation_m, t);
    ++g.scans;
  }
  if (g.scans) {
    g.rms_translation_m = std::sqrt(sum_t2 / double(g.scans));
    g.rms_rotation_deg = std::sqrt(sum_r2 / double(g.scans));
  }
  return g;
}

}  // namespace

std::map<std::string, std::map<std::string, TrackAgreement>> track_agreement(const RunRecord& run) {
  std::map<std::string, std::map<std::string, TrackAgreement>> out;
  for (std::size_t i = 0; i < run.variants.size(); ++i)
    for (std::size_t j = i + 1; j < run.variants.size(); ++j) {
      const VariantTrack& a = run.variants[i];
      const VariantTrack& b = run.variants[j];
      if (a.name == "odometry" || b.name == "odometry") continue;
      out[a.name][b.name] = out[b.name][a.name] = compare(run, a, b);
    }
  return out;
}

}  // namespace hallway::harness
