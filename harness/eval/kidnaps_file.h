// kidnaps.csv of a simulated run with kidnaps: per kidnap, when each variant detected it and
// recovered from it, as the kidnap scoring (metrics.h kidnap_metrics) found.
#pragma once

#include <string>
#include <vector>

#include "harness/run/run_record.h"
#include "localizer/pose2.h"

namespace hallway::harness {

// kidnaps.csv of a run with kidnaps: one row per kidnap, `event,at_s,x,y,theta_deg`
// (the pose after it) and per variant `<v>.detected_at_s,<v>.recovered_at_s` (empty: never;
// metrics.h KidnapMetrics). Read back by the kidnap figure.
struct KidnapEvent {
  double at_s = 0.0;
  localizer::Pose2 pose;
};
std::string kidnaps_csv(const RunRecord& run, const std::vector<KidnapEvent>& kidnaps);

}  // namespace hallway::harness
