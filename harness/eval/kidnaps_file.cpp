#include "harness/eval/kidnaps_file.h"

#include <cmath>
#include <cstdio>

#include "harness/eval/metrics.h"

namespace hallway::harness {

std::string kidnaps_csv(const RunRecord& run, const std::vector<KidnapEvent>& kidnaps) {
  std::string out = "event,at_s,x,y,theta_deg";
  std::vector<KidnapMetrics> per_variant;
  for (const VariantTrack& v : run.variants) {
    out += "," + v.name + ".detected_at_s," + v.name + ".recovered_at_s";
    per_variant.push_back(kidnap_metrics(run, v));
  }
  out += "\n";
  char buf[160];
  auto cell = [&](double t) {
    if (!std::isfinite(t)) return std::string(",");
    std::snprintf(buf, sizeof buf, ",%.3f", t);
    return std::string(buf);
  };
  for (std::size_t e = 0; e < kidnaps.size(); ++e) {
    std::snprintf(buf, sizeof buf, "%zu,%.3f,%.4f,%.4f,%.3f", e + 1, kidnaps[e].at_s, kidnaps[e].pose.x,
                  kidnaps[e].pose.y, localizer::rad_to_deg(kidnaps[e].pose.theta));
    out += buf;
    for (const KidnapMetrics& k : per_variant) {
      out += cell(e < k.event_detected_at_s.size() ? k.event_detected_at_s[e] : NAN);
      out += cell(e < k.event_recovered_at_s.size() ? k.event_recovered_at_s[e] : NAN);
    }
    out += "\n";
  }
  return out;
}

}  // namespace hallway::harness
