// Sums and JSON of the matcher's per-phase times (CsmTimings), shared by `hallway bench` and
// `hallway bench keyframes`.
#pragma once

#include "harness/formats/json.h"
#include "localizer/correlative_scan_matcher.h"

namespace hallway::harness {

// Accumulates per-match timings and gives their mean.
class TimingMean {
 public:
  void add(const localizer::CsmTimings& t) {
    sum_.setup_ms += t.setup_ms;
    sum_.rotation_ms += t.rotation_ms;
    sum_.search_ms += t.search_ms;
    sum_.refinement_ms += t.refinement_ms;
    sum_.covariance_ms += t.covariance_ms;
    ++count_;
  }
  localizer::CsmTimings mean() const {
    const double n = count_ > 0 ? double(count_) : 1.0;
    return {sum_.setup_ms / n, sum_.rotation_ms / n, sum_.search_ms / n, sum_.refinement_ms / n,
            sum_.covariance_ms / n};
  }

 private:
  localizer::CsmTimings sum_;
  int count_ = 0;
};

inline Json timings_json(const localizer::CsmTimings& t) {
  Json j = Json::object();
  j["setup_ms"] = t.setup_ms;
  j["rotation_ms"] = t.rotation_ms;
  j["search_ms"] = t.search_ms;
  j["refinement_ms"] = t.refinement_ms;
  j["covariance_ms"] = t.covariance_ms;
  return j;
}

// "setup 0.0040, rotation 0.0632, ..." for the tables.
inline std::string timings_text(const localizer::CsmTimings& t) {
  char line[256];
  std::snprintf(line, sizeof line, "setup %.4f, rotation %.4f, search %.4f, refinement %.4f, covariance %.4f",
                t.setup_ms, t.rotation_ms, t.search_ms, t.refinement_ms, t.covariance_ms);
  return line;
}

}  // namespace hallway::harness
