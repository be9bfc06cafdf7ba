#include "harness/bench/pipeline_bench.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

#include "harness/formats/staged_dir.h"
#include "harness/run/stopwatch.h"
#include "harness/simulate/scenario.h"
#include "harness/simulate/scenario_runner.h"

namespace hallway::harness {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Times in metrics.json ("..._ms_per_scan": 0.237, "wall_s": 12.5) and report.md ("0.237 ms", and
// the cost table's last column, the start-up: "| 0.001 s |", which a loaded machine moves).
std::string masked(const std::string& text) {
  const std::string json = std::regex_replace(text, std::regex("(_ms_per_scan|wall_s)\": [-0-9.e+]+"), "$1\": X");
  const std::string ms = std::regex_replace(json, std::regex("[0-9.]+ ms"), "X ms");
  return std::regex_replace(ms, std::regex("\\| [0-9.]+ s \\|\n"), "| X s |\n");
}

PipelineRun timed_run(const Scenario& sc, const std::vector<std::string>& variants, int jobs, const fs::path& out) {
  RunOptions options;
  options.out = out;
  options.variants = variants;
  options.figures = false;
  options.jobs = jobs;
  PipelineRun r;
  r.jobs = jobs;
  for (const auto& v : variants) r.variants += (r.variants.empty() ? "" : ",") + v;
  const auto t0 = Clock::now();
  const ScenarioResult result = run_scenario(sc, options);
  r.wall_s = ms_since(t0) / 1000.0;
  for (std::size_t i = 0; i < result.runs.size(); ++i) {
    r.simulated_s += result.runs[i].sim_time_s;
    r.source_s += result.runs[i].source_wall_time_s;
    r.scans += double(result.seeds[i].scans);
  }
  return r;
}

Json run_json(const PipelineRun& r) {
  Json j = Json::object();
  j["jobs"] = r.jobs;
  j["variants"] = r.variants;
  j["wall_s"] = r.wall_s;
  j["simulated_s"] = r.simulated_s;
  j["scans"] = r.scans;
  j["real_time_factor"] = r.real_time_factor();
  j["sim_scans_per_s"] = r.scans / std::max(r.source_s, 1e-9);
  return j;
}

}  // namespace

std::string first_output_difference(const std::string& a, const std::string& b) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(a)) files.push_back(e.path().filename());
  std::sort(files.begin(), files.end());
  for (const auto& name : files) {
    if (name == "timing.csv") continue;
    if (!fs::exists(fs::path(b) / name)) return name.string();
    const std::string ta = read_all(fs::path(a) / name), tb = read_all(fs::path(b) / name);
    const bool timed = name == "metrics.json" || name == "report.md";
    if (timed ? masked(ta) != masked(tb) : ta != tb) return name.string();
  }
  return "";
}

PipelineBenchResult run_pipeline_bench(const PipelineBenchConfig& config) {
  const Scenario sc = load_scenario(config.scenario);
  PipelineBenchResult r;
  r.scenario = sc.name;
  r.seeds = int(sc.seeds.size());
  const ScratchDir scratch("hallway-bench-run");
  std::fprintf(stderr, "bench run: %s, odometry only\n", sc.name.c_str());
  r.odometry_only = timed_run(sc, {"odometry"}, 1, scratch.path() / "odometry");
  std::fprintf(stderr, "bench run: %s, every variant, --jobs 1\n", sc.name.c_str());
  r.all_serial = timed_run(sc, sc.variants, 1, scratch.path() / "jobs1");
  std::fprintf(stderr, "bench run: %s, every variant, --jobs %d\n", sc.name.c_str(), config.jobs);
  r.all_parallel = timed_run(sc, sc.variants, config.jobs, scratch.path() / "jobsN");
  r.first_difference = first_output_difference((scratch.path() / "jobs1" / sc.name).string(),
                                               (scratch.path() / "jobsN" / sc.name).string());
  r.identical = r.first_difference.empty();
  return r;
}

std::string pipeline_bench_table(const PipelineBenchResult& result) {
  std::string out;
  char line[300];
  std::snprintf(line, sizeof line, "%s, %d seeds, no figures\n%-34s %6s %10s %12s %14s %14s\n", result.scenario.c_str(),
                result.seeds, "variants", "jobs", "wall s", "simulated s", "real-time x", "sim scans/s");
  out += line;
  for (const PipelineRun* run : {&result.odometry_only, &result.all_serial, &result.all_parallel}) {
    std::snprintf(line, sizeof line, "%-34s %6d %10.2f %12.1f %14.1f %14.0f\n", run->variants.c_str(), run->jobs,
                  run->wall_s, run->simulated_s, run->real_time_factor(), run->scans / std::max(run->source_s, 1e-9));
    out += line;
  }
  std::snprintf(line, sizeof line, "--jobs %d over --jobs 1: %.2fx faster; outputs %s\n", result.all_parallel.jobs,
                result.all_serial.wall_s / result.all_parallel.wall_s,
                result.identical ? "identical (times aside)" : ("DIFFER in " + result.first_difference).c_str());
  out += line;
  return out;
}

Json pipeline_bench_json(const PipelineBenchResult& result) {
  Json j = Json::object();
  j["scenario"] = result.scenario;
  j["seeds"] = result.seeds;
  j["odometry_only"] = run_json(result.odometry_only);
  j["all_variants_jobs_1"] = run_json(result.all_serial);
  j["all_variants_jobs_n"] = run_json(result.all_parallel);
  j["speedup_jobs_n_over_1"] = result.all_serial.wall_s / result.all_parallel.wall_s;
  j["outputs_identical"] = result.identical;
  return j;
}

}  // namespace hallway::harness
