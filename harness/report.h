// metrics.json and report.md of a scenario run (keys in shared/docs/design.md, "Outputs").
#pragma once

#include <string>
#include <vector>

#include "harness/json.h"
#include "harness/metrics.h"
#include "harness/run_record.h"
#include "harness/scenario.h"

namespace hallway::harness {

struct ScenarioResult {
  std::string name;
  std::string description;
  std::vector<std::string> variants;  // in run order
  std::vector<SeedMetrics> seeds;
  std::vector<RunRecord> runs;        // per seed, same order (summaries only are used here)
  std::map<std::string, VariantMetrics> mean;
  std::vector<Check> checks;
  bool passed = true;
  std::vector<std::string> figures;   // PNG file names written beside report.md
};

Json variant_json(const VariantMetrics& m);
Json metrics_json(const ScenarioResult& r, const Expectations& expect);
std::string report_markdown(const ScenarioResult& r, const Expectations& expect);

}  // namespace hallway::harness
