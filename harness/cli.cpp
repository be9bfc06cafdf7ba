#include "harness/cli.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "harness/bench.h"
#include "harness/carmen_log.h"
#include "harness/dataset.h"
#include "harness/figures.h"
#include "harness/keyframe_bench.h"
#include "harness/localizer_settings.h"
#include "harness/log_faults.h"
#include "harness/parallel.h"
#include "harness/pipeline_bench.h"
#include "harness/relocalize_bench.h"
#include "harness/scaling_bench.h"
#include "harness/replay.h"
#include "harness/replay_expect.h"
#include "harness/scenario.h"
#include "harness/scenario_runner.h"
#include "harness/sweep.h"
#include "harness/staged_dir.h"
#include "localizer/variants.h"
#include "sim/config_error.h"

#ifndef HALLWAY_VERSION
#define HALLWAY_VERSION "0.0.0"
#endif

namespace hallway::harness {
namespace {

namespace fs = std::filesystem;
constexpr int kOk = 0, kBoundFailed = 1, kBadInput = 2, kIoFailure = 3;

const char* kUsage =
    "hallway: a simulation-in-the-loop test bed for 2D-lidar localization in long corridors\n"
    "\n"
    "usage:\n"
    "  hallway run SCENARIO.yaml|DIR ... [--out DIR] [--seed N] [--seeds N] [--variants a,b,...] [--no-figures]\n"
    "              [--jobs N]\n"
    "      Simulates each scenario (every *.yaml of a DIR), runs the localizer variants on the same readings\n"
    "      and writes <out>/<scenario>/ (default out: results). --seed N runs seed N (with --seeds K:\n"
    "      seeds N..N+K-1); --seeds K alone runs K seeds from the scenario's seed. --jobs N (default: the\n"
    "      cores) runs seeds and variants N at a time; outputs are byte-identical for any N (times aside).\n"
    "  hallway figures RESULTS_DIR [--width PX]   redraws the PNGs of a results folder from its files\n"
    "  hallway figures --world WORLD.yaml [--out DIR] [--width PX]   draws world.png of a world file\n"
    "  hallway replay DATASET_DIR [--out DIR] [--variants a,b,...] [--no-figures] [--skip-bad-lines]\n"
    "                 [--resolution M] [--expect FILE.yaml] [--set KEY=VALUE ...]\n"
    "                 [--every N] [--beam-dropout F] [--range-max M] [--odometry-bias F]\n"
    "                 [--start-offset DX,DY,DTHETA_DEG] [--fault-seed N] [--unknown-start] [--jobs N]\n"
    "      Replays a real log (a folder with one *.clf, *.relations and *.keyframes.txt, e.g.\n"
    "      ../shared/datasets/aces) against a map from its even-numbered keyframes and writes\n"
    "      <out>/<folder name>/ (default out: results, variants: all, resolution 0.05 m). Scores: APE at the\n"
    "      odd-numbered keyframes, the benchmark relations, time per pose, matching rate. --expect FILE.yaml\n"
    "      bounds the figures (exit 1 when one fails); --skip-bad-lines skips and counts malformed lines.\n"
    "      --set KEY=VALUE (repeatable) sets a key of a scenario's localizer: block, e.g.\n"
    "      --set localizer.csm.linear_window_m=0.4 (same names, ranges and units, degrees for *_deg keys).\n"
    "      Faults on the replayed scans (the map stays clean), seeded by --fault-seed N (default 1):\n"
    "      --every N keeps every N-th scan [1, 1000]; --beam-dropout F makes each reading a no-return with\n"
    "      probability F in [0, 1); --range-max M makes readings beyond M m no-returns, (0, 1000];\n"
    "      --odometry-bias F scales every odometry increment by 1 + F, [-0.5, 0.5]; --start-offset\n"
    "      DX,DY,DTHETA_DEG starts the localizers at start ⊕ offset (robot frame; |DX|,|DY| <= 100 m,\n"
    "      |DTHETA| <= 180 deg). metrics.json records localizer_config and faults. --unknown-start starts every\n"
    "      variant without a pose (lost until its first whole-map fix; scored from that fix on).\n"
    "  hallway bench keyframes DATASET_DIR [--matchers a,b] [--repeat N] [--out FILE.json] [--skip-bad-lines]\n"
    "                          [--set KEY=VALUE ...] [--oracle-queries N]\n"
    "      The keyframe-match protocol (shared/docs/keyframe-protocol.md): each matcher (default: csm, icp)\n"
    "      matches the odd keyframes' scans from the odometry prediction against a map from the even ones.\n"
    "      --set as for replay (the protocol's CSM window is ±0.5 m, ±15 deg); the JSON records localizer_config.\n"
    "      csm also reports where its time goes and, on N of the queries (default 20), the exhaustive oracle.\n"
    "  hallway bench relocalize DATASET_DIR [--history K[,K...]] [--out FILE.json] [--skip-bad-lines]\n"
    "                            [--set KEY=VALUE ...]\n"
    "      Global localization on the keyframe protocol's map and queries with no prediction: each odd\n"
    "      keyframe's scan (with --history K, and the K scans before it, joined by odometry) is matched\n"
    "      over the whole map at every heading; found, ambiguous, success and wrong rates per history\n"
    "      (default 0,10) and time per query.\n"
    "  hallway bench scaling [--lengths M,M,...] [--beams N,N,...] [--drive-m M] [--scenario FILE] [--out FILE.json]\n"
    "      Time per scan of csm against corridor length (default 70,700,1700,2800,7000 m, a 60 m drive each,\n"
    "      doors every ~7 m) and beam count (default 180,541,1081), with map size and simulation throughput.\n"
    "  hallway bench run SCENARIO.yaml [--jobs N] [--out FILE.json]\n"
    "      The whole pipeline without figures: simulated scans/s and real-time factor with odometry only and\n"
    "      with every variant, and the speed-up of --jobs N (default: the cores, at least 2) over --jobs 1,\n"
    "      with a check that both wrote the same files (times aside).\n"
    "  hallway bench [csm] [--scenario FILE] [--scans N] [--oracle-scans N] [--repeat N] [--out FILE.json]\n"
    "                [--linear-window-m M] [--angular-window-deg D]\n"
    "      Times the correlative scan matcher on scans of a scenario, 541 and 180 beams, against the\n"
    "      exhaustive oracle on the same scans, with the mean time of each phase of a match.\n"
    "  hallway sweep SCENARIO.yaml --set KEY=V1,V2,... [--set ...] [--seeds N] [--variants a,b] [--jobs N]\n"
    "                [--out FILE.json]\n"
    "      Runs the scenario for every combination of values (KEY is a dotted path into its YAML, e.g.\n"
    "      localizer.fusion.p) and prints each variant's RMSE (mean over seeds) as a table.\n"
    "  hallway --help | --version\n"
    "\n"
    "exit status: 0 all ran and every expect bound held; 1 a bound failed; 2 bad input (message on stderr);\n"
    "3 an I/O or environment failure (an unwritable --out, disk full, no GL for the figures)\n";

std::string usage() {
  std::string list;
  for (const auto& n : localizer::variant_names()) list += (list.empty() ? "" : ", ") + n;
  return kUsage + std::string("variants: ") + list + "\n";
}

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Splits "--key value" options from positional arguments; flags take no value.
struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  std::vector<std::string> flags;
  std::vector<std::pair<std::string, std::string>> in_order;  // every valued option, repeats included

