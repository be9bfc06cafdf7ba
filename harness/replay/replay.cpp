#include "harness/replay/replay.h"

#include <algorithm>
#include <cstdio>

#include "config/config_error.h"
#include "harness/figures/figures.h"
#include "harness/formats/dataset.h"
#include "harness/formats/staged_dir.h"
#include "harness/formats/trajectory_io.h"
#include "harness/run/localizer_settings.h"
#include "harness/run/run_bag.h"
#include "harness/run/run_files.h"
#include "harness/run/run_loop.h"
#include "harness/run/stopwatch.h"
#include "sim/map_server.h"

namespace hallway::harness {

namespace fs = std::filesystem;

RunRecord replay_log(const CarmenLog& log, const ReplayStart& start, const std::vector<std::string>& variants,
                     const localizer::LocalizerConfig& config, const RunMap& map, bool unknown_start,
                     const std::function<void(const std::string&)>& progress, int jobs,
                     const ExternalLocalizers* externals) {
  const auto t_start = Clock::now();
  RunRecord run;
  run.first_scan = start.scan;
  run.unknown_start = unknown_start;
  const localizer::Pose2 odom0 = log.scans.at(start.scan).odom;
  localizer::Pose2 odom = odom0;
  for (std::size_t i = start.scan; i < log.scans.size(); ++i) {
    const CarmenScan& s = log.scans[i];
    if (s.has_odom) odom = s.odom;
    run.stamps_s.push_back(s.ipc_stamp_s);
    run.odometry.push_back(odom);
  }
  if (progress)
    progress(log.path + ": " + std::to_string(run.odometry.size()) + " scans, " + std::to_string(variants.size()) +
             " variants");
  const TrackInput input{config,
                         map,
                         start.T_map_base,
                         odom0,
                         unknown_start,
                         run.odometry,
                         [&](std::size_t i) -> const localizer::LaserScan& { return log.scans[start.scan + i].scan; },
                         externals};
  track_variants(variants, input, jobs, run);
  run.wall_time_s = ms_since(t_start) / 1000.0;
  return run;
}

namespace {

ReplayStart start_of(const Dataset& d) {
  if (d.keyframes.empty()) throw LogError(d.keyframes_path + ": no keyframes; the replay starts at the first one");
  return {d.keyframes.front().scan_index, d.keyframes.front().pose};
}

// <variant>.clf: the replayed scans as ROBOTLASER1 lines, in the log's file order, whose robot pose
// is the variant's estimate (T_map_base) and laser pose the estimate ⊕ the scan's mount, for
// evaluators that read CARMEN logs (e.g. the benchmark's own, which reads either pose).
std::string estimate_log(const Dataset& d, const CarmenLog& replayed, const RunRecord& run, const VariantTrack& track) {
  bool mounted = false;
  for (std::size_t i = 0; i < track.scans.size(); ++i) {
    const localizer::Pose2& m = replayed.scans[run.first_scan + i].scan.T_base_laser;
    mounted = mounted || m.x != 0.0 || m.y != 0.0 || m.theta != 0.0;
  }
  std::string out =
      "# hallway replay of " + d.name + " (" + d.log_path + "), variant " + track.name +
      "\n# ROBOTLASER1 per replayed scan, in the log's file order (stamps may step back, as Intel's do)" +
      "\n# robot pose = the estimate (the keyframes' map frame), laser pose = robot pose + the scan's mount\n" +
      (mounted ? "# the log's laser lines state a mount\n"
               : "# the log states no laser mount (mount zero): laser pose = robot pose = the estimate\n");
  for (std::size_t i = 0; i < track.scans.size(); ++i)
    write_carmen_robotlaser1_line(out, replayed.scans[run.first_scan + i].scan, track.scans[i].estimate.pose);
  return out;
}

// per_scan.csv and timing.csv name each row by its scan index in the first column. The replay
// indexes the faulted log; with --every its scans are not consecutive in the source log, so the
// column is mapped back to the source's index.
std::string with_source_index(const std::string& csv, const std::vector<std::size_t>& source_scan) {
  std::string out;
  std::size_t pos = 0;
  bool header = true;
  while (pos < csv.size()) {
    const std::size_t end = std::min(csv.find('\n', pos), csv.size());
    const std::string line = csv.substr(pos, end - pos);
    pos = end + 1;
    const std::size_t comma = std::min(line.find(','), line.size());
    if (header || comma == 0) {
      out += line + "\n";
      header = false;
      continue;
    }
    const std::size_t row = std::stoul(line.substr(0, comma));
    out += std::to_string(source_scan.at(row)) + line.substr(comma) + "\n";
  }
  return out;
}

// Dead reckoning in the map frame from the start (the `odometry` variant's track, written even
// when that variant does not run).
std::vector<localizer::Pose2> dead_reckoning_of(const RunRecord& run, const ReplayStart& start) {
  std::vector<localizer::Pose2> out;
  for (const auto& odom : run.odometry) out.push_back(start.T_map_base * between(run.odometry.front(), odom));
  return out;
}

// replay.bag (run/run_bag.h): the replayed scans with the odometry the variants saw at each (in the
// faulted log's order; a bag keeps them in stamp order), the mount of the first, the tracks and
// the held-out keyframes as /reference.
void write_replay_bag(const fs::path& path, const CarmenLog& replayed, const RunRecord& run, const ReplayStart& start,
                      const std::vector<Keyframe>& held_out) {
  BagWriter bag(path);
  write_bag_mount(bag, run.stamps_s.front(), replayed.scans.at(run.first_scan).scan.T_base_laser);
  for (std::size_t i = 0; i < run.stamps_s.size(); ++i) {
    const OdomVelocity v =
        i == 0 ? OdomVelocity{}
               : odometry_velocity(run.odometry[i - 1], run.stamps_s[i - 1], run.odometry[i], run.stamps_s[i]);
    write_bag_odometry(bag, run.stamps_s[i], run.odometry[i], v.tv_mps, v.rv_radps);
    write_bag_scan(bag, replayed.scans[run.first_scan + i].scan);
  }
  write_bag_estimates(bag, run, dead_reckoning_of(run, start));
  for (const Keyframe& k : held_out) bag.pose("/reference", k.stamp_s, k.pose, kBagMapFrame);
  bag.close();
}

void write_tracks(const fs::path& dir, const Dataset& d, const FaultedLog& replayed, const RunRecord& run,
                  const ReplayStart& start) {
  const std::vector<localizer::Pose2> dead_reckoning = dead_reckoning_of(run, start);
  write_text_file(dir / "odometry.tum", tum_text(run.stamps_s, dead_reckoning));
  for (const VariantTrack& track : run.variants) {
    write_text_file(dir / (track.name + ".clf"), estimate_log(d, replayed.log, run, track));
    if (track.name == "odometry") continue;
    std::vector<localizer::Pose2> poses;
    for (const auto& s : track.scans) poses.push_back(s.estimate.pose);
    write_text_file(dir / (track.name + ".tum"), tum_text(run.stamps_s, poses));
  }
  write_text_file(dir / "per_scan.csv", with_source_index(per_scan_csv(run), replayed.source_scan));
  write_text_file(dir / "timing.csv", with_source_index(timing_csv(run), replayed.source_scan));
}

// relations_scored.relations: the relations the replay scored, in the input's format, each stamp
// the one its scan has in the log and in <variant>.clf, so that the benchmark's metricEvaluator
// scores the same relations (docs/replay.md).
void write_scored_relations(const fs::path& dir, const CarmenLog& replayed, const std::vector<Relation>& scored) {
  std::vector<Relation> out = scored;
  for (Relation& r : out) {
    r.from_stamp_s = replayed.scans.at(r.from_scan).ipc_stamp_s;
    r.to_stamp_s = replayed.scans.at(r.to_scan).ipc_stamp_s;
  }
  write_text_file(dir / "relations_scored.relations", relations_text(out));
}

void write_reference(const fs::path& dir, const Dataset& d, const KeyframeSplit& split) {
  std::vector<double> stamps;
  std::vector<localizer::Pose2> poses;
  for (const Keyframe& k : split.held_out) {
    stamps.push_back(k.stamp_s);
    poses.push_back(k.pose);
  }
  write_text_file(dir / "reference.tum", tum_text(stamps, poses));
  write_text_file(dir / "keyframes.csv", keyframes_csv(d.keyframes));
}

// The held-out keyframes and the relations in the faulted log's scan indices; a scan that --every
// dropped maps to kDroppedScan, outside the replay, so the scoring leaves it out.
std::vector<Keyframe> keyframes_in(const std::vector<Keyframe>& keyframes, const std::vector<std::size_t>& index) {
  std::vector<Keyframe> out = keyframes;
  for (Keyframe& k : out) k.scan_index = index.at(k.scan_index);
  return out;
}

std::vector<Relation> relations_in(const std::vector<Relation>& relations, const std::vector<std::size_t>& index) {
  std::vector<Relation> out = relations;
  for (Relation& r : out) {
    r.from_scan = index.at(r.from_scan);
    r.to_scan = index.at(r.to_scan);
  }
  return out;
}

ReplayResult summary(const Dataset& d, const FaultedLog& replayed, const RunRecord& run,
                     const localizer::OccupancyGrid& grid, const KeyframeSplit& split) {
  ReplayResult r;
  r.dataset = d.name;
  r.log_path = d.log_path;
  r.log_scans = d.log.scans.size();
  r.first_scan = replayed.source_scan.at(run.first_scan);
  r.replayed_scans = run.stamps_s.size();
  r.skipped_lines = d.log.skipped_lines;
  r.backward_stamps = d.log.backward_stamps;
  r.repeated_stamps = d.log.repeated_stamps;
  r.skipped_messages = d.log.skipped_messages;
  r.no_return_m = d.log.no_return_m;
  r.keyframes = d.keyframes.size();
  r.map_keyframes = split.map.size();
  r.relations = d.relations.size();
  r.map_resolution_m = grid.resolution_m;
  r.map_width = grid.width;
  r.map_height = grid.height;
  for (const auto& t : run.variants) r.variants.push_back(t.name);
  return r;
}

// A bag without a reference (--map): the log alone, named after the bag's file.
Dataset bag_alone(const ReplayOptions& options) {
  Dataset d;
  d.name = fs::path(options.bag).stem().string();
  d.log_path = options.bag;
  d.log = read_ros_bag(options.bag, options.bag_reader);
  if (d.log.scans.empty()) throw LogError(options.bag + ": no scans to replay");
  return d;
}

Dataset load_dataset_for_replay(const std::string& folder, const ReplayOptions& options) {
  DatasetConfig config;
  config.log.skip_bad_lines = options.skip_bad_lines;
  return options.bag.empty()
             ? load_dataset(folder, config)
             : load_dataset_with_log(folder, read_ros_bag(options.bag, options.bag_reader), options.bag, config);
}

// The dataset (or, with --map, the bag alone), and the --expect file's `dataset:` checked against
// its name: the folder's, or the bag's file name without .bag.
Dataset load_for_replay(const std::string& folder, const ReplayOptions& options) {
  const bool alone = !options.map_yaml.empty();
  Dataset d = alone ? bag_alone(options) : load_dataset_for_replay(folder, options);
  if (!options.expect.dataset.empty() && options.expect.dataset != d.name)
    throw config::ConfigError(options.expect.file + ": key 'dataset': the bounds are for '" + options.expect.dataset +
                              "', but the replayed " + (alone ? "bag" : "folder") + " is '" + d.name + "'");
  return d;
}

}  // namespace

ReplayResult run_replay(const std::string& folder, const ReplayOptions& options) {
  const auto t_start = Clock::now();
  const Dataset d = load_for_replay(folder, options);
  const bool referenced = options.map_yaml.empty();
  const ReplayStart start = referenced ? start_of(d) : ReplayStart{0, options.start};
  const KeyframeSplit split = split_keyframes(d.keyframes);
  const localizer::OccupancyGrid grid =
      referenced ? keyframe_map(d.log, split.map, options.map, d.keyframes_path) : sim::load_ros_map(options.map_yaml);
  if (const std::string problem = search_work_problem(grid.resolution_m, options.localizer); !problem.empty())
    throw config::ConfigError(options.map_yaml + ": key 'resolution': " + problem);
  const localizer::LikelihoodField field = localizer::make_likelihood_field(grid, options.localizer.field);
  std::vector<std::string> variants = options.variants.empty() ? localizer::variant_names() : options.variants;
  for (const auto& e : options.externals) variants.push_back(e.name);

  const FaultedLog replayed = apply_log_faults(d.log, start.scan, start.T_map_base, options.faults);
  const ReplayStart replay_start{replayed.start_scan, replayed.T_map_start};

  StagedDir dir(options.out / d.name);
  const auto global = make_recovery_search(grid, options.localizer);
  const ExternalRun external_run(options.externals, options.external, grid);
  const ExternalLocalizers& externals = external_run.externals;
  RunRecord run = replay_log(replayed.log, replay_start, variants, options.localizer, {field, global.get()},
                             options.unknown_start, options.progress, options.jobs, &externals);
  const std::map<std::string, std::string> failures = take_failures(run);
  ReplayResult r = summary(d, replayed, run, grid, split);
  r.external_failures = failures;
  r.localizer = {referenced ? options.map.resolution_m : grid.resolution_m, options.localizer};
  r.faults = options.faults;
  r.unknown_start = options.unknown_start;
  const bool bag = !options.bag.empty() || fs::path(d.log_path).extension() == ".bag";  // --bag, or a folder's
  r.source = bag ? "ros_bag" : "carmen_log";
  r.odometry = check_odometry_consistency(d.log);
  const std::vector<std::size_t> index = faulted_index(replayed, d.log.scans.size());
  const std::vector<Relation> relations = relations_in(d.relations, index);
  r.score = score_replay(run, keyframes_in(split.held_out, index), relations);
  r.referenced = referenced;
  r.map_path = options.map_yaml;
  for (auto& [name, m] : r.score.variants) m.referenced = referenced;
  r.margin_note = options.expect.margin_note;
  r.checks = check_replay(options.expect, r.score.variants);
  r.passed = r.passed && outcome_passed(r.checks, r.external_failures);
  write_tracks(dir.path(), d, replayed, run, replay_start);
  if (referenced) {
    write_reference(dir.path(), d, split);
    write_scored_relations(dir.path(), replayed.log, scored_relations(run, relations));
  }
  write_map(dir.path(), grid);
  if (options.write_bag) write_replay_bag(dir.path() / "replay.bag", replayed.log, run, replay_start, split.held_out);
  if (options.figures) r.figures = draw_results_figures(dir.path(), 1600, d.name);
  r.wall_s = ms_since(t_start) / 1000.0;
  write_text_file(dir.path() / "metrics.json", dump_json(replay_metrics_json(r)));
  write_text_file(dir.path() / "report.md", replay_report_markdown(r));
  dir.commit();
  return r;
}

}  // namespace hallway::harness
