// metrics.json and report.md of a scenario run (keys in shared/docs/design.md, "Outputs"): the
// figures of eval/metrics.h per seed and as means, in eval/report_writer.h's sections.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "harness/eval/bounds.h"
#include "harness/eval/metrics.h"
#include "harness/formats/json.h"
#include "harness/run/run_record.h"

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

// A variant's block of metrics.json (eqs 11-13, cost, tracking, and the kidnap figures of a run
// with kidnaps).
Json variant_json(const VariantMetrics& m);
Json metrics_json(const ScenarioResult& r, const Expectations& expect);
std::string report_markdown(const ScenarioResult& r, const Expectations& expect);

}  // namespace hallway::harness
