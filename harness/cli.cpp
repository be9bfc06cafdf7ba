// The `hallway` command line: one CLI11 parser for every subcommand (each with --help and option
// groups); the option values are checked by option_values.h with hallway's messages. Exit codes as
// shared/docs/design.md says: 0 ran and every bound held, 1 a bound failed, 2 bad input (one
// message, nothing written), 3 an I/O or environment failure.
#include "harness/cli.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "harness/bench.h"
#include "harness/carmen_log.h"
#include "harness/dataset.h"
#include "harness/external_localizer.h"
#include "harness/figures.h"
#include "harness/junit.h"
#include "harness/keyframe_bench.h"
#include "harness/localizer_settings.h"
#include "harness/log_faults.h"
#include "harness/option_values.h"
#include "harness/parallel.h"
#include "harness/pipeline_bench.h"
#include "harness/relocalize_bench.h"
#include "harness/replay.h"
#include "harness/replay_expect.h"
#include "harness/scaling_bench.h"
#include "harness/scenario.h"
#include "harness/scenario_runner.h"
#include "harness/staged_dir.h"
#include "harness/sweep.h"
#include "localizer/variants.h"
#include "sim/config_error.h"

namespace hallway::harness {
namespace {

namespace fs = std::filesystem;
constexpr int kOk = 0, kBoundFailed = 1, kBadInput = 2, kIoFailure = 3;

const char* kFooter =
    "exit status: 0 all ran and every expect bound held; 1 a bound failed; 2 bad input (message on stderr);\n"
    "3 an I/O or environment failure (an unwritable --out, disk full, no GL for the figures)";

// What the options of every subcommand collect, as text: option_values.h checks each value with
// hallway's messages once the command is known.
struct Texts {
  std::vector<std::string> positional;
  std::string out, seed, seeds, variants, jobs, world, width, resolution, expect, matchers, repeat, history,
      oracle_queries, lengths, beams, drive_m, scenario, scans, oracle_scans, linear_window_m, angular_window_deg,
      shard, figure, junit, external_timeout_s;
  std::vector<std::string> sets, externals;
  bool no_figures = false, skip_bad_lines = false, unknown_start = false;
  // replay's faults
  std::string every, beam_dropout, range_max, odometry_bias, start_offset, fault_seed;
};

std::vector<std::string> scenario_files(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const auto& p : paths) {
    if (fs::is_directory(p)) {
      std::vector<std::string> in_dir;
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file() && e.path().extension() == ".yaml") in_dir.push_back(e.path().string());
      std::sort(in_dir.begin(), in_dir.end());
      if (in_dir.empty()) throw UsageError(p + ": no *.yaml scenario in this folder");
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (fs::exists(p)) {
      files.push_back(p);
    } else {
      throw UsageError(p + ": no such scenario file or folder");
    }
  }
  if (files.empty()) throw UsageError("run: give at least one SCENARIO.yaml or folder (see hallway run --help)");
  return files;
}

// --external NAME=COMMAND ... and --external-timeout-s S.
std::vector<ExternalSpec> parse_externals(const Texts& a, double& timeout_s) {
  std::vector<ExternalSpec> specs;
  for (const auto& text : a.externals) {
    specs.push_back(parse_external(text));
    for (std::size_t i = 0; i + 1 < specs.size(); ++i)
      if (specs[i].name == specs.back().name)
        throw UsageError("option --external: the name '" + specs.back().name + "' is given twice");
  }
  if (!a.external_timeout_s.empty()) {
    timeout_s = parse_number("--external-timeout-s", a.external_timeout_s, 0.0, 3600.0);
    if (timeout_s <= 0.0)
      throw UsageError("option --external-timeout-s: expected a number in (0, 3600], got '" + a.external_timeout_s +
                       "'");
  }
  return specs;
}

void print_external_failures(const std::string& source, const std::map<std::string, std::string>& failures) {
  for (const auto& [name, why] : failures)
    std::fprintf(stdout, "%-14s %-14s FAILED: %s\n", source.c_str(), name.c_str(), why.c_str());
}

int cmd_run(const Texts& a) {
  RunOptions options;
  options.externals = parse_externals(a, options.external_timeout_s);
  options.jobs = parse_jobs(a.jobs);
  if (!a.out.empty()) options.out = a.out;
  if (!a.seed.empty()) options.seed = std::uint64_t(parse_whole_number("--seed", a.seed, 0, 2147483647));
  if (!a.seeds.empty()) options.seeds = int(parse_whole_number("--seeds", a.seeds, 1, 1000));
  if (!a.variants.empty()) options.variants = parse_variants(a.variants);
  options.figures = !a.no_figures;
  options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  // Load and check every scenario before anything is run or written.
  std::vector<Scenario> scenarios;
  std::map<std::string, std::string> names;
  for (const auto& f : scenario_files(a.positional)) {
    scenarios.push_back(load_scenario(f));
    if (names.count(scenarios.back().name))
      throw UsageError(f + ": same scenario name as " + names[scenarios.back().name] + " (outputs would collide)");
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
        std::fprintf(stdout, "%-14s bound FAILED: %s = %.4f > %.4f\n", sc.name.c_str(), c.what.c_str(), c.value,
                     c.bound);
    std::fprintf(stdout, "%-14s %s -> %s\n", sc.name.c_str(), r.passed ? "passed" : "FAILED",
                 (options.out / sc.name).string().c_str());
    std::fflush(stdout);
    all_passed = all_passed && r.passed;
  }
  if (!a.junit.empty()) write_text_file(a.junit, junit_xml(suites));
  return all_passed ? kOk : kBoundFailed;
}

int figure_width(const Texts& a) {
  return a.width.empty() ? 1600 : int(parse_whole_number("--width", a.width, 200, 8000));
}

int cmd_figures(const Texts& a) {
  const int width = figure_width(a);
  if (!a.world.empty()) {
    if (!a.positional.empty()) throw UsageError("figures: give a RESULTS_DIR or --world WORLD.yaml, not both");
    std::cout << draw_world_figure(a.world, a.out.empty() ? fs::path(".") : fs::path(a.out), width) << "\n";
    return kOk;
  }
  if (a.positional.size() != 1) throw UsageError("figures: give one RESULTS_DIR, or --world WORLD.yaml");
  if (!a.out.empty()) throw UsageError("figures: --out goes with --world (a results folder is redrawn in place)");
  const fs::path dir = a.positional[0];
  if (!fs::is_directory(dir)) throw UsageError(dir.string() + ": not a results folder");
  for (const auto& f : draw_results_figures(dir, width)) std::cout << (dir / f).string() << "\n";
  return kOk;
}

std::string one_dataset(const Texts& a, const std::string& command) {
  if (a.positional.size() != 1)
    throw UsageError(command + ": give one DATASET_DIR (see hallway " + command + " --help)");
  return a.positional[0];
}

// One line per variant, the failed bounds, and where the results went.
void print_replay(const ReplayResult& r, const fs::path& dir) {
  if (r.skipped_lines) std::fprintf(stdout, "%-8s skipped %zu malformed lines\n", r.dataset.c_str(), r.skipped_lines);
  if (r.backward_stamps || r.repeated_stamps)
    std::fprintf(stdout,
                 "%-8s %zu scans stamped before the scan before them, %zu with the same stamp (file order kept)\n",
                 r.dataset.c_str(), r.backward_stamps, r.repeated_stamps);
  for (const auto& name : r.variants) {
    const ReplayVariantMetrics& m = r.score.variants.at(name);
    std::fprintf(stdout,
                 "%-8s %-12s ape %.4f m %.3f deg  relations %.4f m %.3f deg  %.3f ms/scan (median %.3f)  "
                 "matching %.1f %%\n",
                 r.dataset.c_str(), name.c_str(), m.ape.rmse_translation_m, m.ape.rmse_rotation_deg,
                 m.relations.translation_mean_m, m.relations.rotation_mean_deg, m.mean_ms_per_scan,
                 m.median_ms_per_scan, 100.0 * m.matching_rate);
  }
  for (const auto& c : r.checks)
    if (!c.passed)
      std::fprintf(stdout, "%-8s bound FAILED: %s %.4f (value %.4f)\n", r.dataset.c_str(), c.what.c_str(), c.bound,
                   c.value);
  std::fprintf(stdout, "%-8s %s -> %s\n", r.dataset.c_str(), r.passed ? "passed" : "FAILED", dir.string().c_str());
  std::fflush(stdout);
}

// "DX,DY,DTHETA_DEG" of --start-offset: metres, metres, degrees.
localizer::Pose2 parse_offset(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream s(text);
  for (std::string p; std::getline(s, p, ',');) parts.push_back(p);
  if (parts.size() != 3)
    throw UsageError("option --start-offset: expected DX,DY,DTHETA_DEG (metres, metres, degrees), got '" + text + "'");
  return {parse_number("--start-offset", parts[0], -100.0, 100.0),
          parse_number("--start-offset", parts[1], -100.0, 100.0),
          localizer::deg_to_rad(parse_number("--start-offset", parts[2], -180.0, 180.0))};
}

// The fault options of hallway replay (log_faults.h), each range-checked.
LogFaults parse_faults(const Texts& a) {
  LogFaults f;
  if (!a.fault_seed.empty())
    f.fault_seed = std::uint64_t(parse_whole_number("--fault-seed", a.fault_seed, 0, 2147483647));
  if (!a.every.empty()) f.every = std::size_t(parse_whole_number("--every", a.every, 1, 1000));
  if (!a.beam_dropout.empty()) {
    f.beam_dropout = parse_number("--beam-dropout", a.beam_dropout, 0.0, 1.0);
    if (f.beam_dropout >= 1.0)
      throw UsageError("option --beam-dropout: expected a number in [0, 1), got '" + a.beam_dropout + "'");
  }
  if (!a.range_max.empty()) {
    f.range_max_m = parse_number("--range-max", a.range_max, 0.0, 1000.0);
    if (f.range_max_m <= 0.0)
      throw UsageError("option --range-max: expected a number in (0, 1000], got '" + a.range_max + "'");
  }
  if (!a.odometry_bias.empty()) f.odometry_bias = parse_number("--odometry-bias", a.odometry_bias, -0.5, 0.5);
  if (!a.start_offset.empty()) f.start_offset = parse_offset(a.start_offset);
  return f;
}

// The dataset folders of a replay, each named by its folder (the outputs' folder name), no name twice.
std::vector<std::string> dataset_folders(const Texts& a) {
  if (a.positional.empty()) throw UsageError("replay: give at least one DATASET_DIR (see hallway replay --help)");
  std::map<std::string, std::string> names;
  for (const auto& f : a.positional) {
    const std::string name = fs::path(f).lexically_normal().filename().string();
    const std::string key = name.empty() ? fs::path(f).lexically_normal().parent_path().filename().string() : name;
    if (names.count(key)) throw UsageError(f + ": same dataset name as " + names[key] + " (outputs would collide)");
    names[key] = f;
  }
  return a.positional;
}

int cmd_replay(const Texts& a) {
  const std::vector<std::string> folders = dataset_folders(a);
  ReplayOptions options;
  options.externals = parse_externals(a, options.external_timeout_s);
  options.jobs = parse_jobs(a.jobs);
  if (!a.out.empty()) options.out = a.out;
  if (!a.variants.empty()) options.variants = parse_variants(a.variants);
  if (!a.resolution.empty()) options.map.resolution_m = parse_number("--resolution", a.resolution, 0.01, 1.0);
  const LocalizerBlock settings = apply_localizer_settings(a.sets, {options.map.resolution_m, options.localizer});
  options.map.resolution_m = settings.map_resolution_m;
  options.localizer = settings.config;
  if (const std::string problem = search_work_problem(options.map.resolution_m, options.localizer); !problem.empty())
    throw UsageError("--resolution: " + problem);
  options.faults = parse_faults(a);
  if (!a.expect.empty()) options.expect = load_replay_expect(a.expect);
  if (folders.size() > 1 && !options.expect.dataset.empty())
    throw UsageError(a.expect + ": its bounds are for dataset '" + options.expect.dataset +
                     "'; replay that dataset alone, or give an --expect file without a dataset key");
  options.figures = !a.no_figures;
  options.skip_bad_lines = a.skip_bad_lines;
  options.unknown_start = a.unknown_start;
  options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  bool all_passed = true;
  std::vector<JunitSuite> suites;
  for (const auto& folder : folders) {
    std::cerr << "replaying " << folder << "\n";
    const ReplayResult r = run_replay(folder, options);
    print_external_failures(r.dataset, r.external_failures);
    print_replay(r, options.out / r.dataset);
    suites.push_back({r.dataset, r.checks, r.external_failures, r.wall_s});
    all_passed = all_passed && r.passed;
  }
  if (!a.junit.empty()) write_text_file(a.junit, junit_xml(suites));
  return all_passed ? kOk : kBoundFailed;
}

Dataset dataset_for_bench(const Texts& a, const std::string& command) {
  const std::string folder = one_dataset(a, command);
  DatasetConfig dc;
  dc.log.skip_bad_lines = a.skip_bad_lines;
  Dataset d = load_dataset(folder, dc);
  if (d.log.skipped_lines)
    std::fprintf(stdout, "%s: skipped %zu malformed lines\n", d.name.c_str(), d.log.skipped_lines);
  return d;
}

// A bench's table on stdout, its JSON with --out.
int finish_bench(const Texts& a, const std::string& table, const Json& json) {
  std::fputs(table.c_str(), stdout);
  std::fflush(stdout);
  if (!a.out.empty()) write_text_file(a.out, dump_json(json));
  return kOk;
}

int cmd_bench_keyframes(const Texts& a) {
  KeyframeBenchConfig config;
  config.localizer = apply_localizer_settings(a.sets, config.localizer);
  if (!a.matchers.empty()) config.matchers = parse_names("--matchers", a.matchers, bench_matcher_names());
  if (!a.repeat.empty()) config.repeat = int(parse_whole_number("--repeat", a.repeat, 1, 100));
  if (!a.oracle_queries.empty())
    config.oracle_queries = int(parse_whole_number("--oracle-queries", a.oracle_queries, 0, 100000));
  const KeyframeBenchResult r = run_keyframe_bench(dataset_for_bench(a, "bench keyframes"), config);
  return finish_bench(a, keyframe_bench_table(r), keyframe_bench_json(r));
}

int cmd_bench_relocalize(const Texts& a) {
  RelocalizeBenchConfig config;
  config.localizer = apply_localizer_settings(a.sets, config.localizer);
  if (!a.history.empty()) {
    config.histories.clear();
    for (const auto& part : split_list(a.history))
      config.histories.push_back(int(parse_whole_number("--history", part, 0, 100)));
    if (config.histories.empty()) throw UsageError("option --history: expected K or K1,K2,... in [0, 100]");
  }
  const RelocalizeBenchResult r = run_relocalize_bench(dataset_for_bench(a, "bench relocalize"), config);
  return finish_bench(a, relocalize_bench_table(r), relocalize_bench_json(r));
}

int cmd_bench_scaling(const Texts& a) {
  if (!a.positional.empty()) throw UsageError("bench scaling: unexpected argument '" + a.positional.front() + "'");
  ScalingConfig config;
  if (!a.scenario.empty()) config.base_scenario = a.scenario;
  if (!a.lengths.empty()) config.lengths_m = parse_numbers("--lengths", a.lengths, 10.0, 10000.0);
  if (!a.beams.empty()) {
    config.beams.clear();
    for (const double b : parse_numbers("--beams", a.beams, 2.0, 4000.0)) {
      if (b != std::floor(b)) throw UsageError("option --beams: expected whole numbers in [2, 4000]");
      config.beams.push_back(int(b));
    }
  }
  if (!a.drive_m.empty()) config.drive_m = parse_number("--drive-m", a.drive_m, 1.0, 1000.0);
  const ScalingResult r = run_scaling_bench(config);
  return finish_bench(a, scaling_table(r), scaling_json(r));
}

int cmd_bench_run(const Texts& a) {
  if (a.positional.size() != 1) throw UsageError("bench run: give one SCENARIO.yaml");
  PipelineBenchConfig config;
  config.scenario = a.positional.front();
  config.jobs = a.jobs.empty() ? std::max(2, default_jobs()) : parse_jobs(a.jobs);
  const PipelineBenchResult r = run_pipeline_bench(config);
  return finish_bench(a, pipeline_bench_table(r), pipeline_bench_json(r));
}

int cmd_bench_csm(const Texts& a) {
  if (!a.positional.empty()) throw UsageError("bench: unexpected argument '" + a.positional.front() + "'");
  CsmBenchOptions o;
  if (!a.scenario.empty()) o.scenario = a.scenario;
  if (!a.scans.empty()) o.scans = int(parse_whole_number("--scans", a.scans, 1, 100000));
  if (!a.oracle_scans.empty()) o.oracle_scans = int(parse_whole_number("--oracle-scans", a.oracle_scans, 1, 100000));
  if (!a.repeat.empty()) o.repeat = int(parse_whole_number("--repeat", a.repeat, 1, 100));
  o.out = a.out;
  if (!a.linear_window_m.empty()) o.linear_window_m = parse_number("--linear-window-m", a.linear_window_m, 0.0, 5.0);
  if (!a.angular_window_deg.empty())
    o.angular_window_deg = parse_number("--angular-window-deg", a.angular_window_deg, 0.0, 180.0);
  return run_bench(o);
}

int cmd_sweep(const Texts& a) {
  SweepOptions o;
  if (a.positional.size() > 1)
    throw UsageError("sweep: give one SCENARIO.yaml (got " + std::to_string(a.positional.size()) + ")");
  if (!a.positional.empty()) o.scenario = a.positional.front();
  for (const auto& s : a.sets) o.axes.push_back(parse_sweep_axis(s));
  if (!a.seeds.empty()) o.seeds = int(parse_whole_number("--seeds", a.seeds, 1, 1000));
  if (!a.variants.empty()) o.variants = parse_variants(a.variants);
  o.jobs = parse_jobs(a.jobs);
  if (!a.shard.empty()) parse_shard(a.shard, o.shard, o.shards);
  o.out = a.out;
  o.figure = a.figure;
  return run_sweep(o);
}

int cmd_merge(const Texts& a) {
  if (a.out.empty()) throw UsageError("merge: give --out FILE.json (the merged sweep)");
  return run_merge(a.positional, a.out, a.figure);
}

// ---- The parser: every subcommand, its options in groups, and its help text. ----

// An option whose value is kept as text; help starts with the value's name ("N threads ..."),
// which becomes the option's metavariable in --help.
CLI::Option* text(CLI::App* app, const std::string& name, std::string& into, const std::string& help,
                  const std::string& group) {
  const std::size_t space = help.find(' ');
  return app->add_option(name, into, help.substr(space + 1))->group(group)->type_name(help.substr(0, space));
}

void add_jobs(CLI::App* app, Texts& t) {
  text(app, "--jobs", t.jobs,
       "N threads for independent work, [1, 256] (default: the cores); outputs are "
       "byte-identical for any N, times aside",
       "Speed");
}

void add_sets(CLI::App* app, Texts& t, const std::string& help) {
  app->add_option("--set", t.sets, help)->group("Localizer")->type_name("KEY=VALUE")->allow_extra_args(false);
}

// --external, --external-timeout-s and --junit: a localizer project's CI (README, "External localizers").
void add_externals(CLI::App* app, Texts& t) {
  app->add_option("--external", t.externals,
                  "NAME=COMMAND one more variant: COMMAND (run by /bin/sh -c, once per run) speaks the line "
                  "protocol of README on its stdin/stdout; repeatable")
      ->group("External localizers")
      ->type_name("NAME=COMMAND")
      ->allow_extra_args(false);
  text(app, "--external-timeout-s", t.external_timeout_s,
       "S how long to wait for each answer of an external localizer, (0, 3600] (default 10)", "External localizers");
  text(app, "--junit", t.junit, "FILE.xml every expect bound as a JUnit test case (suite: the scenario or dataset)",
       "Output");
}

void add_replay(CLI::App& app, Texts& t) {
  CLI::App* c = app.add_subcommand("replay",
                                   "Replays a real log (a folder with one *.clf, *.relations and "
                                   "*.keyframes.txt, e.g. ../shared/datasets/aces) against a map from "
                                   "its even-numbered keyframes and writes <out>/<folder name>/. Scores: "
                                   "APE at the odd-numbered keyframes, the benchmark relations, time per "
                                   "pose, matching rate.");
  c->add_option("DATASET_DIR", t.positional, "dataset folders, each replayed in turn")->type_name("");
  text(c, "--out", t.out, "DIR results folder (default: results)", "Output");
  c->add_flag("--no-figures", t.no_figures, "skip the PNG figures")->group("Output");
  text(c, "--expect", t.expect, "FILE.yaml bounds on the figures (exit 1 when one fails)", "Output");
  text(c, "--variants", t.variants, "a,b,... localizer variants (default: all)", "Localizer");
  text(c, "--resolution", t.resolution, "M map resolution, [0.01, 1] m (default 0.05)", "Localizer");
  add_sets(c, t,
           "a key of a scenario's localizer: block, e.g. localizer.csm.linear_window_m=0.4 (same names, "
           "ranges and units; degrees for *_deg keys); repeatable");
  c->add_flag("--unknown-start", t.unknown_start,
              "start every variant without a pose (lost until its first "
              "whole-map fix; scored from that fix on)")
      ->group("Localizer");
  c->add_flag("--skip-bad-lines", t.skip_bad_lines, "skip and count malformed log lines")->group("Input");
  const std::string f = "Faults (on the replayed scans; the map stays clean)";
  text(c, "--every", t.every, "N keep every N-th scan, [1, 1000]", f);
  text(c, "--beam-dropout", t.beam_dropout, "F each reading a no-return with probability F, [0, 1)", f);
  text(c, "--range-max", t.range_max, "M readings beyond M m become no-returns, (0, 1000]", f);
  text(c, "--odometry-bias", t.odometry_bias, "F scale every odometry increment by 1 + F, [-0.5, 0.5]", f);
  text(c, "--start-offset", t.start_offset,
       "DX,DY,DTHETA_DEG start at start ⊕ offset (robot frame; |DX|,|DY| <= "
       "100 m, |DTHETA| <= 180 deg)",
       f);
  text(c, "--fault-seed", t.fault_seed, "N seed of the faults (default 1)", f);
  add_externals(c, t);
  add_jobs(c, t);
}

void add_benches(CLI::App& app, Texts& t) {
  CLI::App* bench = app.add_subcommand("bench",
                                       "Performance figures measured in one run, so ratios compare like "
                                       "with like; without a subcommand: bench csm.");
  bench->require_subcommand(0, 1);
  // bench [csm]: the same options on `bench` and on `bench csm`.
  for (CLI::App* c : {bench, bench->add_subcommand("csm",
                                                   "Times the correlative scan matcher on scans of a "
                                                   "scenario, 541 and 180 beams, against the exhaustive "
                                                   "oracle on the same scans, with the mean time of each "
                                                   "phase of a match.")}) {
    text(c, "--scenario", t.scenario, "FILE scenario whose scans are matched (default scenarios/corridor70.yaml)",
         "Input");
    text(c, "--scans", t.scans, "N timed scans, [1, 100000] (default 400)", "Input");
    text(c, "--oracle-scans", t.oracle_scans, "N of them also matched by the oracle (default 60)", "Input");
    text(c, "--repeat", t.repeat, "N timed loops, the median reported, [1, 100] (default 3)", "Input");
    text(c, "--linear-window-m", t.linear_window_m, "M search window, [0, 5] m (default: the scenario's)", "Localizer");
    text(c, "--angular-window-deg", t.angular_window_deg, "D search window, [0, 180] deg", "Localizer");
    text(c, "--out", t.out, "FILE.json the figures as JSON", "Output");
  }
  CLI::App* kf = bench->add_subcommand("keyframes",
                                       "The keyframe-match protocol (shared/docs/keyframe-protocol.md): "
                                       "each matcher matches the odd keyframes' scans from the odometry "
                                       "prediction against a map from the even ones.");
  kf->add_option("DATASET_DIR", t.positional, "the dataset folder")->type_name("");
  text(kf, "--matchers", t.matchers, "a,b matchers (default: csm, icp)", "Localizer");
  text(kf, "--repeat", t.repeat, "N timed repeats, [1, 100]", "Input");
  text(kf, "--oracle-queries", t.oracle_queries, "N queries also matched by the exhaustive oracle (default 20)",
       "Input");
  add_sets(kf, t, "a localizer key, as for replay (the protocol's CSM window is ±0.5 m, ±15 deg); repeatable");
  kf->add_flag("--skip-bad-lines", t.skip_bad_lines, "skip and count malformed log lines")->group("Input");
  text(kf, "--out", t.out, "FILE.json the figures as JSON (records localizer_config)", "Output");
  CLI::App* rl = bench->add_subcommand("relocalize",
                                       "Global localization on the keyframe protocol's map and "
                                       "queries with no prediction: found, ambiguous, success and "
                                       "wrong rates per history length and time per query.");
  rl->add_option("DATASET_DIR", t.positional, "the dataset folder")->type_name("");
  text(rl, "--history", t.history, "K[,K...] scans joined by odometry before each query, [0, 100] (default 0,10)",
       "Input");
  add_sets(rl, t, "a localizer key, as for replay; repeatable");
  rl->add_flag("--skip-bad-lines", t.skip_bad_lines, "skip and count malformed log lines")->group("Input");
  text(rl, "--out", t.out, "FILE.json the figures as JSON", "Output");
  CLI::App* sc = bench->add_subcommand("scaling",
                                       "Time per scan of csm against corridor length (a 60 m drive each, "
                                       "doors every ~7 m) and beam count, with map size and simulation "
                                       "throughput.");
  sc->add_option("ARGS", t.positional)->group("");
  text(sc, "--lengths", t.lengths, "M,M,... corridor lengths, [10, 10000] m (default 70,700,1700,2800,7000)", "Input");
  text(sc, "--beams", t.beams, "N,N,... beam counts, [2, 4000] (default 180,541,1081)", "Input");
  text(sc, "--drive-m", t.drive_m, "M drive length, [1, 1000] m (default 60)", "Input");
  text(sc, "--scenario", t.scenario, "FILE the scenario whose robot, lidar and localizer are used", "Input");
  text(sc, "--out", t.out, "FILE.json the figures as JSON", "Output");
  CLI::App* run = bench->add_subcommand("run",
                                        "The whole pipeline without figures: simulated scans/s and real-time "
                                        "factor with odometry only and with every variant, and the speed-up "
                                        "of --jobs N over --jobs 1, with a check that both wrote the same "
                                        "files (times aside).");
  run->add_option("SCENARIO", t.positional, "the scenario")->type_name("");
  text(run, "--jobs", t.jobs, "N threads of the parallel run, [1, 256] (default: the cores, at least 2)", "Speed");
  text(run, "--out", t.out, "FILE.json the figures as JSON", "Output");
}

void add_commands(CLI::App& app, Texts& t) {
  CLI::App* run = app.add_subcommand("run",
                                     "Simulates each scenario (every *.yaml of a DIR), runs the localizer "
                                     "variants on the same readings and writes <out>/<scenario>/.");
  run->add_option("SCENARIO", t.positional, "SCENARIO.yaml files or folders of them")->type_name("");
  text(run, "--out", t.out, "DIR results folder (default: results)", "Output");
  run->add_flag("--no-figures", t.no_figures, "skip the PNG figures")->group("Output");
  text(run, "--seed", t.seed, "N run seed N (with --seeds K: seeds N..N+K-1), [0, 2147483647]", "Seeds");
  text(run, "--seeds", t.seeds, "K run K seeds from the scenario's seed (or --seed), [1, 1000]", "Seeds");
  text(run, "--variants", t.variants, "a,b,... localizer variants (default: the scenario's)", "Localizer");
  add_externals(run, t);
  add_jobs(run, t);

  add_replay(app, t);

  CLI::App* fig = app.add_subcommand("figures",
                                     "Redraws the PNGs of a results folder from its files, or draws "
                                     "world.png of a world file (--world).");
  fig->add_option("RESULTS_DIR", t.positional, "a results folder of run or replay")->type_name("");
  text(fig, "--world", t.world, "WORLD.yaml draw this world's map instead", "Input");
  text(fig, "--out", t.out, "DIR where world.png goes (default: .)", "Output");
  text(fig, "--width", t.width, "PX image width, [200, 8000] (default 1600)", "Output");

  add_benches(app, t);

  CLI::App* sweep = app.add_subcommand("sweep",
                                       "Runs the scenario for every combination of values and prints "
                                       "each variant's RMSE (mean over seeds) as a table; --shard K/N runs "
                                       "one of N disjoint parts, for hallway merge.");
  sweep->add_option("SCENARIO", t.positional, "the scenario")->type_name("");
  sweep
      ->add_option("--set", t.sets,
                   "KEY=V1,V2,... a dotted path into the scenario's YAML (e.g. "
                   "localizer.fusion.p) and its values; repeatable, one axis each")
      ->group("Grid")
      ->type_name("")
      ->allow_extra_args(false);
  text(sweep, "--seeds", t.seeds, "N seeds per combination, [1, 1000] (default: the scenario's)", "Grid");
  text(sweep, "--variants", t.variants, "a,b,... localizer variants (default: the scenario's)", "Grid");
  text(sweep, "--shard", t.shard, "K/N run the K-th of N disjoint parts of the grid (needs --out)", "Cluster");
  text(sweep, "--out", t.out, "FILE.json the table as JSON (with --shard: the shard, for merge)", "Output");
  text(sweep, "--figure", t.figure, "FILE.png RMSE against each swept parameter, one line per variant", "Output");
  add_jobs(sweep, t);

  CLI::App* merge = app.add_subcommand("merge",
                                       "Combines the shards of a sweep into exactly the JSON, table and "
                                       "figure of the unsharded sweep.");
  merge->add_option("SHARD", t.positional, "SHARD.json files, one per shard")->type_name("");
  text(merge, "--out", t.out, "FILE.json the merged sweep", "Output");
  text(merge, "--figure", t.figure, "FILE.png RMSE against each swept parameter, one line per variant", "Output");
}

// The command that ran: "run", "bench keyframes", ...
std::vector<std::string> chosen(const CLI::App& app) {
  std::vector<std::string> path;
  const CLI::App* at = &app;
  while (true) {
    const auto subs = at->get_subcommands();
    if (subs.empty()) return path;
    at = subs.front();
    path.push_back(at->get_name());
  }
}

int dispatch(const std::vector<std::string>& path, const Texts& t) {
  const std::string cmd = path.empty() ? "" : path[0], sub = path.size() > 1 ? path[1] : "";
  if (cmd == "run") return cmd_run(t);
  if (cmd == "replay") return cmd_replay(t);
  if (cmd == "figures") return cmd_figures(t);
  if (cmd == "sweep") return cmd_sweep(t);
  if (cmd == "merge") return cmd_merge(t);
  if (cmd == "bench" && sub == "keyframes") return cmd_bench_keyframes(t);
  if (cmd == "bench" && sub == "relocalize") return cmd_bench_relocalize(t);
  if (cmd == "bench" && sub == "scaling") return cmd_bench_scaling(t);
  if (cmd == "bench" && sub == "run") return cmd_bench_run(t);
  if (cmd == "bench") return cmd_bench_csm(t);
  throw UsageError("no command given; see hallway --help");
}

std::string footer() {
  std::string list;
  for (const auto& n : localizer::variant_names()) list += (list.empty() ? "" : ", ") + n;
  return std::string("\nvariants: ") + list + "\n" + kFooter + "\n";
}

}  // namespace

