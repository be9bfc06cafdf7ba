#include "harness/replay.h"

#include <chrono>
#include <cstdio>

#include "harness/dataset.h"
#include "harness/figures.h"
#include "harness/run_loop.h"
#include "harness/staged_dir.h"
#include "harness/trajectory_io.h"
#include "sim/config_error.h"

namespace hallway::harness {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

void report_progress(const std::function<void(const std::string&)>& progress, const CarmenLog& log, std::size_t scan,
                     Clock::time_point start) {
  char line[200];
  std::snprintf(line, sizeof line, "%s: scan %zu of %zu, %.0f s", log.path.c_str(), scan + 1, log.scans.size(),
                std::chrono::duration<double>(Clock::now() - start).count());
  progress(line);
}

}  // namespace

RunRecord replay_log(const CarmenLog& log, const ReplayStart& start, const std::vector<std::string>& variants,
                     const localizer::LocalizerConfig& config, const localizer::LikelihoodField& field,
                     const std::function<void(const std::string&)>& progress) {
  const auto t_start = Clock::now();
  RunRecord run;
  run.first_scan = start.scan;
  localizer::Pose2 odom = log.scans.at(start.scan).odom;
  LocalizerSet localizers = start_variants(variants, config, field, start.T_map_base, odom, run);
  auto last_progress = t_start;
  for (std::size_t i = start.scan; i < log.scans.size(); ++i) {
    const CarmenScan& s = log.scans[i];
    if (s.has_odom) odom = s.odom;
    run.stamps_s.push_back(s.ipc_stamp_s);
    run.odometry.push_back(odom);
    feed_scan(localizers, s.scan, odom, field, run);
    if (progress && Clock::now() - last_progress > std::chrono::seconds(5)) {
      last_progress = Clock::now();
      report_progress(progress, log, i, t_start);
    }
  }
  run.wall_time_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  return run;
}

namespace {

ReplayStart start_of(const Dataset& d) {
  if (d.keyframes.empty()) throw LogError(d.keyframes_path + ": no keyframes; the replay starts at the first one");
  return {d.keyframes.front().scan_index, d.keyframes.front().pose};
}

// <variant>.clf: the replayed scans as ROBOTLASER1 lines whose laser and robot pose are both the
// variant's estimate, for evaluators that read CARMEN logs (e.g. the benchmark's own).
std::string estimate_log(const Dataset& d, const RunRecord& run, const VariantTrack& track) {
  std::string out = "# hallway replay of " + d.name + " (" + d.log_path + "), variant " + track.name +
                    "\n# ROBOTLASER1 per scan; laser pose = robot pose = the estimate\n";
  for (std::size_t i = 0; i < track.scans.size(); ++i)
    write_carmen_robotlaser1_line(out, d.log.scans[run.first_scan + i].scan, track.scans[i].estimate.pose);
  return out;
}

void write_tracks(const fs::path& dir, const Dataset& d, const RunRecord& run, const ReplayStart& start) {
  // Dead reckoning in the map frame from the start (the `odometry` variant's track, written even
  // when that variant does not run).
  std::vector<localizer::Pose2> dead_reckoning;
  for (const auto& odom : run.odometry)
    dead_reckoning.push_back(start.T_map_base * between(run.odometry.front(), odom));
  write_text_file(dir / "odometry.tum", tum_text(run.stamps_s, dead_reckoning));
  for (const VariantTrack& track : run.variants) {
    write_text_file(dir / (track.name + ".clf"), estimate_log(d, run, track));
    if (track.name == "odometry") continue;
    std::vector<localizer::Pose2> poses;
    for (const auto& s : track.scans) poses.push_back(s.estimate.pose);
    write_text_file(dir / (track.name + ".tum"), tum_text(run.stamps_s, poses));
  }
  write_text_file(dir / "per_scan.csv", per_scan_csv(run));
  write_text_file(dir / "timing.csv", timing_csv(run));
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

ReplayResult summary(const Dataset& d, const RunRecord& run, const localizer::OccupancyGrid& grid,
                     const KeyframeSplit& split) {
  ReplayResult r;
  r.dataset = d.name;
  r.log_path = d.log_path;
  r.log_scans = d.log.scans.size();
  r.first_scan = run.first_scan;
  r.replayed_scans = run.stamps_s.size();
  r.skipped_lines = d.log.skipped_lines;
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

Dataset load_for_replay(const std::string& folder, const ReplayOptions& options) {
  DatasetConfig config;
  config.log.skip_bad_lines = options.skip_bad_lines;
  Dataset d = load_dataset(folder, config);
  if (!options.expect.dataset.empty() && options.expect.dataset != d.name)
    throw sim::ConfigError(options.expect.file + ": key 'dataset': the bounds are for '" + options.expect.dataset +
                           "', but the replayed folder is '" + d.name + "'");
  return d;
}

}  // namespace

ReplayResult run_replay(const std::string& folder, const ReplayOptions& options) {
  const auto t_start = Clock::now();
  const Dataset d = load_for_replay(folder, options);
  const ReplayStart start = start_of(d);
  const KeyframeSplit split = split_keyframes(d.keyframes);
  const localizer::OccupancyGrid grid = keyframe_map(d.log, split.map, options.map);
  const localizer::LikelihoodField field = localizer::make_likelihood_field(grid, options.localizer.field);
  const std::vector<std::string> variants = options.variants.empty() ? localizer::variant_names() : options.variants;

  StagedDir dir(options.out / d.name);
  const RunRecord run = replay_log(d.log, start, variants, options.localizer, field, options.progress);
  ReplayResult r = summary(d, run, grid, split);
  r.score = score_replay(run, split.held_out, d.relations);
  r.margin_note = options.expect.margin_note;
  r.checks = check_replay(options.expect, r.score.variants);
  for (const auto& c : r.checks) r.passed = r.passed && c.passed;
  write_tracks(dir.path(), d, run, start);
  write_reference(dir.path(), d, split);
  write_map(dir.path(), grid);
  if (options.figures) r.figures = draw_results_figures(dir.path(), 1600, d.name);
  r.wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  write_text_file(dir.path() / "metrics.json", replay_metrics_json(r).dump());
  write_text_file(dir.path() / "report.md", replay_report_markdown(r));
  dir.commit();
  return r;
}

}  // namespace hallway::harness
