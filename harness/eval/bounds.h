// Bounds and their checks, one home for runs and replays (what CI asserts). A bound says that a
// variant's figure (or the ratio of two variants' figures) stays at most, or at least, a value; a
// check is a bound measured. A scenario's `expect:` block (Expectations) and a replay's --expect
// file (ReplayExpectations, replay_expect.h) are two spellings of bounds over the figures each
// source has (metrics.h, replay_metrics.h); both are checked through check_bound, and a source has
// passed when every check held and no external localizer failed (outcome_passed).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/eval/metrics.h"
#include "harness/eval/replay_metrics.h"

namespace hallway::harness {

struct Check {
  std::string what;  // e.g. "csm rmse_translation_m"
  double value = 0.0;
  double bound = 0.0;
  bool passed = false;
  bool ran = true;  // false when the variant was not run (then the check is skipped)
  // false when the variant ran but its figures cover no sample (no scan scored, no held-out
  // keyframe): the check fails as "not measured", since a bound must not hold on nothing.
  bool measured = true;
};

// "csm rmse_translation_m <= 0.05": a check's what with its comparison (replay checks and the
// route check carry theirs; the others are maxima) and its bound.
std::string check_name(const Check& c);

// Marks every check that ran as not measured, and so failed.
void fail_unmeasured(std::vector<Check>& checks);

// The one comparison: value at most (or at least) bound. No value (the variant did not run, or
// the figure does not exist for it): skipped, ran = false, value 0, passed.
Check check_bound(std::string what, std::optional<double> value, double bound, bool at_most = true);

// Every check held and no external localizer failed.
bool outcome_passed(const std::vector<Check>& checks, const std::map<std::string, std::string>& external_failures);

// A scenario's bounds on one variant (means over seeds), each at most.
struct VariantBound {
  std::string variant;
  std::optional<double> max_rmse_translation_m;
  std::optional<double> max_rmse_rotation_deg;
  // Kidnap runs (metrics.h KidnapMetrics): the fraction of events not recovered within 2 s, the
  // median recovery time, and the longest confident wrong stretch.
  std::optional<double> max_kidnap_unrecovered;
  std::optional<double> max_kidnap_median_recovery_s;
  std::optional<double> max_confident_wrong_s;
  std::optional<double> max_wrong_fix_s;
  // The fraction of seeds whose run ends with the variant lost (metrics.h TrackingHealth::ended_lost).
  std::optional<double> max_ended_lost;
};

// variant's RMSE over baseline's must not exceed the given ratios.
struct RatioBound {
  std::string variant;
  std::string over;
  std::optional<double> max_translation;
  std::optional<double> max_rotation;
};

struct Expectations {
  std::vector<VariantBound> variants;
  std::vector<RatioBound> ratios;
  std::string margin_note;     // how the bounds were set (from measurement, with what margin)
  bool route_complete = true;  // every seed's route must be done (a check of its own, not a bound)
  bool empty() const { return variants.empty() && ratios.empty(); }
};

// One bound of a `--expect` file: variant's figure at most (or at least) bound.
struct ReplayBound {
  std::string variant;
  std::string metric;  // one of replay_metric_names()
  bool at_most = true;
  double bound = 0.0;
};

struct ReplayExpectations {
  std::string file;
  std::string margin_note;  // how the bounds were set
  std::string dataset;      // when set, the replayed dataset must have this name
  std::vector<ReplayBound> bounds;
};

// A scenario's bounds against the means over seeds; a bound on a variant that did not run is
// skipped (ran = false).
std::vector<Check> check_expectations(const Expectations& expect,
                                      const std::map<std::string, VariantMetrics>& mean_metrics);

// A replay's bounds; a bound on a variant that did not run is skipped (ran = false).
std::vector<Check> check_replay(const ReplayExpectations& expect,
                                const std::map<std::string, ReplayVariantMetrics>& metrics);

}  // namespace hallway::harness