  // Every value of a repeatable option (--set), in command-line order.
  std::vector<std::string> all(const std::string& k) const {
    std::vector<std::string> out;
    for (const auto& [key, value] : in_order)
      if (key == k) out.push_back(value);
    return out;
  }
  bool flag(const std::string& f) const { return std::find(flags.begin(), flags.end(), f) != flags.end(); }
  std::optional<std::string> option(const std::string& k) const {
    const auto it = options.find(k);
    return it == options.end() ? std::nullopt : std::optional<std::string>(it->second);
  }
};

Args parse(const std::vector<std::string>& args, std::size_t from, const std::vector<std::string>& valued,
           const std::vector<std::string>& flags) {
  Args a;
  for (std::size_t i = from; i < args.size(); ++i) {
    const std::string& s = args[i];
    if (s.rfind("--", 0) != 0) {
      a.positional.push_back(s);
      continue;
    }
    if (std::find(flags.begin(), flags.end(), s) != flags.end()) {
      a.flags.push_back(s);
      continue;
    }
    if (std::find(valued.begin(), valued.end(), s) == valued.end()) {
      std::string allowed;
      for (const auto& v : valued) allowed += " " + v;
      for (const auto& f : flags) allowed += " " + f;
      throw UsageError("unknown option '" + s + "'; allowed here:" + allowed);
    }
    if (i + 1 >= args.size()) throw UsageError("option " + s + " needs a value");
    a.options[s] = args[i + 1];
    a.in_order.emplace_back(s, args[++i]);
  }
  return a;
}

long long parse_int(const std::string& option, const std::string& text, long long lo, long long hi) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || v < lo || v > hi)
    throw UsageError("option " + option + ": expected a whole number in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got '" + text + "'");
  return v;
}

