#include "harness/app/cli_commands.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "config/config_error.h"
#include "harness/app/bench_commands.h"
#include "harness/app/cli.h"
#include "harness/app/option_values.h"
#include "harness/app/path_checks.h"
#include "harness/app/replay_options.h"
#include "harness/bench/bench.h"
#include "harness/bench/keyframe_bench.h"
#include "harness/bench/pipeline_bench.h"
#include "harness/bench/relocalize_bench.h"
#include "harness/bench/scaling_bench.h"
#include "harness/bench/twin_bench.h"
#include "harness/eval/junit.h"
#include "harness/eval/replay_expect.h"
#include "harness/eval/report_writer.h"
#include "harness/figures/figures.h"
#include "harness/formats/carmen_log.h"
#include "harness/formats/dataset.h"
#include "harness/formats/staged_dir.h"
#include "harness/replay/log_faults.h"
#include "harness/replay/replay.h"
#include "harness/run/external_localizer.h"
#include "harness/run/localizer_settings.h"
#include "harness/run/parallel.h"
#include "harness/simulate/scenario.h"
#include "harness/simulate/scenario_runner.h"
#include "harness/simulate/sweep.h"
#include "harness/twin/twin_writer.h"
#include "localizer/variants.h"

namespace hallway::harness {
namespace {

namespace fs = std::filesystem;

// Figures unless --no-figures; a hallway built without them says once that it writes none.
bool wants_figures(const CommandTexts& a) {
  if (a.no_figures) return false;
  if (figures_built()) return true;
  std::cerr << "hallway: built without figures (HALLWAY_BUILD_RENDER=OFF): no PNG is written\n";
  return false;
}

// A timeout option's seconds, (0, 3600].
double parse_timeout(const std::string& option, const std::string& text) {
  const double s = config::parse_number(option, text, 0.0, 3600.0);
  if (s <= 0.0) throw config::UsageError("option " + option + ": expected a number in (0, 3600], got '" + text + "'");
  return s;
}

// --external NAME=COMMAND ..., --external-protocol, --external-timeout-s, --external-startup-timeout-s.
std::vector<ExternalSpec> parse_externals(const CommandTexts& a, ExternalSettings& settings) {
  std::vector<ExternalSpec> specs;
  for (const auto& text : a.externals) {
    specs.push_back(parse_external(text));
    for (std::size_t i = 0; i + 1 < specs.size(); ++i)
      if (specs[i].name == specs.back().name)
        throw config::UsageError("option --external: the name '" + specs.back().name + "' is given twice");
  }
  if (!a.external_timeout_s.empty()) settings.timeout_s = parse_timeout("--external-timeout-s", a.external_timeout_s);
  if (!a.external_startup_timeout_s.empty())
    settings.startup_timeout_s = parse_timeout("--external-startup-timeout-s", a.external_startup_timeout_s);
  if (!a.external_protocol.empty()) {
    if (a.external_protocol != "1" && a.external_protocol != "2")
      throw config::UsageError("option --external-protocol: expected 1 or 2, got '" + a.external_protocol + "'");
    settings.protocol = a.external_protocol == "2" ? 2 : 1;
  }
  if (!a.external_startup_timeout_s.empty() && settings.protocol < 2)
    throw config::UsageError(
        "option --external-startup-timeout-s: the start-up is timed apart in protocol 2 only "
        "(give --external-protocol 2)");
  return specs;
}

void print_external_failures(const std::string& source, const std::map<std::string, std::string>& failures) {
  for (const auto& [name, why] : failures)
    std::fprintf(stdout, "%-14s %-14s FAILED: %s\n", source.c_str(), name.c_str(), why.c_str());
}

int cmd_run(const CommandTexts& a) {
  RunOptions options;
  options.externals = parse_externals(a, options.external);
  options.jobs = parse_jobs(a.jobs);
  if (!a.out.empty()) options.out = a.out;
  if (!a.seed.empty()) options.seed = std::uint64_t(config::parse_whole_number("--seed", a.seed, 0, 2147483647));
  if (!a.seeds.empty()) options.seeds = int(config::parse_whole_number("--seeds", a.seeds, 1, 1000));
  if (!a.variants.empty()) options.variants = parse_variants(a.variants);
  options.figures = wants_figures(a);
  options.write_bag = a.write_bag;
  options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  // Load and check every scenario before anything is run or written.
  std::vector<Scenario> scenarios;
  std::map<std::string, std::string> names;
  for (const auto& f : scenario_files(a.positional)) {
    scenarios.push_back(load_scenario(f));
    if (names.count(scenarios.back().name))
      throw config::UsageError(f + ": same scenario name as " + names[scenarios.back().name] +
                               " (outputs would collide)");
    names[scenarios.back().name] = f;
  }
  bool all_passed = true;
  std::vector<JunitSuite> suites;
  for (const auto& sc : scenarios) {
    std::cerr << "running " << sc.name << " (" << sc.file << ")\n";
    const ScenarioResult r = run_scenario(sc, options);
    suites.push_back({sc.name, r.checks, r.external_failures, r.wall_s});
    print_external_failures(sc.name, r.external_failures);
    for (const auto& name : r.variants) {
      const auto& m = r.mean.at(name);
      std::fprintf(stdout, "%-14s %-14s rmse %.4f m %.3f deg  %.3f ms/scan (median %.3f)  matching %.1f %%\n",
                   sc.name.c_str(), name.c_str(), m.rmse_translation_m, m.rmse_rotation_deg, m.mean_ms_per_scan,
                   m.median_ms_per_scan, 100.0 * m.matching_rate);
    }
    for (const auto& c : r.checks)
      if (!c.passed)
        std::fprintf(stdout, "%-14s bound FAILED: %s (value %s)\n", sc.name.c_str(), check_name(c).c_str(),
                     c.measured ? format_number("%.4f", c.value).c_str() : "not measured");
    std::fprintf(stdout, "%-14s %s -> %s\n", sc.name.c_str(), r.passed ? "passed" : "FAILED",
                 (options.out / sc.name).string().c_str());
    std::fflush(stdout);
    all_passed = all_passed && r.passed;
  }
  if (!a.junit.empty()) write_text_file(a.junit, junit_xml(suites));
  return all_passed ? kExitOk : kExitBoundFailed;
}

int figure_width(const CommandTexts& a) {
  return a.width.empty() ? 1600 : int(config::parse_whole_number("--width", a.width, 200, 8000));
}

int cmd_figures(const CommandTexts& a) {
  const int width = figure_width(a);
  if (!a.twin.empty()) {
    if (!a.positional.empty() || !a.world.empty())
      throw config::UsageError("figures: give --twin FILE.json alone (with --out DIR)");
    std::cout << draw_twin_figure_from_json(a.twin, a.out.empty() ? fs::path(".") : fs::path(a.out)) << "\n";
    return kExitOk;
  }
  if (!a.world.empty()) {
    if (!a.positional.empty()) throw config::UsageError("figures: give a RESULTS_DIR or --world WORLD.yaml, not both");
    std::cout << draw_world_figure(a.world, a.out.empty() ? fs::path(".") : fs::path(a.out), width) << "\n";
    return kExitOk;
  }
  if (a.positional.size() != 1) throw config::UsageError("figures: give one RESULTS_DIR, or --world WORLD.yaml");
  if (!a.out.empty())
    throw config::UsageError("figures: --out goes with --world (a results folder is redrawn in place)");
  const fs::path dir = a.positional[0];
  if (!is_hallway_results_folder(dir))
    throw config::UsageError(dir.string() + ": not a hallway results folder (no " + kResultsMarker +
                             "); figures redraws only the folders hallway wrote");
  for (const auto& f : draw_results_figures(dir, width)) std::cout << (dir / f).string() << "\n";
  return kExitOk;
}

// One line per variant, the failed bounds, and where the results went.
void print_replay(const ReplayResult& r, const fs::path& dir) {
  if (r.skipped_lines) std::fprintf(stdout, "%-8s skipped %zu malformed lines\n", r.dataset.c_str(), r.skipped_lines);
  if (r.backward_stamps || r.repeated_stamps)
    std::fprintf(stdout,
                 "%-8s %zu scans stamped before the scan before them, %zu with the same stamp (file order kept)\n",
                 r.dataset.c_str(), r.backward_stamps, r.repeated_stamps);
  std::fprintf(stdout, "%-8s %s\n", r.dataset.c_str(), odometry_consistency_text(r.odometry).c_str());
  for (const auto& name : r.variants) {
    const ReplayVariantMetrics& m = r.score.variants.at(name);
    if (!r.referenced) {  // no reference: what needs no truth
      const std::optional<double> apart = replay_metric(m, "agreement_rms_translation_m");
      std::fprintf(stdout,
                   "%-8s %-12s no reference  %s  %.3f ms/scan (median %.3f)  matching %.1f %%  lost %.0f scans\n",
                   r.dataset.c_str(), name.c_str(),
                   apart ? format_number("farthest variant %.4f m RMS", *apart).c_str() : "no track to compare with",
                   m.mean_ms_per_scan, m.median_ms_per_scan, 100.0 * m.matching_rate, m.tracking.lost_scans);
      continue;
    }
    std::fprintf(stdout,
                 "%-8s %-12s ape %.4f m %.3f deg  relations %.4f m %.3f deg  %.3f ms/scan (median %.3f)  "
                 "matching %.1f %%\n",
                 r.dataset.c_str(), name.c_str(), m.ape.rmse_translation_m, m.ape.rmse_rotation_deg,
                 m.relations.translation_mean_m, m.relations.rotation_mean_deg, m.mean_ms_per_scan,
                 m.median_ms_per_scan, 100.0 * m.matching_rate);
  }
  for (const auto& c : r.checks)
    if (!c.passed)
      std::fprintf(stdout, "%-8s bound FAILED: %s (value %s)\n", r.dataset.c_str(), check_name(c).c_str(),
                   c.measured ? format_number("%.4f", c.value).c_str() : "not measured");
  std::fprintf(stdout, "%-8s %s -> %s\n", r.dataset.c_str(), r.passed ? "passed" : "FAILED", dir.string().c_str());
  std::fflush(stdout);
}

// The dataset folders of a replay, each named by its folder (the outputs' folder name), no name twice.
std::vector<std::string> dataset_folders(const CommandTexts& a) {
  if (a.positional.empty())
    throw config::UsageError("replay: give at least one DATASET_DIR (see hallway replay --help)");
  std::map<std::string, std::string> names;
  for (const auto& f : a.positional) {
    const std::string name = fs::path(f).lexically_normal().filename().string();
    const std::string key = name.empty() ? fs::path(f).lexically_normal().parent_path().filename().string() : name;
    if (names.count(key))
      throw config::UsageError(f + ": same dataset name as " + names[key] + " (outputs would collide)");
    names[key] = f;
  }
  return a.positional;
}

int cmd_replay(const CommandTexts& a) {
  // With --map, one replay of the bag and no folder (set_map_source checks there is none).
  const std::vector<std::string> folders = a.map.empty() ? dataset_folders(a) : std::vector<std::string>{""};
  ReplayOptions options;
  options.externals = parse_externals(a, options.external);
  options.jobs = parse_jobs(a.jobs);
  if (!a.out.empty()) options.out = a.out;
  if (!a.variants.empty()) options.variants = parse_variants(a.variants);
  if (!a.resolution.empty()) options.map.resolution_m = config::parse_number("--resolution", a.resolution, 0.01, 1.0);
  const LocalizerBlock settings = apply_localizer_settings(a.sets, {options.map.resolution_m, options.localizer});
  options.map.resolution_m = settings.map_resolution_m;
  options.localizer = settings.config;
  if (const std::string problem = search_work_problem(options.map.resolution_m, options.localizer); !problem.empty())
    throw config::UsageError("--resolution: " + problem);
  options.faults = parse_faults(a);
  if (!a.expect.empty()) options.expect = load_replay_expect(a.expect);
  if (folders.size() > 1 && !options.expect.dataset.empty())
    throw config::UsageError(a.expect + ": its bounds are for dataset '" + options.expect.dataset +
                             "'; replay that dataset alone, or give an --expect file without a dataset key");
  options.figures = wants_figures(a);
  options.write_bag = a.write_bag;
  options.skip_bad_lines = a.skip_bad_lines;
  set_bag_source(a, folders, options);
  set_map_source(a, options);
  options.unknown_start = a.unknown_start;
  options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  bool all_passed = true;
  std::vector<JunitSuite> suites;
  for (const auto& folder : folders) {
    std::cerr << "replaying " << (folder.empty() ? options.bag : folder) << "\n";
    const ReplayResult r = run_replay(folder, options);
    print_external_failures(r.dataset, r.external_failures);
    print_replay(r, options.out / r.dataset);
    suites.push_back({r.dataset, r.checks, r.external_failures, r.wall_s});
    all_passed = all_passed && r.passed;
  }
  if (!a.junit.empty()) write_text_file(a.junit, junit_xml(suites));
  return all_passed ? kExitOk : kExitBoundFailed;
}

int cmd_twin(const CommandTexts& a) {
  if (a.out.empty()) throw config::UsageError("twin: give --out DIR (the twin's folder)");
  return run_twin_command(one_dataset(a, "twin"), a.out);
}

int cmd_sweep(const CommandTexts& a) {
  SweepOptions o;
  if (a.positional.size() > 1)
    throw config::UsageError("sweep: give one SCENARIO.yaml (got " + std::to_string(a.positional.size()) + ")");
  if (!a.positional.empty()) o.scenario = a.positional.front();
  for (const auto& s : a.sets) o.axes.push_back(parse_sweep_axis(s));
  if (!a.seeds.empty()) o.seeds = int(config::parse_whole_number("--seeds", a.seeds, 1, 1000));
  if (!a.variants.empty()) o.variants = parse_variants(a.variants);
  o.jobs = parse_jobs(a.jobs);
  if (!a.shard.empty()) parse_shard(a.shard, o.shard, o.shards);
  o.sharded = !a.shard.empty();
  o.out = a.out;
  o.figure = a.figure;
  return run_sweep(o);
}

int cmd_merge(const CommandTexts& a) {
  if (a.out.empty()) throw config::UsageError("merge: give --out FILE.json (the merged sweep)");
  return run_merge(a.positional, a.out, a.figure);
}

}  // namespace

int run_command(const std::vector<std::string>& path, const CommandTexts& texts) {
  const std::string cmd = path.empty() ? "" : path[0], sub = path.size() > 1 ? path[1] : "";
  check_output_paths(cmd == "bench" ? "bench " + (sub.empty() ? std::string("csm") : sub) : cmd, texts);
  if (cmd == "run") return cmd_run(texts);
  if (cmd == "replay") return cmd_replay(texts);
  if (cmd == "figures") return cmd_figures(texts);
  if (cmd == "sweep") return cmd_sweep(texts);
  if (cmd == "merge") return cmd_merge(texts);
  if (cmd == "twin") return cmd_twin(texts);
  if (cmd == "bench") return run_bench_command(sub, texts);
  throw config::UsageError("no command given; see hallway --help");
}

}  // namespace hallway::harness
