// `hallway bench run SCENARIO.yaml`: the whole pipeline's throughput, measured in one call:
// simulated scans per second and the real-time factor with `odometry` only and with every variant
// of the scenario, and the speed-up of --jobs N over --jobs 1 with a check that the two runs wrote
// the same files (wall-clock figures aside). Figures are not drawn.
#pragma once

#include <string>

#include "harness/formats/json.h"

namespace hallway::harness {

struct PipelineBenchConfig {
  std::string scenario;
  int jobs = 2;  // compared with --jobs 1
};

struct PipelineRun {
  int jobs = 1;
  std::string variants;  // comma-separated
  double wall_s = 0.0;
  double simulated_s = 0.0;  // over every seed
  double scans = 0.0;
  double source_s = 0.0;  // spent simulating
  double real_time_factor() const { return simulated_s / wall_s; }
};

struct PipelineBenchResult {
  std::string scenario;
  int seeds = 0;
  PipelineRun odometry_only, all_serial, all_parallel;
  bool identical = false;        // the --jobs 1 and --jobs N outputs, times masked
  std::string first_difference;  // when not identical: the file
};

PipelineBenchResult run_pipeline_bench(const PipelineBenchConfig& config);
std::string pipeline_bench_table(const PipelineBenchResult& result);
Json pipeline_bench_json(const PipelineBenchResult& result);

// The first file of folder a that differs from b's (by name), metrics.json and report.md compared
// with their wall-clock figures masked and timing.csv skipped; empty when none differs.
std::string first_output_difference(const std::string& a, const std::string& b);

}  // namespace hallway::harness