double parse_number(const std::string& option, const std::string& text, double lo, double hi) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !(v >= lo && v <= hi))
    throw UsageError("option " + option + ": expected a number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], got '" + text + "'");
  return v;
}

std::vector<std::string> parse_list(const std::string& option, const std::string& text,
                                    const std::vector<std::string>& allowed) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string name; std::getline(s, name, ',');) {
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string list;
      for (const auto& n : allowed) list += (list.empty() ? "" : ", ") + n;
      throw UsageError("option " + option + ": unknown name '" + name + "'; expected one of " + list);
    }
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  if (out.empty()) throw UsageError("option " + option + ": expected a comma-separated list");
  return out;
}

// --jobs N: threads for independent work (default: the machine's cores).
int parse_jobs(const Args& a) {
  const auto v = a.option("--jobs");
  return v ? int(parse_int("--jobs", *v, 1, 256)) : default_jobs();
}

std::vector<std::string> parse_variants(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string name; std::getline(s, name, ',');) {
    if (!localizer::is_variant_name(name)) {
      std::string list;
      for (const auto& n : localizer::variant_names()) list += (list.empty() ? "" : ", ") + n;
      throw UsageError("option --variants: unknown variant '" + name + "'; expected one of " + list);
    }
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  if (out.empty()) throw UsageError("option --variants: expected a comma-separated list of variants");
  return out;
}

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
  if (files.empty()) throw UsageError("run: give at least one SCENARIO.yaml or folder (see hallway --help)");
  return files;
}

