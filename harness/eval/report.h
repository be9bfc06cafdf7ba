// metrics.json and report.md of a scenario run (keys in shared/docs/design.md, "Outputs").
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "harness/eval/metrics.h"
#include "harness/formats/json.h"
#include "harness/run/run_record.h"
#include "harness/simulate/scenario.h"

namespace hallway::harness {

struct ScenarioResult {
  std::string name;
  std::string description;
  std::vector<std::string> variants;  // in run order
  std::vector<SeedMetrics> seeds;
  std::vector<RunRecord> runs;  // per seed, same order (summaries only are used here)
  std::map<std::string, VariantMetrics> mean;
  std::vector<Check> checks;
  bool passed = true;
  std::vector<std::string> figures;  // PNG file names written beside report.md
  // External localizers that failed (left out of the scores, any seed): variant -> why.
  std::map<std::string, std::string> external_failures;
  double wall_s = 0.0;
};

// One number for report.md with a printf format ("%.4f"), for runs and replays alike.
std::string format_number(const char* printf_format, double value);

// metrics.json's `external_failures` block and report.md's section on them (nothing when none).
void add_external_failures_json(Json& j, const std::map<std::string, std::string>& failures);
std::string external_failures_markdown(const std::map<std::string, std::string>& failures);

// The `eq13` block of a variant: baseline csm, the ratios in percent and their change from 100 %.
Json eq13_json(double translation_percent, const std::optional<double>& rotation_percent);
Json variant_json(const VariantMetrics& m);

// The figures every variant reports whatever the source (Table 5 and eq 13), appended to j in the
// order of the design's keys; M is VariantMetrics or ReplayVariantMetrics.
template <typename M>
void add_cost_json(Json& j, const M& m) {
  j["mean_ms_per_scan"] = m.mean_ms_per_scan;
  j["median_ms_per_scan"] = m.median_ms_per_scan;
  j["matching_rate"] = m.matching_rate;
  j["long_straight_rate"] = m.long_straight_rate;
  if (m.eq13_translation_percent) j["eq13"] = eq13_json(*m.eq13_translation_percent, m.eq13_rotation_percent);
  Json t = Json::object();
  t["rejected_scans"] = m.tracking.rejected_scans;
  t["lost_episodes"] = m.tracking.lost_episodes;
  t["lost_scans"] = m.tracking.lost_scans;
  t["relocalizations"] = m.tracking.relocalizations;
  t["ended_lost"] = m.tracking.ended_lost;
  if (m.tracking.first_fix_s)
    t["first_fix_s"] = std::isfinite(*m.tracking.first_fix_s) ? Json(*m.tracking.first_fix_s) : Json();
  j["tracking"] = t;
}

// One sentence on the paper's claim as this run measured it: whether csm_linefit's eq 13 against csm
// is a decrease (the paper's claim) or an increase, in translation and rotation; empty without both.
std::string paper_claim_markdown(const std::optional<double>& translation_percent,
                                 const std::optional<double>& rotation_percent);

// metrics.json's `expect` block and report.md's "Expectations" section (empty without checks).
Json expect_json(const std::string& margin_note, const std::vector<Check>& checks);
std::string expect_markdown(const std::string& margin_note, const std::vector<Check>& checks, bool passed);
Json metrics_json(const ScenarioResult& r, const Expectations& expect);
std::string report_markdown(const ScenarioResult& r, const Expectations& expect);

}  // namespace hallway::harness
