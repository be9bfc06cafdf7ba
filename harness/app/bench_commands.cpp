#include "harness/app/bench_commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "config/config_error.h"
#include "config/option_values.h"
#include "harness/app/cli.h"
#include "harness/app/option_values.h"
#include "harness/bench/bench.h"
#include "harness/bench/keyframe_bench.h"
#include "harness/bench/per_query.h"
#include "harness/bench/pipeline_bench.h"
#include "harness/bench/relocalize_bench.h"
#include "harness/bench/scaling_bench.h"
#include "harness/bench/twin_bench.h"
#include "harness/formats/dataset.h"
#include "harness/formats/json.h"
#include "harness/formats/staged_dir.h"
#include "harness/run/localizer_settings.h"
#include "harness/run/parallel.h"

namespace hallway::harness {

std::string one_dataset(const CommandTexts& a, const std::string& command) {
  if (a.positional.size() != 1)
    throw config::UsageError(command + ": give one DATASET_DIR (see hallway " + command + " --help)");
  return a.positional[0];
}

namespace {

Dataset dataset_for_bench(const CommandTexts& a, const std::string& command) {
  const std::string folder = one_dataset(a, command);
  DatasetConfig dc;
  dc.log.skip_bad_lines = a.skip_bad_lines;
  Dataset d = load_dataset(folder, dc);
  if (d.log.skipped_lines)
    std::fprintf(stdout, "%s: skipped %zu malformed lines\n", d.name.c_str(), d.log.skipped_lines);
  return d;
}

// A bench's table on stdout, its JSON with --out, then (bench keyframes, relocalize) the CSV of
// --per-query: a failed JSON write leaves no CSV behind.
int finish_bench(const CommandTexts& a, const std::string& table, const Json& json, const std::string& per_query = "") {
  std::fputs(table.c_str(), stdout);
  std::fflush(stdout);
  if (!a.out.empty()) write_text_file(a.out, dump_json(json));
  if (!a.per_query.empty()) write_text_file(a.per_query, per_query);
  return kExitOk;
}

int cmd_bench_keyframes(const CommandTexts& a) {
  KeyframeBenchConfig config;
  config.localizer = apply_localizer_settings(a.sets, config.localizer);
  if (!a.matchers.empty()) config.matchers = config::parse_names("--matchers", a.matchers, bench_matcher_names());
  if (!a.repeat.empty()) config.repeat = int(config::parse_whole_number("--repeat", a.repeat, 1, 100));
  if (!a.oracle_queries.empty())
    config.oracle_queries = int(config::parse_whole_number("--oracle-queries", a.oracle_queries, 0, 100000));
  const KeyframeBenchResult r = run_keyframe_bench(dataset_for_bench(a, "bench keyframes"), config);
  return finish_bench(a, keyframe_bench_table(r), keyframe_bench_json(r), per_query_csv(r.per_query));
}

int cmd_bench_relocalize(const CommandTexts& a) {
  RelocalizeBenchConfig config;
  config.localizer = apply_localizer_settings(a.sets, config.localizer);
  if (!a.history.empty()) {
    config.histories.clear();
    for (const auto& part : config::split_list(a.history))
      config.histories.push_back(int(config::parse_whole_number("--history", part, 0, 100)));
    if (config.histories.empty()) throw config::UsageError("option --history: expected K or K1,K2,... in [0, 100]");
  }
  const RelocalizeBenchResult r = run_relocalize_bench(dataset_for_bench(a, "bench relocalize"), config);
  return finish_bench(a, relocalize_bench_table(r), relocalize_bench_json(r), per_query_csv(r.per_query));
}

int cmd_bench_scaling(const CommandTexts& a) {
  if (!a.positional.empty())
    throw config::UsageError("bench scaling: unexpected argument '" + a.positional.front() + "'");
  ScalingConfig config;
  if (!a.scenario.empty()) config.base_scenario = a.scenario;
  if (!a.lengths.empty()) config.lengths_m = config::parse_numbers("--lengths", a.lengths, 10.0, 10000.0);
  if (!a.beams.empty()) {
    config.beams.clear();
    for (const double b : config::parse_numbers("--beams", a.beams, 2.0, 4000.0)) {
      if (b != std::floor(b)) throw config::UsageError("option --beams: expected whole numbers in [2, 4000]");
      config.beams.push_back(int(b));
    }
  }
  if (!a.drive_m.empty()) config.drive_m = config::parse_number("--drive-m", a.drive_m, 1.0, 1000.0);
  const ScalingResult r = run_scaling_bench(config);
  return finish_bench(a, scaling_table(r), scaling_json(r));
}

int cmd_bench_run(const CommandTexts& a) {
  if (a.positional.size() != 1) throw config::UsageError("bench run: give one SCENARIO.yaml");
  PipelineBenchConfig config;
  config.scenario = a.positional.front();
  config.jobs = a.jobs.empty() ? std::max(2, default_jobs()) : parse_jobs(a.jobs);
  const PipelineBenchResult r = run_pipeline_bench(config);
  return finish_bench(a, pipeline_bench_table(r), pipeline_bench_json(r));
}

int cmd_bench_csm(const CommandTexts& a) {
  if (!a.positional.empty()) throw config::UsageError("bench: unexpected argument '" + a.positional.front() + "'");
  CsmBenchOptions o;
  if (!a.scenario.empty()) o.scenario = a.scenario;
  if (!a.scans.empty()) o.scans = int(config::parse_whole_number("--scans", a.scans, 1, 100000));
  if (!a.oracle_scans.empty())
    o.oracle_scans = int(config::parse_whole_number("--oracle-scans", a.oracle_scans, 1, 100000));
  if (!a.repeat.empty()) o.repeat = int(config::parse_whole_number("--repeat", a.repeat, 1, 100));
  o.out = a.out;
  if (!a.linear_window_m.empty())
    o.linear_window_m = config::parse_number("--linear-window-m", a.linear_window_m, 0.0, 5.0);
  if (!a.angular_window_deg.empty())
    o.angular_window_deg = config::parse_number("--angular-window-deg", a.angular_window_deg, 0.0, 180.0);
  return run_bench(o);
}

int cmd_bench_twin(const CommandTexts& a) {
  TwinBenchConfig config;
  if (!a.seeds.empty()) config.seeds = int(config::parse_whole_number("--seeds", a.seeds, 1, 100));
  if (!a.variants.empty()) config.variants = parse_variants(a.variants);
  if (!a.conditions.empty()) config.conditions = config::parse_names("--conditions", a.conditions, twin_conditions());
  config.jobs = parse_jobs(a.jobs);
  config.figure = a.figure;
  const TwinBenchResult r = run_twin_bench(one_dataset(a, "bench twin"), config);
  return finish_bench(a, twin_bench_table(r), twin_bench_json(r));
}

}  // namespace

int run_bench_command(const std::string& sub, const CommandTexts& a) {
  if (sub == "keyframes") return cmd_bench_keyframes(a);
  if (sub == "relocalize") return cmd_bench_relocalize(a);
  if (sub == "scaling") return cmd_bench_scaling(a);
  if (sub == "run") return cmd_bench_run(a);
  if (sub == "twin") return cmd_bench_twin(a);
  return cmd_bench_csm(a);
}

}  // namespace hallway::harness