int cmd_run(const std::vector<std::string>& argv) {
  const Args a = parse(argv, 1, {"--out", "--seed", "--seeds", "--variants", "--jobs"}, {"--no-figures"});
  RunOptions options;
  options.jobs = parse_jobs(a);
  if (auto o = a.option("--out")) options.out = *o;
  if (auto s = a.option("--seed")) options.seed = std::uint64_t(parse_int("--seed", *s, 0, 2147483647));
  if (auto s = a.option("--seeds")) options.seeds = int(parse_int("--seeds", *s, 1, 1000));
  if (auto v = a.option("--variants")) options.variants = parse_variants(*v);
  options.figures = !a.flag("--no-figures");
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
  for (const auto& sc : scenarios) {
    std::cerr << "running " << sc.name << " (" << sc.file << ")\n";
    const ScenarioResult r = run_scenario(sc, options);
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
  return all_passed ? kOk : kBoundFailed;
}

int cmd_figures(const std::vector<std::string>& argv) {
  const Args a = parse(argv, 1, {"--world", "--out", "--width"}, {});
  const int width = a.option("--width") ? int(parse_int("--width", *a.option("--width"), 200, 10000)) : 1600;
  if (auto world = a.option("--world")) {
    const fs::path out = a.option("--out") ? fs::path(*a.option("--out")) : fs::path(".");
    const std::string file = draw_world_figure(*world, out, width);
    std::cout << file << "\n";
    return kOk;
  }
  if (a.positional.size() != 1) throw UsageError("figures: give one RESULTS_DIR, or --world WORLD.yaml");
  const fs::path dir = a.positional[0];
  if (!fs::is_directory(dir)) throw UsageError(dir.string() + ": not a results folder");
  for (const auto& f : draw_results_figures(dir, width)) std::cout << (dir / f).string() << "\n";
  return kOk;
}

std::string one_dataset(const Args& a, const std::string& command) {
  if (a.positional.size() != 1) throw UsageError(command + ": give one DATASET_DIR (see hallway --help)");
  return a.positional[0];
}

// One line per variant, the failed bounds, and where the results went.
void print_replay(const ReplayResult& r, const fs::path& dir) {
  if (r.skipped_lines) std::fprintf(stdout, "%-8s skipped %zu malformed lines\n", r.dataset.c_str(), r.skipped_lines);
  if (r.backward_stamps || r.repeated_stamps)
    std::fprintf(stdout, "%-8s %zu scans stamped before the scan before them, %zu with the same stamp (file order kept)\n",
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
LogFaults parse_faults(const Args& a) {
  LogFaults f;
  if (auto v = a.option("--fault-seed")) f.fault_seed = std::uint64_t(parse_int("--fault-seed", *v, 0, 2147483647));
  if (auto v = a.option("--every")) f.every = std::size_t(parse_int("--every", *v, 1, 1000));
  if (auto v = a.option("--beam-dropout")) {
    f.beam_dropout = parse_number("--beam-dropout", *v, 0.0, 1.0);
    if (f.beam_dropout >= 1.0) throw UsageError("option --beam-dropout: expected a number in [0, 1), got '" + *v + "'");
  }
  if (auto v = a.option("--range-max")) {
    f.range_max_m = parse_number("--range-max", *v, 0.0, 1000.0);
    if (f.range_max_m <= 0.0) throw UsageError("option --range-max: expected a number in (0, 1000], got '" + *v + "'");
  }
  if (auto v = a.option("--odometry-bias")) f.odometry_bias = parse_number("--odometry-bias", *v, -0.5, 0.5);
  if (auto v = a.option("--start-offset")) f.start_offset = parse_offset(*v);
  return f;
}

int cmd_replay(const std::vector<std::string>& argv) {
  const Args a = parse(argv, 1,
                       {"--out", "--variants", "--resolution", "--expect", "--set", "--every", "--beam-dropout",
                        "--range-max", "--odometry-bias", "--start-offset", "--fault-seed", "--jobs"},
                       {"--no-figures", "--skip-bad-lines", "--unknown-start"});
  const std::string folder = one_dataset(a, "replay");
  ReplayOptions options;
  options.jobs = parse_jobs(a);
  if (auto o = a.option("--out")) options.out = *o;
  if (auto v = a.option("--variants")) options.variants = parse_variants(*v);
  if (auto r = a.option("--resolution")) options.map.resolution_m = parse_number("--resolution", *r, 0.01, 1.0);
  const LocalizerBlock settings =
      apply_localizer_settings(a.all("--set"), {options.map.resolution_m, options.localizer});
  options.map.resolution_m = settings.map_resolution_m;
  options.localizer = settings.config;
  if (const std::string problem = search_work_problem(options.map.resolution_m, options.localizer); !problem.empty())
    throw UsageError("--resolution: " + problem);
  options.faults = parse_faults(a);
  if (auto e = a.option("--expect")) options.expect = load_replay_expect(*e);
  options.figures = !a.flag("--no-figures");
  options.skip_bad_lines = a.flag("--skip-bad-lines");
  options.unknown_start = a.flag("--unknown-start");
  options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  std::cerr << "replaying " << folder << "\n";
  const ReplayResult r = run_replay(folder, options);
  print_replay(r, options.out / r.dataset);
  return r.passed ? kOk : kBoundFailed;
}

int cmd_bench_keyframes(const std::vector<std::string>& argv) {
  const Args a = parse(argv, 2, {"--out", "--matchers", "--repeat", "--set", "--oracle-queries"}, {"--skip-bad-lines"});
  const std::string folder = one_dataset(a, "bench keyframes");
  KeyframeBenchConfig config;
  config.localizer = apply_localizer_settings(a.all("--set"), config.localizer);
  if (auto m = a.option("--matchers")) config.matchers = parse_list("--matchers", *m, bench_matcher_names());
  if (auto r = a.option("--repeat")) config.repeat = int(parse_int("--repeat", *r, 1, 100));
  if (auto o = a.option("--oracle-queries")) config.oracle_queries = int(parse_int("--oracle-queries", *o, 0, 100000));
  DatasetConfig dc;
  dc.log.skip_bad_lines = a.flag("--skip-bad-lines");
  const Dataset d = load_dataset(folder, dc);
  if (d.log.skipped_lines)
    std::fprintf(stdout, "%s: skipped %zu malformed lines\n", d.name.c_str(), d.log.skipped_lines);
  const KeyframeBenchResult r = run_keyframe_bench(d, config);
  std::fputs(keyframe_bench_table(r).c_str(), stdout);
  std::fflush(stdout);
  if (auto o = a.option("--out")) write_text_file(*o, keyframe_bench_json(r).dump());
  return kOk;
}

int cmd_bench_relocalize(const std::vector<std::string>& argv) {
  const Args a = parse(argv, 2, {"--out", "--history", "--set"}, {"--skip-bad-lines"});
  const std::string folder = one_dataset(a, "bench relocalize");
  RelocalizeBenchConfig config;
  config.localizer = apply_localizer_settings(a.all("--set"), config.localizer);
  if (auto h = a.option("--history")) {
    config.histories.clear();
    std::stringstream s(*h);
    for (std::string part; std::getline(s, part, ',');) config.histories.push_back(int(parse_int("--history", part, 0, 100)));
    if (config.histories.empty()) throw UsageError("option --history: expected K or K1,K2,... in [0, 100]");
  }
  DatasetConfig dc;
  dc.log.skip_bad_lines = a.flag("--skip-bad-lines");
  const Dataset d = load_dataset(folder, dc);
  const RelocalizeBenchResult r = run_relocalize_bench(d, config);
  std::fputs(relocalize_bench_table(r).c_str(), stdout);
  std::fflush(stdout);
  if (auto o = a.option("--out")) write_text_file(*o, relocalize_bench_json(r).dump());
  return kOk;
}

// "A,B,C" as numbers, each in [lo, hi].
std::vector<double> parse_numbers(const std::string& option, const std::string& text, double lo, double hi) {
  std::vector<double> out;
  std::stringstream s(text);
  for (std::string part; std::getline(s, part, ',');) out.push_back(parse_number(option, part, lo, hi));
  if (out.empty()) throw UsageError("option " + option + ": expected a comma-separated list of numbers");
  return out;
}

int cmd_bench_scaling(const std::vector<std::string>& argv) {
  const Args a = parse(argv, 2, {"--out", "--lengths", "--beams", "--drive-m", "--scenario"}, {});
  if (!a.positional.empty()) throw UsageError("bench scaling: unexpected argument '" + a.positional.front() + "'");
  ScalingConfig config;
  if (auto v = a.option("--scenario")) config.base_scenario = *v;
  if (auto v = a.option("--lengths")) config.lengths_m = parse_numbers("--lengths", *v, 10.0, 10000.0);
  if (auto v = a.option("--beams")) {
    config.beams.clear();
    for (const double b : parse_numbers("--beams", *v, 2.0, 4000.0)) {
      if (b != std::floor(b)) throw UsageError("option --beams: expected whole numbers in [2, 4000]");
      config.beams.push_back(int(b));
    }
  }
  if (auto v = a.option("--drive-m")) config.drive_m = parse_number("--drive-m", *v, 1.0, 1000.0);
  const ScalingResult r = run_scaling_bench(config);
  std::fputs(scaling_table(r).c_str(), stdout);
  std::fflush(stdout);
  if (auto o = a.option("--out")) write_text_file(*o, scaling_json(r).dump());
  return kOk;
}

int cmd_bench_run(const std::vector<std::string>& argv) {
  const Args a = parse(argv, 2, {"--out", "--jobs"}, {});
  if (a.positional.size() != 1) throw UsageError("bench run: give one SCENARIO.yaml");
  PipelineBenchConfig config;
  config.scenario = a.positional.front();
  config.jobs = a.option("--jobs") ? int(parse_int("--jobs", *a.option("--jobs"), 1, 256)) : std::max(2, default_jobs());
  const PipelineBenchResult r = run_pipeline_bench(config);
  std::fputs(pipeline_bench_table(r).c_str(), stdout);
  std::fflush(stdout);
  if (auto o = a.option("--out")) write_text_file(*o, pipeline_bench_json(r).dump());
  return kOk;
}

}  // namespace

int run_cli(const std::vector<std::string>& args) {
  try {
    if (args.empty()) throw UsageError("no command given; see hallway --help");
    const std::string& cmd = args[0];
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::cout << usage();
      return kOk;
    }
    if (cmd == "--version") {
      std::cout << "hallway " << HALLWAY_VERSION << "\n";
      return kOk;
    }
    const auto asks_help = [&](std::size_t i) { return args.size() > i && (args[i] == "--help" || args[i] == "-h"); };
    const bool keyframes = cmd == "bench" && args.size() > 1 && args[1] == "keyframes";
    const bool relocalize = cmd == "bench" && args.size() > 1 && args[1] == "relocalize";
    const bool scaling = cmd == "bench" && args.size() > 1 && args[1] == "scaling";
    const bool pipeline = cmd == "bench" && args.size() > 1 && args[1] == "run";
    if ((asks_help(1) && (cmd == "run" || cmd == "replay" || cmd == "figures" || cmd == "bench" || cmd == "sweep")) ||
        ((keyframes || relocalize || scaling || pipeline) && asks_help(2))) {
      std::cout << usage();
      return kOk;
    }
    if (cmd == "run") return cmd_run(args);
    if (cmd == "replay") return cmd_replay(args);
    if (cmd == "figures") return cmd_figures(args);
    if (keyframes) return cmd_bench_keyframes(args);
    if (relocalize) return cmd_bench_relocalize(args);
    if (scaling) return cmd_bench_scaling(args);
    if (pipeline) return cmd_bench_run(args);
    if (cmd == "sweep") return run_sweep(std::vector<std::string>(args.begin() + 1, args.end()));
    if (cmd == "bench") return run_bench(std::vector<std::string>(args.begin() + 1, args.end()));
    throw UsageError("unknown command '" + cmd + "'; expected run, replay, figures, bench, sweep, --help or --version");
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
