// The `hallway` command line: one CLI11 parser for every subcommand (each with --help and option
// groups); the option values are checked by option_values.h and config/option_values.h with
// hallway's messages. Exit codes as shared/docs/design.md says: 0 ran and every bound held, 1 a
// bound failed, 2 bad input (one message, nothing written), 3 an I/O or environment failure.
#include "harness/app/cli.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "harness/app/cli_commands.h"
#include "harness/app/option_values.h"
#include "harness/formats/errors.h"
#include "localizer/variants.h"

#ifndef HALLWAY_VERSION
#error "HALLWAY_VERSION is defined by CMake from project(VERSION)"
#endif

namespace hallway::harness {
namespace {

const char* kFooter =
    "exit status: 0 all ran and every expect bound held; 1 a bound failed; 2 bad input (message on stderr);\n"
    "3 an I/O or environment failure (an unwritable --out, disk full, no GL for the figures)";

// ---- The parser: every subcommand, its options in groups, and its help text. ----

// An option whose value is kept as text; help starts with the value's name ("N threads ..."),
// which becomes the option's metavariable in --help. An empty value (`--expect "$UNSET"`) is bad
// input, not "not given": a CI gate must not pass because a variable was unset.
CLI::Option* text(CLI::App* app, const std::string& name, std::string& into, const std::string& help,
                  const std::string& group) {
  const std::size_t space = help.find(' ');
  const CLI::Validator not_empty(
      [](const std::string& v) { return v.empty() ? std::string("an empty value; give one or leave it out") : ""; },
      "");
  return app->add_option(name, into, help.substr(space + 1))
      ->group(group)
      ->type_name(help.substr(0, space))
      ->check(not_empty);
}

void add_jobs(CLI::App* app, CommandTexts& t) {
  text(app, "--jobs", t.jobs,
       "N threads for independent work, [1, 256] (default: the cores); outputs are "
       "byte-identical for any N, times aside",
       "Speed");
}

void add_sets(CLI::App* app, CommandTexts& t, const std::string& help) {
  app->add_option("--set", t.sets, help)->group("Localizer")->type_name("KEY=VALUE")->allow_extra_args(false);
}

// --external, --external-timeout-s and --junit: a localizer project's CI (docs/external-protocol.md).
void add_externals(CLI::App* app, CommandTexts& t) {
  app->add_option("--external", t.externals,
                  "NAME=COMMAND one more variant: COMMAND (run by /bin/sh -c, once per run) speaks the line "
                  "protocol of docs/external-protocol.md on its stdin/stdout; repeatable")
      ->group("External localizers")
      ->type_name("NAME=COMMAND")
      ->allow_extra_args(false);
  text(app, "--external-timeout-s", t.external_timeout_s,
       "S how long to wait for each answer of an external localizer, (0, 3600] (default 10)", "External localizers");
  text(app, "--external-protocol", t.external_protocol,
       "V the protocol version the externals speak, 1 or 2 (default 1; 2 adds `ready`, a state and a covariance)",
       "External localizers");
  text(app, "--external-startup-timeout-s", t.external_startup_timeout_s,
       "S protocol 2: how long an external may take to answer `ready`, (0, 3600] (default 60)", "External localizers");
  text(app, "--junit", t.junit, "FILE.xml every expect bound as a JUnit test case (suite: the scenario or dataset)",
       "Output");
}

// The ROS bag options of `replay`: the bag, its topics and frames, and a replay without a reference.
void add_replay_bag(CLI::App* c, CommandTexts& t) {
  text(c, "--bag", t.bag,
       "FILE.bag the log is this ROS 1 bag (sensor_msgs/LaserScan, nav_msgs/Odometry or /tf, the mount "
       "from /tf_static); DATASET_DIR gives only the reference (keyframes, relations)",
       "Input");
  text(c, "--map", t.map,
       "MAP.yaml with --bag and no DATASET_DIR: replay the bag against this map_server map, without a "
       "reference (scores what needs no truth: time per pose, matching rate, tracking health, agreement)",
       "Input");
  text(c, "--start", t.start,
       "X,Y,THETA_DEG with --map: the robot's pose at the bag's first scan in the map's frame (m, m, deg)", "Input");
  text(c, "--scan-topic", t.scan_topic, "TOPIC the bag's LaserScan topic (default /scan)", "Input");
  text(c, "--odom-topic", t.odom_topic, "TOPIC the bag's nav_msgs/Odometry topic (default /odom)", "Input");
  text(c, "--odom-frame", t.odom_frame,
       "FRAME take the odometry from /tf as FRAME -> the base frame instead of an Odometry topic", "Input");
  text(c, "--base-frame", t.base_frame,
       "FRAME the robot's frame, where the mount starts (default: the odometry's child frame; base_link "
       "with --odom-frame)",
       "Input");
  text(c, "--odom-sample", t.odom_sample,
       "latest|interpolate the odometry at a scan: the latest reading at or before its stamp (default, as a "
       "CARMEN log records it) or interpolated at its stamp (as tf2 gives it)",
       "Input");
}

void add_replay(CLI::App& app, CommandTexts& t) {
  CLI::App* c = app.add_subcommand("replay",
                                   "Replays a real log (a folder with one *.clf, *.relations and "
                                   "*.keyframes.txt, e.g. ../shared/datasets/aces) against a map from "
                                   "its even-numbered keyframes and writes <out>/<folder name>/. Scores: "
                                   "APE at the odd-numbered keyframes, the benchmark relations, time per "
                                   "pose, matching rate.");
  c->add_option("DATASET_DIR", t.positional, "dataset folders, each replayed in turn")->type_name("");
  text(c, "--out", t.out, "DIR results folder (default: results)", "Output");
  c->add_flag("--no-figures", t.no_figures, "skip the PNG figures")->group("Output");
  c->add_flag("--write-bag", t.write_bag,
              "also write replay.bag: the replayed /scan and /odom, the mount, /estimate/<variant> and "
              "/reference (ROS 1)")
      ->group("Output");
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
  add_replay_bag(c, t);
  const std::string f = "Faults (on the replayed scans; the map stays clean)";
  text(c, "--every", t.every, "N keep every N-th scan, [1, 1000]", f);
  text(c, "--beam-dropout", t.beam_dropout, "F each reading a no-return with probability F, [0, 1)", f);
  text(c, "--range-max", t.range_max, "M readings beyond M m become no-returns, (0, 1000]", f);
  text(c, "--odometry-bias", t.odometry_bias, "F scale every odometry increment by 1 + F, [-0.5, 0.5]", f);
  text(c, "--start-offset", t.start_offset,
       "DX,DY,DTHETA_DEG start at start ⊕ offset (robot frame; |DX|,|DY| <= "
       "100 m, |DTHETA| <= 180 deg)",
       f);
  text(c, "--odometry-reverse", t.odometry_reverse,
       "T0,T1 translation increments with the wrong sign for T0 <= t < T1 (s from the log's first scan)", f);
  text(c, "--odometry-freeze", t.odometry_freeze, "T0,T1 no motion reported for T0 <= t < T1 (s)", f);
  text(c, "--odometry-jump", t.odometry_jump,
       "T,DX,DY,DTHETA_DEG the odometry pose jumps once at t = T by (DX, DY, DTHETA) in the robot frame "
       "(|DX|,|DY| <= 100 m, |DTHETA| <= 180 deg)",
       f);
  text(c, "--fault-seed", t.fault_seed, "N seed of the faults (default 1)", f);
  add_externals(c, t);
  add_jobs(c, t);
}

// The options of `bench csm` (and of `bench` alone, which is bench csm).
void add_bench_csm(CLI::App* c, CommandTexts& t) {
  text(c, "--scenario", t.scenario, "FILE scenario whose scans are matched (default scenarios/corridor70.yaml)",
       "Input");
  text(c, "--scans", t.scans, "N timed scans, [1, 100000] (default 400)", "Input");
  text(c, "--oracle-scans", t.oracle_scans, "N of them also matched by the oracle (default 60)", "Input");
  text(c, "--repeat", t.repeat, "N timed loops, the median reported, [1, 100] (default 3)", "Input");
  text(c, "--linear-window-m", t.linear_window_m, "M search window, [0, 5] m (default: the scenario's)", "Localizer");
  text(c, "--angular-window-deg", t.angular_window_deg, "D search window, [0, 180] deg", "Localizer");
  text(c, "--out", t.out, "FILE.json the figures as JSON", "Output");
}

void add_bench_twin(CLI::App& bench, CommandTexts& t) {
  CLI::App* tw = bench.add_subcommand("twin",
                                      "How well a log's twin (hallway twin) predicts the log: the log and its "
                                      "simulated twin replayed alike, per variant and fault; Kendall's tau of "
                                      "the two rankings and the share of cells within a factor 2.");
  tw->add_option("DATASET_DIR", t.positional, "the dataset folder")->type_name("");
  text(tw, "--seeds", t.seeds, "N twin seeds, [1, 100] (default 5)", "Input");
  text(tw, "--variants", t.variants, "a,b,... variants (default csm, csm_linefit, icp_ransac, csm_info)", "Localizer");
  text(tw, "--conditions", t.conditions, "a,b,... conditions (default: all; see docs/benchmarks.md)", "Input");
  add_jobs(tw, t);
  text(tw, "--out", t.out, "FILE.json the figures as JSON", "Output");
  text(tw, "--figure", t.figure, "FILE.png the twin's APE against the log's per cell, log-log", "Output");
}

void add_benches(CLI::App& app, CommandTexts& t) {
  CLI::App* bench = app.add_subcommand("bench",
                                       "Performance figures measured in one run, so ratios compare like "
                                       "with like; without a subcommand: bench csm.");
  bench->require_subcommand(0, 1);
  // bench [csm]: the same options on `bench` and on `bench csm`.
  add_bench_csm(bench, t);
  add_bench_csm(bench->add_subcommand("csm",
                                      "Times the correlative scan matcher on scans of a scenario, 541 and 180 beams, "
                                      "against the exhaustive oracle on the same scans, with the mean time of each "
                                      "phase of a match."),
                t);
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
  text(kf, "--per-query", t.per_query,
       "FILE.csv one row per matcher and query: start offset, result, errors, score, verdict, farthest range, time",
       "Output");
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
  text(rl, "--per-query", t.per_query,
       "FILE.csv one row per history and query: result, errors, score, verdict, farthest range, time", "Output");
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
  add_bench_twin(*bench, t);
}

void add_run(CLI::App& app, CommandTexts& t) {
  CLI::App* run = app.add_subcommand("run",
                                     "Simulates each scenario (every *.yaml of a DIR), runs the localizer "
                                     "variants on the same readings and writes <out>/<scenario>/.");
  run->add_option("SCENARIO", t.positional, "SCENARIO.yaml files or folders of them")->type_name("");
  text(run, "--out", t.out, "DIR results folder (default: results)", "Output");
  run->add_flag("--no-figures", t.no_figures, "skip the PNG figures")->group("Output");
  run->add_flag("--write-bag", t.write_bag,
                "also write run.bag: the first seed's /scan, /odom, mount, /ground_truth and "
                "/estimate/<variant> (ROS 1)")
      ->group("Output");
  text(run, "--seed", t.seed, "N run seed N (with --seeds K: seeds N..N+K-1), [0, 2147483647]", "Seeds");
  text(run, "--seeds", t.seeds, "K run K seeds from the scenario's seed (or --seed), [1, 1000]", "Seeds");
  text(run, "--variants", t.variants, "a,b,... localizer variants (default: the scenario's)", "Localizer");
  add_externals(run, t);
  add_jobs(run, t);
}

void add_commands(CLI::App& app, CommandTexts& t) {
  add_run(app, t);
  add_replay(app, t);

  CLI::App* twin = app.add_subcommand("twin",
                                      "Writes the twin of a real log: a scenario calibrated from it (world, "
                                      "route, scanner, base and noise fitted from the even keyframes) and "
                                      "twin.json with every fitted value and its spread.");
  twin->add_option("DATASET_DIR", t.positional, "the dataset folder")->type_name("");
  text(twin, "--out", t.out, "DIR the twin's folder (required)", "Output");

  CLI::App* fig = app.add_subcommand("figures",
                                     "Redraws the PNGs of a results folder from its files, or draws "
                                     "world.png of a world file (--world).");
  fig->add_option("RESULTS_DIR", t.positional, "a results folder of run or replay")->type_name("");
  text(fig, "--world", t.world, "WORLD.yaml draw this world's map instead", "Input");
  text(fig, "--twin", t.twin, "FILE.json draw twin.png of a bench twin JSON instead", "Input");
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
  CommandTexts texts;
  add_commands(app, texts);
  for (CLI::App* sub : app.get_subcommands({})) sub->footer(kFooter);
  try {
    if (args.empty()) throw config::UsageError("no command given; see hallway --help");
    if (args[0] == "help") {
      std::cout << app.help();
      return kExitOk;
    }
    const auto commands = app.get_subcommands({});
    if (args[0].rfind('-', 0) != 0 &&
        std::none_of(commands.begin(), commands.end(), [&](const CLI::App* c) { return c->get_name() == args[0]; }))
      throw config::UsageError("unknown command '" + args[0] +
                               "'; expected run, replay, figures, bench, sweep, merge, --help "
                               "or --version");
    try {
      std::vector<std::string> reversed(args.rbegin(), args.rend());
      app.parse(reversed);
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return app.exit(e, std::cout, std::cerr);  // --help, --version
      std::string where = "hallway";
      for (const auto& p : chosen(app)) where += " " + p;
      throw config::UsageError(std::string(e.what()) + " (see " + where + " --help)");
    }
    return run_command(chosen(app), texts);
  } catch (const config::UsageError& e) {
    std::cerr << "hallway: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const config::ConfigError& e) {
    std::cerr << "hallway: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const LogError& e) {
    std::cerr << "hallway: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const IoError& e) {
    std::cerr << "hallway: I/O failure: " << e.what() << "\n";
    return kExitIoFailure;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "hallway: I/O failure: " << e.what() << "\n";
    return kExitIoFailure;
  } catch (const std::exception& e) {
    std::cerr << "hallway: error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace hallway::harness