int run_cli(const std::vector<std::string>& args) {
  CLI::App app{"hallway: a simulation-in-the-loop test bed for 2D-lidar localization in long corridors", "hallway"};
  app.set_version_flag("--version", std::string("hallway ") + HALLWAY_VERSION);
  app.footer(footer());
  app.require_subcommand(0, 1);
  app.get_formatter()->column_width(32);
  Texts texts;
  add_commands(app, texts);
  for (CLI::App* sub : app.get_subcommands({})) sub->footer(kFooter);
  try {
    if (args.empty()) throw UsageError("no command given; see hallway --help");
    if (args[0] == "help") {
      std::cout << app.help();
      return kOk;
    }
    const auto commands = app.get_subcommands({});
    if (args[0].rfind('-', 0) != 0 &&
        std::none_of(commands.begin(), commands.end(), [&](const CLI::App* c) { return c->get_name() == args[0]; }))
      throw UsageError("unknown command '" + args[0] +
                       "'; expected run, replay, figures, bench, sweep, merge, --help "
                       "or --version");
    try {
      std::vector<std::string> reversed(args.rbegin(), args.rend());
      app.parse(reversed);
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return app.exit(e, std::cout, std::cerr);  // --help, --version
      std::string where = "hallway";
      for (const auto& p : chosen(app)) where += " " + p;
      throw UsageError(std::string(e.what()) + " (see " + where + " --help)");
    }
    return dispatch(chosen(app), texts);
  } catch (const UsageError& e) {
    std::cerr << "hallway: " << e.what() << "\n";
    return kBadInput;
  } catch (const sim::ConfigError& e) {
    std::cerr << "hallway: " << e.what() << "\n";
    return kBadInput;
  } catch (const LogError& e) {
    std::cerr << "hallway: " << e.what() << "\n";
    return kBadInput;
  } catch (const IoError& e) {
    std::cerr << "hallway: I/O failure: " << e.what() << "\n";
    return kIoFailure;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "hallway: I/O failure: " << e.what() << "\n";
    return kIoFailure;
  } catch (const std::exception& e) {
    std::cerr << "hallway: error: " << e.what() << "\n";
    return kBadInput;
  }
}

}  // namespace hallway::harness
